#include <softgfx/util/trace_table.h>

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include <softgfx/util/error.h>

namespace softgfx {
namespace {

// Two rows of four kinds of value; the second has no t (an optional column).
TraceTable sample() {
  TraceTable t;
  t.algorithm = "sample";
  t.columns = {{"i", "row number"}, {"name", "a word"}, {"t", "a parameter", true}, {"p", "a point"}};
  t.rows = {{1LL, std::string("left"), 0.5, TracePoint{1, -2}},
            {12LL, std::string("top"), TraceNone{}, TracePoint{0.25, 3}}};
  t.results = {{"t_enter", 0.25}};
  return t;
}

std::string json_rows(const TraceTable& t) {
  std::ostringstream s;
  write_trace_rows_json(s, t);
  return s.str();
}

TEST(TraceTable, ColumnsAndValuesByName) {
  const TraceTable t = sample();
  EXPECT_EQ(t.find_column("t"), 2u);
  EXPECT_EQ(t.find_column("x"), std::nullopt);
  EXPECT_EQ(t.column("p"), 3u);
  EXPECT_THROW(t.column("x"), Error);
  EXPECT_EQ(as_text(t.at(1, "name")), "top");
  EXPECT_EQ(as_integer(t.at(1, "i")), 12);
  EXPECT_EQ(as_real(t.at(1, "i")), 12.0) << "an integer reads as a real";
  EXPECT_EQ(as_real(t.at(0, "t")), 0.5);
  EXPECT_TRUE(is_none(t.at(1, "t")));
  EXPECT_FALSE(is_none(t.at(0, "t")));
  EXPECT_EQ(as_point(t.at(0, "p")), (TracePoint{1, -2}));
  EXPECT_THROW(t.at(2, "i"), Error) << "no third row";
  EXPECT_THROW(as_text(t.at(0, "i")), Error);
  EXPECT_THROW(as_integer(t.at(0, "t")), Error) << "a real is not an integer";
  EXPECT_THROW(as_point(t.at(0, "name")), Error);
  ASSERT_NE(t.result("t_enter"), nullptr);
  EXPECT_EQ(as_real(*t.result("t_enter")), 0.25);
  EXPECT_EQ(t.result("t_leave"), nullptr);
}

TEST(TraceTable, ValueText) {
  EXPECT_EQ(trace_value_text(-7LL), "-7");
  EXPECT_EQ(trace_value_text(0.1), "0.1") << "shortest round-trip form";
  EXPECT_EQ(trace_value_text(-0.0), "0");
  EXPECT_EQ(trace_value_text(std::string("NE")), "NE");
  EXPECT_EQ(trace_value_text(TracePoint{4, -1.5}), "(4, -1.5)");
  EXPECT_EQ(trace_value_text(TraceNone{}), "-");
}

TEST(TraceTable, FixedWidthText) {
  // Widths: i 2 (right: numbers), name 4 (left), t 3 (right: a number and none), p last (left,
  // unpadded).
  EXPECT_EQ(trace_table_text(sample()),
            "   i  name    t  p\n"
            "   1  left  0.5  (1, -2)\n"
            "  12  top     -  (0.25, 3)\n");
  TraceTable empty;
  empty.columns = {{"x", ""}, {"step", ""}};
  EXPECT_EQ(trace_table_text(empty), "  x  step\n");
}

TEST(TraceTable, JsonRows) {
  EXPECT_EQ(json_rows(sample()), R"([{"i":1,"name":"left","t":0.5,"p":[1,-2]},{"i":12,"name":"top","p":[0.25,3]}])");
  // None in a column that every row has is null; so is a non-finite real.  Strings are escaped.
  TraceTable t;
  t.columns = {{"d", ""}, {"s", ""}};
  t.rows = {{TraceNone{}, std::string("a\"b\\\n")}, {INFINITY, std::string("")}};
  EXPECT_EQ(json_rows(t), R"([{"d":null,"s":"a\"b\\\u000a"},{"d":null,"s":""}])");
  EXPECT_EQ(json_rows(TraceTable{}), "[]");
}

}  // namespace
}  // namespace softgfx
