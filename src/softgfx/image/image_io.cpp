// Choosing the image format: by extension when writing, by the file's magic number when
// reading (so a misnamed file still reads, and a file that is none of the three is reported
// as such).
#include <softgfx/image/image_io.h>

#include <cstring>

#include <softgfx/image/exr_io.h>
#include <softgfx/image/file_reader.h>
#include <softgfx/image/image_rows.h>
#include <softgfx/util/error.h>

namespace softgfx {

// (.exr is written by write_exr, exr_io.h: the writers below hand such paths to it before asking
// for the format, and image_format_for names it among the formats it expects.)
ImageFormat image_format_for(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  std::string ext = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : path.substr(dot + 1);
  for (char& c : ext)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  if (ext == "png") return ImageFormat::Png;
  if (ext == "ppm") return ImageFormat::Ppm;
  if (ext == "pfm") return ImageFormat::Pfm;
  fail("'" + path + "': unknown image format (the file name must end in .png, .ppm, .pfm or .exr)");
}

void read_image_rows(const std::string& path, const ImageRowSink& sink) {
  unsigned char magic[8] = {};
  std::size_t n = 0;
  {
    detail::FileReader f(path);
    n = f.read(magic, sizeof magic);
  }
  static constexpr unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (n == 8 && std::memcmp(magic, kPng, 8) == 0) return detail::read_png_rows(path, sink);
  if (n >= 2 && magic[0] == 'P' && (magic[1] == '6' || magic[1] == '3' || magic[1] == '5' || magic[1] == '2'))
    return detail::read_ppm_rows(path, sink);
  if (n >= 2 && magic[0] == 'P' && (magic[1] == 'F' || magic[1] == 'f')) return detail::read_pfm_rows(path, sink);
  fail(path + ": not a PNG, PPM or PFM image (unrecognised magic number)");
}

Image read_image(const std::string& path) {
  Image img;
  read_image_rows(path, detail::image_sink(img));
  return img;
}

void write_image_rgba8(int width, int height, const Rgba8RowSource& rgba, const std::string& path,
                       const WriteOptions& opt) {
  if (is_exr_path(path)) {
    // (EXR stores floats: the codes as code/255, as a PFM does.)
    Image img(width, height);
    std::vector<unsigned char> row(4 * static_cast<std::size_t>(width));
    for (int j = 0; j < height; ++j) {
      rgba(j, row.data());
      for (int i = 0; i < width; ++i)
        img.row(j)[i] = {row[4 * i] / 255.0f, row[4 * i + 1] / 255.0f, row[4 * i + 2] / 255.0f, row[4 * i + 3] / 255.0f};
    }
    return write_exr(img, path);
  }
  switch (image_format_for(path)) {
    case ImageFormat::Png: return detail::write_png_rgba8(width, height, rgba, path, opt);
    case ImageFormat::Ppm: return detail::write_ppm_rgba8(width, height, rgba, path);
    case ImageFormat::Pfm: return detail::write_pfm_rgba8(width, height, rgba, path);
  }
}

void write_image(const Image& img, const std::string& path, const WriteOptions& opt) {
  if (is_exr_path(path)) return write_exr(img, path);  // linear floats: opt does not apply
  switch (image_format_for(path)) {
    case ImageFormat::Png: return write_png(img, path, opt);
    case ImageFormat::Ppm: return write_ppm(img, path, opt);
    case ImageFormat::Pfm: return write_pfm(img, path);
  }
}

}  // namespace softgfx
