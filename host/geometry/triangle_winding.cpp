// Generalized winding number (Jacobson et al. 2013) through the hierarchy, exactly: the solid
// angle of a node's triangles seen from a point outside its box equals that of any surface with
// the same boundary inside the box, here the fan ("cap") from one boundary vertex over the
// node's boundary edges. For a closed surface the root's cap is empty, so points outside the
// whole box cost nothing; near the surface a point pays for O(log n) caps of O(sqrt n) edges.
// Caps are kept only where they are much shorter than the node's triangle list.
#include <algorithm>
#include <cmath>

#include "geometry/triangle_parts.hpp"

namespace hexsmooth::tri {
namespace {

struct SignedEdge {
  int lo, hi, count;  // lo -> hi count times (count < 0: hi -> lo)
  bool operator<(const SignedEdge& o) const { return lo != o.lo ? lo < o.lo : hi < o.hi; }
};

// Sums the counts of equal edges of a sorted list and drops the ones that cancel.
std::vector<SignedEdge> combine(std::vector<SignedEdge> v) {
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
  return combine(std::move(v));
}

bool outside(const std::array<double, 6>& box, const double p[3]) {
  for (int a = 0; a < 3; ++a)
    if (p[a] < box[a] || p[a] > box[3 + a]) return true;
  return false;
}

int tree0_end(const Bvh& bvh) {
  return bvh.roots.size() > 1 && bvh.roots[1] >= 0 ? bvh.roots[1]
                                                   : static_cast<int>(bvh.nodes.size());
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

WindingCaps build_winding_caps(const Soup& s, const Bvh& bvh) {
  const int end = tree0_end(bvh);
  WindingCaps caps;
  caps.first.assign(end, -1);
  caps.size.assign(end, 0);
  std::vector<std::vector<SignedEdge>> boundary(end);
  std::vector<int> triangles(end, 0);
  // Children have larger indices than their parent: from the back, they are done first.
  for (int node = end - 1; node >= 0; --node) {
    const std::array<int, 4>& n = bvh.nodes[node];
    if (n[3] > 0) {
      boundary[node] = leaf_boundary(s, bvh, n);
      triangles[node] = n[3];
    } else {
      std::vector<SignedEdge> both;
      std::merge(boundary[n[0]].begin(), boundary[n[0]].end(), boundary[n[1]].begin(),
                 boundary[n[1]].end(), std::back_inserter(both));
      boundary[n[0]].clear(), boundary[n[0]].shrink_to_fit();
      boundary[n[1]].clear(), boundary[n[1]].shrink_to_fit();
      boundary[node] = combine(std::move(both));
      triangles[node] = triangles[n[0]] + triangles[n[1]];
    }
    int64_t edges = 0;
    for (const SignedEdge& e : boundary[node]) edges += std::abs(e.count);
    if (n[3] > 0 || 4 * edges > triangles[node]) continue;  // the triangles are as cheap
    caps.first[node] = static_cast<int>(caps.edges.size());
    caps.size[node] = static_cast<int>(edges);
    for (const SignedEdge& e : boundary[node])
      for (int k = 0; k < std::abs(e.count); ++k)
        caps.edges.push_back(e.count > 0 ? std::array<int, 2>{e.lo, e.hi}
                                         : std::array<int, 2>{e.hi, e.lo});
  }
  return caps;
}

double winding_number(const Soup& s, const Bvh& bvh, const WindingCaps& caps, const double p[3]) {
  if (bvh.roots.empty() || bvh.roots[0] < 0) return 0.0;
  double angle = 0.0;
  std::vector<int> stack = {bvh.roots[0]};
  while (!stack.empty()) {
    const int node = stack.back();
    stack.pop_back();
    const std::array<int, 4>& n = bvh.nodes[node];
    if (caps.first[node] >= 0 && outside(bvh.boxes[node], p)) {
      if (caps.size[node] == 0) continue;
      const std::array<int, 2>* cap = &caps.edges[caps.first[node]];
      const double* apex = s.v(cap[0][0]);
      for (int i = 0; i < caps.size[node]; ++i)
        angle += solid_angle(p, apex, s.v(cap[i][0]), s.v(cap[i][1]));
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
