// prefault_pages: the pages of a fresh range are mapped by the call, so that writing them then
// takes (almost) no page faults, where the same writes to an untouched range take one per page;
// the contents of memory already written stay as they were.
#include <softgfx/util/prefault.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#if defined(__linux__) && !defined(__EMSCRIPTEN__)
#include <sys/mman.h>
#include <sys/resource.h>
#endif

namespace softgfx {
namespace {

TEST(Prefault, KeepsTheContentsAndIgnoresSmallOrEmptyRanges) {
  std::vector<unsigned char> bytes(kPrefaultMin * 3 + 123);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<unsigned char>(i * 7 + 1);
  (void)prefault_pages(bytes.data() + 5, bytes.size() - 5);  // unaligned start
  for (std::size_t i = 0; i < bytes.size(); ++i) ASSERT_EQ(bytes[i], static_cast<unsigned char>(i * 7 + 1)) << i;
  EXPECT_FALSE(prefault_pages(nullptr, kPrefaultMin * 4));
  EXPECT_FALSE(prefault_pages(bytes.data(), kPrefaultMin - 1));
  EXPECT_FALSE(prefault_pages(bytes.data(), 0));
}

#if defined(__linux__) && !defined(__EMSCRIPTEN__)
long prefault_test_minor_faults() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return u.ru_minflt;
}

// The minor faults of writing every byte of [p, p + bytes).
long faults_of_writing(unsigned char* p, std::size_t bytes) {
  const long before = prefault_test_minor_faults();
  std::memset(p, 0x5a, bytes);
  return prefault_test_minor_faults() - before;
}

TEST(Prefault, MapsTheFreshPagesThatTheWritesWouldFault) {
  constexpr std::size_t kBytes = std::size_t{512} << 10;  // 128 pages of 4 KiB, no huge page
  void* a = mmap(nullptr, kBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  void* b = mmap(nullptr, kBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  void* const failed = reinterpret_cast<void*>(std::intptr_t{-1});  // MAP_FAILED
  ASSERT_NE(a, failed);
  ASSERT_NE(b, failed);
  const long untouched = faults_of_writing(static_cast<unsigned char*>(b), kBytes);
  const bool mapped = prefault_pages(a, kBytes);
  const long prefaulted = faults_of_writing(static_cast<unsigned char*>(a), kBytes);
  munmap(a, kBytes);
  munmap(b, kBytes);
  if (!mapped) GTEST_SKIP() << "the kernel has no MADV_POPULATE_WRITE";
  // One per page, or per block where the kernel maps small folios of several pages (mTHP).
  EXPECT_GE(untouched, 8);
  EXPECT_LE(prefaulted, untouched / 4);
}
#endif

}  // namespace
}  // namespace softgfx
