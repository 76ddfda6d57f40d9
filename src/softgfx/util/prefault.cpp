// madvise(MADV_POPULATE_WRITE) on the page-aligned interior of a range (see prefault.h).
#include <softgfx/util/prefault.h>

#include <cstdint>

#if defined(__linux__) && !defined(__EMSCRIPTEN__)
#include <sys/mman.h>
#endif

namespace softgfx {

bool prefault_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && !defined(__EMSCRIPTEN__)
  // MADV_POPULATE_WRITE (23) is newer than some C libraries' headers; a kernel without it refuses
  // it (EINVAL), and the pages fault one by one as before.
  constexpr int kPopulateWrite = 23;
  constexpr std::uintptr_t kPage = 4096;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kPage - 1) & ~(kPage - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kPage - 1);
  return data != nullptr && bytes >= kPrefaultMin && last > first &&
         madvise(reinterpret_cast<void*>(first), last - first, kPopulateWrite) == 0;
#else
  (void)data;
  (void)bytes;
  return false;
#endif
}

}  // namespace softgfx
