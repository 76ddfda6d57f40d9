// What --distribute says in a build without MPI (every build has it, for its test).
#include "mpi/process_world.h"

#include <softgfx/util/error.h>

namespace softgfx::cli {

void fail_without_mpi() {
  fail("--distribute: this softgfx was built without MPI (install libopenmpi-dev and openmpi-bin, "
       "rebuild, and start it with mpirun; docs/distributed.md)");
}

}  // namespace softgfx::cli
