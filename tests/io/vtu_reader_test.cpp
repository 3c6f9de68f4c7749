// The .vtu reader: every mesh the tool writes reads back bit for bit (.vtu, .vtk, .exo), VTU files
// from another writer (meshio: ascii, base64, zlib) read as the mesh they came from, and broken
// VTU files are refused with the file and line.
#include <gtest/gtest.h>

#include <fstream>

#include "io/mesh_io.hpp"
#include "mesh/structured_grid.hpp"
#include "test_support.hpp"
#include "util/errors.hpp"

namespace hexsmooth {
namespace {

class RoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(RoundTrip, EveryWrittenFormatReadsBackBitForBit) {
  const HexMesh mesh = read_mesh(test::mesquite("pave2.e.vtk"));
  const std::string dir = test::fresh_dir(std::string("roundtrip") + GetParam());
  const std::string path = dir + "/pave2" + GetParam();
  write_mesh(path, mesh, {});
  test::expect_same_mesh(read_mesh(path), mesh);
}

INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip, ::testing::Values(".vtu", ".vtk", ".exo"),
                         [](const auto& info) { return std::string(info.param + 1); });

// A mesh of several blocks written as .vtu or .vtk (a block_id cell array) reads back with its
// blocks, so Exodus -> VTK -> Exodus keeps them (their names excepted: VTK files carry none).
TEST_P(RoundTrip, BlocksSurviveThroughTheBlockIdArray) {
  const HexMesh mesh = read_mesh(std::string(HEXSMOOTH_DATA_DIR) + "/three-blocks-sets.exo");
  ASSERT_EQ(mesh.sets.blocks.size(), 3u);
  const std::string path = test::fresh_dir(std::string("blocks") + GetParam()) + "/b" + GetParam();
  write_mesh(path, mesh, {});
  const HexMesh back = read_mesh(path);
  ASSERT_EQ(back.sets.blocks.size(), 3u);
  for (size_t b = 0; b < 3; ++b) EXPECT_EQ(back.sets.blocks[b].id, mesh.sets.blocks[b].id);
  ASSERT_EQ(back.num_hexes(), mesh.num_hexes());
  for (int32_t h = 0; h < mesh.num_hexes(); ++h)
    EXPECT_EQ(back.sets.blocks[block_of(back, h)].id, mesh.sets.blocks[block_of(mesh, h)].id);
}

class MeshioVtu : public ::testing::TestWithParam<const char*> {};

TEST_P(MeshioVtu, ReadsTheMeshItWasWrittenFrom) {
  const HexMesh original = read_mesh(test::mesquite("hex_5_tangled.vtk"));
  const HexMesh m =
      read_mesh(std::string(HEXSMOOTH_DATA_DIR) + "/meshio/hex_5_tangled-" + GetParam() + ".vtu");
  ASSERT_EQ(m.num_hexes(), original.num_hexes());
  EXPECT_EQ(m.hex_nodes, original.hex_nodes);
  EXPECT_EQ(m.fixed, original.fixed);
  for (int i = 0; i < m.num_nodes(); ++i) {  // meshio wrote the points as float32
    EXPECT_EQ(float(m.x[i]), float(original.x[i]));
    EXPECT_EQ(float(m.z[i]), float(original.z[i]));
  }
}

INSTANTIATE_TEST_SUITE_P(Encodings, MeshioVtu,
                         ::testing::Values("ascii", "binary-raw", "binary-zlib"), test::param_name);

// VTK 9's own writer (tests/data/vtk9/make_files.py), in the encodings ParaView uses.
class Vtk9Vtu : public ::testing::TestWithParam<const char*> {};

TEST_P(Vtk9Vtu, ReadsTheMeshItWasWrittenFrom) {
  const HexMesh original = read_mesh(test::mesquite("hex_5_tangled.vtk"));
  const HexMesh m =
      read_mesh(std::string(HEXSMOOTH_DATA_DIR) + "/vtk9/hex_5_tangled-" + GetParam() + ".vtu");
  ASSERT_EQ(m.num_hexes(), original.num_hexes());
  EXPECT_EQ(m.hex_nodes, original.hex_nodes);
  EXPECT_EQ(m.fixed, original.fixed);
  for (int i = 0; i < m.num_nodes(); ++i) {  // VTK read the points as float
    EXPECT_EQ(m.x[i], double(float(original.x[i])));
    EXPECT_EQ(m.y[i], double(float(original.y[i])));
    EXPECT_EQ(m.z[i], double(float(original.z[i])));
  }
}

INSTANTIATE_TEST_SUITE_P(Encodings, Vtk9Vtu,
                         ::testing::Values("appended-raw", "appended-raw-zlib", "appended-base64",
                                           "appended-base64-zlib", "inline-base64",
                                           "inline-base64-zlib"),
                         test::param_name);

std::string write_vtu(const std::string& name, const std::string& text) {
  const std::string path = test::fresh_dir("vtu_" + name) + "/" + name + ".vtu";
  test::write_file(path, text);
  return path;
}

void expect_refused(const std::string& path, const std::string& must_say) {
  EXPECT_THROW_MSG(read_mesh(path), InputError, path + ":");
  EXPECT_THROW_MSG(read_mesh(path), InputError, must_say);
}

const char* kHead =
    "<VTKFile type=\"UnstructuredGrid\" byte_order=\"LittleEndian\">\n"
    "<UnstructuredGrid><Piece NumberOfPoints=\"8\" NumberOfCells=\"1\">\n";

std::string cube(const std::string& conn, const std::string& points_count = "8") {
  std::string head = kHead;
  head.replace(head.find("\"8\""), 3, "\"" + points_count + "\"");
  return head +
         "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n"
         "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1\n</DataArray></Points>\n"
         "<Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">" +
         conn +
         "</DataArray>\n"
         "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">8</DataArray>\n"
         "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">12</DataArray>\n"
         "</Cells></Piece></UnstructuredGrid></VTKFile>\n";
}

TEST(VtuReader, HandWrittenCubeReads) {
  const HexMesh m = read_mesh(write_vtu("cube", cube("0 1 2 3 4 5 6 7")));
  EXPECT_EQ(m.num_hexes(), 1);
  EXPECT_EQ(m.num_nodes(), 8);
}

TEST(VtuReader, BrokenFilesAreRefusedWithTheLine) {
  expect_refused(write_vtu("node_range", cube("0 1 2 3 4 5 6 9")), "refers to node 9");
  expect_refused(write_vtu("not_integer", cube("0 1 2 3 4 5 6 7.5")),
                 ":6: connectivity value 8 is not an integer");
  expect_refused(write_vtu("short", cube("0 1 2 3 4 5 6")), ":6: 8 values cannot fit");
  expect_refused(write_vtu("long", cube("0 1 2 3 4 5 6 7 8")), "more than 8 values");
  expect_refused(write_vtu("huge_count", cube("0 1 2 3 4 5 6 7", "99999999999999")),
                 "more than the file can hold");
  expect_refused(write_vtu("xml", std::string(kHead) + "<Points>"), "malformed XML");
  expect_refused(write_vtu("not_vtk", "<html></html>"), ":1: not a VTK XML file");
  expect_refused(write_vtu("empty", ""), ":1: malformed XML");
  std::string zlib = cube("0 1 2 3 4 5 6 7");
  zlib.replace(zlib.find("byte_order"), 0, "compressor=\"vtkLZ4DataCompressor\" ");
  expect_refused(write_vtu("lz4", zlib), "compressor 'vtkLZ4DataCompressor' is not supported");
  std::string block = cube("0 1 2 3 4 5 6 7");
  block.replace(block.find("</Cells>"), 8,
                "</Cells><CellData><DataArray type=\"Int32\" Name=\"block_id\" "
                "format=\"ascii\">0</DataArray></CellData>");
  expect_refused(write_vtu("block_zero", block), "cell 0 has block_id 0");
}

TEST(VtuReader, BinaryDataMustHoldWhatItsHeaderSays) {
  std::string t = cube("0 1 2 3 4 5 6 7");
  // Inline base64 connectivity: a header claiming 2^31 bytes, then one that claims 64 bytes
  // (8 Int64) but holds 8.
  const std::string from = "format=\"ascii\">0 1 2 3 4 5 6 7";
  std::string big = t, small = t;
  big.replace(big.find(from), from.size(), "format=\"binary\">AAAAgA==AAAAAAAAAAA=");
  expect_refused(write_vtu("binary_header", big),
                 ":6: connectivity holds 2147483648 bytes, expected 64");
  small.replace(small.find(from), from.size(), "format=\"binary\">QAAAAA==AAAAAAAAAAA=");
  expect_refused(write_vtu("binary_short", small), ":6: binary data ends early");
  std::string wrong = t;  // the header says 8 bytes where 64 are needed
  wrong.replace(wrong.find(from), from.size(), "format=\"binary\">CAAAAA==AAAAAAAAAAA=");
  expect_refused(write_vtu("binary_wrong", wrong), "connectivity holds 8 bytes, expected 64");
}

}  // namespace
}  // namespace hexsmooth
