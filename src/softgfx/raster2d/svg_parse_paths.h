// The two element sources of parse_svg (svg_parse.cpp), for the tests and the fuzz target that
// compare them: the pull reader of SVG's XML subset, and pugixml's tree, the reference.  parse_svg
// is the first where it gives a document and the second otherwise.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <softgfx/raster2d/svg.h>

namespace softgfx {

// The document from the pull reader (svg_xml_reader.h); nothing where the text is outside its
// XML subset; an Error as parse_svg's for the same element (its message may differ from
// parse_svg's where the text also has an XML error, which parse_svg reports first).
std::optional<SvgDocument> parse_svg_streaming(std::string_view text, const std::string& name = "<svg>",
                                               const SvgLimits& limits = {});
// The document from pugixml's tree: any text, every error.
SvgDocument parse_svg_tree(std::string_view text, const std::string& name = "<svg>", const SvgLimits& limits = {});

// Whether two documents are the same: every field, every item's path, CTM and style, bit for bit.
bool svg_documents_equal(const SvgDocument& a, const SvgDocument& b);

}  // namespace softgfx
