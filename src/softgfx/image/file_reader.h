// Buffered reading of an image file for the decoders (private to image/): opening failures,
// files that are not regular files (see util/input_file.h) and read errors are Io Errors naming
// the file, and the file's size is known up front so a decoder can reject a header whose pixel
// data cannot fit in the file before allocating.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <softgfx/util/input_file.h>

namespace softgfx::detail {

class FileReader {
 public:
  explicit FileReader(std::string path);  // Io Error when the file cannot be opened
  FileReader(const FileReader&) = delete;
  FileReader& operator=(const FileReader&) = delete;

  const std::string& path() const { return path_; }
  std::FILE* file() const { return file_; }  // for libraries that read the FILE* themselves

  int get() { return pos_ < end_ || fill() ? buf_[pos_++] : -1; }  // -1 at the end
  int peek() { return pos_ < end_ || fill() ? buf_[pos_] : -1; }
  // Up to n bytes; fewer only at the end of the file.
  std::size_t read(void* dst, std::size_t n);
  // Bytes not yet consumed (known: only regular files are opened).
  long long remaining() const;
  // An Io Error when the stream failed (as opposed to reaching its end).
  void check_stream() const;

 private:
  bool fill();
  std::string path_;
  InputFile in_;
  std::FILE* file_ = nullptr;
  long long size_ = -1, consumed_ = 0;  // bytes handed out before buf_
  std::vector<unsigned char> buf_;
  std::size_t pos_ = 0, end_ = 0;
};

}  // namespace softgfx::detail
