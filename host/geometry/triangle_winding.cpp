// Generalized winding number (Jacobson et al. 2013) through the hierarchy, in the manner of the
// fast winding numbers of Barill et al. 2018. For each node of the all-triangle tree, seen from p:
//   - p outside its box and a short cap: exact. The solid angle of the node's triangles equals
//     that of any surface with the same boundary inside the box, here the fan ("cap") from one
//     boundary vertex over the boundary edges. A closed surface's root cap is empty, so points
//     outside the whole box cost nothing.
//   - p farther than kFar radii from the node's centroid: the first-order far-field expansion of
//     the solid angle (area vector and first moment), whose error falls as (radius/distance)^2.
//   - otherwise the children, or a leaf's triangles exactly.
// The points near the surface, which decide inside and outside there, always see their nearby
// triangles exactly; one evaluation costs O(log n) nodes.
#include <algorithm>
#include <cmath>

#include "geometry/triangle_parts.hpp"

namespace hexsmooth::tri {
namespace {

constexpr int kMaxCapEdges = 32;  // longer boundaries are not carried up to the parent
// Longer caps are not kept: their exact solid angles cost more than the children's expansions
// (at 32, gears.stl's generation evaluated 1,900 cap triangles per point; at 8 none of its
// points' signs changed and it took 4.4 s instead of 7.3).
constexpr int kMaxCapUse = 8;
constexpr double kFar = 2.0;      // Barill et al.'s beta

struct SignedEdge {
  int lo, hi, count;  // lo -> hi count times (count < 0: hi -> lo)
  bool operator<(const SignedEdge& o) const { return lo != o.lo ? lo < o.lo : hi < o.hi; }
};

// Sums the counts of equal edges of a sorted list and drops the ones that cancel.
std::vector<SignedEdge> combine(const std::vector<SignedEdge>& v) {
  std::vector<SignedEdge> out;
  for (const SignedEdge& e : v) {
    if (!out.empty() && out.back().lo == e.lo && out.back().hi == e.hi)
      out.back().count += e.count;
    else
      out.push_back(e);
    if (out.back().count == 0) out.pop_back();
  }
  return out;
}

// The node's expansion from its triangles (a leaf) or its children's.
using Far = std::array<double, 16>;  // N 0..2, c 3..5, M 6..14 (row-major), radius 15

// Also its triangles' total area, the weight of its centroid.
Far leaf_far(const Soup& s, const Bvh& bvh, const std::array<int, 4>& n, double* weight_out) {
  Far f{};
  double weight = 0.0;
  std::vector<std::array<double, 6>> parts;  // area vector, centroid
  for (int i = n[2]; i < n[2] + n[3]; ++i) {
    const Tri& t = s.tris[bvh.items[i]];
    const double *a = s.v(t[0]), *b = s.v(t[1]), *c = s.v(t[2]);
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    std::array<double, 6> p = {0.5 * (u[1] * v[2] - u[2] * v[1]), 0.5 * (u[2] * v[0] - u[0] * v[2]),
                               0.5 * (u[0] * v[1] - u[1] * v[0]), (a[0] + b[0] + c[0]) / 3.0,
                               (a[1] + b[1] + c[1]) / 3.0,        (a[2] + b[2] + c[2]) / 3.0};
    const double area = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (int k = 0; k < 3; ++k) f[k] += p[k], f[3 + k] += area * p[3 + k];
    weight += area;
    parts.push_back(p);
  }
  for (int k = 0; k < 3; ++k) f[3 + k] /= weight;
  *weight_out = weight;
  for (const auto& p : parts)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) f[6 + 3 * i + j] += p[i] * (p[3 + j] - f[3 + j]);
  return f;
}

Far merge_far(const Far& l, const Far& r, double wl, double wr) {
  Far f{};
  for (int k = 0; k < 3; ++k)
    f[k] = l[k] + r[k], f[3 + k] = (wl * l[3 + k] + wr * r[3 + k]) / (wl + wr);
  for (int i = 0; i < 3; ++i)  // moments moved to the new centroid
    for (int j = 0; j < 3; ++j)
      f[6 + 3 * i + j] = l[6 + 3 * i + j] + l[i] * (l[3 + j] - f[3 + j]) + r[6 + 3 * i + j] +
                         r[i] * (r[3 + j] - f[3 + j]);
  return f;
}

// Radius of a ball around the centroid holding the box (its farthest corner).
double radius(const Far& f, const std::array<double, 6>& box) {
  double r2 = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double d = std::max(std::fabs(box[a] - f[3 + a]), std::fabs(box[3 + a] - f[3 + a]));
    r2 += d * d;
  }
  return std::sqrt(r2);
}

// The solid angle of a node seen from p by its expansion: N . F(c) + J(c) : M, with
// F(x) = (x - p) / |x - p|^3 and its Jacobian J = I / |r|^3 - 3 r r^T / |r|^5.
double far_solid_angle(const Far& f, const double p[3]) {
  const double r[3] = {f[3] - p[0], f[4] - p[1], f[5] - p[2]};
  const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  const double inv3 = 1.0 / (r2 * std::sqrt(r2)), inv5 = inv3 / r2;
  double rMr = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rMr += r[i] * f[6 + 3 * i + j] * r[j];
  const double trace = f[6] + f[10] + f[14];
  return (f[0] * r[0] + f[1] * r[1] + f[2] * r[2]) * inv3 + trace * inv3 - 3.0 * rMr * inv5;
}

std::vector<SignedEdge> leaf_boundary(const Soup& s, const Bvh& bvh, const std::array<int, 4>& n) {
  std::vector<SignedEdge> v;
  for (int i = n[2]; i < n[2] + n[3]; ++i) {
    const Tri& t = s.tris[bvh.items[i]];
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      v.push_back(a < b ? SignedEdge{a, b, 1} : SignedEdge{b, a, -1});
    }
  }
  std::sort(v.begin(), v.end());
  return combine(v);
}

bool outside(const std::array<double, 6>& box, const double p[3]) {
  for (int a = 0; a < 3; ++a)
    if (p[a] < box[a] || p[a] > box[3 + a]) return true;
  return false;
}

// Keeps a node's cap when it is short; long boundaries are not carried up (a parent's boundary
// is within its children's, so a long child makes the parent's unknown: no cap there either).
void keep_cap(const std::vector<SignedEdge>& boundary, int node, WindingTree& w) {
  int64_t edges = 0;
  for (const SignedEdge& e : boundary) edges += std::abs(e.count);
  if (edges > kMaxCapUse) return;
  w.cap_first[node] = static_cast<int>(w.cap_edges.size());
  w.cap_size[node] = static_cast<int>(edges);
  for (const SignedEdge& e : boundary)
    for (int k = 0; k < std::abs(e.count); ++k)
      w.cap_edges.push_back(e.count > 0 ? std::array<int, 2>{e.lo, e.hi}
                                        : std::array<int, 2>{e.hi, e.lo});
}

}  // namespace

double solid_angle(const double p[3], const double* a, const double* b, const double* c) {
  double A[3], B[3], C[3];
  for (int i = 0; i < 3; ++i) A[i] = a[i] - p[i], B[i] = b[i] - p[i], C[i] = c[i] - p[i];
  const double la = std::sqrt(A[0] * A[0] + A[1] * A[1] + A[2] * A[2]);
  const double lb = std::sqrt(B[0] * B[0] + B[1] * B[1] + B[2] * B[2]);
  const double lc = std::sqrt(C[0] * C[0] + C[1] * C[1] + C[2] * C[2]);
  const double det = A[0] * (B[1] * C[2] - B[2] * C[1]) + A[1] * (B[2] * C[0] - B[0] * C[2]) +
                     A[2] * (B[0] * C[1] - B[1] * C[0]);
  const double ab = A[0] * B[0] + A[1] * B[1] + A[2] * B[2];
  const double ac = A[0] * C[0] + A[1] * C[1] + A[2] * C[2];
  const double bc = B[0] * C[0] + B[1] * C[1] + B[2] * C[2];
  return 2.0 * std::atan2(det, la * lb * lc + ab * lc + ac * lb + bc * la);
}

WindingTree build_winding_tree(const Soup& s, const Bvh& bvh) {
  const int end = bvh.tree0_nodes;
  WindingTree w;
  w.cap_first.assign(end, -1);
  w.cap_size.assign(end, 0);
  w.far.assign(end, Far{});
  std::vector<double> area(end, 0.0);
  std::vector<std::vector<SignedEdge>> boundary(end);
  std::vector<char> known(end, 0);  // boundary computed (short enough to carry)
  // Children have larger indices than their parent: from the back, they are done first.
  for (int node = end - 1; node >= 0; --node) {
    const std::array<int, 4>& n = bvh.nodes[node];
    if (n[3] > 0) {
      w.far[node] = leaf_far(s, bvh, n, &area[node]);
      boundary[node] = leaf_boundary(s, bvh, n);
      known[node] = 1;
    } else {
      w.far[node] = merge_far(w.far[n[0]], w.far[n[1]], area[n[0]], area[n[1]]);
      area[node] = area[n[0]] + area[n[1]];
      if (known[n[0]] && known[n[1]]) {
        std::vector<SignedEdge> both;
        std::merge(boundary[n[0]].begin(), boundary[n[0]].end(), boundary[n[1]].begin(),
                   boundary[n[1]].end(), std::back_inserter(both));
        boundary[node] = combine(both);
        known[node] = boundary[node].size() <= 4 * kMaxCapEdges;
        if (!known[node]) boundary[node].clear();
      }
      for (int c : {n[0], n[1]}) boundary[c].clear(), boundary[c].shrink_to_fit();
      if (known[node]) keep_cap(boundary[node], node, w);
    }
    w.far[node][15] = radius(w.far[node], bvh.boxes[node]);
  }
  return w;
}

double winding_number(const Soup& s, const Bvh& bvh, const WindingTree& w, const double p[3]) {
  if (bvh.roots.empty() || bvh.roots[0] < 0) return 0.0;
  double angle = 0.0;
  std::vector<int> stack = {bvh.roots[0]};
  while (!stack.empty()) {
    const int node = stack.back();
    stack.pop_back();
    const std::array<int, 4>& n = bvh.nodes[node];
    const Far& f = w.far[node];
    const double d2 = (p[0] - f[3]) * (p[0] - f[3]) + (p[1] - f[4]) * (p[1] - f[4]) +
                      (p[2] - f[5]) * (p[2] - f[5]);
    if (w.cap_size[node] == 0 && w.cap_first[node] >= 0 && outside(bvh.boxes[node], p)) {
      continue;  // a closed piece: no solid angle from outside its box
    } else if (d2 > kFar * kFar * f[15] * f[15]) {
      angle += far_solid_angle(f, p);
    } else if (w.cap_first[node] >= 0 && (n[3] == 0 || w.cap_size[node] < n[3]) &&
               outside(bvh.boxes[node], p)) {  // a leaf's own triangles where they are fewer
      const std::array<int, 2>* cap = w.cap_edges.data() + w.cap_first[node];
      for (int i = 0; i < w.cap_size[node]; ++i)
        angle += solid_angle(p, s.v(cap[0][0]), s.v(cap[i][0]), s.v(cap[i][1]));
    } else if (n[3] > 0) {
      for (int i = n[2]; i < n[2] + n[3]; ++i) {
        const Tri& t = s.tris[bvh.items[i]];
        angle += solid_angle(p, s.v(t[0]), s.v(t[1]), s.v(t[2]));
      }
    } else {
      stack.push_back(n[1]);
      stack.push_back(n[0]);
    }
  }
  return angle / (4.0 * M_PI);
}

}  // namespace hexsmooth::tri
