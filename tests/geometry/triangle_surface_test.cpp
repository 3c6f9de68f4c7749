// TriangleSurface: features of a box and a cylinder, diagnostics and inside/outside on damaged
// boxes (a hole, a flipped triangle, inward normals, duplicates, a cavity), volume, phi on a grid,
// and the real surfaces' volumes and sharp edges against tests/data/stl/README.md.
#include "geometry/triangle_surface.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geometry/stl_shapes.hpp"
#include "geometry/triangle_parts.hpp"
#include "test_support.hpp"
#include "util/errors.hpp"

namespace hexsmooth {
namespace {

const double kLo[3] = {-0.5, 0.0, 1.0}, kHi[3] = {0.5, 2.0, 1.5};  // volume 1

TriangleSurface surface_of(const std::vector<test::Facet>& facets,
                           const TriangleSurfaceOptions& opt = {}) {
  return TriangleSurface(parse_stl(test::binary_stl(facets), "test.stl"), opt);
}

bool in_box(const double p[3], const double lo[3], const double hi[3]) {
  for (int a = 0; a < 3; ++a)
    if (p[a] < lo[a] || p[a] > hi[a]) return false;
  return true;
}

test::Facet flipped(test::Facet f) {
  for (int a = 0; a < 3; ++a) std::swap(f[3 + a], f[6 + a]);
  return f;
}

TEST(TriangleSurface, BoxHasSixPatchesTwelveCurvesEightVertices) {
  const TriangleSurface s = surface_of(test::box_facets(kLo, kHi));
  const SurfaceReport& r = s.report();
  EXPECT_EQ(r.patches, 6);
  EXPECT_EQ(r.curves, 12);
  EXPECT_EQ(r.feature_vertices, 8);
  EXPECT_EQ(r.sharp_edges, 12);
  EXPECT_TRUE(r.closed());
  EXPECT_EQ(r.flipped + r.inverted_components + r.degenerate + r.duplicate, 0);
  EXPECT_NEAR(r.volume, 1.0, 1e-9);
  EXPECT_NEAR(r.area, 2 * (2 + 0.5 + 1), 1e-12);
  for (const FeatureCurve& c : s.curves()) {
    EXPECT_LT(c.sa, c.sb);
    EXPECT_EQ(c.segments.size(), 1u);
  }
  for (const FeatureVertex& v : s.feature_vertices()) EXPECT_EQ(v.patches.size(), 3u);
}

TEST(TriangleSurface, CylinderHasThreePatchesTwoCurvesNoVertex) {
  const TriangleSurface s = surface_of(test::cylinder_facets(1.0, 3.0, 32));
  const SurfaceReport& r = s.report();
  EXPECT_EQ(r.patches, 3);
  EXPECT_EQ(r.curves, 2);
  EXPECT_EQ(r.feature_vertices, 0);
  for (const FeatureCurve& c : s.curves()) {  // each a closed loop of 32 chained segments
    ASSERT_EQ(c.segments.size(), 32u);
    for (size_t g = 0; g < 32; ++g) EXPECT_EQ(c.segments[g][1], c.segments[(g + 1) % 32][0]);
  }
  const double exact = 32 / 2.0 * std::sin(2 * M_PI / 32) * 3.0;  // the 32-gon prism
  EXPECT_NEAR(r.volume, exact, 1e-6 * exact);                     // its corners rounded to floats
  // A 6-gon's 60-degree facet edges are sharp at the default angle, not at 65.
  EXPECT_EQ(surface_of(test::cylinder_facets(1.0, 3.0, 6)).report().patches, 8);
  TriangleSurfaceOptions wide;
  wide.feature_angle = 65;
  EXPECT_EQ(surface_of(test::cylinder_facets(1.0, 3.0, 6), wide).report().patches, 3);
}

// Inside/outside on a grid of points (none on a face plane) against the exact box.
void expect_box_inside(const TriangleSurface& s, const double lo[3], const double hi[3]) {
  int checked = 0;
  for (int i = -2; i <= 12; ++i)
    for (int j = -2; j <= 12; ++j)
      for (int k = -2; k <= 12; ++k) {
        const double p[3] = {-0.5 + 0.1013 * (i + 0.37), 0.2013 * (j + 0.37),
                             1.0 + 0.0513 * (k + 0.37)};
        EXPECT_EQ(s.inside(p), in_box(p, lo, hi)) << p[0] << " " << p[1] << " " << p[2];
        ++checked;
      }
  EXPECT_EQ(checked, 15 * 15 * 15);
}

TEST(TriangleSurface, BoxWithOneTriangleRemovedAndOneFlipped) {
  std::vector<test::Facet> f = test::box_facets(kLo, kHi);
  f.erase(f.begin() + 1);  // half of the -x face
  f[6] = flipped(f[6]);
  const TriangleSurface s = surface_of(f);
  const SurfaceReport& r = s.report();
  EXPECT_EQ(r.open_edges, 3);
  EXPECT_EQ(r.flipped, 1);
  EXPECT_EQ(r.components, 1);
  EXPECT_FALSE(r.closed());
  // The winding number is 1 - (the hole's solid angle) / 4 pi inside and that share outside: a
  // plane hole is seen under less than 2 pi from any point off its plane, so every point is right.
  expect_box_inside(s, kLo, kHi);
  const double centre[3] = {0.0, 1.0, 1.25};
  EXPECT_NEAR(s.winding_number(centre), 1.0, 0.2);
}

TEST(TriangleSurface, InwardNormalsDuplicatesAndDegenerateTrianglesAreRepaired) {
  std::vector<test::Facet> f;
  for (const test::Facet& t : test::box_facets(kLo, kHi)) f.push_back(flipped(t));
  f.push_back(f[3]);                              // a duplicate
  f.push_back(flipped(f[5]));                     // a duplicate facing the other way
  f.push_back({0, 0, 1, 0.25, 0, 1, 0.5, 0, 1});  // collinear: zero area
  const TriangleSurface s = surface_of(f);
  const SurfaceReport& r = s.report();
  EXPECT_EQ(r.duplicate, 2);
  EXPECT_EQ(r.degenerate, 1);
  EXPECT_EQ(r.triangles, 12);
  EXPECT_EQ(r.inverted_components, 1);
  EXPECT_TRUE(r.closed());
  EXPECT_NEAR(r.volume, 1.0, 1e-9);
  expect_box_inside(s, kLo, kHi);
}

TEST(TriangleSurface, CavityFacesInward) {
  const double lo[3] = {-0.25, 0.5, 1.125}, hi[3] = {0.25, 1.5, 1.375};
  std::vector<test::Facet> f = test::box_facets(kLo, kHi);
  for (const test::Facet& t : test::box_facets(lo, hi)) f.push_back(t);  // facing out, as given
  const TriangleSurface s = surface_of(f);
  EXPECT_EQ(s.report().components, 2);
  EXPECT_NEAR(s.report().volume, 1.0 - 0.5 * 1.0 * 0.25, 1e-9);
  const double in_cavity[3] = {0.0, 1.0, 1.25}, in_wall[3] = {0.4, 1.0, 1.25};
  EXPECT_FALSE(s.inside(in_cavity));
  EXPECT_TRUE(s.inside(in_wall));
}

TEST(TriangleSurface, PhiIsTheSignedDistance) {
  const TriangleSurface s = surface_of(test::box_facets(kLo, kHi));
  double g[3];
  int patch;
  const double inside[3] = {0.0, 1.0, 1.2}, outside[3] = {0.0, 1.0, 2.0};
  EXPECT_DOUBLE_EQ(s.phi(inside, g, &patch), -0.2);
  EXPECT_DOUBLE_EQ(g[2], -1.0);  // nearest face -z, outward
  EXPECT_DOUBLE_EQ(s.phi(outside, g, &patch), 0.5);
  EXPECT_DOUBLE_EQ(g[2], 1.0);
}

TEST(TriangleSurface, PhiOnAGridIsExactNearTheSurfaceAndSignedEverywhere) {
  const TriangleSurface s = surface_of(test::sphere_facets(1.0, 12, 20));
  const std::array<double, 3> origin = {-1.4, -1.3, -1.2};
  const double h = 0.1, band = 0.15;
  const std::array<int, 3> dims = {29, 27, 25};
  const std::vector<double> phi = s.phi_on_grid(origin, h, dims, band);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) {
        const double p[3] = {origin[0] + h * i, origin[1] + h * j, origin[2] + h * k};
        double g[3];
        int patch;
        const double exact = s.phi(p, g, &patch);
        const double got = phi[i + dims[0] * (j + dims[1] * k)];
        if (std::fabs(got) < band)
          EXPECT_EQ(got, exact);
        else
          EXPECT_TRUE(got * exact > 0 && std::fabs(got) <= std::fabs(exact) + 1e-12);
      }
}

TEST(TriangleSurface, PhiOnAnUnevenLatticeIsExactNearTheSurface) {
  const TriangleSurface s = surface_of(test::sphere_facets(1.0, 12, 20));
  std::array<std::vector<double>, 3> axes = {std::vector<double>{-1.3, -0.9, -0.2, 0.05, 0.99},
                                             std::vector<double>{-1.1, 0.0, 0.3},
                                             std::vector<double>{0.7}};
  for (int i = 0; i < 40; ++i) axes[1].push_back(0.31 + 0.02 * i);
  const double band = 0.05;
  const std::vector<double> phi = s.phi_on_grid(axes, band);
  ASSERT_EQ(phi.size(), axes[0].size() * axes[1].size());
  size_t n = 0;
  for (double y : axes[1])
    for (double x : axes[0]) {
      const double p[3] = {x, y, axes[2][0]};
      double g[3];
      int patch;
      const double exact = s.phi(p, g, &patch), got = phi[n++];
      if (std::fabs(got) <= band)
        EXPECT_EQ(got, exact);
      else
        EXPECT_TRUE(got * exact > 0 && std::fabs(got) <= std::fabs(exact) + 1e-12);
    }
}

TEST(TriangleSurface, NoTriangleOfPositiveArea) {
  EXPECT_THROW_MSG(surface_of({{0, 0, 0, 1, 0, 0, 2, 0, 0}}), InputError,
                   "test.stl: no triangle of positive area (1 given)");
}

// tests/data/stl/README.md: volume (to the digits it gives) and sharp edges at 35 degrees.
struct RealSurface {
  const char* file;
  double volume, volume_tolerance;
  int sharp_edges;
};

TEST(TriangleSurface, RealSurfacesMatchTheirReadme) {
  const RealSurface cases[] = {{"bunny_3K.stl", 0.6534, 5e-5, 303},
                               {"NO_PRINT_feeder_guide_arm.stl", 3155, 0.5, 878},
                               {"example016.stl", 23030, 5, 102}};
  TriangleSurfaceOptions opt;
  opt.feature_angle = 35;
  for (const RealSurface& c : cases) {
    SCOPED_TRACE(c.file);
    const TriangleSurface s(read_stl(std::string(HEXSMOOTH_DATA_DIR) + "/stl/" + c.file), opt);
    const SurfaceReport& r = s.report();
    EXPECT_TRUE(r.closed());
    EXPECT_EQ(r.flipped + r.inverted_components + r.degenerate + r.duplicate, 0);
    EXPECT_NEAR(r.volume, c.volume, c.volume_tolerance);
    EXPECT_EQ(r.sharp_edges, c.sharp_edges);
  }
}

// The hierarchical winding number (exact near, far-field expansion far) against the plain sum of
// every triangle's solid angle, at points in and around the box of each surface.
TEST(TriangleSurface, WindingNumberAgreesWithTheExactSum) {
  const std::string dir = std::string(HEXSMOOTH_DATA_DIR) + "/stl/";
  const TriangleSurface surfaces[] = {surface_of(test::sphere_facets(1.0, 40, 80)),
                                      TriangleSurface(read_stl(dir + "bunny_3K.stl")),
                                      TriangleSurface(read_stl(dir + "example016.stl"))};
  for (const TriangleSurface& s : surfaces) {
    const auto lo = s.lo(), hi = s.hi();
    for (int i = 0; i < 300; ++i) {
      double p[3];
      for (int a = 0; a < 3; ++a)
        p[a] = lo[a] + (hi[a] - lo[a]) * (1.2 * std::fmod(0.618034 * (3 * i + a + 1), 1.0) - 0.1);
      double exact = 0.0;
      for (const auto& t : s.triangles())
        exact += tri::solid_angle(p, &s.vertices()[3 * t[0]], &s.vertices()[3 * t[1]],
                                  &s.vertices()[3 * t[2]]);
      exact /= 4 * M_PI;
      EXPECT_NEAR(s.winding_number(p), exact, 0.03);
      EXPECT_EQ(s.inside(p), exact > 0.5);
    }
  }
}

TEST(TriangleSurface, ScanFacetEdgesAreNoFeatures) {
  const TriangleSurface s(read_stl(std::string(HEXSMOOTH_DATA_DIR) + "/stl/bunny_3K.stl"));
  EXPECT_GT(s.report().sharp_edges, 100);
  EXPECT_EQ(s.report().patches, 1);
  EXPECT_EQ(s.report().curves, 0);
  EXPECT_EQ(s.report().feature_vertices, 0);
}

}  // namespace
}  // namespace hexsmooth
