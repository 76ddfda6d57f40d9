// Ends a command with an exit status and no message of its own: a distributed render's ranks
// other than 0, whose failure rank 0 reports (render_distribute.h).  cli::run returns the status.
#pragma once

namespace softgfx::cli {

struct SilentExit {
  int status = 2;
};

}  // namespace softgfx::cli
