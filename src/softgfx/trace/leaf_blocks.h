// The memory of a scene's BVH build and of its leaf blocks of four triangles, one allocation for
// both: the builder works in it first (its records and, on a pool, its subtrees' nodes), and once
// the tree is built and the records are dead the blocks are written over them, into pages the
// records already faulted in (a fresh page costs a fault and the kernel's zeroing: for the 10 MB
// of blocks of a mesh of 10⁵ triangles, as much as the build's arithmetic on a loaded machine).
// Invariant: the first size() blocks are written; the memory beyond them is never read.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <span>

#include <softgfx/trace/triangle4.h>
#include <softgfx/util/huge_pages.h>

namespace softgfx::trace {

class LeafBlocks {
 public:
  LeafBlocks() = default;
  // Room for max(bytes, blocks · 144) bytes, huge-page advice on none of it yet (advise()).
  LeafBlocks(std::size_t bytes, std::size_t blocks) : bytes_(std::max(bytes, blocks * sizeof(Triangle4))) {
    data_ = static_cast<std::byte*>(allocate_huge_pages(bytes_));
  }
  ~LeafBlocks() { release(); }
  LeafBlocks(const LeafBlocks& o) : LeafBlocks(o.size_ * sizeof(Triangle4), 0) {
    if (o.size_ != 0) std::memcpy(data_, o.data_, o.size_ * sizeof(Triangle4));
    size_ = o.size_;
  }
  LeafBlocks(LeafBlocks&& o) noexcept : data_(o.data_), bytes_(o.bytes_), size_(o.size_) { o.forget(); }
  LeafBlocks& operator=(LeafBlocks o) noexcept {
    std::swap(data_, o.data_);
    std::swap(bytes_, o.bytes_);
    std::swap(size_, o.size_);
    return *this;
  }

  // Asks for huge pages on the first `bytes` (rounded up to the whole 2 MiB pages the buffer
  // holds), before they are first touched (util/huge_pages.h; its size cap applies).
  void advise(std::size_t bytes) const {
    if (bytes_ < kHugePageMin) return;
    advise_huge_pages(data_, std::min(bytes_, (bytes + kHugePage - 1) / kHugePage * kHugePage));
  }
  std::span<std::byte> memory() const { return {data_, bytes_}; }
  // The blocks: room for memory().size() / 144 of them, the first `count` written by the caller.
  Triangle4* blocks() const { return reinterpret_cast<Triangle4*>(data_); }
  void set_size(std::size_t count) { size_ = count; }
  std::size_t size() const { return size_; }
  const Triangle4& operator[](std::size_t i) const { return blocks()[i]; }

 private:
  void release() {
    if (data_ != nullptr) free_huge_pages(data_, bytes_);
    forget();
  }
  void forget() {
    data_ = nullptr;
    bytes_ = size_ = 0;
  }
  std::byte* data_ = nullptr;
  std::size_t bytes_ = 0;
  std::size_t size_ = 0;
};

}  // namespace softgfx::trace
