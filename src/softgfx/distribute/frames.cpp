// The turntable's cameras and the frame farm: each frame rendered whole by one rank and sent to
// rank 0 as its linear RGBA pixels and view depths.
#include <softgfx/distribute/frames.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include <softgfx/distribute/work_farm.h>
#include <softgfx/math/portable_trig.h>
#include <softgfx/util/error.h>
#include <softgfx/util/stopwatch.h>

namespace softgfx::distribute {
namespace {

constexpr int kFrameFiguresTag = 401;

Vec3 rotate_y(const Vec3& v, double c, double s) { return {c * v.x + s * v.z, v.y, -s * v.x + c * v.z}; }

}  // namespace

Scene orbit_scene(const Scene& scene, double degrees) {
  Scene out = scene;
  const double t = degrees * std::numbers::pi / 180.0, c = portable_cos(t), s = portable_sin(t);
  SceneCamera& cam = out.camera;
  cam.eye = cam.target + rotate_y(cam.eye - cam.target, c, s);
  cam.up = rotate_y(cam.up, c, s);
  return out;
}

double orbit_angle(int frame, int frames, double orbit_deg) { return orbit_deg * frame / frames; }

std::string frame_path(const std::string& pattern, int frame, const std::string& field) {
  std::string out;
  int conversions = 0;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') {
      out += pattern[i];
      continue;
    }
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      out += '%';
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    const bool zero = j < pattern.size() && pattern[j] == '0';
    int width = 0;
    while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9' && width < 100) width = width * 10 + (pattern[j++] - '0');
    if (j >= pattern.size() || pattern[j] != 'd' || width > 32)
      fail_field(field, "'" + pattern + "' must hold one frame number as %d or %04d (and %% for a percent sign)");
    std::string number = std::to_string(frame);
    if (static_cast<int>(number.size()) < width) number.insert(0, static_cast<std::size_t>(width) - number.size(), zero ? '0' : ' ');
    out += number;
    ++conversions;
    i = j;
  }
  if (conversions != 1) fail_field(field, "'" + pattern + "' must hold one frame number as %d or %04d (and %% for a percent sign)");
  return out;
}

FramesResult render_frames(Communicator& comm, const Scene& scene, const RenderOptions& options, int frames,
                           double orbit_deg, const std::function<void(int, RenderResult&)>& sink) {
  if (frames < 1) fail_field("frames", std::to_string(frames) + " is not a whole number from 1");
  const std::uint64_t sent0 = comm.bytes_sent();
  FramesResult out;
  RankFigures me;
  me.rank = comm.rank();
  double build_ms = 0;
  // Rank 0 keeps its own frames' results as they are (no copy through bytes).
  std::vector<RenderResult> own(static_cast<std::size_t>(frames));
  auto render_one = [&](int frame) {
    RenderResult r = render_scene(orbit_scene(scene, orbit_angle(frame, frames, orbit_deg)), options);
    build_ms += r.build_ms;
    return r;
  };
  auto work = [&](int frame) {
    RenderResult r = render_one(frame);
    if (comm.rank() == 0) {
      own[static_cast<std::size_t>(frame)] = std::move(r);
      return Bytes();
    }
    BytesWriter w;
    w.put<std::int32_t>(r.color.width());
    w.put<std::int32_t>(r.color.height());
    w.put<std::uint64_t>(r.triangles);
    w.put_span(std::span<const Rgba>(r.color.row(0), static_cast<std::size_t>(r.color.width()) * static_cast<std::size_t>(r.color.height())));
    w.put_span(std::span<const float>(r.depth));
    return w.take();
  };
  auto receive = [&](int frame, Bytes data) {
    RenderResult& mine = own[static_cast<std::size_t>(frame)];
    if (mine.color.width() > 0) {
      out.triangles = mine.triangles;
      sink(frame, mine);
      mine = RenderResult{};
      return;
    }
    BytesReader r(data);
    RenderResult res;
    const auto w = r.get<std::int32_t>(), h = r.get<std::int32_t>();
    res.triangles = static_cast<std::size_t>(r.get<std::uint64_t>());
    const std::vector<Rgba> px = r.get_vector<Rgba>();
    res.depth = r.get_vector<float>();
    if (w < 1 || h < 1 || px.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h))
      fail("a frame from another rank is malformed");
    res.color = Image(w, h);
    std::copy(px.begin(), px.end(), res.color.row(0));
    res.image_width = w;
    res.image_height = h;
    res.method = options.method;
    out.triangles = res.triangles;
    sink(frame, res);
  };
  const SteadyClock::time_point t0 = SteadyClock::now();
  FarmStats fs;
  run_farm(comm, frames, work, receive, &fs);
  me.items = fs.items;
  me.build_ms = build_ms;
  me.render_ms = fs.work_ms - build_ms;
  me.bytes_sent = comm.bytes_sent() - sent0;
  out.ranks = gather_plain(comm, me, kFrameFiguresTag);
  if (comm.rank() == 0) {
    out.render_ms = std::chrono::duration<double, std::milli>(SteadyClock::now() - t0).count();
    out.build_ms = build_ms;
  }
  return out;
}

}  // namespace softgfx::distribute
