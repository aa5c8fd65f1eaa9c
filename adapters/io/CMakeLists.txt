# JSON maps and results (nlohmann-json); map_server grid files: YAML (yaml-cpp) and PNG
# images (libpng). Debian: nlohmann-json3-dev libyaml-cpp-dev libpng-dev.
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
add_library(homotopath_io src/map_file.cpp src/grid_file.cpp)
add_library(homotopath::io ALIAS homotopath_io)
target_include_directories(homotopath_io PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(homotopath_io PUBLIC homotopath PRIVATE nlohmann_json::nlohmann_json yaml-cpp PNG::PNG
                      $<BUILD_INTERFACE:homotopath_warnings>)
set_target_properties(homotopath_io PROPERTIES EXPORT_NAME io POSITION_INDEPENDENT_CODE ON)
install(DIRECTORY include/homotopath DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(HOMOTOPATH_EXPORT_TARGETS ${HOMOTOPATH_EXPORT_TARGETS} homotopath_io PARENT_SCOPE)
set(HOMOTOPATH_IO_EXPORTED 1 PARENT_SCOPE)
