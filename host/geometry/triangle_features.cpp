// Features of a triangle surface: sharp edges by dihedral angle, the patches they bound, the
// curves between two patches and the vertices where curves meet or end.
//
// Noise is filtered by topology, not by length: a sharp edge with the same patch on both sides
// (a lone facet edge of a coarse scan, a crease that fades out) separates nothing and is no
// feature; a patch of negligible area (a spike) joins its neighbour. What is left is where two
// different surfaces meet, which is what the mesher's curves are.
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "geometry/triangle_parts.hpp"

namespace hexsmooth::tri {
namespace {

double length(const Soup& s, const Edge& e) {
  const double* a = s.v(e.lo);
  const double* b = s.v(e.hi);
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

double area(const Soup& s, int t) {
  const double *a = s.v(s.tris[t][0]), *b = s.v(s.tris[t][1]), *c = s.v(s.tris[t][2]);
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                       u[0] * v[1] - u[1] * v[0]};
  return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

std::vector<char> sharp_edges(const Soup& s, const EdgeTable& e, double angle_deg) {
  const double cos_limit = std::cos(angle_deg * M_PI / 180.0);
  std::vector<char> sharp(e.edges.size(), 0);
  for (size_t i = 0; i < e.edges.size(); ++i) {
    const Edge& ed = e.edges[i];
    if (ed.count != 2) continue;
    double a[3], b[3];
    unit_normal(s, ed.t0, a);
    unit_normal(s, ed.t1, b);
    sharp[i] = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] < cos_limit;
  }
  return sharp;
}

// Components of triangles across manifold edges that are not sharp, numbered from the smallest
// triangle id up. Open and non-manifold edges bound patches too.
std::vector<int> flood_patches(const EdgeTable& e, const std::vector<char>& sharp, int* count) {
  const int n = static_cast<int>(e.tri_edges.size());
  std::vector<int> patch(n, -1), queue;
  *count = 0;
  for (int seed = 0; seed < n; ++seed) {
    if (patch[seed] >= 0) continue;
    patch[seed] = *count;
    queue.assign(1, seed);
    for (size_t head = 0; head < queue.size(); ++head)
      for (int id : e.tri_edges[queue[head]]) {
        const Edge& ed = e.edges[id];
        if (ed.count != 2 || sharp[id]) continue;
        const int u = ed.t0 == queue[head] ? ed.t1 : ed.t0;
        if (patch[u] < 0) patch[u] = *count, queue.push_back(u);
      }
    ++*count;
  }
  return patch;
}

// Patches below the area limit join the neighbour with the longest shared boundary (the smaller
// id on a tie), in id order; then the patches are renumbered by their smallest triangle.
void merge_small_patches(const Soup& s, const EdgeTable& e, double min_area,
                         std::vector<int>& patch, int* count) {
  std::vector<double> patch_area(*count, 0.0);
  for (size_t t = 0; t < patch.size(); ++t) patch_area[patch[t]] += area(s, static_cast<int>(t));
  std::vector<int> parent(*count);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int p) {
    while (parent[p] != p) p = parent[p];
    return p;
  };
  std::vector<std::vector<int>> members(*count);
  for (size_t t = 0; t < patch.size(); ++t) members[patch[t]].push_back(static_cast<int>(t));
  for (int p = 0; p < *count; ++p) {
    if (patch_area[p] >= min_area || root(p) != p) continue;
    std::map<int, double> shared;  // neighbour root -> boundary length
    for (int t : members[p])
      for (int id : e.tri_edges[t]) {
        const Edge& ed = e.edges[id];
        if (ed.count != 2) continue;
        const int q = root(patch[ed.t0 == t ? ed.t1 : ed.t0]);
        if (q != p) shared[q] += length(s, ed);
      }
    int best = -1;
    for (const auto& [q, len] : shared)
      if (best < 0 || len > shared[best]) best = q;
    if (best >= 0) parent[p] = best, patch_area[best] += patch_area[p];
  }
  std::vector<int> renumber(*count, -1);
  int next = 0;
  for (int& p : patch) {
    const int r = root(p);
    if (renumber[r] < 0) renumber[r] = next++;
    p = renumber[r];
  }
  *count = next;
}

// The edges of one curve chained into segments: from every vertex where the chain cannot go on
// (not two edges), then the closed loops, each from its smallest edge; smallest ids first.
std::vector<std::array<int, 2>> chain(const EdgeTable& e, const std::vector<int>& edge_ids) {
  std::map<int, std::vector<int>> at;  // vertex -> its edges in this curve, increasing
  for (int id : edge_ids) at[e.edges[id].lo].push_back(id), at[e.edges[id].hi].push_back(id);
  std::map<int, char> used;
  std::vector<std::array<int, 2>> segments;
  auto walk = [&](int v, int id) {
    while (!used[id]) {
      used[id] = 1;
      const int w = e.edges[id].lo == v ? e.edges[id].hi : e.edges[id].lo;
      segments.push_back({v, w});
      const std::vector<int>& next = at[w];
      if (next.size() != 2) return;
      id = next[0] == id ? next[1] : next[0];
      v = w;
    }
  };
  for (const auto& [v, ids] : at)
    if (ids.size() != 2)
      for (int id : ids) walk(v, id);
  for (int id : edge_ids) walk(e.edges[id].lo, id);
  return segments;
}

std::vector<FeatureCurve> curves_between_patches(const EdgeTable& e, const std::vector<int>& patch,
                                                 SurfaceReport& report) {
  std::map<std::pair<int, int>, std::vector<int>> by_pair;
  for (size_t i = 0; i < e.edges.size(); ++i) {
    const Edge& ed = e.edges[i];
    if (ed.count != 2 || patch[ed.t0] == patch[ed.t1]) continue;
    const int a = patch[ed.t0], b = patch[ed.t1];
    by_pair[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(i));
    ++report.feature_edges;
  }
  std::vector<FeatureCurve> curves;
  for (const auto& [key, ids] : by_pair) curves.push_back({key.first, key.second, chain(e, ids)});
  return curves;
}

// Vertices where three or more patches meet, or where a curve ends or branches.
std::vector<FeatureVertex> feature_vertices(const Soup& s, const std::vector<int>& patch,
                                            const std::vector<FeatureCurve>& curves) {
  std::map<int, std::vector<int>> patches_at;  // vertex on a curve -> patches around it
  std::map<std::pair<int, int>, int> degree;   // (curve, vertex) -> segments
  for (size_t c = 0; c < curves.size(); ++c)
    for (const auto& seg : curves[c].segments)
      for (int v : seg) patches_at[v], ++degree[{static_cast<int>(c), v}];
  for (size_t t = 0; t < s.tris.size(); ++t)
    for (int v : s.tris[t]) {
      auto it = patches_at.find(v);
      if (it != patches_at.end()) it->second.push_back(patch[t]);
    }
  std::map<int, char> ends;
  for (const auto& [cv, d] : degree)
    if (d != 2) ends[cv.second] = 1;
  std::vector<FeatureVertex> out;
  for (auto& [v, ps] : patches_at) {
    std::sort(ps.begin(), ps.end());
    ps.erase(std::unique(ps.begin(), ps.end()), ps.end());
    if (ps.size() >= 3 || ends.count(v)) out.push_back({v, ps});
  }
  return out;
}

}  // namespace

Features find_features(const Soup& s, const EdgeTable& e, const TriangleSurfaceOptions& opt,
                       SurfaceReport& report) {
  const std::vector<char> sharp = sharp_edges(s, e, opt.feature_angle);
  report.sharp_edges = static_cast<int>(std::count(sharp.begin(), sharp.end(), 1));
  Features f;
  int count = 0;
  f.patch = flood_patches(e, sharp, &count);
  merge_small_patches(s, e, opt.min_patch_area_fraction * report.area, f.patch, &count);
  f.curves = curves_between_patches(e, f.patch, report);
  f.vertices = feature_vertices(s, f.patch, f.curves);
  report.patches = count;
  report.curves = static_cast<int>(f.curves.size());
  report.feature_vertices = static_cast<int>(f.vertices.size());
  return f;
}

}  // namespace hexsmooth::tri
