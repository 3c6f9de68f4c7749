// kernels/common/triangle_geometry.h over the buffers TriangleSurface flattens: the hierarchy's
// closest point equals brute force to the last bit, and projection onto patches, curves and
// vertices, normals, tangents and distances on a box where the answers are known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "geometry/stl_shapes.hpp"
#include "geometry/triangle_surface.hpp"
#include "test_support.hpp"

extern "C" {
#include "common/triangle_geometry.h"
}

namespace hexsmooth {
namespace {

TriangleSurface surface_of(const std::vector<test::Facet>& facets) {
  return TriangleSurface(parse_stl(test::binary_stl(facets), "test.stl"));
}

TriangleSurface box_surface() {
  const double lo[3] = {0, 0, 0}, hi[3] = {1, 2, 0.5};
  return surface_of(test::box_facets(lo, hi));
}

// The lexicographic minimum of (squared distance, triangle id) over every triangle of the patch.
int brute_force(const TriangleSurface& s, int patch, const double p[3], double q[3]) {
  int best = -1;
  double best_d2 = 0.0;
  for (int t = 0; t < static_cast<int>(s.triangles().size()); ++t) {
    if (patch >= 0 && s.triangle_patch()[t] != patch) continue;
    double c[3];
    const double d2 = hs_tri_closest_on(s.reals().data(), s.ints().data(), t, p, c);
    if (best < 0 || d2 < best_d2) best = t, best_d2 = d2, std::memcpy(q, c, sizeof c);
  }
  return best;
}

void expect_hierarchy_is_brute_force(const TriangleSurface& s, int points, unsigned seed) {
  std::mt19937_64 rng(seed);
  const auto lo = s.lo(), hi = s.hi();
  std::uniform_real_distribution<double> u(-0.25, 1.25);
  for (int i = 0; i < points; ++i) {
    double p[3];
    for (int a = 0; a < 3; ++a) p[a] = lo[a] + u(rng) * (hi[a] - lo[a]);
    for (int patch : {-1, i % s.report().patches}) {
      double q[3], qb[3];
      int tri = -1;
      ASSERT_TRUE(hs_tri_closest(s.reals().data(), s.ints().data(), patch, p, q, &tri));
      EXPECT_EQ(tri, brute_force(s, patch, p, qb));
      EXPECT_EQ(std::memcmp(q, qb, sizeof q), 0) << "point " << i << " patch " << patch;
    }
  }
}

TEST(TriangleGeometry, ClosestPointIsBruteForceOnASphere) {
  const TriangleSurface s = surface_of(test::sphere_facets(1.0, 17, 29));
  expect_hierarchy_is_brute_force(s, 400, 7);
}

TEST(TriangleGeometry, ClosestPointIsBruteForceOnTheBunnyAndAPlate) {
  for (const char* name : {"bunny_3K.stl", "NO_PRINT_feeder_guide_arm.stl", "example016.stl"}) {
    SCOPED_TRACE(name);
    const TriangleSurface s(read_stl(std::string(HEXSMOOTH_DATA_DIR) + "/stl/" + name));
    expect_hierarchy_is_brute_force(s, 150, 93);
  }
}

TEST(TriangleGeometry, TiesGoToTheSmallestTriangle) {
  // The centre of the box's -z face: on both of its triangles, and as near as that to no other.
  const TriangleSurface s = box_surface();
  const double p[3] = {0.5, 1.0, -1.0};
  double q[3];
  int tri;
  ASSERT_TRUE(hs_tri_closest(s.reals().data(), s.ints().data(), -1, p, q, &tri));
  double qb[3];
  EXPECT_EQ(tri, brute_force(s, -1, p, qb));
  EXPECT_EQ(q[2], 0.0);
}

TEST(TriangleGeometry, HierarchyDepthFitsTheStack) {
  const TriangleSurface s = surface_of(test::sphere_facets(1.0, 60, 90));
  EXPECT_GT(s.ints()[HS_TRI_H_DEPTH], 5);
  EXPECT_LT(s.ints()[HS_TRI_H_DEPTH] + 1, HS_TRI_STACK);
  EXPECT_EQ(s.ints()[HS_TRI_H_MAGIC], HS_TRI_MAGIC);
}

// The patch of the box whose outward normal is `n`.
int patch_facing(const TriangleSurface& s, int axis, double sign) {
  for (int t = 0; t < static_cast<int>(s.triangles().size()); ++t) {
    double n[3];
    hs_tri_triangle_normal(s.reals().data(), s.ints().data(), t, n);
    if (n[axis] == sign) return s.triangle_patch()[t];
  }
  return -1;
}

TEST(TriangleGeometry, ProjectionOntoPatchCurveAndVertexOfABox) {
  const TriangleSurface s = box_surface();
  const double* R = s.reals().data();
  const int* I = s.ints().data();
  const int px = patch_facing(s, 0, 1.0), py = patch_facing(s, 1, 1.0),
            pz = patch_facing(s, 2, 1.0);
  const int mz = patch_facing(s, 2, -1.0);
  ASSERT_TRUE(px >= 0 && py >= 0 && pz >= 0 && mz >= 0);

  double p[3] = {0.3, 1.5, 2.0};  // above the top face: down onto it, or sideways onto +x
  const int one[1] = {px};
  ASSERT_TRUE(hs_tri_project(R, I, one, 1, p));
  EXPECT_DOUBLE_EQ(p[0], 1.0);
  EXPECT_DOUBLE_EQ(p[1], 1.5);
  EXPECT_DOUBLE_EQ(p[2], 0.5);

  double c[3] = {1.5, 0.7, 0.9};  // onto the edge between +x and +z: (1, 0.7, 0.5)
  const int two[2] = {pz, px};    // either order
  ASSERT_TRUE(hs_tri_project(R, I, two, 2, c));
  EXPECT_DOUBLE_EQ(c[0], 1.0);
  EXPECT_DOUBLE_EQ(c[1], 0.7);
  EXPECT_DOUBLE_EQ(c[2], 0.5);
  double t[3];
  ASSERT_TRUE(hs_tri_curve_tangent(R, I, px, pz, c, t));
  EXPECT_EQ(std::fabs(t[1]), 1.0);
  const int opposite[2] = {pz, mz};  // top and bottom do not meet
  EXPECT_FALSE(hs_tri_project(R, I, opposite, 2, c));

  double v[3] = {0.9, 1.8, 0.4};
  const int three[3] = {py, pz, px};
  ASSERT_TRUE(hs_tri_project(R, I, three, 3, v));
  EXPECT_EQ(v[0], 1.0);
  EXPECT_EQ(v[1], 2.0);
  EXPECT_EQ(v[2], 0.5);
  const int no_vertex[3] = {px, pz, mz};
  EXPECT_FALSE(hs_tri_project(R, I, no_vertex, 3, v));
  const int bad[1] = {99};
  EXPECT_FALSE(hs_tri_project(R, I, bad, 1, v));
}

TEST(TriangleGeometry, NormalAndUnsignedDistance) {
  const TriangleSurface s = box_surface();
  const double* R = s.reals().data();
  const int* I = s.ints().data();
  const double p[3] = {3.0, 1.0, 0.25};
  double n[3];
  ASSERT_TRUE(hs_tri_normal(R, I, -1, p, n));
  EXPECT_EQ(n[0], 1.0);
  EXPECT_EQ(n[1], 0.0);
  EXPECT_EQ(n[2], 0.0);
  double g[3];
  int patch;
  EXPECT_EQ(hs_tri_unsigned_distance(R, I, p, g, &patch), 2.0);
  EXPECT_EQ(g[0], 1.0);
  EXPECT_EQ(patch, patch_facing(s, 0, 1.0));
  const double on[3] = {0.5, 0.0, 0.25};  // on -y: the gradient is that face's normal
  EXPECT_EQ(hs_tri_unsigned_distance(R, I, on, g, &patch), 0.0);
  EXPECT_EQ(g[1], -1.0);
  const double corner[3] = {2.0, 3.0, 1.5};  // nearest the corner (1, 2, 0.5)
  EXPECT_DOUBLE_EQ(hs_tri_unsigned_distance(R, I, corner, g, &patch), std::sqrt(3.0));
}

}  // namespace
}  // namespace hexsmooth
