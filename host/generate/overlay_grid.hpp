// host/generate: from an implicit geometry to the unsmoothed grid-based hex mesh of the paper:
// overlay grid, kept cells, pillow layer, projection of the boundary onto surfaces, curves and
// vertices, and the classification of every node (the paper's Omega_M against Omega_G).
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/geometry.hpp"

namespace hexsmooth {

struct GridSize {
  int nx = 0, ny = 0, nz = 0;  // cells
  double h = 0;                // cell size
  double origin[3] = {0, 0, 0};
  int64_t cells() const { return int64_t(nx) * ny * nz; }
  int64_t cell(int i, int j, int k) const { return i + int64_t(nx) * (j + int64_t(ny) * k); }
  int64_t point(int i, int j, int k) const {
    return i + int64_t(nx + 1) * (j + int64_t(ny + 1) * k);
  }
  int64_t points() const { return int64_t(nx + 1) * (ny + 1) * (nz + 1); }
};

// The Cartesian grid over the geometry's bounding box padded by one cell, from a cell size or a
// cell count along the longest axis (exactly one of them > 0). Throws InputError for a cell size
// larger than the geometry or a grid whose mesh would not fit in this machine's memory (before
// allocating anything, with the estimate).
GridSize size_grid(const Geometry& g, double cell_size, int cells);

struct OverlayGrid {
  GridSize size;
  std::vector<float> fraction;  // volume fraction inside, per cell
  std::vector<uint8_t> keep;    // 1 = the cell becomes a hex
  int manifold_fixes = 0;       // cells added to make the boundary a manifold
};

// Volume fractions (4x4x4 sub-samples in cells near the surface, the centre's sign elsewhere),
// kept where >= 1/2; then the boundary is made a closed manifold (docs/mesh-generation.md) and
// only the largest face-connected part is kept.
OverlayGrid build_overlay_grid(const Geometry& g, const GridSize& size);

}  // namespace hexsmooth
