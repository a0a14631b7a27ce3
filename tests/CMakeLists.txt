# The project's warnings on every test program defined here.
cmake_language(DEFER CALL swept_directory_warnings)

find_package(GTest REQUIRED)
find_package(tinyobjloader REQUIRED)
include(GoogleTest)

# The course's reference data (../shared/reference/mit6837 beside the
# checkout); tests read SWEPT_REFERENCE_DIR at run time and fall back to this.
get_filename_component(SWEPT_DEFAULT_REFERENCE_DIR
  "${PROJECT_SOURCE_DIR}/../shared/reference/mit6837" ABSOLUTE)
# The shared models (../shared/data: teapot.bpt); SWEPT_DATA_DIR overrides it.
get_filename_component(SWEPT_DEFAULT_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)

add_library(swept_test_support STATIC support/test_support.cpp support/coverage_raster.cpp)
target_include_directories(swept_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
# coverage_raster.cpp reads PNGs with stb_image (libstb-dev, as swept_render
# writes them); without it readPngAlpha reports that it cannot.
find_path(SWEPT_STB_IMAGE_DIR stb_image.h PATH_SUFFIXES stb)
if(SWEPT_STB_IMAGE_DIR)
  target_include_directories(swept_test_support SYSTEM PRIVATE ${SWEPT_STB_IMAGE_DIR})
  target_compile_definitions(swept_test_support PRIVATE SWEPT_TEST_HAVE_STB_IMAGE=1)
endif()
target_link_libraries(swept_test_support PUBLIC swept_io GTest::gtest tinyobjloader::tinyobjloader)
target_compile_definitions(swept_test_support PUBLIC
  SWEPT_DEFAULT_REFERENCE_DIR="${SWEPT_DEFAULT_REFERENCE_DIR}"
  SWEPT_DEFAULT_DATA_DIR="${SWEPT_DEFAULT_DATA_DIR}"
  SWEPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SWEPT_CLI_PATH="$<TARGET_FILE:swept>")
add_dependencies(swept_test_support swept)

# One test program per folder of tests/, made of every .cpp in it.
foreach(area math curve sampling frame surface mesh scene io view conformance cli render docs)
  if(area STREQUAL "render" AND NOT TARGET swept_render)
    continue()  # built without the renderer
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(sources)
    add_executable(test_${area} ${sources})
    target_link_libraries(test_${area} PRIVATE swept_test_support GTest::gtest_main)
    set(area_environment)
    if(area STREQUAL "render" AND SWEPT_SANITIZE)
      # The renderer's tests run Mesa's llvmpipe threads in the test's own
      # process; LeakSanitizer's tracer crashes stopping them at exit
      # (signal 11 in its StopTheWorld) after the test has passed. Memory
      # errors are still caught; leaks are judged by every other program.
      set(area_environment ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
    endif()
    gtest_discover_tests(test_${area} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${area} ${area_environment})
  endif()
endforeach()
# The writers' tests read the files back with tinygltf and lib3mf.
find_package(TinyGLTF REQUIRED)
target_link_libraries(test_io PRIVATE TinyGLTF::TinyGLTF PkgConfig::LIB3MF)
# The SVG raster oracle (tests/io/svg_raster_test.cpp): librsvg's
# rsvg-convert (librsvg2-bin) draws the SVG corpus, stb_image reads the PNGs.
# Optional like SISL: without them the test is skipped, unless
# SWEPT_REQUIRE_ORACLES makes that an error.
find_program(SWEPT_RSVG_CONVERT rsvg-convert)
if(SWEPT_RSVG_CONVERT AND SWEPT_STB_IMAGE_DIR)
  target_compile_definitions(test_io PRIVATE SWEPT_RSVG_CONVERT="${SWEPT_RSVG_CONVERT}")
elseif(SWEPT_REQUIRE_ORACLES)
  message(FATAL_ERROR "rsvg-convert (librsvg2-bin) and stb_image.h (libstb-dev) are needed by the SVG raster "
    "oracle test: run scripts/setup.sh")
else()
  target_compile_definitions(test_io PRIVATE SWEPT_RSVG_CONVERT="")
  message(STATUS "rsvg-convert (librsvg2-bin) or stb_image.h (libstb-dev) not found: the SVG raster oracle test is skipped")
endif()
# The scene tests also check the parser's private helpers (src/scene/).
target_include_directories(test_scene PRIVATE ${PROJECT_SOURCE_DIR}/src)
# The glyph contour builder is internal to swept_io (src/io/glyph_contour.h).
target_include_directories(test_io PRIVATE ${PROJECT_SOURCE_DIR}/src)
# `swept --version` and version.h against the version project() set.
target_compile_definitions(test_cli PRIVATE SWEPT_PROJECT_VERSION="${PROJECT_VERSION}")
if(TARGET test_view)
  target_link_libraries(test_view PRIVATE swept_view)
endif()
if(TARGET test_render)
  # Golden images: tests/golden/render/*.png; SWEPT_UPDATE_GOLDEN=1 rewrites them.
  target_link_libraries(test_render PRIVATE swept_render)
endif()

# The viewer end to end under a virtual X server (xvfb-run); label viewer.
if(SWEPT_HAVE_VIEWER)
  add_executable(test_viewer viewer/viewer_smoke_test.cpp)
  target_link_libraries(test_viewer PRIVATE swept_test_support swept_render GTest::gtest_main)
  if(SWEPT_SANITIZE)
    # The viewer runs X11, GLX and Mesa code that keeps a few allocations
    # until exit (LeakSanitizer sees them unsymbolized, inside the driver):
    # memory errors are still caught, leaks are not judged in this one test.
    set(viewer_environment ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
  gtest_discover_tests(test_viewer DISCOVERY_TIMEOUT 60 PROPERTIES LABELS viewer TIMEOUT 300 ${viewer_environment})
endif()

# The SISL oracle: swept's B-splines and NURBS, curves and surfaces,
# compared with SISL, a C library used by this test program only (never by
# the library or the CLI).
# Optional like GL: without libsisl-dev these tests are skipped, unless
# SWEPT_REQUIRE_ORACLES (set by scripts/setup.sh) makes that an error.
find_path(SISL_INCLUDE_DIR sisl.h)
find_library(SISL_LIBRARY NAMES sisl)
if(SISL_INCLUDE_DIR AND SISL_LIBRARY)
  add_executable(test_sisl_oracle oracle/sisl_oracle_test.cpp oracle/sisl_surface_oracle_test.cpp
    oracle/sisl_loft_oracle_test.cpp)
  target_include_directories(test_sisl_oracle PRIVATE ${SISL_INCLUDE_DIR})
  target_link_libraries(test_sisl_oracle PRIVATE swept_test_support GTest::gtest_main ${SISL_LIBRARY} m)
  gtest_discover_tests(test_sisl_oracle DISCOVERY_TIMEOUT 60 PROPERTIES LABELS oracle)
elseif(SWEPT_REQUIRE_ORACLES)
  message(FATAL_ERROR "SISL (libsisl-dev) is needed by the oracle tests: run scripts/setup.sh")
else()
  message(STATUS "SISL (libsisl-dev) not found: the SISL oracle tests are skipped")
endif()

# The OpenCASCADE oracle: swept's STEP and IGES files read back by OCCT's
# readers (libocct-data-exchange-dev), used by this test program only.
# Optional like SISL: without OCCT these tests are skipped, unless
# SWEPT_REQUIRE_ORACLES makes that an error. Its headers and toolkits are
# found directly, as bench/ finds them.
include(SweptFindOcct)
swept_find_occt(OCCT_EXCHANGE STEPControl_Reader.hxx TKSTEP TKSTEPBase TKIGES TKXSBase TKBRep TKG3d TKMath TKernel)
if(OCCT_EXCHANGE_FOUND)
  add_executable(test_occt_oracle oracle/occt_oracle_test.cpp)
  # OCCT's headers are not ours to keep warning-free.
  target_include_directories(test_occt_oracle SYSTEM PRIVATE ${OCCT_EXCHANGE_INCLUDE_DIR})
  target_link_libraries(test_occt_oracle PRIVATE swept_test_support GTest::gtest_main ${OCCT_EXCHANGE_LIBRARIES})
  gtest_discover_tests(test_occt_oracle DISCOVERY_TIMEOUT 60 PROPERTIES LABELS oracle)
elseif(SWEPT_REQUIRE_ORACLES)
  message(FATAL_ERROR "OpenCASCADE's data exchange (libocct-data-exchange-dev) is needed by the oracle tests: "
    "run scripts/setup.sh")
else()
  message(STATUS "OpenCASCADE's data exchange (STEPControl_Reader.hxx, TKSTEP) not found: the OCCT oracle tests are skipped")
endif()

# The examples: the library example runs, and every example model checks clean.
add_test(NAME Examples.LibraryTube COMMAND swept-example-tube)
set_tests_properties(Examples.LibraryTube PROPERTIES LABELS examples)
file(GLOB example_models CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.swp)
foreach(model ${example_models})
  get_filename_component(stem ${model} NAME_WE)
  add_test(NAME Examples.Check.${stem} COMMAND swept check -q ${model})
  set_tests_properties(Examples.Check.${stem} PROPERTIES LABELS examples)
endforeach()

# The regressions (tests/regressions/*.swp): every model that fuzzing (or a
# report) found to crash, hang or write a non-finite number, run through the
# fuzz targets' own pipeline (fuzz/model_pipeline.h: parse, build, write to
# memory, measure) and checked against the outcome its header expects
# (error, or finite output). The runner stops a hang at its own time limit;
# TIMEOUT is the backstop. Label regressions.
add_executable(run_regression regressions/run_regression.cpp ${PROJECT_SOURCE_DIR}/fuzz/model_pipeline.cpp)
target_include_directories(run_regression PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
target_link_libraries(run_regression PRIVATE swept_io)
file(GLOB regression_models CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/*.swp)
foreach(model ${regression_models})
  get_filename_component(stem ${model} NAME_WE)
  add_test(NAME Regressions.${stem} COMMAND run_regression ${model})
  set_tests_properties(Regressions.${stem} PROPERTIES LABELS regressions TIMEOUT 60)
endforeach()

# The Python module's tests (tests/python/, pytest), one ctest test a file,
# run by the interpreter the module is built for; label python. They compare
# the bindings with the library's own answers (curve_reference) and the
# command line's files. In the sanitizer build the module is instrumented, so
# the sanitizers' runtime is preloaded into the interpreter; CPython keeps
# its objects to exit by design, so leaks are not judged there.
if(SWEPT_HAVE_PYTHON)
  add_executable(curve_reference python/curve_reference.cpp)
  target_link_libraries(curve_reference PRIVATE swept_io)
  set(python_environment
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
    "PYTHONDONTWRITEBYTECODE=1"
    "SWEPT_CLI=$<TARGET_FILE:swept>"
    "SWEPT_CURVE_REFERENCE=$<TARGET_FILE:curve_reference>"
    "SWEPT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "SWEPT_DEFAULT_DATA_DIR=${SWEPT_DEFAULT_DATA_DIR}")
  if(SWEPT_SANITIZE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan_runtime
      OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE ubsan_runtime
      OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND python_environment "LD_PRELOAD=${asan_runtime}:${ubsan_runtime}"
      "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1" "SWEPT_PYTHON_SANITIZED=1")
  endif()
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test_file ${python_tests})
    get_filename_component(stem ${test_file} NAME_WE)
    add_test(NAME Python.${stem}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(Python.${stem} PROPERTIES LABELS python ENVIRONMENT "${python_environment}" TIMEOUT 600)
  endforeach()
endif()

# The package: install into a prefix inside this build tree (emptied first),
# then build examples/consumer against it, once with find_package(swept)
# and once with pkg-config, and run both. Label install.
if(SWEPT_INSTALL)
  find_package(PkgConfig QUIET)
  set(install_test_dir ${PROJECT_BINARY_DIR}/install-test)
  set(install_test_args
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${install_test_dir}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/examples/consumer
    -DPROJECT_DIR=${PROJECT_SOURCE_DIR}
    -DEXPECTED_VERSION=${PROJECT_VERSION}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DCXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
    -DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}
    -DDOCDIR=${CMAKE_INSTALL_DOCDIR}
    -DBINDIR=${CMAKE_INSTALL_BINDIR}
    # An instrumented library needs an instrumented program: the consumer is
    # built with the same sanitizer flags.
    -DSANITIZE=${SWEPT_SANITIZE}
    -DPKG_CONFIG=${PKG_CONFIG_EXECUTABLE})
  set(install_test_script ${CMAKE_CURRENT_SOURCE_DIR}/install/install_consume_test.cmake)
  add_test(NAME Install.IntoPrefix COMMAND ${CMAKE_COMMAND} ${install_test_args} -DSTEP=install -P ${install_test_script})
  add_test(NAME Install.ConsumeWithCMake COMMAND ${CMAKE_COMMAND} ${install_test_args} -DSTEP=cmake -P ${install_test_script})
  set_tests_properties(Install.IntoPrefix PROPERTIES FIXTURES_SETUP swept_installed LABELS install)
  set_tests_properties(Install.ConsumeWithCMake PROPERTIES FIXTURES_REQUIRED swept_installed LABELS install)
  if(SWEPT_HAVE_PYTHON)
    add_test(NAME Install.PythonModule COMMAND ${CMAKE_COMMAND} ${install_test_args} -DSTEP=python
      -DPYTHON=${Python3_EXECUTABLE} -DPYTHON_SITE=${SWEPT_PYTHON_INSTALL_DIR} -P ${install_test_script})
    set_tests_properties(Install.PythonModule PROPERTIES FIXTURES_REQUIRED swept_installed LABELS install)
    if(SWEPT_SANITIZE)
      set_tests_properties(Install.PythonModule PROPERTIES ENVIRONMENT "${python_environment}")
    endif()
  endif()
  if(PKG_CONFIG_EXECUTABLE)
    add_test(NAME Install.ConsumeWithPkgConfig
      COMMAND ${CMAKE_COMMAND} ${install_test_args} -DSTEP=pkg-config -P ${install_test_script})
    set_tests_properties(Install.ConsumeWithPkgConfig PROPERTIES FIXTURES_REQUIRED swept_installed LABELS install)
  else()
    message(STATUS "pkg-config not found: Install.ConsumeWithPkgConfig is skipped")
  endif()
endif()

# The layer order of the includes (scripts/check_layers.sh), and that the
# check does catch violations planted in a scratch tree.
add_test(NAME Layers.IncludeOrder COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_layers.sh ${PROJECT_SOURCE_DIR})
add_test(NAME Layers.CatchesPlantedViolations COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_layers.sh --self-test)
set_tests_properties(Layers.IncludeOrder Layers.CatchesPlantedViolations PROPERTIES LABELS layers)

# The front door: swept/swept.h alone compiles and is enough against
# swept_core (nothing of swept_io linked), swept/io.h alone against swept_io;
# and the umbrella headers and the example of docs/library.md stay whole.
add_executable(test_front_door_core front_door/swept_h_test.cpp)
target_link_libraries(test_front_door_core PRIVATE swept_core GTest::gtest_main)
gtest_discover_tests(test_front_door_core DISCOVERY_TIMEOUT 60 PROPERTIES LABELS front_door)
add_executable(test_front_door_io front_door/io_h_test.cpp)
target_link_libraries(test_front_door_io PRIVATE swept_io GTest::gtest_main)
gtest_discover_tests(test_front_door_io DISCOVERY_TIMEOUT 60 PROPERTIES LABELS front_door)
add_test(NAME FrontDoor.UmbrellaHeadersAndLibraryDoc
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/support/check_front_door.cmake)
set_tests_properties(FrontDoor.UmbrellaHeadersAndLibraryDoc PROPERTIES LABELS front_door)

# The interoperability tests (tests/interop/): swept's mesh files read back
# by three.js's loaders, glTF-Validator and manifold-3d under node. Label
# interop; skipped without node and tests/interop/node_modules.
add_subdirectory(interop)

