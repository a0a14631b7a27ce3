# The library's examples: small programs over the public headers, linked as
# any program using swept links it (swept::core, swept::io, ...). The tests
# build and run them (tests/CMakeLists.txt). examples/consumer is not built
# here: it is a project of its own, built against an installed swept by the
# install test.
cmake_language(DEFER CALL swept_directory_warnings)

# The library example shown in README.md.
add_executable(swept-example-tube tube.cpp)
target_link_libraries(swept-example-tube PRIVATE swept::io)
