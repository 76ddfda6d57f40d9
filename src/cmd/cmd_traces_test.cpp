// In-process tests of the CLI's traces of the 2D fills and clippers (`fill polygon|flood --trace`,
// `clip polygon --trace`) and of the fixed line and circle traces: the --json rows against
// hand-worked values, the traced result equal to the untraced one, and the bounds on a trace.
#include <gtest/gtest.h>

#include <cstdio>

#include "cmd/cli_test_util.h"
#include "cmd/image_files.h"
#include <softgfx/util/error.h>

namespace softgfx::cli {
namespace {

using testing::image_files_available;
using testing::run_cli;
using testing::run_json;


TEST(TraceCommands, FillPolygonTraceRowsAndSameSpans) {
  // Triangle (0,0) (4,0) (0,3): two edges in the table (the bottom one is horizontal); per line
  // two crossings and one span: 0..3, 0..2, 0..1.
  for (const char* rule : {"evenodd", "nonzero"}) {
    const auto plain = run_json({"fill", "polygon", "0,0 4,0 0,3", "--rule", rule});
    const auto j = run_json({"fill", "polygon", "0,0 4,0 0,3", "--rule", rule, "--trace"});
    EXPECT_EQ(j["spans"], plain["spans"]) << rule;
    EXPECT_EQ(j["count"], 9) << rule;
    ASSERT_EQ(j["trace_edges"].size(), 2u) << rule;
    ASSERT_EQ(j["trace"].size(), 9u) << rule;
    EXPECT_EQ(j["trace"][2]["entry"], "span");
    EXPECT_EQ(j["trace"][2]["first"], 0);
    EXPECT_EQ(j["trace"][2]["last"], 3);
    EXPECT_EQ(j["trace"][1]["pixel"], 4);
    EXPECT_EQ(j["trace"][4]["pixel"], 3);  // x = 8/3 on line 1
    EXPECT_FALSE(j["trace"][0].contains("first")) << "optional columns leave their keys out";
    EXPECT_FALSE(j["trace"][6].contains("next_x")) << "the last line: the edge leaves the list";
    EXPECT_EQ(j["trace_cut"], false);
    if (std::string(rule) == "nonzero") EXPECT_EQ(j["trace"][0]["winding_sum"], -1);
    else EXPECT_EQ(j["trace"][1]["count"], 2);
  }
  const auto text = run_cli({"fill", "polygon", "0,0 4,0 0,3", "--trace"});
  EXPECT_EQ(text.status, 0);
  EXPECT_NE(text.out.find("y = 1: AEL 0 (e1, pixel 0, count 1), 2.666666666666667 (e0, pixel 3, count 2); span 0..2"),
            std::string::npos)
      << text.out;
}

TEST(TraceCommands, TraceLimitCutsAndSaysSo) {
  const auto j = run_json({"fill", "polygon", "0,0 100,0 0,100", "--trace", "--trace-limit", "7"});
  EXPECT_EQ(j["trace"].size(), 7u);
  EXPECT_EQ(j["trace_cut"], true);
  EXPECT_EQ(j["trace_rows"], 300);
  const auto text = run_cli({"fill", "polygon", "0,0 100,0 0,100", "--trace", "--trace-limit", "7"});
  EXPECT_NE(text.out.find("cut: 7 of 300 rows shown (--trace-limit)"), std::string::npos) << text.out;
  for (const char* bad : {"0", "100001", "x"}) {
    const auto r = run_cli({"fill", "polygon", "0,0 1,0 0,1", "--trace", "--trace-limit", bad});
    EXPECT_TRUE(testing::is_contract_error(r)) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--trace-limit"), std::string::npos) << r.err;
  }
  const auto r = run_cli({"fill", "polygon", "0,0 1,0 0,1", "--trace-limit", "5"});
  EXPECT_TRUE(testing::is_contract_error(r)) << r.err;
}

TEST(TraceCommands, FloodTraceInImageRows) {
  if (!image_files_available()) GTEST_SKIP() << "no image file support in this build";
  // A black 6×4 image: the seed's row 1 is one run 0..5, rows 0 (up, dy −1) and 2 (down) are
  // pushed; the last pushed (row 2) is popped first.
  Image img(6, 4, {0, 0, 0, 1});
  const std::string in = ::testing::TempDir() + "trace_flood_in.png", out = ::testing::TempDir() + "trace_flood_out.png";
  save_image_file(img, in);
  const auto plain = run_json({"fill", "flood", in, "2", "1", "--color", "255,0,0", "-o", out});
  const auto j = run_json({"fill", "flood", in, "2", "1", "--color", "255,0,0", "-o", out, "--trace"});
  EXPECT_EQ(j["pixels"], plain["pixels"]);
  EXPECT_EQ(j["runs"], plain["runs"]);
  ASSERT_GE(j["trace"].size(), 4u);
  EXPECT_EQ(j["trace"][0]["action"], "fill");
  EXPECT_EQ(j["trace"][0]["y"], 1);
  EXPECT_EQ(j["trace"][0]["x_first"], 0);
  EXPECT_EQ(j["trace"][0]["x_last"], 5);
  EXPECT_EQ(j["trace"][1]["action"], "push");
  EXPECT_EQ(j["trace"][1]["y"], 0);
  EXPECT_EQ(j["trace"][1]["dy"], -1);
  EXPECT_EQ(j["trace"][2]["y"], 2);
  EXPECT_EQ(j["trace"][3]["action"], "pop");
  EXPECT_EQ(j["trace"][3]["y"], 2);
  EXPECT_EQ(j["trace_cut"], false);
  const auto cut = run_json({"fill", "flood", in, "2", "1", "--color", "255,0,0", "-o", out, "--trace", "--trace-limit", "2"});
  EXPECT_EQ(cut["trace"].size(), 2u);
  EXPECT_EQ(cut["trace_cut"], true);
  EXPECT_EQ(cut["trace_steps"], j["trace"].size());
  std::remove(in.c_str());
  std::remove(out.c_str());
}

TEST(TraceCommands, ClipPolygonTraces) {
  // Sutherland–Hodgman: (−1,1) (3,1) (3,5) against [0,4]²; the left pass's first pair is in->out
  // at (0,2).
  const auto plain = run_json({"clip", "polygon", "-1,1 3,1 3,5", "--window", "0", "0", "4", "4"});
  const auto j = run_json({"clip", "polygon", "-1,1 3,1 3,5", "--window", "0", "0", "4", "4", "--trace"});
  EXPECT_EQ(j["polygon"], plain["polygon"]);
  ASSERT_EQ(j["trace"].size(), 15u);
  EXPECT_EQ(j["trace"][0]["case"], "in->out");
  EXPECT_EQ(j["trace"][0]["crossing"], (nlohmann::json{0, 2}));
  EXPECT_EQ(j["trace"][0]["boundary"], "left (x >= 0)");
  EXPECT_EQ(j["trace_passes"].size(), 17u);
  // Weiler–Atherton: [0,4]² and [2,6]²: entry (4,2), exit (2,4).
  const auto wa_plain = run_json({"clip", "polygon", "0,0 4,0 4,4 0,4", "--clip", "2,2 6,2 6,6 2,6"});
  const auto wa = run_json({"clip", "polygon", "0,0 4,0 4,4 0,4", "--clip", "2,2 6,2 6,6 2,6", "--trace"});
  EXPECT_EQ(wa["polygons"], wa_plain["polygons"]);
  ASSERT_EQ(wa["trace_intersections"].size(), 2u);
  EXPECT_EQ(wa["trace_intersections"][0]["point"], (nlohmann::json{4, 2}));
  EXPECT_EQ(wa["trace_intersections"][0]["label"], "entry");
  EXPECT_EQ(wa["trace_intersections"][1]["label"], "exit");
  EXPECT_EQ(wa["trace_subject"].size(), 6u);
  EXPECT_EQ(wa["trace_clip"].size(), 6u);
  ASSERT_EQ(wa["trace"].size(), 5u);
  EXPECT_EQ(wa["trace"][2]["action"], "switch to clip at exit");
  EXPECT_EQ(wa["trace"][4]["action"], "close");
  EXPECT_EQ(wa["trace"][4]["result"], 1);
}

TEST(TraceCommands, DdaAndExplicitCircleTraces) {
  // DDA (0,0)→(2,5): y-major, x accumulates 0.4 per step; d is what rounding x removed.
  const auto j = run_json({"draw", "line", "0", "0", "2", "5", "--algo", "dda", "--trace"});
  ASSERT_EQ(j["trace"].size(), 5u);
  EXPECT_EQ(j["trace"][0]["d"], 0.4);  // x_real 0.4 rounds to 0
  EXPECT_NEAR(j["trace"][1]["d"].get<double>(), -0.2, 1e-15);  // 0.8 rounds to 1
  EXPECT_EQ(j["trace"][0]["increment"], 0.4);
  EXPECT_EQ(j["trace"][1]["x_real"], 0.8);
  EXPECT_EQ(j["trace"][1]["x"], 1);
  // Explicit circle R = 5: the steps say how far y dropped; the last column is a gap.
  const auto c = run_json({"draw", "circle", "0", "0", "5", "--algo", "explicit", "--trace"});
  ASSERT_EQ(c["trace"].size(), 6u);
  EXPECT_EQ(c["trace"][0]["step"], "start");
  EXPECT_EQ(c["trace"][3]["step"], "SE");
  EXPECT_EQ(c["trace"][5]["step"], "gap");
  EXPECT_EQ(c["trace"][3]["y_real"], 4);
  // The line trace's header names the row counter # and the move step, once each.
  const auto t = run_cli({"draw", "line", "0", "0", "3", "1", "--trace"});
  EXPECT_NE(t.out.find("     #        x        y  d                  step\n"), std::string::npos) << t.out;
}

TEST(TraceCommands, LiangBarskyTextSaysRejectedAndAccepted) {
  const auto r = run_cli({"clip", "line", "-1", "5", "5", "6", "--window", "0", "0", "4", "4", "--algo", "liang-barsky", "--trace"});
  EXPECT_NE(r.out.find("-> reject (t0 > t1)"), std::string::npos) << r.out;
  const auto a = run_cli({"clip", "line", "-1", "-1", "5", "2", "--window", "0", "0", "4", "4", "--algo", "liang-barsky", "--trace"});
  EXPECT_NE(a.out.find("visible (1, 0) -> (4, 1.5)"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("-> accept (t0 <= t1)"), std::string::npos) << a.out;
}

}  // namespace
}  // namespace softgfx::cli
