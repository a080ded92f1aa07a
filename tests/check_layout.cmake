# Layout.InternalHeadersStayInside: the headers in a library's internal/ folder (today
# src/io/internal/, waterpaint_io's JSON helpers) are included only by that library's own
# files. Run as `cmake -DROOT=<source root> -P check_layout.cmake`.
file(GLOB_RECURSE sources RELATIVE ${ROOT} ${ROOT}/src/*.h ${ROOT}/src/*.cpp ${ROOT}/tests/*.h
     ${ROOT}/tests/*.cpp ${ROOT}/bench/*.h ${ROOT}/bench/*.cpp)
file(GLOB internals RELATIVE ${ROOT} ${ROOT}/src/*/internal/*.h)
set(failures "")
foreach(header IN LISTS internals)
  get_filename_component(name ${header} NAME)
  string(REGEX REPLACE "/internal/.*" "" owner ${header})  # src/io
  foreach(source IN LISTS sources)
    if(source MATCHES "^${owner}/")
      continue()
    endif()
    file(STRINGS ${ROOT}/${source} hits REGEX "#include [<\"]([a-z_/]*/)?${name}[>\"]")
    if(hits)
      string(APPEND failures "${source} includes ${header}, internal to ${owner}\n")
    endif()
  endforeach()
endforeach()
if(failures)
  message(FATAL_ERROR "${failures}")
endif()
list(LENGTH internals count)
message(STATUS "${count} internal headers, included only inside their libraries")
