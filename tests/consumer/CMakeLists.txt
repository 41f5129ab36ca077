# A program outside the project that uses jointload as a library: built by the install_consumer
# test (tests/install_consumer.cmake) against an installed tree, the way a user's project would:
#   cmake -S tests/consumer -B consumer-build -DCMAKE_PREFIX_PATH=<jointload's install prefix>
cmake_minimum_required(VERSION 3.18)
project(jointload_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(jointload 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE jointload::jointload)
