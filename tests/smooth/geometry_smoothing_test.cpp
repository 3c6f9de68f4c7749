// Geometry-aware smoothing of generated meshes (paper Fig. 2): boundary nodes stay on their
// entities, the backends agree bit for bit, the volume is kept, and the quality reached.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "generate/hex_generator.hpp"
#include "geometry/triangle_surface.hpp"
#include "io/stl_reader.hpp"
#include "quality/quality.hpp"
#include "smooth/smoother.hpp"
#include "test_support.hpp"

namespace hexsmooth {
namespace {

// An example spec by name, or "stl:NAME" a real STL surface of tests/data/stl.
Geometry example(const std::string& name) {
  const std::string root(HEXSMOOTH_SOURCE_DIR);
  if (name.rfind("stl:", 0) == 0)
    return load_geometry(root + "/tests/data/stl/" + name.substr(4) + ".stl");
  return load_geometry(root + "/examples/" + name + ".json");
}

struct Smoothed {
  Geometry g;
  GeneratedMesh before, after;
};

Smoothed smooth_example(const std::string& name, int cells, BackendKind backend) {
  Smoothed s{example(name), {}, {}};
  s.before = generate_hex_mesh(s.g, size_grid(s.g, 0, cells));
  s.after = s.before;
  const BoundaryModel model = boundary_model(s.g, s.after, false);
  smooth_mesh(s.after.mesh, SmoothOptions{}, {}, {backend}, &model);
  return s;
}

// Volume enclosed by the outer faces of the pillow hexes (VTK top face, outward), triangulated.
double meshed_volume(const GeneratedMesh& gen) {
  const HexMesh& m = gen.mesh;
  double v = 0;
  for (int32_t h : gen.boundary_hex) {
    const int32_t* n = &m.hex_nodes[8 * size_t(h)];
    const int tri[2][3] = {{4, 5, 6}, {4, 6, 7}};
    for (const auto& t : tri) {
      double p[3][3];
      for (int k = 0; k < 3; ++k)
        p[k][0] = m.x[n[t[k]]], p[k][1] = m.y[n[t[k]]], p[k][2] = m.z[n[t[k]]];
      v += (p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) -
            p[0][1] * (p[1][0] * p[2][2] - p[1][2] * p[2][0]) +
            p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0])) /
           6.0;
    }
  }
  return v;
}

struct Case {
  std::string name;
  int cells;
  double volume_tol = 0.01;  // relative, where the geometry has an analytic volume
  // > 0: the tolerance is instead the faceting bound of a surface of this smallest radius of
  // curvature, (h / r)^2 / 6 (the area a circle of radius r loses to chords of length h), plus
  // a margin of 0.2%.
  double facet_radius = 0;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.name << " " << c.cells; }

class GeometrySmoothing : public ::testing::TestWithParam<Case> {};

TEST_P(GeometrySmoothing, StaysOnTheGeometryAndBackendsAgree) {
  const Case& c = GetParam();
  const Smoothed ref = smooth_example(c.name, c.cells, BackendKind::kReference);
  const HexMesh& m = ref.after.mesh;
  const double tol = 1e-6 * ref.after.grid.h;
  int moved_boundary = 0;
  for (int32_t n = 0; n < m.num_nodes(); ++n) {
    const double p[3] = {m.x[n], m.y[n], m.z[n]};
    double grad[3];
    int active;
    const double phi = ref.g.phi(p, grad, &active);
    const NodeKind k = ref.after.kind[n];
    if (k == NodeKind::kSurface || k == NodeKind::kCurve) {
      ASSERT_LE(std::fabs(phi), tol) << "node " << n;
      moved_boundary += p[0] != ref.before.mesh.x[n] || p[1] != ref.before.mesh.y[n];
    }
    if (k == NodeKind::kCurve) {
      for (int s : ref.after.curves[ref.after.entity[n]])
        ASSERT_LE(std::fabs(ref.g.surface_distance(s, p, grad)), tol);
    }
    if (k == NodeKind::kVertex) {
      ASSERT_EQ(p[0], ref.before.mesh.x[n]);
      ASSERT_EQ(p[1], ref.before.mesh.y[n]);
      ASSERT_EQ(p[2], ref.before.mesh.z[n]);
    }
  }
  EXPECT_GT(moved_boundary, 0) << "the boundary did not slide";
  const Smoothed dev = smooth_example(c.name, c.cells, BackendKind::kOpenCl);
  EXPECT_TRUE(test::same_bits(m.x, dev.after.mesh.x) && test::same_bits(m.y, dev.after.mesh.y) &&
              test::same_bits(m.z, dev.after.mesh.z))
      << "opencl and reference differ";
  if (ref.g.volume > 0) {
    const double h = ref.after.grid.h, r = c.facet_radius;
    const double tol = r > 0 ? (h / r) * (h / r) / 6 + 0.002 : c.volume_tol;
    EXPECT_NEAR(meshed_volume(ref.after) / ref.g.volume, 1.0, tol);
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, GeometrySmoothing,
                         // The torus at 16 cells has two cells across its tube: its faceted
                         // surface holds 3.3% less volume (measured; the faceting bound for
                         // its tube radius 0.35 at h = 0.169 is 3.9%); 0.8% at 32 cells.
                         ::testing::Values(Case{"sphere", 16}, Case{"tube", 16},
                                           Case{"torus", 16, 0, 0.35}, Case{"bracket", 16},
                                           Case{"rimmed-hole", 16}, Case{"sphere", 32},
                                           Case{"tube", 32}, Case{"torus", 32}, Case{"bracket", 32},
                                           Case{"rimmed-hole", 32},
                                           // a real scan (STL): its volume is the surface's
                                           Case{"stl:bunny_3K", 20, 0.02}),
                         [](const auto& info) {
                           std::string n = info.param.name + "_" + std::to_string(info.param.cells);
                           std::replace(n.begin(), n.end(), '-', '_');
                           std::replace(n.begin(), n.end(), ':', '_');
                           return n;
                         });

// An STL part's vertex nodes sit exactly on its feature vertices (corners where three or more
// patches meet), and smoothing leaves them there: a real CAD part (tests/data/stl) with 60-odd.
TEST(StlVertexNodes, SitOnTheSurfacesFeatureVertices) {
  const std::string stl = std::string(HEXSMOOTH_SOURCE_DIR) + "/tests/data/stl/example016.stl";
  const TriangleSurface surface(read_stl(stl));
  std::vector<std::array<double, 3>> corners;
  for (const FeatureVertex& v : surface.feature_vertices()) {
    const double* p = surface.vertices().data() + 3 * v.vertex;
    corners.push_back({p[0], p[1], p[2]});
  }
  const Smoothed s = smooth_example("stl:example016", 20, BackendKind::kReference);
  int vertex_nodes = 0;
  for (int32_t n = 0; n < s.after.mesh.num_nodes(); ++n) {
    if (s.after.kind[n] != NodeKind::kVertex) continue;
    ++vertex_nodes;
    const std::array<double, 3> p = {s.after.mesh.x[n], s.after.mesh.y[n], s.after.mesh.z[n]};
    EXPECT_NE(std::find(corners.begin(), corners.end(), p), corners.end()) << "node " << n;
  }
  EXPECT_GT(vertex_nodes, 20);
}

// The full procedure on every example: no inverted hex and min Js >= 0.2 at 16 cells, >= 0.3 from
// 32 cells on (measured minimum 0.314, bracket at 32; 0.52 at 64).
class ReachesTheBar : public ::testing::TestWithParam<Case> {};

TEST_P(ReachesTheBar, NoInvertedAndMinJsAtLeast02) {
  const Smoothed s = smooth_example(GetParam().name, GetParam().cells, BackendKind::kReference);
  const QualitySummary q = summarize(s.after.mesh, hex_scaled_jacobians(s.after.mesh), 0.2);
  EXPECT_EQ(q.inverted, 0);
  EXPECT_GE(q.min_js, GetParam().cells >= 32 ? 0.3 : 0.2);
}

INSTANTIATE_TEST_SUITE_P(Examples, ReachesTheBar,
                         ::testing::Values(Case{"sphere", 16}, Case{"tube", 16}, Case{"torus", 16},
                                           Case{"bracket", 16}, Case{"rimmed-hole", 16},
                                           Case{"sphere", 32}, Case{"tube", 32}, Case{"torus", 32},
                                           Case{"bracket", 32}, Case{"rimmed-hole", 32},
                                           Case{"bracket", 64},  // the benchmark's hardest
                                           Case{"stl:bunny_3K", 20}, Case{"stl:bunny_3K", 32},
                                           // a CAD part with sharp edges and small flat faces;
                                           // measured 0.301 at 32 and 0.447 at 64
                                           Case{"stl:NO_PRINT_feeder_guide_arm", 32},
                                           Case{"stl:NO_PRINT_feeder_guide_arm", 64}),
                         [](const auto& info) {
                           std::string n = info.param.name + "_" + std::to_string(info.param.cells);
                           std::replace(n.begin(), n.end(), '-', '_');
                           std::replace(n.begin(), n.end(), ':', '_');
                           return n;
                         });

}  // namespace
}  // namespace hexsmooth
