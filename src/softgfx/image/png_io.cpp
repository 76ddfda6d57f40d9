// PNG through libpng's classic API.  Reading normalises every PNG colour type to 8- or 16-bit
// RGBA with libpng's transforms (palette, gray, low bit depths, tRNS; interlacing); values are
// the stored codes divided by 2^depth − 1, with no gamma applied.  Writing stores 8-bit RGB or
// RGBA, quantised as round(255·clamp(v)) (or through the sRGB curve, then tagged sRGB).
// libpng reports errors by longjmp; each step that can fail runs in a small function holding
// only trivially destructible locals, so no C++ object is skipped by the jump.
#include <softgfx/image/image_io.h>

#include <algorithm>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <new>

#include <png.h>

#include <softgfx/image/file_reader.h>
#include <softgfx/image/image_rows.h>
#include <softgfx/util/atomic_file.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

struct PngState {
  png_structp png = nullptr;
  png_infop info = nullptr;
  char message[256] = "";
};

void on_error(png_structp png, png_const_charp msg) {
  auto* st = static_cast<PngState*>(png_get_error_ptr(png));
  std::snprintf(st->message, sizeof st->message, "%s", msg ? msg : "unknown libpng error");
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}  // ancillary-chunk complaints are not errors

// ---- reading ---------------------------------------------------------------------------------

struct PngReader : PngState {
  ~PngReader() { png_destroy_read_struct(&png, &info, nullptr); }
  std::FILE* file = nullptr;
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, passes = 1;
  std::size_t raw_row_bytes = 0;  // one row of the file's own format, before the transforms
  std::size_t row_bytes = 0;      // one row after them (RGBA)
};

bool read_header(PngReader& r) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_init_io(r.png, r.file);
  png_set_sig_bytes(r.png, 8);
  // Sizes are checked against Image::kMaxSide by the caller, with the project's message.
  png_set_user_limits(r.png, 0x7fffffff, 0x7fffffff);
  // At most 1000 text and sPLT chunks are kept (each is allocated, and there is no other bound).
  png_set_chunk_cache_max(r.png, 1000);
  png_read_info(r.png, r.info);
  int depth = 0;
  png_get_IHDR(r.png, r.info, &r.width, &r.height, &depth, nullptr, nullptr, nullptr, nullptr);
  r.raw_row_bytes = (static_cast<std::size_t>(r.width) * png_get_channels(r.png, r.info) * depth + 7) / 8;
  return true;
}

// After the size checks: png_read_update_info allocates row buffers as wide as the header says.
bool setup_transforms(PngReader& r) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  const int depth = png_get_bit_depth(r.png, r.info), color = png_get_color_type(r.png, r.info);
  // Normalise to RGBA of 8 or 16 bits per channel.
  if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(r.png);
  if (color == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(r.png);
  if (png_get_valid(r.png, r.info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(r.png);
  if (color == PNG_COLOR_TYPE_GRAY || color == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(r.png);
  png_set_filler(r.png, 0xffff, PNG_FILLER_AFTER);  // opaque alpha where the file has none
  r.passes = png_set_interlace_handling(r.png);
  png_read_update_info(r.png, r.info);
  r.bit_depth = png_get_bit_depth(r.png, r.info);
  r.row_bytes = png_get_rowbytes(r.png, r.info);
  return true;
}

// code / (2^depth − 1), each a correctly rounded division (so 51 reads as exactly 0.2f).
void convert_row(const unsigned char* src, int width, int depth, Rgba* out) {
  if (depth == 16) {
    constexpr float m = 65535.0f;
    for (int x = 0; x < width; ++x, src += 8)  // big-endian samples
      out[x] = {static_cast<float>(src[0] << 8 | src[1]) / m, static_cast<float>(src[2] << 8 | src[3]) / m,
                static_cast<float>(src[4] << 8 | src[5]) / m, static_cast<float>(src[6] << 8 | src[7]) / m};
  } else {
    constexpr float m = 255.0f;
    for (int x = 0; x < width; ++x, src += 4)
      out[x] = {static_cast<float>(src[0]) / m, static_cast<float>(src[1]) / m, static_cast<float>(src[2]) / m,
                static_cast<float>(src[3]) / m};
  }
}

// A non-interlaced file is decoded row by row through one buffer; its first row is decoded
// before the image is allocated, so a header announcing far more pixels than the data holds
// usually fails before the big allocation.
bool read_first_row(PngReader& r, png_bytep row) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_read_row(r.png, row, nullptr);
  return true;
}

// `rows` holds one row buffer (non-interlaced, row 0 already decoded into it) or every row
// (interlaced: the passes fill the whole image before it can be converted); each row goes
// through `line` to the sink.  (An exception from the sink unwinds normally: setjmp only marks
// where libpng's own errors return to.)
bool read_pixels(PngReader& r, png_bytep* rows, Rgba* line, const ImageRowSink& sink) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  const int w = static_cast<int>(r.width), h = static_cast<int>(r.height);
  if (r.passes == 1) {
    for (int y = 0; y < h; ++y) {
      if (y > 0) png_read_row(r.png, rows[0], nullptr);
      convert_row(rows[0], w, r.bit_depth, line);
      sink.row(y, line);
    }
  } else {
    png_read_image(r.png, rows);
    for (int y = 0; y < h; ++y) {
      convert_row(rows[y], w, r.bit_depth, line);
      sink.row(y, line);
    }
  }
  png_read_end(r.png, nullptr);  // a file cut before IEND is malformed too
  return true;
}

[[noreturn]] void fail_png_read(const detail::FileReader& f, const PngState& st) {
  f.check_stream();  // a read error is an I/O failure, not bad contents
  if (std::strcmp(st.message, "Read Error") == 0) fail(f.path() + ": truncated PNG (unexpected end of file)");
  fail(f.path() + ": malformed PNG: " + st.message);
}

// ---- writing ---------------------------------------------------------------------------------

struct PngWriter : PngState {
  ~PngWriter() { png_destroy_write_struct(&png, &info); }
};

// The rows come from `fill(y, row)`, which writes one row in the file's layout (RGB or RGBA).
// It may throw; the exception unwinds through here normally.
bool write_all(PngWriter& wr, std::FILE* file, int width, int height, const WriteOptions& opt,
               const std::function<void(int, unsigned char*)>& fill, unsigned char* row) {
  if (setjmp(png_jmpbuf(wr.png))) return false;
  png_init_io(wr.png, file);
  png_set_IHDR(wr.png, wr.info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               opt.alpha ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // Linear values carry no colour chunk (a viewer shows the codes as they are, like OpenGL's
  // fixed-function output); sRGB-encoded ones say so.
  if (opt.srgb) png_set_sRGB_gAMA_and_cHRM(wr.png, wr.info, PNG_sRGB_INTENT_PERCEPTUAL);
  // One row filter (Up) instead of libpng's choice among all five on every row: on rendered
  // scenes and line drawings the files come out within a few per cent of the adaptive choice's
  // size (often smaller) in half its time, and compressing dominates writing a picture.  Large
  // pictures (beyond 4 Mpx) also take zlib's fastest level, for ~3x less time again.
  png_set_filter(wr.png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  if (static_cast<long long>(width) * height > (1LL << 22)) png_set_compression_level(wr.png, 1);
  png_write_info(wr.png, wr.info);
  for (int y = 0; y < height; ++y) {
    fill(y, row);
    png_write_row(wr.png, row);
  }
  png_write_end(wr.png, nullptr);
  return true;
}

void write_png_with(int width, int height, const std::string& path, const WriteOptions& opt,
                    const std::function<void(int, unsigned char*)>& fill) {
  AtomicFile f(path);
  PngWriter wr;
  wr.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, static_cast<PngState*>(&wr), on_error, on_warning);
  if (!wr.png || !(wr.info = png_create_info_struct(wr.png))) throw std::bad_alloc();
  std::vector<unsigned char> row(static_cast<std::size_t>(width) * 4);
  if (!write_all(wr, f.file(), width, height, opt, fill, row.data()))
    fail_io("cannot write '" + path + "': " + wr.message);
  f.commit();
}

// libpng allocates an ancillary chunk (text, sPLT, iCCP, unknown) at the length its header
// declares before reading a byte of it, and its chunk-size limit is only a warning for readers: a
// 100-byte file declaring a 1.9 GB iTXt cost 1.9 GB.  So the chunk lengths are walked first (a
// seek per chunk): one that runs past the end of the file is a truncation, and every allocation
// libpng makes for a chunk is then bounded by the file's size.  Leaves the file at byte 8.
void check_chunk_lengths(std::FILE* file, long long file_size, const std::string& path) {
  long long pos = 8;
  while (file_size - pos >= 8) {
    unsigned char head[8];
    if (std::fread(head, 1, 8, file) != 8) break;
    const long long length = static_cast<long long>(png_get_uint_32(head));
    const std::string type(reinterpret_cast<const char*>(head + 4), 4);
    if (length > file_size - pos - 12)
      fail(path + ": truncated PNG: the chunk at byte " + std::to_string(pos) + " declares " + std::to_string(length) +
           " bytes of data, " + std::to_string(std::max(0LL, file_size - pos - 12)) + " remain");
    pos += 12 + length;
    if (type == "IEND" || ::fseeko(file, static_cast<off_t>(pos), SEEK_SET) != 0) break;
  }
  if (::fseeko(file, 8, SEEK_SET) != 0) fail_io("cannot read '" + path + "': " + std::strerror(errno));
}

}  // namespace

void detail::read_png_rows(const std::string& path, const ImageRowSink& sink) {
  detail::FileReader f(path);
  unsigned char sig[8] = {};
  // With nothing buffered yet, read() goes straight to the FILE*, which libpng then continues.
  if (f.read(sig, 8) != 8 || png_sig_cmp(sig, 0, 8) != 0) fail(path + ": not a PNG file (bad signature)");

  if (f.remaining() >= 0) check_chunk_lengths(f.file(), f.remaining() + 8, path);

  PngReader r;
  r.file = f.file();
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, static_cast<PngState*>(&r), on_error, on_warning);
  if (!r.png || !(r.info = png_create_info_struct(r.png))) throw std::bad_alloc();
  if (!read_header(r)) fail_png_read(f, r);

  const int w = static_cast<int>(std::min<png_uint_32>(r.width, 0x7fffffff));
  const int h = static_cast<int>(std::min<png_uint_32>(r.height, 0x7fffffff));
  try {
    Image::check_size(w, h);
  } catch (const Error& e) {
    fail(path + ": " + e.what());
  }
  // Deflate expands at most 1032:1, so a header announcing more filtered rows than the file
  // could decompress to is a lie (or a truncation); reject it before allocating.
  const long long size = f.remaining() + 8;
  const long long raw = static_cast<long long>(r.raw_row_bytes + 1) * h;
  if (f.remaining() >= 0 && raw > 1032 * size)
    fail(path + ": truncated PNG: " + std::to_string(w) + "x" + std::to_string(h) + " pixels cannot come from " +
         std::to_string(size) + " bytes");
  if (!setup_transforms(r)) fail_png_read(f, r);
  if (r.bit_depth != 8 && r.bit_depth != 16) fail(path + ": unsupported PNG bit depth " + std::to_string(r.bit_depth));
  if (r.row_bytes != static_cast<std::size_t>(r.width) * (r.bit_depth / 2))
    fail(path + ": malformed PNG: unexpected row layout after expansion to RGBA");

  std::vector<unsigned char> buffer(r.row_bytes);
  if (r.passes == 1 && !read_first_row(r, buffer.data())) fail_png_read(f, r);
  sink.start(w, h);
  if (r.passes != 1) buffer.resize(r.row_bytes * static_cast<std::size_t>(h));
  std::vector<png_bytep> rows(r.passes == 1 ? 1 : static_cast<std::size_t>(h));
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k] = buffer.data() + k * r.row_bytes;
  std::vector<Rgba> line(static_cast<std::size_t>(w));
  if (!read_pixels(r, rows.data(), line.data(), sink)) fail_png_read(f, r);
}

Image read_png(const std::string& path) {
  Image img;
  detail::read_png_rows(path, detail::image_sink(img));
  return img;
}

void write_png(const Image& img, const std::string& path, const WriteOptions& opt) {
  if (img.empty()) fail("cannot write '" + path + "': the image is empty");
  const int channels = opt.alpha ? 4 : 3;
  write_png_with(img.width(), img.height(), path, opt, [&](int y, unsigned char* row) {
    const Rgba* p = img.row(y);
    unsigned char* o = row;
    for (int x = 0; x < img.width(); ++x, o += channels) {
      o[0] = encode_8bit(p[x].r, opt.srgb);
      o[1] = encode_8bit(p[x].g, opt.srgb);
      o[2] = encode_8bit(p[x].b, opt.srgb);
      if (opt.alpha) o[3] = to_8bit(p[x].a);  // alpha is coverage, never gamma-encoded
    }
  });
}

void detail::write_png_rgba8(int width, int height, const Rgba8RowSource& rgba, const std::string& path,
                             const WriteOptions& opt) {
  Image::check_size(width, height);
  std::vector<unsigned char> line(opt.alpha ? 0 : static_cast<std::size_t>(width) * 4);
  write_png_with(width, height, path, opt, [&](int y, unsigned char* row) {
    if (opt.alpha) {
      rgba(y, row);
      return;
    }
    rgba(y, line.data());
    for (int x = 0; x < width; ++x) std::memcpy(row + 3 * x, line.data() + 4 * x, 3);
  });
}

}  // namespace softgfx
