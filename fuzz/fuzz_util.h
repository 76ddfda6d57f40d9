// Shared by the fuzz targets: what counts as a finding, and a scratch file for the readers that
// take a path.  A target hands its input to one parser; the parser may accept it or reject it
// with softgfx::Error (the contract's exit 2/1), and anything else (another exception, a crash, a
// sanitizer report, a leak, a timeout, an allocation beyond -malloc_limit_mb) is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include <unistd.h>

#include <softgfx/util/error.h>

namespace softgfx::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Runs fn; an Error is an expected rejection, any other exception escapes (libFuzzer and the
// replay driver report an uncaught exception as a crash).
template <class Fn>
int expect_only_errors(Fn&& fn) {
  try {
    fn();
  } catch (const Error&) {
  }
  return 0;
}

// One regular file per process, rewritten with each input, for the image readers (which read
// a path).  In $TMPDIR (default /tmp) and removed at exit.
class ScratchFile {
 public:
  explicit ScratchFile(const char* suffix) {
    const char* dir = std::getenv("TMPDIR");
    path_ = std::string(dir && *dir ? dir : "/tmp") + "/softgfx-fuzz-XXXXXX" + suffix;
    fd_ = mkstemps(path_.data(), static_cast<int>(std::string_view(suffix).size()));
    if (fd_ < 0) {
      std::perror("softgfx fuzz: mkstemps");
      std::abort();
    }
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  ~ScratchFile() {
    ::close(fd_);
    ::unlink(path_.c_str());
  }

  // Replaces the file's contents with the bytes and returns its path.
  const std::string& write(const std::uint8_t* data, std::size_t size) {
    if (::ftruncate(fd_, 0) != 0 || ::lseek(fd_, 0, SEEK_SET) != 0) std::abort();
    for (std::size_t done = 0; done < size;) {
      const ssize_t n = ::write(fd_, data + done, size - done);
      if (n <= 0) std::abort();
      done += static_cast<std::size_t>(n);
    }
    return path_;
  }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace softgfx::fuzz
