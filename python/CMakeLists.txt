# The Python module (docs/python.md): swept/_swept, a pybind11 extension over
# swept_io and swept_render, with the package's pure-Python files beside it.
# In the build tree the package is assembled in ${PROJECT_BINARY_DIR}/python
# (PYTHONPATH=build/python); `cmake --install` puts it in the interpreter's
# site-packages under the install prefix (SWEPT_PYTHON_INSTALL_DIR), and
# `pip install .` (pyproject.toml, scikit-build-core) into pip's target.

file(GLOB swept_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(swept_python MODULE NO_EXTRAS ${swept_python_sources})
set(swept_python_package ${PROJECT_BINARY_DIR}/python/swept)
set_target_properties(swept_python PROPERTIES
  OUTPUT_NAME _swept
  LIBRARY_OUTPUT_DIRECTORY ${swept_python_package}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(swept_python PRIVATE swept_io Python3::NumPy)
if(TARGET swept_render)
  target_link_libraries(swept_python PRIVATE swept_render)
  target_compile_definitions(swept_python PRIVATE SWEPT_PYTHON_HAVE_RENDER=1)
endif()
swept_target_warnings(swept_python)
# pybind11's headers are not ours to keep warning-free.
target_include_directories(swept_python SYSTEM PRIVATE ${pybind11_INCLUDE_DIRS})
# The sanitizer build checks the bindings' glue, not pybind11's templates:
# at -O0 they compile in a third of the time.
if(SWEPT_SANITIZE)
  set_source_files_properties(${swept_python_sources} PROPERTIES COMPILE_OPTIONS -O0)
endif()

# The package's Python files, copied beside the module whenever they change.
set(swept_python_files __init__.py __init__.pyi py.typed)
foreach(f ${swept_python_files})
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/swept/${f} ${swept_python_package}/${f} COPYONLY)
endforeach()

if(NOT SWEPT_INSTALL AND NOT SKBUILD)
  return()
endif()
if(SKBUILD)
  # pip install . (scikit-build-core): the wheel's platlib is the prefix.
  set(swept_python_destination swept)
else()
  # The interpreter's own place for packages (sysconfig's platlib: Debian's
  # /usr/bin/python3 has /usr/local/lib/python3.11/dist-packages), relative
  # to the install prefix where it lies under it, else
  # lib/python3.X/site-packages: `cmake --install --prefix P` never writes
  # outside P.
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
    OUTPUT_VARIABLE swept_python_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
  file(RELATIVE_PATH swept_python_site ${CMAKE_INSTALL_PREFIX} ${swept_python_platlib})
  if(swept_python_site MATCHES "^\\.\\.")
    set(swept_python_site ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
  endif()
  set(SWEPT_PYTHON_INSTALL_DIR ${swept_python_site} CACHE STRING
    "Where cmake --install puts the swept package, relative to the install prefix")
  set(swept_python_destination ${SWEPT_PYTHON_INSTALL_DIR}/swept)
endif()
install(TARGETS swept_python LIBRARY DESTINATION ${swept_python_destination} COMPONENT python)
foreach(f ${swept_python_files})
  install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/swept/${f} DESTINATION ${swept_python_destination} COMPONENT python)
endforeach()
