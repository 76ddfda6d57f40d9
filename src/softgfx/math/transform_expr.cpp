// Recursive-descent parser for the transform expression language (see transform_expr.h).
// Grammar:  expr := term+ ;  term := name [ '(' [ number (',' number)* ] ')' ]
// Terms are separated by whitespace (or the product signs '*' and '·').
#include <softgfx/math/transform_expr.h>

#include <cctype>
#include <functional>
#include <map>

#include <softgfx/math/projection.h>
#include <softgfx/math/transform2d.h>
#include <softgfx/math/transform3d.h>
#include <softgfx/util/error.h>
#include <softgfx/util/parse.h>

namespace softgfx {
namespace {

[[noreturn]] void fail_at(int column, const std::string& msg) {
  fail("transform: column " + std::to_string(column) + ": " + msg);
}

using Args = const std::vector<double>&;
struct TermDef {
  int dim;
  std::vector<int> arities;  // accepted argument counts
  std::function<Mat3(Args)> make2;
  std::function<Mat4(Args)> make4;
};

// The running product times the next term, out of line, on copies: inlined into the loop below,
// Emscripten 3.1.6's SLP vectoriser (-msimd128) read the running product's entries after storing
// the new ones (rotate(26.5,3,4) alone gave m[1][2] = c·t_y instead of t_y in the page).
template <class M>
[[gnu::noinline]] M transform_term_product(M a, M b) {
  return a * b;
}

Vec3 v3(Args a, std::size_t i) { return {a[i], a[i + 1], a[i + 2]}; }

const std::map<std::string, TermDef, std::less<>>& table() {
  static const std::map<std::string, TermDef, std::less<>> t = [] {
    std::map<std::string, TermDef, std::less<>> m;
    auto d2 = [&](const char* n, std::vector<int> ar, std::function<Mat3(Args)> f) {
      m[n] = TermDef{2, std::move(ar), std::move(f), nullptr};
    };
    auto d3 = [&](const char* n, std::vector<int> ar, std::function<Mat4(Args)> f) {
      m[n] = TermDef{3, std::move(ar), nullptr, std::move(f)};
    };
    // translate and scale are 2D or 3D by their number of arguments (dim 0 = decided by arity).
    m["translate"] = TermDef{0, {2, 3}, [](Args a) { return translate2d(a[0], a[1]); },
                             [](Args a) { return translate3d(a[0], a[1], a[2]); }};
    m["scale"] = TermDef{0, {2, 3}, [](Args a) { return scale2d(a[0], a[1]); },
                         [](Args a) { return scale3d(a[0], a[1], a[2]); }};
    d2("rotate", {1, 3}, [](Args a) { return a.size() == 1 ? rotate2d(a[0]) : rotate2d_about(a[0], a[1], a[2]); });
    d2("shear_x", {1}, [](Args a) { return shear_x(a[0]); });
    d2("shear_y", {1}, [](Args a) { return shear_y(a[0]); });
    d2("reflect_x", {0}, [](Args) { return reflect_x(); });
    d2("reflect_y", {0}, [](Args) { return reflect_y(); });
    d2("reflect_origin", {0}, [](Args) { return reflect_origin(); });
    d2("reflect_line", {4}, [](Args a) { return reflect_line(a[0], a[1], a[2], a[3]); });
    d2("window_viewport", {8}, [](Args a) {
      return window_viewport({a[0], a[1], a[2], a[3]}, {a[4], a[5], a[6], a[7]});
    });
    d2("window_viewport_uniform", {8}, [](Args a) {
      return window_viewport_uniform({a[0], a[1], a[2], a[3]}, {a[4], a[5], a[6], a[7]});
    });
    d3("rotate_x", {1}, [](Args a) { return rotate_x(a[0]); });
    d3("rotate_y", {1}, [](Args a) { return rotate_y(a[0]); });
    d3("rotate_z", {1}, [](Args a) { return rotate_z(a[0]); });
    d3("rotate_axis", {7}, [](Args a) { return rotate_axis(v3(a, 0), v3(a, 3), a[6]); });
    d3("shear_xy", {2}, [](Args a) { return shear_xy(a[0], a[1]); });
    d3("shear_yz", {2}, [](Args a) { return shear_yz(a[0], a[1]); });
    d3("shear_xz", {2}, [](Args a) { return shear_xz(a[0], a[1]); });
    d3("reflect_xy", {0}, [](Args) { return reflect_xy(); });
    d3("rh_to_lh", {0}, [](Args) { return rh_to_lh(); });
    d3("reflect_yz", {0}, [](Args) { return reflect_yz(); });
    d3("reflect_xz", {0}, [](Args) { return reflect_xz(); });
    d3("reflect_plane", {6}, [](Args a) { return reflect_plane(v3(a, 0), v3(a, 3)); });
    d3("look_at", {6, 7, 10}, [](Args a) {
      const double twist = a.size() >= 7 ? a[6] : 0.0;
      const Vec3 up = a.size() == 10 ? v3(a, 7) : Vec3{0, 1, 0};
      return look_at(v3(a, 0), v3(a, 3), twist, up);
    });
    d3("perspective", {1}, [](Args a) { return perspective(a[0]); });
    d3("perspective_center", {3}, [](Args a) { return perspective_center(v3(a, 0)); });
    d3("view_plane", {1}, [](Args a) { return view_plane(a[0]); });
    d3("parallel", {3}, [](Args a) { return parallel(v3(a, 0)); });
    d3("cavalier", {1}, [](Args a) { return cavalier(a[0]); });
    d3("cabinet", {1}, [](Args a) { return cabinet(a[0]); });
    d3("isometric", {0}, [](Args) { return isometric(); });
    d3("orthographic_front", {0}, [](Args) { return orthographic_front(); });
    d3("orthographic_top", {0}, [](Args) { return orthographic_top(); });
    d3("orthographic_side", {0}, [](Args) { return orthographic_side(); });
    return m;
  }();
  return t;
}

std::string arity_text(const std::vector<int>& ar) {
  std::string s;
  for (std::size_t i = 0; i < ar.size(); ++i) {
    if (i > 0) s += i + 1 == ar.size() ? " or " : ", ";
    s += std::to_string(ar[i]);
  }
  return s;
}

class Parser {
 public:
  explicit Parser(std::string_view t) : t_(t) {}

  std::vector<TransformTerm> parse() {
    std::vector<TransformTerm> terms;
    skip_separators();
    if (at_end()) fail_at(1, "empty expression (expected at least one term such as rotate(30))");
    while (!at_end()) {
      terms.push_back(term());
      skip_separators();
    }
    return terms;
  }

 private:
  bool at_end() const { return i_ >= t_.size(); }
  int col() const { return static_cast<int>(i_) + 1; }
  static bool space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  void skip_spaces() {
    while (!at_end() && space(t_[i_])) ++i_;
  }
  void skip_separators() {
    for (;;) {
      skip_spaces();
      if (!at_end() && t_[i_] == '*') {
        ++i_;
      } else if (t_.substr(i_, 2) == "\xC2\xB7") {  // '·' in UTF-8
        i_ += 2;
      } else {
        return;
      }
    }
  }

  TransformTerm term() {
    TransformTerm term;
    term.column = col();
    while (!at_end() && (std::isalnum(static_cast<unsigned char>(t_[i_])) || t_[i_] == '_')) term.name += t_[i_++];
    if (term.name.empty())
      fail_at(col(), std::string("expected a term name, found '") + t_[i_] + "'");
    if (std::isdigit(static_cast<unsigned char>(term.name[0])))
      fail_at(term.column, "expected a term name, found the number '" + term.name + "'");
    // Blanks may stand between a name and its '(' ("rotate (30)"); when no '(' follows, they
    // separate this argument-less term from the next one ("reflect_x rotate(30)").
    const std::size_t name_end = i_;
    skip_spaces();
    if (at_end() || t_[i_] != '(') i_ = name_end;
    if (!at_end() && t_[i_] == '(') {
      ++i_;
      skip_spaces();
      if (!at_end() && t_[i_] == ')') {
        ++i_;
        return term;
      }
      for (;;) {
        skip_spaces();
        const int ncol = col();
        std::size_t j = i_;
        while (j < t_.size() && t_[j] != ',' && t_[j] != ')' && !space(t_[j]) && t_[j] != '(') ++j;
        const std::string_view num = t_.substr(i_, j - i_);
        auto v = parse_double(num);
        if (!v) {
          if (num.empty())
            fail_at(ncol, at_end() ? "unexpected end of expression: missing ')' for " + term.name
                                   : "expected a number in the arguments of " + term.name);
          fail_at(ncol, "'" + std::string(num) + "' is not a finite number");
        }
        term.args.push_back(*v);
        i_ = j;
        skip_spaces();
        if (at_end()) fail_at(col(), "unexpected end of expression: missing ')' for " + term.name);
        if (t_[i_] == ',') {
          ++i_;
          continue;
        }
        if (t_[i_] == ')') {
          ++i_;
          break;
        }
        fail_at(col(), std::string("expected ',' or ')' in the arguments of ") + term.name + ", found '" + t_[i_] + "'");
      }
    }
    if (!at_end() && !space(t_[i_]) && t_[i_] != '*' && t_.substr(i_, 2) != "\xC2\xB7")
      fail_at(col(), std::string("unexpected '") + t_[i_] + "' after " + term.name);
    return term;
  }

  std::string_view t_;
  std::size_t i_ = 0;
};

}  // namespace

TransformExpr parse_transform(std::string_view text) {
  TransformExpr e;
  e.terms = Parser(text).parse();
  int first_col = 0;
  for (const TransformTerm& term : e.terms) {
    auto it = table().find(term.name);
    if (it == table().end()) fail_at(term.column, "unknown transform '" + term.name + "'");
    const TermDef& def = it->second;
    const int n = static_cast<int>(term.args.size());
    bool ok = false;
    for (int a : def.arities) ok = ok || a == n;
    if (!ok) {
      fail_at(term.column, term.name + " takes " + arity_text(def.arities) + " argument" +
                               (def.arities.size() == 1 && def.arities[0] == 1 ? "" : "s") + ", got " + std::to_string(n));
    }
    const int dim = def.dim != 0 ? def.dim : n;  // translate/scale: 2 or 3 arguments
    if (e.dim == 0) {
      e.dim = dim;
      first_col = term.column;
    } else if (dim != e.dim) {
      fail_at(term.column, "mixing 2D and 3D terms: " + term.name + " is " + std::to_string(dim) +
                               "D but the term at column " + std::to_string(first_col) + " is " +
                               std::to_string(e.dim) + "D");
    }
    try {
      if (dim == 2)
        e.m3 = transform_term_product(e.m3, def.make2(term.args));
      else
        e.m4 = transform_term_product(e.m4, def.make4(term.args));
    } catch (const Error& err) {
      fail_at(term.column, err.what());
    }
  }
  return e;
}

Mat4 parse_transform_3d(std::string_view text) {
  bool blank = true;
  for (char c : text) blank = blank && (c == ' ' || c == '\t');
  if (blank) return Mat4::identity();
  TransformExpr e = parse_transform(text);
  if (e.dim != 3) fail("transform: a 3D transform is needed here, but '" + std::string(text) + "' is 2D");
  return e.m4;
}

std::vector<std::string> transform_term_names() {
  std::vector<std::string> names;
  for (const auto& [name, def] : table()) names.push_back(name);
  return names;
}

}  // namespace softgfx
