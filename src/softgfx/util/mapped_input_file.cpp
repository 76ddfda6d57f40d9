// The mapped input file (mapped_input_file.h): InputFile's checks, read_input_file's size cap,
// then one read-only private mapping of the descriptor.
#include <softgfx/util/mapped_input_file.h>

#include <cstdio>

#include <softgfx/util/error.h>
#include <softgfx/util/input_file.h>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/mman.h>
#include <sys/stat.h>
#define SOFTGFX_HAVE_MMAP 1
#endif

namespace softgfx {

MappedInputFile::MappedInputFile(const std::string& path, std::uint64_t max_bytes, std::string_view what) {
  const InputFile in(path);
  if (in.size() > max_bytes)  // read_input_file's message
    fail(path + ": the file has " + std::to_string(in.size()) + " bytes, more than the " + std::to_string(max_bytes) +
         " allowed for " + std::string(what));
#ifdef SOFTGFX_HAVE_MMAP
  if (in.size() == 0) return;
  const int fd = fileno(in.file());
  const auto size = static_cast<std::size_t>(in.size());
  void* p = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
  if (p == MAP_FAILED) return;
  // A file that changed size since it was opened is read instead (read_input_file reads on to
  // the cap, where a mapping would stop at the old size or fault past the new end).
  struct stat st {};
  if (::fstat(fd, &st) != 0 || static_cast<std::uint64_t>(st.st_size) != in.size()) {
    ::munmap(p, size);
    return;
  }
  data_ = p;
  size_ = size;
#endif
}

MappedInputFile::~MappedInputFile() {
#ifdef SOFTGFX_HAVE_MMAP
  if (data_) ::munmap(data_, size_);
#endif
}

}  // namespace softgfx
