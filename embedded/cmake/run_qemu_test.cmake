# Runs a firmware under QEMU's mps2-an386 with semihosting and compares its
# output with the host build of the same application:
#   cmake -DELF=fw.elf -DHOST=host_app -DCOMPARE=homotopath_fw_compare
#         "-DTOLERANCE=--rel;1e-9;--abs;1e-12" -DOUT_DIR=dir -DNAME=name -P run_qemu_test.cmake
find_program(QEMU qemu-system-arm)
if(NOT QEMU)
  message("HOMOTOPATH_EMBEDDED_SKIP: qemu-system-arm not found. Install qemu-system-arm "
          "(scripts/install-deps.sh --test does).")
  message(FATAL_ERROR "embedded test skipped: no QEMU")
endif()
if(NOT EXISTS ${ELF})
  message(FATAL_ERROR "${ELF} does not exist: the test embedded_firmware_build builds it")
endif()

set(host_out ${OUT_DIR}/host-${NAME}.txt)
set(qemu_out ${OUT_DIR}/qemu-${NAME}.txt)
execute_process(COMMAND ${HOST} OUTPUT_FILE ${host_out} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the host build ${HOST} failed (${rc}); its output is in ${host_out}")
endif()

# -icount shift=0: one instruction per nanosecond of virtual time, which the
# firmware reads from the FPGAIO counter. Semihosting output arrives on stderr.
execute_process(
  COMMAND ${QEMU} -M mps2-an386 -nographic -monitor none -serial none
          -semihosting-config enable=on,target=native -icount shift=0 -kernel ${ELF}
  OUTPUT_VARIABLE out ERROR_VARIABLE out RESULT_VARIABLE rc TIMEOUT 300)
file(WRITE ${qemu_out} "${out}")
string(REGEX MATCHALL "(^|\n)(#|plan |status )[^\n]*" summary "${out}")
string(REPLACE ";" "" summary "${summary}")
message("firmware output (summary; all of it in ${qemu_out}):\n${summary}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the firmware failed under QEMU (${rc})")
endif()

if(out MATCHES "# stack_high_water_bytes ([0-9]+)\n# stack_reserved_bytes ([0-9]+)")
  math(EXPR headroom "${CMAKE_MATCH_2} - ${CMAKE_MATCH_1}")
  if(headroom LESS 256)
    message(FATAL_ERROR "stack headroom is ${headroom} bytes: raise HOMOTOPATH_FW_STACK_SIZE")
  endif()
else()
  message(FATAL_ERROR "the firmware did not report its stack use")
endif()

execute_process(COMMAND ${COMPARE} ${host_out} ${qemu_out} ${TOLERANCE} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the firmware's output differs from the host build's")
endif()
