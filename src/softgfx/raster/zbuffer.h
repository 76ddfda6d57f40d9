// The z-buffer (Catmull 1974; "Z-buffer" in the notes): beside the colour of every pixel it keeps
// the depth of the surface drawn there, and a fragment is drawn only if it is nearer than that.
// As in the notes the stored value grows toward the observer, the buffer starts at a small value
// (−∞: nothing) and a point is drawn when its depth p_z ≥ Z_buffer[x, y] (the default test, `less`
// in distance terms).  The value stored, the depth key ζ, is affine in screen space, so it is
// interpolated incrementally along rows and columns exactly like the notes' plane depth
// z(x + Δx) = z(x) − (A/C)·Δx:
//   perspective projection: ζ = 1 / z_v  (= 1/w_clip, also what perspective-correct interpolation
//                                         divides by; relative precision uniform in depth)
//   parallel projection:    ζ = (far − z_v) / (far − near)
// z_v is the view-space coordinate along the viewing axis (the contract's depth: not the distance
// along the ray).  A ZBuffer covers any rectangle of the image: the whole image, a band of rows
// (the notes' remedy when the full buffer does not fit in memory: render the scene once per band),
// or one tile of the multi-threaded renderer.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <softgfx/raster/rasterizer.h>
#include <softgfx/util/enum_names.h>

namespace softgfx {

// The key of an empty pixel: farther than anything.
inline constexpr float kEmptyDepth = -std::numeric_limits<float>::infinity();

// Converts between the view-space depth z_v and the stored key for one camera.
struct DepthKey {
  bool perspective = true;
  double near = 0.1, far = 100;

  // z_v = +∞ (nothing) gives kEmptyDepth.
  float from_view_z(double z_v) const;
  // kEmptyDepth gives +∞.
  double to_view_z(float key) const;
};

// The depth test, named as OpenGL names it in terms of distance: `Less` draws a fragment nearer
// than the stored surface (the default), `LessEqual` also at equal depth, `Greater` farther, …
enum class DepthTest { Less, LessEqual, Greater, GreaterEqual, Equal, NotEqual, Always, Never };
// OpenGL's short names first; the spelled-out "less-equal", "greater-equal", "not-equal" are aliases.
inline constexpr EnumName<DepthTest> kDepthTestNames[] = {
    {DepthTest::Less, "less"},       {DepthTest::LessEqual, "lequal"},       {DepthTest::LessEqual, "less-equal"},
    {DepthTest::Greater, "greater"}, {DepthTest::GreaterEqual, "gequal"},    {DepthTest::GreaterEqual, "greater-equal"},
    {DepthTest::Equal, "equal"},     {DepthTest::NotEqual, "notequal"},      {DepthTest::NotEqual, "not-equal"},
    {DepthTest::Always, "always"},   {DepthTest::Never, "never"},
};

// A name of kDepthTestNames; anything else is an Error about the field `what` (by default
// RasterOptions' field; a front end names its own flag, the CLI through flag_names.h).
DepthTest parse_depth_test(const std::string& text, const std::string& what = "depth_test");
const char* to_string(DepthTest t);

// Depth keys of the pixels of `rect` (row-major, row 0 = rect.y0).  Rows are padded by eight
// floats at the end of the storage so that an eight-lane load starting at the last pixel of a row
// stays inside the allocation (the lanes past the row are masked off by the caller).
class ZBuffer {
 public:
  ZBuffer() = default;
  explicit ZBuffer(const ScreenRect& rect) { reset(rect); }

  // Covers `rect` and clears it to kEmptyDepth (the storage is reused when it is large enough).
  void reset(const ScreenRect& rect);
  void clear(float key = kEmptyDepth);

  const ScreenRect& rect() const { return rect_; }
  int stride() const { return rect_.width(); }
  // Keys of image row y starting at image column x (both inside rect()).
  float* at(int x, int y) { return keys_.data() + index(x, y); }
  const float* at(int x, int y) const { return keys_.data() + index(x, y); }
  float key(int x, int y) const { return keys_[index(x, y)]; }

  // The depth test and the write for the eight pixels (x .. x+7, y) of `candidates`: returns the
  // lanes that passed, whose keys now hold the fragment's.  Lanes is the raster stage's eight-lane
  // float, simd::F8; the definition is internal, in raster/detail/depth_lanes.h.
  template <typename Lanes> unsigned test_and_write(int x, int y, unsigned candidates, Lanes fragment, DepthTest test);

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y - rect_.y0) * static_cast<std::size_t>(rect_.width()) +
           static_cast<std::size_t>(x - rect_.x0);
  }
  ScreenRect rect_;
  std::vector<float> keys_;
};

// Fills `buffer` from a whole-image array of view depths z_v (row 0 at the top, +∞ where empty),
// as --depth-in supplies it; only the pixels of buffer.rect() are read.
void load_view_depths(ZBuffer& buffer, const std::vector<float>& view_z, int image_width, const DepthKey& key);
// Writes the view depths of buffer.rect() into the whole-image array `view_z` (+∞ where empty).
void store_view_depths(const ZBuffer& buffer, std::vector<float>& view_z, int image_width, const DepthKey& key);

}  // namespace softgfx
