// JsBounds (backend/js_bounds.hpp): no hex's Js moves further than its bound, and the reference
// backend's quality sweeps, which compute only the hexes the bounds leave in doubt, give the
// (min Js, inverted) of every hex computed again, to the bit.
#include "backend/js_bounds.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "backend/backend.hpp"
#include "generate/hex_generator.hpp"
#include "geometry/geometry.hpp"
#include "quality/quality.hpp"
#include "smooth/colouring.hpp"
#include "test_support.hpp"

extern "C" {
#include "common/node_ops.h"
}

namespace hexsmooth {
namespace {

using test::ThreadsFor;

// One hex (nodes 0-7), its Js and its bound as JsBounds keeps them.
struct OneHex {
  std::vector<double> x, y, z;
  std::vector<int32_t> nodes{0, 1, 2, 3, 4, 5, 6, 7};
  double js() const { return hs_hex_js_at(x.data(), y.data(), z.data(), nodes.data(), 0); }
};

// A unit cube's corners moved by up to `skew` each: from good hexes to tangled ones.
OneHex random_hex(std::mt19937& rng, double skew) {
  std::uniform_real_distribution<double> d(-skew, skew);
  OneHex h;
  for (int a = 0; a < HS_HEX_CORNERS; ++a) {
    const int bx = (a == 1 || a == 2 || a == 5 || a == 6),
              by = (a == 2 || a == 3 || a == 6 || a == 7);
    h.x.push_back(bx + d(rng)), h.y.push_back(by + d(rng)),
        h.z.push_back(a >= 4 ? 1 + d(rng) : d(rng));
  }
  return h;
}

TEST(JsBounds, NoHexMovesFurtherThanItsBound) {
  std::mt19937 rng(7);
  double tightest = 0;  // the largest change seen, as a fraction of its bound
  for (int trial = 0; trial < 20000; ++trial) {
    OneHex h = random_hex(rng, trial % 2 ? 0.45 : 0.1);
    JsBounds b(8, 1);
    const double js0 = h.js();
    b.computed(0, h.x.data(), h.y.data(), h.z.data(), h.nodes.data());
    // A few steps of random moves, some nodes still, or of one node along one axis (the moves
    // that come nearest the bound): the drift is taken after each step.
    const double step = std::uniform_real_distribution<double>(1e-6, 0.05)(rng);
    std::uniform_real_distribution<double> d(-step, step);
    const bool one_node = trial % 4 >= 2;
    const int axis = trial % 3;
    const double push = d(rng);
    for (int s = 0; s < 3; ++s) {
      for (int a = 0; a < HS_HEX_CORNERS; ++a) {
        if (one_node ? a != trial % 8 : (a + s + trial) % 3 == 0) continue;
        const double dx = one_node ? (axis == 0) * push : d(rng);
        const double dy = one_node ? (axis == 1) * push : d(rng);
        const double dz = one_node ? (axis == 2) * push : d(rng);
        b.moved(a, dx, dy, dz);
        h.x[a] += dx, h.y[a] += dy, h.z[a] += dz;
      }
      b.take_drift(0, h.nodes.data());
      for (int a = 0; a < HS_HEX_CORNERS; ++a) b.forget_drift(a);
    }
    const double js1 = h.js();
    ASSERT_LE(b.low(0, js0), js1) << "trial " << trial;
    ASSERT_GE(b.high(0, js0), js1) << "trial " << trial;
    const double bound = b.high(0, js0) - js0;
    if (bound > 0) tightest = std::max(tightest, std::fabs(js1 - js0) / bound);
  }
  EXPECT_GT(tightest, 0.1);  // the trials come near the bound (one node along an axis: 0.16)
}

TEST(JsBounds, AnUnknownMoveLeavesNoBound) {
  std::mt19937 rng(1);
  OneHex h = random_hex(rng, 0.1);
  JsBounds b(8, 1);
  b.computed(0, h.x.data(), h.y.data(), h.z.data(), h.nodes.data());
  EXPECT_TRUE(b.exact(0));
  b.lost(3);
  b.take_drift(0, h.nodes.data());
  EXPECT_FALSE(b.exact(0));
  EXPECT_LT(b.low(0, 1.0), -1.0);
  EXPECT_GT(b.high(0, -1.0), 1.0);
}

// The reference backend over the default part: after every block of plain Laplacian passes its
// quality_stats equal those of every hex's Js at the downloaded positions.
TEST(JsBounds, QualitySweepsMatchEveryHexComputed) {
  for (int threads : {1, 2}) {
    ThreadsFor t(threads);
    const Geometry g = parse_geometry(default_geometry_json(), "built-in geometry");
    GeneratedMesh gen = generate_hex_mesh(g, size_grid(g, 0, 24));
    const BoundaryModel model = boundary_model(g, gen, false);
    const HexMesh& mesh = gen.mesh;
    const MeshAdjacency adj = MeshAdjacency::build(mesh);
    BackendInput in(mesh, adj);
    in.model = complete_model(&model, mesh.num_nodes());
    in.entity = entity_neighbours(in.model, adj);
    in.sub_passes = SubPassPlan::by_kind(colour_free_nodes(mesh, adj), in.model.kind, false);
    std::unique_ptr<SmoothBackend> backend = make_reference_backend(std::move(in));
    HexMesh now = mesh;
    int64_t inverted_seen = 0;
    for (int block = 0; block < 12; ++block) {
      const int passes = block % 3 + 1;
      for (int p = 0; p < passes; ++p) backend->laplace_pass(LaplaceStep::kPlain);
      if (block == 5) backend->save_positions();
      if (block == 8) backend->restore_positions();
      const QualityStats q = backend->quality_stats();
      backend->download(now);
      const std::vector<double> js = hex_scaled_jacobians(now);
      const double min_js = *std::min_element(js.begin(), js.end());
      const int64_t inverted = std::count_if(js.begin(), js.end(), [](double v) { return v <= 0; });
      EXPECT_TRUE(test::same_bits(std::vector<double>{q.min_js}, std::vector<double>{min_js}))
          << "block " << block << ": " << q.min_js << " against " << min_js;
      EXPECT_EQ(q.inverted, inverted) << "block " << block;
      inverted_seen += inverted;
      // The per-hex values the marking reads are exact again too (now and then: reading them
      // computes every hex, so the bounds of the next sweep start afresh).
      if (block % 4 == 3) {
        EXPECT_TRUE(test::same_bits(backend->hex_quality(), js)) << "block " << block;
      }
    }
    EXPECT_GT(inverted_seen, 0);  // the sweeps had inverted hexes to count
  }
}

}  // namespace
}  // namespace hexsmooth
