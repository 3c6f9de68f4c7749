// Cleaning, edges and orientation of a triangle surface (TriangleSurface's first stages).
#include <algorithm>
#include <cmath>
#include <numeric>

#include "geometry/triangle_parts.hpp"

namespace hexsmooth::tri {
namespace {

void cross(const double a[3], const double b[3], const double c[3], double n[3]) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  n[0] = u[1] * v[2] - u[2] * v[1];
  n[1] = u[2] * v[0] - u[0] * v[2];
  n[2] = u[0] * v[1] - u[1] * v[0];
}

bool is_degenerate(const Soup& s, const Tri& t) {
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  double n[3];
  cross(s.v(t[0]), s.v(t[1]), s.v(t[2]), n);
  return n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0;
}

Tri sorted(Tri t) {
  std::sort(t.begin(), t.end());
  return t;
}

// Edge k of triangle t runs from vertex k to vertex k + 1: whether that is lo -> hi.
bool runs_forward(const Tri& t, int k, const Edge& e) { return t[k] == e.lo; }

int edge_slot(const Tri& t, const Edge& e) {
  for (int k = 0; k < 3; ++k)
    if (std::min(t[k], t[(k + 1) % 3]) == e.lo && std::max(t[k], t[(k + 1) % 3]) == e.hi) return k;
  return -1;
}

// Triangles joined across manifold edges (two triangles), and for each pair whether they run the
// shared edge the same way (so one of them is flipped relative to the other).
struct Components {
  std::vector<int> of;     // per triangle
  std::vector<char> flip;  // per triangle: to agree with its component's first triangle
  int count = 0;
};

Components connect(const Soup& s, const EdgeTable& e) {
  const int n = static_cast<int>(s.tris.size());
  Components c;
  c.of.assign(n, -1);
  c.flip.assign(n, 0);
  std::vector<int> queue;
  for (int seed = 0; seed < n; ++seed) {
    if (c.of[seed] >= 0) continue;
    c.of[seed] = c.count;
    queue.assign(1, seed);
    for (size_t head = 0; head < queue.size(); ++head) {
      const int t = queue[head];
      for (int k = 0; k < 3; ++k) {
        const Edge& ed = e.edges[e.tri_edges[t][k]];
        if (ed.count != 2) continue;
        const int u = ed.t0 == t ? ed.t1 : ed.t0;
        if (c.of[u] >= 0) continue;
        const bool same_way =
            runs_forward(s.tris[t], k, ed) == runs_forward(s.tris[u], edge_slot(s.tris[u], ed), ed);
        c.of[u] = c.count;
        c.flip[u] = static_cast<char>(c.flip[t] ^ same_way);
        queue.push_back(u);
      }
    }
    ++c.count;
  }
  return c;
}

// Signed volume of tetrahedra from `centre` over the triangles of one component, in id order.
double signed_volume(const Soup& s, const std::vector<int>& tris, const double centre[3]) {
  double v = 0.0;
  for (int t : tris) {
    double a[3], b[3], c[3];
    for (int i = 0; i < 3; ++i) {
      a[i] = s.v(s.tris[t][0])[i] - centre[i];
      b[i] = s.v(s.tris[t][1])[i] - centre[i];
      c[i] = s.v(s.tris[t][2])[i] - centre[i];
    }
    v += a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return v / 6.0;
}

struct Box {
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  void add(const double* p) {
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  }
  bool inside(const Box& o) const {
    for (int a = 0; a < 3; ++a)
      if (lo[a] < o.lo[a] || hi[a] > o.hi[a]) return false;
    return true;
  }
};

// Cavities: a shell inside an odd number of other shells bounds empty space, so it faces inward.
// Only shells whose box lies in another's are tested (winding number of one of its vertices over
// the other shell's triangles), which keeps the common case (one shell, or side by side) free.
std::vector<char> cavities(const Soup& s, const std::vector<std::vector<int>>& shells) {
  const int n = static_cast<int>(shells.size());
  std::vector<Box> box(n);
  for (int c = 0; c < n; ++c)
    for (int t : shells[c])
      for (int k = 0; k < 3; ++k) box[c].add(s.v(s.tris[t][k]));
  std::vector<char> cavity(n, 0);
  for (int c = 0; c < n; ++c) {
    const double* p = s.v(s.tris[shells[c][0]][0]);
    int around = 0;
    for (int o = 0; o < n; ++o) {
      if (o == c || !box[c].inside(box[o]) || shells[o].size() < 4) continue;
      double w = 0.0;
      for (int t : shells[o])
        w += solid_angle(p, s.v(s.tris[t][0]), s.v(s.tris[t][1]), s.v(s.tris[t][2]));
      around += w / (4.0 * M_PI) > 0.5;
    }
    cavity[c] = around % 2;
  }
  return cavity;
}

void flip_triangle(Tri& t) { std::swap(t[1], t[2]); }

}  // namespace

void unit_normal(const Soup& s, int t, double n[3]) {
  cross(s.v(s.tris[t][0]), s.v(s.tris[t][1]), s.v(s.tris[t][2]), n);
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (int a = 0; a < 3; ++a) n[a] /= len;  // degenerate triangles were dropped
}

Soup clean_triangles(const IndexedTriangles& in, SurfaceReport& report) {
  Soup s;
  s.xyz = in.vertices;
  const int n = in.triangle_count();
  report.input_triangles = n;
  std::vector<Tri> kept;
  kept.reserve(n);
  for (int t = 0; t < n; ++t) {
    const Tri tri = {in.triangles[3 * t], in.triangles[3 * t + 1], in.triangles[3 * t + 2]};
    if (is_degenerate(s, tri))
      ++report.degenerate;
    else
      kept.push_back(tri);
  }
  // Duplicates: the same vertex set as an earlier triangle; the earliest stays.
  std::vector<int> order(kept.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<Tri> keys(kept.size());
  for (size_t t = 0; t < kept.size(); ++t) keys[t] = sorted(kept[t]);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return keys[a] != keys[b] ? keys[a] < keys[b] : a < b; });
  std::vector<char> dup(kept.size(), 0);
  for (size_t i = 1; i < order.size(); ++i)
    if (keys[order[i]] == keys[order[i - 1]]) dup[order[i]] = 1, ++report.duplicate;
  for (size_t t = 0; t < kept.size(); ++t)
    if (!dup[t]) s.tris.push_back(kept[t]);
  report.triangles = static_cast<int>(s.tris.size());
  return s;
}

EdgeTable build_edges(const Soup& s) {
  struct Half {
    int lo, hi, tri, slot;
  };
  const int n = static_cast<int>(s.tris.size());
  std::vector<Half> half;
  half.reserve(3 * static_cast<size_t>(n));
  for (int t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = s.tris[t][k], b = s.tris[t][(k + 1) % 3];
      half.push_back({std::min(a, b), std::max(a, b), t, k});
    }
  std::sort(half.begin(), half.end(), [](const Half& x, const Half& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.tri < y.tri;
  });
  EdgeTable e;
  e.tri_edges.assign(n, Tri{-1, -1, -1});
  for (size_t i = 0; i < half.size(); ++i) {
    if (i == 0 || half[i].lo != half[i - 1].lo || half[i].hi != half[i - 1].hi)
      e.edges.push_back({half[i].lo, half[i].hi, 0, half[i].tri, -1});
    Edge& ed = e.edges.back();
    if (ed.count == 1) ed.t1 = half[i].tri;
    ++ed.count;
    e.tri_edges[half[i].tri][half[i].slot] = static_cast<int>(e.edges.size() - 1);
  }
  return e;
}

void orient_outward(Soup& s, const EdgeTable& e, SurfaceReport& report) {
  for (const Edge& ed : e.edges) {
    report.open_edges += ed.count == 1;
    report.nonmanifold_edges += ed.count > 2;
  }
  const Components c = connect(s, e);
  report.components = c.count;
  std::vector<std::vector<int>> shells(c.count);
  for (int t = 0; t < static_cast<int>(s.tris.size()); ++t) shells[c.of[t]].push_back(t);
  // The minority of each shell is the flipped part.
  std::vector<char> turned(c.count, 0);  // the shell's majority was turned over
  for (int k = 0; k < c.count; ++k) {
    int flipped = 0;
    for (int t : shells[k]) flipped += c.flip[t];
    const bool invert = 2 * flipped > static_cast<int>(shells[k].size());
    report.flipped += invert ? static_cast<int>(shells[k].size()) - flipped : flipped;
    for (int t : shells[k])
      if (c.flip[t] != invert) flip_triangle(s.tris[t]);
  }
  Box all;
  for (const Tri& t : s.tris)
    for (int k = 0; k < 3; ++k) all.add(s.v(t[k]));
  const double centre[3] = {0.5 * (all.lo[0] + all.hi[0]), 0.5 * (all.lo[1] + all.hi[1]),
                            0.5 * (all.lo[2] + all.hi[2])};
  for (int k = 0; k < c.count; ++k)
    if (signed_volume(s, shells[k], centre) < 0.0) {
      for (int t : shells[k]) flip_triangle(s.tris[t]);
      turned[k] ^= 1;
    }
  const std::vector<char> cavity = cavities(s, shells);
  report.volume = 0.0;
  for (int k = 0; k < c.count; ++k) {
    if (cavity[k]) {
      for (int t : shells[k]) flip_triangle(s.tris[t]);
      turned[k] ^= 1;
    }
    report.inverted_components += turned[k];
    report.volume += signed_volume(s, shells[k], centre);
  }
  report.area = 0.0;
  for (const Tri& t : s.tris) {
    double n[3];
    cross(s.v(t[0]), s.v(t[1]), s.v(t[2]), n);
    report.area += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  }
}

}  // namespace hexsmooth::tri
