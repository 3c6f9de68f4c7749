#include "generate/overlay_grid.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "util/errors.hpp"
#include "util/worker_pool.hpp"

namespace hexsmooth {
namespace {

// Bytes per hex of the generated and smoothed mesh, measured (docs/mesh-generation.md), with
// margin; and per grid cell for the fractions, keep flags and component labels.
constexpr double kBytesPerHex = 1000;
constexpr double kBytesPerCell = 6;
// The most cells in a grid, whatever the memory: ids (a pillow hex's is cells + 6 x cell + face)
// and the mesh's counts stay far from overflowing.
constexpr int64_t kMaxCells = 2000000000;

double physical_memory() {
  return double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
}

std::string gib(double bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f GiB", bytes / (1 << 30));
  return buf;
}

std::string size_option(double cell_size, int cells) {
  if (cells > 0) return "--cells " + std::to_string(cells);
  char buf[48];
  std::snprintf(buf, sizeof buf, "--cell-size %g", cell_size);
  return buf;
}

// An upper bound on the share of grid cells that can hold a hex: the geometry is sampled at the
// centres of at most 64^3 blocks of cells; a block whose centre is farther outside than its
// half-diagonal holds no inside point (phi is a distance bound outside), every other block may
// be full. Computed from the geometry itself, never from a volume the spec claims.
double share_that_may_be_kept(const Geometry& g, const double n[3], double h,
                              const double origin[3]) {
  constexpr int kBlocks = 64;
  int b[3];
  double size[3], r2 = 0;
  for (int a = 0; a < 3; ++a) {
    b[a] = int(std::min<double>(kBlocks, n[a]));
    size[a] = n[a] * h / b[a];
    r2 += 0.25 * size[a] * size[a];
  }
  const double r = std::sqrt(r2);
  GridAxes centres;
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < b[a]; ++i) centres[a].push_back(origin[a] + (i + 0.5) * size[a]);
  int64_t near = 0;
  for (double phi : g.phi_on_grid(centres, r)) near += phi < r;
  return double(near) / (double(b[0]) * b[1] * b[2]);
}

// Refuses, before anything is allocated, a grid of n[0] x n[1] x n[2] cells that could not be
// counted or whose mesh might not fit in memory: every cell costs kBytesPerCell, and each that
// may hold a hex (share_that_may_be_kept) kBytesPerHex. A volume claimed in the spec is not
// trusted (1e-9 once let a 5.7 GB run through and a larger one die of bad_alloc).
void check_grid_fits(const Geometry& g, const double n[3], double h, const double origin[3],
                     const std::string& what) {
  for (int a = 0; a < 3; ++a)
    if (!(n[a] <= double(kMaxCells)))  // NaN too
      throw InputError(what + ": more than " + std::to_string(kMaxCells) + " cells along an axis");
  int64_t total = 0;
  const bool counted =
      checked_count(int64_t(n[0]), int64_t(n[1]), int64_t(n[2]), &total) && total <= kMaxCells;
  const double cells = n[0] * n[1] * n[2], budget = 0.75 * physical_memory();
  double bytes = cells * (kBytesPerHex + kBytesPerCell);
  if (counted && bytes <= budget) return;  // even a full box fits: no need to sample
  if (counted) {
    bytes = cells * (share_that_may_be_kept(g, n, h, origin) * kBytesPerHex + kBytesPerCell);
    if (bytes <= budget) return;
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, ": a grid of %.0f x %.0f x %.0f = %.3g cells would need about ",
                n[0], n[1], n[2], cells);
  throw InputError(
      what + buf + gib(bytes) + ", " +
      (counted ? "more than the " + gib(budget) + " a run may use (3/4 of this machine's " +
                     gib(physical_memory()) + ")"
               : "beyond the " + std::to_string(kMaxCells) + " cells a grid may have"));
}

}  // namespace

GridSize size_grid(const Geometry& g, double cell_size, int cells) {
  double extent[3], longest = 0;
  for (int a = 0; a < 3; ++a) extent[a] = g.hi[a] - g.lo[a], longest = std::max(longest, extent[a]);
  GridSize s;
  if (cells > 0) {
    s.h = longest / cells;
  } else {
    if (!(cell_size > 0))
      throw InputError("--cell-size " + std::to_string(cell_size) + ": must be positive");
    if (cell_size > longest)
      throw InputError("--cell-size " + std::to_string(cell_size) +
                       " is larger than the geometry (" + "its longest side is " +
                       std::to_string(longest) + ")");
    s.h = cell_size;
  }
  double n[3];
  for (int a = 0; a < 3; ++a) n[a] = std::ceil(extent[a] / s.h - 1e-9) + 2;  // one cell of padding
  for (int a = 0; a < 3; ++a) s.origin[a] = 0.5 * (g.lo[a] + g.hi[a]) - 0.5 * n[a] * s.h;
  check_grid_fits(g, n, s.h, s.origin,
                  (g.origin.empty() ? "" : g.origin + ": ") + size_option(cell_size, cells));
  s.nx = int(n[0]), s.ny = int(n[1]), s.nz = int(n[2]);
  return s;
}

namespace {

constexpr int kSub = 4;  // sub-samples per axis
constexpr uint8_t kAll = kSub * kSub * kSub;

// Sub-samples inside per cell of layer k, from the cell centres' phi (`centres`: the layer's x
// and y axes). Each layer's cell centres are one lattice, each cell's sub-samples another, so what
// a cell gets does not depend on how the layers are shared among ranks or threads.
void classify_layer(const Geometry& g, GridAxes centres, int k, OverlayGrid& grid) {
  const GridSize& s = grid.size;
  centres[2] = {s.origin[2] + (k + 0.5) * s.h};
  const std::vector<double> phi = g.phi_on_grid(centres, s.h);
  for (int j = 0; j < s.ny; ++j)
    for (int i = 0; i < s.nx; ++i) {
      const double p = phi[i + size_t(s.nx) * j];
      uint8_t inside = 0;
      if (std::fabs(p) > s.h) {  // phi is a distance bound: the whole cell is on one side
        inside = p < 0 ? kAll : 0;
      } else {
        GridAxes sub;
        const int cell[3] = {i, j, k};
        for (int a = 0; a < 3; ++a)
          for (int m = 0; m < kSub; ++m)
            sub[a].push_back(s.origin[a] + (cell[a] + (m + 0.5) / kSub) * s.h);
        for (double q : g.phi_on_grid(sub, 0.0)) inside += q < 0;
      }
      grid.inside[s.cell(i, j, k)] = inside;
    }
}

// The layers of cells k0 <= k < k1 (the others stay 0), spread over the worker threads: each
// writes only its own layers' cells.
void classify_layers(const Geometry& g, OverlayGrid& grid, int k0, int k1) {
  const GridSize& s = grid.size;
  grid.inside.assign(s.cells(), 0);
  GridAxes centres;
  for (int a = 0; a < 2; ++a)
    for (int i = 0; i < (a == 0 ? s.nx : s.ny); ++i)
      centres[a].push_back(s.origin[a] + (i + 0.5) * s.h);
  WorkerPool pool(WorkerPool::default_workers());
  pool.run(
      size_t(std::max(0, k1 - k0)),
      [&](int, size_t begin, size_t end) {
        for (size_t k = begin; k < end; ++k) classify_layer(g, centres, k0 + int(k), grid);
      },
      1);
}

}  // namespace

OverlayGrid kept_cells(const Geometry& g, const GridSize& size, Communicator& comm) {
  OverlayGrid grid;
  grid.size = size;
  const int64_t n = size.cells();
  const int rank = comm.rank(), ranks = comm.ranks();
  classify_layers(g, grid, int(int64_t(size.nz) * rank / ranks),
                  int(int64_t(size.nz) * (rank + 1) / ranks));
  comm.max_bytes(grid.inside);
  grid.keep.resize(n);
  for (int64_t c = 0; c < n; ++c) grid.keep[c] = grid.inside[c] >= kAll / 2;
  return grid;
}

OverlayGrid build_overlay_grid(const Geometry& g, const GridSize& size, Communicator& comm) {
  if (g.image) return image_cells(g, size);  // every rank reads the image itself
  OverlayGrid grid = kept_cells(g, size, comm);
  repair_manifold(grid);
  return grid;
}

}  // namespace hexsmooth
