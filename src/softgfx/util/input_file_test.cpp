// Input files: only regular files are read (FIFOs, devices and directories are Io Errors naming
// the path and why, decided before anything blocks or is read), and whole-file reads are capped.
#include <softgfx/util/input_file.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <random>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <softgfx/util/error.h>

namespace softgfx {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("softgfx_input_file_" + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

struct Outcome {
  int status = 0;  // 0: read, else the Error's exit status
  std::string message;
};

Outcome read(const std::string& path, std::uint64_t cap = 1 << 20) {
  try {
    const std::string text = read_input_file(path, cap, "a test file");
    return {0, text};
  } catch (const Error& e) {
    return {e.exit_status(), e.what()};
  }
}

// Reads `path` on another thread.  Should the read block (the fault this guards against), the
// FIFO gets a writer that closes at once, which ends the blocked open or read, and the test fails
// instead of hanging.  The wait is a hang detector, not a speed assertion.
Outcome read_without_hanging(const std::string& path) {
  auto pending = std::async(std::launch::async, [path] { return read(path); });
  if (pending.wait_for(std::chrono::seconds(20)) != std::future_status::ready) {
    ADD_FAILURE() << "reading " << path << " blocked";
    const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK);
    if (fd >= 0) ::close(fd);
  }
  return pending.get();
}

TEST(InputFile, RelativePathsAreNamedWithTheFileTheyResolveTo) {
  EXPECT_EQ(quoted_path("/abs/x.json"), "'/abs/x.json'");
  const fs::path cwd = fs::current_path();
  EXPECT_EQ(quoted_path("a/../b.json"), "'a/../b.json' (" + (cwd / "b.json").string() + ")");
  EXPECT_EQ(quoted_path("x.json"), "'x.json' (" + (cwd / "x.json").string() + ")");
  try {
    InputFile f("softgfx-no-such-file.json");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read 'softgfx-no-such-file.json' (" + (cwd / "softgfx-no-such-file.json").string() +
                                         "): No such file or directory");
    EXPECT_EQ(e.exit_status(), 1);
  }
}

TEST(InputFile, RegularFileIsReadWhole) {
  TempDir dir;
  std::ofstream(dir.file("a.txt")) << "hello\nworld\n";
  const Outcome r = read(dir.file("a.txt"));
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.message, "hello\nworld\n");
  std::ofstream(dir.file("empty.txt")).flush();
  EXPECT_EQ(read(dir.file("empty.txt")).message, "");
  // A symbolic link to a regular file is that file.
  fs::create_symlink(dir.file("a.txt"), dir.file("link.txt"));
  EXPECT_EQ(read(dir.file("link.txt")).message, "hello\nworld\n");
}

TEST(InputFile, MissingFileNamesThePathAndTheReason) {
  const Outcome r = read("/nonexistent/softgfx/scene.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.message, "cannot read '/nonexistent/softgfx/scene.json': No such file or directory");
}

TEST(InputFile, DirectoryIsAnIoError) {
  TempDir dir;
  const Outcome r = read(dir.path.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.message, "cannot read '" + dir.path.string() + "': Is a directory");
}

// A FIFO with no writer: opening it for reading would block for ever.  It is refused without
// being opened.
TEST(InputFile, FifoIsRefusedWithoutBlocking) {
  TempDir dir;
  const std::string fifo = dir.file("pipe.json");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const Outcome r = read_without_hanging(fifo);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.message, "cannot read '" + fifo + "': not a regular file (it is a FIFO or pipe); only regular files are read");
  // Through a symbolic link, the same.
  fs::create_symlink(fifo, dir.file("link.json"));
  EXPECT_EQ(read_without_hanging(dir.file("link.json")).status, 1);
  // InputFile (the image decoders' opener) too.
  EXPECT_THROW(InputFile{fifo}, Error);
}

// /dev/zero never ends: reading it whole would grow memory without bound.  A link to it (as a
// mesh or scene path might be) and /dev/stdin redirected from it are the same character device.
TEST(InputFile, CharacterDeviceIsRefused) {
  TempDir dir;
  fs::create_symlink("/dev/zero", dir.file("zero.obj"));
  for (const std::string& path : {std::string("/dev/zero"), dir.file("zero.obj")}) {
    const Outcome r = read(path);
    EXPECT_EQ(r.status, 1) << path;
    EXPECT_EQ(r.message,
              "cannot read '" + path + "': not a regular file (it is a character device); only regular files are read");
  }
  EXPECT_EQ(read("/dev/null").status, 1);
}

TEST(InputFile, SizeCapIsABadInputErrorNamingTheLimit) {
  TempDir dir;
  std::ofstream(dir.file("ten.txt")) << "0123456789";
  EXPECT_EQ(read(dir.file("ten.txt"), 10).message, "0123456789");
  const Outcome r = read(dir.file("ten.txt"), 9);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.message, dir.file("ten.txt") + ": the file has 10 bytes, more than the 9 allowed for a test file");
  // A large (sparse) file is refused by its size, before anything is allocated or read.
  std::ofstream(dir.file("big.txt")).flush();
  fs::resize_file(dir.file("big.txt"), std::uint64_t{1} << 36);
  const Outcome big = read(dir.file("big.txt"), 1 << 20);
  EXPECT_EQ(big.status, 2);
  EXPECT_NE(big.message.find("the file has 68719476736 bytes, more than the 1048576 allowed"), std::string::npos)
      << big.message;
}

TEST(InputFile, UnreadableFileIsAnIoError) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads any file";
  TempDir dir;
  std::ofstream(dir.file("secret.txt")) << "x";
  fs::permissions(dir.file("secret.txt"), fs::perms::none);
  const Outcome r = read(dir.file("secret.txt"));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.message, "cannot read '" + dir.file("secret.txt") + "': Permission denied");
}

}  // namespace
}  // namespace softgfx
