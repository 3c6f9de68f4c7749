// Pillow layer (docs/mesh-generation.md, step 5): one layer of hexes along the whole boundary, so
// that no hex has more than one face on it.
#include <algorithm>
#include <cmath>
#include <unordered_set>
#include <utility>

#include "generate/stages.hpp"

namespace hexsmooth {
namespace {

// One outer copy per grid point with boundary nodes (shared by every material's nodes there), in
// grid order.
void copy_boundary_nodes(const GridSize& s, const CellBox& owned, int slots,
                         const std::vector<std::array<int, 3>>& ijk, const BoundaryFaces& faces,
                         HexMesh& m, PillowLayer& out) {
  out.grid_nodes = m.num_nodes();
  out.outer.assign(out.grid_nodes, -1);
  std::vector<std::pair<int64_t, int32_t>> on_boundary;  // (point, node)
  for (const auto& f : faces.nodes)
    for (int32_t n : f)
      if (out.outer[n] < 0) out.outer[n] = 0, on_boundary.push_back({m.node_gid[n] % s.points(), n});
  std::sort(on_boundary.begin(), on_boundary.end());
  for (size_t b = 0; b < on_boundary.size(); ++b) {
    const int32_t n = on_boundary[b].second;
    if (b > 0 && on_boundary[b - 1].first == on_boundary[b].first) {
      out.outer[n] = out.outer[on_boundary[b - 1].second];
      continue;
    }
    out.outer[n] = m.num_nodes();
    m.x.push_back(m.x[n]), m.y.push_back(m.y[n]), m.z.push_back(m.z[n]);
    m.node_gid.push_back(int64_t(slots) * s.points() + on_boundary[b].first);
    out.speaks.push_back(owned.owns_point(s, ijk[n][0], ijk[n][1], ijk[n][2]));
  }
}

}  // namespace

PillowLayer add_pillow_layer(const GridSize& s, const CellBox& owned, int slots,
                             const std::vector<std::array<int, 3>>& ijk, const BoundaryFaces& faces,
                             HexMesh& m) {
  PillowLayer out;
  copy_boundary_nodes(s, owned, slots, ijk, faces, m, out);
  for (size_t b = 0; b < faces.size(); ++b) {
    const auto& f = faces.nodes[b];
    // VTK's bottom face (0,1,2,3) has its right-hand normal towards the top (4,5,6,7): here the
    // outward boundary face, with the outer copies above it.
    const int32_t h[8] = {
        f[0], f[1], f[2], f[3], out.outer[f[0]], out.outer[f[1]], out.outer[f[2]], out.outer[f[3]]};
    out.boundary_hex.push_back(m.num_hexes());
    m.hex_nodes.insert(m.hex_nodes.end(), h, h + 8);
    m.hex_gid.push_back(s.cells() + faces.gid[b]);
  }
  m.fixed.assign(m.num_nodes(), 0);
  for (int32_t n = out.grid_nodes; n < m.num_nodes(); ++n) m.fixed[n] = 1;
  m.has_fixed_array = true;
  return out;
}

void set_pillow_thickness(const GridSize& s, bool thin_layers, const BoundaryFaces& faces,
                          const PillowLayer& pillow, HexMesh& m) {
  const double h = s.h;
  std::vector<std::array<double, 3>> normal(pillow.grid_nodes, {0.0, 0.0, 0.0});
  for (size_t b = 0; b < faces.size(); ++b) {
    const int f = int(faces.gid[b] % 6);
    for (int32_t n : faces.nodes[b])
      for (int a = 0; a < 3; ++a) normal[n][a] += kFaceDir[f][a];
  }
  std::unordered_set<int64_t> on_boundary;  // global ids of the boundary grid nodes
  if (thin_layers)
    for (int32_t n = 0; n < pillow.grid_nodes; ++n)
      if (pillow.outer[n] >= 0) on_boundary.insert(m.node_gid[n]);
  const int64_t stride[3] = {1, int64_t(s.nx) + 1, (int64_t(s.nx) + 1) * (int64_t(s.ny) + 1)};
  for (int32_t n = 0; n < pillow.grid_nodes; ++n) {
    if (pillow.outer[n] < 0) continue;
    const double* v = normal[n].data();
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(len > 0)) continue;  // faces whose normals cancel: leave the node where it is
    // A layer one cell thick (the node a cell inwards along the normal's main axis is a boundary
    // node of the same material too) would collapse with half a cell from both sides: a third.
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (std::fabs(v[a]) > std::fabs(v[axis])) axis = a;
    const int64_t inward = m.node_gid[n] - (v[axis] > 0 ? stride[axis] : -stride[axis]);
    const double depth = thin_layers && on_boundary.count(inward) ? h / 3 : 0.5 * h;
    const int32_t o = pillow.outer[n];
    m.x[n] = m.x[o] - depth * v[0] / len;
    m.y[n] = m.y[o] - depth * v[1] / len;
    m.z[n] = m.z[o] - depth * v[2] / len;
  }
}

}  // namespace hexsmooth
