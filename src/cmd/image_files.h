// Image files for the 2D subcommands (fill flood, clip --png, fill --png, render2d): one place
// that reads and writes them, so that every command reports file errors the same way (exit
// status 1 for files that cannot be read or written, 2 for malformed contents).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <softgfx/image/image.h>
#include <softgfx/raster2d/canvas.h>
#include <softgfx/raster2d/picture.h>

namespace softgfx::cli {

Image load_image_file(const std::string& path);
// Writes through a temporary file renamed into place: never a partial output.
void save_image_file(const Image& img, const std::string& path);

// The same for 8-bit canvases, which is all the 2D commands draw: image row j is canvas row
// H−1−j (Canvas::to_image's orientation).  The file streams row by row to and from the 4 bytes
// per pixel of the canvas, with no float copy of the picture (16 bytes per pixel), so a 16384²
// picture needs 1 GiB, not 5.  Channels of more than 8 bits are quantised as Canvas::from_image
// does.
Canvas load_canvas_file(const std::string& path);
void save_canvas_file(const Canvas& canvas, const std::string& path);

// Pictures (draw, fill and clip --png/--svg): a path ending in .svg (any case) takes the vector
// form of the picture, every other path an image format by extension.
bool is_svg_path(const std::string& path);
// check_output_files (output_files.h) for picture outputs: the SVG ones (option "--svg", or a
// path ending in .svg) are checked for writability and for naming the same file as another
// output, the others as images.
void check_picture_files(const std::vector<std::pair<std::string, std::string>>& option_and_path);
// Writes SVG text through a temporary file renamed into place (never a partial output).
void save_svg_file(const std::string& svg, const std::string& path);
// Writes a picture to `png` (its raster form, or the vector form where the path ends in .svg)
// and to `svg` (the vector form), each path optional; both or neither are written.  `raster`
// may be null where no raster file is asked, `vector` where no SVG is.
void write_picture(const Canvas* raster, const Picture* vector, const std::string& png, const std::string& svg);

}  // namespace softgfx::cli
