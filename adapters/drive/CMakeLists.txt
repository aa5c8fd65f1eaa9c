# homotopath::drive: path followers, limits and kinematic simulators for a
# differential-drive robot, and drive(), the loop that follows a plan and checks the
# driven trajectory exactly. No I/O. MRPT's CVehicleSimul_DiffDriven is wrapped when
# Debian's libmrpt-kinematics-dev is found (HOMOTOPATH_WITH_MRPT=OFF turns it off);
# without it only the closed-form kinematic simulator is built.
option(HOMOTOPATH_WITH_MRPT "Wrap MRPT's differential-drive simulator when it is found" ON)
set(HOMOTOPATH_DRIVE_SOURCES src/limits.cpp src/follower.cpp src/simulator.cpp src/drive.cpp
    src/feasibility.cpp)
if(HOMOTOPATH_WITH_MRPT)
  find_package(mrpt-kinematics QUIET)
endif()
add_library(homotopath_drive ${HOMOTOPATH_DRIVE_SOURCES})
add_library(homotopath::drive ALIAS homotopath_drive)
target_include_directories(homotopath_drive PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(homotopath_drive PUBLIC homotopath PRIVATE $<BUILD_INTERFACE:homotopath_warnings>)
if(TARGET mrpt::kinematics)
  target_sources(homotopath_drive PRIVATE src/mrpt_simulator.cpp)
  target_link_libraries(homotopath_drive PRIVATE mrpt::kinematics)
  target_compile_definitions(homotopath_drive PRIVATE HOMOTOPATH_DRIVE_HAVE_MRPT=1)
  message(STATUS "homotopath: drive: MRPT ${mrpt-kinematics_VERSION} found, its simulator wrapped")
else()
  message(STATUS "homotopath: drive: MRPT's kinematics not found, kinematic simulator only")
endif()
set_target_properties(homotopath_drive PROPERTIES EXPORT_NAME drive POSITION_INDEPENDENT_CODE ON)
