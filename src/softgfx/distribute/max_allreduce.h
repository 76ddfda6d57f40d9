// The per-element maximum of an array over every rank, left on every rank (an allreduce with
// max): how sort-last rendering merges the shares' shadow maps, each a z-buffer from the light
// (depth keys, nearer = larger), into the whole scene's.  Reduce-scatter by recursive halving,
// then allgather by recursive doubling (Rabenseifner's allreduce: Thakur, Rabenseifner and Gropp,
// *Optimization of Collective Communication Operations in MPICH*, 2005): among p ranks (the
// largest power of two ≤ K) each round halves the block a rank is responsible for, swapping the
// other half with its partner r ⊕ 2^j, until each holds the maximum of 1/p of the array; the
// blocks are then gathered back in the reverse order.  A rank sends 2·M·(1 − 1/p) elements, not
// recursive doubling's M·log₂ p.  The K − p ranks above p first fold their array into rank r − p
// and get the result back last.  Every message carries only the runs of elements that are not −∞
// (the maximum's identity, an empty texel): a share's occluders cover part of the map.
// Invariant: the maximum is associative and commutative and exact in floating point, and skipping
// −∞ changes nothing, so every rank ends with the same bits, those of the maximum over the ranks
// in any order.
#pragma once

#include <span>

#include <softgfx/distribute/communicator.h>

namespace softgfx::distribute {

// Every rank calls it with an array of the same length (else an Error on some rank).
void max_allreduce(Communicator& comm, std::span<float> values);

}  // namespace softgfx::distribute
