// Exodus II round trip of a generated mesh, and meshio (Debian's python3-meshio) opening it.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "generate/hex_generator.hpp"
#include "io/mesh_io.hpp"
#include "quality/quality.hpp"
#include "test_support.hpp"
#include "util/errors.hpp"

namespace hexsmooth {
namespace {

GeneratedMesh bracket() {
  const Geometry g = load_geometry(std::string(HEXSMOOTH_SOURCE_DIR) + "/examples/bracket.json");
  return generate_hex_mesh(g, size_grid(g, 0, 12));
}

TEST(Exodus, RoundTripKeepsCoordinatesBlocksSetsAndNames) {
  const GeneratedMesh gen = bracket();
  const HexMesh& m = gen.mesh;
  const std::string path = ::testing::TempDir() + "bracket.exo";
  write_mesh(path, m, hex_scaled_jacobians(m));
  const HexMesh r = read_mesh(path);
  EXPECT_TRUE(test::same_bits(m.x, r.x) && test::same_bits(m.y, r.y) && test::same_bits(m.z, r.z));
  EXPECT_EQ(m.hex_nodes, r.hex_nodes);
  EXPECT_EQ(m.node_gid, r.node_gid);
  EXPECT_EQ(m.hex_gid, r.hex_gid);
  EXPECT_EQ(m.fixed, r.fixed);
  EXPECT_TRUE(r.has_fixed_array);
  EXPECT_EQ(r.sets.block_name, "volume");
  test::expect_same_sets(m.sets, r.sets);
  EXPECT_EQ(r.sets.side_sets[0].name, "base.-x");
  bool has_curve = false;
  for (const NodeSet& n : r.sets.node_sets) has_curve |= n.name.rfind("curve:", 0) == 0;
  EXPECT_TRUE(has_curve);
}

TEST(Exodus, MeshioOpensIt) {
  const GeneratedMesh gen = bracket();
  const std::string path = ::testing::TempDir() + "bracket_meshio.exo";
  write_mesh(path, gen.mesh, {});
  const std::string cmd =
      "/usr/bin/python3 -c \"import meshio; m = meshio.read('" + path +
      "'); print(len(m.points), sum(len(c.data) for c in m.cells), m.cells[0].type)\" 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[512] = {0};
  std::string out;
  while (fgets(buf, sizeof buf, p)) out += buf;
  pclose(p);
  EXPECT_EQ(out, std::to_string(gen.mesh.num_nodes()) + " " + std::to_string(gen.mesh.num_hexes()) +
                     " hexahedron\n");
}

TEST(Exodus, BadFilesExitTwo) {
  const std::string path = ::testing::TempDir() + "not_exodus.exo";
  std::ofstream(path) << "this is not netCDF\n";
  try {
    read_mesh(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not_exodus.exo: cannot open as an Exodus II file"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace hexsmooth
