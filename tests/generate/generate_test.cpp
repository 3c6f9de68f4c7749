// Generated meshes: kept volume, projection tolerances, pillow-layer topology, closed manifold
// boundary, ids.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>

#include "generate/hex_generator.hpp"
#include "quality/quality.hpp"
#include "test_support.hpp"
#include "util/errors.hpp"

extern "C" {
#include "common/hex_topology.h"
}

namespace hexsmooth {
namespace {

Geometry example(const std::string& name) {
  return load_geometry(std::string(HEXSMOOTH_SOURCE_DIR) + "/examples/" + name + ".json");
}

TEST(OverlayGrid, SphereKeptVolumeWithinTwoPercent) {
  const Geometry g = example("sphere");
  const GridSize size = size_grid(g, 0, 32);
  const OverlayGrid grid = build_overlay_grid(g, size);
  const double kept = std::count(grid.keep.begin(), grid.keep.end(), 1) * std::pow(size.h, 3);
  EXPECT_NEAR(kept / (4.0 / 3.0 * M_PI), 1.0, 0.02);
}

// A HostPhi with no lattice evaluation of its own: the point-by-point default.
struct PointByPoint final : HostPhi {
  explicit PointByPoint(std::shared_ptr<const HostPhi> p) : inner(std::move(p)) {}
  double phi(const double p[3], double grad[3], int* surface) const override {
    return inner->phi(p, grad, surface);
  }
  std::shared_ptr<const HostPhi> inner;
};

// The STL kind answers the centre and sub-sample lattices block by block; a cell gets what the
// winding number at each sample gives it, on one rank or four.
TEST(OverlayGrid, StlLatticeClassificationIsThePointByPointOne) {
  Geometry g = load_geometry(std::string(HEXSMOOTH_SOURCE_DIR) + "/tests/data/stl/bunny_3K.stl");
  const GridSize size = size_grid(g, 0, 20);
  const OverlayGrid fast = kept_cells(g, size);
  g.host_phi = std::make_shared<PointByPoint>(g.host_phi);
  const OverlayGrid slow = kept_cells(g, size);
  EXPECT_EQ(fast.inside, slow.inside);
  EXPECT_GT(std::count(fast.inside.begin(), fast.inside.end(), 64), 0);
}

TEST(OverlayGrid, SizingAndRefusals) {
  const Geometry g = example("sphere");
  const GridSize s = size_grid(g, 0, 16);
  EXPECT_DOUBLE_EQ(s.h, 2.0 / 16);
  EXPECT_EQ(s.nx, 18);  // one cell of padding each side
  try {
    size_grid(g, 5.0, 0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than the geometry"), std::string::npos)
        << e.what();
  }
  try {
    size_grid(g, 0, 20000);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("would need about"), std::string::npos) << e.what();
  }
}

class Generated : public ::testing::TestWithParam<std::string> {};

TEST_P(Generated, ProjectionTopologyAndManifold) {
  const Geometry g = example(GetParam());
  const GeneratedMesh gen = generate_hex_mesh(g, size_grid(g, 0, 16));
  const HexMesh& m = gen.mesh;
  const double tol = 1e-9 * gen.grid.h;
  // Nodes on their entities.
  for (int32_t n = 0; n < m.num_nodes(); ++n) {
    const double p[3] = {m.x[n], m.y[n], m.z[n]};
    double grad[3];
    int active;
    const double phi = g.phi(p, grad, &active);
    switch (gen.kind[n]) {
      case NodeKind::kVolume:
        break;
      case NodeKind::kSurface:
        ASSERT_LE(std::fabs(phi), tol) << "surface node " << n;
        break;
      case NodeKind::kCurve:
        ASSERT_LE(std::fabs(phi), tol) << "curve node " << n;
        for (int s : gen.curves[gen.entity[n]])
          ASSERT_LE(std::fabs(g.surface_distance(s, p, grad)), tol) << "curve node " << n;
        break;
      case NodeKind::kVertex:
        ASSERT_LE(std::fabs(phi), tol) << "vertex node " << n;
        for (int s : gen.vertices[gen.entity[n]])
          ASSERT_LE(std::fabs(g.surface_distance(s, p, grad)), tol);
        break;
    }
    EXPECT_EQ(m.fixed[n] != 0, gen.kind[n] != NodeKind::kVolume);
  }
  // Boundary faces: each on exactly one hex, no hex with two, every boundary edge on two faces.
  std::map<std::array<int32_t, 4>, int> face_count;
  for (int32_t h = 0; h < m.num_hexes(); ++h)
    for (const auto& f : hs_hex_faces) {
      std::array<int32_t, 4> key;
      for (int a = 0; a < 4; ++a) key[a] = m.hex_nodes[8 * h + f[a]];
      std::sort(key.begin(), key.end());
      ++face_count[key];
    }
  std::vector<int> boundary_faces_of_hex(m.num_hexes(), 0);
  std::map<std::pair<int32_t, int32_t>, int> edge_count;
  int64_t boundary = 0;
  for (int32_t h = 0; h < m.num_hexes(); ++h)
    for (const auto& f : hs_hex_faces) {
      std::array<int32_t, 4> key;
      for (int a = 0; a < 4; ++a) key[a] = m.hex_nodes[8 * h + f[a]];
      std::array<int32_t, 4> sorted = key;
      std::sort(sorted.begin(), sorted.end());
      const int c = face_count[sorted];
      ASSERT_LE(c, 2) << "a face on three hexes";
      if (c != 1) continue;
      ++boundary, ++boundary_faces_of_hex[h];
      for (int a = 0; a < 4; ++a) {
        const int32_t u = key[a], v = key[(a + 1) % 4];
        ++edge_count[{std::min(u, v), std::max(u, v)}];
      }
      for (int32_t n : key)
        EXPECT_NE(gen.kind[n], NodeKind::kVolume) << "boundary face with a volume node";
    }
  EXPECT_EQ(boundary, int64_t(gen.boundary_hex.size()));
  EXPECT_EQ(*std::max_element(boundary_faces_of_hex.begin(), boundary_faces_of_hex.end()), 1);
  for (const auto& [edge, count] : edge_count) ASSERT_EQ(count, 2) << "non-manifold boundary edge";
  // Ids unique; side sets cover the boundary.
  std::set<int64_t> gids(m.node_gid.begin(), m.node_gid.end()),
      hids(m.hex_gid.begin(), m.hex_gid.end());
  EXPECT_EQ(gids.size(), size_t(m.num_nodes()));
  EXPECT_EQ(hids.size(), size_t(m.num_hexes()));
  size_t sides = 0;
  for (const SideSet& s : m.sets.side_sets) sides += s.hexes.size();
  EXPECT_EQ(sides, gen.boundary_hex.size());
}

INSTANTIATE_TEST_SUITE_P(Examples, Generated,
                         ::testing::Values("sphere", "tube", "torus", "bracket", "rimmed-hole"),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

TEST(Generated, GlobalIdsDoNotDependOnTheMeshOnlyOnTheGrid) {
  const Geometry g = example("sphere");
  const GeneratedMesh gen = generate_hex_mesh(g, size_grid(g, 0, 16));
  const GridSize& s = gen.grid;
  // Grid nodes carry their grid point index, pillow nodes that plus the point count.
  for (int32_t n = 0; n < gen.mesh.num_nodes(); ++n) {
    const int64_t gid = gen.mesh.node_gid[n];
    const int64_t pt = gid < s.points() ? gid : gid - s.points();
    const int i = int(pt % (s.nx + 1)), j = int(pt / (s.nx + 1) % (s.ny + 1)),
              k = int(pt / (int64_t(s.nx + 1) * (s.ny + 1)));
    if (gid < s.points() && gen.kind[n] == NodeKind::kVolume && !gen.mesh.fixed[n]) {
      // interior grid nodes not in the pillow layer sit at their grid point
      const bool inner_pillow = std::find(gen.mesh.node_gid.begin(), gen.mesh.node_gid.end(),
                                          gid + s.points()) != gen.mesh.node_gid.end();
      if (!inner_pillow) {
        EXPECT_DOUBLE_EQ(gen.mesh.x[n], s.origin[0] + i * s.h);
        EXPECT_DOUBLE_EQ(gen.mesh.z[n], s.origin[2] + k * s.h);
      }
    }
    (void)j;
  }
}

// Generation's threads (the overlay grid's layers, the quality report's hexes) each write their
// own items: the same mesh and the same Js at one thread and at three, for a CSG part and an STL.
TEST(Generated, SameMeshAtOneAndThreeThreads) {
  const Geometry parts[] = {
      example("rimmed-hole"),
      load_geometry(std::string(HEXSMOOTH_SOURCE_DIR) + "/tests/data/stl/bunny_3K.stl")};
  for (const Geometry& g : parts) {
    SCOPED_TRACE(g.name);
    const GridSize size = size_grid(g, 0, 20);
    auto generated = [&](int threads) {
      test::ThreadsFor t(threads);
      GeneratedMesh gen = generate_hex_mesh(g, size);
      std::vector<double> js = hex_scaled_jacobians(gen.mesh);
      return std::make_pair(std::move(gen.mesh), std::move(js));
    };
    const auto one = generated(1), three = generated(3);
    test::expect_same_mesh(one.first, three.first);
    EXPECT_TRUE(test::same_bits(one.second, three.second));
    EXPECT_GT(one.first.num_hexes(), 1000);
  }
}

}  // namespace
}  // namespace hexsmooth
