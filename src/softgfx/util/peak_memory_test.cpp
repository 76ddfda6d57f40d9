// peak_resident_bytes against a second source: the high-water mark is at least the resident size
// the kernel reports now (/proc/self/statm, in pages), in the same unit (bytes), and
// never falls.
#include <softgfx/util/peak_memory.h>

#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

TEST(PeakMemory, IsAtLeastTheResidentSizeNowAndNeverFalls) {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t size_pages = 0, resident_pages = 0;
  if (!(statm >> size_pages >> resident_pages)) GTEST_SKIP() << "no /proc/self/statm";
  const auto page = static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
  const std::uint64_t resident = resident_pages * page;
  const std::uint64_t peak = peak_resident_bytes();
  // The kernel keeps its resident-page counters in per-thread and per-CPU batches (synced every
  // few dozen faults), so two reads of them may disagree by a few pages: up to 256 allowed here,
  // far below the factor 1024 that kilobytes taken for bytes would give.
  EXPECT_GE(peak + 256 * page, resident);
  // (Kilobytes taken for bytes would be 1024 times too small.)
  EXPECT_GT(size_pages, 0u);
  EXPECT_GE(peak_resident_bytes(), peak);
}

}  // namespace
}  // namespace softgfx
