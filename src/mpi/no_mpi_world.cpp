// The build without MPI: --distribute is bad input that says how to get it.
#include "mpi/process_world.h"

namespace softgfx::cli {

std::unique_ptr<distribute::Communicator> open_process_world() { fail_without_mpi(); }
bool built_with_mpi() { return false; }

}  // namespace softgfx::cli
