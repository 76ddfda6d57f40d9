// The mapped input file: the same bytes as read_input_file, the same errors (a missing file, a
// directory, a file over the cap), and no mapping for an empty file.
#include <softgfx/util/mapped_input_file.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include <softgfx/util/error.h>
#include <softgfx/util/input_file.h>

namespace softgfx {
namespace {

namespace fs = std::filesystem;

struct MappedTestDir {
  fs::path path;
  MappedTestDir() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("softgfx_mapped_file_" + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~MappedTestDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string p = (path / name).string();
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
};

// The error message and exit status of fn, or "" and 0.
template <class Fn>
std::pair<std::string, int> mapped_error_of(Fn&& fn) {
  try {
    fn();
  } catch (const Error& e) {
    return {e.what(), e.exit_status()};
  }
  return {"", 0};
}

TEST(MappedInputFile, MapsTheBytesReadInputFileReads) {
  MappedTestDir d;
  std::string bytes;
  std::mt19937 rng(3);
  for (int i = 0; i < 100'000; ++i) bytes += static_cast<char>(rng() % 256);  // NULs too
  const std::string p = d.write("a.bin", bytes);
  const MappedInputFile m(p, 1 << 20, "a test file");
  ASSERT_TRUE(m.mapped());
  EXPECT_EQ(m.text(), read_input_file(p, 1 << 20, "a test file"));
  EXPECT_EQ(m.text().size(), 100'000u);
}

TEST(MappedInputFile, EmptyFileIsNotMapped) {
  MappedTestDir d;
  const MappedInputFile m(d.write("empty", ""), 10, "a test file");
  EXPECT_FALSE(m.mapped());
  EXPECT_TRUE(m.text().empty());
}

TEST(MappedInputFile, ErrorsAreReadInputFiles) {
  MappedTestDir d;
  const std::string big = d.write("big", std::string(11, 'x'));
  for (const std::string& p : {big, (d.path / "missing").string(), d.path.string()}) {
    const auto mapped = mapped_error_of([&] { MappedInputFile m(p, 10, "a test file"); });
    const auto read = mapped_error_of([&] { read_input_file(p, 10, "a test file"); });
    EXPECT_FALSE(read.first.empty()) << p;
    EXPECT_EQ(mapped, read) << p;
  }
  // Over the cap is bad input (2); a missing file or a directory an I/O error (1).
  EXPECT_EQ(mapped_error_of([&] { MappedInputFile m(big, 10, "a test file"); }).second, 2);
  EXPECT_EQ(mapped_error_of([&] { MappedInputFile m(d.path.string(), 10, "a test file"); }).second, 1);
}

}  // namespace
}  // namespace softgfx
