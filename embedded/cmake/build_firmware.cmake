# Configures and builds the firmware (embedded/firmware) with the arm-none-eabi
# toolchain in BUILD_DIR, then checks the float build's RAM budget:
#   cmake -DSOURCE_DIR=embedded -DBUILD_DIR=... [-DWERROR=ON] -P build_firmware.cmake
find_program(ARM_GXX arm-none-eabi-g++)
find_program(ARM_SIZE arm-none-eabi-size)
if(NOT ARM_GXX OR NOT ARM_SIZE)
  message("HOMOTOPATH_EMBEDDED_SKIP: arm-none-eabi-g++ or arm-none-eabi-size not found. Install "
          "gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib "
          "(scripts/install-deps.sh --test does).")
  message(FATAL_ERROR "embedded test skipped: no cross compiler")
endif()

function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGV}")
  endif()
endfunction()
if(NOT DEFINED WERROR OR WERROR STREQUAL "")
  set(WERROR OFF)
endif()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/firmware -B ${BUILD_DIR} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_TOOLCHAIN_FILE=${SOURCE_DIR}/cmake/arm-none-eabi.cmake -DHOMOTOPATH_WERROR=${WERROR})
run(${CMAKE_COMMAND} --build ${BUILD_DIR} -j2)

# RAM = .data + .bss (the stack is reserved in .bss). The budget is for the float
# build: 200 obstacles and 4096 path points in under 64 KiB (docs/embedded.md).
foreach(scalar float double)
  execute_process(COMMAND ${ARM_SIZE} ${BUILD_DIR}/fw-${scalar}.elf OUTPUT_VARIABLE size_out)
  if(NOT size_out MATCHES "\n *([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)")
    message(FATAL_ERROR "cannot parse arm-none-eabi-size output:\n${size_out}")
  endif()
  math(EXPR ram "${CMAKE_MATCH_2} + ${CMAKE_MATCH_3}")
  math(EXPR flash "${CMAKE_MATCH_1} + ${CMAKE_MATCH_2}")
  message("fw-${scalar}.elf: flash ${flash} bytes, RAM ${ram} bytes (stack included)")
  if(scalar STREQUAL "float" AND NOT ram LESS 65536)
    message(FATAL_ERROR "fw-float.elf uses ${ram} bytes of RAM: the budget is 64 KiB")
  endif()
endforeach()
