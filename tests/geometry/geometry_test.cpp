// Geometry evaluation against closed forms: phi, gradient and surface id of every primitive and
// CSG operation, transforms, face functions, and bad specs.
#include "geometry/geometry.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <climits>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include "generate/overlay_grid.hpp"
#include "test_support.hpp"
#include "util/errors.hpp"

extern "C" {
#include "common/geometry.h"
}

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
  e.phi = g.phi(p, e.g, &e.surface);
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
      const double f = g.phi(p, grad, &s0);
      const double h = 1e-7;
      bool same_branch = true;
      for (int a = 0; a < 3; ++a) {
        double q[3] = {p[0], p[1], p[2]};
        q[a] += h;
        double scratch[3];
        gd[a] = (g.phi(q, scratch, &s1) - f) / h;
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
  EXPECT_NEAR(g.surface_distance(0, side, grad), 0.0, 1e-15);
  const double cap[3] = {0.2, 1.0, 0.1};
  EXPECT_NEAR(g.surface_distance(1, cap, grad) * g.surface_distance(2, cap, grad), 0.0, 1e-15);
}

void expect_error(const std::string& text, const std::string& message) {
  EXPECT_THROW_MSG(parse_geometry(text, "bad.json"), InputError, "bad.json:") << text;
  EXPECT_THROW_MSG(parse_geometry(text, "bad.json"), InputError, message) << text;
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

// The message of the InputError that `text` must raise: names the file, one line, printable, short.
std::string error_of(const std::string& text) {
  try {
    parse_geometry(text, "bad.json");
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("bad.json:", 0), 0u) << what;
    EXPECT_LE(what.size(), 400u) << "an error message must stay short";
    for (const char c : what)
      EXPECT_TRUE(c >= 0x20 && c < 0x7f) << "not one printable line: " << what;
    return what;
  }
  ADD_FAILURE() << "accepted: " << text.substr(0, 200);
  return "";
}

// EXPECT_THROW with the message: InputError whose text contains `message`.
#define EXPECT_INPUT_ERROR(text, message)                  \
  do {                                                     \
    const std::string what_ = error_of(text);              \
    EXPECT_NE(what_.find(message), std::string::npos)      \
        << "expected '" << (message) << "' in: " << what_; \
  } while (0)

// union [s(n-1), union [s(n-2), ... union [s0, base]]]: every list's second item is itself a list,
// so each level keeps one more value on the evaluator's stack: n unions need n + 1 values.
std::string right_chain(int n) {
  std::string s = R"({"sphere": {"center": [0, 0, 0.5], "radius": 1}})";
  for (int i = 0; i < n; ++i)
    s = R"({"union": [{"sphere": {"center": [)" + std::to_string(0.125 * (i + 1)) +
        R"(, 0, 0], "radius": 1}}, )" + s + "]}";
  return "{\"geometry\": " + s + "}";
}

// union [union [... union [s, s] ..., s], s]: as deep, but two values on the stack at most.
std::string left_chain(int n, bool centre) {
  const std::string leaf =
      centre ? R"({"sphere": {"center": [0, 0, 0], "radius": 1}})" : R"({"sphere": {"radius": 1}})";
  std::string s = leaf;
  for (int i = 0; i < n; ++i) s = "{\"union\": [" + s + ", " + leaf + "]}";
  return "{\"geometry\": " + s + "}";
}

TEST(Limits, EvaluatorStackExactlyAtTheBoundIsAcceptedAndEvaluatesRight) {
  const int n = HS_GEOM_MAX_STACK - 1;  // needs HS_GEOM_MAX_STACK values: the largest accepted
  const Geometry g = parse_geometry(right_chain(n), "chain.json");
  EXPECT_EQ(g.buffers.count, 2 * n + 1);
  std::mt19937 rng(11);
  for (int t = 0; t < 200; ++t) {
    double p[3];
    for (double& x : p) x = std::uniform_real_distribution<double>(-2, 5)(rng);
    // union = min over the spheres; ties go to the earlier operand (the evaluator takes b only
    // when strictly smaller)
    auto dist = [&](double x, double z) {  // as the evaluator computes it (identity frame)
      const double d[3] = {p[0] - x, p[1], p[2] - z};
      return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - 1;
    };
    double best = dist(0, 0.5);
    int best_id = n;  // the base sphere is emitted last
    for (int i = 0; i < n; ++i) {
      const double d = dist(0.125 * (i + 1), 0);
      if (d <= best) best = d, best_id = n - 1 - i;  // sphere i is emitted (n - 1 - i)th
    }
    double grad[3];
    int surface = -1;
    const double phi = g.phi(p, grad, &surface);
    EXPECT_DOUBLE_EQ(phi, best);
    EXPECT_EQ(surface, best_id);
  }
}

TEST(Limits, EvaluatorStackOnePastTheBoundIsRefusedWithThePath) {
  const std::string what = error_of(right_chain(HS_GEOM_MAX_STACK));
  EXPECT_NE(what.find("/geometry/union/1/union/1/"), std::string::npos) << what;
  EXPECT_NE(what.find("needs more than 32 values on the evaluator's stack"), std::string::npos)
      << what;
  EXPECT_INPUT_ERROR(right_chain(HS_GEOM_MAX_STACK + 8), "evaluator's stack");
}

TEST(Limits, JsonNestingIsRefusedBeforeAnythingRecursesOnIt) {
  // At the bound (100 levels: 48 lists of a list, the last sphere's centre) is fine; one more not.
  EXPECT_EQ(parse_geometry(left_chain(48, true), "deep.json").buffers.count, 97);
  EXPECT_INPUT_ERROR(left_chain(49, false), "nested more than 100 levels");
  EXPECT_INPUT_ERROR("{\"geometry\": " + std::string(10000, '[') + std::string(10000, ']') + "}",
                     "bad.json: /geometry/0/0/");
  EXPECT_INPUT_ERROR("{\"geometry\": " + std::string(100000, '['), "nested more than 100 levels");
  std::string objects;
  for (int i = 0; i < 10000; ++i) objects += "{\"union\": [";
  EXPECT_INPUT_ERROR("{\"geometry\": " + objects, "nested more than 100 levels");
}

TEST(Limits, MessagesNeverEchoLargeValuesOrLineBreaks) {
  std::string list = "[0";
  for (int i = 0; i < 100000; ++i) list += ", 1";
  EXPECT_INPUT_ERROR(R"({"geometry": {"sphere": {"radius": )" + list + "]}}}",
                     "/geometry/sphere/radius: expected a number, found a list of 100001");
  EXPECT_INPUT_ERROR(R"({"geometry": {"sphere": {"radius": 1, "a\nb": 2}}})",
                     "unknown key 'a?b' for sphere");
  EXPECT_INPUT_ERROR(
      R"({"geometry": {"sphere": {"radius": 1, ")" + std::string(5000, 'k') + "\": 2}}}",
      "unknown key 'kkkk");
  EXPECT_INPUT_ERROR(
      "{\"geometry\": {\"sphere\": {\"radius\": \"" + std::string(5000, 'x') + "\"}}}",
      "expected a number, found the string \"xxxx");
  // malformed JSON: the parser's "last read" token is cut short and made printable
  EXPECT_INPUT_ERROR("{\"geometry\": \"" + std::string(5000, 'y') + "\xff\"}", "malformed JSON");
  EXPECT_INPUT_ERROR(
      "\x7f"
      "ELF\x02\x01\x01\x00\x00\xfe\xff",
      "bad.json:1:1: malformed JSON");
  EXPECT_INPUT_ERROR(std::string("{\"name\": \"caf\xc3\x28\"}"), "malformed JSON");
}

TEST(Limits, NumbersOutOfRange) {
  EXPECT_INPUT_ERROR(R"({"geometry": {"sphere": {"radius": 1e999}}})",
                     "bad.json: /geometry/sphere/radius: number out of range");
  EXPECT_INPUT_ERROR(R"({"geometry": {"sphere": {"center": [0, -1e999, 0], "radius": 1}}})",
                     "/geometry/sphere/center/1: number out of range");
  EXPECT_INPUT_ERROR(R"({"geometry": {"sphere": {"center": [1e300, 0, 0], "radius": 1}}})",
                     "/geometry/sphere/center/0: out of range");
  EXPECT_INPUT_ERROR(R"({"geometry": {"sphere": {"radius": 1e300}}})",
                     "/geometry/sphere/radius: out of range");
  EXPECT_INPUT_ERROR(R"({"geometry": {"sphere": {"radius": 1e-200}}})",
                     "/geometry/sphere/radius: too small");
  EXPECT_INPUT_ERROR(R"({"geometry": {"sphere": {"radius": 0}}})",
                     "/geometry/sphere/radius: must be positive");
  EXPECT_INPUT_ERROR(R"({"geometry": {"box": {"size": [1, 0, 1]}}})",
                     "/geometry/box/size/1: must be positive");
  EXPECT_INPUT_ERROR(R"({"geometry": {"sphere": {"radius": "1"}}})",
                     "/geometry/sphere/radius: expected a number, found the string \"1\"");
  EXPECT_INPUT_ERROR(R"({"geometry": {"sphere": {"radius": true}}})",
                     "/geometry/sphere/radius: expected a number, found true");
  EXPECT_INPUT_ERROR(R"({"geometry": {"sphere": {"center": [1, 2], "radius": 1}}})",
                     "/geometry/sphere/center: expected [x, y, z], found a list of 2");
  EXPECT_INPUT_ERROR(R"({"geometry": {"sphere": {"radius": 1}, "translate": [1, 2, 3, 4]}})",
                     "/geometry/translate: expected [x, y, z], found a list of 4");
  EXPECT_INPUT_ERROR(R"({"volume": -3, "geometry": {"sphere": {"radius": 1}}})",
                     "/volume: must be positive");
  EXPECT_INPUT_ERROR(R"({"volume": 1e999, "geometry": {"sphere": {"radius": 1}}})",
                     "/volume: number out of range");
  // scales multiply: each is in range, the product is not
  EXPECT_INPUT_ERROR(
      R"({"geometry": {"union": [{"sphere": {"radius": 1}, "scale": 1e-10}, {"sphere": {"radius": 1}}], "scale": 1e-10}})",
      "/geometry/union/0/sphere: the transforms scale it by 1e-20");
  EXPECT_INPUT_ERROR(R"({"geometry": {"sphere": {"radius": 1e9}, "scale": 1e9}})",
                     "/geometry/sphere: reaches 1e+18");
  // a part far smaller than its distance from the origin: the grid could not resolve it
  EXPECT_INPUT_ERROR(R"({"geometry": {"sphere": {"center": [1e11, 0, 0], "radius": 1e-3}}})",
                     "bad.json: /geometry: the geometry (2e-03 across) is too small for its "
                     "distance from the origin (1e+11)");
}

TEST(Limits, DuplicateKeysAreRefusedWithThePath) {
  EXPECT_INPUT_ERROR(R"({"geometry": {"sphere": {"radius": 1, "radius": 2}}})",
                     "bad.json: /geometry/sphere: duplicate key 'radius'");
  EXPECT_INPUT_ERROR(R"({"geometry": {"sphere": {"radius": 1}}, "geometry": {"box": {}}})",
                     "bad.json: duplicate key 'geometry'");
  EXPECT_INPUT_ERROR(
      R"({"geometry": {"union": [{"sphere": {"radius": 1}}, {"box": {"size": [1, 1, 1]}, "translate": [0, 0, 0], "translate": [1, 0, 0]}]}})",
      "/geometry/union/1: duplicate key 'translate'");
}

TEST(Limits, TypesOfNamesAndTheDocument) {
  EXPECT_INPUT_ERROR(R"({"name": 5, "geometry": {"sphere": {"radius": 1}}})",
                     "bad.json: /name: expected a string, found 5");
  EXPECT_INPUT_ERROR(R"({"description": [], "geometry": {"sphere": {"radius": 1}}})",
                     "/description: expected a string");
  EXPECT_INPUT_ERROR(R"({"geometry": {"sphere": {"radius": 1}, "name": {}}})",
                     "/geometry/name: expected a string, found an object");
  EXPECT_INPUT_ERROR(
      R"({"geometry": {"union": [{"sphere": {"radius": 1}}, {"sphere": {"radius": 1}}], "surfaces": ["a"]}})",
      "/geometry: 'surfaces' names a primitive's surfaces");
  EXPECT_INPUT_ERROR("[1, 2]",
                     "bad.json: expected an object with a \"geometry\", found a list of 2");
  EXPECT_INPUT_ERROR("", "bad.json:1:1: malformed JSON");
  EXPECT_INPUT_ERROR("   \n ", "malformed JSON");
  EXPECT_INPUT_ERROR("{}", "bad.json: no \"geometry\"");
}

TEST(Limits, DegenerateShapes) {
  EXPECT_INPUT_ERROR(
      R"({"geometry": {"box": {"size": [1, 1, 1]}, "rotate": {"axis": [0, 0, 0], "degrees": 30}}})",
      "/geometry/rotate/axis: the vector must not be zero");
  // squares of these underflow to 0: the axis would normalize to NaN
  EXPECT_INPUT_ERROR(
      R"({"geometry": {"box": {"size": [1, 1, 1]}, "rotate": {"axis": [1e-200, 1e-200, 0], "degrees": 30}}})",
      "/geometry/rotate/axis: too short");
  EXPECT_INPUT_ERROR(
      R"({"geometry": {"cylinder": {"radius": 1, "height": 1, "axis": [0, 1e-300, 0]}}})",
      "/geometry/cylinder/axis: too short");
  EXPECT_INPUT_ERROR(
      R"({"geometry": {"intersection": [{"halfspace": {"point": [0, 0, 0], "normal": [0, 0, 1]}}, {"halfspace": {"point": [0, 0, 0], "normal": [1, 0, 0]}}]}})",
      "unbounded");
}

TEST(Limits, PrimitiveCount) {
  auto wide = [](int n) {
    std::string s = "{\"geometry\": {\"union\": [";
    for (int i = 0; i < n; ++i) s += std::string(i ? ", " : "") + R"({"sphere": {"radius": 1}})";
    return s + "]}}";
  };
  EXPECT_EQ(parse_geometry(wide(1000), "wide.json").buffers.count, 1999);
  EXPECT_INPUT_ERROR(wide(1001), "/geometry/union/1000/sphere: more than 1000 primitives");
}

TEST(Limits, LoadGeometryRefusesDirectoriesAndHugeFiles) {
  try {
    load_geometry(HEXSMOOTH_SOURCE_DIR);
    ADD_FAILURE() << "a directory was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
  const std::string big = ::testing::TempDir() + "/hexsmooth_big_spec.json";
  {
    std::ofstream f(big, std::ios::binary);
    const std::string spaces(1 << 20, ' ');
    for (int i = 0; i < 17; ++i) f << spaces;
    f << R"({"geometry": {"sphere": {"radius": 1}}})";
  }
  try {
    load_geometry(big);
    ADD_FAILURE() << "a 17 MiB spec was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(big + ": larger than 16 MiB"), std::string::npos)
        << e.what();
  }
  std::remove(big.c_str());
}

TEST(MemoryGuard, NeverTrustsTheVolumeInTheFile) {
  // The claimed volume would make the mesh look tiny; the grid of 1202^3 cells is what would be
  // allocated (and every cell may become a hex).
  const Geometry g =
      parse_geometry(R"({"volume": 1e-9, "geometry": {"sphere": {"radius": 1}}})", "v.json");
  try {
    size_grid(g, 0, 1200);
    ADD_FAILURE() << "a grid of 1.7e9 cells was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--cells 1200: a grid of 1202 x 1202 x 1202 = 1.74e+09 "
                                         "cells would need about"),
              std::string::npos)
        << e.what();
  }
  const GridSize s = size_grid(g, 0, 16);  // sizing itself is unchanged
  EXPECT_EQ(s.nx, 18);
}

TEST(MemoryGuard, CellCountsUseCheckedArithmetic) {
  GridSize s;
  s.nx = INT_MAX, s.ny = 1, s.nz = 1;
  EXPECT_EQ(s.points(), (int64_t(INT_MAX) + 1) * 4);
  s.nx = s.ny = s.nz = INT_MAX;
  EXPECT_THROW(s.cells(), std::overflow_error);
  EXPECT_THROW(s.points(), std::overflow_error);
  const Geometry g = parse_geometry(R"({"geometry": {"sphere": {"radius": 1}}})", "s.json");
  try {
    size_grid(g, 1e-300, 0);
    ADD_FAILURE() << "a cell size of 1e-300 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--cell-size 1e-300: more than"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hexsmooth
