#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "mesh/hex_mesh.hpp"
#include "mesh/structured_grid.hpp"
#include "test_support.hpp"

namespace hexsmooth {
namespace {

TEST(Adjacency, NodeToHexAndEdgeNeighboursOfAGrid) {
  const HexMesh m = make_perturbed_grid(7, 9, 11, 0.2, 1);
  const MeshAdjacency adj = MeshAdjacency::build(m);
  ASSERT_EQ(adj.nh_offsets.size(), size_t(m.num_nodes()) + 1);
  for (int32_t n = 0; n < m.num_nodes(); ++n) {
    const int hexes = adj.nh_offsets[n + 1] - adj.nh_offsets[n];
    const int nbrs = adj.nn_offsets[n + 1] - adj.nn_offsets[n];
    // Interior nodes of a structured grid: 8 hexes and 6 edge neighbours; corners 1 and 3.
    if (!m.fixed[n]) {
      EXPECT_EQ(hexes, 8);
      EXPECT_EQ(nbrs, 6);
    }
    for (int32_t i = adj.nh_offsets[n]; i < adj.nh_offsets[n + 1]; ++i)
      EXPECT_EQ(m.hex_nodes[8 * adj.nh_hexes[i] + adj.nh_corner[i]], n);
    for (int32_t i = adj.nn_offsets[n] + 1; i < adj.nn_offsets[n + 1]; ++i)
      EXPECT_LT(m.node_gid[adj.nn_nodes[i - 1]], m.node_gid[adj.nn_nodes[i]]);
    for (int32_t i = adj.nn_offsets[n]; i < adj.nn_offsets[n + 1]; ++i) {  // symmetric
      const int32_t o = adj.nn_nodes[i];
      EXPECT_TRUE(std::find(adj.nn_nodes.begin() + adj.nn_offsets[o],
                            adj.nn_nodes.begin() + adj.nn_offsets[o + 1],
                            n) != adj.nn_nodes.begin() + adj.nn_offsets[o + 1]);
    }
  }
  EXPECT_EQ(adj.nh_offsets[1] - adj.nh_offsets[0], 1);  // node (0,0,0)
  EXPECT_EQ(adj.nn_offsets[1] - adj.nn_offsets[0], 3);
}

TEST(Adjacency, ListsFollowGlobalIdsNotStorageOrder) {
  const HexMesh m = make_perturbed_grid(4, 5, 3, 0.2, 2);
  std::vector<int32_t> nodes(m.num_nodes()), hexes(m.num_hexes());
  for (int32_t i = 0; i < m.num_nodes(); ++i) nodes[i] = m.num_nodes() - 1 - i;
  for (int32_t i = 0; i < m.num_hexes(); ++i) hexes[i] = (i * 7) % m.num_hexes();
  const HexMesh p = permuted(m, nodes, hexes);
  const MeshAdjacency a = MeshAdjacency::build(m), b = MeshAdjacency::build(p);
  for (int32_t n = 0; n < p.num_nodes(); ++n) {
    const int32_t old = nodes[n];
    std::vector<int64_t> ga, gb;
    for (int32_t i = a.nn_offsets[old]; i < a.nn_offsets[old + 1]; ++i)
      ga.push_back(m.node_gid[a.nn_nodes[i]]);
    for (int32_t i = b.nn_offsets[n]; i < b.nn_offsets[n + 1]; ++i)
      gb.push_back(p.node_gid[b.nn_nodes[i]]);
    EXPECT_EQ(ga, gb);
  }
}

TEST(Boundary, NodesOnSingleHexFaces) {
  const HexMesh m = make_perturbed_grid(3, 4, 5, 0.1, 9);
  const std::vector<uint8_t> b = boundary_nodes(m);
  EXPECT_EQ(b, m.fixed);  // the generator fixes exactly the boundary
  EXPECT_EQ(std::count(b.begin(), b.end(), 0), 2 * 3 * 4);
}

TEST(GlobalIds, DuplicatesAreRejectedByValue) {
  HexMesh m = make_perturbed_grid(2, 2, 2, 0.0, 1);
  m.node_gid[5] = m.node_gid[3];
  EXPECT_THROW_MSG(ensure_global_ids(m), std::runtime_error,
                   "node global id 3 appears more than once");
}

}  // namespace
}  // namespace hexsmooth
