// The bounding-volume hierarchies of a triangle surface and the flat buffers the device reads.
//
// Build: top down, each node's triangles split at the median of their centroids along the longest
// axis of the centroids' box (ties by triangle id, so the split is one set whatever the sort
// does), leaves of at most kLeafSize triangles in increasing id. A median split halves the count
// at every level, so the depth is about log2(n / kLeafSize): far below HS_TRI_STACK, which is
// still checked.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "geometry/triangle_parts.hpp"

extern "C" {
#include "common/triangle_geometry.h"
}

namespace hexsmooth::tri {
namespace {

constexpr int kLeafSize = 4;

struct Pending {
  int node, begin, end, depth;
};

std::array<double, 6> empty_box() {
  return {HUGE_VAL, HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
}

void add_point(std::array<double, 6>& box, const double* p) {
  for (int a = 0; a < 3; ++a)
    box[a] = std::min(box[a], p[a]), box[3 + a] = std::max(box[3 + a], p[a]);
}

int longest_axis(const std::array<double, 6>& box) {
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (box[3 + a] - box[a] > box[3 + axis] - box[axis]) axis = a;
  return axis;
}

int new_node(Bvh& bvh) {
  bvh.nodes.push_back({-1, -1, 0, 0});
  bvh.boxes.push_back(empty_box());
  return static_cast<int>(bvh.nodes.size() - 1);
}

// A triangle being sorted into the tree: its centroid (times 3: only the order matters) beside
// its id, so the splits move contiguous records.
struct Item {
  double c[3];
  int id;
};

// Leaf boxes from their triangles; an inner node's box is its children's, children coming after
// their parent in the node array.
void fill_boxes(const Soup& s, int root, double pad, Bvh& bvh) {
  for (int node = static_cast<int>(bvh.nodes.size()) - 1; node >= root; --node) {
    const std::array<int, 4>& n = bvh.nodes[node];
    std::array<double, 6>& box = bvh.boxes[node];
    if (n[3] > 0) {
      for (int i = n[2]; i < n[2] + n[3]; ++i)
        for (int k = 0; k < 3; ++k) add_point(box, s.v(s.tris[bvh.items[i]][k]));
      for (int a = 0; a < 3; ++a) box[a] -= pad, box[3 + a] += pad;
      continue;
    }
    for (int child : {n[0], n[1]})
      for (int a = 0; a < 3; ++a) {
        box[a] = std::min(box[a], bvh.boxes[child][a]);
        box[3 + a] = std::max(box[3 + a], bvh.boxes[child][3 + a]);
      }
  }
}

// Adds the tree over `tris` (triangle ids) to bvh; returns its root (-1: no triangles).
int add_tree(const Soup& s, const std::vector<double>& centre, const std::vector<int>& tris,
             double pad, Bvh& bvh) {
  if (tris.empty()) return -1;
  std::vector<Item> items(tris.size());
  for (size_t i = 0; i < tris.size(); ++i) {
    const double* c = &centre[3 * static_cast<size_t>(tris[i])];
    items[i] = {{c[0], c[1], c[2]}, tris[i]};
  }
  const int root = new_node(bvh);
  std::vector<Pending> todo = {{root, 0, static_cast<int>(tris.size()), 0}};
  while (!todo.empty()) {
    const Pending job = todo.back();
    todo.pop_back();
    bvh.depth = std::max(bvh.depth, job.depth);
    if (job.end - job.begin <= kLeafSize) {
      bvh.nodes[job.node] = {-1, -1, static_cast<int>(bvh.items.size()), job.end - job.begin};
      const size_t first = bvh.items.size();
      for (int i = job.begin; i < job.end; ++i) bvh.items.push_back(items[i].id);
      std::sort(bvh.items.begin() + first, bvh.items.end());
      continue;
    }
    std::array<double, 6> centres = empty_box();
    for (int i = job.begin; i < job.end; ++i) add_point(centres, items[i].c);
    const int axis = longest_axis(centres);
    const int mid = job.begin + (job.end - job.begin) / 2;
    std::nth_element(items.begin() + job.begin, items.begin() + mid, items.begin() + job.end,
                     [axis](const Item& a, const Item& b) {
                       return a.c[axis] != b.c[axis] ? a.c[axis] < b.c[axis] : a.id < b.id;
                     });
    const int left = new_node(bvh), right = new_node(bvh);
    bvh.nodes[job.node] = {left, right, 0, 0};
    todo.push_back({right, mid, job.end, job.depth + 1});
    todo.push_back({left, job.begin, mid, job.depth + 1});
  }
  if (bvh.depth + 1 > HS_TRI_STACK)
    throw std::runtime_error("triangle hierarchy " + std::to_string(bvh.depth) +
                             " levels deep: more than the device traversal stack (HS_TRI_STACK " +
                             std::to_string(HS_TRI_STACK) + ") holds");
  fill_boxes(s, root, pad, bvh);
  return root;
}

}  // namespace

Bvh build_hierarchies(const Soup& s, const std::vector<int>& patch, int patches) {
  // Pad the boxes by far more than the rounding of a computed closest point (a few ulps of the
  // coordinates), so no triangle is computed nearer than its box.
  double scale = 0.0;
  for (double c : s.xyz) scale = std::max(scale, std::fabs(c));
  const double pad = 1e-12 * scale;
  // Centroids times 3: only their order matters.
  std::vector<double> centre(3 * s.tris.size());
  for (size_t t = 0; t < s.tris.size(); ++t)
    for (int a = 0; a < 3; ++a)
      centre[3 * t + a] = s.v(s.tris[t][0])[a] + s.v(s.tris[t][1])[a] + s.v(s.tris[t][2])[a];
  Bvh bvh;
  std::vector<std::vector<int>> by_patch(patches);
  std::vector<int> all(s.tris.size());
  for (size_t t = 0; t < s.tris.size(); ++t) {
    all[t] = static_cast<int>(t);
    by_patch[patch[t]].push_back(static_cast<int>(t));
  }
  bvh.roots.push_back(add_tree(s, centre, all, pad, bvh));
  bvh.tree0_nodes = static_cast<int>(bvh.nodes.size());
  for (int p = 0; p < patches; ++p)  // a patch of every triangle shares the whole tree
    bvh.roots.push_back(by_patch[p].size() == all.size()
                            ? bvh.roots[0]
                            : add_tree(s, centre, by_patch[p], pad, bvh));
  return bvh;
}

void flatten(const Soup& s, const Features& f, const Bvh& bvh, std::vector<double>& reals,
             std::vector<int>& ints) {
  ints.assign(HS_TRI_HEADER, 0);
  auto section = [&](int slot) { ints[slot] = static_cast<int>(ints.size()); };
  int segments = 0;
  for (const FeatureCurve& c : f.curves) segments += static_cast<int>(c.segments.size());
  const int header[] = {HS_TRI_MAGIC,
                        static_cast<int>(s.xyz.size() / 3),
                        static_cast<int>(s.tris.size()),
                        static_cast<int>(bvh.roots.size()) - 1,
                        static_cast<int>(f.curves.size()),
                        static_cast<int>(f.vertices.size()),
                        static_cast<int>(bvh.nodes.size()),
                        segments,
                        bvh.depth};
  std::copy(std::begin(header), std::end(header), ints.begin());
  section(HS_TRI_H_TRI_VERTS);
  for (const Tri& t : s.tris) ints.insert(ints.end(), t.begin(), t.end());
  section(HS_TRI_H_TRI_PATCH);
  ints.insert(ints.end(), f.patch.begin(), f.patch.end());
  section(HS_TRI_H_NODE);
  for (const auto& n : bvh.nodes) ints.insert(ints.end(), n.begin(), n.end());
  section(HS_TRI_H_ITEMS);
  ints.insert(ints.end(), bvh.items.begin(), bvh.items.end());
  section(HS_TRI_H_ROOTS);
  ints.insert(ints.end(), bvh.roots.begin(), bvh.roots.end());
  section(HS_TRI_H_CURVE);
  int first = 0;
  for (const FeatureCurve& c : f.curves) {
    const int n = static_cast<int>(c.segments.size());
    ints.insert(ints.end(), {c.sa, c.sb, first, n});
    first += n;
  }
  section(HS_TRI_H_SEGMENT);
  for (const FeatureCurve& c : f.curves)
    for (const auto& g : c.segments) ints.insert(ints.end(), g.begin(), g.end());
  section(HS_TRI_H_FVERTEX);
  first = 0;
  for (const FeatureVertex& v : f.vertices) {
    const int n = static_cast<int>(v.patches.size());
    ints.insert(ints.end(), {v.vertex, first, n});
    first += n;
  }
  section(HS_TRI_H_FVPATCH);
  for (const FeatureVertex& v : f.vertices)
    ints.insert(ints.end(), v.patches.begin(), v.patches.end());
  ints[HS_TRI_H_R_VERTS] = 0;
  ints[HS_TRI_H_R_BOXES] = static_cast<int>(s.xyz.size());
  reals = s.xyz;
  for (const auto& b : bvh.boxes) reals.insert(reals.end(), b.begin(), b.end());
}

}  // namespace hexsmooth::tri
