# A consumer of the OMPL adapter: proves that an installed homotopath gives
# find_package(homotopath COMPONENTS ompl) and homotopath::ompl. Built by the
# cmake_export_ompl test in tests/CMakeLists.txt.
cmake_minimum_required(VERSION 3.16)
project(homotopath_ompl_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(homotopath 0.1 REQUIRED COMPONENTS ompl)
add_executable(ompl_consumer consumer.cpp)
target_compile_options(ompl_consumer PRIVATE -Wall -Wextra -Werror)
target_link_libraries(ompl_consumer PRIVATE homotopath::ompl)
