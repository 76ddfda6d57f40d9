// The command-line tool's world of processes for `render --distribute`: MPI_COMM_WORLD as a
// distribute::Communicator when the tool is built with MPI (mpi_world.cpp, its own library so that
// MPI's compile flags stay out of the other files), else an Error that says so (no_mpi_world.cpp).  A front end: no algorithm lives here.
#pragma once

#include <memory>

#include <softgfx/distribute/communicator.h>

namespace softgfx::cli {

// Initialises MPI (once per process) and returns the world; MPI is finalised when it is
// destroyed.  Without MPI: Error "--distribute: ... built without MPI ..." (exit status 2).
std::unique_ptr<distribute::Communicator> open_process_world();

// What open_process_world throws in a build without MPI (every build has it, for its test).
[[noreturn]] void fail_without_mpi();
// Whether this build has MPI (mpi_world.cpp) or not (no_mpi_world.cpp).
bool built_with_mpi();

}  // namespace softgfx::cli
