// softgfx mesh info FILE [--json]: loads an OBJ or PLY mesh and reports its size and topology
// (Euler characteristic, components, boundary, manifoldness, orientation, genus); --elements also
// lists the edges of each boundary loop and the non-manifold edges (as vertex index pairs).
#include "cmd/cli.h"

#include <ostream>

#include <softgfx/geometry/boundary_loops.h>
#include <softgfx/geometry/half_edge.h>
#include <softgfx/geometry/mesh_io.h>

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

}  // namespace

Action register_mesh(CLI::App& app) {
  auto* mesh = app.add_subcommand("mesh", "Polygon meshes (OBJ, PLY)");
  mesh->require_subcommand(1);
  auto* info = mesh->add_subcommand("info", "Counts and topology of a mesh file");
  auto o = std::make_shared<MeshInfoOptions>();
  info->add_option("FILE", o->file, "OBJ or PLY file")->required();
  info->add_flag("--elements", o->elements, "Also list each boundary loop's edges and the non-manifold edges (vertex pairs)");
  add_json_flag(*info, o->json);
  return [o, info](Io& io) {
    if (info->parsed()) run_mesh_info(io, *o);
  };
}

}  // namespace softgfx::cli
