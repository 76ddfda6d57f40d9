// OpenEXR output (Industrial Light & Magic's format, through the OpenEXR library): 32-bit float
// channels R, G, B holding the image's linear values unchanged (no clamping, no curve) and, when
// given, a channel Z (a depth buffer), rows top first, ZIP-compressed (lossless).  Written
// through a temporary file renamed into place, so a failed write never leaves a partial file.
#pragma once

#include <string>
#include <vector>

#include <softgfx/image/image.h>

namespace softgfx {

// True when the path ends in .exr (any case): never an Error, whatever the path.
bool is_exr_path(const std::string& path);

// `depth` (row-major, row 0 at the top, width·height values) becomes the Z channel; null: none.
// A depth buffer of another size is an Error; an unwritable path is ErrorKind::Io.
void write_exr(const Image& img, const std::string& path, const std::vector<float>* depth = nullptr);

}  // namespace softgfx
