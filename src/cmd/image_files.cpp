#include "cmd/image_files.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>

#include <softgfx/image/image_io.h>
#include <softgfx/raster2d/svg_writer.h>
#include <softgfx/util/atomic_file.h>
#include <softgfx/util/error.h>

#include "cmd/output_files.h"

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

bool is_svg_path(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".svg";
}

void check_picture_files(const std::vector<std::pair<std::string, std::string>>& option_and_path) {
  // The images go through check_output_files; an SVG output (--svg, or a path ending in .svg) is
  // probed the same way (a temporary file created and removed beside it), and no two outputs
  // may name the same file.
  auto svg = [](const std::string& option, const std::string& path) { return option == "--svg" || is_svg_path(path); };
  std::vector<OutputFile> images;
  for (const auto& [option, path] : option_and_path)
    if (!path.empty() && !svg(option, path)) images.push_back({option, path});
  check_output_files(images);
  auto same = [](const std::string& a, const std::string& b) {
    std::error_code ea, eb;
    const std::filesystem::path pa = std::filesystem::weakly_canonical(std::filesystem::absolute(a, ea), ea).lexically_normal();
    const std::filesystem::path pb = std::filesystem::weakly_canonical(std::filesystem::absolute(b, eb), eb).lexically_normal();
    return a == b || (!ea && !eb && pa == pb);
  };
  for (std::size_t i = 0; i < option_and_path.size(); ++i) {
    const auto& [option, path] = option_and_path[i];
    if (path.empty()) continue;
    for (std::size_t j = 0; j < i; ++j)
      if (!option_and_path[j].second.empty() && same(option_and_path[j].second, path))
        fail(option + ": '" + path + "' is the same file as " + option_and_path[j].first + " '" +
             option_and_path[j].second + "' (one would overwrite the other)");
    if (!svg(option, path)) continue;
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) fail_io(option + ": cannot write '" + path + "': it is a directory");
    try {
      AtomicFile probe(path);
    } catch (const Error& e) {
      throw Error(option + ": " + e.what(), e.kind());
    }
  }
}

void save_svg_file(const std::string& svg, const std::string& path) {
  AtomicFile f(path);
  f.write(svg);
  f.commit();
}

void write_picture(const Canvas* raster, const Picture* vector, const std::string& png, const std::string& svg) {
  std::vector<OutputWriter> writers;
  for (int k = 0; k < 2; ++k) {
    const std::string& path = k == 0 ? png : svg;
    if (path.empty()) continue;
    if (k == 1 || is_svg_path(path))
      writers.push_back({path, [vector, path] { save_svg_file(picture_svg(*vector), path); }});
    else
      writers.push_back({path, [raster, path] { save_canvas_file(*raster, path); }});
  }
  write_output_files(writers);
}

}  // namespace softgfx::cli
