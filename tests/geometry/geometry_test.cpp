// Geometry evaluation against closed forms: phi, gradient and surface id of every primitive and
// CSG operation, transforms, face functions, and bad specs.
#include "geometry/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "util/errors.hpp"

namespace hexsmooth {
namespace {

Geometry spec(const std::string& geometry, const std::string& extra = "") {
  return parse_geometry("{\"geometry\": " + geometry + extra + "}", "test.json");
}

struct Eval {
  double phi, g[3];
  int surface;
};

Eval at(const Geometry& g, double x, double y, double z) {
  Eval e;
  const double p[3] = {x, y, z};
  e.phi = g.eval(p, e.g, &e.surface);
  return e;
}

TEST(Primitives, Sphere) {
  const Geometry g = spec(R"({"sphere": {"center": [1, 2, 3], "radius": 2}})");
  const Eval e = at(g, 1, 2, 6);
  EXPECT_DOUBLE_EQ(e.phi, 1.0);
  EXPECT_DOUBLE_EQ(e.g[2], 1.0);
  EXPECT_EQ(e.surface, 0);
  EXPECT_DOUBLE_EQ(at(g, 1, 2, 3).phi, -2.0);
  EXPECT_NEAR(g.volume, 4.0 / 3.0 * M_PI * 8, 1e-12);
  EXPECT_DOUBLE_EQ(g.lo[0], -1.0);
  EXPECT_DOUBLE_EQ(g.hi[2], 5.0);
}

TEST(Primitives, BoxInsideOutsideCornerAndFaceIds) {
  const Geometry g = spec(R"({"box": {"center": [0, 0, 0], "size": [2, 4, 6]}})");
  EXPECT_DOUBLE_EQ(at(g, 0, 0, 0).phi, -1.0);  // nearest face: x = +-1
  EXPECT_DOUBLE_EQ(at(g, 3, 0, 0).phi, 2.0);
  EXPECT_DOUBLE_EQ(at(g, 4, 6, 3).phi, 5.0);  // corner (1,2,3): distance sqrt(9 + 16) = 5
  const Eval c = at(g, 4, 6, 3);
  EXPECT_DOUBLE_EQ(c.g[0], 0.6);
  EXPECT_DOUBLE_EQ(c.g[1], 0.8);
  const double points[6][3] = {{-2, 0, 0}, {2, 0, 0}, {0, -3, 0}, {0, 3, 0}, {0, 0, -4}, {0, 0, 4}};
  for (int f = 0; f < 6; ++f) {
    const Eval e = at(g, points[f][0], points[f][1], points[f][2]);
    EXPECT_EQ(e.surface, f);
    EXPECT_DOUBLE_EQ(e.phi, 1.0);
  }
  EXPECT_EQ(g.surface_names[1], "box1.+x");
}

TEST(Primitives, CylinderSideAndCaps) {
  const Geometry g =
      spec(R"({"cylinder": {"center": [0, 0, 0], "radius": 1, "height": 2}, "name": "c"})");
  EXPECT_DOUBLE_EQ(at(g, 3, 0, 0).phi, 2.0);
  EXPECT_EQ(at(g, 3, 0, 0).surface, 0);
  EXPECT_DOUBLE_EQ(at(g, 0, 0, -3).phi, 2.0);
  EXPECT_EQ(at(g, 0, 0, -3).surface, 1);
  EXPECT_EQ(at(g, 0, 0, 3).surface, 2);
  EXPECT_DOUBLE_EQ(at(g, 0.5, 0, 0).phi, -0.5);
  EXPECT_DOUBLE_EQ(at(g, 4, 0, 5).phi, 5.0);  // rim corner (1, 0, 1): 3-4-5
  EXPECT_EQ(g.surface_names[2], "c.top");
}

TEST(Primitives, ConeSideAndBase) {
  // radius 1 at z = -1, apex at z = +1: side line rho = (1 - z) / 2, unit normal (2, 1)/sqrt5
  const Geometry g = spec(R"({"cone": {"center": [0, 0, 0], "radius": 1, "height": 2}})");
  const Eval e = at(g, 2, 0, 0);  // rho 2 against 0.5 at z = 0: (2 - 0.5) * 2/sqrt5
  EXPECT_NEAR(e.phi, 1.5 * 2 / std::sqrt(5.0), 1e-15);
  EXPECT_NEAR(e.g[0], 2 / std::sqrt(5.0), 1e-15);
  EXPECT_NEAR(e.g[2], 1 / std::sqrt(5.0), 1e-15);
  EXPECT_EQ(at(g, 0, 0, -3).surface, 1);
  EXPECT_DOUBLE_EQ(at(g, 0, 0, -3).phi, 2.0);
  EXPECT_NEAR(g.volume, M_PI * 2 / 3, 1e-12);
}

TEST(Primitives, TorusAndHalfspace) {
  const Geometry t =
      spec(R"({"torus": {"center": [0, 0, 0], "major_radius": 2, "minor_radius": 0.5}})");
  EXPECT_DOUBLE_EQ(at(t, 2, 0, 0).phi, -0.5);
  EXPECT_DOUBLE_EQ(at(t, 0, 3, 0).phi, 0.5);
  EXPECT_DOUBLE_EQ(at(t, 0, 0, 0).phi, 1.5);
  EXPECT_NEAR(t.volume, 2 * M_PI * M_PI * 2 * 0.25, 1e-12);
  const Geometry h = spec(
      R"({"intersection": [{"halfspace": {"point": [0, 0, 1], "normal": [0, 0, 2]}}, {"sphere": {"radius": 5}}]})");
  EXPECT_DOUBLE_EQ(at(h, 0, 0, 1.5).phi, 0.5);
  EXPECT_EQ(at(h, 0, 0, 1.5).surface, 0);   // the half-space's plane
  EXPECT_EQ(at(h, 0, 0, -4.9).surface, 1);  // near the sphere, far below the plane
}

TEST(Csg, UnionIntersectionDifferencePickTheRightOperand) {
  const std::string a = R"({"sphere": {"center": [0, 0, 0], "radius": 1}})";
  const std::string b = R"({"sphere": {"center": [1.5, 0, 0], "radius": 1}})";
  const Geometry u = spec("{\"union\": [" + a + ", " + b + "]}");
  const Geometry i = spec("{\"intersection\": [" + a + ", " + b + "]}");
  const Geometry d = spec("{\"difference\": [" + a + ", " + b + "]}");
  // at x = -0.5: a gives -0.5, b gives 1.0
  EXPECT_DOUBLE_EQ(at(u, -0.5, 0, 0).phi, -0.5);
  EXPECT_EQ(at(u, -0.5, 0, 0).surface, 0);
  EXPECT_DOUBLE_EQ(at(i, -0.5, 0, 0).phi, 1.0);
  EXPECT_EQ(at(i, -0.5, 0, 0).surface, 1);
  // difference at x = 0.75: a = -0.25, -b = 0.25: the hole's surface, gradient turned around
  const Eval e = at(d, 0.75, 0, 0);
  EXPECT_DOUBLE_EQ(e.phi, 0.25);
  EXPECT_EQ(e.surface, 1);
  EXPECT_DOUBLE_EQ(e.g[0], 1.0);  // -(grad b) = -(-1, 0, 0)
  EXPECT_DOUBLE_EQ(u.lo[0], -1.0);
  EXPECT_DOUBLE_EQ(u.hi[0], 2.5);
  EXPECT_DOUBLE_EQ(i.lo[0], 0.5);
  EXPECT_DOUBLE_EQ(i.hi[0], 1.0);
}

TEST(Transforms, TranslateRotateScale) {
  const Geometry g = spec(
      R"({"box": {"size": [2, 2, 2]}, "scale": 2, "rotate": {"axis": [0, 0, 1], "degrees": 45}, "translate": [10, 0, 0]})");
  // scaled to half-size 2, turned 45 degrees: the face normals point along (1, 1, 0)/sqrt2
  const double d = 3 / std::sqrt(2.0);
  const Eval e = at(g, 10 + d, d, 0);
  EXPECT_NEAR(e.phi, 1.0, 1e-12);
  EXPECT_NEAR(e.g[0], 1 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(e.g[1], 1 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(g.volume, 64.0, 1e-9);
}

TEST(Gradient, MatchesFiniteDifferencesOnTheExamples) {
  for (const char* name : {"sphere", "tube", "torus", "bracket", "rimmed-hole"}) {
    const Geometry g =
        load_geometry(std::string(HEXSMOOTH_SOURCE_DIR) + "/examples/" + name + ".json");
    std::mt19937 rng(7);
    int checked = 0;
    for (int t = 0; t < 2000 && checked < 200; ++t) {
      double p[3];
      for (int a = 0; a < 3; ++a)
        p[a] = std::uniform_real_distribution<double>(g.lo[a], g.hi[a])(rng);
      double grad[3], gd[3];
      int s0, s1;
      const double f = g.eval(p, grad, &s0);
      const double h = 1e-7;
      bool same_branch = true;
      for (int a = 0; a < 3; ++a) {
        double q[3] = {p[0], p[1], p[2]};
        q[a] += h;
        double scratch[3];
        gd[a] = (g.eval(q, scratch, &s1) - f) / h;
        same_branch &= s1 == s0;
      }
      if (!same_branch) continue;  // a CSG kink between p and p + h
      ++checked;
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(gd[a], grad[a], 1e-5) << name << " axis " << a;
    }
    EXPECT_GT(checked, 100) << name;
  }
}

TEST(FaceFunctions, VanishOnTheirSurface) {
  const Geometry g = spec(
      R"({"cylinder": {"radius": 1, "height": 2}, "rotate": {"axis": [1, 0, 0], "degrees": 90}})");
  // axis turned to -y: the side is rho(x, z) = 1, the caps y = -+1
  double grad[3];
  const double side[3] = {0.6, 0.3, 0.8};
  EXPECT_NEAR(g.face(0, side, grad), 0.0, 1e-15);
  const double cap[3] = {0.2, 1.0, 0.1};
  EXPECT_NEAR(g.face(1, cap, grad) * g.face(2, cap, grad), 0.0, 1e-15);
}

void expect_error(const std::string& text, const std::string& message) {
  try {
    parse_geometry(text, "bad.json");
    FAIL() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("bad.json:", 0), 0u) << e.what();
  }
}

TEST(BadSpecs, ClearMessages) {
  expect_error("{\n  \"geometry\": {\"sphere\": {\"radius\": 1,}}\n}",
               "bad.json:2:39: malformed JSON");
  expect_error(R"({"geometry": {"blob": {"radius": 1}}})", "unknown key 'blob'");
  expect_error(R"({"geometry": {"sphere": {"radius": 1, "colour": 2}}})",
               "unknown key 'colour' for sphere");
  expect_error(R"({"geometry": {"sphere": {"radius": -1}}})",
               "/geometry/sphere/radius: must be positive");
  expect_error(R"({"geometry": {"halfspace": {"point": [0, 0, 0], "normal": [0, 0, 1]}}})",
               "unbounded");
  expect_error(
      R"({"geometry": {"intersection": [{"sphere": {"radius": 1}}, {"sphere": {"center": [5, 0, 0], "radius": 1}}]}})",
      "the volume is empty");
  expect_error(R"({"geometry": {"union": [{"sphere": {"radius": 1}}]}})", "at least two shapes");
  expect_error(R"({"shape": {}})", "unknown key 'shape'");
}

}  // namespace
}  // namespace hexsmooth
