# The library's examples: small programs over the public headers, linked as
# any program using swept links it (swept::core, swept::io, ...). The tests
# build and run them (tests/CMakeLists.txt). examples/consumer is not built
# here: it is a project of its own, built against an installed swept by the
# install test.
cmake_language(DEFER CALL swept_directory_warnings)

# The library example shown in README.md.
add_executable(swept-example-tube tube.cpp)
target_link_libraries(swept-example-tube PRIVATE swept::io)

# The library examples of docs/library.md: each a small program, built here
# and run by the tests, which check its exit status and what it prints.
#
#   swept-example-lathe         a vase profile revolved into a watertight OBJ
#   swept-example-nurbs-circle  the exact NURBS circle and its radius error
#   swept-example-flatten-svg   a cubic flattened within a tolerance, as SVG
#   swept-example-parse-model   SWP text parsed, one surface built by name
#
# The core examples link swept_core only (through swept/swept.h); those that
# read models or write files link swept_io (swept/io.h).
add_executable(swept-example-lathe lathe.cpp)
target_link_libraries(swept-example-lathe PRIVATE swept::io)
add_executable(swept-example-nurbs-circle nurbs_circle.cpp)
target_link_libraries(swept-example-nurbs-circle PRIVATE swept::core)
add_executable(swept-example-flatten-svg flatten_svg.cpp)
target_link_libraries(swept-example-flatten-svg PRIVATE swept::core)
add_executable(swept-example-parse-model parse_model.cpp)
target_link_libraries(swept-example-parse-model PRIVATE swept::io)

if(SWEPT_BUILD_TESTS)
  set(swept_run_example ${PROJECT_SOURCE_DIR}/tests/support/run_example.cmake)
  set(swept_example_obj ${PROJECT_BINARY_DIR}/examples/lathe-vase.obj)
  file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/examples)
  add_test(NAME Examples.Lathe COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:swept-example-lathe>
    -DARG=${swept_example_obj} "-DSTDOUT_REGEX=^65 profile samples, 3026 vertices, 6048 triangles, watertight\n$"
    -DFILE=${swept_example_obj} "-DFILE_REGEX=^o vase\nv "
    -P ${swept_run_example})
  add_test(NAME Examples.NurbsCircle COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:swept-example-nurbs-circle>
    "-DSTDOUT_REGEX=9 control points, max radius error [0-9.]+e-1[5-7]\ncubic Bezier quarters: max radius error 2.73e-04\nNURBS circle: arc length 18.849555921539, relative error [0-9.]+e-1[3-7]\n$" -P ${swept_run_example})
  add_test(NAME Examples.FlattenSvg COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:swept-example-flatten-svg>
    "-DSTDOUT_REGEX=^<svg [^\n]*>\n<path d=\"M0.0000 0.0000( L-?[0-9]+.[0-9]+ -?[0-9]+.[0-9]+)+\" [^\n]*/>\n</svg>\n$"
    "-DSTDERR_REGEX=^26 segments, max distance 0.0[0-9]+ within tolerance 0.1\n$" -P ${swept_run_example})
  add_test(NAME Examples.ParseModel COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:swept-example-parse-model>
    "-DSTDOUT_REGEX=^torus: 512 vertices, 1024 triangles, watertight\nbroken.swp:[0-9]+:[0-9]+: error: " -P ${swept_run_example})
  set_tests_properties(Examples.Lathe Examples.NurbsCircle Examples.FlattenSvg Examples.ParseModel
    PROPERTIES LABELS examples)
endif()
