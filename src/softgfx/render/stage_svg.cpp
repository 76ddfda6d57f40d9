// The BSP tree's diagram (detail/stage_svg.h): levels chosen so that at most kBspSvgMaxNodes
// boxes are drawn, a tidy layout (each leaf of the drawn tree one slot, a parent centred over its
// children), and plain SVG 1.1 (boxes, lines, text) that any viewer shows.
// Invariants: children follow their parents in BspTree::nodes(), so subtree sizes come from one
// backward pass; the layout recursion is at most the drawn levels deep.
#include <softgfx/render/detail/stage_svg.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <vector>

namespace softgfx::raster_detail {
namespace {

constexpr double kSlot = 70, kLevel = 80, kBoxW = 60, kBoxH = 34, kMargin = 20;

std::string hex(Color c) {
  auto byte = [](double v) { return static_cast<int>(std::clamp(v, 0.0, 1.0) * 255 + 0.5); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buf;
}

struct BspDiagramLayout {
  std::span<const BspTree::Node> nodes;
  std::vector<std::size_t> level, size;
  std::size_t levels = 0;  // levels drawn
  std::vector<double> x;   // slot centre of each drawn node or collapsed box
  double next_slot = 0;

  bool drawn(std::int32_t n) const { return n >= 0 && level[static_cast<std::size_t>(n)] < levels; }
  // Post-order placement: leaves (and collapsed subtrees) take the next slot.
  void place(std::int32_t n) {
    const auto k = static_cast<std::size_t>(n);
    const BspTree::Node& node = nodes[k];
    const bool inner = level[k] < levels;
    if (!inner) {
      x[k] = next_slot++;
      return;
    }
    std::vector<double> xs;
    for (std::int32_t c : {node.front, node.back})
      if (c >= 0) place(c), xs.push_back(x[static_cast<std::size_t>(c)]);
    x[k] = xs.empty() ? next_slot++ : (xs.front() + xs.back()) / 2;
  }
};

}  // namespace

std::string bsp_tree_svg(const BspTree& tree, std::size_t& drawn) {
  BspDiagramLayout L;
  L.nodes = tree.nodes();
  const std::size_t n = L.nodes.size();
  L.level.assign(n, 0);
  L.size.assign(n, 1);
  L.x.assign(n, 0);
  std::vector<std::size_t> per_level;
  for (std::size_t k = 0; k < n; ++k) {  // parents come before children
    if (L.level[k] >= per_level.size()) per_level.resize(L.level[k] + 1, 0);
    ++per_level[L.level[k]];
    for (std::int32_t c : {L.nodes[k].front, L.nodes[k].back})
      if (c >= 0) L.level[static_cast<std::size_t>(c)] = L.level[k] + 1;
  }
  for (std::size_t k = n; k-- > 0;)
    for (std::int32_t c : {L.nodes[k].front, L.nodes[k].back})
      if (c >= 0) L.size[k] += L.size[static_cast<std::size_t>(c)];
  // As many levels as fit kBspSvgMaxNodes boxes (at least the root's).
  std::size_t total = 0;
  L.levels = 0;
  for (std::size_t l = 0; l < per_level.size(); ++l) {
    if (l > 0 && total + per_level[l] > kBspSvgMaxNodes) break;
    total += per_level[l];
    L.levels = l + 1;
  }
  drawn = std::min(total, n);
  if (n > 0) L.place(0);
  const double width = std::max(std::max(1.0, L.next_slot) * kSlot + 2 * kMargin, 300.0);
  const std::size_t rows = n == 0 ? 1 : L.levels + (L.levels < per_level.size() ? 1 : 0);
  const double height = static_cast<double>(rows) * kLevel + 2 * kMargin + 30;
  auto cx = [&](std::size_t k) { return kMargin + L.x[k] * kSlot + kSlot / 2; };
  auto cy = [&](std::size_t k) { return kMargin + 30 + static_cast<double>(L.level[k]) * kLevel + kBoxH / 2; };

  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height << "\" viewBox=\"0 0 "
    << width << " " << height << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << kMargin << "\" y=\"" << kMargin << "\">BSP tree: " << n << " nodes, depth " << tree.depth() << ", "
    << tree.drawn_fragments().size() << " fragments (" << tree.splits() << " splits)</text>\n";
  s << "<text x=\"" << kMargin << "\" y=\"" << kMargin + 14 << "\">front child: green edge, back child: red dashed</text>\n";
  // Edges first, under the boxes.
  for (std::size_t k = 0; k < n; ++k) {
    if (!L.drawn(static_cast<std::int32_t>(k))) continue;
    for (int side = 0; side < 2; ++side) {
      const std::int32_t c = side == 0 ? L.nodes[k].front : L.nodes[k].back;
      if (c < 0) continue;
      const auto ck = static_cast<std::size_t>(c);
      s << "<line x1=\"" << cx(k) << "\" y1=\"" << cy(k) + kBoxH / 2 << "\" x2=\"" << cx(ck) << "\" y2=\"" << cy(ck) - kBoxH / 2
        << "\" stroke=\"" << (side == 0 ? "#1a9e2a" : "#d0302a") << "\" stroke-width=\"1.5\""
        << (side == 0 ? "" : " stroke-dasharray=\"5,3\"") << "/>\n";
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    const bool inner = L.level[k] < L.levels;
    const bool collapsed = !inner && L.level[k] == L.levels;  // the first level not drawn
    if (!inner && !collapsed) continue;
    const double x0 = cx(k) - kBoxW / 2, y0 = cy(k) - kBoxH / 2;
    if (collapsed) {
      s << "<rect x=\"" << x0 << "\" y=\"" << y0 << "\" width=\"" << kBoxW << "\" height=\"" << kBoxH
        << "\" rx=\"4\" fill=\"#dddddd\" stroke=\"#888888\"/>\n";
      s << "<text x=\"" << cx(k) << "\" y=\"" << cy(k) + 4 << "\" text-anchor=\"middle\">+" << L.size[k] << "</text>\n";
      continue;
    }
    const BspTree::Node& node = L.nodes[k];
    const std::uint32_t source = node.count > 0 ? tree.fragments()[tree.drawn_fragments()[node.first]].source : 0;
    s << "<rect x=\"" << x0 << "\" y=\"" << y0 << "\" width=\"" << kBoxW << "\" height=\"" << kBoxH << "\" rx=\"4\" fill=\""
      << hex(stage_index_color(k)) << "\" stroke=\"#333333\"/>\n";
    s << "<text x=\"" << cx(k) << "\" y=\"" << y0 + 14 << "\" text-anchor=\"middle\">node " << k << "</text>\n";
    s << "<text x=\"" << cx(k) << "\" y=\"" << y0 + 27 << "\" text-anchor=\"middle\">tri " << source;
    if (node.count > 1) s << " +" << node.count - 1;
    s << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace softgfx::raster_detail
