# The front door stays whole: include/swept/swept.h includes every public
# header of the core layers and none above them, include/swept/io.h every
# header of scene/ and io/, and the example at the top of docs/library.md is
# the text of examples/lathe.cpp, which the tests build and run.
#
#   cmake -DSOURCE_DIR=<top of the checkout> -P check_front_door.cmake
cmake_minimum_required(VERSION 3.20)
if(NOT SOURCE_DIR)
  message(FATAL_ERROR "check_front_door.cmake: SOURCE_DIR is not set")
endif()
set(problems "")

# Every header of these layers is included by `umbrella`, and no other swept header is.
function(check_umbrella umbrella)
  file(READ "${SOURCE_DIR}/include/swept/${umbrella}" text)
  string(REGEX MATCHALL "#include \"swept/[^\"]+\"" lines "${text}")
  set(included "")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "#include \"(swept/[^\"]+)\"" "\\1" header "${line}")
    list(APPEND included "${header}")
  endforeach()
  set(expected "")
  foreach(layer IN LISTS ARGN)
    file(GLOB headers RELATIVE "${SOURCE_DIR}/include" "${SOURCE_DIR}/include/swept/${layer}/*.h")
    list(APPEND expected ${headers})
  endforeach()
  foreach(header IN LISTS expected)
    if(NOT header IN_LIST included)
      string(APPEND problems "swept/${umbrella} does not include ${header}\n")
    endif()
  endforeach()
  foreach(header IN LISTS included)
    if(NOT header IN_LIST expected AND NOT header STREQUAL "swept/swept.h")
      string(APPEND problems "swept/${umbrella} includes ${header}, which is not one of its layers\n")
    endif()
  endforeach()
  set(problems "${problems}" PARENT_SCOPE)
endfunction()

check_umbrella(swept.h math curve sampling frame surface mesh)
check_umbrella(io.h scene io)

# The first ```cpp block of docs/library.md against the example's source.
file(READ "${SOURCE_DIR}/docs/library.md" doc)
file(READ "${SOURCE_DIR}/examples/lathe.cpp" example)
string(FIND "${doc}" "```cpp\n" start)
if(start EQUAL -1)
  string(APPEND problems "docs/library.md has no ```cpp block\n")
else()
  math(EXPR start "${start} + 7")
  string(SUBSTRING "${doc}" ${start} -1 rest)
  string(FIND "${rest}" "```\n" end)
  string(SUBSTRING "${rest}" 0 ${end} block)
  if(NOT block STREQUAL example)
    string(APPEND problems "the first ```cpp block of docs/library.md is not the text of examples/lathe.cpp\n")
  endif()
endif()

if(problems)
  message(FATAL_ERROR "${problems}")
endif()
