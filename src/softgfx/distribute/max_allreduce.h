// The per-element maximum of an array over every rank, left on every rank (an allreduce with
// max): how sort-last rendering merges the shares' shadow maps, each a z-buffer from the light
// (depth keys, nearer = larger), into the whole scene's.  Recursive doubling (Thakur, Rabenseifner
// and Gropp, *Optimization of Collective Communication Operations in MPICH*, 2005): in round j
// partners r and r ⊕ 2^(j−1) swap their arrays and keep the maximum, log₂ p rounds for the
// largest power of two p ≤ K; the K − p ranks above it first fold their array into rank r − p and
// get the result back last.
// Invariant: the maximum is associative and commutative and exact in floating point, so every
// rank ends with the same bits, those of the maximum over the ranks in any order.
#pragma once

#include <span>

#include <softgfx/distribute/communicator.h>

namespace softgfx::distribute {

// Every rank calls it with an array of the same length (else an Error on some rank).
void max_allreduce(Communicator& comm, std::span<float> values);

}  // namespace softgfx::distribute
