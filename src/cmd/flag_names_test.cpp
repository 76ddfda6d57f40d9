// The CLI's names for the library's fields: a library error about a field reaches the user under
// the command's flag, the other fields its detail names too, and every other error unchanged.
#include "cmd/flag_names.h"

#include <string>

#include <gtest/gtest.h>

#include "cmd/cli_test_util.h"

#include <softgfx/util/detail/scratch_dir_test_util.h>

namespace softgfx::cli {
namespace {

TEST(FlagNames, AFieldErrorTakesTheCommandsFlag) {
  const Error e("max_depth", "must be at least 0", ErrorKind::BadInput);
  const Error cli = with_flag_names(e, flag_names_of("render"));
  EXPECT_STREQ(cli.what(), "--max-depth: must be at least 0");
  EXPECT_EQ(cli.field(), "--max-depth");
  EXPECT_EQ(cli.detail(), "must be at least 0");
  EXPECT_EQ(cli.exit_status(), 2);
}

TEST(FlagNames, OtherFieldsTheDetailNamesAreRenamedToo) {
  const Error e("visibility", "painter", "depth_in and color_in need the z-buffer", ErrorKind::BadInput);
  EXPECT_STREQ(with_flag_names(e, flag_names_of("render")).what(),
               "--visibility painter: --depth-in and --color-in need the z-buffer");
  // Only identifiers with an '_' are taken for fields in a detail: plain words stay words.
  const Error words("depth_test", "samples of the visibility need depth_test", ErrorKind::BadInput);
  EXPECT_STREQ(with_flag_names(words, flag_names_of("render")).what(),
               "--depth-test: samples of the visibility need --depth-test");
}

TEST(FlagNames, OtherErrorsPassUnchanged) {
  // No field; a field the command does not name; a command without flags for the library's fields.
  const Error plain("maxdepth must be at least 0");
  EXPECT_STREQ(with_flag_names(plain, flag_names_of("render")).what(), "maxdepth must be at least 0");
  const Error other("--max-depth", "'x' is not a whole number", ErrorKind::BadInput);
  EXPECT_STREQ(with_flag_names(other, flag_names_of("render")).what(), "--max-depth: 'x' is not a whole number");
  const Error io("max_depth", "cannot be read", ErrorKind::Io);
  EXPECT_STREQ(with_flag_names(io, flag_names_of("color")).what(), "max_depth: cannot be read");
  EXPECT_EQ(with_flag_names(io, flag_names_of("render")).exit_status(), 1);
  EXPECT_TRUE(flag_names_of("no-such-command").empty());
}

TEST(FlagNames, AnErrorAboutNoFieldHasTheFieldsItsAdviceNamesRenamed) {
  const Error advice("radiosity: more than 5 patches at patch size 0.1 (choose a larger patch_size)");
  const Error cli = with_flag_names(advice, flag_names_of("render"));
  EXPECT_STREQ(cli.what(), "radiosity: more than 5 patches at patch size 0.1 (choose a larger --patch-size)");
  EXPECT_TRUE(cli.field().empty());
  EXPECT_EQ(cli.exit_status(), 2);
  // Under a command that has no such field, the advice stays as the library wrote it.
  EXPECT_STREQ(with_flag_names(advice, flag_names_of("draw")).what(), advice.what());
}

TEST(FlagNames, NamingFlagsRunsAndRenames) {
  EXPECT_EQ(naming_flags(flag_names_of("draw"), [] { return 7; }), 7);
  try {
    naming_flags(flag_names_of("draw"), [] { fail_field("zoom", "2000 is out of range (1..1024)"); });
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "--zoom: 2000 is out of range (1..1024)");
  }
}

TEST(FlagNames, EveryCommandsFlagsAreFlagsOfThatCommand) {
  // Each flag a command maps a field to is one the command accepts (its --help lists it).
  for (const char* command : {"render", "draw", "fill", "clip", "render2d", "wireframe"}) {
    std::string help;
    if (std::string(command) == "draw" || std::string(command) == "fill" || std::string(command) == "clip") {
      for (const char* sub : {"line", "circle", "polygon"}) {
        const testing::Result r = testing::run_cli({command, sub, "--help"});
        if (r.status == 0) help += r.out;
      }
    } else {
      help = testing::run_cli({command, "--help"}).out;
    }
    for (const FieldFlag& f : flag_names_of(command))
      EXPECT_NE(help.find(std::string(f.flag)), std::string::npos) << command << " " << f.flag;
  }
}

TEST(FlagNames, LibraryFieldErrorsReachTheUserUnderTheFlags) {
  // The lattice picture's size (library field "region") and the visibility method's refusal of
  // z-buffer options (field "visibility" with its value, fields named in the detail).
  const TestScratchDir scratch;
  const std::string dir = scratch.dir().string();
  testing::Result r = testing::run_cli({"draw", "line", "0", "0", "20000", "0", "--png", dir + "/flag_names_big.png"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "softgfx: error: --png: the image would be 20001x1 pixels (at most 16384x16384)\n");
  r = testing::run_cli({"draw", "line", "0", "0", "100", "0", "--png", dir + "/flag_names_zoom.png", "--zoom", "200"});
  EXPECT_EQ(r.err, "softgfx: error: --zoom: the image would be 20600x600 pixels (at most 16384x16384)\n");
  const std::string depth = dir + "/flag_names_depth.pfm";
  r = testing::run_cli({"render", "--width", "16", "--height", "16", "-o", dir + "/flag_names_a.png", "--depth-out", depth});
  ASSERT_EQ(r.status, 0) << r.err;
  r = testing::run_cli({"render", "--visibility", "bsp", "--depth-in", depth, "-o", dir + "/flag_names_b.png"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "softgfx: error: --visibility bsp: --depth-in and --color-in need the z-buffer\n");
  // Radiosity's advice names the patch_size field; the user reads the flag.
  r = testing::run_cli({"render", "--method", "radiosity", "--patch-size", "0.4", "--width", "8", "--height", "8", "-o",
                        dir + "/flag_names_c.png"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "softgfx: error: radiosity: more than 200000 patches at patch size 0.4 (choose a larger --patch-size)\n");
  r = testing::run_cli({"render", "--method", "radiosity", "--patch-size", "6", "--width", "8", "--height", "8", "-o",
                        dir + "/flag_names_c.png"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("patches are too many for the full solution's matrix (at most 12000; use a larger --patch-size "
                       "or the progressive solver)\n"),
            std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace softgfx::cli
