find_package(CLI11 REQUIRED)
add_executable(homotopath_cli main.cpp)
set_target_properties(homotopath_cli PROPERTIES OUTPUT_NAME homotopath)
# homotopath::maps: `homotopath generate` writes the generators' maps.
target_link_libraries(homotopath_cli PRIVATE homotopath::homotopath homotopath::maps homotopath::io
                      CLI11::CLI11 homotopath_warnings)
target_compile_definitions(homotopath_cli PRIVATE HOMOTOPATH_VERSION="${PROJECT_VERSION}")
if(TARGET homotopath::render)
  target_link_libraries(homotopath_cli PRIVATE homotopath::render)
  target_compile_definitions(homotopath_cli PRIVATE HOMOTOPATH_HAVE_RENDER=1)
endif()
install(TARGETS homotopath_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
