// `softgfx render --distribute tiles|depth|frames` and `--frames N --orbit DEGREES`: the render
// command's runs on several processes (MPI, src/mpi/) or, for an animation without
// --distribute, several frames in this one.  The command prepares a job on every rank (options,
// scene, checked outputs); the ranks agree that all are ready (a failure anywhere stops every rank
// cleanly, rank 0 printing it), render through the library (softgfx/distribute/) and rank 0
// writes the files and the summary.  A rank that fails while rendering ends the whole run with its
// message (MPI_Abort), so no rank waits forever.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cmd/cli.h"

#include <softgfx/distribute/distributed_render.h>
#include <softgfx/image/image_io.h>
#include <softgfx/pipeline/render_scene.h>
#include <softgfx/scene/scene.h>

namespace softgfx::cli {

// What --distribute, --frames and --orbit asked for.
struct RenderJobPlan {
  std::optional<distribute::DistributeMode> mode;  // none: this process only (an animation)
  int frames = 0;                                  // 0: one image
  double orbit_deg = 360;
  std::uint64_t fingerprint = 0;                   // of the arguments, the same on every rank
};
// Parses and checks the three options as typed ("" where not given).
RenderJobPlan parse_render_job_plan(const std::string& distribute, const std::string& frames, const std::string& orbit);

// A rank's prepared job.
struct RenderJob {
  Scene scene;
  RenderOptions options;
  std::string method_name;
  std::string output, depth_out;
  WriteOptions write;
  bool json = false;
  double load_ms = 0;
  std::vector<std::string> warnings;
  std::vector<float> depth_in;  // --depth-in / --color-in, held here (options point into them)
  Image color_in;
  bool has_depth_in = false, has_color_in = false;
};

// The frame files of an animation: `pattern` for frames 0 … frames − 1 (errors name `option`).
std::vector<std::string> frame_paths(const std::string& pattern, int frames, const std::string& option);

// Runs the plan.  prepare(rank_io, writes) builds the job on each rank (rank 0: writes = true and
// its Io; the others a silent one); it checks the outputs where writes is true.
void run_render_job(Io& io, const RenderJobPlan& plan, const std::function<RenderJob(Io& rank_io, bool writes)>& prepare);

}  // namespace softgfx::cli
