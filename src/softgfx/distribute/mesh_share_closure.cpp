// agree_closed: a gather of the shares' closure facts at rank 0, the verdict sent back.
#include <softgfx/distribute/mesh_share_closure.h>

#include <vector>

#include <softgfx/distribute/work_farm.h>

namespace softgfx::distribute {
namespace {

constexpr int kClosureTag = 601, kClosedTag = 602;

}  // namespace

bool agree_closed(Communicator& comm, const ShareClosure& mine) {
  const std::vector<ShareClosure> all = gather_plain(comm, mine, kClosureTag);
  if (comm.rank() != 0) {
    const Bytes b = comm.receive(0, kClosedTag);
    BytesReader r(b);
    return r.get<std::uint8_t>() != 0;
  }
  const bool closed = closed_from_shares(all);
  for (int r = 1; r < comm.size(); ++r) {
    BytesWriter w;
    w.put<std::uint8_t>(closed ? 1 : 0);
    comm.send(r, kClosedTag, w.take());
  }
  return closed;
}

}  // namespace softgfx::distribute
