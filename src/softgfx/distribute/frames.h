// Animation: a turntable (the camera's eye and up turned about the vertical axis through the
// target, the y axis of the world, by the rotation R_y(θ) of the notes) rendered as N frames,
// frame i at θ_i = i · DEGREES / N (so that 360° loops without a repeated frame), the frames dealt
// over the ranks by the work farm (work_farm.h): a render farm.
// Invariant: frame i is render_scene(orbit_scene(scene, θ_i), options) whichever rank renders it.
#pragma once

#include <functional>
#include <vector>

#include <softgfx/distribute/communicator.h>
#include <softgfx/distribute/distributed_render.h>
#include <softgfx/pipeline/render_scene.h>

namespace softgfx::distribute {

// The scene with its camera turned by `degrees` about the vertical line through the target
// (counterclockwise seen from above: eye − target ↦ R_y(θ)(eye − target), up ↦ R_y(θ) up).
Scene orbit_scene(const Scene& scene, double degrees);
double orbit_angle(int frame, int frames, double orbit_deg);

// A frame's output file: `pattern` with its printf-style %d conversion (%d, %04d, …) replaced
// by the frame number; an Error about the field `field` unless the pattern has exactly one such
// conversion (and %% for a percent sign).
std::string frame_path(const std::string& pattern, int frame, const std::string& field = "output");

struct FramesResult {
  double build_ms = 0, render_ms = 0;  // rank 0: the first frame's preparation; the whole farm's wall time
  std::size_t triangles = 0;
  std::vector<RankFigures> ranks;      // rank 0: every rank's
};

// Every rank calls it; on rank 0 sink(i, result of frame i) is called once per frame, in the order
// the frames are finished.
FramesResult render_frames(Communicator& comm, const Scene& scene, const RenderOptions& options, int frames,
                           double orbit_deg, const std::function<void(int frame, RenderResult& result)>& sink);

}  // namespace softgfx::distribute
