# The firmware application built for the host (the same sources as the
# firmware), the output comparator, and the ctest tests (label "embedded") that
# cross-build the firmware (embedded/firmware, a project of its own), run it
# under QEMU's mps2-an386 and compare its output with the host build's.
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/map_header.cmake)
homotopath_fw_map_header(${CMAKE_CURRENT_BINARY_DIR}/generated homotopath_fw_map_header)

foreach(scalar float double)
  set(app homotopath_fw_host_${scalar})
  add_executable(${app} app/plan_app.cpp app/decimal_format.cpp host/host_main.cpp)
  add_dependencies(${app} homotopath_fw_map_header)
  target_compile_definitions(${app} PRIVATE HOMOTOPATH_FW_SCALAR=${scalar})
  target_include_directories(${app} PRIVATE app ${CMAKE_CURRENT_BINARY_DIR}/generated)
  target_link_libraries(${app} PRIVATE homotopath::core homotopath_warnings)
endforeach()

add_executable(homotopath_fw_compare tools/compare_output.cpp)
target_link_libraries(homotopath_fw_compare PRIVATE homotopath_warnings)

enable_testing()
set(firmware_dir ${CMAKE_CURRENT_BINARY_DIR}/firmware)
# Tests print HOMOTOPATH_EMBEDDED_SKIP (and are reported as skipped, not passed)
# when the cross compiler or QEMU is missing.
set(skip_marker "HOMOTOPATH_EMBEDDED_SKIP")

add_test(NAME embedded_firmware_build
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DBUILD_DIR=${firmware_dir}
          -DWERROR=${HOMOTOPATH_WERROR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/build_firmware.cmake)
set_tests_properties(embedded_firmware_build PROPERTIES LABELS embedded TIMEOUT 900
  FIXTURES_SETUP homotopath_firmware SKIP_REGULAR_EXPRESSION ${skip_marker})

# double: the same IEEE operations in (nearly) the same order, so 1e-9 relative.
# float: the tolerance and its reasons are in docs/embedded.md; Newton's iteration
# count is not part of the path and is not compared.
set(tolerance_double --rel 1e-9 --abs 1e-12)
set(tolerance_float --rel 0 --abs 1e-4 --skip newton_iterations)
foreach(scalar float double)
  add_test(NAME embedded_qemu_${scalar}
    COMMAND ${CMAKE_COMMAND} -DELF=${firmware_dir}/fw-${scalar}.elf
            -DHOST=$<TARGET_FILE:homotopath_fw_host_${scalar}>
            -DCOMPARE=$<TARGET_FILE:homotopath_fw_compare>
            "-DTOLERANCE=${tolerance_${scalar}}"
            -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR} -DNAME=${scalar}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/run_qemu_test.cmake)
  set_tests_properties(embedded_qemu_${scalar} PROPERTIES LABELS embedded TIMEOUT 600
    FIXTURES_REQUIRED homotopath_firmware SKIP_REGULAR_EXPRESSION ${skip_marker})
endforeach()
