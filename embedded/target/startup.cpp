// Bare-metal start-up for the Cortex-M4F of QEMU's mps2-an386 board: vector
// table, memory initialisation, semihosting output and exit, the FPGAIO counter
// as the clock, a painted stack for the high-water mark, and a heap that does
// not exist. No C library start-up code is linked (-nostartfiles).

#include <cstddef>
#include <cstdint>

#include "platform.hpp"

extern "C" {
// Defined by mps2_an386.ld.
extern std::uint32_t __data_load__[], __data_start__[], __data_end__[];
extern std::uint32_t __bss_start__[], __bss_end__[];
extern std::uint32_t __stack_limit__[], __stack_top__[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();

[[noreturn]] void Reset_Handler();
[[noreturn]] void Fault_Handler();
// newlib calls this only through malloc; the firmware has no heap.
void* _sbrk(std::ptrdiff_t increment);
}

namespace {

constexpr std::uint32_t kStackPaint = 0xC5C5C5C5u;

// ARM semihosting (bkpt 0xab on M-profile): operation in r0, argument in r1.
int semihost(int operation, const void* argument) {
  register int r0 asm("r0") = operation;
  register const void* r1 asm("r1") = argument;
  asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}
constexpr int kSysWrite0 = 0x04;
constexpr int kSysExit = 0x18;
constexpr std::uintptr_t kApplicationExit = 0x20026;  // QEMU exits with 0
constexpr std::uintptr_t kRunTimeError = 0x20023;     // QEMU exits with 1

[[noreturn]] void exit_with(bool ok) {
  semihost(kSysExit, reinterpret_cast<const void*>(ok ? kApplicationExit : kRunTimeError));
  for (;;) {
  }
}

volatile std::uint32_t& reg(std::uintptr_t address) {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}
constexpr std::uintptr_t kCpacr = 0xE000ED88;          // coprocessor access control
constexpr std::uintptr_t kFpgaioCounter = 0x40028018;  // FPGAIO COUNTER: 25 MHz, free running
constexpr std::uint32_t kCounterNsPerTick = 40;

// A loop of known length, to check the clock against -icount: 4 instructions per
// iteration (subs, nop, nop, bne).
std::uint32_t calibration_ticks(std::uint32_t iterations) {
  const std::uint32_t t0 = homotopath::fw::clock_ticks();
  asm volatile(
      "1: subs %0, %0, #1\n"
      "   nop\n"
      "   nop\n"
      "   bne 1b\n"
      : "+r"(iterations)
      :
      : "cc");
  return homotopath::fw::clock_ticks() - t0;
}

void write_number_line(const char* label, std::uint64_t value) {
  char line[64];
  std::size_t n = 0;
  while (*label != '\0') line[n++] = *label++;
  char digits[24];
  int d = 0;
  do {
    digits[d++] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value != 0);
  while (d > 0) line[n++] = digits[--d];
  line[n] = '\0';
  homotopath::fw::write_line(line);
}

}  // namespace

namespace homotopath::fw {

void write_line(const char* text) {
  semihost(kSysWrite0, text);
  semihost(kSysWrite0, "\n");
}

std::uint32_t clock_ticks() {
  return reg(kFpgaioCounter);
}
std::uint32_t clock_ns_per_tick() {
  return kCounterNsPerTick;
}

namespace {
// The deepest stack seen before the last repaint (repainting erases the record).
std::size_t g_deepest_before_paint = 0;
}  // namespace

std::size_t stack_paint() {
  const std::size_t used = stack_used();
  if (used > g_deepest_before_paint) g_deepest_before_paint = used;
  // The words below this frame are free; 16 words of margin for this call itself.
  std::uint32_t* sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  for (std::uint32_t* p = __stack_limit__; p < sp - 16; ++p) *p = kStackPaint;
  return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(__stack_top__) -
                                  reinterpret_cast<std::uintptr_t>(sp));
}

std::size_t stack_used() {
  const std::uint32_t* p = __stack_limit__;
  while (p < __stack_top__ && *p == kStackPaint) ++p;
  return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(__stack_top__) -
                                  reinterpret_cast<std::uintptr_t>(p));
}

}  // namespace homotopath::fw

extern "C" void* _sbrk(std::ptrdiff_t) {
  return reinterpret_cast<void*>(-1);
}

namespace {

// The firmware proper; not main(), which C++ forbids calling.
int firmware_main() {
  constexpr std::uint32_t kIterations = 100000;
  write_number_line("# calibration_instructions ", 4ull * kIterations);
  write_number_line("# calibration_ns ",
                    std::uint64_t(calibration_ticks(kIterations)) * kCounterNsPerTick);
  const int rc = homotopath::fw::run_application();
  const std::size_t used = homotopath::fw::stack_used();
  write_number_line("# stack_high_water_bytes ", used > homotopath::fw::g_deepest_before_paint
                                                     ? used
                                                     : homotopath::fw::g_deepest_before_paint);
  write_number_line("# stack_reserved_bytes ",
                    reinterpret_cast<std::uintptr_t>(__stack_top__) -
                        reinterpret_cast<std::uintptr_t>(__stack_limit__));
  return rc;
}

}  // namespace

extern "C" void Reset_Handler() {
  // The FPU first: the hard-float code below may use it. CP10 and CP11, full access.
  reg(kCpacr) |= 0xFu << 20;
  asm volatile("dsb\n isb" ::: "memory");
  homotopath::fw::stack_paint();  // for the high-water mark of the whole run
  for (std::uint32_t *src = __data_load__, *dst = __data_start__; dst < __data_end__;)
    *dst++ = *src++;
  for (std::uint32_t* p = __bss_start__; p < __bss_end__; ++p) *p = 0;
  for (void (**f)() = __init_array_start; f < __init_array_end; ++f) (*f)();
  exit_with(firmware_main() == 0);
}

extern "C" void Fault_Handler() {
  homotopath::fw::write_line("fault: hard fault or exception");
  exit_with(false);
}

// Initial stack pointer, reset, then NMI .. SysTick: every exception is a failure.
extern "C" __attribute__((section(".vectors"), used)) void (*const g_vectors[16])() = {
    reinterpret_cast<void (*)()>(__stack_top__),
    Reset_Handler,
    Fault_Handler,  // NMI
    Fault_Handler,  // HardFault
    Fault_Handler,  // MemManage
    Fault_Handler,  // BusFault
    Fault_Handler,  // UsageFault
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    Fault_Handler,  // SVCall
    Fault_Handler,  // DebugMonitor
    nullptr,
    Fault_Handler,  // PendSV
    Fault_Handler,  // SysTick
};
