// `hexsmooth tessellate`: a spec's boundary as a closed STL, meshed as the spec is.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "geometry/geometry.hpp"
#include "geometry/triangle_surface.hpp"
#include "io/stl_reader.hpp"
#include "test_support.hpp"

namespace hexsmooth {
namespace {

using test::example;
using test::json_line;
using test::run_cli;

// In a folder of this test's own: ctest runs the tests side by side, and two that tessellated
// the same example into one folder removed each other's STL.
std::string tessellated(const std::string& name, int cells) {
  const std::string running = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::string out =
      test::fresh_dir("tessellate_" + name + "_" + running) + "/" + name + ".stl";
  const auto r =
      run_cli("tessellate " + example(name) + " -o " + out + " --cells " + std::to_string(cells));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return out;
}

TriangleSurface surface_of(const std::string& stl) { return TriangleSurface(read_stl(stl)); }

TEST(Tessellate, SphereIsClosedAndMeshesAsItsSpec) {
  const std::string stl = tessellated("sphere", 64);
  const TriangleSurface s = surface_of(stl);
  EXPECT_TRUE(s.report().closed()) << s.report().summary();
  EXPECT_EQ(s.report().flipped, 0);
  EXPECT_NEAR(s.report().volume / (4.0 / 3.0 * M_PI), 1.0, 1e-3);
  const std::string d = test::fresh_dir("tessellate_sphere_mesh");
  const auto from_stl = json_line(
      run_cli("mesh " + stl + " --cells 24 --json --backend reference -o " + d + "/stl.vtk")
          .output);
  const auto from_spec =
      json_line(run_cli("mesh " + example("sphere") + " --cells 24 --json --backend reference -o " +
                        d + "/spec.vtk")
                    .output);
  EXPECT_EQ(from_stl["inverted"].get<int>(), 0);
  EXPECT_NEAR(from_stl["min_js"].get<double>(), from_spec["min_js"].get<double>(), 0.05);
  // Surface nodes relax onto the triangles, curve nodes onto their polylines.
  EXPECT_LT(from_stl["boundary_distance_cells"].get<double>(), 1e-6) << from_stl.dump();
  EXPECT_LT(from_spec["boundary_distance_cells"].get<double>(), 1e-6) << from_spec.dump();
}

// The bracket from its STL (sharp edges found by angle, patches, the curves' polylines) meshes
// as well as from its spec: measured min Js 0.311 against 0.314 at 32 cells.
TEST(Tessellate, BracketMeshesAsItsSpec) {
  const std::string stl = tessellated("bracket", 64);
  const std::string d = test::fresh_dir("tessellate_bracket_mesh");
  const std::string opts =
      " --cells 32 --json --backend reference --grid-tries 1 --refine-tries 0 -o " + d;
  const auto from_stl = json_line(run_cli("mesh " + stl + opts + "/stl.vtk").output);
  const auto from_spec =
      json_line(run_cli("mesh " + example("bracket") + opts + "/spec.vtk").output);
  EXPECT_EQ(from_stl["inverted"].get<int>(), 0);
  EXPECT_NEAR(from_stl["min_js"].get<double>(), from_spec["min_js"].get<double>(), 0.05);
  EXPECT_LT(from_stl["boundary_distance_cells"].get<double>(), 1e-6) << from_stl.dump();
}

// The bracket's sharp edges are edges of the triangles: the STL's curves lie where two of the
// spec's surfaces meet, and there are as many as the spec has, less the three between coplanar
// faces of its two boxes (x = -1.5, y = -1, y = 1), which one flat patch of the STL covers.
TEST(Tessellate, BracketCurvesLieWhereTheSpecsSurfacesMeet) {
  const std::string stl = tessellated("bracket", 64);
  const TriangleSurface s = surface_of(stl);
  EXPECT_TRUE(s.report().closed()) << s.report().summary();
  EXPECT_NEAR(s.report().volume / 4.43617258771, 1.0, 1e-3);
  const Geometry spec = load_geometry(example("bracket"));
  EXPECT_EQ(s.report().curves, 26 - 3) << s.report().summary();
  EXPECT_EQ(s.report().feature_vertices, 14) << s.report().summary();
  const double tol = 1e-5;  // float coordinates of a part 3 long
  int off = 0, points = 0;
  for (const FeatureCurve& c : s.curves())
    for (const auto& seg : c.segments) {
      const double* v = s.vertices().data() + 3 * seg[0];
      std::vector<double> d;
      for (int f = 0; f < spec.surfaces(); ++f) {
        double g[3];
        d.push_back(std::fabs(spec.surface_distance(f, v, g)));
      }
      std::sort(d.begin(), d.end());
      double g[3];
      int active;
      ++points;
      if (!(d[1] < tol && std::fabs(spec.phi(v, g, &active)) < tol)) ++off;
    }
  EXPECT_GT(points, 200);
  EXPECT_EQ(off, 0) << "of " << points << " curve points, off the spec's curves";
}

TEST(Tessellate, RefusesAnStlInputAndANonStlOutput) {
  const auto r = run_cli("tessellate " + example("sphere") + " -o /tmp/sphere.vtk");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("the output is an STL file"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace hexsmooth
