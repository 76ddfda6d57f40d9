// softgfx mesh info FILE [--json]: loads an OBJ or PLY mesh and reports its size and topology
// (Euler characteristic, components, boundary, manifoldness, orientation, genus); --elements also
// lists the edges of each boundary loop and the non-manifold edges (as vertex index pairs).
// softgfx mesh share FILE --rank R --ranks K [--whole] [--json]: reads rank R's share of the
// file's triangles (mesh_share.h) and reports what it kept and the process's peak memory.
#include "cmd/cli.h"

#include <ostream>

#include <softgfx/geometry/boundary_loops.h>
#include <softgfx/geometry/half_edge.h>
#include <softgfx/geometry/mesh_io.h>
#include <softgfx/geometry/mesh_share.h>
#include <softgfx/util/error.h>
#include <softgfx/util/peak_memory.h>

namespace softgfx::cli {
namespace {

struct MeshInfoOptions {
  std::string file;
  bool json = false;
  bool elements = false;  // --elements
};

// An edge as its two vertex indices (0-based positions of the file), smaller first.
nlohmann::ordered_json mesh_edge_json(const HalfEdgeMesh& he, std::uint32_t e) {
  return {he.edge_vertices(e)[0], he.edge_vertices(e)[1]};
}

std::string mesh_edge_text(const HalfEdgeMesh& he, std::uint32_t e) {
  return std::to_string(he.edge_vertices(e)[0]) + "-" + std::to_string(he.edge_vertices(e)[1]);
}

void run_mesh_info(Io& io, const MeshInfoOptions& o) {
  std::vector<std::string> warnings;
  const Mesh mesh = load_mesh(o.file, &warnings);
  for (const std::string& w : warnings) io.err << "softgfx: warning: " << w << "\n";
  const HalfEdgeMesh he(mesh);
  const TopologyReport r = analyse_topology(he);
  const std::vector<std::vector<std::uint32_t>> loops =
      o.elements ? boundary_loop_edges(he, r) : std::vector<std::vector<std::uint32_t>>{};

  if (o.json) {
    // The contract's fields in its order, then extensions.
    nlohmann::ordered_json j;
    j["vertices"] = r.vertices;
    j["edges"] = r.edges;
    j["faces"] = r.faces;
    j["euler"] = r.euler;
    j["components"] = r.components;
    j["boundary_edges"] = r.boundary_edges;
    j["boundary_loops"] = r.boundary_loops;
    j["non_manifold_edges"] = r.non_manifold_edges;
    j["unreferenced_vertices"] = r.unreferenced_vertices;
    j["degenerate_faces"] = r.degenerate_faces;
    j["oriented"] = r.oriented;
    j["closed"] = r.closed;
    j["genus"] = r.genus ? nlohmann::ordered_json(*r.genus) : nlohmann::ordered_json(nullptr);
    j["non_manifold_vertices"] = r.non_manifold_vertices;
    j["manifold"] = r.manifold;
    j["positions"] = mesh.positions.size();
    j["triangles"] = triangle_count(mesh);
    j["texcoords"] = mesh.texcoords.size();
    j["normals"] = mesh.normals.size();
    j["materials"] = mesh.materials.size();
    const MeshBounds b = bounds(mesh);
    if (!b.empty()) j["bounds"] = {{b.lo.x, b.lo.y, b.lo.z}, {b.hi.x, b.hi.y, b.hi.z}};
    if (o.elements) {
      nlohmann::ordered_json ls = nlohmann::ordered_json::array(), nm = nlohmann::ordered_json::array();
      for (const auto& loop : loops) {
        nlohmann::ordered_json l = nlohmann::ordered_json::array();
        for (std::uint32_t e : loop) l.push_back(mesh_edge_json(he, e));
        ls.push_back(l);
      }
      for (std::uint32_t e : r.non_manifold_edge_ids) nm.push_back(mesh_edge_json(he, e));
      j["boundary_loop_edges"] = ls;
      j["non_manifold_edge_list"] = nm;
    }
    io.out << j.dump() << "\n";
    return;
  }
  auto yes = [](bool b) { return b ? "yes" : "no"; };
  io.out << o.file << "\n"
         << "  vertices               " << r.vertices << "  (of " << mesh.positions.size() << " positions)\n"
         << "  edges                  " << r.edges << "\n"
         << "  faces                  " << r.faces << "  (" << triangle_count(mesh) << " triangles)\n"
         << "  euler (V - E + F)      " << r.euler << "\n"
         << "  components             " << r.components << "\n"
         << "  boundary edges         " << r.boundary_edges << "\n"
         << "  boundary loops         " << r.boundary_loops << "\n"
         << "  non-manifold edges     " << r.non_manifold_edges << "\n"
         << "  non-manifold vertices  " << r.non_manifold_vertices << "\n"
         << "  unreferenced vertices  " << r.unreferenced_vertices << "\n"
         << "  degenerate faces       " << r.degenerate_faces << "\n"
         << "  oriented               " << yes(r.oriented) << "\n"
         << "  closed                 " << yes(r.closed) << "\n"
         << "  genus                  "
         << (r.genus ? std::to_string(*r.genus) : std::string("undefined (not an oriented manifold)")) << "\n";
  if (!mesh.texcoords.empty() || !mesh.normals.empty() || !mesh.materials.empty())
    io.out << "  attributes             " << mesh.texcoords.size() << " texcoords, " << mesh.normals.size()
           << " normals, " << mesh.materials.size() << " materials\n";
  if (!o.elements) return;
  for (std::size_t k = 0; k < loops.size(); ++k) {
    io.out << "  boundary loop " << k + 1 << " (" << loops[k].size() << " edges):";
    for (std::uint32_t e : loops[k]) io.out << " " << mesh_edge_text(he, e);
    io.out << "\n";
  }
  if (!r.non_manifold_edge_ids.empty()) {
    io.out << "  non-manifold edges:";
    for (std::uint32_t e : r.non_manifold_edge_ids) io.out << " " << mesh_edge_text(he, e);
    io.out << "\n";
  }
}

struct MeshShareOptions {
  std::string file;
  long long rank = 0, ranks = 1;
  bool whole = false;  // --whole: read the file whole and cut the share from it (the comparison)
  bool json = false;
};

void run_mesh_share(Io& io, const MeshShareOptions& o) {
  if (o.ranks < 1 || o.ranks > 1000000) fail("--ranks: must be a whole number from 1 to 1000000");
  if (o.rank < 0 || o.rank >= o.ranks) fail("--rank: must be from 0 to --ranks - 1");
  const auto r = static_cast<std::size_t>(o.rank), k = static_cast<std::size_t>(o.ranks);
  MeshShare s;
  if (o.whole) {
    const Mesh whole = load_mesh(o.file);
    const std::size_t t = triangle_count(whole);
    s = mesh_share_of(whole, t * r / k, t * (r + 1) / k, {NormalWeighting::Area, 180.0});
  } else {
    const std::size_t t = summarize_mesh_file(o.file).triangles;
    s = read_mesh_share(o.file, t * r / k, t * (r + 1) / k);
  }
  const std::size_t t = s.whole.triangles, first = t * r / k, end = t * (r + 1) / k;
  const std::uint64_t peak = peak_resident_bytes();
  if (o.json) {
    nlohmann::ordered_json j;
    j["rank"] = o.rank;
    j["ranks"] = o.ranks;
    j["triangles"] = {first, end};
    j["faces"] = {s.first_face, s.end_face};
    j["positions"] = s.mesh.positions.size();
    j["normals"] = s.mesh.normals.size();
    j["file_triangles"] = t;
    j["file_faces"] = s.whole.faces;
    j["file_positions"] = s.whole.positions;
    j["streamed"] = s.whole.streamed;
    j["peak_rss_bytes"] = peak;
    io.out << j.dump() << "\n";
    return;
  }
  io.out << o.file << ": rank " << o.rank << " of " << o.ranks << ": triangles " << first << " .. " << end << " of " << t
         << ", faces " << s.first_face << " .. " << s.end_face << " of " << s.whole.faces << ", " << s.mesh.positions.size()
         << " of " << s.whole.positions << " positions (" << (s.whole.streamed ? "streamed" : "read whole") << ")\n";
}

}  // namespace

Action register_mesh(CLI::App& app) {
  auto* mesh = app.add_subcommand("mesh", "Polygon meshes (OBJ, PLY)");
  mesh->require_subcommand(1);
  auto* info = mesh->add_subcommand("info", "Counts and topology of a mesh file");
  auto o = std::make_shared<MeshInfoOptions>();
  info->add_option("FILE", o->file, "OBJ or PLY file")->required();
  info->add_flag("--elements", o->elements, "Also list each boundary loop's edges and the non-manifold edges (vertex pairs)");
  add_json_flag(*info, o->json);
  auto* share = mesh->add_subcommand("share", "Read one rank's share of a mesh file's triangles (sort-last rendering)");
  auto so = std::make_shared<MeshShareOptions>();
  share->add_option("FILE", so->file, "OBJ (streamed) or PLY file")->required();
  share->add_option("--rank", so->rank, "The share's rank R: triangles [R·T/K, (R+1)·T/K) [0]");
  share->add_option("--ranks", so->ranks, "The number of shares K [1]");
  share->add_flag("--whole", so->whole, "Read the file whole and cut the share from it (for comparison)");
  add_json_flag(*share, so->json);
  return [o, info, so, share](Io& io) {
    if (info->parsed()) run_mesh_info(io, *o);
    if (share->parsed()) run_mesh_share(io, *so);
  };
}

}  // namespace softgfx::cli
