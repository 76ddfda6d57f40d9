// Ranks as threads of one process: a Communicator for each of K ranks over shared mailboxes, so
// that the distributed algorithms run and are tested without MPI.  run_ranks(K, body) runs body
// on K threads and, when one rank throws, aborts the others' waiting and rethrows the first
// rank's error (what mpirun's abort does for processes).
// Invariant: a message from rank a to rank b under one tag is received in the order sent.
#pragma once

#include <functional>
#include <memory>

#include <softgfx/distribute/communicator.h>

namespace softgfx::distribute {

// Runs body(communicator of rank r) for r = 0 … ranks − 1, each on its own thread; returns when
// every rank has returned.  The first exception a rank throws is rethrown here after the
// others, whose receives then fail, have stopped.
void run_ranks(int ranks, const std::function<void(Communicator&)>& body);

}  // namespace softgfx::distribute
