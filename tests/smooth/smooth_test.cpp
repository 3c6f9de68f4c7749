// The reference smoother on the shared meshes: quality targets, fixed nodes, and the invariances
// that make the result parallel-consistent (storage order, scale).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "io/mesh_io.hpp"
#include "mesh/structured_grid.hpp"
#include "quality/quality.hpp"
#include "smooth/smoother.hpp"
#include "test_support.hpp"

namespace hexsmooth {
namespace {

QualitySummary quality(const HexMesh& m) { return summarize(m, hex_scaled_jacobians(m), 0.2); }

HexMesh smoothed(HexMesh m, Method method) {
  SmoothOptions o;
  o.method = method;
  smooth_mesh(m, o);
  return m;
}

struct Target {
  const char* file;
  double mesquite_min;  // what Mesquite's ShapeImprover reaches (shared README)
};

void PrintTo(const Target& t, std::ostream* os) { *os << t.file; }

class MesquiteTargets : public ::testing::TestWithParam<Target> {};

TEST_P(MesquiteTargets, GuardedReachesMesquiteWithNoInvertedAndFixedNodesUntouched) {
  const HexMesh in = read_mesh(test::mesquite(GetParam().file));
  const HexMesh out = smoothed(in, Method::kGuarded);
  const QualitySummary before = quality(in), after = quality(out);
  EXPECT_EQ(after.inverted, 0);
  EXPECT_GE(after.min_js, GetParam().mesquite_min);
  EXPECT_GE(after.min_js, before.min_js);
  for (int32_t n = 0; n < in.num_nodes(); ++n)
    if (in.fixed[n]) {
      ASSERT_TRUE(std::memcmp(&in.x[n], &out.x[n], 8) == 0 &&
                  std::memcmp(&in.y[n], &out.y[n], 8) == 0 &&
                  std::memcmp(&in.z[n], &out.z[n], 8) == 0)
          << "fixed node " << n << " moved";
    }
}

INSTANTIATE_TEST_SUITE_P(Shared, MesquiteTargets,
                         ::testing::Values(Target{"hex_5_tangled.vtk", 0.9989},
                                           Target{"pave2.e.vtk", 0.394},
                                           Target{"1000hex-block-internal-bias.vtk", 0.9999},
                                           Target{"large_box_hex_1000.vtk", 0.974},
                                           Target{"par_original_hex_mesh.1.0.vtk", 0.980}),
                         [](const auto& info) { return test::test_name(info.param.file); });

TEST(PaperMethod, UntanglesTheTangledMeshes) {
  for (const char* f : {"hex_5_tangled.vtk", "pave2.e.vtk"}) {
    const HexMesh out = smoothed(read_mesh(test::mesquite(f)), Method::kPaper);
    EXPECT_EQ(quality(out).inverted, 0) << f;
  }
}

// Inputs for the invariance tests: a shared mesh and an odd-sized tangled grid.
std::vector<HexMesh> invariance_inputs() {
  return {read_mesh(test::mesquite("pave2.e.vtk")), make_perturbed_grid(7, 9, 11, 0.65, 17)};
}

TEST(Invariance, StorageOrderDoesNotChangeABit) {
  for (Method method : {Method::kGuarded, Method::kPaper}) {
    for (const HexMesh& in : invariance_inputs()) {
      std::vector<int32_t> nodes(in.num_nodes()), hexes(in.num_hexes());
      std::iota(nodes.begin(), nodes.end(), 0);
      std::iota(hexes.begin(), hexes.end(), 0);
      std::mt19937 rng(123);
      std::shuffle(nodes.begin(), nodes.end(), rng);
      std::shuffle(hexes.begin(), hexes.end(), rng);
      const HexMesh a = smoothed(in, method);
      const HexMesh b = smoothed(permuted(in, nodes, hexes), method);
      for (int32_t n = 0; n < b.num_nodes(); ++n) {
        const int32_t o = nodes[n];  // same global id
        ASSERT_EQ(b.node_gid[n], a.node_gid[o]);
        ASSERT_TRUE(std::memcmp(&a.x[o], &b.x[n], 8) == 0 &&
                    std::memcmp(&a.y[o], &b.y[n], 8) == 0 && std::memcmp(&a.z[o], &b.z[n], 8) == 0)
            << method_name(method) << ": node gid " << a.node_gid[o] << " differs";
      }
    }
  }
}

HexMesh scaled(HexMesh m, double s) {
  for (auto* v : {&m.x, &m.y, &m.z})
    for (double& c : *v) c *= s;
  return m;
}

TEST(Invariance, PowerOfTwoScaleGivesTheScaledResultBitwise) {
  for (Method method : {Method::kGuarded, Method::kPaper}) {
    for (const HexMesh& in : invariance_inputs()) {
      const HexMesh ref = smoothed(in, method);
      for (int e : {-17, 13}) {
        const double s = std::ldexp(1.0, e);
        const HexMesh out = smoothed(scaled(in, s), method);
        EXPECT_TRUE(test::same_bits(scaled(ref, s).x, out.x) &&
                    test::same_bits(scaled(ref, s).y, out.y) &&
                    test::same_bits(scaled(ref, s).z, out.z))
            << method_name(method) << " scale 2^" << e;
      }
    }
  }
}

TEST(Invariance, DecimalScaleGivesTheSameQuality) {
  for (const HexMesh& in : invariance_inputs()) {
    const QualitySummary ref = quality(smoothed(in, Method::kGuarded));
    for (double s : {1e-5, 1e4}) {
      const QualitySummary q = quality(smoothed(scaled(in, s), Method::kGuarded));
      EXPECT_NEAR(q.min_js, ref.min_js, 1e-9) << "scale " << s;
      EXPECT_NEAR(q.mean_js, ref.mean_js, 1e-9) << "scale " << s;
      EXPECT_EQ(q.inverted, ref.inverted);
    }
  }
}

}  // namespace
}  // namespace hexsmooth
