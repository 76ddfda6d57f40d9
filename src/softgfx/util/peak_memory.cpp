// peak_resident_bytes: getrusage(RUSAGE_SELF) where <sys/resource.h> exists.
#include <softgfx/util/peak_memory.h>

#if __has_include(<sys/resource.h>)
#include <sys/resource.h>
#define SOFTGFX_HAS_RUSAGE 1
#endif

namespace softgfx {

std::uint64_t peak_resident_bytes() {
#if defined(SOFTGFX_HAS_RUSAGE) && !defined(__EMSCRIPTEN__)
  rusage use{};
  if (getrusage(RUSAGE_SELF, &use) != 0 || use.ru_maxrss < 0) return 0;
#if defined(__APPLE__)
  return static_cast<std::uint64_t>(use.ru_maxrss);  // bytes on macOS
#else
  return static_cast<std::uint64_t>(use.ru_maxrss) * 1024u;  // kilobytes on Linux
#endif
#else
  return 0;
#endif
}

}  // namespace softgfx
