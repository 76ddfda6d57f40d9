// The message passing that distributed rendering needs, abstracted from MPI: K ranks, each with
// blocking sends and receives of byte buffers under a tag, a non-blocking poll (rank 0 of the
// tile and frame farms works between requests) and an abort that ends every rank's waiting.  MPI
// implements it in the command-line tool (src/mpi/), threads in one process here
// (thread_world.h), so the algorithms are tested in every build.
// Invariant: messages from one rank to another under one tag arrive in the order they were sent.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace softgfx::distribute {

using Bytes = std::vector<std::byte>;

struct Message {
  int from = 0;
  Bytes data;
};

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  virtual void send(int to, int tag, std::span<const std::byte> data) = 0;
  // Blocks until a message from `from` under `tag` arrives.
  virtual Bytes receive(int from, int tag) = 0;
  // Blocks until a message under `tag` arrives from any rank.
  virtual Message receive_any(int tag) = 0;
  // A message under `tag` from any rank if one has arrived, without waiting.
  virtual std::optional<Message> poll(int tag) = 0;
  // Ends the whole run: every rank's pending and later receives fail (MPI: the message on
  // stderr, then MPI_Abort with `exit_status`, which ends every process).  `why` is the failing
  // rank's message.
  virtual void abort(const std::string& why, int exit_status) = 0;

  // Bytes this rank has sent so far (the compositing's cost, for the statistics).
  std::uint64_t bytes_sent() const { return bytes_sent_; }

 protected:
  void count_sent(std::size_t bytes) { bytes_sent_ += bytes; }

 private:
  std::uint64_t bytes_sent_ = 0;
};

// ---- Buffers of plain values -----------------------------------------------------------------

// Appends values to a byte buffer and reads them back in the same order (the ranks are the same
// program on the same kind of machine: no byte-order conversion).
class BytesWriter {
 public:
  template <typename T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::size_t at = out_.size();
    out_.resize(at + sizeof(T));
    std::memcpy(out_.data() + at, &v, sizeof(T));
  }
  template <typename T>
  void put_span(std::span<const T> values) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::uint64_t>(values.size());
    const std::size_t at = out_.size();
    out_.resize(at + values.size_bytes());
    if (!values.empty()) std::memcpy(out_.data() + at, values.data(), values.size_bytes());
  }
  Bytes take() { return std::move(out_); }

 private:
  Bytes out_;
};

// Reading past the end is an Error ("a message from another rank is truncated").
class BytesReader {
 public:
  explicit BytesReader(std::span<const std::byte> in) : in_(in) {}
  template <typename T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    std::memcpy(&v, need(sizeof(T)), sizeof(T));
    return v;
  }
  template <typename T>
  std::vector<T> get_vector() {
    const auto n = get<std::uint64_t>();
    if (n > (in_.size() - at_) / sizeof(T)) truncated();
    std::vector<T> v(static_cast<std::size_t>(n));
    if (n > 0) std::memcpy(v.data(), need(v.size() * sizeof(T)), v.size() * sizeof(T));
    return v;
  }
  bool done() const { return at_ == in_.size(); }

 private:
  const std::byte* need(std::size_t n);
  [[noreturn]] static void truncated();
  std::span<const std::byte> in_;
  std::size_t at_ = 0;
};

}  // namespace softgfx::distribute
