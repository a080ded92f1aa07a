# Layout.TheCheckCatchesEachBreach: check_layout.cmake run over small trees that each break
# one of its rules must fail, naming the file; the same tree without the breach passes. Run
# as `cmake -DCHECK=<check_layout.cmake> -DWORK=<an empty folder> -P check_layout_catches.cmake`.
set(good_sim "#include \"sim/a.h\"\n#include <vector>\n#include <Eigen/Core>\n")

# Writes a tree under WORK/<name>: a header in each of sim, render and io/internal, the file
# `path` holding `text`, and a harmless file beside it; runs the check over it and expects
# it to fail with `expected` in its message (or, with expected "", to pass).
function(try_tree name path text expected)
  set(root ${WORK}/${name})
  file(REMOVE_RECURSE ${root})
  file(WRITE ${root}/src/sim/a.h "#pragma once\n")
  file(WRITE ${root}/src/render/r.h "#pragma once\n")
  file(WRITE ${root}/src/io/internal/hidden.h "#pragma once\n")
  file(WRITE ${root}/src/sim/ok.cpp "${good_sim}")
  file(WRITE ${root}/${path} "${text}")
  execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${root} -P ${CHECK} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REGEX REPLACE "[ \n]+" " " said "${out}${err}")  # CMake folds long messages
  if(expected STREQUAL "")
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${name}: a tree that keeps the rules failed the check:\n${said}")
    endif()
  elseif(rc EQUAL 0)
    message(FATAL_ERROR "${name}: the check passed ${path}, which it must refuse")
  elseif(NOT said MATCHES "${expected}")
    message(FATAL_ERROR "${name}: the check failed, but without \"${expected}\":\n${said}")
  endif()
endfunction()

try_tree(good src/sim/b.cpp "${good_sim}" "")
try_tree(upwards src/sim/b.cpp "#include \"render/r.h\"\n" "src/render/ is not below src/sim/")
try_tree(upwards_unspaced src/sim/b.cpp "  #  include\"render/r.h\"\n"
         "src/sim/b.cpp includes render/r.h")
try_tree(angled_library src/model/b.h "#include <SDL.h>\n" "includes <SDL.h>")
try_tree(quoted_library src/sim/b.cpp "#include \"nlohmann/json.hpp\"\n"
         "includes \"nlohmann/json.hpp\": not one of our headers")
try_tree(climbing bench/b.cpp "#include \"../tests/x.h\"\n" "bench/b.cpp includes ../tests/x.h")
try_tree(climbing_in_src src/render/b.cpp "#include \"../sim/a.h\"\n" "without \\.\\.")
try_tree(internal src/render/b.cpp "#include \"io/internal/hidden.h\"\n" "internal to src/io")
try_tree(internal_spaced src/render/b.cpp "# include   <io/internal/hidden.h>\n"
         "internal to src/io")
try_tree(no_layer src/widgets/b.cpp "\n" "src/widgets/ is in no layer")
# A test may include a library's internals (it tests them).
try_tree(internal_in_tests tests/b.cpp "#include \"io/internal/hidden.h\"\n" "")
message(STATUS "Layout: the check refused each of 9 trees that break a rule, and passed the two that keep them")
