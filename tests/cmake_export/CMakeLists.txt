# A consumer project: proves that an installed homotopath is usable with
# find_package(homotopath). Built by the cmake_export test in tests/CMakeLists.txt.
cmake_minimum_required(VERSION 3.16)
project(homotopath_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(homotopath 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE homotopath::homotopath homotopath::io)
