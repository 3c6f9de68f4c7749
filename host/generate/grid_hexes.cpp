// Grid hexes (docs/mesh-generation.md, step 4): the kept cells of the region as hexes on
// the grid points they use, and their boundary faces.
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

// Numbers the grid points that kept cells of the region use, in grid order, and makes them the
// mesh's nodes (global id = point index). Returns each region point's node, -1 where unused.
std::vector<int32_t> number_grid_nodes(const OverlayGrid& grid, const RegionPoints& point,
                                       GridHexes& out) {
  const GridSize& s = grid.size;
  const CellBox& region = point.region;
  std::vector<int32_t> local(point.count(), -1);
  for (int k = region.lo[2]; k < region.hi[2]; ++k)
    for (int j = region.lo[1]; j < region.hi[1]; ++j)
      for (int i = region.lo[0]; i < region.hi[0]; ++i) {
        if (!grid.keep[s.cell(i, j, k)]) continue;
        for (int c = 0; c < 8; ++c) local[point(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2))] = 0;
      }
  HexMesh& m = out.mesh;
  for (int k = region.lo[2]; k <= region.hi[2]; ++k)
    for (int j = region.lo[1]; j <= region.hi[1]; ++j)
      for (int i = region.lo[0]; i <= region.hi[0]; ++i) {
        int32_t& l = local[point(i, j, k)];
        if (l < 0) continue;
        l = m.num_nodes();
        m.x.push_back(s.origin[0] + i * s.h);
        m.y.push_back(s.origin[1] + j * s.h);
        m.z.push_back(s.origin[2] + k * s.h);
        m.node_gid.push_back(s.point(i, j, k));
        out.ijk.push_back({i, j, k});
      }
  return local;
}

bool is_kept(const OverlayGrid& grid, int i, int j, int k) {
  const GridSize& s = grid.size;
  return i >= 0 && j >= 0 && k >= 0 && i < s.nx && j < s.ny && k < s.nz &&
         grid.keep[s.cell(i, j, k)];
}

}  // namespace

GridHexes build_grid_hexes(const OverlayGrid& grid, const CellBox& region, const CellBox& owned) {
  const GridSize& s = grid.size;
  const RegionPoints point(region);
  GridHexes out;
  const std::vector<int32_t> local = number_grid_nodes(grid, point, out);
  HexMesh& m = out.mesh;
  BoundaryFaces& faces = out.faces;
  for (int k = region.lo[2]; k < region.hi[2]; ++k)
    for (int j = region.lo[1]; j < region.hi[1]; ++j)
      for (int i = region.lo[0]; i < region.hi[0]; ++i) {
        const int64_t cell = s.cell(i, j, k);
        if (!grid.keep[cell]) continue;
        const int32_t h[8] = {local[point(i, j, k)],
                              local[point(i + 1, j, k)],
                              local[point(i + 1, j + 1, k)],
                              local[point(i, j + 1, k)],
                              local[point(i, j, k + 1)],
                              local[point(i + 1, j, k + 1)],
                              local[point(i + 1, j + 1, k + 1)],
                              local[point(i, j + 1, k + 1)]};
        m.hex_nodes.insert(m.hex_nodes.end(), h, h + 8);
        m.hex_gid.push_back(cell);
        for (int f = 0; f < 6; ++f) {
          if (is_kept(grid, i + kFaceDir[f][0], j + kFaceDir[f][1], k + kFaceDir[f][2])) continue;
          faces.nodes.push_back({h[hs_hex_faces[f][0]], h[hs_hex_faces[f][1]],
                                 h[hs_hex_faces[f][2]], h[hs_hex_faces[f][3]]});
          faces.gid.push_back(6 * cell + f);
          faces.owned.push_back(owned.has_cell(i, j, k));
        }
      }
  return out;
}

}  // namespace hexsmooth
