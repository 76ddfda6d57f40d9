#include "cmd/image_files.h"

#include <algorithm>
#include <optional>

#include <softgfx/image/image_io.h>

namespace softgfx::cli {

// The library's readers and writers already report unreadable files as I/O errors (exit 1),
// malformed contents as bad input (exit 2), and write through a temporary file.
Image load_image_file(const std::string& path) { return read_image(path); }

// An image with any translucent pixel (an SVG drawing with transparent background, a flood
// fill of an RGBA file) keeps its alpha channel; opaque ones are written as RGB.
void save_image_file(const Image& img, const std::string& path) {
  WriteOptions opt;
  opt.alpha = std::any_of(img.pixels().begin(), img.pixels().end(), [](const Rgba& p) { return p.a < 1; });
  write_image(img, path, opt);
}

Canvas load_canvas_file(const std::string& path) {
  std::optional<Canvas> c;
  read_image_rows(path, {[&](int w, int h) { c.emplace(w, h); },
                         [&](int j, const Rgba* px) {
                           Rgba8* row = c->row(c->height() - 1 - j);
                           for (int x = 0; x < c->width(); ++x) row[x] = to_rgba8(px[x]);
                         }});
  return std::move(*c);
}

void save_canvas_file(const Canvas& c, const std::string& path) {
  WriteOptions opt;
  opt.alpha = false;
  for (int y = 0; y < c.height() && !opt.alpha; ++y)
    opt.alpha = std::any_of(c.row(y), c.row(y) + c.width(), [](Rgba8 p) { return alpha8(p) < 255; });
  write_image_rgba8(c.width(), c.height(),
                    [&](int j, unsigned char* out) {
                      const Rgba8* row = c.row(c.height() - 1 - j);
                      for (int x = 0; x < c.width(); ++x, out += 4) {
                        out[0] = red8(row[x]);
                        out[1] = green8(row[x]);
                        out[2] = blue8(row[x]);
                        out[3] = alpha8(row[x]);
                      }
                    },
                    path, opt);
}

}  // namespace softgfx::cli
