// The deepest the stack reached, for the port's firmwares (smoke.cpp, replay.cpp): PaintStack fills
// the free RAM between .bss and the stack pointer (less a margin for the caller's frame) with a
// pattern; StackUsed finds the lowest word the stack overwrote.
#pragma once

#include <cstdint>

extern "C" std::uint32_t _ebss;    // stm32f405.ld: the end of .bss
extern "C" std::uint32_t _estack;  // the top of RAM, where the stack starts

namespace triflock::port {

inline constexpr std::uint32_t kStackPaint = 0xA5A5A5A5u;

__attribute__((noinline)) inline void PaintStack() {
  std::uint32_t sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  for (std::uint32_t* p = &_ebss; reinterpret_cast<std::uintptr_t>(p) < sp - 64; ++p) *p = kStackPaint;
}

inline std::uint32_t StackUsed() {
  const std::uint32_t* p = &_ebss;
  while (p < &_estack && *p == kStackPaint) ++p;
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(&_estack) - reinterpret_cast<std::uintptr_t>(p));
}

}  // namespace triflock::port
