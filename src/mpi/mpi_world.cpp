// MPI_COMM_WORLD as a distribute::Communicator: blocking MPI_Send / MPI_Recv of bytes (a probe
// first, for the size), MPI_Iprobe for the farm's poll, MPI_Abort for a failing rank.  Only the
// main thread calls MPI (the renderers' thread pools do not), so MPI_Init suffices.
#include "mpi/process_world.h"

#include <mpi.h>

#include <climits>
#include <iostream>

#include <softgfx/util/error.h>

namespace softgfx::cli {
namespace {

class MpiWorld final : public distribute::Communicator {
 public:
  MpiWorld() {
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (!initialized) MPI_Init(nullptr, nullptr);
    // Errors come back as codes (turned into Errors) instead of ending the process unexplained.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiWorld() override { MPI_Finalize(); }
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }

  void send(int to, int tag, std::span<const std::byte> data) override {
    if (data.size() > static_cast<std::size_t>(INT_MAX)) fail("a message of " + std::to_string(data.size()) + " bytes is too large for MPI_Send");
    check(MPI_Send(data.data(), static_cast<int>(data.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD), "MPI_Send");
    count_sent(data.size());
  }
  distribute::Bytes receive(int from, int tag) override { return take(from, tag).data; }
  distribute::Message receive_any(int tag) override { return take(MPI_ANY_SOURCE, tag); }
  std::optional<distribute::Message> poll(int tag) override {
    int flag = 0;
    MPI_Status st;
    check(MPI_Iprobe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &flag, &st), "MPI_Iprobe");
    if (!flag) return std::nullopt;
    return take(st.MPI_SOURCE, tag);
  }
  void abort(const std::string& why, int exit_status) override {
    std::cerr << "softgfx: error: " << why << "\n" << std::flush;
    MPI_Abort(MPI_COMM_WORLD, exit_status);
  }

 private:
  static void check(int code, const char* what) {
    if (code == MPI_SUCCESS) return;
    char text[MPI_MAX_ERROR_STRING];
    int len = 0;
    MPI_Error_string(code, text, &len);
    fail_io(std::string(what) + " failed: " + std::string(text, static_cast<std::size_t>(len)));
  }
  distribute::Message take(int from, int tag) {
    MPI_Status st;
    check(MPI_Probe(from, tag, MPI_COMM_WORLD, &st), "MPI_Probe");
    int count = 0;
    check(MPI_Get_count(&st, MPI_BYTE, &count), "MPI_Get_count");
    distribute::Message m{st.MPI_SOURCE, distribute::Bytes(static_cast<std::size_t>(count))};
    check(MPI_Recv(m.data.data(), count, MPI_BYTE, st.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
    return m;
  }
  int rank_ = 0, size_ = 1;
};

}  // namespace

std::unique_ptr<distribute::Communicator> open_process_world() { return std::make_unique<MpiWorld>(); }
bool built_with_mpi() { return true; }

}  // namespace softgfx::cli
