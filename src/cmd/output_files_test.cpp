// Every output of every command is checked before the work starts (cmd/output_files.h): an
// unwritable one is exit 1 with nothing written, two outputs naming one file are exit 2; and
// transform's overflow to infinity is exit 2.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "cmd/cli_test_util.h"
#include "cmd/output_files.h"
#include <softgfx/util/error.h>

namespace softgfx::cli {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::is_contract_error;
using testing::run_cli;

using OutputFilesCli = testing::ScratchDirTest;

// The files in the scratch folder (a failed command leaves none, not even a temporary).
std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

const std::vector<std::string> kSmallRender = {"render", "--width", "8", "--height", "6", "--shadows", "off", "--quiet"};

TEST_F(OutputFilesCli, AnUnwritableDepthOutputFailsBeforeRendering) {
  std::vector<std::string> args = kSmallRender;
  args.insert(args.end(), {"-o", path("good.png"), "--depth-out", path("missing/d.pfm")});
  const CliResult r = run_cli(args);
  EXPECT_TRUE(is_contract_error(r, 1)) << r.status << " " << r.err;
  EXPECT_NE(r.err.find("--depth-out: cannot write '" + path("missing/d.pfm") + "'"), std::string::npos) << r.err;
  EXPECT_TRUE(files_in(dir_).empty()) << "good.png was written before the failure";
  // The same for an unwritable image with a writable depth output.
  args = kSmallRender;
  args.insert(args.end(), {"-o", path("missing/x.png"), "--depth-out", path("d.pfm")});
  EXPECT_TRUE(is_contract_error(run_cli(args), 1));
  EXPECT_TRUE(files_in(dir_).empty());
  // A directory as the output is an I/O error too.
  fs::create_directory(dir_ / "sub.png");
  args = kSmallRender;
  args.insert(args.end(), {"-o", path("sub.png")});
  const CliResult d = run_cli(args);
  EXPECT_TRUE(is_contract_error(d, 1)) << d.err;
  EXPECT_NE(d.err.find("is a directory"), std::string::npos) << d.err;
  EXPECT_EQ(files_in(dir_), std::vector<std::string>{"sub.png"});
}

TEST_F(OutputFilesCli, IdenticalOutputPathsAreRefused) {
  const fs::path old = fs::current_path();
  fs::current_path(dir_);
  const std::vector<std::vector<std::string>> spellings = {
      {"X.pfm", "X.pfm"}, {"X.pfm", "./X.pfm"}, {"X.pfm", path("X.pfm")}, {"sub/../X.pfm", "X.pfm"}};
  fs::create_directory("sub");
  for (const auto& sp : spellings) {
    std::vector<std::string> args = kSmallRender;
    args.insert(args.end(), {"-o", sp[0], "--depth-out", sp[1]});
    const CliResult r = run_cli(args);
    EXPECT_TRUE(is_contract_error(r)) << sp[0] << " " << sp[1] << ": " << r.status << " " << r.err;
    EXPECT_NE(r.err.find("is the same file as -o"), std::string::npos) << r.err;
  }
  // A symbolic link to the image is the same file.
  { std::ofstream("X.pfm") << "old"; }
  fs::create_symlink("X.pfm", "link.pfm");
  std::vector<std::string> args = kSmallRender;
  args.insert(args.end(), {"-o", "X.pfm", "--depth-out", "link.pfm"});
  EXPECT_TRUE(is_contract_error(run_cli(args)));
  // Distinct files still work, and both are written.
  args = kSmallRender;
  args.insert(args.end(), {"-o", "img.pfm", "--depth-out", "depth.pfm"});
  const CliResult ok = run_cli(args);
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(fs::exists("img.pfm") && fs::exists("depth.pfm"));
  fs::current_path(old);
}

TEST_F(OutputFilesCli, EveryCommandChecksItsOutputFirst) {
  const std::string bad = path("missing/out.png");
  const std::string svg = write("a.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"4\" height=\"4\"/>");
  const std::vector<std::vector<std::string>> commands = {
      {"draw", "line", "0", "0", "3", "2", "--png", bad},
      {"fill", "polygon", "0,0 4,0 0,4", "--png", bad},
      {"clip", "line", "0", "0", "5", "5", "--window", "1", "1", "4", "4", "--png", bad},
      {"clip", "polygon", "0,0 4,0 0,4", "--window", "1", "1", "4", "4", "--png", bad},
      {"render2d", svg, "-o", bad},
      {"wireframe", "teapot", "-o", bad, "--width", "8", "--height", "8"},
  };
  for (const auto& args : commands) {
    const CliResult r = run_cli(args);
    EXPECT_TRUE(is_contract_error(r, 1)) << args[0] << " " << args[1] << ": " << r.status << " " << r.err;
    EXPECT_NE(r.err.find("cannot write '" + bad + "'"), std::string::npos) << r.err;
  }
  // fill flood reads its input first, then must be able to write: checked before the fill.
  std::vector<std::string> render = kSmallRender;
  render.insert(render.end(), {"-o", path("in.png")});
  ASSERT_EQ(run_cli(render).status, 0);
  const CliResult flood = run_cli({"fill", "flood", path("in.png"), "1", "1", "--color", "255,0,0", "-o", bad});
  EXPECT_TRUE(is_contract_error(flood, 1)) << flood.err;
  EXPECT_EQ(files_in(dir_), (std::vector<std::string>{"a.svg", "in.png"}));
}

TEST(OutputFiles, WriteOutputFilesRemovesTheEarlierOnesWhenALaterOneFails) {
  const fs::path dir = fs::temp_directory_path() / "softgfx_output_files_rollback";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string first = (dir / "first.txt").string();
  EXPECT_THROW(write_output_files({{first, [&] { std::ofstream(first) << "x"; }},
                                   {(dir / "second").string(), [] { throw Error("disk full", ErrorKind::Io); }}}),
               Error);
  EXPECT_FALSE(fs::exists(first));
  fs::remove_all(dir);
}

TEST(TransformOverflow, InfinityIsExitTwo) {
  // The image of a point overflows: 1e200 · 1e200.
  const CliResult p = run_cli({"transform", "scale(1e200,1e200)", "--apply", "1e200,1e200", "--json"});
  EXPECT_TRUE(is_contract_error(p)) << p.status << " " << p.out << p.err;
  EXPECT_NE(p.err.find("--apply: point 1 overflows"), std::string::npos) << p.err;
  // The matrix itself overflows.
  const CliResult m = run_cli({"transform", "scale(1e200,1e200) scale(1e200,1e200)", "--json"});
  EXPECT_TRUE(is_contract_error(m)) << m.status << " " << m.out << m.err;
  EXPECT_NE(m.err.find("the transform overflows"), std::string::npos) << m.err;
  // Large but finite stays fine.
  const CliResult ok = run_cli({"transform", "scale(1e200,1e200)", "--apply", "1e100,-1e100", "--json"});
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_DOUBLE_EQ(ok.json()["points"][0][0].get<double>(), 1e300);
  EXPECT_DOUBLE_EQ(ok.json()["points"][0][1].get<double>(), -1e300);
}

}  // namespace
}  // namespace softgfx::cli
