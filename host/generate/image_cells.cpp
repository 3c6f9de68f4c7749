// A labelled image's cells (docs/mesh-generation.md, steps 2-3 for images): each cell's material
// by its sub-samples, then every material and the void made manifold.
#include <algorithm>
#include <array>

#include "generate/overlay_grid.hpp"
#include "geometry/image_geometry.hpp"

namespace hexsmooth {
namespace {

constexpr int kSub = 4;  // sub-samples per axis
constexpr int kVoid = LabelImage::kVoid, kOutside = LabelImage::kOutside;

// What manifold repair tells apart: each material, and the void (inside or beyond the image).
int repair_value(int region) { return region < 0 ? kVoid : region; }

struct CellSampler {
  const LabelImage& im;
  const GridSize& s;

  // The region of each sub-sample of cell (i, j, k).
  void samples(int i, int j, int k, int out[kSub * kSub * kSub]) const {
    const int cell[3] = {i, j, k};
    int n = 0;
    for (int c = 0; c < kSub; ++c)
      for (int b = 0; b < kSub; ++b)
        for (int a = 0; a < kSub; ++a) {
          const int m[3] = {a, b, c};
          double p[3];
          for (int d = 0; d < 3; ++d) p[d] = s.origin[d] + (cell[d] + (m[d] + 0.5) / kSub) * s.h;
          out[n++] = im.region_at(p);
        }
  }
  // How many sub-samples of the cell have repair value v.
  int share(int i, int j, int k, int v) const {
    int r[kSub * kSub * kSub], count = 0;
    samples(i, j, k, r);
    for (int q : r) count += repair_value(q) == v;
    return count;
  }
};

// The region most sub-samples lie in, and their count.
std::pair<int, int> majority(const int r[kSub * kSub * kSub]) {
  std::array<std::pair<int, int>, kSub * kSub * kSub> counts{};  // (region, count)
  int distinct = 0;
  for (int n = 0; n < kSub * kSub * kSub; ++n) {
    int d = 0;
    while (d < distinct && counts[d].first != r[n]) ++d;
    if (d == distinct) counts[distinct++] = {r[n], 0};
    ++counts[d].second;
  }
  // Materials (>= 0) in slot order, then the void, then outside.
  auto rank = [](int region) { return region >= 0 ? region : region == kVoid ? 1 << 29 : 1 << 30; };
  std::pair<int, int> best = counts[0];
  for (int d = 1; d < distinct; ++d)
    if (counts[d].second > best.second ||
        (counts[d].second == best.second && rank(counts[d].first) < rank(best.first)))
      best = counts[d];
  return best;
}

// A cell changes material at most this often: configurations that two materials' repairs undo in
// turn (thin, fragmented labels) would otherwise trade cells for ever.
constexpr uint8_t kMaxChanges = 8;

struct Repair {
  OverlayGrid& g;
  const CellSampler& sampler;
  std::vector<uint8_t> changes;  // per cell: how often it changed material
  bool fix = true;               // false: count the configurations only
  int64_t found = 0;             // configurations not manifold met in this sweep
  int64_t made = 0;              // cells changed in this sweep

  int value(int i, int j, int k) const {
    const GridSize& s = g.size;
    if (i < 0 || j < 0 || k < 0 || i >= s.nx || j >= s.ny || k >= s.nz) return kVoid;
    return repair_value(g.material[s.cell(i, j, k)]);
  }
  bool in_grid(const int q[3]) const {
    return q[0] >= 0 && q[1] >= 0 && q[2] >= 0 && q[0] < g.size.nx && q[1] < g.size.ny &&
           q[2] < g.size.nz;
  }
  // The listed cell not of value v with the largest share of v joins v; a cell beyond the image
  // joins no material (the box's sides bound every material).
  void join(const int (*cells)[3], int count, int v) {
    ++found;
    if (!fix) return;
    int best = -1, most = -1;
    for (int c = 0; c < count; ++c) {
      if (!in_grid(cells[c]) || value(cells[c][0], cells[c][1], cells[c][2]) == v) continue;
      const int64_t id = g.size.cell(cells[c][0], cells[c][1], cells[c][2]);
      if (changes[id] >= kMaxChanges || (v >= 0 && g.material[id] == kOutside)) continue;
      const int share = sampler.share(cells[c][0], cells[c][1], cells[c][2], v);
      if (share > most) most = share, best = c;
    }
    if (best < 0) return;
    const int* q = cells[best];
    const int64_t id = g.size.cell(q[0], q[1], q[2]);
    if (v >= 0 || g.material[id] >= 0) g.material[id] = v;  // a cell beyond stays kOutside
    g.keep[id] = v >= 0;
    g.inside[id] = uint8_t(std::max(0, most));
    if (changes[id]++ == 0) ++g.manifold_fixes;
    ++made;
  }
};

// One sweep over every grid point's and edge's cells: r.found configurations were not manifold,
// r.made cells changed to fix them (where r.fix and a cell may still change).
void repair_once(Repair& r) {
  const GridSize& s = r.g.size;
  r.found = r.made = 0;
  for (int k = 0; k <= s.nz; ++k)
    for (int j = 0; j <= s.ny; ++j)
      for (int i = 0; i <= s.nx; ++i) {
        int block[8], cells[8][3];
        for (int c = 0; c < 8; ++c) {
          cells[c][0] = i - 1 + (c & 1), cells[c][1] = j - 1 + ((c >> 1) & 1),
          cells[c][2] = k - 1 + ((c >> 2) & 1);
          block[c] = r.value(cells[c][0], cells[c][1], cells[c][2]);
        }
        for (int c = 0; c < 8; ++c) {
          if (std::find(block, block + c, block[c]) != block + c) continue;  // seen
          if (groups_in_block(block, block[c]) > 1) {
            r.join(cells, 8, block[c]);
            break;
          }
        }
      }
  for (int axis = 0; axis < 3; ++axis)
    for (int k = 0; k <= s.nz; ++k)
      for (int j = 0; j <= s.ny; ++j)
        for (int i = 0; i <= s.nx; ++i) {
          int cells[4][3], v[4];
          for (int c = 0; c < 4; ++c) {
            int q[3] = {i, j, k};
            const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
            q[a1] -= 1 - (c & 1), q[a2] -= 1 - (c >> 1);
            std::copy(q, q + 3, cells[c]);
            v[c] = r.value(q[0], q[1], q[2]);
          }
          // Diagonal pairs (0, 3) and (1, 2): a value on one diagonal only meets along the edge.
          if (v[0] == v[3] && v[1] != v[0] && v[2] != v[0]) {
            const int other[2][3] = {{cells[1][0], cells[1][1], cells[1][2]},
                                     {cells[2][0], cells[2][1], cells[2][2]}};
            r.join(other, 2, v[0]);
          } else if (v[1] == v[2] && v[0] != v[1] && v[3] != v[1]) {
            const int other[2][3] = {{cells[0][0], cells[0][1], cells[0][2]},
                                     {cells[3][0], cells[3][1], cells[3][2]}};
            r.join(other, 2, v[1]);
          }
        }
}

}  // namespace

OverlayGrid image_cells(const Geometry& g, const GridSize& size) {
  const LabelImage& im = *g.image;
  const CellSampler sampler{im, size};
  OverlayGrid grid;
  grid.size = size;
  const int64_t n = size.cells();
  grid.inside.assign(n, 0);
  grid.keep.assign(n, 0);
  grid.material.assign(n, kOutside);
  int r[kSub * kSub * kSub];
  for (int k = 0; k < size.nz; ++k)
    for (int j = 0; j < size.ny; ++j)
      for (int i = 0; i < size.nx; ++i) {
        sampler.samples(i, j, k, r);
        const auto [region, count] = majority(r);
        const int64_t c = size.cell(i, j, k);
        grid.material[c] = region;
        grid.keep[c] = region >= 0;
        grid.inside[c] = uint8_t(count);
      }
  Repair repair{grid, sampler, std::vector<uint8_t>(size_t(n), 0)};
  bool settled = false;  // a sweep that changed nothing counted what stays non-manifold
  for (int round = 0; round < 100 && !settled; ++round) {
    repair_once(repair);
    settled = repair.made == 0;
  }
  if (!settled) {
    repair.fix = false;
    repair_once(repair);
  }
  grid.non_manifold = repair.found;
  return grid;
}

}  // namespace hexsmooth
