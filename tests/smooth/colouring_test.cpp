#include "smooth/colouring.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>

#include "io/mesh_io.hpp"
#include "test_support.hpp"

namespace hexsmooth {
namespace {

std::map<int64_t, int> colour_by_gid(const HexMesh& m) {
  const auto sets = colour_free_nodes(m, MeshAdjacency::build(m));
  std::map<int64_t, int> c;
  for (size_t k = 0; k < sets.size(); ++k)
    for (int32_t n : sets[k]) c[m.node_gid[n]] = static_cast<int>(k);
  return c;
}

TEST(Colouring, NoTwoNodesOfAHexShareAColourAndEveryFreeNodeHasOne) {
  const HexMesh m = read_mesh(test::mesquite("pave2.e.vtk"));
  const auto c = colour_by_gid(m);
  EXPECT_EQ(c.size(), size_t(std::count(m.fixed.begin(), m.fixed.end(), 0)));
  for (int32_t h = 0; h < m.num_hexes(); ++h)
    for (int a = 0; a < 8; ++a)
      for (int b = a + 1; b < 8; ++b) {
        const int64_t ga = m.node_gid[m.hex_nodes[8 * h + a]],
                      gb = m.node_gid[m.hex_nodes[8 * h + b]];
        if (c.count(ga) && c.count(gb)) {
          ASSERT_NE(c.at(ga), c.at(gb)) << "hex " << h;
        }
      }
}

TEST(Colouring, DependsOnlyOnTopologyAndGlobalIds) {
  const HexMesh m = read_mesh(test::mesquite("pave2.e.vtk"));
  std::vector<int32_t> nodes(m.num_nodes()), hexes(m.num_hexes());
  std::iota(nodes.rbegin(), nodes.rend(), 0);
  std::iota(hexes.rbegin(), hexes.rend(), 0);
  EXPECT_EQ(colour_by_gid(m), colour_by_gid(permuted(m, nodes, hexes)));
}

// The walk in colour_free_nodes must give exactly the greedy colouring in priority order (what
// Jones-Plassmann computes in parallel): checked against the plain sorted version.
TEST(Colouring, EqualsGreedyInDecreasingHashOrder) {
  const HexMesh m = read_mesh(test::mesquite("pave2.e.vtk"));
  const MeshAdjacency adj = MeshAdjacency::build(m);
  std::vector<int32_t> order;
  for (int32_t n = 0; n < m.num_nodes(); ++n)
    if (!m.fixed[n]) order.push_back(n);
  std::sort(order.begin(), order.end(), [&](int32_t a, int32_t b) {
    const uint64_t ha = hash_global_id(m.node_gid[a]), hb = hash_global_id(m.node_gid[b]);
    return ha != hb ? ha > hb : m.node_gid[a] > m.node_gid[b];
  });
  std::vector<int> colour(m.num_nodes(), -1);
  for (int32_t n : order) {
    std::vector<bool> used(64, false);
    for (int32_t i = adj.nh_offsets[n]; i < adj.nh_offsets[n + 1]; ++i)
      for (int a = 0; a < 8; ++a) {
        const int c = colour[m.hex_nodes[8 * adj.nh_hexes[i] + a]];
        if (c >= 0) used[c] = true;
      }
    colour[n] = static_cast<int>(std::find(used.begin(), used.end(), false) - used.begin());
  }
  const auto sets = colour_free_nodes(m, adj);
  for (size_t k = 0; k < sets.size(); ++k)
    for (int32_t n : sets[k]) ASSERT_EQ(colour[n], int(k)) << "node " << n;
}

}  // namespace
}  // namespace hexsmooth

namespace hexsmooth {
namespace {

// One rank that owns everything, coloured in rounds as a distributed run would be: the rounds
// give the greedy colouring.
TEST(Colouring, JonesPlassmannRoundsGiveTheGreedyColouring) {
  const HexMesh m = read_mesh(test::mesquite("pave2.e.vtk"));
  const MeshAdjacency adj = MeshAdjacency::build(m);
  SerialCommunicator one;
  GhostExchange exchange(one, m.num_nodes(), {}, {}, {});
  const auto rounds = colour_in_rounds(m, adj, std::vector<uint8_t>(m.num_nodes(), 1), exchange);
  EXPECT_EQ(rounds, colour_free_nodes(m, adj));
  EXPECT_GT(exchange.exchanges, 1);  // it did take several rounds
}

}  // namespace
}  // namespace hexsmooth
