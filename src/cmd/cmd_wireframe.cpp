// softgfx wireframe FILE.obj|FILE.ply|teapot -o OUT.png [--projection ...] [--width W --height H]
// [--control-polygon] [--vanishing-points]: draws every edge of a model, clipped to the view
// volume in 3D, with any of the projections; reports the principal vanishing points and the
// 1-/2-/3-point class of a perspective view.
#include <cctype>
#include <chrono>
#include <cmath>
#include <memory>
#include <ostream>
#include <string>

#include "cmd/cli.h"
#include "cmd/output_files.h"
#include "cmd/points_arg.h"

#include <softgfx/geometry/face_positions.h>
#include <softgfx/geometry/mesh_io.h>
#include <softgfx/image/image_io.h>
#include <softgfx/geometry/teapot.h>
#include <softgfx/render/wireframe.h>
#include <softgfx/render/wireframe_normals.h>
#include <softgfx/render/wireframe_topology.h>
#include <softgfx/util/error.h>
#include <softgfx/util/format.h>
#include <softgfx/util/parse.h>

namespace softgfx::cli {
namespace {

struct WireframeCliOptions {
  std::string model, output;
  std::string projection = "perspective";
  std::string width = "640", height = "480";
  std::string segments = "8";
  std::string view_from, up, twist, fov, angle;
  bool control_polygon = false, vanishing_points = false, json = false;
  bool topology = false;  // --topology
  std::string normals;    // --normals LENGTH
};

Vec3 parse_vec3(const std::string& text, const char* what) {
  const auto v = parse_number_tuple(text, 3, what);
  for (double c : v)
    if (std::fabs(c) > kMaxCoordinate) fail(std::string(what) + ": " + format_number(c) + " is beyond the limit of 10^6");
  return {v[0], v[1], v[2]};
}

nlohmann::json vanishing_json(const PrincipalVanishingPoints& vp) {
  nlohmann::json j = nlohmann::json::object();
  const char* names[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a)
    j[names[a]] = vp.axis[static_cast<std::size_t>(a)]
                      ? nlohmann::json::array({vp.axis[static_cast<std::size_t>(a)]->x, vp.axis[static_cast<std::size_t>(a)]->y})
                      : nlohmann::json(nullptr);
  return j;
}

void run_wireframe(Io& io, const WireframeCliOptions& o) {
  using clock = std::chrono::steady_clock;
  const auto t_start = clock::now();
  check_output_files({{"-o", o.output}});
  const ProjectionKind kind = parse_projection_kind(o.projection, "--projection");
  const long long w = parse_integer_or_fail(o.width, "--width"), h = parse_integer_or_fail(o.height, "--height");
  if (w < 1 || h < 1 || w > Image::kMaxSide || h > Image::kMaxSide)
    fail("--width/--height: " + std::to_string(w) + "x" + std::to_string(h) + " is outside 1..16384 on each side");
  const int width = static_cast<int>(w), height = static_cast<int>(h);
  const long long segments = parse_integer_or_fail(o.segments, "--segments");
  if (segments < 1 || segments > 256) fail("--segments: " + std::to_string(segments) + " is outside 1..256");

  FramingOptions framing;
  if (!o.view_from.empty()) framing.view_from = parse_vec3(o.view_from, "--view-from");
  if (!o.up.empty()) framing.up = parse_vec3(o.up, "--up");
  if (!o.twist.empty()) framing.twist_deg = parse_double_or_fail(o.twist, "--twist");
  if (!o.fov.empty()) {
    framing.fov_y_deg = parse_double_or_fail(o.fov, "--fov");
    if (!(framing.fov_y_deg > 0 && framing.fov_y_deg < 180)) fail("--fov: must lie strictly between 0 and 180 degrees");
  }
  if (!o.angle.empty()) framing.oblique_angle_deg = parse_double_or_fail(o.angle, "--angle");
  if (o.vanishing_points) {
    // A closer, higher eye brings the three vanishing points near enough to show on the picture.
    if (o.view_from.empty()) framing.view_from = {1, 1.1, 1.3};
    if (o.fov.empty()) framing.fov_y_deg = 70;
  }

  // The model: the built-in teapot (its patches kept for the control nets) or a mesh file.
  const bool teapot = o.model == "teapot";
  std::vector<BezierPatch> patches;
  Mesh mesh;
  if (teapot) {
    patches = teapot_patches();
    TessellationOptions t;
    t.segments_u = t.segments_v = static_cast<int>(segments);
    mesh = tessellate(patches, t);
  } else {
    std::vector<std::string> warnings;
    mesh = load_mesh(o.model, &warnings);
    for (const std::string& wmsg : warnings) io.err << "softgfx: warning: " << wmsg << "\n";
  }
  if (o.control_polygon && !teapot)
    io.err << "softgfx: warning: --control-polygon: " << o.model << " is a mesh and has no control points\n";
  // --normals LENGTH: each face's normal from its centroid, framed with the mesh.
  std::vector<NormalSegment> normal_segments;
  double normal_length = 0;
  if (!o.normals.empty()) {
    normal_length = parse_double_or_fail(o.normals, "--normals");
    if (!(normal_length > 0 && normal_length <= kMaxCoordinate)) fail("--normals: the length must lie in (0, 10^6]");
    normal_segments = face_normal_segments(mesh, normal_length);
  }
  const auto t_loaded = clock::now();

  // Frame what will be drawn: the positions the faces use (a vertex no face names is not drawn),
  // and the control nets when they are shown.  A mesh whose faces name no vertex frames them all.
  std::vector<Vec3> drawn = face_positions(mesh);
  if (drawn.empty()) drawn = mesh.positions;
  std::vector<Vec3> frame_pts = drawn;
  if (o.control_polygon)
    for (const BezierPatch& p : patches) frame_pts.insert(frame_pts.end(), p.control_points().begin(), p.control_points().end());
  for (const NormalSegment& n : normal_segments) frame_pts.push_back(n.to);
  MeshBounds b;  // the box of the drawn positions (the vanishing points' box)
  for (Vec3 p : drawn) b.add(p);
  if (o.vanishing_points && kind == ProjectionKind::Perspective && !b.empty()) {
    // The bounding box whose edges are extended to the vanishing points, and the points themselves.
    for (int k = 0; k < 8; ++k) frame_pts.push_back({(k & 1) ? b.hi.x : b.lo.x, (k & 2) ? b.hi.y : b.lo.y, (k & 4) ? b.hi.z : b.lo.z});
    framing.include_vanishing_points = true;
  }
  const Camera camera = wireframe_camera(kind, frame_pts, width, height, nullptr, framing);

  Image img(width, height, Rgba{1, 1, 1, 1});
  WireframeRenderer r(img, camera);
  const bool show_vp = o.vanishing_points && camera.kind() == CameraProjection::Perspective;
  if (o.vanishing_points && !show_vp)
    io.err << "softgfx: warning: --vanishing-points: a parallel projection has no vanishing points\n";
  if (show_vp) draw_vanishing_lines(r, camera, width, height, b.lo, b.hi);
  r.draw_mesh(mesh, Rgba{0.08f, 0.1f, 0.35f, 1});
  // --topology: the boundary edges orange, the non-manifold edges red, over the mesh.
  if (o.topology) draw_mesh_topology(r, mesh, Rgba{1, 0.55f, 0, 1}, Rgba{0.9f, 0, 0, 1});
  draw_normal_segments(r, normal_segments, Rgba{0, 0.6f, 0.2f, 1});
  if (o.control_polygon)
    for (const BezierPatch& p : patches) r.draw_control_net(p, Rgba{0.85f, 0.25f, 0.1f, 1});
  if (show_vp) draw_vanishing_markers(r, camera, width, height);
  const auto t_drawn = clock::now();
  write_image(img, o.output);  // PNG, PPM or PFM by extension, never a partial file

  const PrincipalVanishingPoints vp = camera.vanishing_points(width, height);
  const auto ms = [](auto a, auto z) { return std::chrono::duration<double, std::milli>(z - a).count(); };
  if (o.json) {
    nlohmann::ordered_json j;
    j["output"] = o.output;
    j["width"] = width;
    j["height"] = height;
    j["projection"] = to_string(kind);
    j["vertices"] = mesh.positions.size();
    j["faces"] = mesh.face_count();
    j["segments"] = r.stats().segments;
    j["segments_clipped"] = r.stats().clipped;
    j["segments_rejected"] = r.stats().rejected;
    if (!o.normals.empty()) {
      nlohmann::ordered_json list = nlohmann::ordered_json::array();
      for (const NormalSegment& n : normal_segments)
        list.push_back({{"face", n.face}, {"from", {n.from.x, n.from.y, n.from.z}}, {"to", {n.to.x, n.to.y, n.to.z}}});
      j["normals"] = list;
    }
    if (camera.kind() == CameraProjection::Perspective) {
      j["perspective_points"] = vp.count();
      j["vanishing_points"] = vanishing_json(vp);
    }
    j["time_ms"] = {{"load", ms(t_start, t_loaded)}, {"render", ms(t_loaded, t_drawn)}};
    io.out << j.dump() << "\n";
    return;
  }
  io.out << "wrote " << o.output << " (" << width << "x" << height << ", " << to_string(kind) << ", "
         << r.stats().segments << " edges, " << r.stats().clipped << " clipped, " << r.stats().rejected << " outside)\n";
  if (!o.normals.empty()) io.out << normal_segments.size() << " face normals drawn (green, length " << format_number(normal_length) << ")\n";
  if (camera.kind() == CameraProjection::Perspective) {
    io.out << vp.count() << "-point perspective; principal vanishing points (pixels, x right, y down):\n";
    const char* names[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
      io.out << "  " << names[a] << ": ";
      if (const auto& p = vp.axis[static_cast<std::size_t>(a)]) io.out << "(" << format_number(p->x) << ", " << format_number(p->y) << ")\n";
      else io.out << "none (parallel to the view plane)\n";
    }
  }
}

}  // namespace

Action register_wireframe(CLI::App& app) {
  auto o = std::make_shared<WireframeCliOptions>();
  CLI::App* sub = app.add_subcommand("wireframe", "Draw the edges of a mesh (OBJ/PLY) or the built-in teapot in any projection");
  sub->add_option("MODEL", o->model, "FILE.obj, FILE.ply or teapot")->required();
  sub->add_option("-o,--output", o->output, "Output PNG")->required();
  sub->add_option("--projection", o->projection,
                  enum_choices(kProjectionKindNames, "|", "|") + " [" +
                      std::string(enum_name(kProjectionKindNames, ProjectionKind::Perspective)) + "]");
  sub->add_option("--width", o->width, "Image width [640]");
  sub->add_option("--height", o->height, "Image height [480]");
  sub->add_flag("--topology", o->topology, "Also draw the boundary edges (orange) and non-manifold edges (red)");
  sub->add_option("--normals", o->normals, "Also draw each face's normal from its centroid, LENGTH long (green)");
  sub->add_flag("--control-polygon", o->control_polygon, "Also draw the control nets (teapot)");
  sub->add_flag("--vanishing-points", o->vanishing_points,
                "Perspective: frame and draw the principal vanishing points and the box edges meeting there\n"
                "(defaults then --view-from 1,1.1,1.3 --fov 70)");
  sub->add_option("--segments", o->segments, "Teapot: quads per patch side [8]");
  sub->add_option("--view-from", o->view_from, "Perspective/parallel: direction from the model toward the eye \"x,y,z\" [1.1,0.75,2]");
  sub->add_option("--up", o->up, "Perspective/parallel: up vector \"x,y,z\" [0,1,0]");
  sub->add_option("--twist", o->twist, "Perspective/parallel: twist about the view axis, degrees [0]");
  sub->add_option("--fov", o->fov, "Perspective: vertical angle the model fills, degrees [40]");
  sub->add_option("--angle", o->angle, "Cavalier/cabinet: angle of the receding axis, degrees [45]");
  add_json_flag(*sub, o->json);
  return [o](Io& io) { run_wireframe(io, *o); };
}

}  // namespace softgfx::cli
