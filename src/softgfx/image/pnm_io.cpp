// The Netpbm family and PFM: PPM (P6 binary, P3 ASCII; P5/P2 graymaps also read) and the
// Portable Float Map ("PF" three channels, "Pf" one), whose rows are stored bottom to top and
// whose scale's sign gives the byte order (negative: little-endian).
// Invariant: a header is fully checked (size limits, maxval, the file being long enough for
// the pixel data it announces) before any pixel memory is allocated.
#include <softgfx/image/image_io.h>

#include <bit>
#include <cstring>
#include <string>

#include <softgfx/image/file_reader.h>
#include <softgfx/image/image_rows.h>
#include <softgfx/util/atomic_file.h>
#include <softgfx/util/error.h>
#include <softgfx/util/parse.h>

namespace softgfx {
namespace {

using detail::FileReader;

bool is_space(int c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

[[noreturn]] void bad(const FileReader& r, const std::string& what) { fail(r.path() + ": " + what); }

// Whitespace and '#' comments (to the end of the line) between header fields.
void skip_space_and_comments(FileReader& r) {
  for (;;) {
    int c = r.peek();
    if (c == '#') {
      while ((c = r.get()) != -1 && c != '\n' && c != '\r') {
      }
    } else if (is_space(c)) {
      r.get();
    } else {
      return;
    }
  }
}

// The next header field: a run of characters up to whitespace, a comment or the end.
std::string header_token(FileReader& r, const std::string& part, const char* field) {
  skip_space_and_comments(r);
  std::string t;
  for (int c = r.peek(); c != -1 && !is_space(c) && c != '#'; c = r.peek()) {
    if (t.size() >= 32) bad(r, "invalid " + part + ": " + field + " '" + t + "...' is too long");
    t += static_cast<char>(r.get());
  }
  if (t.empty()) bad(r, "truncated " + part + ": " + field + " is missing");
  return t;
}

// A non-negative decimal integer field (width, height, maxval, an ASCII sample); at most 9
// digits, so no overflow.  `part` says where it is ("PPM header").
int decimal_field(FileReader& r, const std::string& part, const char* field) {
  const std::string t = header_token(r, part, field);
  bool digits = t.size() <= 9;
  for (char c : t) digits = digits && c >= '0' && c <= '9';
  if (!digits) bad(r, "invalid " + part + ": " + field + " '" + t + "' is not a non-negative integer");
  return std::stoi(t);
}

int header_int(FileReader& r, const std::string& format, const char* field) {
  return decimal_field(r, format + " header", field);
}

// After the last header field comes exactly one whitespace character, then the pixel data.
void end_of_header(FileReader& r, const std::string& format) {
  if (!is_space(r.get())) bad(r, "invalid " + format + " header: expected one whitespace character before the pixel data");
}

void check_size(FileReader& r, int w, int h) {
  try {
    Image::check_size(w, h);
  } catch (const Error& e) {
    bad(r, e.what());
  }
}

// The pixel data the header announces must be in the file (when its size is known) before the
// image is allocated, so a forged header cannot make the reader allocate gigabytes.
void check_available(FileReader& r, long long needed, const std::string& what) {
  const long long have = r.remaining();
  if (have >= 0 && have < needed)
    bad(r, "truncated: " + what + " needs " + std::to_string(needed) + " bytes, the file has " + std::to_string(have) +
               " after the header");
}

// ---- PPM / PGM -------------------------------------------------------------------------------

void read_netpbm(FileReader& r, const ImageRowSink& sink) {
  const int c0 = r.get(), c1 = r.get();
  if (c0 != 'P' || (c1 != '6' && c1 != '3' && c1 != '5' && c1 != '2'))
    bad(r, "not a PPM file (expected the magic number P6 or P3)");
  const bool binary = c1 == '6' || c1 == '5';
  const int channels = c1 == '6' || c1 == '3' ? 3 : 1;
  const std::string format = channels == 3 ? "PPM" : "PGM";
  if (!is_space(r.peek()) && r.peek() != '#') bad(r, "invalid " + format + " header: no whitespace after the magic number");
  const int w = header_int(r, format, "width");
  const int h = header_int(r, format, "height");
  const int maxval = header_int(r, format, "maxval");
  if (maxval < 1 || maxval > 65535) bad(r, "invalid " + format + " header: maxval " + std::to_string(maxval) + " is not in 1..65535");
  end_of_header(r, format);
  check_size(r, w, h);

  const std::size_t samples_per_row = static_cast<std::size_t>(w) * channels;
  const long long samples = static_cast<long long>(samples_per_row) * h;
  const int bytes_per_sample = maxval < 256 ? 1 : 2;
  // ASCII samples take at least one digit and one separator each.
  check_available(r, binary ? samples * bytes_per_sample : 2 * samples - 1, "the pixel data");

  sink.start(w, h);
  std::vector<Rgba> line(static_cast<std::size_t>(w));
  // code / maxval as one correctly rounded division (51/255 is exactly the float 0.2f).
  const float max = static_cast<float>(maxval);
  std::vector<unsigned char> bytes(binary ? samples_per_row * bytes_per_sample : 0);
  std::vector<int> row(samples_per_row);
  const std::string data_part = format + " pixel data";
  for (int y = 0; y < h; ++y) {
    if (binary) {
      if (r.read(bytes.data(), bytes.size()) != bytes.size())
        bad(r, "truncated: the pixel data ends in row " + std::to_string(y));
      for (std::size_t k = 0; k < samples_per_row; ++k)
        row[k] = bytes_per_sample == 1 ? bytes[k] : (bytes[2 * k] << 8) | bytes[2 * k + 1];  // big-endian
    } else {
      for (std::size_t k = 0; k < samples_per_row; ++k) {
        skip_space_and_comments(r);
        if (r.peek() == -1)
          bad(r, "truncated: " + std::to_string(static_cast<long long>(y) * samples_per_row + k) + " of " +
                     std::to_string(samples) + " samples");
        row[k] = decimal_field(r, data_part, "sample");
      }
    }
    Rgba* out = line.data();
    for (int x = 0; x < w; ++x) {
      const int* s = row.data() + static_cast<std::size_t>(x) * channels;
      for (int k = 0; k < channels; ++k)
        if (s[k] > maxval)
          bad(r, "sample " + std::to_string(s[k]) + " at pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                     ") exceeds maxval " + std::to_string(maxval));
      const float v0 = static_cast<float>(s[0]) / max;
      out[x] = channels == 3 ? Rgba{v0, static_cast<float>(s[1]) / max, static_cast<float>(s[2]) / max, 1}
                             : Rgba{v0, v0, v0, 1};
    }
    sink.row(y, out);
  }
}

// ---- PFM -------------------------------------------------------------------------------------

struct PfmHeader {
  int width = 0, height = 0, channels = 0;
  bool little_endian = true;
};

PfmHeader read_pfm_header(FileReader& r) {
  const int c0 = r.get(), c1 = r.get();
  if (c0 != 'P' || (c1 != 'F' && c1 != 'f')) bad(r, "not a PFM file (expected the magic number PF or Pf)");
  if (!is_space(r.peek())) bad(r, "invalid PFM header: no whitespace after the magic number");
  PfmHeader hd;
  hd.channels = c1 == 'F' ? 3 : 1;
  hd.width = header_int(r, "PFM", "width");
  hd.height = header_int(r, "PFM", "height");
  const std::string t = header_token(r, "PFM header", "scale");
  const auto scale = parse_double(t);
  if (!scale || *scale == 0) bad(r, "invalid PFM header: scale '" + t + "' is not a non-zero number");
  hd.little_endian = *scale < 0;  // the sign is the byte order; the magnitude is not applied
  end_of_header(r, "PFM");
  check_size(r, hd.width, hd.height);
  check_available(r, 4LL * hd.width * hd.height * hd.channels, "the pixel data");
  return hd;
}

float load_float(const unsigned char* p, bool little) {
  const std::uint32_t u = little ? (std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 |
                                    std::uint32_t{p[3]} << 24)
                                 : (std::uint32_t{p[3]} | std::uint32_t{p[2]} << 8 | std::uint32_t{p[1]} << 16 |
                                    std::uint32_t{p[0]} << 24);
  return std::bit_cast<float>(u);
}

void store_float_le(unsigned char* p, float v) {
  const auto u = std::bit_cast<std::uint32_t>(v);
  p[0] = static_cast<unsigned char>(u);
  p[1] = static_cast<unsigned char>(u >> 8);
  p[2] = static_cast<unsigned char>(u >> 16);
  p[3] = static_cast<unsigned char>(u >> 24);
}

// Calls row_fn(j, values) for each image row j (0 = top); the file stores the bottom row first.
template <typename RowFn>
void decode_pfm_rows(FileReader& r, const PfmHeader& hd, RowFn row_fn) {
  const std::size_t n = static_cast<std::size_t>(hd.width) * hd.channels;
  std::vector<unsigned char> bytes(4 * n);
  std::vector<float> values(n);
  for (int k = 0; k < hd.height; ++k) {
    if (r.read(bytes.data(), bytes.size()) != bytes.size())
      bad(r, "truncated: the pixel data ends in stored row " + std::to_string(k));
    for (std::size_t i = 0; i < n; ++i) values[i] = load_float(bytes.data() + 4 * i, hd.little_endian);
    row_fn(hd.height - 1 - k, values.data());
  }
}

// Writes a PFM from row_fn(j, out) filling `channels` floats per pixel of image row j.
template <typename RowFn>
void write_pfm_rows(const std::string& path, int w, int h, int channels, RowFn row_fn) {
  Image::check_size(w, h);
  AtomicFile f(path);
  f.write(std::string(channels == 3 ? "PF" : "Pf") + "\n" + std::to_string(w) + " " + std::to_string(h) + "\n-1.0\n");
  const std::size_t n = static_cast<std::size_t>(w) * channels;
  std::vector<float> values(n);
  std::vector<unsigned char> bytes(4 * n);
  for (int k = 0; k < h; ++k) {  // bottom row first
    row_fn(h - 1 - k, values.data());
    for (std::size_t i = 0; i < n; ++i) store_float_le(bytes.data() + 4 * i, values[i]);
    f.write(bytes.data(), bytes.size());
  }
  f.commit();
}

}  // namespace

void detail::read_ppm_rows(const std::string& path, const ImageRowSink& sink) {
  FileReader r(path);
  read_netpbm(r, sink);
}

Image read_ppm(const std::string& path) {
  Image img;
  detail::read_ppm_rows(path, detail::image_sink(img));
  return img;
}

void detail::write_ppm_rgba8(int width, int height, const Rgba8RowSource& rgba, const std::string& path) {
  Image::check_size(width, height);
  AtomicFile f(path);
  f.write("P6\n" + std::to_string(width) + " " + std::to_string(height) + "\n255\n");
  std::vector<unsigned char> line(static_cast<std::size_t>(width) * 4), row(static_cast<std::size_t>(width) * 3);
  for (int y = 0; y < height; ++y) {
    rgba(y, line.data());
    for (int x = 0; x < width; ++x) std::memcpy(row.data() + 3 * x, line.data() + 4 * x, 3);
    f.write(row.data(), row.size());
  }
  f.commit();
}

void write_ppm(const Image& img, const std::string& path, const WriteOptions& opt) {
  if (img.empty()) fail("cannot write '" + path + "': the image is empty");
  AtomicFile f(path);
  f.write("P6\n" + std::to_string(img.width()) + " " + std::to_string(img.height()) + "\n255\n");
  std::vector<unsigned char> row(static_cast<std::size_t>(img.width()) * 3);
  for (int y = 0; y < img.height(); ++y) {
    const Rgba* p = img.row(y);
    for (int x = 0; x < img.width(); ++x) {
      row[3 * x + 0] = encode_8bit(p[x].r, opt.srgb);
      row[3 * x + 1] = encode_8bit(p[x].g, opt.srgb);
      row[3 * x + 2] = encode_8bit(p[x].b, opt.srgb);
    }
    f.write(row.data(), row.size());
  }
  f.commit();
}

void detail::read_pfm_rows(const std::string& path, const ImageRowSink& sink) {
  FileReader r(path);
  const PfmHeader hd = read_pfm_header(r);
  sink.start(hd.width, hd.height);
  std::vector<Rgba> line(static_cast<std::size_t>(hd.width));
  decode_pfm_rows(r, hd, [&](int j, const float* v) {
    for (int x = 0; x < hd.width; ++x)
      line[x] = hd.channels == 3 ? Rgba{v[3 * x], v[3 * x + 1], v[3 * x + 2], 1} : Rgba{v[x], v[x], v[x], 1};
    sink.row(j, line.data());
  });
}

Image read_pfm(const std::string& path) {
  Image img;
  detail::read_pfm_rows(path, detail::image_sink(img));
  return img;
}

void write_pfm(const Image& img, const std::string& path) {
  if (img.empty()) fail("cannot write '" + path + "': the image is empty");
  write_pfm_rows(path, img.width(), img.height(), 3, [&](int j, float* out) {
    const Rgba* p = img.row(j);
    for (int x = 0; x < img.width(); ++x) {
      out[3 * x] = p[x].r;
      out[3 * x + 1] = p[x].g;
      out[3 * x + 2] = p[x].b;
    }
  });
}

void detail::write_pfm_rgba8(int width, int height, const Rgba8RowSource& rgba, const std::string& path) {
  std::vector<unsigned char> line(static_cast<std::size_t>(width) * 4);
  write_pfm_rows(path, width, height, 3, [&](int j, float* out) {
    rgba(j, line.data());
    for (int x = 0; x < width; ++x)
      for (int k = 0; k < 3; ++k) out[3 * x + k] = static_cast<float>(line[4 * x + k]) / 255.0f;
  });
}

void write_pfm_gray(const std::vector<float>& values, int width, int height, const std::string& path) {
  Image::check_size(width, height);
  if (values.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    fail("cannot write '" + path + "': " + std::to_string(values.size()) + " values for a " + std::to_string(width) +
         "x" + std::to_string(height) + " image");
  write_pfm_rows(path, width, height, 1, [&](int j, float* out) {
    std::memcpy(out, values.data() + static_cast<std::size_t>(j) * width, sizeof(float) * width);
  });
}

std::vector<float> read_pfm_gray(const std::string& path, int& width, int& height) {
  FileReader r(path);
  const PfmHeader hd = read_pfm_header(r);
  if (hd.channels != 1) bad(r, "a three-channel PFM (PF) where a one-channel one (Pf) is expected");
  std::vector<float> values(static_cast<std::size_t>(hd.width) * hd.height);
  decode_pfm_rows(r, hd, [&](int j, const float* v) {
    std::memcpy(values.data() + static_cast<std::size_t>(j) * hd.width, v, sizeof(float) * hd.width);
  });
  width = hd.width;
  height = hd.height;
  return values;
}

}  // namespace softgfx
