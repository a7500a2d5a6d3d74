# CMake toolchain file: Cortex-M4F (ARMv7E-M, single-precision FPv4-SP-D16, hard-float ABI),
# bare metal, with Debian's gcc-arm-none-eabi 12.2, libnewlib-arm-none-eabi and
# libstdc++-arm-none-eabi-newlib.
#
#   cmake -S . -B build/cortex-m4 -G Ninja \
#         -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-none-eabi-cortex-m4f.cmake
#
# or the `cortex-m4` preset (CMakePresets.json), which also builds the QEMU test suite of
# firmware/. Multilib selection: with these flags GCC links newlib's thumb/v7e-m+fp/hard
# libraries (check with `arm-none-eabi-gcc <flags> -print-multi-directory`).
#
# No link flags here: newlib brings no Cortex-M startup code or linker script, so an executable
# needs the project's own (firmware/startup.cpp, firmware/mps2-an386.ld) and a choice of
# syscall layer (--specs=rdimon.specs for semihosting, --specs=nosys.specs for none); that is
# the executable's business, not the toolchain's.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(ROTKIT_ARM_TRIPLE arm-none-eabi CACHE STRING "Prefix of the cross tools (arm-none-eabi-gcc, ...)")
set(CMAKE_C_COMPILER ${ROTKIT_ARM_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${ROTKIT_ARM_TRIPLE}-g++)
set(CMAKE_ASM_COMPILER ${ROTKIT_ARM_TRIPLE}-gcc)
# Found next to the compiler by CMake too, but named so that the object checks get the ARM ones
# even where a host binutils comes first on PATH.
find_program(CMAKE_NM ${ROTKIT_ARM_TRIPLE}-nm)
find_program(CMAKE_OBJDUMP ${ROTKIT_ARM_TRIPLE}-objdump)
find_program(CMAKE_READELF ${ROTKIT_ARM_TRIPLE}-readelf)
find_program(CMAKE_SIZE ${ROTKIT_ARM_TRIPLE}-size)
find_program(CMAKE_OBJCOPY ${ROTKIT_ARM_TRIPLE}-objcopy)

# A bare-metal compiler cannot link a test program without startup code and a linker script:
# check the compiler by building a static library instead.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard: float arithmetic in VFP instructions,
# float arguments in s registers; double has no hardware and goes to libgcc's __aeabi_d*.
# -fno-exceptions -fno-rtti: how firmware is built (rotkit needs neither).
set(ROTKIT_CORTEX_M4F_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(CMAKE_C_FLAGS_INIT "${ROTKIT_CORTEX_M4F_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${ROTKIT_CORTEX_M4F_FLAGS} -fno-exceptions -fno-rtti")
set(CMAKE_ASM_FLAGS_INIT "${ROTKIT_CORTEX_M4F_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${ROTKIT_CORTEX_M4F_FLAGS}")

# Libraries and headers come from the cross toolchain only; programs (qemu, timeout) from the host.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
