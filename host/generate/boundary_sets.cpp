// Exodus sets of a generated mesh (docs/mesh-generation.md, step 10): per surface a side set and
// a node set, per curve a node set.
#include <algorithm>

#include "generate/stages.hpp"

namespace hexsmooth {
namespace {

constexpr uint8_t kPillowOuterSide = 6;  // the outer face of a pillow hex: VTK's top = Exodus 6

// The surfaces that a face of the whole boundary has (this rank's owned faces, then the maximum
// over the ranks).
std::vector<uint8_t> surfaces_used(const Geometry& g, Communicator& comm,
                                   const BoundaryFaces& faces, const GeneratedMesh& gen) {
  std::vector<uint8_t> used(g.surfaces(), 0);
  for (size_t b = 0; b < faces.size(); ++b)
    if (faces.owned[b]) used[gen.boundary_surface[b]] = 1;
  comm.max_bytes(used);
  return used;
}

// The curve's nodes: those on it and the vertices at its ends, in node order.
NodeSet curve_set(const Geometry& g, const PillowLayer& pillow, const GeneratedMesh& gen,
                  size_t c) {
  const std::array<int, 2>& curve = gen.curves[c];
  NodeSet nodes{"curve:" + g.surface_names[curve[0]] + "/" + g.surface_names[curve[1]], {}};
  for (int32_t n = pillow.grid_nodes; n < gen.mesh.num_nodes(); ++n) {
    const bool on = gen.kind[n] == NodeKind::kCurve && gen.entity[n] == int(c);
    bool at_vertex = false;
    if (gen.kind[n] == NodeKind::kVertex) {
      const auto& v = gen.vertices[gen.entity[n]];
      at_vertex =
          std::count(v.begin(), v.end(), curve[0]) && std::count(v.begin(), v.end(), curve[1]);
    }
    if (on || at_vertex) nodes.nodes.push_back(n);
  }
  return nodes;
}

}  // namespace

MeshSets boundary_sets(const Geometry& g, Communicator& comm, const BoundaryFaces& faces,
                       const PillowLayer& pillow, const GeneratedMesh& gen) {
  MeshSets sets;
  sets.block_name = "volume";
  const std::vector<uint8_t> used = surfaces_used(g, comm, faces, gen);
  for (int sid = 0; sid < g.surfaces(); ++sid) {
    SideSet side{g.surface_names[sid], {}, {}};
    NodeSet nodes{g.surface_names[sid], {}};
    std::vector<uint8_t> seen(gen.mesh.num_nodes(), 0);
    for (size_t b = 0; b < faces.size(); ++b) {
      if (gen.boundary_surface[b] != sid) continue;
      side.hexes.push_back(gen.boundary_hex[b]);
      side.sides.push_back(kPillowOuterSide);
      for (int32_t n : faces.nodes[b]) {
        const int32_t o = pillow.outer[n];
        if (!seen[o]) seen[o] = 1, nodes.nodes.push_back(o);
      }
    }
    if (!used[sid]) continue;
    std::sort(nodes.nodes.begin(), nodes.nodes.end());
    sets.side_sets.push_back(std::move(side));
    sets.node_sets.push_back(std::move(nodes));
  }
  for (size_t c = 0; c < gen.curves.size(); ++c)
    sets.node_sets.push_back(curve_set(g, pillow, gen, c));
  return sets;
}

}  // namespace hexsmooth
