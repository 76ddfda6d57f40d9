// The row-streaming readers and writers behind image_io.h (private to image/): each format's
// decoder hands its rows to an ImageRowSink, and the whole-image readers are the sink that
// fills an Image.
#pragma once

#include <algorithm>
#include <string>

#include <softgfx/image/image_io.h>

namespace softgfx::detail {

void read_png_rows(const std::string& path, const ImageRowSink& sink);
void read_ppm_rows(const std::string& path, const ImageRowSink& sink);
void read_pfm_rows(const std::string& path, const ImageRowSink& sink);

void write_png_rgba8(int width, int height, const Rgba8RowSource& rgba, const std::string& path,
                     const WriteOptions& opt);
void write_ppm_rgba8(int width, int height, const Rgba8RowSource& rgba, const std::string& path);
void write_pfm_rgba8(int width, int height, const Rgba8RowSource& rgba, const std::string& path);

// A sink that allocates `img` at start() and copies each row into it.
inline ImageRowSink image_sink(Image& img) {
  return {[&img](int w, int h) { img = Image(w, h); },
          [&img](int j, const Rgba* px) { std::copy(px, px + img.width(), img.row(j)); }};
}

}  // namespace softgfx::detail
