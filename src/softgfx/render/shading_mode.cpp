// The names of the raster renderer's shading and culling modes (kShadingModeNames,
// kCullModeNames): parsing and printing both read the one table of each enum.
#include <softgfx/render/raster_renderer.h>

#include <softgfx/util/error.h>

namespace softgfx {

ShadingMode parse_shading_mode(const std::string& text, const std::string& what) {
  if (const std::optional<ShadingMode> m = find_enum(kShadingModeNames, text)) return *m;
  fail_field(what, "unknown shading '" + text + "' (expected " + enum_choices(kShadingModeNames) + ")");
}

const char* to_string(ShadingMode m) { return enum_c_name(kShadingModeNames, m); }

CullMode parse_cull_mode(const std::string& text, const std::string& what) {
  if (const std::optional<CullMode> m = find_enum(kCullModeNames, text)) return *m;
  fail_field(what, "unknown culling mode '" + text + "' (expected " + enum_choices(kCullModeNames) + ")");
}

const char* to_string(CullMode m) { return enum_c_name(kCullModeNames, m); }

}  // namespace softgfx
