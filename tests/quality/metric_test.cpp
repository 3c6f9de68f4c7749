// Scaled Jacobian and nodal objective on canonical hexes (paper eqs. 1-6).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

extern "C" {
#include "common/hex_quality.h"
}

namespace {

struct Hex {
  double c[24];
};

Hex unit_cube() {
  const double v[24] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
  Hex h;
  std::memcpy(h.c, v, sizeof v);
  return h;
}

// Top face shifted by s in x: corners see the angle between (1,0,0) and (s,0,1).
Hex sheared(double s) {
  Hex h = unit_cube();
  for (int k = 4; k < 8; ++k) h.c[3 * k] += s;
  return h;
}

struct MetricCase {
  const char* name;
  Hex hex;
  double expected_min;
};

void PrintTo(const MetricCase& c, std::ostream* os) { *os << c.name; }

class MetricTable : public ::testing::TestWithParam<MetricCase> {};

TEST_P(MetricTable, HexValueMatchesHandComputed) {
  const MetricCase& c = GetParam();
  EXPECT_NEAR(hs_hex_scaled_jacobian(c.hex.c), c.expected_min, 1e-15) << c.name;
}

Hex flattened() {  // top face in the bottom plane, shifted by half an edge: zero volume, no zero
                   // edge
  Hex h = unit_cube();
  for (int k = 4; k < 8; ++k) h.c[3 * k + 2] = 0.0, h.c[3 * k] += 0.5;
  return h;
}

Hex inside_out() {  // top and bottom swapped: every corner is -1
  Hex h = unit_cube();
  for (int k = 0; k < 8; ++k) h.c[3 * k + 2] = k < 4 ? 1.0 : 0.0;
  return h;
}

Hex one_corner_pushed_in() {  // corner 6 pulled to the cube centre (0.5,0.5,0.5)
  Hex h = unit_cube();
  h.c[18] = h.c[19] = h.c[20] = 0.5;
  return h;
}

INSTANTIATE_TEST_SUITE_P(
    Canonical, MetricTable,
    ::testing::Values(MetricCase{"unit cube", unit_cube(), 1.0},
                      // shear s: det = 1/sqrt(1+s^2) at the corners whose edges include the slant
                      MetricCase{"sheared 0.5", sheared(0.5), 1.0 / std::sqrt(1.25)},
                      MetricCase{"sheared 1", sheared(1.0), 1.0 / std::sqrt(2.0)},
                      MetricCase{"flattened", flattened(), 0.0},
                      MetricCase{"inside out", inside_out(), -1.0},
                      // corner 6: unit edges (1,-1,1),(-1,1,1),(1,1,-1) / sqrt3, det -4 / 3sqrt3
                      MetricCase{"corner pulled in", one_corner_pushed_in(),
                                 -4.0 / (3.0 * std::sqrt(3.0))}),
    [](const auto& info) {
      std::string n = info.param.name;
      for (char& ch : n)
        if (ch == ' ' || ch == '.') ch = '_';
      return n;
    });

TEST(Metric, UnitCubeIsOneAtEveryCorner) {
  Hex h = unit_cube();
  for (int k = 0; k < 8; ++k) {
    double e_s;
    EXPECT_EQ(hs_corner_scaled_jacobian(h.c, k, &e_s), 1.0) << "corner " << k;
    EXPECT_EQ(e_s, 1.0);
  }
}

TEST(Metric, DegenerateEdgeIsWorstValueNotNaN) {
  Hex h = unit_cube();
  h.c[3] = h.c[4] = h.c[5] = 0.0;  // node 1 on node 0: edge 0-1 has zero length
  double e_s;
  EXPECT_EQ(hs_corner_scaled_jacobian(h.c, 0, &e_s), -1.0);
  EXPECT_EQ(e_s, 0.0);
  EXPECT_EQ(hs_hex_scaled_jacobian(h.c), -1.0);
  EXPECT_EQ(hs_corner_objective(h.c, 0, 1.0), -1.0);
}

TEST(Metric, ScaleInvariance) {
  const Hex base = one_corner_pushed_in();
  Hex skew = sheared(0.3);
  skew.c[20] += 0.17;  // no symmetry left
  for (const Hex& h0 : {base, skew}) {
    for (double scale : {1e-5, 1e4, std::ldexp(1.0, -17), std::ldexp(1.0, 13)}) {
      Hex h = h0;
      for (double& v : h.c) v *= scale;
      int exponent;
      const bool power_of_two = std::frexp(scale, &exponent) == 0.5;
      for (int k = 0; k < 8; ++k) {
        double e0, e1;
        const double q0 = hs_corner_scaled_jacobian(h0.c, k, &e0);
        const double q1 = hs_corner_scaled_jacobian(h.c, k, &e1);
        if (power_of_two)
          EXPECT_EQ(q0, q1) << "scale " << scale << " corner " << k;
        else
          EXPECT_NEAR(q0, q1, 1e-12) << "scale " << scale << " corner " << k;
      }
    }
  }
}

TEST(Metric, SizeFactorEq5) {
  EXPECT_EQ(hs_size_factor(1.0, 1.0), 1.0);
  EXPECT_EQ(hs_size_factor(0.5, 2.0), 0.25);  // e_s <= S_t: e_s / S_t
  EXPECT_EQ(hs_size_factor(4.0, 2.0), 0.5);   // e_s > S_t: S_t / e_s
}

TEST(Metric, CornerObjectiveAppliesSizeFactorEq4) {
  Hex h = unit_cube();
  for (double& v : h.c) v *= 2.0;                    // edges of 2
  EXPECT_EQ(hs_corner_objective(h.c, 3, 4.0), 0.5);  // S_f = 2/4
  EXPECT_EQ(hs_corner_objective(h.c, 3, 1.0), 0.5);  // S_f = 1/2
  EXPECT_EQ(hs_corner_objective(h.c, 3, 0.0), 1.0);  // no size factor
  Hex s = sheared(1.0);                              // corner 0: e_s = 1, det 1/sqrt2
  EXPECT_NEAR(hs_corner_objective(s.c, 0, 2.0), 0.5 / std::sqrt(2.0), 1e-15);
}

TEST(Metric, CornerVolumeRatioSeesFlatCornersTheScaledJacobianDoesNot) {
  Hex h = unit_cube();
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(hs_corner_volume_ratio(h.c, k, 1.0, 0), 1.0) << "corner " << k;
    EXPECT_EQ(hs_corner_volume_ratio(h.c, k, 2.0, 0), 0.125) << "corner " << k;
  }
  Hex flat = unit_cube();
  for (int k = 4; k < 8; ++k) flat.c[3 * k + 2] = 0.0078125;  // 1/128 of a cell high
  EXPECT_EQ(hs_corner_scaled_jacobian(flat.c, 0, 0), 1.0);
  EXPECT_EQ(hs_corner_volume_ratio(flat.c, 0, 1.0, 0), 0.0078125);
  double q = 0;
  hs_corner_volume_ratio(flat.c, 0, 1.0, &q);  // the scaled Jacobian from the same edges
  EXPECT_EQ(q, 1.0);
  Hex inverted = unit_cube();
  inverted.c[2] = 2.0;  // node 0 above the top face
  EXPECT_EQ(hs_corner_volume_ratio(inverted.c, 0, 1.0, 0), -1.0);
}

TEST(Metric, CornerVolumeRatioIsAffineInTheCornersNode) {
  // Node 0 moved along a line: the value at the midpoint is the mean of the ends (dyadic
  // coordinates, so exactly), at its own corner and at a neighbour's.
  auto at = [](double t, int corner) {
    Hex h = sheared(0.25);
    h.c[0] = 0.5 * t, h.c[1] = -0.25 * t, h.c[2] = 0.75 * t;
    return hs_corner_volume_ratio(h.c, corner, 1.0, 0);
  };
  for (int corner : {0, 1, 3, 4})
    EXPECT_EQ(at(0.5, corner), 0.5 * (at(0.0, corner) + at(1.0, corner)));
}

}  // namespace
