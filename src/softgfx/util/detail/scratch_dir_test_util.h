// A test's scratch folder: a fresh directory of its own, removed with everything in it when the
// object goes (also when an assertion ends the test early), so the tests leave nothing behind.
// Invariant: the directory exists for the object's whole lifetime and belongs to it alone.
#pragma once

#include <filesystem>
#include <random>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

namespace softgfx {

class TestScratchDir {
 public:
  TestScratchDir() {
    std::random_device rd;
    // tmpfs where there is one: some tests write thousands of small files, and a disk file
    // system's journalling would make them I/O-bound.
    std::error_code ec;
    const std::filesystem::path base =
        std::filesystem::is_directory("/dev/shm", ec) && ::access("/dev/shm", W_OK) == 0
            ? std::filesystem::path("/dev/shm")
            : std::filesystem::temp_directory_path();
    dir_ = base / ("softgfx_test_" + std::to_string(::getpid()) + "_" + std::to_string(rd()));
    std::filesystem::create_directories(dir_);
  }
  ~TestScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  TestScratchDir(const TestScratchDir&) = delete;
  TestScratchDir& operator=(const TestScratchDir&) = delete;
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  const std::filesystem::path& dir() const { return dir_; }
  // Names of the files in the directory (to check that nothing was left behind).
  std::vector<std::string> files() const {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(dir_)) out.push_back(e.path().filename().string());
    return out;
  }

 private:
  std::filesystem::path dir_;
};

}  // namespace softgfx
