#include "semihosting.hpp"

#include <cstdint>

namespace triflock::port {
namespace {

// operation numbers and reason codes of the ARM semihosting specification (v2.0)
constexpr std::uint32_t kSysOpen = 0x01;
constexpr std::uint32_t kSysRead = 0x06;
constexpr std::uint32_t kSysWrite0 = 0x04;
constexpr std::uint32_t kSysExit = 0x18;
constexpr std::uint32_t kSysExitExtended = 0x20;
constexpr std::uint32_t kAdpStoppedApplicationExit = 0x20026;
constexpr std::uint32_t kAdpStoppedRunTimeErrorUnknown = 0x20023;

std::uint32_t Call(std::uint32_t operation, const void* argument) {
  register std::uint32_t r0 asm("r0") = operation;
  register const void* r1 asm("r1") = argument;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

}  // namespace

void Write(const char* text) { Call(kSysWrite0, text); }

int OpenForReading(const char* path) {
  std::uint32_t length = 0;
  while (path[length] != '\0') ++length;
  // mode 1: "rb"
  const std::uint32_t block[3] = {static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(path)), 1u, length};
  return static_cast<int>(Call(kSysOpen, block));
}

unsigned long Read(int handle, void* buffer, unsigned long n) {
  const std::uint32_t block[3] = {static_cast<std::uint32_t>(handle),
                                  static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(buffer)),
                                  static_cast<std::uint32_t>(n)};
  const std::uint32_t left = Call(kSysRead, block);  // the bytes not read
  return left <= n ? n - left : 0;
}

void WriteInt(long value) {
  char digits[24];
  char* p = digits + sizeof digits;
  *--p = '\0';
  const bool negative = value < 0;
  unsigned long magnitude = negative ? 0ul - static_cast<unsigned long>(value) : static_cast<unsigned long>(value);
  do {
    *--p = static_cast<char>('0' + magnitude % 10);
    magnitude /= 10;
  } while (magnitude != 0);
  if (negative) *--p = '-';
  Write(p);
}

void WriteHex(unsigned long value) {
  char digits[9];
  for (int i = 7; i >= 0; --i) {
    digits[i] = "0123456789abcdef"[value & 0xFu];
    value >>= 4;
  }
  digits[8] = '\0';
  Write(digits);
}

void Exit(int status) {
  // A32/T32: the parameter block holds the reason and the status (the status reaches the host)
  const std::uint32_t block[2] = {kAdpStoppedApplicationExit, static_cast<std::uint32_t>(status)};
  Call(kSysExitExtended, block);
  // not served: the 32-bit form carries the reason only (a host maps ApplicationExit to 0, any
  // other reason to 1)
  Call(kSysExit, reinterpret_cast<const void*>(
                     static_cast<std::uintptr_t>(status == 0 ? kAdpStoppedApplicationExit : kAdpStoppedRunTimeErrorUnknown)));
  for (;;) {
  }
}

}  // namespace triflock::port

// called by startup.S
extern "C" [[noreturn]] void triflock_port_exit(int status) { triflock::port::Exit(status); }

extern "C" [[noreturn]] void triflock_port_fault(unsigned exception) {
  // 3 HardFault (a failed TRIFLOCK_ASSERT traps: UsageFault, escalated), 4 MemManage, 5 BusFault,
  // 6 UsageFault, 16 + n interrupt n
  triflock::port::Write("fault: exception ");
  triflock::port::WriteInt(static_cast<long>(exception));
  triflock::port::Write("\n");
  triflock::port::Exit(1);
}
