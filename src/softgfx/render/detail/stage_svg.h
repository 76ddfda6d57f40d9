// The BSP tree as a diagram (the bsp stage picture's SVG, stage_images.h), and the colours that
// tie the diagram's nodes to the pixels of the node picture.
#pragma once

#include <cstddef>
#include <string>

#include <softgfx/color/color.h>
#include <softgfx/visibility/bsp_tree.h>

namespace softgfx {

// Distinct colours for consecutive indices (hues a golden angle apart): node k's colour.
Color stage_index_color(std::size_t i);

namespace raster_detail {

// An SVG drawing of the tree: each node a box in its colour, labelled with its index and its
// splitting polygon (the source triangle of its first coplanar fragment), the front child below
// it on the left (green edge), the back child on the right (red, dashed).  Levels are drawn from
// the root down while they hold at most kMaxNodes nodes in all; a deeper subtree is one grey box
// "+n" (its node count).  `drawn` receives the number of node boxes drawn.
inline constexpr std::size_t kBspSvgMaxNodes = 255;
std::string bsp_tree_svg(const BspTree& tree, std::size_t& drawn);

}  // namespace raster_detail
}  // namespace softgfx
