// host/generate: from an implicit geometry to the unsmoothed grid-based hex mesh of the paper:
// overlay grid, kept cells, pillow layer, projection of the boundary onto surfaces, curves and
// vertices, and the classification of every node (the paper's Omega_M against Omega_G).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/geometry.hpp"
#include "parallel/communicator.hpp"

namespace hexsmooth {

// a * b * c for counts (>= 0), false where it does not fit in 64 bits.
inline bool checked_count(int64_t a, int64_t b, int64_t c, int64_t* out) {
  int64_t ab;
  return a >= 0 && b >= 0 && c >= 0 && !__builtin_mul_overflow(a, b, &ab) &&
         !__builtin_mul_overflow(ab, c, out);
}

struct GridSize {
  int nx = 0, ny = 0, nz = 0;  // cells
  double h = 0;                // cell size
  double origin[3] = {0, 0, 0};
  // Checked: size_grid refuses a grid long before these overflow, so an overflow_error means a
  // GridSize made some other way (a bug, not bad input).
  int64_t cells() const { return count(nx, ny, nz); }
  int64_t points() const { return count(int64_t(nx) + 1, int64_t(ny) + 1, int64_t(nz) + 1); }
  int64_t cell(int i, int j, int k) const { return i + int64_t(nx) * (j + int64_t(ny) * k); }
  int64_t point(int i, int j, int k) const {
    return i + (int64_t(nx) + 1) * (j + (int64_t(ny) + 1) * k);
  }

 private:
  static int64_t count(int64_t a, int64_t b, int64_t c) {
    int64_t n;
    if (!checked_count(a, b, c, &n))
      throw std::overflow_error("grid of " + std::to_string(a) + " x " + std::to_string(b) + " x " +
                                std::to_string(c) + ": the count overflows 64 bits");
    return n;
  }
};

// The Cartesian grid over the geometry's bounding box padded by one cell, from a cell size or a
// cell count along the longest axis (exactly one of them > 0). Throws InputError for a cell size
// larger than the geometry or a grid whose mesh would not fit in this machine's memory (before
// allocating anything, with the estimate). The estimate counts every grid cell as a hex: it is
// what the grid allocates, and no volume claimed in the spec is trusted.
GridSize size_grid(const Geometry& g, double cell_size, int cells);

// A box of cells [lo, hi) in the grid's cell index space.
struct CellBox {
  int lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  static CellBox whole(const GridSize& s) { return {{0, 0, 0}, {s.nx, s.ny, s.nz}}; }
  bool has_cell(int i, int j, int k) const {
    return i >= lo[0] && i < hi[0] && j >= lo[1] && j < hi[1] && k >= lo[2] && k < hi[2];
  }
  // The box's share of grid points: [lo, hi), and hi too on the grid's last cells.
  bool owns_point(const GridSize& s, int i, int j, int k) const {
    const int p[3] = {i, j, k}, n[3] = {s.nx, s.ny, s.nz};
    for (int a = 0; a < 3; ++a)
      if (p[a] < lo[a] || p[a] > hi[a] || (p[a] == hi[a] && hi[a] != n[a])) return false;
    return true;
  }
};

struct OverlayGrid {
  GridSize size;
  std::vector<uint8_t> inside;  // sub-samples inside (of 64) per cell: the volume fraction
  std::vector<uint8_t> keep;    // 1 = the cell becomes a hex
  // A labelled image's cells: the material slot of a kept cell; kVoid or kOutside (LabelImage)
  // for the others. Empty for a part of one material (keep says it all).
  std::vector<int32_t> material;
  int manifold_fixes = 0;       // cells added to make the boundary a manifold
  int64_t non_manifold = 0;     // an image's configurations its repair could not fix
};

// Kept cells (step 2): volume fractions (4x4x4 sub-samples in cells near the surface, the
// centre's sign elsewhere), kept where >= 1/2. With several ranks, each rank computes the fractions of 1/P
// of the cells and they are combined, so every rank holds the whole grid (one byte per cell).
OverlayGrid kept_cells(const Geometry& g, const GridSize& size, Communicator& comm = one_rank());

// Manifold repair (step 3): around every grid point the kept and the empty cells must each be
// face-connected and no two kept (or empty) cells may meet only along an edge; where that fails,
// the empty cell of the configuration with the largest fraction is added (manifold_fixes counts
// them), in sweeps until nothing changes (at most 100); then face-connected parts much smaller
// than the largest go (manifold_repair.cpp says how much), and the sweeps run again.
void repair_manifold(OverlayGrid& grid);

// A labelled image's cells (geometry/image_geometry.hpp): each takes the region most of its 4x4x4
// sub-samples lie in (ties: the lower slot, materials before the void, the void before outside);
// kept where that is a material; `inside` holds that region's share. Then, in sweeps (at most
// 100), every material and the void are made manifold around each grid point and edge as
// repair_manifold does for one material: the cell of the block with the largest share of the
// region that falls apart joins it.
OverlayGrid image_cells(const Geometry& g, const GridSize& size);

// The face-connected groups among the cells of a 2x2x2 block (bit 0 of the index: x, 1: y,
// 2: z) whose value is `want`: more than one, and that value falls apart at the block's point.
int groups_in_block(const int block[8], int want);

// kept_cells, then repair_manifold; for a labelled image, image_cells (docs/mesh-generation.md).
OverlayGrid build_overlay_grid(const Geometry& g, const GridSize& size,
                               Communicator& comm = one_rank());

}  // namespace hexsmooth
