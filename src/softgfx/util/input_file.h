// Opening the files softgfx reads (scenes, meshes, material libraries, textures, images, SVG).
// Only regular files are read, after symbolic links are followed: a FIFO blocks its open (and
// every read) until another process writes, a character device such as /dev/zero never ends,
// and a directory has no bytes to parse.  Each is refused with an Io Error (exit status 1)
// naming the path and the reason before a single byte is read, so no input can hang the
// program or make it read without end.  The file type is checked with stat() before the open
// (a FIFO or a device is never opened at all) and again with fstat() on the opened descriptor,
// which is opened non-blocking, so a path swapped for a FIFO in between cannot block either.
// Whole-file reads also take a size cap, a BadInput Error (exit status 2) naming the limit.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace softgfx {

// A path for a message: 'PATH' as it was written, followed by the absolute path it resolves to
// when it is relative ("'scene.json' (/home/me/scene.json)"), so a reader run from another folder
// than the user expects sees which file was meant.
std::string quoted_path(const std::string& path);

class InputFile {
 public:
  // Io Error "cannot read 'PATH': REASON" (PATH as quoted_path gives it; REASON the system's
  // strerror, or why the file type is refused) unless `path` names a readable regular file.
  explicit InputFile(const std::string& path);
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  ~InputFile();

  std::FILE* file() const { return file_; }
  // The size fstat() reported when the file was opened.
  std::uint64_t size() const { return size_; }

 private:
  std::FILE* file_ = nullptr;
  std::uint64_t size_ = 0;
};

// The whole of a regular file.  A file larger than `max_bytes` is a BadInput Error
// "PATH: the file has N bytes, more than the M allowed for WHAT"; no more than `max_bytes` are
// read, even from a file that grows while it is read.
std::string read_input_file(const std::string& path, std::uint64_t max_bytes, std::string_view what);

}  // namespace softgfx
