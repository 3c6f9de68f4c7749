#include "geometry/image_geometry.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include "util/errors.hpp"

namespace hexsmooth {
namespace {

constexpr double kSqrt2 = 1.4142135623730951;
constexpr const char* kSideNames[6] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};

struct Voxels {
  int n[3];
  int64_t count() const { return int64_t(n[0]) * n[1] * n[2]; }
  int64_t at(int i, int j, int k) const { return i + int64_t(n[0]) * (j + int64_t(n[1]) * k); }
};

// Labels -> material slots (increasing label order), kVoid for the void and removed labels.
std::vector<int32_t> slots_of_labels(const LabelVolume& v, const ImageOptions& o,
                                     std::vector<int32_t>& labels) {
  std::vector<int32_t> removed = o.remove;
  if (o.has_void) removed.push_back(o.void_label);
  std::sort(removed.begin(), removed.end());
  std::map<int32_t, int32_t> slot;
  for (int32_t l : v.labels)
    if (!std::binary_search(removed.begin(), removed.end(), l)) slot.emplace(l, 0);
  labels.clear();
  for (auto& [label, s] : slot) s = int32_t(labels.size()), labels.push_back(label);
  std::vector<int32_t> out(v.labels.size());
  for (size_t i = 0; i < out.size(); ++i) {
    const auto it = slot.find(v.labels[i]);
    out[i] = it == slot.end() ? LabelImage::kVoid : it->second;
  }
  return out;
}

// Face-connected pieces of one value smaller than min_island voxels take the value most of their
// face neighbours have (ties: the smaller value). Returns how many pieces changed.
int64_t merge_islands(const Voxels& vox, int64_t min_island, std::vector<int32_t>& value) {
  if (min_island <= 1) return 0;
  const int64_t total = vox.count();
  std::vector<uint8_t> seen(total, 0);
  std::vector<int64_t> piece, stack;
  int64_t merged = 0;
  for (int64_t start = 0; start < total; ++start) {
    if (seen[start]) continue;
    const int32_t v = value[start];
    piece.clear();
    stack.assign(1, start);
    seen[start] = 1;
    std::map<int32_t, int64_t> around;
    while (!stack.empty()) {
      const int64_t c = stack.back();
      stack.pop_back();
      piece.push_back(c);
      const int i = int(c % vox.n[0]), j = int(c / vox.n[0] % vox.n[1]),
                k = int(c / (int64_t(vox.n[0]) * vox.n[1]));
      const int q[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k},
                           {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
      for (const auto& p : q) {
        if (p[0] < 0 || p[1] < 0 || p[2] < 0 || p[0] >= vox.n[0] || p[1] >= vox.n[1] ||
            p[2] >= vox.n[2])
          continue;
        const int64_t d = vox.at(p[0], p[1], p[2]);
        if (value[d] != v) {
          ++around[value[d]];
        } else if (!seen[d]) {
          seen[d] = 1;
          stack.push_back(d);
        }
      }
    }
    if (int64_t(piece.size()) >= min_island || around.empty()) continue;
    int32_t best = v;
    int64_t most = -1;
    for (const auto& [w, count] : around)
      if (count > most) most = count, best = w;
    for (int64_t c : piece) value[c] = best;
    ++merged;
  }
  return merged;
}

// One axis of the binomial filter [1 4 6 4 1] / 16 (a Gaussian of variance 1 voxel^2), the
// image's edge repeated beyond it.
void blur_axis(const Voxels& vox, int axis, std::vector<double>& f) {
  const int n = vox.n[axis];
  if (n == 1) return;
  const int64_t stride = axis == 0 ? 1 : axis == 1 ? vox.n[0] : int64_t(vox.n[0]) * vox.n[1];
  std::vector<double> line(n), out(n);
  const int64_t total = vox.count();
  for (int64_t start = 0; start < total; ++start) {
    const int64_t pos = (start / stride) % n;
    if (pos != 0) continue;  // one line per first element
    for (int i = 0; i < n; ++i) line[i] = f[start + i * stride];
    for (int i = 0; i < n; ++i) {
      auto at = [&](int m) { return line[std::min(n - 1, std::max(0, m))]; };
      out[i] = (at(i - 2) + 4.0 * at(i - 1) + 6.0 * at(i) + 4.0 * at(i + 1) + at(i + 2)) / 16.0;
    }
    for (int i = 0; i < n; ++i) f[start + i * stride] = out[i];
  }
}

void check_lattice_memory(const LabelVolume& v, int slots, int64_t voxels) {
  const double bytes = double(slots) * double(voxels) * sizeof(double);
  const double budget = 0.5 * double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
  if (bytes <= budget) return;
  char buf[200];
  std::snprintf(buf, sizeof buf,
                ": %d material lattices of %lld voxels would need %.1f GiB, more than half of "
                "this machine's memory",
                slots, (long long)voxels, bytes / (1 << 30));
  throw InputError(v.origin + buf);
}

std::string material_name(int32_t label) { return "material_" + std::to_string(label); }

void number_surfaces(LabelImage& im, Geometry& g) {
  const int width = im.slots + 6;
  im.surface_table.assign(size_t(im.slots) * width, -1);
  auto add = [&](int a, int b, const std::string& name) {
    im.surface_table[size_t(a) * width + b] = g.surfaces();
    g.surface_names.push_back(name);
    g.buffers.ints.push_back(a), g.buffers.ints.push_back(b);
  };
  const int m = im.materials();
  for (int a = 0; a < m; ++a) {
    const std::string na = material_name(im.labels[a]);
    for (int b = a + 1; b < m; ++b) add(a, b, na + "|" + material_name(im.labels[b]));
    if (im.void_slot >= 0) add(a, im.void_slot, na + "|void");
    for (int s = 0; s < 6; ++s) add(a, im.side_region(s), na + "|" + kSideNames[s]);
  }
}

// label_geometry.h's table: per slot a, per region b (a slot or a side), the surface between them.
void append_surface_table(const LabelImage& im, std::vector<int32_t>& ints) {
  for (int a = 0; a < im.slots; ++a)
    for (int b = 0; b < im.slots + 6; ++b) {
      int s = -1;
      if (a < im.materials())
        s = im.surface(a, b);
      else if (b < im.materials())
        s = im.surface(b, a);  // the void's row
      ints.push_back(s);
    }
}

// label_geometry.h's slot lists: per block of HS_LABEL_BLOCK^3 voxels, the slots with a voxel
// within kReach voxels of it, in slot order.
void append_slot_lists(const LabelImage& im, const Voxels& vox, std::vector<int32_t>& ints) {
  constexpr int kReach = 6;  // >= 5: where a slot's field can be non-zero
  int nb[3];
  for (int a = 0; a < 3; ++a) nb[a] = (vox.n[a] + HS_LABEL_BLOCK - 1) / HS_LABEL_BLOCK;
  const int64_t blocks = int64_t(nb[0]) * nb[1] * nb[2];
  std::vector<std::vector<uint8_t>> in_block(static_cast<size_t>(blocks));  // slots in each block
  for (int k = 0; k < vox.n[2]; ++k)
    for (int j = 0; j < vox.n[1]; ++j)
      for (int i = 0; i < vox.n[0]; ++i) {
        const int32_t s = im.slot[vox.at(i, j, k)];
        const int slot = s >= 0 ? s : im.void_slot;
        auto& present =
            in_block[size_t(i / HS_LABEL_BLOCK +
                            nb[0] * (j / HS_LABEL_BLOCK + int64_t(nb[1]) * (k / HS_LABEL_BLOCK)))];
        if (present.empty()) present.assign(size_t(im.slots), 0);
        present[size_t(slot)] = 1;
      }
  const int r = (kReach + HS_LABEL_BLOCK - 1) / HS_LABEL_BLOCK;  // blocks around
  ints.insert(ints.end(), {nb[0], nb[1], nb[2]});
  const size_t first = ints.size();
  ints.resize(first + size_t(blocks) + 1, 0);
  std::vector<uint8_t> near(size_t(im.slots));
  std::vector<int32_t> entries;
  for (int bk = 0; bk < nb[2]; ++bk)
    for (int bj = 0; bj < nb[1]; ++bj)
      for (int bi = 0; bi < nb[0]; ++bi) {
        std::fill(near.begin(), near.end(), 0);
        for (int k = std::max(0, bk - r); k <= std::min(nb[2] - 1, bk + r); ++k)
          for (int j = std::max(0, bj - r); j <= std::min(nb[1] - 1, bj + r); ++j)
            for (int i = std::max(0, bi - r); i <= std::min(nb[0] - 1, bi + r); ++i) {
              const auto& present = in_block[size_t(i + nb[0] * (j + int64_t(nb[1]) * k))];
              for (size_t s = 0; s < present.size(); ++s) near[s] |= present[s];
            }
        std::vector<int32_t> list;
        for (size_t s = 0; s < near.size(); ++s)
          if (near[s]) list.push_back(int32_t(s));
        const size_t b = size_t(bi + nb[0] * (bj + int64_t(nb[1]) * bk));
        ints[first + b + 1] = int32_t(list.size());
        entries.insert(entries.end(), list.begin(), list.end());
      }
  for (size_t b = 0; b < size_t(blocks); ++b) ints[first + b + 1] += ints[first + b];
  ints.insert(ints.end(), entries.begin(), entries.end());
}

}  // namespace

int LabelImage::region_at(const double p[3]) const {
  int q[3];
  for (int a = 0; a < 3; ++a) {
    const double u = std::floor((p[a] - lo[a]) / voxel);
    if (!(u >= 0 && u < n[a])) return kOutside;
    q[a] = int(u);
  }
  return slot[q[0] + int64_t(n[0]) * (q[1] + int64_t(n[1]) * q[2])];
}

std::array<int, 2> interface_regions(const Geometry& g, int surface) {
  const int32_t* pairs = g.buffers.ints.data() + HS_LABEL_HEADER_INTS;
  return {pairs[2 * surface], pairs[2 * surface + 1]};
}

bool between_materials(const Geometry& g, int surface) {
  return interface_regions(g, surface)[1] < g.image->materials();
}

int LabelImage::surface(int material, int region) const {
  const int width = slots + 6;
  if (material < 0 || material >= materials() || region < 0 || region >= width) return -1;
  if (region < materials() && region < material) std::swap(material, region);
  return surface_table[size_t(material) * width + region];
}

namespace {

// Each voxel takes the slot whose field is the largest at its centre (ties: the lower slot), not
// its label: what the fields wash out (a fin or a pocket a voxel thick, a staircase's corner)
// leaves the cells too, so each cell's material lies where the interfaces its nodes project onto
// put it. Kept as labelled if no material voxel would remain. Returns how many voxels changed.
int64_t label_voxels_by_fields(const double* lattices, LabelImage& im) {
  const int64_t nv = int64_t(im.n[0]) * im.n[1] * im.n[2];
  std::vector<int32_t> slot(static_cast<size_t>(nv));
  bool any_material = false;
  int64_t changed = 0;
  for (int64_t c = 0; c < nv; ++c) {
    int best = 0;
    for (int s = 1; s < im.slots; ++s)
      if (lattices[s * nv + c] > lattices[best * nv + c]) best = s;
    slot[c] = best == im.void_slot ? LabelImage::kVoid : best;
    any_material |= slot[c] >= 0;
    changed += slot[c] != im.slot[c];
  }
  if (!any_material) return 0;
  im.slot = std::move(slot);
  return changed;
}

}  // namespace

Geometry image_geometry(const LabelVolume& v, const ImageOptions& o) {
  if (!(o.voxel_size > 0) || !std::isfinite(o.voxel_size))
    throw InputError(v.origin + ": --voxel-size " + std::to_string(o.voxel_size) +
                     ": must be finite and positive");
  for (double c : o.origin)
    if (!std::isfinite(c)) throw InputError(v.origin + ": --origin must be finite");
  auto im = std::make_shared<LabelImage>();
  const Voxels vox{{v.nx, v.ny, v.nz}};
  std::copy(vox.n, vox.n + 3, im->n);
  im->voxel = o.voxel_size;
  for (int a = 0; a < 3; ++a)
    im->lo[a] = o.origin[a], im->hi[a] = o.origin[a] + vox.n[a] * o.voxel_size;

  std::vector<int32_t> value = v.labels;
  for (int32_t& l : value)  // the void as one value, so islands of it merge too
    if (o.has_void && l == o.void_label) l = INT32_MIN;
  const int64_t islands = merge_islands(vox, o.min_island, value);
  for (int32_t& l : value)
    if (l == INT32_MIN) l = o.void_label;
  LabelVolume merged{v.nx, v.ny, v.nz, std::move(value), v.origin};
  im->slot = slots_of_labels(merged, o, im->labels);
  if (im->labels.empty())
    throw InputError(v.origin + ": no material voxel (every voxel is void" +
                     std::string(o.remove.empty() ? "" : " or removed") +
                     (islands ? ", after merging pieces smaller than --min-island " +
                                    std::to_string(o.min_island) + " voxels"
                              : std::string()) +
                     ")");
  const bool any_void = std::count(im->slot.begin(), im->slot.end(), LabelImage::kVoid) > 0;
  im->void_slot = any_void ? im->materials() : -1;
  im->slots = im->materials() + (any_void ? 1 : 0);
  check_lattice_memory(v, im->slots, vox.count());

  Geometry g;
  g.origin = v.origin;
  g.name = v.origin;
  g.lo = im->lo, g.hi = im->hi;
  g.buffers.kind = HS_GEOMETRY_LABELS;
  g.buffers.ints = {vox.n[0], vox.n[1], vox.n[2], im->slots, 0, 0};
  number_surfaces(*im, g);
  g.buffers.ints[4] = g.surfaces();
  append_surface_table(*im, g.buffers.ints);
  g.buffers.ints[5] = int32_t(g.buffers.ints.size());
  append_slot_lists(*im, vox, g.buffers.ints);
  g.buffers.count = g.surfaces();
  auto& r = g.buffers.reals;
  r = {im->lo[0], im->lo[1], im->lo[2], im->hi[0], im->hi[1], im->hi[2], im->voxel};
  std::vector<double> field(vox.count());
  for (int s = 0; s < im->slots; ++s) {
    const int32_t want = s == im->void_slot ? LabelImage::kVoid : s;
    for (int64_t c = 0; c < vox.count(); ++c) field[c] = im->slot[c] == want ? 1.0 : 0.0;
    for (int a = 0; a < 3; ++a) blur_axis(vox, a, field);
    // Blurring moves a curved interface towards its centre of curvature by about the blur's
    // variance times the mean curvature; blurring twice moves it twice as far: 2 B - B(B) (each
    // divided by its slope at the interface, which falls as 1 / sigma) extrapolates that away.
    std::vector<double> twice = field;
    for (int a = 0; a < 3; ++a) blur_axis(vox, a, twice);
    for (int64_t c = 0; c < vox.count(); ++c) field[c] = 2.0 * field[c] - kSqrt2 * twice[c];
    r.insert(r.end(), field.begin(), field.end());
  }
  int64_t material_voxels = 0;
  for (int32_t s : im->slot) material_voxels += s >= 0;
  g.volume = double(material_voxels) * o.voxel_size * o.voxel_size * o.voxel_size;
  const int64_t relabelled = label_voxels_by_fields(r.data() + HS_LABEL_HEADER_REALS, *im);
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "%d materials, %s void, %lld small islands merged, %lld voxels relabelled by the "
                "smoothed fields",
                im->materials(), any_void ? "with" : "no", (long long)islands,
                (long long)relabelled);
  g.report = buf;
  g.image = std::move(im);
  return g;
}

namespace {

// The most common label of voxel (i, j, k)'s neighbourhood (the voxels within `reach` of it along
// each axis) inside the image; a tie keeps the voxel's own where it is among them, else takes the
// smallest.
int32_t majority_label(const LabelVolume& v, const Voxels& vox, int i, int j, int k, int reach) {
  std::map<int32_t, int> count;
  for (int c = std::max(k - reach, 0); c <= std::min(k + reach, v.nz - 1); ++c)
    for (int b = std::max(j - reach, 0); b <= std::min(j + reach, v.ny - 1); ++b)
      for (int a = std::max(i - reach, 0); a <= std::min(i + reach, v.nx - 1); ++a)
        ++count[v.labels[size_t(vox.at(a, b, c))]];
  const int32_t own = v.labels[size_t(vox.at(i, j, k))];
  int32_t best = own;
  for (const auto& [label, n] : count)  // increasing labels: the first of the most common
    if (n > count[best]) best = label;
  return best;
}

}  // namespace

std::vector<VoxelChange> majority_changes(const LabelVolume& v, const ImageOptions& o,
                                          const std::vector<std::array<double, 3>>& points,
                                          int radius, int reach) {
  const Voxels vox{{v.nx, v.ny, v.nz}};
  std::vector<int64_t> near;
  for (const auto& p : points) {
    int at[3];
    bool inside = true;
    for (int a = 0; a < 3; ++a) {
      const double f = std::floor((p[a] - o.origin[a]) / o.voxel_size);
      inside = inside && f >= 0 && f < vox.n[a];
      at[a] = inside ? int(f) : 0;
    }
    if (!inside) continue;
    for (int k = std::max(at[2] - radius, 0); k <= std::min(at[2] + radius, v.nz - 1); ++k)
      for (int j = std::max(at[1] - radius, 0); j <= std::min(at[1] + radius, v.ny - 1); ++j)
        for (int i = std::max(at[0] - radius, 0); i <= std::min(at[0] + radius, v.nx - 1); ++i)
          near.push_back(vox.at(i, j, k));
  }
  std::sort(near.begin(), near.end());
  near.erase(std::unique(near.begin(), near.end()), near.end());
  std::vector<VoxelChange> changes;
  for (int64_t c : near) {
    const int i = int(c % v.nx), j = int(c / v.nx % v.ny), k = int(c / (int64_t(v.nx) * v.ny));
    const int32_t to = majority_label(v, vox, i, j, k, reach);
    if (to != v.labels[size_t(c)]) changes.push_back({c, v.labels[size_t(c)], to});
  }
  // A label all of whose voxels would change keeps them: smoothing a tip must not take a whole
  // material (a rod two voxels thick) out of the mesh.
  std::map<int32_t, int64_t> kept;  // label -> its voxels no change takes
  for (const VoxelChange& c : changes) kept.emplace(c.from, 0);
  for (int32_t l : v.labels) {
    const auto it = kept.find(l);
    if (it != kept.end()) ++it->second;
  }
  for (const VoxelChange& c : changes) --kept[c.from];
  changes.erase(std::remove_if(changes.begin(), changes.end(),
                               [&](const VoxelChange& c) { return kept[c.from] == 0; }),
                changes.end());
  return changes;
}

void apply_changes(const std::vector<VoxelChange>& changes, bool undo, LabelVolume& v) {
  for (const VoxelChange& c : changes) v.labels[size_t(c.voxel)] = undo ? c.from : c.to;
}

}  // namespace hexsmooth
