// `softgfx render`'s flags come from one list (flag_names.cpp) for every field of the library's
// option table: its help speaks of flags where the table names fields, its warnings and errors
// use the same names, and radiosity's --display binds like the rest.
#include "cmd/flag_names.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

#include "cmd/cli_test_util.h"

#include <softgfx/pipeline/render_scene.h>
#include <softgfx/util/detail/scratch_dir_test_util.h>

namespace softgfx::cli {
namespace {

using testing::CliResult;
using testing::run_cli;

TEST(RenderFlags, EveryOptionOfTheTableHasOneFlag) {
  std::set<std::string_view> flags;
  for (const OptionDescriptor& d : render_option_descriptors()) {
    const std::string_view flag = flag_of(flag_names_of("render"), d.field);
    ASSERT_FALSE(flag.empty()) << d.field;
    EXPECT_TRUE(flags.insert(flag).second) << flag << " twice";
    // The field with '-' for '_', but for the two the CLI has always named otherwise.
    std::string expected = "--" + std::string(d.field);
    for (char& c : expected)
      if (c == '_') c = '-';
    if (d.field == "hybrid_crease_deg") expected = "--crease-angle";
    EXPECT_EQ(flag, expected) << d.field;
  }
  EXPECT_EQ(flag_of(flag_names_of("render"), "keep_depth"), "--depth-out");
  EXPECT_TRUE(flag_of(flag_names_of("render"), "no_such_field").empty());
}

TEST(RenderFlags, TheHelpNamesFlagsWhereTheTableNamesFields) {
  const CliResult r = run_cli({"render", "--help"});
  ASSERT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("the view depths of an earlier --depth-out (.pfm)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(with --depth-in: the image that depth belongs"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("raster, --shading hybrid: degrees"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find('`'), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--display"), std::string::npos) << r.out;
  // The library's own text keeps the field names, and any front end may put its own there.
  const OptionDescriptor& d = render_option("color_in");
  EXPECT_NE(d.help.find("`depth_in`"), std::string_view::npos);
  EXPECT_EQ(render_option_help(d, [](std::string_view f) { return "<" + std::string(f) + ">"; }),
            "raster: draw into this image instead of the background (with <depth_in>: the image that depth belongs to)");
}

TEST(RenderFlags, TheDepthTestsErrorIsUnderItsFlag) {
  const std::string out = ::testing::TempDir() + "/render_flags_dt.png";
  const CliResult r = run_cli({"render", "--width", "8", "--height", "8", "--depth-test", "closer", "-o", out});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("softgfx: error: --depth-test: unknown depth test 'closer' (expected ", 0), 0u) << r.err;
}

TEST(RenderFlags, RadiosityDisplayAndTheRayTracersOptions) {
  const TestScratchDir scratch;
  const std::string out = scratch.path("render_flags_rad.png");
  const std::vector<std::string> base = {"render",  "--method", "radiosity", "--patch-size", "120", "--width", "16",
                                         "--height", "16",      "-o",        out};
  auto with = [&](std::vector<std::string> more) {
    std::vector<std::string> a = base;
    a.insert(a.end(), more.begin(), more.end());
    return run_cli(a);
  };
  // The ray tracer's samples serve the ray-traced display, and are ignored by the raster one.
  CliResult r = with({"--display", "raytrace", "--samples", "2"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  r = with({"--samples", "2"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "softgfx: warning: --samples applies to --display raytrace only; ignored\n");
  r = with({"--display", "pathtrace"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "softgfx: error: --display: 'pathtrace' is not one of raster, raytrace\n");
  r = run_cli({"render", "--width", "8", "--height", "8", "--display", "raytrace", "-o", out});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "softgfx: warning: --display applies to --method radiosity only; ignored\n");
  // As before for the ray tracer itself.
  r = run_cli({"render", "--width", "8", "--height", "8", "--samples", "2", "-o", out});
  EXPECT_EQ(r.err, "softgfx: warning: --samples applies to --method raytrace only; ignored\n");
}

}  // namespace
}  // namespace softgfx::cli
