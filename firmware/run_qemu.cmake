# Runs a Cortex-M4F test image under QEMU and checks its semihosting exit status and output.
#
#   cmake -DQEMU=<qemu-system-arm> -DTIMEOUT=<timeout> -DELF=<image.elf>
#         [-DEXPECT_STATUS=0] [-DEXPECT_REGEX=<regex>] -P run_qemu.cmake
#
# qemu-system-arm -M mps2-an386 -nographic -semihosting: the image's write() and _exit(status)
# (librdimon, --specs=rdimon.specs) reach QEMU by semihosting, and QEMU exits with the image's
# status (verified with QEMU 7.2: status 7 from _exit(7) arrives as 7; a processor fault, via
# firmware/startup.cpp's handler, as 3). Always under `timeout 60`: an image that hangs (a fault
# loop, a lost semihosting call) fails instead of blocking CI; timeout's own status is 124.
foreach(var QEMU TIMEOUT ELF)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_qemu.cmake: ${var} is not set")
  endif()
endforeach()
if(NOT DEFINED EXPECT_STATUS)
  set(EXPECT_STATUS 0)
endif()
set(cmd "${TIMEOUT}" 60 "${QEMU}" -M mps2-an386 -nographic -semihosting -kernel "${ELF}")
execute_process(COMMAND ${cmd} INPUT_FILE /dev/null RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(JOIN " " cmdline ${cmd})
message(NOTICE "${cmdline}\n${out}${err}exit status: ${rc}")
if(rc STREQUAL "124")
  message(FATAL_ERROR "run_qemu.cmake: ${ELF} did not finish within 60 s")
elseif(NOT rc STREQUAL "${EXPECT_STATUS}")
  message(FATAL_ERROR "run_qemu.cmake: ${ELF} exited with status ${rc}, expected ${EXPECT_STATUS}")
endif()
if(DEFINED EXPECT_REGEX AND NOT out MATCHES "${EXPECT_REGEX}")
  message(FATAL_ERROR "run_qemu.cmake: the output of ${ELF} does not match '${EXPECT_REGEX}'")
endif()
