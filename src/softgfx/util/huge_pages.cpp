// madvise(MADV_HUGEPAGE) on the 2 MiB-aligned interior of a range (see huge_pages.h).
#include <softgfx/util/huge_pages.h>

#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__linux__) && !defined(__EMSCRIPTEN__)
#include <sys/mman.h>
#endif

namespace softgfx {

void advise_huge_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && !defined(__EMSCRIPTEN__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kHuge - 1);
  // Only advice: a kernel without transparent huge pages refuses it, and nothing changes.
  if (data != nullptr && last > first && bytes <= kHugePageAdviceMax) (void)madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

void* allocate_huge_pages(std::size_t bytes) {
  if (bytes < kHugePageMin) return ::operator new(bytes);
  // Whole 2 MiB pages (aligned_alloc wants a multiple of the alignment); the tail beyond `bytes`
  // is never touched unless the huge page that holds it is.
  const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* p = std::aligned_alloc(kHugePage, rounded);
  if (p == nullptr) throw std::bad_alloc();
  advise_huge_pages(p, rounded);
  return p;
}

void free_huge_pages(void* p, std::size_t bytes) {
  if (bytes < kHugePageMin) {
    ::operator delete(p);
  } else {
    std::free(p);
  }
}

}  // namespace softgfx
