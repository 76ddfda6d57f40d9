// run_render_job: open the world, prepare on every rank, agree, render through the library, and on
// rank 0 write the outputs and the summary (text or --json with "ranks" and per-rank figures).
#include "cmd/render_distribute.h"

#include <cmath>
#include <ostream>

#include "cmd/output_files.h"
#include "cmd/render_json.h"
#include "cmd/silent_exit.h"
#include "mpi/process_world.h"

#include <softgfx/distribute/frames.h>
#include <softgfx/distribute/scene_share.h>
#include <softgfx/distribute/thread_world.h>
#include <softgfx/distribute/work_farm.h>
#include <softgfx/util/error.h>
#include <softgfx/util/format.h>
#include <softgfx/util/parse.h>

namespace softgfx::cli {
namespace {

using distribute::DistributeMode;

std::string ms_text(double ms) { return format_number(std::round(ms * 100) / 100); }

nlohmann::json ranks_json(const std::vector<distribute::RankFigures>& ranks, DistributeMode mode) {
  nlohmann::json out = nlohmann::json::array();
  for (const distribute::RankFigures& f : ranks) {
    nlohmann::json j = {{"rank", f.rank}, {"items", f.items}, {"time_ms", {{"build", f.build_ms}, {"render", f.render_ms}}},
                        {"bytes_sent", f.bytes_sent}};
    if (mode == DistributeMode::Depth) {
      j["time_ms"]["composite"] = f.composite_ms;
      j["time_ms"]["composite_wait"] = f.composite_wait_ms;
      j["pixels_sent"] = f.pixels_sent;
      j["triangles"] = f.triangles;
      j["geometry_bytes"] = f.geometry_bytes;
      j["peak_rss_bytes"] = f.peak_rss_bytes;
      j["triangles_loaded"] = f.triangles_loaded;
    }
    out.push_back(j);
  }
  return out;
}

// One image by tiles or depth shares; rank 0 writes it.
void run_image(Io& io, distribute::Communicator& comm, RenderJob& job, DistributeMode mode) {
  // Sort-last: each rank reads its share of the mesh files the load only counted.
  if (mode == DistributeMode::Depth) distribute::read_scene_share(comm, job.scene, job.options);
  distribute::DistributedResult d = distribute::render_distributed(comm, job.scene, job.options, mode);
  if (comm.rank() != 0) return;
  RenderResult& r = d.result;
  std::vector<OutputWriter> writers;
  writers.push_back({job.output, [&] { write_image(r.color, job.output, job.write); }});
  if (!job.depth_out.empty())
    writers.push_back({job.depth_out, [&] { write_pfm_gray(r.depth, r.color.width(), r.color.height(), job.depth_out); }});
  write_output_files(writers);
  const std::string mode_name(enum_name<DistributeMode>(distribute::kDistributeModeNames, mode));
  if (job.json) {
    nlohmann::json j = {{"output", job.output},
                        {"width", r.image_width},
                        {"height", r.image_height},
                        {"triangles", r.triangles},
                        {"time_ms",
                         {{"load", job.load_ms}, {"build", r.build_ms}, {"render", r.median_render_ms}, {"composite", d.composite_ms}}},
                        {"scene", job.scene.name},
                        {"method", job.method_name},
                        {"repeat", 1},
                        {"distribute", mode_name},
                        {"ranks", comm.size()},
                        {"per_rank", ranks_json(d.ranks, mode)}};
    if (!job.depth_out.empty()) j["depth_output"] = job.depth_out;
    if (!job.warnings.empty()) j["warnings"] = job.warnings;
    j.update(render_stats_json(r, job.options.radiosity.display));
    print_json(io, j);
    return;
  }
  io.out << job.output << ": " << r.image_width << "x" << r.image_height << ", scene " << job.scene.name << ", "
         << job.method_name << ", " << r.triangles << " triangles\n";
  if (!job.depth_out.empty()) io.out << job.depth_out << ": view depths z_v\n";
  io.out << "time: load " << ms_text(job.load_ms) << " ms, build " << ms_text(r.build_ms) << " ms, render "
         << ms_text(r.median_render_ms) << " ms, composite " << ms_text(d.composite_ms) << " ms (" << comm.size()
         << (comm.size() == 1 ? " rank, " : " ranks, ") << mode_name << ")\n";
}

// An animation: frames dealt over the ranks (one rank: this process), each written by rank 0.
void run_frames(Io& io, distribute::Communicator& comm, RenderJob& job, const RenderJobPlan& plan) {
  const std::vector<std::string> outputs = frame_paths(job.output, plan.frames, "-o");
  const std::vector<std::string> depths =
      job.depth_out.empty() ? std::vector<std::string>() : frame_paths(job.depth_out, plan.frames, "--depth-out");
  int width = 0, height = 0;
  auto sink = [&](int frame, RenderResult& r) {
    const auto f = static_cast<std::size_t>(frame);
    std::vector<OutputWriter> writers;
    writers.push_back({outputs[f], [&] { write_image(r.color, outputs[f], job.write); }});
    if (!depths.empty())
      writers.push_back({depths[f], [&] { write_pfm_gray(r.depth, r.color.width(), r.color.height(), depths[f]); }});
    write_output_files(writers);
    width = r.color.width();
    height = r.color.height();
  };
  const distribute::FramesResult fr = distribute::render_frames(comm, job.scene, job.options, plan.frames, plan.orbit_deg, sink);
  if (comm.rank() != 0) return;
  if (job.json) {
    nlohmann::json j = {{"output", job.output},
                        {"outputs", outputs},
                        {"frames", plan.frames},
                        {"orbit", plan.orbit_deg},
                        {"width", width},
                        {"height", height},
                        {"triangles", fr.triangles},
                        {"time_ms", {{"load", job.load_ms}, {"build", fr.build_ms}, {"render", fr.render_ms}}},
                        {"scene", job.scene.name},
                        {"method", job.method_name},
                        {"ranks", comm.size()},
                        {"per_rank", ranks_json(fr.ranks, DistributeMode::Frames)}};
    if (plan.mode) j["distribute"] = "frames";
    if (!depths.empty()) j["depth_outputs"] = depths;
    if (!job.warnings.empty()) j["warnings"] = job.warnings;
    print_json(io, j);
    return;
  }
  io.out << job.output << ": " << plan.frames << (plan.frames == 1 ? " frame (" : " frames (") << outputs.front()
         << (plan.frames > 1 ? " … " + outputs.back() : std::string()) << "), " << width << "x" << height << ", scene "
         << job.scene.name << ", " << job.method_name << ", " << fr.triangles << " triangles, orbit "
         << format_number(plan.orbit_deg) << "°\n";
  if (!depths.empty()) io.out << job.depth_out << ": view depths z_v\n";
  io.out << "time: load " << ms_text(job.load_ms) << " ms, build " << ms_text(fr.build_ms) << " ms, render "
         << ms_text(fr.render_ms) << " ms (" << comm.size() << (comm.size() == 1 ? " rank" : " ranks")
         << (plan.mode ? ", frames" : "") << ")\n";
}

// One rank's whole run: prepare, agree, render.
void run_rank(Io& io, distribute::Communicator& comm, const RenderJobPlan& plan,
              const std::function<RenderJob(Io&, bool)>& prepare) {
  std::ostream silent(nullptr);
  Io quiet{silent, silent};
  Io& rank_io = comm.rank() == 0 ? io : quiet;
  std::optional<RenderJob> job;
  std::optional<distribute::RankFailure> mine;
  try {
    job.emplace(prepare(rank_io, comm.rank() == 0));
    if (job->has_depth_in) job->options.raster.depth_in = &job->depth_in;
    if (job->has_color_in) job->options.raster.color_in = &job->color_in;
    if (plan.mode && *plan.mode != DistributeMode::Frames) distribute::check_distribute_options(*plan.mode, job->options);
    if (plan.frames > 0) {
      frame_paths(job->output, plan.frames, "-o");
      if (!job->depth_out.empty()) frame_paths(job->depth_out, plan.frames, "--depth-out");
    }
  } catch (const Error& e) {
    if (comm.size() == 1) throw;
    mine = distribute::RankFailure{comm.rank(), e.what(), e.exit_status()};
  }
  if (comm.size() > 1) {
    if (const std::optional<distribute::RankFailure> f = distribute::agree_ready(comm, mine, plan.fingerprint)) {
      // Rank 0 reports the failure and exits with its status; the others leave quietly with 0, for
      // a rank that exits non-zero first makes mpirun kill rank 0 before its message is written.
      if (comm.rank() != 0) throw SilentExit{0};
      const std::string where = f->rank == 0 ? std::string() : "rank " + std::to_string(f->rank) + ": ";
      throw Error(where + f->message, f->exit_status == 1 ? ErrorKind::Io : ErrorKind::BadInput);
    }
  }
  try {
    if (plan.frames > 0)
      run_frames(io, comm, *job, plan);
    else
      run_image(io, comm, *job, *plan.mode);
  } catch (const std::exception& e) {
    const int status = dynamic_cast<const Error*>(&e) ? dynamic_cast<const Error&>(e).exit_status() : 2;
    // (MPI: the message and MPI_Abort end every process here; in one process the error goes on.)
    comm.abort(comm.size() > 1 ? "rank " + std::to_string(comm.rank()) + ": " + e.what() : std::string(e.what()), status);
    throw;
  }
}

}  // namespace

RenderJobPlan parse_render_job_plan(const std::string& distribute, const std::string& frames, const std::string& orbit) {
  RenderJobPlan plan;
  if (!distribute.empty()) plan.mode = parse_enum<DistributeMode>(distribute::kDistributeModeNames, distribute, "--distribute");
  if (!frames.empty()) {
    const std::optional<long long> n = parse_integer(frames);
    if (!n || *n < 1 || *n > 1000000) fail("--frames: '" + frames + "' is not a whole number from 1 to 1000000");
    plan.frames = static_cast<int>(*n);
  }
  if (!orbit.empty()) {
    const std::optional<double> deg = parse_double(orbit);
    if (!deg) fail("--orbit: '" + orbit + "' is not a number of degrees");
    if (plan.frames == 0) fail("--orbit: needs --frames N (the frames of the turn)");
    plan.orbit_deg = *deg;
  }
  if (plan.mode == DistributeMode::Frames && plan.frames == 0) fail("--distribute frames: needs --frames N");
  if (plan.mode && plan.mode != DistributeMode::Frames && plan.frames > 0)
    fail("--frames: deals whole frames (--distribute frames), not with --distribute " + distribute);
  return plan;
}

std::vector<std::string> frame_paths(const std::string& pattern, int frames, const std::string& option) {
  std::vector<std::string> out;
  out.reserve(static_cast<std::size_t>(frames));
  try {
    for (int i = 0; i < frames; ++i) out.push_back(distribute::frame_path(pattern, i));
  } catch (const Error& e) {
    throw e.renamed(option);
  }
  return out;
}

void run_render_job(Io& io, const RenderJobPlan& plan, const std::function<RenderJob(Io&, bool)>& prepare) {
  if (!plan.mode) {
    // An animation in this process: the frame farm with one rank.
    distribute::run_ranks(1, [&](distribute::Communicator& comm) { run_rank(io, comm, plan, prepare); });
    return;
  }
  const std::unique_ptr<distribute::Communicator> world = open_process_world();
  run_rank(io, *world, plan, prepare);
}

}  // namespace softgfx::cli
