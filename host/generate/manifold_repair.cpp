// Manifold repair (docs/mesh-generation.md, step 3): cells are added until the boundary of the
// kept cells is a closed manifold; face-connected parts much smaller than the largest go.
#include <algorithm>
#include <vector>

#include "generate/overlay_grid.hpp"

namespace hexsmooth {
namespace {

// A face-connected part of the kept cells stays when it has at least this many cells and this
// share of the largest part's (1/20).
constexpr int64_t kMinPartCells = 64;
constexpr int64_t kMinPartShareOfLargest = 20;

bool kept(const OverlayGrid& g, int i, int j, int k) {
  const GridSize& s = g.size;
  if (i < 0 || j < 0 || k < 0 || i >= s.nx || j >= s.ny || k >= s.nz) return false;
  return g.keep[s.cell(i, j, k)];
}

// The keep flags with a border of empty cells, so that the sweeps read a cell (-1 .. n along each
// axis) without a bounds check: the same answers as kept(), several times faster.
class PaddedKeep {
 public:
  explicit PaddedKeep(const OverlayGrid& g)
      : px_(g.size.nx + 2),
        pxy_(int64_t(px_) * (g.size.ny + 2)),
        flags_(size_t(pxy_ * (g.size.nz + 2)), 0) {
    for (int k = 0; k < g.size.nz; ++k)
      for (int j = 0; j < g.size.ny; ++j)
        for (int i = 0; i < g.size.nx; ++i) flags_[index(i, j, k)] = g.keep[g.size.cell(i, j, k)];
  }
  uint8_t operator()(int i, int j, int k) const { return flags_[index(i, j, k)]; }
  void set(const int q[3]) { flags_[index(q[0], q[1], q[2])] = 1; }

 private:
  int64_t index(int i, int j, int k) const { return (k + 1) * pxy_ + int64_t(j + 1) * px_ + i + 1; }
  int px_;
  int64_t pxy_;
  std::vector<uint8_t> flags_;
};

// Adds the empty cell with the largest fraction among the listed ones (in `padded` too).
void fill_best(OverlayGrid& g, const int (*cells)[3], int count, PaddedKeep& padded) {
  int best = -1, fbest = -1;
  for (int c = 0; c < count; ++c) {
    const auto& q = cells[c];
    if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= g.size.nx || q[1] >= g.size.ny ||
        q[2] >= g.size.nz)
      continue;
    const int64_t id = g.size.cell(q[0], q[1], q[2]);
    if (!g.keep[id] && g.inside[id] > fbest) fbest = g.inside[id], best = c;
  }
  if (best >= 0) {
    g.keep[g.size.cell(cells[best][0], cells[best][1], cells[best][2])] = 1;
    padded.set(cells[best]);
    ++g.manifold_fixes;
  }
}

// The cells around grid point (i, j, k) (the 2x2x2 block: cell c at offset (c&1, c>>1&1, c>>2)
// from (i-1, j-1, k-1)), or around the edge from it along `axis` (the 4 cells at offsets 0 or -1
// along the other two axes).
void block_cells(int i, int j, int k, int (*cells)[3]) {
  for (int c = 0; c < 8; ++c)
    cells[c][0] = i - 1 + (c & 1), cells[c][1] = j - 1 + ((c >> 1) & 1),
    cells[c][2] = k - 1 + ((c >> 2) & 1);
}
void edge_cells(int axis, int i, int j, int k, int (*cells)[3]) {
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  for (int c = 0; c < 4; ++c) {
    cells[c][0] = i, cells[c][1] = j, cells[c][2] = k;
    cells[c][a1] -= 1 - (c & 1), cells[c][a2] -= 1 - (c >> 1);
  }
}

// One sweep over grid edges and points; returns whether anything was added. The flags are read
// at fixed offsets (the cell lists are made only for a fix): the sweeps read every point.
bool fix_non_manifold_once(OverlayGrid& g) {
  const GridSize& s = g.size;
  const int before = g.manifold_fixes;
  PaddedKeep keep(g);
  // Points: the kept and the empty cells around each must each be face-connected.
  int around[8][3];
  block_cells(0, 0, 0, around);
  for (int k = 0; k <= s.nz; ++k)
    for (int j = 0; j <= s.ny; ++j)
      for (int i = 0; i <= s.nx; ++i) {
        int block[8];
        int kept_cells = 0;
        for (int c = 0; c < 8; ++c) {
          block[c] = keep(i + around[c][0], j + around[c][1], k + around[c][2]);
          kept_cells += block[c];
        }
        if (kept_cells == 0 || kept_cells == 8) continue;  // one group: most points
        if (groups_in_block(block, 1) > 1 || groups_in_block(block, 0) > 1) {
          int cells[8][3];
          block_cells(i, j, k, cells);
          fill_best(g, cells, 8, keep);
        }
      }
  // Edges: two cells meeting only along an edge (a diagonal pair in the 4 around it).
  for (int axis = 0; axis < 3; ++axis) {
    int off[4][3];
    edge_cells(axis, 0, 0, 0, off);
    for (int k = 0; k <= s.nz; ++k)
      for (int j = 0; j <= s.ny; ++j)
        for (int i = 0; i <= s.nx; ++i) {
          uint8_t v[4];
          for (int c = 0; c < 4; ++c) v[c] = keep(i + off[c][0], j + off[c][1], k + off[c][2]);
          if (v[0] == v[3] && v[1] == v[2] && v[0] != v[1]) {
            int cells[4][3];
            edge_cells(axis, i, j, k, cells);
            fill_best(g, cells, 4, keep);
          }
        }
  }
  return g.manifold_fixes != before;
}

void keep_substantial_components(OverlayGrid& g) {
  const GridSize& s = g.size;
  std::vector<int32_t> label(s.cells(), -1);
  std::vector<int64_t> sizes, stack;
  for (int64_t start = 0; start < s.cells(); ++start) {
    if (!g.keep[start] || label[start] >= 0) continue;
    const int32_t id = static_cast<int32_t>(sizes.size());
    int64_t count = 0;
    stack.push_back(start);
    label[start] = id;
    while (!stack.empty()) {
      const int64_t c = stack.back();
      stack.pop_back();
      ++count;
      const int i = int(c % s.nx), j = int(c / s.nx % s.ny), k = int(c / (int64_t(s.nx) * s.ny));
      const int nb[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k},
                            {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
      for (const auto& q : nb) {
        if (!kept(g, q[0], q[1], q[2])) continue;
        const int64_t n = s.cell(q[0], q[1], q[2]);
        if (label[n] < 0) label[n] = id, stack.push_back(n);
      }
    }
    sizes.push_back(count);
  }
  if (sizes.size() <= 1) return;
  // A part of several solids keeps each (an STL of two bodies); what is much smaller than the
  // largest is a fragment the grid cut off a thin feature, too small to mesh well.
  const int64_t largest = *std::max_element(sizes.begin(), sizes.end());
  const int64_t least =
      std::min(largest, std::max<int64_t>(kMinPartCells, largest / kMinPartShareOfLargest));
  for (int64_t c = 0; c < s.cells(); ++c) g.keep[c] = g.keep[c] && sizes[label[c]] >= least;
}

}  // namespace

int groups_in_block(const int block[8], int want) {
  int label[8], groups = 0;
  for (int c = 0; c < 8; ++c) label[c] = -1;
  for (int c = 0; c < 8; ++c) {
    if (block[c] != want || label[c] >= 0) continue;
    int stack[8], top = 0;
    stack[top++] = c;
    label[c] = groups;
    while (top) {
      const int u = stack[--top];
      for (int bit = 1; bit < 8; bit <<= 1) {  // face neighbours differ in one index bit
        const int v = u ^ bit;
        if (block[v] == want && label[v] < 0) label[v] = groups, stack[top++] = v;
      }
    }
    ++groups;
  }
  return groups;
}

void repair_manifold(OverlayGrid& grid) {
  for (int round = 0; round < 100 && fix_non_manifold_once(grid); ++round) {
  }
  keep_substantial_components(grid);
  for (int round = 0; round < 100 && fix_non_manifold_once(grid); ++round) {
  }
}

}  // namespace hexsmooth
