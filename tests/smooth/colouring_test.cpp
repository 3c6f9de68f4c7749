#include "smooth/colouring.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace hexsmooth
