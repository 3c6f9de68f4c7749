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
NodeSet curve_set(const Geometry& g, const GeneratedMesh& gen, size_t c,
                  const std::vector<int32_t>& on_curve, const std::vector<int32_t>& vertex_nodes) {
  const std::array<int, 2>& curve = gen.curves[c];
  NodeSet nodes{"curve:" + g.surface_names[curve[0]] + "/" + g.surface_names[curve[1]], on_curve};
  for (int32_t n : vertex_nodes) {
    const auto& v = gen.vertices[gen.entity[n]];
    if (std::count(v.begin(), v.end(), curve[0]) && std::count(v.begin(), v.end(), curve[1]))
      nodes.nodes.push_back(n);
  }
  std::sort(nodes.nodes.begin(), nodes.nodes.end());
  return nodes;
}

}  // namespace

MeshSets boundary_sets(const Geometry& g, Communicator& comm, const BoundaryFaces& faces,
                       const PillowLayer& pillow, const GeneratedMesh& gen) {
  MeshSets sets;
  sets.block_name = "volume";
  const std::vector<uint8_t> used = surfaces_used(g, comm, faces, gen);
  // Each surface's faces in face order, found in one pass (an image has a surface per pair of
  // materials, most of them without a face).
  std::vector<std::vector<int32_t>> faces_of(size_t(g.surfaces()));
  for (size_t b = 0; b < faces.size(); ++b) faces_of[size_t(gen.boundary_surface[b])].push_back(int32_t(b));
  std::vector<int32_t> seen_for(gen.mesh.num_nodes(), -1);  // the last surface that listed a node
  for (int sid = 0; sid < g.surfaces(); ++sid) {
    if (!used[sid]) continue;
    SideSet side{g.surface_names[sid], {}, {}};
    NodeSet nodes{g.surface_names[sid], {}};
    for (int32_t b : faces_of[size_t(sid)]) {
      side.hexes.push_back(gen.boundary_hex[b]);
      side.sides.push_back(kPillowOuterSide);
      for (int32_t n : faces.nodes[b]) {
        const int32_t o = pillow.outer[n];
        if (seen_for[o] != sid) seen_for[o] = sid, nodes.nodes.push_back(o);
      }
    }
    std::sort(nodes.nodes.begin(), nodes.nodes.end());
    sets.side_sets.push_back(std::move(side));
    sets.node_sets.push_back(std::move(nodes));
  }
  std::vector<std::vector<int32_t>> on_curve(gen.curves.size());
  std::vector<int32_t> vertex_nodes;
  for (int32_t n = pillow.grid_nodes; n < gen.mesh.num_nodes(); ++n) {
    if (gen.kind[n] == NodeKind::kCurve) on_curve[size_t(gen.entity[n])].push_back(n);
    if (gen.kind[n] == NodeKind::kVertex) vertex_nodes.push_back(n);
  }
  for (size_t c = 0; c < gen.curves.size(); ++c)
    sets.node_sets.push_back(curve_set(g, gen, c, on_curve[c], vertex_nodes));
  return sets;
}

}  // namespace hexsmooth
