// EXR writing: an Imf::OutputFile over an OStream that writes the AtomicFile's temporary file, so
// the library's seeks (it goes back to fill in the line-offset table) land in that file.  A build
// without the OpenEXR headers (the WebAssembly playground; the native build requires them) knows
// .exr paths but says it cannot write them.
#include <softgfx/image/exr_io.h>

#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <exception>

#if __has_include(<OpenEXR/ImfOutputFile.h>)
#define SOFTGFX_HAVE_OPENEXR 1
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfOutputFile.h>
#endif

#include <softgfx/util/atomic_file.h>
#include <softgfx/util/error.h>

namespace softgfx {

#ifdef SOFTGFX_HAVE_OPENEXR
namespace {

class FileStream : public Imf::OStream {
 public:
  FileStream(AtomicFile& file) : Imf::OStream(file.path().c_str()), file_(file) {}
  void write(const char c[], int n) override { file_.write(c, static_cast<std::size_t>(n)); }
  uint64_t tellp() override {
    const off_t at = ftello(file_.file());
    if (at < 0) fail_io("cannot write '" + file_.path() + "': " + std::strerror(errno));
    return static_cast<uint64_t>(at);
  }
  void seekp(uint64_t pos) override {
    if (fseeko(file_.file(), static_cast<off_t>(pos), SEEK_SET) != 0)
      fail_io("cannot write '" + file_.path() + "': " + std::strerror(errno));
  }

 private:
  AtomicFile& file_;
};

}  // namespace
#endif

bool is_exr_path(const std::string& path) {
  const std::size_t n = path.size();
  return n > 4 && path[n - 4] == '.' && (path[n - 3] | 0x20) == 'e' && (path[n - 2] | 0x20) == 'x' &&
         (path[n - 1] | 0x20) == 'r' && path[n - 5] != '/';
}

#ifndef SOFTGFX_HAVE_OPENEXR
void write_exr(const Image&, const std::string& path, const std::vector<float>*) {
  throw Error("cannot write '" + path + "': this build of softgfx has no OpenEXR writer (use .pfm for float images)");
}
#else
void write_exr(const Image& img, const std::string& path, const std::vector<float>* depth) {
  const int w = img.width(), h = img.height();
  if (depth && depth->size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h))
    fail("'" + path + "': the depth buffer has " + std::to_string(depth->size()) + " values for a " + std::to_string(w) +
         "x" + std::to_string(h) + " image");
  AtomicFile file(path);
  try {
    Imf::Header header(w, h);
    header.compression() = Imf::ZIP_COMPRESSION;
    for (const char* c : {"R", "G", "B"}) header.channels().insert(c, Imf::Channel(Imf::FLOAT));
    if (depth) header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
    // The frame buffer reads the Rgba pixels in place: channel c of pixel (i, j) is at
    // base + i·sizeof(Rgba) + j·w·sizeof(Rgba).
    Imf::FrameBuffer fb;
    auto* base = reinterpret_cast<char*>(const_cast<Rgba*>(img.row(0)));
    const std::size_t xs = sizeof(Rgba), ys = sizeof(Rgba) * static_cast<std::size_t>(w);
    fb.insert("R", Imf::Slice(Imf::FLOAT, base + offsetof(Rgba, r), xs, ys));
    fb.insert("G", Imf::Slice(Imf::FLOAT, base + offsetof(Rgba, g), xs, ys));
    fb.insert("B", Imf::Slice(Imf::FLOAT, base + offsetof(Rgba, b), xs, ys));
    if (depth)
      fb.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(depth->data())), sizeof(float),
                                sizeof(float) * static_cast<std::size_t>(w)));
    FileStream stream(file);
    Imf::OutputFile out(stream, header);
    out.setFrameBuffer(fb);
    out.writePixels(h);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    fail_io("cannot write '" + path + "': " + e.what());
  }
  file.commit();
}

#endif

}  // namespace softgfx
