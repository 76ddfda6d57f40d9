#include <softgfx/image/file_reader.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>

#include <softgfx/util/error.h>

namespace softgfx::detail {

// InputFile refuses directories, FIFOs and devices (an Io Error naming the path) before reading.
FileReader::FileReader(std::string path)
    : path_(std::move(path)), in_(path_), file_(in_.file()), size_(static_cast<long long>(in_.size())) {}

bool FileReader::fill() {
  if (buf_.empty()) buf_.resize(1 << 16);
  consumed_ += static_cast<long long>(end_);
  pos_ = 0;
  end_ = std::fread(buf_.data(), 1, buf_.size(), file_);
  if (end_ == 0) check_stream();
  return end_ > 0;
}

std::size_t FileReader::read(void* dst, std::size_t n) {
  auto* out = static_cast<unsigned char*>(dst);
  std::size_t done = 0;
  if (pos_ < end_) {  // what is still buffered
    done = std::min(n, end_ - pos_);
    std::memcpy(out, buf_.data() + pos_, done);
    pos_ += done;
  }
  if (done < n) {  // the rest straight from the file
    consumed_ += static_cast<long long>(end_);
    pos_ = end_ = 0;
    const std::size_t got = std::fread(out + done, 1, n - done, file_);
    consumed_ += static_cast<long long>(got);
    done += got;
    if (done < n) check_stream();
  }
  return done;
}

long long FileReader::remaining() const {
  if (size_ < 0) return -1;
  return size_ - consumed_ - static_cast<long long>(pos_);
}

void FileReader::check_stream() const {
  if (std::ferror(file_)) fail_io("cannot read '" + path_ + "': " + std::strerror(errno ? errno : EIO));
}

}  // namespace softgfx::detail
