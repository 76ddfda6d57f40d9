// The process's peak resident memory (its high-water mark), for the figures distributed
// rendering reports per rank: one process per rank under MPI, so it is that rank's.
#pragma once

#include <cstdint>

namespace softgfx {

// Bytes, from getrusage's ru_maxrss (kilobytes on Linux); 0 where the platform has none.
std::uint64_t peak_resident_bytes();

}  // namespace softgfx
