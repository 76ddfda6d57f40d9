// The A-buffer (Carpenter 1984; the notes' "object-buffer" of Atherton: per pixel a list of the
// surfaces that project onto it, ordered by z, which allows transparency).  Every fragment of
// every polygon is kept in its pixel's list (depth key ζ, polygon, opacity α = 1 − transmit, the
// contract's rule); the lists are sorted front to back and composited:
//   I = Σ_i w_i · I_i + T · background,   w_i = α_i · Π_{j<i} (1 − α_j),   T = Π_i (1 − α_i),
// stopping at the first opaque fragment (w = 1 for an opaque front surface: the z-buffer's
// image).  The colours I_i are the shading programs' own, applied afterwards by the resolve pass.
// Coverage masks are not kept: a fragment is a pixel centre the rasterizer covers.
// Invariants: per pixel at most `max_per_pixel` fragments are kept — beyond it the farthest is
// dropped (counted), so memory is bounded per tile; equal depths sort by polygon id (scene order),
// so an opaque scene resolves exactly as the z-buffer's `less` test; Σ w_i + T = 1.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <softgfx/raster/rasterizer.h>

namespace softgfx {

class ABufferTile {
 public:
  struct Layer {
    std::uint32_t id = 0;
    float weight = 0;  // w_i
    bool nearest = false;  // the front fragment of its pixel (whose depth --depth-out reports)
  };

  // Empties the lists for the pixels of `rect`.
  void reset(const ScreenRect& rect, int max_per_pixel);
  // Adds the fragment of polygon `id` at pixel (x, y) of the tile.
  void add(int x, int y, float key, std::uint32_t id, float opacity);
  // Sorts each list front to back and computes the compositing weights.
  void resolve();

  // After resolve(): the layers of pixel (x, y) that contribute (w > 0), front first, and the
  // transmittance T left for the background.
  const Layer* layers(int x, int y, int& count) const {
    const std::size_t p = index(x, y);
    count = static_cast<int>(layer_count_[p]);
    return layers_.data() + layer_first_[p];
  }
  float transmittance(int x, int y) const { return transmittance_[index(x, y)]; }
  // The fragments kept in the list of pixel (x, y) (at most max_per_pixel), before or after resolve().
  int list_length(int x, int y) const { return count_[index(x, y)]; }

  std::size_t fragments() const { return fragments_; }
  std::size_t max_fragments() const { return max_fragments_; }
  std::size_t dropped() const { return dropped_; }
  std::size_t translucent() const { return translucent_; }

 private:
  struct Fragment {
    float key;
    std::uint32_t id;
    float opacity;
    std::int32_t next;
  };
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y - rect_.y0) * static_cast<std::size_t>(rect_.width()) + static_cast<std::size_t>(x - rect_.x0);
  }
  ScreenRect rect_;
  int max_per_pixel_ = 64;
  std::vector<std::int32_t> head_;        // per pixel: its list (−1: empty)
  std::vector<std::uint16_t> count_;      // per pixel: fragments in its list
  std::vector<Fragment> pool_;
  std::vector<std::uint32_t> layer_first_;
  std::vector<std::uint16_t> layer_count_;
  std::vector<float> transmittance_;
  std::vector<Layer> layers_;
  std::vector<Fragment> scratch_;
  std::size_t fragments_ = 0, max_fragments_ = 0, dropped_ = 0, translucent_ = 0;
};

}  // namespace softgfx
