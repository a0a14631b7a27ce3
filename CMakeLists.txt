cmake_minimum_required(VERSION 3.20)
project(swept VERSION 0.1.0 DESCRIPTION "Parametric curves and the surfaces swept from them" LANGUAGES CXX)

# Tests, benchmarks, examples and install rules are on by default only when
# swept is the project being built, not when another project adds it with
# add_subdirectory() or FetchContent (PROJECT_IS_TOP_LEVEL needs CMake 3.21).
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(SWEPT_TOP_LEVEL ON)
else()
  set(SWEPT_TOP_LEVEL OFF)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(SWEPT_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SWEPT_BUILD_TESTS "Build the test suite" ${SWEPT_TOP_LEVEL})
option(SWEPT_BUILD_BENCH "Build the benchmarks" ${SWEPT_TOP_LEVEL})
option(SWEPT_BUILD_EXAMPLES "Build the library examples (always built with the tests, which run them)" ${SWEPT_TOP_LEVEL})
option(SWEPT_INSTALL "Generate the install rules and the CMake and pkg-config packages" ${SWEPT_TOP_LEVEL})
option(SWEPT_WERROR "Treat warnings as errors" OFF)
option(SWEPT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# libFuzzer targets (fuzz/, docs/fuzzing.md); clang only.
option(SWEPT_FUZZ "Build the libFuzzer targets of fuzz/ (needs clang)" OFF)
# The oracles (SISL for the tests, cairo for a benchmark) are other people's
# answers to the same questions; without them those tests and benchmarks are
# skipped. scripts/setup.sh installs them and sets this, so there a missing
# one is an error.
option(SWEPT_REQUIRE_ORACLES "Fail unless the test and benchmark oracles (SISL, cairo) are found" OFF)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(SweptWarnings)  # swept_target_warnings(): our warnings, PRIVATE to our targets
# A whole-build mode: every object of this build, the tests included, is
# instrumented. Directory flags, so never part of an exported target.
if(SWEPT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm REQUIRED)
find_package(CLI11 REQUIRED)

# The Python module (python/, docs/python.md): ON requires pybind11 and
# NumPy (scripts/setup.sh sets it, with Debian's interpreter), AUTO builds it
# where they are found, OFF never. The libraries are then position-independent
# code, since the module links them into a shared object.
set(SWEPT_BUILD_PYTHON AUTO CACHE STRING "Build the Python module: ON, OFF or AUTO (when pybind11 and NumPy are found)")
set_property(CACHE SWEPT_BUILD_PYTHON PROPERTY STRINGS ON OFF AUTO)
set(SWEPT_HAVE_PYTHON OFF)
if(NOT SWEPT_BUILD_PYTHON STREQUAL "OFF")
  find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
  if(Python3_FOUND AND Python3_NumPy_FOUND)
    find_package(pybind11 CONFIG)
  endif()
  if(Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND)
    set(SWEPT_HAVE_PYTHON ON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  elseif(SWEPT_BUILD_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "the Python module needs Python 3 with its development files, NumPy and pybind11 "
      "(python3-dev, python3-numpy, pybind11-dev: run scripts/setup.sh), found for ${Python3_EXECUTABLE}")
  else()
    message(STATUS "the Python module is not built: pybind11 or NumPy not found")
  endif()
endif()

# include/swept/version.h, generated into the build tree and installed with
# the other public headers.
set(SWEPT_GENERATED_INCLUDE_DIR ${PROJECT_BINARY_DIR}/include)
configure_file(cmake/version.h.in ${SWEPT_GENERATED_INCLUDE_DIR}/swept/version.h @ONLY)

# Static libraries by default; BUILD_SHARED_LIBS=ON builds shared ones, with
# every symbol visible (the headers have no export macros) and a SONAME that
# changes with the minor version while the major one is 0.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(SWEPT_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
else()
  set(SWEPT_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()
# swept_library(TARGET NAME): what every library shares: its name in the
# package, swept::NAME (also an alias in this build), the library version,
# and the project's warnings.
function(swept_library target name)
  add_library(swept::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} VERSION ${PROJECT_VERSION} SOVERSION ${SWEPT_SOVERSION})
  swept_target_warnings(${target})
endfunction()

# swept_core: math, curves, sampling, frames, surfaces, meshes. The standard
# library, glm, and GLU's tessellator for the caps (libglu1-mesa-dev; it needs
# no GL context). One folder per layer; every .cpp in it belongs to the library.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GLU REQUIRED IMPORTED_TARGET glu)
file(GLOB swept_core_sources CONFIGURE_DEPENDS
  src/math/*.cpp src/curve/*.cpp src/sampling/*.cpp src/frame/*.cpp src/surface/*.cpp src/mesh/*.cpp)
add_library(swept_core ${swept_core_sources})
swept_library(swept_core core)
target_include_directories(swept_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${SWEPT_GENERATED_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(swept_core PUBLIC cxx_std_17)
# Threads: the builders split large meshes across the cores (math/parallel.h).
find_package(Threads REQUIRED)
target_link_libraries(swept_core PUBLIC glm::glm PRIVATE PkgConfig::GLU Threads::Threads)
# The batch kernels (curve/batch.h) are vectorized with Highway (libhwy-dev),
# compiled for each x86 instruction set and picked at run time; it stays out
# of the public headers. src/ is on the path for HWY_TARGET_INCLUDE, and the
# kernel is compiled without FMA contraction, so that it is bit-identical to
# the scalar code.
pkg_check_modules(HWY REQUIRED IMPORTED_TARGET libhwy)
target_link_libraries(swept_core PRIVATE PkgConfig::HWY)
target_include_directories(swept_core PRIVATE ${PROJECT_SOURCE_DIR}/src)
set_source_files_properties(src/curve/batch_simd.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

# swept_io: the SWP model, its parser and formatter, building, and file writers.
file(GLOB swept_io_sources CONFIGURE_DEPENDS src/scene/*.cpp src/io/*.cpp)
add_library(swept_io ${swept_io_sources})
swept_library(swept_io io)
target_link_libraries(swept_io PUBLIC swept_core)
# The writers: glTF's JSON through nlohmann::json, 3MF through the 3MF
# Consortium's lib3mf; the binary writers format and write on every thread
# (src/io/block_writer.h).
find_package(nlohmann_json REQUIRED)
pkg_check_modules(LIB3MF REQUIRED IMPORTED_TARGET lib3MF)
target_link_libraries(swept_io PRIVATE nlohmann_json::nlohmann_json PkgConfig::LIB3MF Threads::Threads)
# Text as outlines (io/font.h): fontconfig finds the font, HarfBuzz
# shapes the text, FreeType reads the glyphs' contours.
pkg_check_modules(FONTS REQUIRED IMPORTED_TARGET freetype2 harfbuzz fontconfig)
target_link_libraries(swept_io PRIVATE PkgConfig::FONTS)
# The SVG reader (io/svg_read.h): the XML through tinyxml2 (libtinyxml2-dev);
# the path grammar is swept's own.
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
target_link_libraries(swept_io PRIVATE PkgConfig::TINYXML2)

# swept_view: what the renderer and the viewer share that needs no GL (the
# camera, picking, editing); tested without a display.
file(GLOB swept_view_sources CONFIGURE_DEPENDS src/view/*.cpp)
add_library(swept_view ${swept_view_sources})
swept_library(swept_view view)
target_link_libraries(swept_view PUBLIC swept_io)

# swept_render: the OpenGL 3.3 core renderer and headless EGL rendering to PNG
# (libepoxy, EGL, stb). Optional: without these packages the library, the
# command line (less `swept render`) and their tests still build.
option(SWEPT_BUILD_RENDER "Build the OpenGL renderer (needs libepoxy and EGL)" ON)
# scripts/setup.sh installs every package, so there a missing one is an error
# rather than a quietly smaller build.
option(SWEPT_REQUIRE_GL "Fail unless the renderer and the viewer can be built" OFF)
if(SWEPT_BUILD_RENDER)
  find_package(PkgConfig)
  if(PkgConfig_FOUND)
    pkg_check_modules(EPOXY IMPORTED_TARGET epoxy)
    pkg_check_modules(EGL IMPORTED_TARGET egl)
  endif()
  find_path(STB_IMAGE_WRITE_DIR stb_image_write.h PATH_SUFFIXES stb)
  if(EPOXY_FOUND AND EGL_FOUND AND STB_IMAGE_WRITE_DIR)
    file(GLOB swept_render_sources CONFIGURE_DEPENDS src/render/*.cpp)
    add_library(swept_render ${swept_render_sources})
    swept_library(swept_render render)
    target_link_libraries(swept_render PUBLIC swept_view PRIVATE PkgConfig::EPOXY PkgConfig::EGL)
    target_include_directories(swept_render SYSTEM PRIVATE ${STB_IMAGE_WRITE_DIR})
  else()
    set(why "swept_render not built: libepoxy, EGL or stb_image_write.h not found")
    if(SWEPT_REQUIRE_GL)
      message(FATAL_ERROR "${why} (run scripts/setup.sh)")
    endif()
    message(STATUS "${why}")
  endif()
endif()

# The built-in demo model, compiled into the program from examples/demo.swp.
set(SWEPT_GENERATED ${PROJECT_BINARY_DIR}/generated)
file(READ ${PROJECT_SOURCE_DIR}/examples/demo.swp SWEPT_DEMO_MODEL)
configure_file(apps/swept/demo_model.h.in ${SWEPT_GENERATED}/demo_model.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/demo.swp)

# Every apps/swept/*.cpp (a file per subcommand and the helpers they
# share); the viewer's files, in apps/swept/viewer/, are added below.
file(GLOB swept_app_sources CONFIGURE_DEPENDS apps/swept/*.cpp)
add_executable(swept ${swept_app_sources})
# The sanitizer build checks the program's glue for memory errors, which
# optimization does not help find; at -O2 with the sanitizers, CLI11's
# header-only code makes each of these files take about four times as long
# to compile as at -O0 (about 57 s against 14 s a file).
if(SWEPT_SANITIZE)
  set_source_files_properties(${swept_app_sources} PROPERTIES COMPILE_OPTIONS -O0)
endif()
target_include_directories(swept PRIVATE ${SWEPT_GENERATED} apps/swept)
target_link_libraries(swept PRIVATE swept_io CLI11::CLI11)
if(TARGET swept_render)
  target_link_libraries(swept PRIVATE swept_render)
  target_compile_definitions(swept PRIVATE SWEPT_HAVE_RENDER=1)
endif()

# The viewer (`swept view`): GLFW and Dear ImGui over swept_render. Dear
# ImGui's GLFW and OpenGL 3 backends ship as sources; they are compiled here
# with their own warnings relaxed, loading GL through libepoxy.
option(SWEPT_BUILD_VIEWER "Build the interactive viewer (needs GLFW and Dear ImGui)" ON)
set(SWEPT_HAVE_VIEWER OFF)
if(SWEPT_BUILD_VIEWER AND TARGET swept_render)
  pkg_check_modules(GLFW3 IMPORTED_TARGET glfw3)
  pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
  find_path(IMGUI_BACKEND_SOURCES imgui_impl_glfw.cpp
    PATHS /usr/share/doc/libimgui-dev/examples/backends ${IMGUI_BACKENDS_DIR} NO_DEFAULT_PATH)
  find_path(IMGUI_BACKEND_HEADERS imgui_impl_glfw.h PATH_SUFFIXES imgui/backends)
  if(GLFW3_FOUND AND IMGUI_FOUND AND IMGUI_BACKEND_SOURCES AND IMGUI_BACKEND_HEADERS)
    add_library(swept_imgui_backends STATIC
      ${IMGUI_BACKEND_SOURCES}/imgui_impl_glfw.cpp ${IMGUI_BACKEND_SOURCES}/imgui_impl_opengl3.cpp)
    target_link_libraries(swept_imgui_backends PUBLIC PkgConfig::IMGUI PkgConfig::GLFW3 PkgConfig::EPOXY)
    target_include_directories(swept_imgui_backends SYSTEM PUBLIC ${IMGUI_INCLUDE_DIRS} ${IMGUI_BACKEND_HEADERS})
    target_compile_definitions(swept_imgui_backends PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
    target_compile_options(swept_imgui_backends PRIVATE -w -include epoxy/gl.h)
    target_sources(swept PRIVATE apps/swept/viewer/viewer.cpp)
    target_link_libraries(swept PRIVATE swept_imgui_backends)
    set(SWEPT_HAVE_VIEWER ON)
  else()
    message(STATUS "swept view not built: GLFW, Dear ImGui or its backend sources not found")
  endif()
endif()
if(NOT SWEPT_HAVE_VIEWER)
  if(SWEPT_REQUIRE_GL)
    message(FATAL_ERROR "swept view cannot be built: GLFW, Dear ImGui or its backend sources not found "
      "(run scripts/setup.sh)")
  endif()
  target_sources(swept PRIVATE apps/swept/viewer/viewer_unavailable.cpp)
endif()

# The program, like the libraries, with the project's warnings; with shared
# libraries an installed swept finds them through a relative RPATH.
swept_target_warnings(swept)
if(BUILD_SHARED_LIBS)
  file(RELATIVE_PATH swept_bin_to_lib ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
  set_target_properties(swept PROPERTIES INSTALL_RPATH "$ORIGIN/${swept_bin_to_lib}")
endif()

if(SWEPT_HAVE_PYTHON)
  add_subdirectory(python)
endif()

# Its shell completions and man page, generated by running it (and installed).
include(SweptShellFiles)

if(SWEPT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SWEPT_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
      "configure with -DCMAKE_CXX_COMPILER=clang++-14 (scripts/fuzz.sh does)")
  endif()
  add_subdirectory(fuzz)
endif()

if(SWEPT_BUILD_TESTS)
  enable_testing()
endif()
# The library's examples (examples/CMakeLists.txt), which the tests run.
if(SWEPT_BUILD_EXAMPLES OR SWEPT_BUILD_TESTS)
  add_subdirectory(examples)
endif()
if(SWEPT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(SWEPT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SWEPT_INSTALL)
  include(SweptInstall)
endif()
