# swept_find_occt(PREFIX HEADER TOOLKIT...): OpenCASCADE's headers (the
# folder that holds HEADER) and the named toolkits, found directly, since
# OCCT's own CMake package wants the targets of every module installed.
# Sets PREFIX_FOUND, PREFIX_INCLUDE_DIR (cached) and PREFIX_LIBRARIES; the
# programs that use them (the oracles) are optional, so nothing here fails.
function(swept_find_occt prefix header)
  find_path(${prefix}_INCLUDE_DIR ${header} PATH_SUFFIXES opencascade)
  set(libraries)
  set(found TRUE)
  foreach(toolkit ${ARGN})
    find_library(${prefix}_${toolkit}_LIBRARY NAMES ${toolkit})
    if(${prefix}_${toolkit}_LIBRARY)
      list(APPEND libraries ${${prefix}_${toolkit}_LIBRARY})
    else()
      set(found FALSE)
    endif()
  endforeach()
  if(NOT ${prefix}_INCLUDE_DIR)
    set(found FALSE)
  endif()
  set(${prefix}_FOUND ${found} PARENT_SCOPE)
  set(${prefix}_LIBRARIES ${libraries} PARENT_SCOPE)
endfunction()
