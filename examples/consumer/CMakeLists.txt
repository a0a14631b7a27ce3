# A program that uses swept as an installed package:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<where swept is installed>
#   cmake --build build-consumer && ./build-consumer/swept-consumer
# The tests build it against a fresh install (tests/install/).
cmake_minimum_required(VERSION 3.20)
project(swept-consumer LANGUAGES CXX)

find_package(swept REQUIRED)
message(STATUS "swept ${swept_VERSION} in ${swept_DIR}")

add_executable(swept-consumer main.cpp)
target_link_libraries(swept-consumer PRIVATE swept::io swept::core)
