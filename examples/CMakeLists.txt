# The library's examples: small programs over the public headers, linked as
# any program using swept links it. The tests build and run them
# (tests/CMakeLists.txt).
cmake_language(DEFER CALL swept_directory_warnings)

# The library example shown in README.md.
add_executable(swept-example-tube tube.cpp)
target_link_libraries(swept-example-tube PRIVATE swept_io)
