// Edge ratio, skew and volume (kernels/common/hex_metrics.h) on canonical hexes with closed-form
// values, as verdict defines them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/hex_quality.h"
#include "io/mesh_io.hpp"
#include "test_support.hpp"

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

// verdict's hex volume: det of the principal axes / 64, the Jacobian at the centre; it is exact
// only for parallelepipeds, where hs_hex_volume (the exact integral) agrees with it.
double verdict_volume(const double c[24]) {
  double x[3][3];
  for (int a = 0; a < 3; ++a) hs_hex_principal_axis(c, a, x[a]);
  return (x[0][0] * (x[1][1] * x[2][2] - x[1][2] * x[2][1]) +
          x[0][1] * (x[1][2] * x[2][0] - x[1][0] * x[2][2]) +
          x[0][2] * (x[1][0] * x[2][1] - x[1][1] * x[2][0])) /
         64.0;
}

TEST(HexMetrics, VolumeIsExactWhereVerdictsCentreRuleIsNot) {
  const Hex s = sheared(0.75), f = frustum();
  EXPECT_NEAR(verdict_volume(s.c), hs_hex_volume(s.c), 1e-15);  // a parallelepiped
  EXPECT_NEAR(verdict_volume(f.c), 2.25, 1e-15);                // centre rule: 1.5^2
  EXPECT_NEAR(hs_hex_volume(f.c), 7.0 / 3.0, 1e-15);            // the frustum's volume
  // Exact volumes of a tangled partition of the box [0,10]^3 add up to its volume.
  const hexsmooth::HexMesh m =
      hexsmooth::read_mesh(hexsmooth::test::mesquite("hex_5_tangled.vtk"));
  double sum = 0, c[24];
  for (int h = 0; h < m.num_hexes(); ++h) {
    m.hex_coords(h, c);
    sum += hs_hex_volume(c);
  }
  EXPECT_NEAR(sum, 1000.0, 1e-9);
}

// Against VTK 9's verdict (vtkMeshQuality) on every hex of a real mesh: the values VTK computed
// are in tests/data/vtk9/pave2-verdict-metrics.csv (make_files.py there). Volume is compared with
// verdict's centre rule (see above).
TEST(HexMetrics, AgreeWithVtkVerdictOnPave2) {
  const hexsmooth::HexMesh mesh = hexsmooth::read_mesh(hexsmooth::test::mesquite("pave2.e.vtk"));
  std::ifstream f(std::string(HEXSMOOTH_DATA_DIR) + "/vtk9/pave2-verdict-metrics.csv");
  std::string line;
  std::getline(f, line);
  int rows = 0;
  double c[24];
  while (std::getline(f, line)) {
    std::istringstream in(line);
    int cell;
    char comma;
    double js, ratio, skew, volume;
    in >> cell >> comma >> js >> comma >> ratio >> comma >> skew >> comma >> volume;
    ASSERT_TRUE(in) << line;
    mesh.hex_coords(cell, c);
    EXPECT_NEAR(hs_hex_scaled_jacobian(c), js, 1e-12) << "hex " << cell;
    // VTK 9.1's edge ratio is not always longest/shortest edge (hex 11: edge 4-5 over edge 3-7,
    // 4.541, while edge lengths range 0.365..1.810, ratio 4.958): never above ours, though.
    EXPECT_LE(ratio, hs_hex_edge_ratio(c) * (1 + 1e-12)) << "hex " << cell;
    EXPECT_NEAR(hs_hex_skew(c), skew, 1e-12) << "hex " << cell;
    EXPECT_NEAR(verdict_volume(c), volume, 1e-12 * std::fabs(volume)) << "hex " << cell;
    ++rows;
  }
  EXPECT_EQ(rows, mesh.num_hexes());
}

}  // namespace
