// host/geometry: a triangle surface (STL) as geometry. From an indexed triangle list it
//   - cleans and diagnoses the surface (degenerate and duplicate triangles dropped; open and
//     non-manifold edges counted; orientation made consistent per component, then outward: a
//     component's enclosed volume positive, a cavity's (inside an odd number of others) negative),
//   - finds the features: sharp edges by dihedral angle, the patches they bound, one curve per
//     pair of patches that meet (sa < sb, how the mesher names curves), the feature vertices
//     where curves meet or end,
//   - builds the bounding-volume hierarchies and flattens everything into the two buffers that
//     kernels/common/triangle_geometry.h evaluates (the layout is documented there),
//   - answers inside/outside with the generalized winding number, evaluated through the same
//     hierarchy (exact: far from a node, its triangles' solid angle is that of the small "cap"
//     spanning their boundary), so open edges, flipped or duplicate triangles and inward normals
//     do not change the answer away from the defects.
// Everything is sequential and in a fixed order: the same input gives the same bits.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "io/stl_reader.hpp"

namespace hexsmooth {

struct TriangleSurfaceOptions {
  // An edge is sharp when the normals of its two triangles differ by more than this (degrees).
  // 35 keeps the facets of a 16-gon (22.5 degrees) and a coarse scan smooth, and the edges of
  // prisms, boxes and chamfers (45 degrees and up) sharp.
  double feature_angle = 35.0;
  // A patch whose area is below this share of the whole surface's is merged into the neighbour
  // it shares the longest boundary with: a spike of noise, not a surface.
  double min_patch_area_fraction = 1e-4;
};

// What was found, and what was wrong with the surface.
struct SurfaceReport {
  int input_triangles = 0;
  int triangles = 0;            // kept: input less degenerate and duplicate ones
  int degenerate = 0;           // a repeated vertex or zero area
  int duplicate = 0;            // the same three vertices as an earlier triangle, in any order
  int open_edges = 0;           // edges of one triangle
  int nonmanifold_edges = 0;    // edges of three or more triangles
  int flipped = 0;              // triangles turned to agree with the rest of their component
  int components = 0;           // edge-connected shells
  int inverted_components = 0;  // shells turned over to face outward (or, for cavities, inward)
  int sharp_edges = 0;          // two triangles meeting at more than feature_angle
  int feature_edges = 0;        // sharp edges left between two different patches
  int patches = 0, curves = 0, feature_vertices = 0;
  double volume = 0.0;  // enclosed by the oriented surface
  double area = 0.0;

  bool closed() const { return open_edges == 0 && nonmanifold_edges == 0; }
  std::string summary() const;  // one line for the CLI
};

// A curve: the feature edges between two patches, chained (each segment's `to` is the next one's
// `from` along a chain).
struct FeatureCurve {
  int sa = 0, sb = 0;  // sa < sb
  std::vector<std::array<int, 2>> segments;
};

struct FeatureVertex {
  int vertex = 0;
  std::vector<int> patches;  // every patch around it, increasing
};

class TriangleSurface {
 public:
  explicit TriangleSurface(const IndexedTriangles& input, const TriangleSurfaceOptions& opt = {});
  ~TriangleSurface();
  TriangleSurface(TriangleSurface&&) noexcept;
  TriangleSurface& operator=(TriangleSurface&&) noexcept;

  const SurfaceReport& report() const { return report_; }
  // The cleaned, oriented surface; triangle ids index these and the device buffers.
  const std::vector<double>& vertices() const;  // 3 per vertex
  const std::vector<std::array<int, 3>>& triangles() const;
  const std::vector<int>& triangle_patch() const;
  const std::vector<FeatureCurve>& curves() const;
  const std::vector<FeatureVertex>& feature_vertices() const;
  std::array<double, 3> lo() const { return lo_; }
  std::array<double, 3> hi() const { return hi_; }

  // The device view (kernels/common/triangle_geometry.h).
  const std::vector<double>& reals() const { return reals_; }
  const std::vector<int>& ints() const { return ints_; }

  // Generalized winding number of the oriented surface at p: 1 inside, 0 outside, between near
  // holes. Inside: above 1/2.
  double winding_number(const double p[3]) const;
  bool inside(const double p[3]) const { return winding_number(p) > 0.5; }
  // Signed distance (< 0 inside), its gradient (outward) and the patch of the closest triangle.
  double phi(const double p[3], double grad[3], int* patch) const;

  // phi at the points origin + h (i, j, k), 0 <= i < dims[0] ..., stored i fastest, by blocks
  // of points halved until the surface is farther than the block's radius plus `band` from its
  // centre (then each point's |phi| is a lower bound of its distance, above band) or the block is
  // one point (the exact distance). A block the surface does not cross takes the sign at its
  // centre (which is each point's own, but near a hole). The cost grows with the points near
  // the surface, not with all the points times the triangles.
  std::vector<double> phi_on_grid(const std::array<double, 3>& origin, double h,
                                  const std::array<int, 3>& dims, double band) const;
  // The same on any lattice (x[i], y[j], z[k]), each axis increasing: generation's lattices,
  // whose coordinates are computed the way the point-by-point path computes them.
  std::vector<double> phi_on_grid(const std::array<std::vector<double>, 3>& axes,
                                  double band) const;

  struct Impl;  // the soup, features, hierarchy and winding caps (triangle_parts.hpp)

 private:
  SurfaceReport report_;
  std::array<double, 3> lo_{}, hi_{};
  std::vector<double> reals_;
  std::vector<int> ints_;
  std::unique_ptr<const Impl> impl_;
};

}  // namespace hexsmooth
