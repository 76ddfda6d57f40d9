#include <softgfx/distribute/communicator.h>

#include <softgfx/util/error.h>

namespace softgfx::distribute {

const std::byte* BytesReader::need(std::size_t n) {
  if (n > in_.size() - at_) truncated();
  const std::byte* p = in_.data() + at_;
  at_ += n;
  return p;
}

void BytesReader::truncated() { fail("a message from another rank is truncated"); }

}  // namespace softgfx::distribute
