// Transparent huge pages for the large arrays that a scene's preparation fills once (the BVH
// builder's records and nodes, the tracer's primitive arrays): the first touch of every 4 KiB page
// is a page fault, a few microseconds each on a virtual machine — for the 20–30 MB that a mesh of
// 10⁵ triangles prepares, as long as the BVH build itself.  A 2 MiB page faults once for 512 of
// them.  Advice only: the contents, and so every result, are the same with or without it.
#pragma once

#include <cstddef>
#include <vector>

namespace softgfx {

// Asks the kernel to back the whole 2 MiB pages inside [data, data + bytes) with huge pages when
// they are first touched (Linux: madvise(MADV_HUGEPAGE), which the default "madvise" mode of
// transparent huge pages honours; elsewhere, and for ranges too small to hold one, nothing).  Call
// it before the memory is touched.
// Ranges over kHugePageAdviceMax get no advice: fresh huge pages are fast in the median (a 64 MiB
// fill in 2–19 ms against 100–180 ms in 4 KiB pages, fresh processes on a virtual machine) but a
// process that takes 64 MiB or more of them stalls now and then for 0.2–1.5 s (with no
// compaction counted by the guest kernel); 32 MiB or less never did (docs/raytrace-bench.md,
// "Huge pages and their tail").  With the cap the arrays of a mesh of up to ~200k triangles keep
// the advice (an 8 MiB cap took it from the ogre's 10 MiB leaf blocks: 13 % slower), and the
// large arrays of larger scenes are faulted in small pages, a steady ~2.3 ms per MiB.
inline constexpr std::size_t kHugePageAdviceMax = std::size_t{16} << 20;
void advise_huge_pages(const void* data, std::size_t bytes);

// v.reserve(count) with that advice on the new buffer (when the reservation allocates one).
template <typename T, typename A>
void reserve_huge_pages(std::vector<T, A>& v, std::size_t count) {
  if (count <= v.capacity()) return;
  v.reserve(count);
  advise_huge_pages(v.data() + v.size(), (v.capacity() - v.size()) * sizeof(T));
}

// Memory of at least kHugePageMin bytes, 2 MiB-aligned and rounded up to whole 2 MiB pages, with
// the advice; smaller blocks from operator new.  (A buffer that is not aligned has its first and
// last partial 2 MiB in small pages: most of an array of a few MiB.)
inline constexpr std::size_t kHugePage = std::size_t{2} << 20;
inline constexpr std::size_t kHugePageMin = std::size_t{1} << 20;
void* allocate_huge_pages(std::size_t bytes);
void free_huge_pages(void* p, std::size_t bytes);

// A std::vector allocator for arrays that may grow large (the tracer's per-primitive arrays).
template <typename T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) {}  // NOLINT: allocators convert implicitly
  T* allocate(std::size_t n) { return static_cast<T*>(allocate_huge_pages(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) { free_huge_pages(p, n * sizeof(T)); }
  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const { return true; }
};

}  // namespace softgfx
