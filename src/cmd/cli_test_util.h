// In-process CLI runner for tests: captures stdout, stderr and the exit status of
// softgfx::cli::run, and parses stdout as JSON when asked.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>  // getpid

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cmd/cli.h"
#include "cmd/image_files.h"

#include <softgfx/image/image.h>
#include <softgfx/util/error.h>

namespace softgfx::cli::testing {

struct CliResult {
  int status = -1;
  std::string out, err;
  nlohmann::json json() const { return nlohmann::json::parse(out); }
};

using Result = CliResult;

inline CliResult run_cli(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  CliResult r;
  r.status = run(args, out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

// Runs with --json appended; expects success and returns the parsed object (empty on failure).
inline nlohmann::json run_json(std::vector<std::string> args) {
  args.push_back("--json");
  const CliResult r = run_cli(args);
  EXPECT_EQ(r.status, 0) << r.err;
  return r.status == 0 ? nlohmann::json::parse(r.out) : nlohmann::json{};
}

// The contract's error shape: status 2, nothing on stdout, one stderr line "softgfx: error: ...".
inline bool is_contract_error(const CliResult& r, int status = 2) {
  if (r.status != status || !r.out.empty()) return false;
  if (r.err.rfind("softgfx: error: ", 0) != 0) return false;
  return r.err.find('\n') == r.err.size() - 1;
}

// A fixture with a scratch folder of its own per test, removed afterwards.
class ScratchDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("softgfx_" + std::string(info->test_suite_name()) + "_" + std::string(info->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return path(name);
  }
  std::filesystem::path dir_;
};

// Whether this build writes image files (the end-to-end tests that need them are skipped
// without PNG support).
inline bool image_files_available() {
  const std::string probe =
      (std::filesystem::temp_directory_path() / ("softgfx_image_probe_" + std::to_string(::getpid()) + ".png")).string();
  try {
    save_image_file(Image(1, 1), probe);
  } catch (const Error&) {
    return false;
  }
  std::filesystem::remove(probe);
  return true;
}

}  // namespace softgfx::cli::testing
