// ∂P/∂u of Bézier patches at the tessellation's grid (shape_u_directions.h): the u-derivative net
// (degree m − 1, control points m(P_{i+1,j} − P_ij)) evaluated by de Casteljau.
#include <softgfx/geometry/shape_u_directions.h>

#include <algorithm>

namespace softgfx {

std::vector<Vec3> tessellation_u_directions(std::span<const BezierPatch> patches, const TessellationOptions& o) {
  const std::size_t su = static_cast<std::size_t>(std::max(o.segments_u, 1));
  const std::size_t sv = static_cast<std::size_t>(std::max(o.segments_v, 1));
  std::vector<Vec3> out;
  out.reserve(patches.size() * (su + 1) * (sv + 1));
  for (const BezierPatch& p : patches) {
    const BezierPatch du = p.derivative_u();
    double size = 0;  // the net's extent: the scale of "vanishes"
    for (const Vec3& c : p.control_points()) size = std::max(size, length(c - p.control_points().front()));
    const double tiny = 1e-9 * std::max(size, 1e-300);
    for (std::size_t i = 0; i <= su; ++i)
      for (std::size_t j = 0; j <= sv; ++j) {
        const double u = static_cast<double>(i) / static_cast<double>(su), v = static_cast<double>(j) / static_cast<double>(sv);
        Vec3 t = du.evaluate(u, v);
        // A collapsed side (the teapot's lid and bottom centres): step toward the patch's centre.
        for (double step : {1e-6, 1e-4, 1e-2}) {
          if (length(t) > tiny) break;
          t = du.evaluate(u + (0.5 - u) * step, v + (0.5 - v) * step);
        }
        out.push_back(length(t) > tiny ? normalize(t) : Vec3{});
      }
  }
  return out;
}

}  // namespace softgfx
