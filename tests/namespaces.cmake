# Namespaces follow folders (docs/architecture.md, "Namespaces"): a file under src/ or
# apps/ opens only
#   - jitstar (what the public headers declare, and the internals of a folder that has no
#     namespace of its own),
#   - its folder's namespace: jitstar::planner::M for src/planner/M/ (the planner's
#     modules), jitstar::planner for src/planner itself, jitstar::F for src/F/ and every
#     folder below it (src/bench/X/ is jitstar::bench), jitstar::cli for apps/jitstar,
#     jitstar::python for python/src,
#   - the namespace of a public header it includes (jitstar::stats of Statistics.h),
#   - anonymous namespaces inside these.
# Run as `cmake -DSOURCE_DIR=<repository> -P namespaces.cmake` (a ctest test); prints every
# offending namespace and fails if there is one. Namespaces are read from the lines
# `namespace NAME {` and `}  // namespace NAME` that clang-format writes.
cmake_minimum_required(VERSION 3.16)

function(folder_namespace relative out)
  if(relative MATCHES "^src/planner/([A-Za-z_]+)/")
    set(ns "jitstar::planner::${CMAKE_MATCH_1}")
  elseif(relative MATCHES "^src/([A-Za-z_]+)/")
    set(ns "jitstar::${CMAKE_MATCH_1}")
  elseif(relative MATCHES "^apps/jitstar/")
    set(ns "jitstar::cli")
  elseif(relative MATCHES "^python/src/")
    set(ns "jitstar::python")
  else()
    set(ns "")
  endif()
  set(${out} "${ns}" PARENT_SCOPE)
endfunction()

# The namespaces each public header opens.
file(GLOB public_headers "${SOURCE_DIR}/include/jitstar/*.h")
foreach(h IN LISTS public_headers)
  get_filename_component(name "${h}" NAME)
  file(STRINGS "${h}" opened REGEX "^namespace [A-Za-z_:]+ \\{")
  set(public_${name} "")
  foreach(line IN LISTS opened)
    string(REGEX REPLACE "^namespace ([A-Za-z_:]+) \\{.*" "\\1" ns "${line}")
    list(APPEND public_${name} "${ns}")
  endforeach()
endforeach()

function(check_file file)
  file(RELATIVE_PATH relative "${SOURCE_DIR}" "${file}")
  folder_namespace("${relative}" own)
  set(allowed jitstar ${own})
  file(STRINGS "${file}" includes REGEX "^#include \"jitstar/[A-Za-z]+\\.h\"")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^#include \"jitstar/([A-Za-z]+\\.h)\".*" "\\1" header "${line}")
    list(APPEND allowed ${public_${header}})
  endforeach()
  file(STRINGS "${file}" lines REGEX "^(namespace [A-Za-z_:]* ?\\{|}  // namespace)")
  set(stack "")
  foreach(line IN LISTS lines)
    if(line MATCHES "^namespace ([A-Za-z_:]*) ?\\{")
      set(part "${CMAKE_MATCH_1}")
      if(part STREQUAL "")
        list(APPEND stack "<anonymous>")
        continue()
      endif()
      if("<anonymous>" IN_LIST stack)
        message(SEND_ERROR "${relative}: namespace ${part} inside an anonymous namespace")
        continue()
      endif()
      string(REPLACE ";" "::" outer "${stack}")
      if(outer STREQUAL "")
        set(full "${part}")
      else()
        set(full "${outer}::${part}")
      endif()
      list(APPEND stack "${part}")
      if(NOT full IN_LIST allowed)
        string(REPLACE ";" ", " expected "${allowed}")
        message(SEND_ERROR "${relative}: opens namespace ${full}; a file in this folder opens "
                           "only ${expected} (docs/architecture.md, \"Namespaces\")")
      endif()
    else()
      list(LENGTH stack depth)
      if(depth EQUAL 0)
        message(SEND_ERROR "${relative}: a namespace closes that was not opened as "
                           "'namespace NAME {' at the start of a line")
      else()
        list(REMOVE_AT stack -1)
      endif()
    endif()
  endforeach()
  list(LENGTH stack depth)
  if(NOT depth EQUAL 0)
    message(SEND_ERROR "${relative}: ${depth} namespace(s) never closed by "
                       "'}  // namespace NAME' (clang-format writes these comments)")
  endif()
endfunction()

file(GLOB_RECURSE files "${SOURCE_DIR}/src/*.h" "${SOURCE_DIR}/src/*.cpp"
     "${SOURCE_DIR}/apps/*.h" "${SOURCE_DIR}/apps/*.cpp" "${SOURCE_DIR}/python/src/*.h"
     "${SOURCE_DIR}/python/src/*.cpp")
list(LENGTH files count)
if(count EQUAL 0)
  message(FATAL_ERROR "no sources under ${SOURCE_DIR}/src: give -DSOURCE_DIR=<repository>")
endif()
foreach(f IN LISTS files)
  check_file("${f}")
endforeach()
