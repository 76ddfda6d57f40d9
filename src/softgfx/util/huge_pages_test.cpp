// The huge-page advice changes nothing but the paging: contents kept, capacities as reserved, and
// ranges without a whole 2 MiB page (or no memory at all) are accepted.
#include <softgfx/util/huge_pages.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

namespace softgfx {
namespace {

TEST(HugePages, ReservationKeepsTheContentsAndGivesTheCapacity) {
  std::vector<std::uint32_t> v{7, 8, 9};
  reserve_huge_pages(v, std::size_t{3} << 20);  // 12 MiB: several whole huge pages inside
  ASSERT_GE(v.capacity(), std::size_t{3} << 20);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0], 7u);
  EXPECT_EQ(v[2], 9u);
  for (std::uint32_t i = 0; i < (3u << 20); ++i) v.push_back(i * 2654435761u);
  std::uint64_t sum = 0;
  for (std::size_t i = 3; i < v.size(); ++i) sum += v[i] == static_cast<std::uint32_t>((i - 3) * 2654435761u);
  EXPECT_EQ(sum, std::uint64_t{3} << 20);
  const std::size_t capacity = v.capacity();
  reserve_huge_pages(v, 10);  // smaller than the capacity: nothing happens
  EXPECT_EQ(v.capacity(), capacity);
}

TEST(HugePages, SmallOrEmptyRangesAreAccepted) {
  advise_huge_pages(nullptr, 0);
  advise_huge_pages(nullptr, std::size_t{4} << 20);
  std::vector<char> small(100, 'x');
  advise_huge_pages(small.data(), small.size());
  EXPECT_EQ(small[99], 'x');
  std::vector<double> empty;
  reserve_huge_pages(empty, 0);
  EXPECT_TRUE(empty.empty());
}

TEST(HugePages, AllocatorAlignsLargeArraysToWholeHugePages) {
  std::vector<std::uint64_t, HugePageAllocator<std::uint64_t>> big;
  big.reserve(kHugePageMin / sizeof(std::uint64_t) + 1);  // just above the threshold
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(big.data()) % kHugePage, 0u);
  for (std::uint64_t i = 0; i < 3'000'000; ++i) big.push_back(i * i);  // regrows through new blocks
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(big.data()) % kHugePage, 0u);
  EXPECT_EQ(big[1234567], 1234567ull * 1234567ull);
  EXPECT_EQ(big.back(), 2999999ull * 2999999ull);
  std::vector<int, HugePageAllocator<int>> small{1, 2, 3};  // below the threshold: operator new
  small.push_back(4);
  EXPECT_EQ(small[3], 4);
  const std::vector<int, HugePageAllocator<int>> copy = small;
  EXPECT_EQ(copy, small);
}

// Whether the mapping that holds address p carries the MADV_HUGEPAGE flag ("hg" among the
// VmFlags of /proc/self/smaps); -1 where there is no such file or mapping.
int huge_page_flag_at(const void* p) {
  std::ifstream smaps("/proc/self/smaps");
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> lo >> dash >> hi && dash == '-' && line.find(':') > line.find(' ')) {
      inside = lo <= a && a < hi;
    } else if (inside && line.rfind("VmFlags:", 0) == 0) {
      return line.find(" hg") != std::string::npos ? 1 : 0;
    }
  }
  return -1;
}

// Up to kHugePageAdviceMax the advice is given, above it not (a process taking much fresh huge-page
// memory stalls now and then).
TEST(HugePages, AdviceOnlyUpToTheCap) {
  void* small = allocate_huge_pages(4 * kHugePage);
  void* large = allocate_huge_pages(kHugePageAdviceMax + kHugePage);
  const int small_flag = huge_page_flag_at(static_cast<char*>(small) + kHugePage);
  const int large_flag = huge_page_flag_at(static_cast<char*>(large) + kHugePage);
  free_huge_pages(small, 4 * kHugePage);
  free_huge_pages(large, kHugePageAdviceMax + kHugePage);
  if (small_flag != 1) GTEST_SKIP() << "no transparent huge pages here (or no /proc/self/smaps)";
  EXPECT_EQ(large_flag, 0);
}

// A block over the cap is a mapping of its own: 2 MiB-aligned, writable to its last byte, and
// never flagged for huge pages even after freed blocks below the cap (advised) would have served it.
TEST(HugePages, BlocksOverTheCapAreAlignedAndUnadvised) {
  const std::size_t bytes = kHugePageAdviceMax + 3 * kHugePage / 2;
  for (int round = 0; round < 3; ++round) {
    void* small = allocate_huge_pages(kHugePageAdviceMax - kHugePage);
    static_cast<char*>(small)[0] = 1;
    free_huge_pages(small, kHugePageAdviceMax - kHugePage);
    auto* large = static_cast<char*>(allocate_huge_pages(bytes));
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(large) % kHugePage, 0u);
    large[0] = 1;
    large[bytes - 1] = 2;
    EXPECT_EQ(large[0] + large[bytes - 1], 3);
    const int flag = huge_page_flag_at(large + kHugePage);
    free_huge_pages(large, bytes);
    if (flag >= 0) {
      EXPECT_EQ(flag, 0);
    }
  }
}

}  // namespace
}  // namespace softgfx
