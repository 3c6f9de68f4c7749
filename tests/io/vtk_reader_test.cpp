// The reader on every shared Mesquite mesh (figures from shared/data/mesquite/README.md) and on
// hand-made files of each dialect, ASCII and binary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

#include "io/mesh_io.hpp"
#include "quality/quality.hpp"
#include "test_support.hpp"
#include "util/errors.hpp"

namespace hexsmooth {
namespace {

struct SharedMesh {
  const char* file;
  int nodes, hexes, fixed;  // fixed: counted from the file's `fixed` array by a separate script
  double min_js;            // README, 3 decimals
  int inverted;
};

void PrintTo(const SharedMesh& m, std::ostream* os) { *os << m.file; }

class SharedMeshes : public ::testing::TestWithParam<SharedMesh> {};

TEST_P(SharedMeshes, CountsFixedFlagsAndQualityMatchTheReadme) {
  const SharedMesh& c = GetParam();
  const HexMesh m = read_mesh(test::mesquite(c.file));
  EXPECT_EQ(m.num_nodes(), c.nodes);
  EXPECT_EQ(m.num_hexes(), c.hexes);
  EXPECT_TRUE(m.has_fixed_array);
  EXPECT_EQ(std::count(m.fixed.begin(), m.fixed.end(), 1), c.fixed);
  // Every file fixes its geometric boundary and nothing else.
  EXPECT_EQ(m.fixed, boundary_nodes(m));
  const QualitySummary q = summarize(m, hex_scaled_jacobians(m), 0.2);
  EXPECT_NEAR(q.min_js, c.min_js, 5e-4);
  EXPECT_EQ(q.inverted, c.inverted);
}

INSTANTIATE_TEST_SUITE_P(
    Mesquite, SharedMeshes,
    ::testing::Values(SharedMesh{"hex_5_tangled.vtk", 216, 125, 152, -0.865, 36},
                      SharedMesh{"pave2.e.vtk", 3408, 2704, 1304, -0.303, 4},
                      SharedMesh{"par_original_hex_mesh.1.0.vtk", 216, 125, 152, 0.980, 0},
                      SharedMesh{"1000hex-block-internal-bias.vtk", 1331, 1000, 602, 0.126, 0},
                      SharedMesh{"large_box_hex_1000.vtk", 1331, 1000, 602, 0.882, 0}),
    [](const auto& info) { return test::test_name(info.param.file); });

TEST(VtkReader, GlobalIdsComeFromTheFile) {
  const HexMesh m = read_mesh(test::mesquite("par_original_hex_mesh.1.0.vtk"));
  EXPECT_EQ(m.node_gid[0], 44);  // POINT_DATA GLOBAL_ID unsigned_long
  const HexMesh p = read_mesh(test::mesquite("pave2.e.vtk"));
  EXPECT_EQ(p.hex_gid[0], 1);  // CELL_DATA GLOBAL_ID int
}

// One hex, written by hand in the given mode; the binary body is big-endian.
std::string one_hex_file(bool binary) {
  const double pts[24] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
  std::string s = std::string("# vtk DataFile Version 3.0\nhand\n") +
                  (binary ? "BINARY" : "ASCII") + "\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 double\n";
  auto be = [&](const void* p, int size) {
    const unsigned char* b = static_cast<const unsigned char*>(p);
    for (int i = size - 1; i >= 0; --i) s += static_cast<char>(b[i]);
  };
  auto ints = [&](std::initializer_list<int32_t> v) {
    for (int32_t x : v) {
      if (binary)
        be(&x, 4);
      else
        s += std::to_string(x) + " ";
    }
    s += "\n";
  };
  for (double v : pts) {
    if (binary)
      be(&v, 8);
    else
      s += std::to_string(v) + " ";
  }
  s += "\nCELLS 1 9\n";
  ints({8, 0, 1, 2, 3, 4, 5, 6, 7});
  s += "CELL_TYPES 1\n";
  ints({12});
  s += "POINT_DATA 8\nSCALARS fixed int\nLOOKUP_TABLE default\n";
  ints({1, 1, 1, 1, 0, 0, 0, 0});
  s += "FIELD FieldData 1\nGLOBAL_ID 1 8 int\n";
  ints({10, 11, 12, 13, 14, 15, 16, 17});
  return s;
}

TEST(VtkReader, AsciiAndBinaryGiveTheSameMesh) {
  const std::string dir = ::testing::TempDir();
  const HexMesh* first = nullptr;
  HexMesh meshes[2];
  for (int binary = 0; binary < 2; ++binary) {
    const std::string path = dir + (binary ? "one_bin.vtk" : "one_ascii.vtk");
    std::ofstream(path, std::ios::binary) << one_hex_file(binary);
    meshes[binary] = read_mesh(path);
    const HexMesh& m = meshes[binary];
    EXPECT_EQ(m.num_hexes(), 1);
    EXPECT_EQ(m.x[6], 1.0);
    EXPECT_EQ(std::count(m.fixed.begin(), m.fixed.end(), 1), 4);
    EXPECT_EQ(m.node_gid[7], 17);
    if (first) {
      EXPECT_TRUE(test::same_bits(first->x, m.x) && test::same_bits(first->z, m.z));
      EXPECT_EQ(first->hex_nodes, m.hex_nodes);
    }
    first = &meshes[binary];
  }
}

TEST(VtkReader, Vtk5OffsetsConnectivity) {
  const std::string path = ::testing::TempDir() + "v5.vtk";
  std::ofstream(path) << "# vtk DataFile Version 5.1\nv5\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                         "POINTS 8 float\n0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1\n"
                         "METADATA\nINFORMATION 0\n\n"
                         "CELLS 2 8\nOFFSETS vtktypeint64\n0 8\nCONNECTIVITY vtktypeint64\n"
                         "0 1 2 3 4 5 6 7\nCELL_TYPES 1\n12\n";
  const HexMesh m = read_mesh(path);
  EXPECT_EQ(m.num_hexes(), 1);
  EXPECT_FALSE(m.has_fixed_array);
  EXPECT_EQ(std::count(m.fixed.begin(), m.fixed.end(), 1), 8);  // no array: boundary fixed
}

}  // namespace
}  // namespace hexsmooth
