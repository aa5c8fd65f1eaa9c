# homotopath::drive: path followers, limits and kinematic simulators for a
# differential-drive robot, and drive(), the loop that follows a plan and checks the
# driven trajectory exactly. No I/O. MRPT's CVehicleSimul_DiffDriven is wrapped when
# Debian's libmrpt-kinematics-dev is found (HOMOTOPATH_WITH_MRPT=OFF turns it off);
# without it only the closed-form kinematic simulator is built.
#
# Two libraries from the same sources: homotopath::drive (with MRPT when found) and
# homotopath::drive_kinematic (never MRPT), for a program that must not load MRPT's
# fifteen shared libraries at start (the CLI, with HOMOTOPATH_CLI_DRIVE_MRPT=OFF).
option(HOMOTOPATH_WITH_MRPT "Wrap MRPT's differential-drive simulator when it is found" ON)
set(HOMOTOPATH_DRIVE_SOURCES src/limits.cpp src/follower.cpp src/simulator.cpp src/drive.cpp
    src/feasibility.cpp)
if(HOMOTOPATH_WITH_MRPT)
  find_package(mrpt-kinematics QUIET)
endif()

# ARGN: EXCLUDE_FROM_ALL for a variant built only when something links it.
function(homotopath_add_drive_library name export_name with_mrpt)
  add_library(${name} ${ARGN} ${HOMOTOPATH_DRIVE_SOURCES})
  add_library(homotopath::${export_name} ALIAS ${name})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${name} PUBLIC homotopath PRIVATE $<BUILD_INTERFACE:homotopath_warnings>)
  if(with_mrpt)
    target_sources(${name} PRIVATE src/mrpt_simulator.cpp)
    target_link_libraries(${name} PRIVATE mrpt::kinematics)
    target_compile_definitions(${name} PRIVATE HOMOTOPATH_DRIVE_HAVE_MRPT=1)
  endif()
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${export_name}
                        POSITION_INDEPENDENT_CODE ON)
endfunction()

if(TARGET mrpt::kinematics)
  homotopath_add_drive_library(homotopath_drive drive ON)
  homotopath_add_drive_library(homotopath_drive_kinematic drive_kinematic OFF EXCLUDE_FROM_ALL)
  message(STATUS "homotopath: drive: MRPT ${mrpt-kinematics_VERSION} found, its simulator wrapped")
else()
  homotopath_add_drive_library(homotopath_drive drive OFF)
  add_library(homotopath::drive_kinematic ALIAS homotopath_drive)
  message(STATUS "homotopath: drive: MRPT's kinematics not found, kinematic simulator only")
endif()
