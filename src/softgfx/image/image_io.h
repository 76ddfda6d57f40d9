// Reading and writing images: PNG (via libpng; written as 8-bit RGB/RGBA, read from any colour
// type and bit depth), PPM (P6 binary and P3 ASCII read, also P5/P2 graymaps, maxval up to
// 65535; P6 8-bit written) and PFM (32-bit float, "PF" three channels or "Pf" one, rows stored
// bottom to top as the format requires).  Writers choose the format from the file extension;
// read_image from the file's magic number.  Writers go through a temporary file renamed into
// place, so a failed write never leaves a partial output.  Unreadable/unwritable files are
// ErrorKind::Io (exit 1); malformed contents are ErrorKind::BadInput (exit 2), the message naming
// the file and what is wrong.  Sizes beyond Image::kMaxSide are rejected before allocating.
// 8-bit values are read as code / (2^depth − 1) with no gamma curve.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <softgfx/image/image.h>

namespace softgfx {

enum class ImageFormat { Png, Ppm, Pfm };

struct WriteOptions {
  bool srgb = false;   // encode 8-bit outputs with the sRGB curve instead of storing linear values
  bool alpha = false;  // PNG: write the alpha channel (RGBA) instead of RGB
};

// From the extension (.png, .ppm, .pfm; case-insensitive); anything else is an Error.
ImageFormat image_format_for(const std::string& path);

Image read_image(const std::string& path);
void write_image(const Image& img, const std::string& path, const WriteOptions& opt = {});

// Streaming access for pictures too large to copy (a 16384² float image is 4 GiB):
//   reading calls start(width, height) once the header is checked, then row(j, pixels) once
//   for every image row j (0 = top; a PFM delivers its rows bottom first), holding one row of
//   the file at a time (an interlaced PNG: the whole decoded file, 4 or 8 bytes per pixel);
//   writing asks rgba(j, out) for each row in the file's order (PFM: bottom first), encoding
//   each before asking for the next.  The rows are 8-bit R, G, B, A codes (4·width bytes): PNG
//   and PPM store the codes (opt.srgb only adds the PNG's sRGB tag, opt.alpha the alpha
//   channel), PFM stores code/255.
struct ImageRowSink {
  std::function<void(int width, int height)> start;
  std::function<void(int j, const Rgba* pixels)> row;
};
void read_image_rows(const std::string& path, const ImageRowSink& sink);
using Rgba8RowSource = std::function<void(int j, unsigned char* rgba)>;
void write_image_rgba8(int width, int height, const Rgba8RowSource& rgba, const std::string& path,
                       const WriteOptions& opt = {});

Image read_png(const std::string& path);
void write_png(const Image& img, const std::string& path, const WriteOptions& opt = {});
Image read_ppm(const std::string& path);
void write_ppm(const Image& img, const std::string& path, const WriteOptions& opt = {});
// A PFM holds one channel ("Pf") or three ("PF"); a one-channel image reads into r = g = b.
Image read_pfm(const std::string& path);
void write_pfm(const Image& img, const std::string& path);
// Single-channel PFM ("Pf") of `values` (row-major, row 0 at the top), e.g. a depth buffer.
void write_pfm_gray(const std::vector<float>& values, int width, int height, const std::string& path);
std::vector<float> read_pfm_gray(const std::string& path, int& width, int& height);

}  // namespace softgfx
