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
#if defined(__linux__) && !defined(__EMSCRIPTEN__)
  // Over the cap: a mapping of its own, 2 MiB-aligned, with no advice.  From malloc, once its
  // threshold has risen to such sizes (glibc raises it to the largest mapped block freed), it
  // could reuse heap memory that an earlier buffer advised, huge pages and all.
  if (rounded > kHugePageAdviceMax) {
    void* m = mmap(nullptr, rounded + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED) throw std::bad_alloc();
    const auto begin = reinterpret_cast<std::uintptr_t>(m);
    const std::uintptr_t aligned = (begin + kHugePage - 1) & ~(std::uintptr_t{kHugePage} - 1);
    if (aligned > begin) (void)munmap(m, aligned - begin);
    if (const std::size_t tail = begin + kHugePage - aligned; tail != 0) (void)munmap(reinterpret_cast<void*>(aligned + rounded), tail);
    return reinterpret_cast<void*>(aligned);
  }
#endif
  void* p = std::aligned_alloc(kHugePage, rounded);
  if (p == nullptr) throw std::bad_alloc();
  advise_huge_pages(p, rounded);
  return p;
}

void free_huge_pages(void* p, std::size_t bytes) {
  if (bytes < kHugePageMin) {
    ::operator delete(p);
#if defined(__linux__) && !defined(__EMSCRIPTEN__)
  } else if (const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage; rounded > kHugePageAdviceMax) {
    (void)munmap(p, rounded);
#endif
  } else {
    std::free(p);
  }
}

}  // namespace softgfx
