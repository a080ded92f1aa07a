# The layering of src/, checked on every build (the target waterpaint_layout) and as the
# ctest Layout.LayersIncludeOnlyDownwards. Run as `cmake -DROOT=<source root> -P
# check_layout.cmake`; it fails, naming each file and include, when:
#
# 1. a file in src/ includes a header of a layer above its own. The layers, lowest first;
#    a folder may include its own headers and those of every layer below it:
#      sim                   the method (Eigen only)
#      model                 the painting's plain definitions
#      io                    files: paintings, recovery, atomic writes, the picture reader
#      seed, render, video   seeding; the renderer; time-lapse files (each on io and below,
#                            never on each other)
#      replay                the time-lapse of a history (on render and video)
#      app, cli              the programs (never on each other)
#    tests/ and bench/ stand above them all.
# 2. sim or model includes anything outside the C++ library and Eigen: no GL, SDL, ImGui,
#    JSON, OpenCV or FFmpeg in the simulation or in the definitions every layer shares,
#    in angle brackets or in quotes (a quoted include there must be one of our headers).
# 3. a header in a library's internal/ folder (src/io/internal/: waterpaint_io's JSON
#    helpers; src/sim/internal/: the two steppers, their union-find, springs and team of
#    threads) is included from another library. The tests and benchmarks may: they test
#    and time the steppers themselves. The other libraries reach the steppers through
#    sim/stepper.h.
# 4. any file of src/, tests/ or bench/ includes a path with `..` in it: a header is named
#    from a folder on the include path, so the rules above see what it is.
# An include is any line `#include` with or without spaces around the `#` and before the
# name (Layout.TheCheckCatchesEachBreach, check_layout_catches.cmake, tries each rule).
set(layers "sim" "model" "io" "seed|render|video" "replay" "app|cli")

file(GLOB_RECURSE sources RELATIVE ${ROOT} ${ROOT}/src/*.h ${ROOT}/src/*.cpp ${ROOT}/tests/*.h
     ${ROOT}/tests/*.cpp ${ROOT}/bench/*.h ${ROOT}/bench/*.cpp)
set(failures "")

# The layer a folder of src/ is in, as an index into `layers`; -1 for none.
function(layer_of folder out)
  set(index 0)
  foreach(layer IN LISTS layers)
    if(folder MATCHES "^(${layer})$")
      set(${out} ${index} PARENT_SCOPE)
      return()
    endif()
    math(EXPR index "${index} + 1")
  endforeach()
  set(${out} -1 PARENT_SCOPE)
endfunction()

set(include_start "^[ \t]*#[ \t]*include[ \t]*")
set(include_line "${include_start}[<\"]")
set(include_name "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]*)[>\"].*")
set(checked 0)
foreach(source IN LISTS sources)
  # 4. No include climbs out of the folders on the include path.
  file(STRINGS ${ROOT}/${source} climbing REGEX "${include_line}[^>\"]*\\.\\.")
  foreach(line IN LISTS climbing)
    string(REGEX REPLACE "${include_name}" "\\1" header "${line}")
    string(APPEND failures "${source} includes ${header}: name it from the include path, "
                           "without ..\n")
  endforeach()
  if(NOT source MATCHES "^src/([a-z_]+)/")
    continue()
  endif()
  set(folder ${CMAKE_MATCH_1})
  layer_of(${folder} own)
  if(own EQUAL -1)
    string(APPEND failures "${source}: src/${folder}/ is in no layer (tests/check_layout.cmake)\n")
    continue()
  endif()
  math(EXPR checked "${checked} + 1")
  file(STRINGS ${ROOT}/${source} includes REGEX "${include_line}")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "${include_name}" "\\1" header "${line}")
    # 1. Our own headers, named from src/: layer order.
    if(header MATCHES "^([a-z_]+)/" AND EXISTS ${ROOT}/src/${header})
      set(to ${CMAKE_MATCH_1})
      layer_of(${to} theirs)
      if(NOT to STREQUAL folder AND theirs GREATER_EQUAL own)
        string(APPEND failures
               "${source} includes ${header}: src/${to}/ is not below src/${folder}/\n")
      endif()
    endif()
    # 2. The simulation and the shared definitions: the C++ library and Eigen only.
    if(folder MATCHES "^(sim|model)$" AND line MATCHES "${include_start}<"
       AND NOT header MATCHES "^([a-z_]+|Eigen/[A-Za-z]+)$")
      string(APPEND failures "${source} includes <${header}>: src/${folder}/ uses only the C++ "
                             "library and Eigen\n")
    endif()
    if(folder MATCHES "^(sim|model)$" AND line MATCHES "${include_start}\""
       AND NOT (header MATCHES "^([a-z_]+)/" AND EXISTS ${ROOT}/src/${header}))
      string(APPEND failures "${source} includes \"${header}\": not one of our headers, and "
                             "src/${folder}/ uses only the C++ library and Eigen\n")
    endif()
  endforeach()
endforeach()

# 3. Internal headers stay inside their library.
file(GLOB internals RELATIVE ${ROOT} ${ROOT}/src/*/internal/*.h)
foreach(header IN LISTS internals)
  get_filename_component(name ${header} NAME)
  string(REGEX REPLACE "/internal/.*" "" owner ${header})  # src/io
  foreach(source IN LISTS sources)
    if(source MATCHES "^(${owner}|tests|bench)/")
      continue()
    endif()
    file(STRINGS ${ROOT}/${source} hits REGEX "${include_line}([a-z_/]*/)?${name}[>\"]")
    if(hits)
      string(APPEND failures "${source} includes ${header}, internal to ${owner}\n")
    endif()
  endforeach()
endforeach()

if(failures)
  message(FATAL_ERROR "The layering of src/ (tests/check_layout.cmake):\n${failures}")
endif()
list(LENGTH internals count)
message(STATUS "Layout: ${checked} files of src/ include only their own layer and those below; "
               "${count} internal headers stay inside their libraries")
