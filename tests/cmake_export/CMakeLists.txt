# A consumer project: proves that an installed homotopath is usable with
# find_package(homotopath). Built by the cmake_export test in tests/CMakeLists.txt.
cmake_minimum_required(VERSION 3.16)
project(homotopath_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(homotopath 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE homotopath::homotopath homotopath::io)
# The core alone, as the firmware links it.
add_executable(core_consumer core_consumer.cpp)
target_link_libraries(core_consumer PRIVATE homotopath::core)
# The map generators and Bug2.
add_executable(maps_consumer maps_consumer.cpp)
target_link_libraries(maps_consumer PRIVATE homotopath::maps homotopath::baselines)
