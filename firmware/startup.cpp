// firmware/startup.cpp — vector table and reset handler for the Cortex-M4F test images (QEMU
// mps2-an386, firmware/mps2-an386.ld). newlib ships no Cortex-M startup code, so this is it.
//
// Reset sequence:
//   1. enable the FPU (CP10 and CP11 full access: CPACR bits 20-23) and wait for it (DSB, ISB).
//      This is first, in assembly, because the image is built with -mfloat-abi=hard: the first
//      VFP instruction executed with the FPU off raises a UsageFault (NOCP), and compiled C++
//      code may use VFP registers anywhere;
//   2. copy .data's initial values from flash, zero .bss;
//   3. open the semihosting standard handles (librdimon's initialise_monitor_handles);
//   4. run rotkit_fw_main() and leave through newlib's _exit(status), which reports the status
//      to the debugger or emulator by semihosting (SYS_EXIT / SYS_EXIT_EXTENDED).
// Static constructors (.init_array) are deliberately NOT run: rotkit's tables are constant-
// initialised and need none, and the object checks (firmware/CMakeLists.txt) fail the build's
// tests if the image has any .init_array/.ctors entry, so nothing can silently depend on them.
#include <cstddef>
#include <cstdint>

#include <unistd.h>  // _exit, write (newlib; librdimon implements them by semihosting)

// Defined by firmware/mps2-an386.ld.
extern "C" {
extern std::uint32_t rotkit_fw_stack_top[];
extern std::uint32_t rotkit_fw_data_start[];
extern std::uint32_t rotkit_fw_data_end[];
extern const std::uint32_t rotkit_fw_data_load[];
extern std::uint32_t rotkit_fw_bss_start[];
extern std::uint32_t rotkit_fw_bss_end[];

// librdimon (selected by --specs=rdimon.specs); declared in no header.
void initialise_monitor_handles(void);

// The test program's entry point: its return value becomes the exit status.
int rotkit_fw_main();

[[noreturn]] void rotkit_fw_reset();
[[noreturn]] void rotkit_fw_start();
[[noreturn]] void rotkit_fw_fault();
}

namespace {

using handler = void (*)();

// The ARMv7-M vector table: the initial stack pointer, then the 15 system exceptions (reset,
// NMI, HardFault, MemManage, BusFault, UsageFault, 4 reserved, SVCall, DebugMonitor, reserved,
// PendSV, SysTick). The tests enable no interrupt, so no IRQ vectors follow. Every entry is an
// address constant: the table is constant-initialised, in .vectors at 0x0.
struct vector_table {
  std::uint32_t* initial_sp;
  handler vectors[15];
};

}  // namespace

extern "C" {

extern const vector_table rotkit_fw_vectors;
__attribute__((section(".vectors"), used)) const vector_table rotkit_fw_vectors = {
    rotkit_fw_stack_top,
    {rotkit_fw_reset, rotkit_fw_fault, rotkit_fw_fault, rotkit_fw_fault, rotkit_fw_fault, rotkit_fw_fault, nullptr,
     nullptr, nullptr, nullptr, rotkit_fw_fault, rotkit_fw_fault, nullptr, rotkit_fw_fault, rotkit_fw_fault}};

// Naked: no prologue, so no instruction runs before the FPU is on. movw/movt instead of a
// literal pool (a naked function has no place for one).
__attribute__((naked)) void rotkit_fw_reset() {
  __asm__ volatile(
      "movw r0, #:lower16:rotkit_fw_stack_top\n\t"
      "movt r0, #:upper16:rotkit_fw_stack_top\n\t"
      "mov sp, r0\n\t"        // also set by the core from vector 0; made explicit
      "movw r0, #0xED88\n\t"  // CPACR, 0xE000ED88 (ARMv7-M ARM, B3.2.20)
      "movt r0, #0xE000\n\t"
      "ldr r1, [r0]\n\t"
      "orr r1, r1, #0x00F00000\n\t"  // CP10, CP11: full access
      "str r1, [r0]\n\t"
      "dsb\n\t"  // the write completes ...
      "isb\n\t"  // ... and later instructions see the FPU enabled
      "b rotkit_fw_start\n\t");
}

void rotkit_fw_start() {
  // Word copies; the linker script aligns these sections to 4 bytes. volatile keeps GCC from
  // turning the loops into memcpy/memset calls (harmless here, but it keeps startup
  // self-contained and its code size visible).
  volatile std::uint32_t* dst = rotkit_fw_data_start;
  const std::uint32_t* src = rotkit_fw_data_load;
  while (dst < rotkit_fw_data_end) *dst++ = *src++;
  for (volatile std::uint32_t* p = rotkit_fw_bss_start; p < rotkit_fw_bss_end;) *p++ = 0u;

  initialise_monitor_handles();
  _exit(rotkit_fw_main());
}

// Any fault (HardFault, UsageFault: e.g. a VFP instruction with the FPU off, ...): say so on
// stderr and stop with status 3, instead of hanging until the test's timeout.
void rotkit_fw_fault() {
  static const char message[] = "rotkit firmware: processor fault\n";
  (void)write(2, message, sizeof message - 1);
  _exit(3);
}

}  // extern "C"
