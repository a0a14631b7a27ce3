# Benchmarks: see bench/README.md.
#
#   swept-peers   the workloads W1-W5 of ../shared/bench/WORKLOADS.md, run through
#                 the library and printed as the peer harness's RESULT/CHECK lines
#   swept-bench   Google Benchmark microbenchmarks of the same operations at
#                 small sizes
#   swept-python-batch  the C++ figures of python_peers.py: W1 through
#                 evaluateBatch and W3 through an SWP model, as the Python
#                 module runs them
#   swept-render-bench  headless rendering: a wineglass edit frame, and
#                 meshes of up to 10 million triangles
#   swept-view-bench  the viewer's drag step on a wineglass-like model
#   swept-flatten-peers  workload W6 (cubic flattening): swept and cairo in one
#                 run; cairo is linked into this program only, never into the
#                 library
#   swept-surface-overhead  caps and tolerance tessellation over the
#                 uncapped uniform mesh of about the same size, in one run
#   swept-memory  bytes a triangle of each surface kind, and the peak memory
#                 of `swept build` on the W3 model at four sizes
#   swept-text-peers  a page of 10,000 DejaVu Sans glyphs to a capped,
#                 extruded, checked mesh: swept and OpenSCAD's
#                 linear_extrude(text()) (the openscad program, when
#                 installed) in one run
#   swept-patch-peers  the patch workloads P1 (Utah teapot) and P2 (a
#                 1000 x 1000 B-spline grid): swept and OpenCASCADE in one
#                 run; OCCT is linked into this program only
#
# All are built with the project's flags (Release: -O3, no -march), so that
# what users run works on any x86-64. SWEPT_BENCH_X86_64_V2 adds a copy of
# swept-peers whose library code is compiled for x86-64-v2, the target the
# peers' C++ drivers were built for.

# The project's warnings on every program defined here.
cmake_language(DEFER CALL swept_directory_warnings)

find_package(benchmark REQUIRED)
find_package(tinyobjloader REQUIRED)

# The workload data files live beside the checkout, in ../shared/bench/data;
# SWEPT_BENCH_DATA overrides this at run time.
get_filename_component(SWEPT_BENCH_DEFAULT_DATA "${PROJECT_SOURCE_DIR}/../shared/bench/data" ABSOLUTE)

add_executable(swept-peers swept_peers.cpp)
target_link_libraries(swept-peers PRIVATE swept_io tinyobjloader::tinyobjloader)
target_compile_definitions(swept-peers PRIVATE SWEPT_BENCH_DEFAULT_DATA="${SWEPT_BENCH_DEFAULT_DATA}")

# swept-python-batch: the C++ side of bench/python_peers.py (W1 through
# evaluateBatch, the call Curve.evaluate makes, and W3 through the SWP model
# text that swept.Model.parse builds), so that the Python module's figures
# can be put beside the library's in one run.
add_executable(swept-python-batch python_batch.cpp)
target_link_libraries(swept-python-batch PRIVATE swept_io)
target_compile_definitions(swept-python-batch PRIVATE SWEPT_BENCH_DEFAULT_DATA="${SWEPT_BENCH_DEFAULT_DATA}")

add_executable(swept-bench bench_core.cpp)
target_link_libraries(swept-bench PRIVATE swept_io benchmark::benchmark)

# swept-render-bench: headless rendering (see render_bench.cpp), when the
# renderer is built.
if(TARGET swept_render)
  get_filename_component(SWEPT_BENCH_REFERENCE_DIR "${PROJECT_SOURCE_DIR}/../shared/reference/mit6837" ABSOLUTE)
  pkg_check_modules(EPOXY_BENCH IMPORTED_TARGET epoxy)
  add_executable(swept-render-bench render_bench.cpp)
  target_link_libraries(swept-render-bench PRIVATE swept_render PkgConfig::EPOXY_BENCH benchmark::benchmark)
  target_compile_definitions(swept-render-bench PRIVATE SWEPT_BENCH_REFERENCE_DIR="${SWEPT_BENCH_REFERENCE_DIR}")
endif()

# swept-view-bench: the viewer's drag step (see view_bench.cpp).
if(TARGET swept_render)
  pkg_check_modules(EPOXY_VIEW_BENCH IMPORTED_TARGET epoxy)
  add_executable(swept-view-bench view_bench.cpp)
  target_link_libraries(swept-view-bench PRIVATE swept_render PkgConfig::EPOXY_VIEW_BENCH benchmark::benchmark)
endif()

# The cairo oracle is optional like GL: without it swept-flatten-peers is not
# built, unless SWEPT_REQUIRE_ORACLES (set by scripts/setup.sh) makes that an
# error.
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(CAIRO IMPORTED_TARGET cairo)
endif()
if(CAIRO_FOUND)
  add_executable(swept-flatten-peers flatten_peers.cpp)
  target_link_libraries(swept-flatten-peers PRIVATE swept_core PkgConfig::CAIRO)
  target_compile_definitions(swept-flatten-peers PRIVATE SWEPT_BENCH_DEFAULT_DATA="${SWEPT_BENCH_DEFAULT_DATA}")
elseif(SWEPT_REQUIRE_ORACLES)
  message(FATAL_ERROR "cairo (libcairo2-dev) is needed by swept-flatten-peers: run scripts/setup.sh")
else()
  message(STATUS "cairo not found (pkg-config cairo): swept-flatten-peers is not built")
endif()

# The OpenCASCADE oracle (libocct-foundation-dev, libocct-modeling-data-dev)
# is optional like cairo: without it swept-patch-peers is not built, unless
# SWEPT_REQUIRE_ORACLES makes that an error. Its headers and the four
# toolkits the program uses are found directly (OCCT's CMake package wants
# every installed module's targets).
include(SweptFindOcct)
swept_find_occt(OCCT Geom_BSplineSurface.hxx TKGeomBase TKG3d TKMath TKernel)
get_filename_component(SWEPT_BENCH_DEFAULT_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
if(OCCT_FOUND)
  add_executable(swept-patch-peers patch_peers.cpp)
  # OCCT's headers are not ours to keep warning-free.
  target_include_directories(swept-patch-peers SYSTEM PRIVATE ${OCCT_INCLUDE_DIR})
  target_link_libraries(swept-patch-peers PRIVATE swept_io ${OCCT_LIBRARIES})
  target_compile_definitions(swept-patch-peers PRIVATE SWEPT_BENCH_DEFAULT_DATA_DIR="${SWEPT_BENCH_DEFAULT_DATA_DIR}")
elseif(SWEPT_REQUIRE_ORACLES)
  message(FATAL_ERROR "OpenCASCADE (libocct-foundation-dev, libocct-modeling-data-dev) is needed by swept-patch-peers: run scripts/setup.sh")
else()
  message(STATUS "OpenCASCADE not found (Geom_BSplineSurface.hxx, TKG3d): swept-patch-peers is not built")
endif()

# swept-peers runs OCCT (GeomAdaptor_Curve::D1) and SISL (s1221) in W1 and W2
# when they are found: rows of their own, the `occt` one the reference of
# every vs_occt ratio. Without them those rows are left out, unless
# SWEPT_REQUIRE_ORACLES makes that an error.
if(OCCT_FOUND)
  target_include_directories(swept-peers SYSTEM PRIVATE ${OCCT_INCLUDE_DIR})
  target_link_libraries(swept-peers PRIVATE ${OCCT_LIBRARIES})
  target_compile_definitions(swept-peers PRIVATE SWEPT_BENCH_HAVE_OCCT=1)
endif()
find_path(SISL_INCLUDE_DIR sisl.h)
find_library(SISL_LIBRARY NAMES sisl)
if(SISL_INCLUDE_DIR AND SISL_LIBRARY)
  target_include_directories(swept-peers SYSTEM PRIVATE ${SISL_INCLUDE_DIR})
  target_link_libraries(swept-peers PRIVATE ${SISL_LIBRARY} m)
  target_compile_definitions(swept-peers PRIVATE SWEPT_BENCH_HAVE_SISL=1)
elseif(SWEPT_REQUIRE_ORACLES)
  message(FATAL_ERROR "SISL (libsisl-dev) is needed by swept-peers' W1/W2 rows: run scripts/setup.sh")
else()
  message(STATUS "SISL (libsisl-dev) not found: swept-peers has no sisl rows")
endif()

# swept-surface-overhead: caps and tolerance tessellation against the
# uniform, uncapped mesh of about as many triangles, in one run.
add_executable(swept-surface-overhead surface_overhead.cpp)
target_link_libraries(swept-surface-overhead PRIVATE swept_io)
target_compile_definitions(swept-surface-overhead PRIVATE SWEPT_BENCH_DEFAULT_DATA_DIR="${SWEPT_BENCH_DEFAULT_DATA_DIR}")

# swept-memory: bytes a triangle of each surface kind, and the peak memory of
# the swept program building the W3 model at four sizes (run as a child).
add_executable(swept-memory memory_bench.cpp)
target_link_libraries(swept-memory PRIVATE swept_io)
target_compile_definitions(swept-memory PRIVATE SWEPT_BENCH_DEFAULT_DATA="${SWEPT_BENCH_DEFAULT_DATA}"
  SWEPT_BENCH_DEFAULT_DATA_DIR="${SWEPT_BENCH_DEFAULT_DATA_DIR}" SWEPT_CLI_PATH="$<TARGET_FILE:swept>")
add_dependencies(swept-memory swept)

# swept-text-peers: text to a solid, against OpenSCAD run as a program (found
# on PATH at run time; without it only swept's rows are printed). It reads
# the font's cmap with FreeType and classes characters with HarfBuzz itself,
# so it is built where those (the library's font requirements) are found.
if(TARGET PkgConfig::FONTS)
  add_executable(swept-text-peers text_peers.cpp)
  target_link_libraries(swept-text-peers PRIVATE swept_io PkgConfig::FONTS)
else()
  message(STATUS "fontconfig, freetype2 or harfbuzz not found: swept-text-peers is not built")
endif()

option(SWEPT_BENCH_X86_64_V2
  "Also build swept-peers-x86-64-v2: swept-peers with its own copy of the library compiled with -march=x86-64-v2 (the peers' target; bench only)"
  OFF)
if(SWEPT_BENCH_X86_64_V2)
  # The sources of swept_core plus the swept_io files the workloads use,
  # compiled again for x86-64-v2 (SSE4.2, POPCNT; no AVX, no FMA). The
  # library targets themselves are left as they are.
  get_target_property(core_sources swept_core SOURCES)
  set(v2_sources)
  foreach(source IN LISTS core_sources ITEMS src/io/obj.cpp src/io/atomic_file.cpp
      src/io/output_set.cpp src/io/output_target.cpp src/io/temporary_files.cpp src/io/fd_output.cpp
      src/io/printable.cpp src/io/file_names.cpp)
    if(IS_ABSOLUTE "${source}")
      list(APPEND v2_sources "${source}")
    else()
      list(APPEND v2_sources "${PROJECT_SOURCE_DIR}/${source}")
    endif()
  endforeach()
  add_library(swept_bench_core_x86_64_v2 STATIC ${v2_sources})
  target_include_directories(swept_bench_core_x86_64_v2 PUBLIC ${PROJECT_SOURCE_DIR}/include
    ${SWEPT_GENERATED_INCLUDE_DIR})
  target_link_libraries(swept_bench_core_x86_64_v2 PUBLIC glm::glm PRIVATE PkgConfig::HWY)
  target_compile_options(swept_bench_core_x86_64_v2 PUBLIC -march=x86-64-v2)
  # The batch kernel, as in swept_core: src/ for HWY_TARGET_INCLUDE, no FMA
  # contraction.
  target_include_directories(swept_bench_core_x86_64_v2 PRIVATE ${PROJECT_SOURCE_DIR}/src)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/src/curve/batch_simd.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

  add_executable(swept-peers-x86-64-v2 swept_peers.cpp)
  target_link_libraries(swept-peers-x86-64-v2 PRIVATE swept_bench_core_x86_64_v2 tinyobjloader::tinyobjloader)
  target_compile_definitions(swept-peers-x86-64-v2 PRIVATE
    SWEPT_BENCH_DEFAULT_DATA="${SWEPT_BENCH_DEFAULT_DATA}"
    SWEPT_BENCH_PEER_SUFFIX="-x86-64-v2")
endif()

# A smoke test: the workloads at PEERS_QUICK sizes run and pass their own
# checks (no timing is judged).
if(SWEPT_BUILD_TESTS AND EXISTS "${SWEPT_BENCH_DEFAULT_DATA}/w1_bspline_ctrl.txt")
  add_test(NAME Bench.PeersQuickChecks COMMAND swept-peers)
  set_tests_properties(Bench.PeersQuickChecks PROPERTIES ENVIRONMENT "PEERS_QUICK=1" LABELS bench)
endif()
# W6 at PEERS_QUICK size: swept leaves no curve over the tolerance (the
# program's exit status says so).
if(SWEPT_BUILD_TESTS AND CAIRO_FOUND AND EXISTS "${SWEPT_BENCH_DEFAULT_DATA}/w6_cubics.txt")
  add_test(NAME Bench.FlattenPeersQuickChecks COMMAND swept-flatten-peers)
  set_tests_properties(Bench.FlattenPeersQuickChecks PROPERTIES ENVIRONMENT "PEERS_QUICK=1" LABELS bench)
endif()
# P1/P2 at PEERS_QUICK size: swept's mesh and grid agree with OCCT at the
# checked samples (the program's exit status says so).
if(SWEPT_BUILD_TESTS AND OCCT_FOUND AND EXISTS "${SWEPT_BENCH_DEFAULT_DATA_DIR}/teapot.bpt")
  add_test(NAME Bench.PatchPeersQuickChecks COMMAND swept-patch-peers)
  set_tests_properties(Bench.PatchPeersQuickChecks PROPERTIES ENVIRONMENT "PEERS_QUICK=1" LABELS bench)
endif()
