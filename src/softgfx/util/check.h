// Internal invariants, checked in debug and sanitizer builds: SOFTGFX_DCHECK(cond, message) is for
// programmer errors that no input can cause (an index past an internal array, an impossible enum
// value); bad input is an Error (util/error.h), in every build.  The check is on when NDEBUG is
// not defined or SOFTGFX_ENABLE_DCHECK is (the fuzz build defines it); a failed check prints
// "softgfx: internal error: <file>:<line>: <message> (<cond>)" to stderr and aborts.  Off, it
// compiles to nothing and does not evaluate cond (nor the message).
#pragma once

#if !defined(NDEBUG) || defined(SOFTGFX_ENABLE_DCHECK)
#define SOFTGFX_DCHECK_IS_ON 1
#else
#define SOFTGFX_DCHECK_IS_ON 0
#endif

#if SOFTGFX_DCHECK_IS_ON

#include <cstdio>
#include <cstdlib>

namespace softgfx::detail {

[[noreturn]] inline void dcheck_failed(const char* file, int line, const char* message, const char* condition) {
  std::fprintf(stderr, "softgfx: internal error: %s:%d: %s (%s)\n", file, line, message, condition);
  std::fflush(stderr);
  std::abort();
}

}  // namespace softgfx::detail

#define SOFTGFX_DCHECK(cond, message)                                               \
  do {                                                                              \
    if (!(cond)) ::softgfx::detail::dcheck_failed(__FILE__, __LINE__, message, #cond); \
  } while (false)

#else

// Compiled (so the names in it stay checked and used) but dead: neither argument is evaluated.
#define SOFTGFX_DCHECK(cond, message)   \
  do {                                  \
    if (false) {                        \
      static_cast<void>(cond);          \
      static_cast<void>(message);       \
    }                                   \
  } while (false)

#endif
