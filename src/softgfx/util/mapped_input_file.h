// A regular input file mapped read-only into memory (POSIX mmap), for the readers of large text
// files: the page cache is mapped as it is, with no zero-filled buffer and no copy (for a 10 MB
// SVG file about 0.5 ms of CPU instead of about 9 ms to read it into a fresh string).  Opened and
// checked as InputFile and read_input_file do (the same errors, in the same order); where the
// mapping cannot be made (an empty file, a file that changed size, a platform without mmap) it
// says so and the caller reads the file with read_input_file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace softgfx {

class MappedInputFile {
 public:
  // Io Error as InputFile(path); BadInput Error as read_input_file(path, max_bytes, what) for a
  // file larger than max_bytes.
  MappedInputFile(const std::string& path, std::uint64_t max_bytes, std::string_view what);
  MappedInputFile(const MappedInputFile&) = delete;
  MappedInputFile& operator=(const MappedInputFile&) = delete;
  ~MappedInputFile();

  bool mapped() const { return data_ != nullptr; }
  // The file's bytes (empty unless mapped()).
  std::string_view text() const { return {static_cast<const char*>(data_), size_}; }

 private:
  void* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace softgfx
