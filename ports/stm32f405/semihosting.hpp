// ARM semihosting for the STM32F405 port (bkpt 0xAB, Thumb): text to the host's stdout and an
// exit status the host's shell sees. Runs under qemu-system-arm with
// -semihosting-config enable=on,target=native, or under a debugger that serves semihosting
// (OpenOCD); on a board with no debugger attached a bkpt faults.
#pragma once

namespace triflock::port {

// SYS_WRITE0: writes the NUL-terminated `text`.
void Write(const char* text);
// Writes `value` in decimal.
void WriteInt(long value);
// Writes `value` as 8 hexadecimal digits.
void WriteHex(unsigned long value);
// SYS_OPEN for reading (binary): a handle, or -1.
int OpenForReading(const char* path);
// SYS_READ: reads up to n bytes; returns how many were read (0 at the end or on an error).
unsigned long Read(int handle, void* buffer, unsigned long n);
// Ends the program with `status` (0 success): SYS_EXIT_EXTENDED with ADP_Stopped_ApplicationExit
// and the status; where that call is not served, the 32-bit SYS_EXIT (0 or 1 only).
[[noreturn]] void Exit(int status);

}  // namespace triflock::port
