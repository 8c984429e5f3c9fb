// The controller core's assertion tier (freestanding: no I/O, no exceptions).
//
// TRIFLOCK_ASSERT(cond) checks an invariant of the core (an index in range, an
// unreachable default) when the macro TRIFLOCK_ASSERTS is defined, and traps
// (__builtin_trap) when it fails; otherwise it compiles to nothing and `cond`
// is not evaluated. The build defines TRIFLOCK_ASSERTS for every build type but
// Release (CMakeLists.txt), so tests, debug and sanitizer builds check them
// while the flight build pays nothing.
#pragma once

#if defined(TRIFLOCK_ASSERTS)
#define TRIFLOCK_ASSERT(cond) ((cond) ? static_cast<void>(0) : __builtin_trap())
#else
#define TRIFLOCK_ASSERT(cond) static_cast<void>(sizeof(!(cond)))
#endif
