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
# `homotopath drive` when the drive adapter is built (adapters/drive).
if(TARGET homotopath::drive)
  target_sources(homotopath_cli PRIVATE drive_command.cpp)
  target_link_libraries(homotopath_cli PRIVATE homotopath::drive)
  target_compile_definitions(homotopath_cli PRIVATE HOMOTOPATH_HAVE_DRIVE=1)
endif()
install(TARGETS homotopath_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
