#include <softgfx/util/input_file.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <softgfx/util/error.h>

namespace softgfx {

std::string quoted_path(const std::string& path) {
  const std::filesystem::path p(path);
  if (path.empty() || p.is_absolute()) return "'" + path + "'";
  std::error_code ec;
  const std::filesystem::path abs = std::filesystem::absolute(p, ec);
  if (ec) return "'" + path + "'";
  return "'" + path + "' (" + abs.lexically_normal().string() + ")";
}

namespace {

[[noreturn]] void fail_read(const std::string& path, const std::string& reason) {
  fail_io("cannot read " + quoted_path(path) + ": " + reason);
}

// Why a file of this type is not read, or "" for a regular file.
std::string refusal(const struct stat& st) {
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISDIR(st.st_mode)) return std::strerror(EISDIR);
  const char* what = S_ISFIFO(st.st_mode)   ? "a FIFO or pipe"
                     : S_ISCHR(st.st_mode)  ? "a character device"
                     : S_ISBLK(st.st_mode)  ? "a block device"
                     : S_ISSOCK(st.st_mode) ? "a socket"
                                            : "of an unknown type";
  return std::string("not a regular file (it is ") + what + "); only regular files are read";
}

}  // namespace

InputFile::InputFile(const std::string& path) {
  struct stat st {};
  // The type first, so that a FIFO or a device is never opened (opening some devices has side
  // effects; opening a FIFO for reading blocks until a writer appears).
  if (::stat(path.c_str(), &st) != 0) fail_read(path, std::strerror(errno));
  if (std::string why = refusal(st); !why.empty()) fail_read(path, why);
  // O_NONBLOCK: should the path have become a FIFO since the stat, the open still returns at once
  // and the fstat below refuses it.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) fail_read(path, std::strerror(errno));
  std::string why = ::fstat(fd, &st) != 0 ? std::string(std::strerror(errno)) : refusal(st);
  if (why.empty()) {
    // Reads from a regular file never block; clear the flag all the same so stdio sees a plain file.
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    file_ = ::fdopen(fd, "rb");
    if (!file_) why = std::strerror(errno);
  }
  if (!file_) {
    ::close(fd);
    fail_read(path, why);
  }
  size_ = static_cast<std::uint64_t>(st.st_size);
}

InputFile::~InputFile() {
  if (file_) std::fclose(file_);
}

std::string read_input_file(const std::string& path, std::uint64_t max_bytes, std::string_view what) {
  auto too_large = [&](const std::string& size) {
    fail(path + ": the file has " + size + " bytes, more than the " + std::to_string(max_bytes) + " allowed for " +
         std::string(what));
  };
  InputFile in(path);
  if (in.size() > max_bytes) too_large(std::to_string(in.size()));
  std::string data(static_cast<std::size_t>(in.size()), '\0');
  std::size_t got = data.empty() ? 0 : std::fread(data.data(), 1, data.size(), in.file());
  data.resize(got);
  // A file that grew since the fstat is read on, but never past the cap.
  char buf[1 << 16];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, in.file())) > 0;) {
    if (data.size() + n > max_bytes) too_large("over " + std::to_string(max_bytes));
    data.append(buf, n);
  }
  if (std::ferror(in.file())) fail_read(path, std::strerror(errno ? errno : EIO));
  return data;
}

}  // namespace softgfx
