// Grid hexes (docs/mesh-generation.md, step 4): the kept cells of the region as hexes on
// the grid points they use, and their boundary faces.
#include <algorithm>

#include "generate/stages.hpp"

extern "C" {
#include "common/hex_topology.h"
}

namespace hexsmooth {
namespace {

// The grid points of a region, as an index into its box of points.
struct RegionPoints {
  CellBox region;
  int rx, ry, rz;  // points along each axis
  explicit RegionPoints(const CellBox& r)
      : region(r),
        rx(r.hi[0] - r.lo[0] + 1),
        ry(r.hi[1] - r.lo[1] + 1),
        rz(r.hi[2] - r.lo[2] + 1) {}
  size_t count() const { return size_t(rx) * ry * rz; }
  int64_t operator()(int i, int j, int k) const {
    return (i - region.lo[0]) +
           int64_t(rx) * ((j - region.lo[1]) + int64_t(ry) * (k - region.lo[2]));
  }
};

// A cell's material slot: the image's, or 0 for a kept cell of a one-material part; -1 (or
// LabelImage's kVoid / kOutside) where not kept, and beyond the grid.
int slot_of(const OverlayGrid& grid, int i, int j, int k) {
  const GridSize& s = grid.size;
  if (i < 0 || j < 0 || k < 0 || i >= s.nx || j >= s.ny || k >= s.nz) return -2;
  const int64_t c = s.cell(i, j, k);
  if (!grid.material.empty()) return grid.material[c];
  return grid.keep[c] ? 0 : -1;
}

// Each region point's nodes, one per material of the kept cells around it: (slot, node) pairs in
// slot order, point by point.
struct PointNodes {
  std::vector<int64_t> start;                       // per region point, into entries; + the end
  std::vector<std::pair<int32_t, int32_t>> entries;  // (slot, node)

  int32_t node(int64_t point, int slot) const {
    for (int64_t e = start[point]; e < start[point + 1]; ++e)
      if (entries[e].first == slot) return entries[e].second;
    return -1;
  }
};

// Numbers the nodes of the kept cells of the region: a node per grid point and material around it,
// material slot by slot, each in grid order (global id = slot x grid points + point index), and
// makes them the mesh's nodes.
PointNodes number_grid_nodes(const OverlayGrid& grid, const RegionPoints& point, int slots,
                             GridHexes& out) {
  const GridSize& s = grid.size;
  const CellBox& region = point.region;
  PointNodes nodes;
  nodes.start.assign(point.count() + 1, 0);
  std::vector<int64_t> per_slot(slots, 0);
  auto slots_at = [&](int i, int j, int k, int found[8]) {  // sorted distinct slots around
    int n = 0;
    for (int c = 0; c < 8; ++c) {
      const int ci = i - 1 + (c & 1), cj = j - 1 + ((c >> 1) & 1), ck = k - 1 + (c >> 2);
      if (!region.has_cell(ci, cj, ck)) continue;
      const int sl = slot_of(grid, ci, cj, ck);
      if (sl < 0 || std::find(found, found + n, sl) != found + n) continue;
      found[n++] = sl;
    }
    std::sort(found, found + n);
    return n;
  };
  int found[8];
  for (int pass = 0; pass < 2; ++pass) {  // count, then number
    std::vector<int64_t> next(slots, 0);
    if (pass == 1) {
      int64_t sum = 0;
      for (int sl = 0; sl < slots; ++sl) next[sl] = sum, sum += per_slot[sl];
      nodes.entries.reserve(size_t(sum));
      HexMesh& m = out.mesh;
      m.x.resize(sum), m.y.resize(sum), m.z.resize(sum), m.node_gid.resize(sum);
      out.ijk.resize(sum);
    }
    for (int k = region.lo[2]; k <= region.hi[2]; ++k)
      for (int j = region.lo[1]; j <= region.hi[1]; ++j)
        for (int i = region.lo[0]; i <= region.hi[0]; ++i) {
          const int n = slots_at(i, j, k, found);
          const int64_t pt = point(i, j, k);
          if (pass == 0) {
            for (int e = 0; e < n; ++e) ++per_slot[found[e]];
            nodes.start[pt + 1] = n;
            continue;
          }
          for (int e = 0; e < n; ++e) {
            const int32_t id = int32_t(next[found[e]]++);
            nodes.entries.push_back({found[e], id});
            HexMesh& m = out.mesh;
            m.x[id] = s.origin[0] + i * s.h;
            m.y[id] = s.origin[1] + j * s.h;
            m.z[id] = s.origin[2] + k * s.h;
            m.node_gid[id] = int64_t(found[e]) * s.points() + s.point(i, j, k);
            out.ijk[id] = {i, j, k};
          }
        }
    if (pass == 0)
      for (size_t p = 0; p < point.count(); ++p) nodes.start[p + 1] += nodes.start[p];
  }
  return nodes;
}

}  // namespace

GridHexes build_grid_hexes(const OverlayGrid& grid, const CellBox& region, const CellBox& owned,
                           int slots) {
  const GridSize& s = grid.size;
  const RegionPoints point(region);
  GridHexes out;
  out.slots = slots;
  const PointNodes local = number_grid_nodes(grid, point, slots, out);
  HexMesh& m = out.mesh;
  BoundaryFaces& faces = out.faces;
  for (int k = region.lo[2]; k < region.hi[2]; ++k)
    for (int j = region.lo[1]; j < region.hi[1]; ++j)
      for (int i = region.lo[0]; i < region.hi[0]; ++i) {
        const int64_t cell = s.cell(i, j, k);
        const int sl = slot_of(grid, i, j, k);
        if (sl < 0) continue;
        const int32_t h[8] = {local.node(point(i, j, k), sl),
                              local.node(point(i + 1, j, k), sl),
                              local.node(point(i + 1, j + 1, k), sl),
                              local.node(point(i, j + 1, k), sl),
                              local.node(point(i, j, k + 1), sl),
                              local.node(point(i + 1, j, k + 1), sl),
                              local.node(point(i + 1, j + 1, k + 1), sl),
                              local.node(point(i, j + 1, k + 1), sl)};
        m.hex_nodes.insert(m.hex_nodes.end(), h, h + 8);
        m.hex_gid.push_back(cell);
        if (!grid.material.empty()) out.hex_material.push_back(sl);
        for (int f = 0; f < 6; ++f) {
          const int beyond = slot_of(grid, i + kFaceDir[f][0], j + kFaceDir[f][1], k + kFaceDir[f][2]);
          if (beyond == sl) continue;
          faces.nodes.push_back({h[hs_hex_faces[f][0]], h[hs_hex_faces[f][1]],
                                 h[hs_hex_faces[f][2]], h[hs_hex_faces[f][3]]});
          faces.gid.push_back(6 * cell + f);
          faces.owned.push_back(owned.has_cell(i, j, k));
          faces.material.push_back(sl);
          faces.beyond.push_back(beyond);
        }
      }
  return out;
}

}  // namespace hexsmooth
