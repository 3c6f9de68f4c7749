// The stages of TriangleSurface's construction, each in its own file, shared only by
// triangle_surface.cpp: topology (cleaning, edges, orientation, volume), features (sharp edges,
// patches, curves, vertices), the hierarchy (build, flatten) and the winding caps.
#pragma once

#include <array>
#include <vector>

#include "geometry/triangle_surface.hpp"

namespace hexsmooth::tri {

using Tri = std::array<int, 3>;

struct Soup {
  std::vector<double> xyz;  // 3 per vertex
  std::vector<Tri> tris;
  const double* v(int id) const { return &xyz[3 * static_cast<size_t>(id)]; }
};

// An undirected edge lo < hi and its first two triangles (count: how many triangles have it).
struct Edge {
  int lo = 0, hi = 0, count = 0;
  int t0 = -1, t1 = -1;
};

struct EdgeTable {
  std::vector<Edge> edges;     // sorted by (lo, hi)
  std::vector<Tri> tri_edges;  // per triangle, the edge from vertex k to k + 1
};

// triangle_topology.cpp
Soup clean_triangles(const IndexedTriangles& in, SurfaceReport& report);
EdgeTable build_edges(const Soup& s);
// Consistent orientation per component, outward (cavities inward); fills the report's flipped,
// components, inverted_components, open / non-manifold edges, volume and area.
void orient_outward(Soup& s, const EdgeTable& e, SurfaceReport& report);
void unit_normal(const Soup& s, int t, double n[3]);

// triangle_features.cpp
struct Features {
  std::vector<int> patch;  // per triangle
  std::vector<FeatureCurve> curves;
  std::vector<FeatureVertex> vertices;
};
Features find_features(const Soup& s, const EdgeTable& e, const TriangleSurfaceOptions& opt,
                       SurfaceReport& report);

// triangle_bvh.cpp: one hierarchy per set of triangles, all in one node array.
struct Bvh {
  std::vector<std::array<int, 4>> nodes;     // left, right, first item, item count
  std::vector<std::array<double, 6>> boxes;  // padded
  std::vector<int> items;
  std::vector<int> roots;  // per tree; a patch of every triangle shares tree 0
  int depth = 0;           // deepest root-to-leaf path over all trees
  int tree0_nodes = 0;     // tree 0 is nodes [0, tree0_nodes)
};
// The hierarchy of all triangles (tree 0) and of each patch (trees 1..patches).
Bvh build_hierarchies(const Soup& s, const std::vector<int>& patch, int patches);
// The device buffers of triangle_geometry.h.
void flatten(const Soup& s, const Features& f, const Bvh& bvh, std::vector<double>& reals,
             std::vector<int>& ints);

// The winding number's data per node of tree 0 (triangle_winding.cpp): the boundary of its
// triangles as directed edges where that "cap" is short, and the far-field expansion of its
// solid angle: area vector N = sum of a_T, area-weighted centroid c, first moment
// M = sum of a_T (x_T - c)^T (row-major), and the radius of a ball around c holding the node.
struct WindingTree {
  std::vector<int> cap_first;                 // per node: offset into cap_edges, or -1 (no cap)
  std::vector<int> cap_size;                  // per node: edges in its cap
  std::vector<std::array<int, 2>> cap_edges;  // directed (from, to), repeated by multiplicity
  std::vector<std::array<double, 16>> far;    // per node: N (3), c (3), M (9), radius
};
// Solid angle of triangle abc seen from p (Van Oosterom and Strackee), signed by orientation.
double solid_angle(const double p[3], const double* a, const double* b, const double* c);
WindingTree build_winding_tree(const Soup& s, const Bvh& bvh);
double winding_number(const Soup& s, const Bvh& bvh, const WindingTree& tree, const double p[3]);

}  // namespace hexsmooth::tri

namespace hexsmooth {

struct TriangleSurface::Impl {
  tri::Soup soup;
  tri::Features features;
  tri::Bvh bvh;
  tri::WindingTree winding;
};

}  // namespace hexsmooth
