# The project's warnings, set PRIVATE on each of its own targets. They are
# never part of a target's usage requirements, so nothing exported carries
# them: a program that uses swept compiles with its own flags.

set(SWEPT_WARNING_FLAGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# swept_target_warnings(TARGET...): the warnings (and -Werror with SWEPT_WERROR)
# for these targets' own sources.
function(swept_target_warnings)
  foreach(target IN LISTS ARGN)
    target_compile_options(${target} PRIVATE ${SWEPT_WARNING_FLAGS})
    if(SWEPT_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endforeach()
endfunction()

# swept_directory_warnings(): the warnings for every target with sources that
# the calling directory defines. Scheduled at the top of a directory's
# CMakeLists.txt with cmake_language(DEFER CALL swept_directory_warnings), it
# also covers targets added further down later.
function(swept_directory_warnings)
  get_property(targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY)$")
      swept_target_warnings(${target})
    endif()
  endforeach()
endfunction()
