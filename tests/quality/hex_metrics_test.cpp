// Edge ratio, skew and volume (kernels/common/hex_metrics.h) on canonical hexes with closed-form
// values, as verdict defines them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

extern "C" {
#include "common/hex_metrics.h"
}

namespace {

struct Hex {
  double c[24];
};

Hex box(double a, double b, double h) {
  const double v[24] = {0, 0, 0, a, 0, 0, a, b, 0, 0, b, 0, 0, 0, h, a, 0, h, a, b, h, 0, b, h};
  Hex x;
  std::memcpy(x.c, v, sizeof v);
  return x;
}

Hex sheared(double s) {  // top face shifted by s along x
  Hex h = box(1, 1, 1);
  for (int k = 4; k < 8; ++k) h.c[3 * k] += s;
  return h;
}

Hex frustum() {  // bottom 1x1 at z = 0, top 2x2 at z = 1, centred: volume (1 + 4 + 2) / 3
  Hex h = box(1, 1, 1);
  for (int k = 4; k < 8; ++k)
    for (int d = 0; d < 2; ++d) h.c[3 * k + d] = 2 * h.c[3 * k + d] - 0.5;
  return h;
}

Hex inside_out() {  // top and bottom swapped
  Hex h = box(1, 1, 1);
  for (int k = 0; k < 8; ++k) h.c[3 * k + 2] = 1 - h.c[3 * k + 2];
  return h;
}

struct Case {
  const char* name;
  Hex hex;
  double edge_ratio, skew, volume;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class HexMetrics : public ::testing::TestWithParam<Case> {};

TEST_P(HexMetrics, MatchClosedForms) {
  const Case& c = GetParam();
  EXPECT_NEAR(hs_hex_edge_ratio(c.hex.c), c.edge_ratio, 1e-14);
  EXPECT_NEAR(hs_hex_skew(c.hex.c), c.skew, 1e-14);
  EXPECT_NEAR(hs_hex_volume(c.hex.c), c.volume, 1e-14);
}

const double s = 0.75;
INSTANTIATE_TEST_SUITE_P(
    Canonical, HexMetrics,
    ::testing::Values(Case{"unit_cube", box(1, 1, 1), 1, 0, 1},
                      Case{"box_1x2x4", box(1, 2, 4), 4, 0, 8},
                      Case{"sheared", sheared(s), std::sqrt(1 + s * s), s / std::sqrt(1 + s * s), 1},
                      Case{"frustum", frustum(), 2, 0, 7.0 / 3.0},
                      Case{"inside_out", inside_out(), 1, 0, -1}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(HexMetrics, DegenerateHexGetsTheWorstValues) {
  Hex h = box(1, 1, 1);
  for (int d = 0; d < 3; ++d) h.c[3 + d] = h.c[d];  // corner 1 on corner 0
  EXPECT_TRUE(std::isinf(hs_hex_edge_ratio(h.c)));
  Hex flat = box(1, 1, 0);  // no height: the third principal axis is zero
  EXPECT_EQ(hs_hex_skew(flat.c), 1.0);
  EXPECT_EQ(hs_hex_volume(flat.c), 0.0);
}

}  // namespace
