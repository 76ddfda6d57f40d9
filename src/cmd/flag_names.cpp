#include "cmd/flag_names.h"

#include <string>

namespace softgfx::cli {
namespace {

// render: every field of the render options' table (pipeline/render_scene.h), keep_depth and the
// fields of RasterOptions, RayTraceOptions and radiosity's that reach the user's messages.  The
// flags are the fields with '-' for '_', except the crease angle's and keep_depth's.  It is also
// what `softgfx render` binds its flags from (cmd_render.cpp), so there is one such list.
constexpr FieldFlag kRenderFlags[] = {
    {"method", "--method"},         {"width", "--width"},
    {"height", "--height"},         {"threads", "--threads"},
    {"repeat", "--repeat"},         {"visibility", "--visibility"},
    {"shading", "--shading"},       {"depth_in", "--depth-in"},
    {"color_in", "--color-in"},     {"depth_test", "--depth-test"},
    {"band_height", "--band-height"}, {"shadow_resolution", "--shadow-resolution"},
    {"shadow_bias", "--shadow-bias"}, {"hybrid_crease_deg", "--crease-angle"},
    {"cull", "--cull"},             {"max_depth", "--max-depth"},
    {"samples", "--samples"},       {"shadows", "--shadows"},
    {"projection", "--projection"}, {"patch_size", "--patch-size"},
    {"solver", "--solver"},         {"iterations", "--iterations"},
    {"hemicube_resolution", "--hemicube-resolution"}, {"exposure", "--exposure"},
    {"display", "--display"},       {"ambient", "--ambient"},
    {"keep_depth", "--depth-out"},  {"stage", "--stage"},
    {"hidden_lines", "--hidden-lines"},
    {"spectral", "--spectral"},
};
// draw and fill: the lattice picture (lattice_image.h); draw: the circle polygon (circles.h).
constexpr FieldFlag kDrawFlags[] = {{"region", "--png"}, {"zoom", "--zoom"}, {"segments", "--segments"}};
constexpr FieldFlag kFillFlags[] = {{"region", "--png"}, {"zoom", "--zoom"}};
constexpr FieldFlag kClipFlags[] = {{"window", "--window"}, {"polygon", "--polygon"}, {"clip", "--clip"}, {"subject", "POINTS"}};
constexpr FieldFlag kRender2dFlags[] = {{"width", "--width"}, {"height", "--height"}};
constexpr FieldFlag kWireframeFlags[] = {{"projection", "--projection"}};

struct CommandFlags {
  std::string_view command;
  std::span<const FieldFlag> flags;
};
constexpr CommandFlags kCommands[] = {
    {"render", kRenderFlags}, {"draw", kDrawFlags},          {"fill", kFillFlags},
    {"clip", kClipFlags},     {"render2d", kRender2dFlags},     {"wireframe", kWireframeFlags},
};

const FieldFlag* find_field(std::span<const FieldFlag> flags, std::string_view field) {
  for (const FieldFlag& f : flags)
    if (f.field == field) return &f;
  return nullptr;
}

bool identifier_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// The identifiers with an '_' in `text` that are fields of `flags`, as their flags.
std::string rename_fields_in(std::string_view text, std::span<const FieldFlag> flags) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    if (!identifier_char(text[i])) {
      out += text[i++];
      continue;
    }
    std::size_t end = i;
    while (end < text.size() && identifier_char(text[end])) ++end;
    const std::string_view word = text.substr(i, end - i);
    const FieldFlag* f = word.find('_') != std::string_view::npos ? find_field(flags, word) : nullptr;
    out += f ? f->flag : word;
    i = end;
  }
  return out;
}

}  // namespace

std::string_view flag_of(std::span<const FieldFlag> flags, std::string_view field) {
  const FieldFlag* f = find_field(flags, field);
  return f ? f->flag : std::string_view();
}

std::span<const FieldFlag> flag_names_of(std::string_view command) {
  for (const CommandFlags& c : kCommands)
    if (c.command == command) return c.flags;
  return {};
}

Error with_flag_names(const Error& e, std::span<const FieldFlag> flags) {
  // An error about no single field may still name fields in its advice ("choose a larger
  // patch_size").
  if (e.field().empty()) {
    const std::string message = rename_fields_in(e.what(), flags);
    return message == e.what() ? e : Error(message, e.kind());
  }
  const FieldFlag* f = find_field(flags, e.field());
  if (!f) return e;
  return e.renamed(std::string(f->flag), rename_fields_in(e.detail(), flags));
}

}  // namespace softgfx::cli
