#include <softgfx/math/transform_expr.h>

#include <cmath>

#include <gtest/gtest.h>

#include <softgfx/math/projection.h>
#include <softgfx/math/transform2d.h>
#include <softgfx/math/transform3d.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

std::string error_of(const std::string& expr) {
  try {
    (void)parse_transform(expr);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(TransformExpr, ProductIsWrittenLeftToRight) {
  // "A B C" = A·B·C: the notes' rotation about a point T(xc,yc)·R(θ)·T(−xc,−yc).
  TransformExpr e = parse_transform("translate(2,3) rotate(30) translate(-2,-3)");
  EXPECT_EQ(e.dim, 2);
  EXPECT_LT(max_abs_diff(e.m3, rotate2d_about(30, 2, 3)), 1e-12);
  EXPECT_EQ(e.terms.size(), 3u);
  EXPECT_EQ(e.terms[1].column, 16);
  // Product signs are accepted as separators too.
  EXPECT_LT(max_abs_diff(parse_transform("translate(2,3) * rotate(30) · translate(-2,-3)").m3, e.m3), 1e-12);
}

TEST(TransformExpr, EveryTermBuildsItsLibraryMatrix) {
  struct Case2 {
    const char* text;
    Mat3 want;
  };
  const Case2 cases2[] = {
      {"translate(1,-2)", translate2d(1, -2)},
      {"rotate(45)", rotate2d(45)},
      {"rotate(45,1,2)", rotate2d_about(45, 1, 2)},
      {"scale(2,3)", scale2d(2, 3)},
      {"shear_x(0.5)", shear_x(0.5)},
      {"shear_y(-1.5e-1)", shear_y(-0.15)},
      {"reflect_x", reflect_x()},
      {"reflect_y()", reflect_y()},
      {"reflect_origin", reflect_origin()},
      {"reflect_line(0,0,1,1)", reflect_line(0, 0, 1, 1)},
      {"window_viewport(0,0,10,5,0,0,100,100)", window_viewport({0, 0, 10, 5}, {0, 0, 100, 100})},
      {"window_viewport_uniform(0,0,10,5,0,0,100,100)", window_viewport_uniform({0, 0, 10, 5}, {0, 0, 100, 100})},
  };
  for (const auto& c : cases2) {
    TransformExpr e = parse_transform(c.text);
    EXPECT_EQ(e.dim, 2) << c.text;
    EXPECT_LT(max_abs_diff(e.m3, c.want), 1e-15) << c.text;
  }
  struct Case3 {
    const char* text;
    Mat4 want;
  };
  const Case3 cases3[] = {
      {"translate(1,2,3)", translate3d(1, 2, 3)},
      {"scale(1,2,3)", scale3d(1, 2, 3)},
      {"rotate_x(10)", rotate_x(10)},
      {"rotate_y(20)", rotate_y(20)},
      {"rotate_z(30)", rotate_z(30)},
      {"rotate_axis(0,0,0,1,1,1,120)", rotate_axis({0, 0, 0}, {1, 1, 1}, 120)},
      {"shear_xy(1,2)", shear_xy(1, 2)},
      {"shear_yz(1,2)", shear_yz(1, 2)},
      {"shear_xz(1,2)", shear_xz(1, 2)},
      {"reflect_xy", reflect_xy()},
      {"rh_to_lh", reflect_xy()},
      {"reflect_yz", reflect_yz()},
      {"reflect_xz", reflect_xz()},
      {"reflect_plane(0,1,0,0,1,0)", reflect_plane({0, 1, 0}, {0, 1, 0})},
      {"look_at(0,0,5,0,0,0)", look_at({0, 0, 5}, {0, 0, 0})},
      {"look_at(0,0,5,0,0,0,30)", look_at({0, 0, 5}, {0, 0, 0}, 30)},
      {"look_at(0,0,5,0,0,0,0,1,0,0)", look_at({0, 0, 5}, {0, 0, 0}, 0, {1, 0, 0})},
      {"perspective(2)", perspective(2)},
      {"perspective_center(1,2,-3)", perspective_center({1, 2, -3})},
      {"view_plane(2)", view_plane(2)},
      {"parallel(1,2,-1)", parallel({1, 2, -1})},
      {"cavalier(30)", cavalier(30)},
      {"cabinet(30)", cabinet(30)},
      {"isometric", isometric()},
  };
  for (const auto& c : cases3) {
    TransformExpr e = parse_transform(c.text);
    EXPECT_EQ(e.dim, 3) << c.text;
    EXPECT_LT(max_abs_diff(e.m4, c.want), 1e-15) << c.text;
  }
}

TEST(TransformExpr, ErrorsNameTheColumnAndTheFault) {
  EXPECT_EQ(error_of("translate(1,2,3) rotate_axis(0,0,0,1,1,1)"),
            "transform: column 18: rotate_axis takes 7 arguments, got 6");
  EXPECT_EQ(error_of("spin(3)"), "transform: column 1: unknown transform 'spin'");
  EXPECT_EQ(error_of("rotate(30) rotate_x(3)"),
            "transform: column 12: mixing 2D and 3D terms: rotate_x is 3D but the term at column 1 is 2D");
  EXPECT_EQ(error_of("translate(1,2) translate(1,2,3)"),
            "transform: column 16: mixing 2D and 3D terms: translate is 3D but the term at column 1 is 2D");
  EXPECT_NE(error_of("").find("empty expression"), std::string::npos);
  EXPECT_NE(error_of("   ").find("empty expression"), std::string::npos);
  EXPECT_EQ(error_of("rotate(nan)"), "transform: column 8: 'nan' is not a finite number");
  EXPECT_EQ(error_of("rotate(inf)"), "transform: column 8: 'inf' is not a finite number");
  EXPECT_EQ(error_of("rotate(1e999)"), "transform: column 8: '1e999' is not a finite number");
  EXPECT_EQ(error_of("rotate(30) )"), "transform: column 12: expected a term name, found ')'");
  EXPECT_EQ(error_of("rotate(30)x"), "transform: column 11: unexpected 'x' after rotate");
  EXPECT_NE(error_of("rotate(30").find("missing ')'"), std::string::npos);
  EXPECT_NE(error_of("rotate(30,").find("column 11"), std::string::npos);
  EXPECT_EQ(error_of("rotate(1,2)"), "transform: column 1: rotate takes 1 or 3 arguments, got 2");
  EXPECT_EQ(error_of("reflect_x(1)"), "transform: column 1: reflect_x takes 0 arguments, got 1");
  EXPECT_EQ(error_of("scale(1)"), "transform: column 1: scale takes 2 or 3 arguments, got 1");
  EXPECT_EQ(error_of("rotate(1 2)"), "transform: column 10: expected ',' or ')' in the arguments of rotate, found '2'");
  // Failures inside a term (degenerate input) carry the term's column too.
  EXPECT_EQ(error_of("scale(1,1) window_viewport(0,0,0,1,0,0,1,1)"),
            "transform: column 12: window_viewport: the window is degenerate (zero width or height)");
  EXPECT_NE(error_of("look_at(0,0,0,0,5,0)").find("parallel to the up vector"), std::string::npos);
}

// Every term the table accepts without arguments, found by asking the parser (so a term added
// later is covered too), in first, middle and last position, bare and with "()".
TEST(TransformExpr, ArgumentlessTermsCombineInAnyPosition) {
  std::vector<std::string> bare;
  for (const std::string& name : transform_term_names())
    if (error_of(name).empty()) bare.push_back(name);
  EXPECT_EQ(bare, (std::vector<std::string>{"isometric", "orthographic_front", "orthographic_side",
                                            "orthographic_top", "reflect_origin", "reflect_x", "reflect_xy",
                                            "reflect_xz", "reflect_y", "reflect_yz", "rh_to_lh"}));
  for (const std::string& name : bare) {
    const TransformExpr alone = parse_transform(name);
    // A neighbour of the same dimension that does not commute with the term.
    const std::string other = alone.dim == 2 ? "rotate(30)" : "translate(1,2,3)";
    const TransformExpr o = parse_transform(other);
    for (const std::string& t : {name, name + "()", name + " ( )"}) {
      const std::string first = t + " " + other, middle = other + " " + t + " " + other, last = other + " " + t;
      const TransformExpr e1 = parse_transform(first), e2 = parse_transform(middle), e3 = parse_transform(last);
      ASSERT_EQ(e1.terms.size(), 2u) << first;
      ASSERT_EQ(e2.terms.size(), 3u) << middle;
      ASSERT_EQ(e3.terms.size(), 2u) << last;
      EXPECT_EQ(e1.terms[0].name, name);
      EXPECT_EQ(e1.terms[1].column, static_cast<int>(t.size()) + 2) << first;
      EXPECT_EQ(e2.terms[2].column, static_cast<int>(other.size() + t.size()) + 3) << middle;
      if (alone.dim == 2) {
        EXPECT_EQ(max_abs_diff(e1.m3, alone.m3 * o.m3), 0.0) << first;
        EXPECT_EQ(max_abs_diff(e2.m3, o.m3 * alone.m3 * o.m3), 0.0) << middle;
        EXPECT_EQ(max_abs_diff(e3.m3, o.m3 * alone.m3), 0.0) << last;
      } else {
        EXPECT_EQ(max_abs_diff(e1.m4, alone.m4 * o.m4), 0.0) << first;
        EXPECT_EQ(max_abs_diff(e2.m4, o.m4 * alone.m4 * o.m4), 0.0) << middle;
        EXPECT_EQ(max_abs_diff(e3.m4, o.m4 * alone.m4), 0.0) << last;
      }
    }
    // Two argument-less terms in a row, and other separators.
    EXPECT_EQ(parse_transform(name + " " + name).terms.size(), 2u) << name;
    EXPECT_EQ(parse_transform(name + "\t*" + other).terms.size(), 2u) << name;
    EXPECT_EQ(parse_transform(name + "*" + other).terms.size(), 2u) << name;
  }
  // The examples, with their matrices.
  EXPECT_EQ(max_abs_diff(parse_transform("reflect_x rotate(30)").m3, reflect_x() * rotate2d(30)), 0.0);
  EXPECT_EQ(max_abs_diff(parse_transform("isometric translate(1,2,3)").m4, isometric() * translate3d(1, 2, 3)), 0.0);
  EXPECT_EQ(max_abs_diff(parse_transform("reflect_yz shear_xy(1,2)").m4, reflect_yz() * shear_xy(1, 2)), 0.0);
  // Still an error: text glued to a bare name, and a bare name's column in messages.
  EXPECT_EQ(error_of("reflect_x+rotate(30)"), "transform: column 10: unexpected '+' after reflect_x");
  EXPECT_EQ(error_of("reflect_x rotate_x(30)"),
            "transform: column 11: mixing 2D and 3D terms: rotate_x is 3D but the term at column 1 is 2D");
}

TEST(TransformExpr, Parse3dRequiresThreeDimensions) {
  EXPECT_EQ(parse_transform_3d(""), Mat4::identity());
  EXPECT_LT(max_abs_diff(parse_transform_3d("translate(1,2,3)"), translate3d(1, 2, 3)), 0.0 + 1e-300);
  EXPECT_THROW((void)parse_transform_3d("rotate(3)"), Error);
}

TEST(TransformExpr, FuzzedInputNeverCrashes) {
  const std::string alphabet = "rotate_xyzscale()0123456789.,-+e ·*ninf";
  std::uint32_t state = 12345;
  for (int k = 0; k < 5000; ++k) {
    std::string s;
    int n = static_cast<int>(state % 40);
    for (int i = 0; i < n; ++i) {
      state = state * 1664525u + 1013904223u;
      s += alphabet[(state >> 16) % alphabet.size()];
    }
    try {
      TransformExpr e = parse_transform(s);
      EXPECT_TRUE(e.dim == 2 || e.dim == 3) << s;
    } catch (const Error& err) {
      EXPECT_EQ(std::string(err.what()).rfind("transform: column ", 0), 0u) << s << " -> " << err.what();
    }
  }
}

}  // namespace
}  // namespace softgfx
