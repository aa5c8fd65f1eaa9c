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
# `homotopath drive` when the drive adapter is built (adapters/drive), with the kinematic
# simulator: MRPT's fifteen shared libraries (and their shared C++ runtime) would load at
# every command's start. HOMOTOPATH_CLI_DRIVE_MRPT=ON links MRPT's simulator too (then the
# default of `drive --simulator`).
option(HOMOTOPATH_CLI_DRIVE_MRPT "homotopath drive links MRPT's simulator when it is built" OFF)
if(TARGET homotopath::drive)
  target_sources(homotopath_cli PRIVATE drive_command.cpp)
  if(HOMOTOPATH_CLI_DRIVE_MRPT)
    target_link_libraries(homotopath_cli PRIVATE homotopath::drive)
  else()
    target_link_libraries(homotopath_cli PRIVATE homotopath::drive_kinematic)
  endif()
  target_compile_definitions(homotopath_cli PRIVATE HOMOTOPATH_HAVE_DRIVE=1)
endif()
install(TARGETS homotopath_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
