// Prefaulting a fresh array before it is filled: one system call maps all of its 4 KiB pages
// instead of a page fault at the first write to each (madvise(MADV_POPULATE_WRITE), Linux 5.14+).
// Advice only: the contents, and so every result, are the same with or without it.
#pragma once

#include <cstddef>

namespace softgfx {

// Maps the whole 4 KiB pages inside [data, data + bytes) writable now, as the first write to each
// would (ranges under kPrefaultMin, other systems and older kernels: nothing).  For memory about to
// be written in full: a page already mapped costs only its page-table lookup.  True if the kernel
// mapped them.
inline constexpr std::size_t kPrefaultMin = std::size_t{64} << 10;
bool prefault_pages(const void* data, std::size_t bytes);

}  // namespace softgfx
