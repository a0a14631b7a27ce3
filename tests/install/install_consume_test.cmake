# The package as a user meets it (run by ctest, see tests/CMakeLists.txt):
#
#   STEP=install      cmake --install into WORK_DIR/prefix (emptied first); the
#                     files are there, the exported targets carry none of the
#                     project's warning, sanitizer or glm flags, and the
#                     installed swept prints its version
#   STEP=cmake        examples/consumer configured with find_package(swept)
#                     against that prefix, built and run
#   STEP=pkg-config   the same main.cpp compiled with `pkg-config --cflags
#                     --libs swept`, and run
#   STEP=python       the Python package imported from the prefix
#                     (PYTHON_SITE, relative to it) by PYTHON, from that
#                     folder and not the build tree, and a curve evaluated
#
# Everything is written under WORK_DIR, inside the build tree. The consumer is
# compiled with the project's own strict warnings as errors (so the public
# headers must compile cleanly without any of swept's definitions) and, in a
# sanitizer build, with the same sanitizers as the library it links.
cmake_minimum_required(VERSION 3.20)

foreach(var BUILD_DIR WORK_DIR SOURCE_DIR PROJECT_DIR EXPECTED_VERSION CXX_COMPILER LIBDIR INCLUDEDIR DOCDIR BINDIR STEP)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "install_consume_test.cmake: -D${var}= is missing")
  endif()
endforeach()

set(prefix ${WORK_DIR}/prefix)
set(flags -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror)
set(link_flags)
if(SANITIZE)
  list(APPEND flags -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  list(APPEND link_flags -fsanitize=address,undefined)
endif()
# Shared libraries: the consumers find them at run time here.
set(ENV{LD_LIBRARY_PATH} "${prefix}/${LIBDIR}")

# run(NAME COMMAND...): runs a command, fails the test with its output unless
# it exits 0; its standard output is left in NAME_out.
function(run name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "${name}: `${command}` failed (${status})\n${out}\n${err}")
  endif()
  set(${name}_out "${out}" PARENT_SCOPE)
endfunction()

# The consumer's output: the version of the installed headers, and the mesh
# of its torus, 16 x 32 samples welded at both seams.
function(check_consumer_output name out)
  set(expected "swept ${EXPECTED_VERSION}\ntorus: 512 vertices, 1024 triangles, watertight\n")
  if(NOT out STREQUAL expected)
    message(FATAL_ERROR "${name}: expected\n${expected}found\n${out}")
  endif()
  message(STATUS "${name}: ${out}")
endfunction()

if(STEP STREQUAL "install")
  file(REMOVE_RECURSE ${WORK_DIR})
  file(MAKE_DIRECTORY ${WORK_DIR})
  set(config_args)
  if(BUILD_TYPE)
    set(config_args --config ${BUILD_TYPE})
  endif()
  run(install ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} ${config_args})

  # The shell completions and the man page, under the data root (DOCDIR's
  # share/doc/swept less doc/swept).
  string(REGEX REPLACE "/doc/swept$" "" datarootdir "${DOCDIR}")
  foreach(file
      ${datarootdir}/bash-completion/completions/swept ${datarootdir}/zsh/site-functions/_swept
      ${datarootdir}/fish/vendor_completions.d/swept.fish ${datarootdir}/man/man1/swept.1
      ${INCLUDEDIR}/swept/version.h ${INCLUDEDIR}/swept/curve/bezier.h ${INCLUDEDIR}/swept/scene/swp_parse.h
      ${LIBDIR}/cmake/swept/sweptConfig.cmake ${LIBDIR}/cmake/swept/sweptConfigVersion.cmake
      ${LIBDIR}/cmake/swept/sweptTargets.cmake ${LIBDIR}/pkgconfig/swept.pc ${DOCDIR}/LICENSE ${BINDIR}/swept)
    if(NOT EXISTS ${prefix}/${file})
      message(FATAL_ERROR "install: ${file} was not installed")
    endif()
  endforeach()
  file(GLOB_RECURSE stray RELATIVE ${prefix} ${prefix}/*.in ${prefix}/*.cpp)
  if(stray)
    message(FATAL_ERROR "install: templates or sources were installed: ${stray}")
  endif()

  # What the exported targets ask of a consumer: include directories,
  # glm, C++17 and link dependencies, never the project's build flags.
  file(GLOB target_files ${prefix}/${LIBDIR}/cmake/swept/sweptTargets*.cmake)
  foreach(target_file ${target_files})
    file(READ ${target_file} text)
    foreach(forbidden INTERFACE_COMPILE_OPTIONS INTERFACE_LINK_OPTIONS GLM_FORCE -fsanitize -Werror
        ${BUILD_DIR} ${PROJECT_DIR})
      string(FIND "${text}" "${forbidden}" at)
      if(NOT at EQUAL -1)
        message(FATAL_ERROR "install: ${target_file} contains '${forbidden}'")
      endif()
    endforeach()
  endforeach()

  run(version ${prefix}/${BINDIR}/swept --version)
  if(NOT version_out STREQUAL "swept ${EXPECTED_VERSION}\n")
    message(FATAL_ERROR "install: the installed swept --version printed '${version_out}'")
  endif()

elseif(STEP STREQUAL "cmake")
  set(build ${WORK_DIR}/cmake-build)
  file(REMOVE_RECURSE ${build})
  string(REPLACE ";" " " cxx_flags "${flags}")
  string(REPLACE ";" " " exe_link_flags "${link_flags}")
  set(configure_args -S ${SOURCE_DIR} -B ${build} -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
    "-DCMAKE_CXX_FLAGS=${cxx_flags}" "-DCMAKE_EXE_LINKER_FLAGS=${exe_link_flags}"
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
  if(BUILD_TYPE)
    list(APPEND configure_args -DCMAKE_BUILD_TYPE=${BUILD_TYPE})
  endif()
  if(CXX_COMPILER_LAUNCHER)
    list(APPEND configure_args -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_COMPILER_LAUNCHER})
  endif()
  run(configure ${CMAKE_COMMAND} ${configure_args})
  string(FIND "${configure_out}" "swept ${EXPECTED_VERSION} in ${prefix}/${LIBDIR}/cmake/swept" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "cmake: swept ${EXPECTED_VERSION} was not found in ${prefix}:\n${configure_out}")
  endif()
  run(build ${CMAKE_COMMAND} --build ${build})
  run(consumer ${build}/swept-consumer)
  check_consumer_output(cmake "${consumer_out}")

elseif(STEP STREQUAL "pkg-config")
  if(NOT PKG_CONFIG)
    message(FATAL_ERROR "pkg-config: -DPKG_CONFIG= is missing")
  endif()
  set(build ${WORK_DIR}/pkg-config-build)
  file(REMOVE_RECURSE ${build})
  file(MAKE_DIRECTORY ${build})
  set(ENV{PKG_CONFIG_PATH} "${prefix}/${LIBDIR}/pkgconfig")
  run(modversion ${PKG_CONFIG} --modversion swept)
  if(NOT modversion_out STREQUAL "${EXPECTED_VERSION}\n")
    message(FATAL_ERROR "pkg-config: swept.pc says version '${modversion_out}'")
  endif()
  run(cflags ${PKG_CONFIG} --cflags swept)
  run(libs ${PKG_CONFIG} --libs swept)
  separate_arguments(cflags UNIX_COMMAND "${cflags_out}")
  separate_arguments(libs UNIX_COMMAND "${libs_out}")
  run(compile ${CXX_COMPILER_LAUNCHER} ${CXX_COMPILER} -std=c++17 ${flags} ${cflags} ${SOURCE_DIR}/main.cpp
    -o ${build}/swept-consumer ${link_flags} ${libs})
  run(consumer ${build}/swept-consumer)
  check_consumer_output(pkg-config "${consumer_out}")

elseif(STEP STREQUAL "python")
  if(NOT PYTHON OR NOT PYTHON_SITE)
    message(FATAL_ERROR "python: -DPYTHON= and -DPYTHON_SITE= are needed")
  endif()
  foreach(file __init__.py __init__.pyi py.typed)
    if(NOT EXISTS ${prefix}/${PYTHON_SITE}/swept/${file})
      message(FATAL_ERROR "python: ${prefix}/${PYTHON_SITE}/swept/${file} was not installed")
    endif()
  endforeach()
  set(ENV{PYTHONPATH} "${prefix}/${PYTHON_SITE}")
  # (No semicolons in the code: a CMake list would split it.)
  run(import ${PYTHON} -c [=[
import swept
print(swept.__file__)
print(swept.__version__)
print(swept.BSpline([[0, 0], [1, 2], [2, 0], [3, 1]])(0.5))
]=])
  string(FIND "${import_out}" "${prefix}/${PYTHON_SITE}/swept/__init__.py\n${EXPECTED_VERSION}\n" at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "python: swept was not imported from the prefix:\n${import_out}")
  endif()

else()
  message(FATAL_ERROR "install_consume_test.cmake: unknown STEP '${STEP}'")
endif()
