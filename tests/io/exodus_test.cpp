// Exodus II round trip of a generated mesh, and meshio (Debian's python3-meshio) opening it. Broken
// files (a valid one cut short, or one value changed in place through netCDF) are refused with an
// InputError that names the file and what is wrong.
#include <gtest/gtest.h>
#include <netcdf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>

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

// Reading path must throw InputError whose message holds the path and every one of parts.
void expect_input_error(const std::string& path, const std::vector<std::string>& parts) {
  try {
    read_mesh(path);
    ADD_FAILURE() << path << ": read without an error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    for (const std::string& part : parts)
      EXPECT_NE(what.find(part), std::string::npos) << "no '" << part << "' in: " << what;
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": not an InputError: " << e.what();
  }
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
  EXPECT_THROW_MSG(read_mesh(path), InputError, "not_exodus.exo: cannot open as an Exodus II file");
}

// ---- Broken files made from a valid one ----

// The bracket written as Exodus under name; the mesh is kept to know the sizes and set order.
struct Written {
  HexMesh mesh;
  std::string path;
};

Written write_bracket(const std::string& name) {
  Written w{bracket().mesh, ::testing::TempDir() + name};
  write_mesh(w.path, w.mesh, {});
  return w;
}

// One value changed in place through netCDF, as a corrupted or hand-edited file would have it.
void put_int(const std::string& path, const char* var, std::vector<size_t> index, int value) {
  int nc = -1, v = -1;
  ASSERT_EQ(nc_open(path.c_str(), NC_WRITE, &nc), NC_NOERR);
  ASSERT_EQ(nc_inq_varid(nc, var, &v), NC_NOERR) << var;
  EXPECT_EQ(nc_put_var1_int(nc, v, index.data(), &value), NC_NOERR);
  nc_close(nc);
}

void put_double(const std::string& path, const char* var, size_t index, double value) {
  int nc = -1, v = -1;
  ASSERT_EQ(nc_open(path.c_str(), NC_WRITE, &nc), NC_NOERR);
  ASSERT_EQ(nc_inq_varid(nc, var, &v), NC_NOERR) << var;
  EXPECT_EQ(nc_put_var1_double(nc, v, &index, &value), NC_NOERR);
  nc_close(nc);
}

void put_text_attribute(const std::string& path, const char* var, const char* att,
                        const std::string& text) {
  int nc = -1, v = -1;
  ASSERT_EQ(nc_open(path.c_str(), NC_WRITE, &nc), NC_NOERR);
  ASSERT_EQ(nc_inq_varid(nc, var, &v), NC_NOERR) << var;
  ASSERT_EQ(nc_redef(nc), NC_NOERR);
  EXPECT_EQ(nc_put_att_text(nc, v, att, text.size(), text.c_str()), NC_NOERR);
  ASSERT_EQ(nc_enddef(nc), NC_NOERR);
  nc_close(nc);
}

// The length of a dimension changed in the header bytes (netCDF itself will not change one): the
// name as the header stores it (4-byte length, the name padded to 4) and the 4-byte length after.
void set_dimension(const std::string& path, const std::string& name, uint32_t length) {
  std::string bytes = test::slurp(path);
  std::string key(4, '\0');
  for (int i = 0; i < 4; ++i) key[i] = char(name.size() >> (24 - 8 * i));
  key += name + std::string((4 - name.size() % 4) % 4, '\0');
  const size_t at = bytes.find(key);
  ASSERT_NE(at, std::string::npos) << name;
  for (int i = 0; i < 4; ++i) bytes[at + key.size() + i] = char(length >> (24 - 8 * i));
  std::ofstream(path, std::ios::binary) << bytes;
}

// netCDF reads what a cut file lacks as zeros. A cut before a variable's start is caught by the
// header check (Exodus's time_whole starts at the very end), one inside the last variable's data
// of a file without it by the reader ("truncated"); either way data runs "past the end of the
// file".
TEST(ExodusBroken, TruncatedFilesAreRefused) {
  const Written w = write_bracket("whole.exo");
  const std::string bytes = test::slurp(w.path);
  for (size_t keep : {bytes.size() / 10, bytes.size() / 2, bytes.size() * 9 / 10,
                      bytes.size() * 99 / 100, bytes.size() - 4}) {
    const std::string cut = ::testing::TempDir() + "cut" + std::to_string(keep) + ".exo";
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, keep);
    SCOPED_TRACE(cut);
    expect_input_error(cut, {"past the end of the file"});
  }
  // Cut inside the last variable (a node set), no record variable after it.
  expect_input_error(
      std::string(HEXSMOOTH_SOURCE_DIR) + "/tests/malformed/exodus/truncated-last-bytes.exo",
      {"truncated", "past the end of the file"});
}

TEST(ExodusBroken, TruncatedFileGivesOneLineAndExitTwo) {
  const Written w = write_bracket("whole_cli.exo");
  const std::string bytes = test::slurp(w.path);
  const std::string cut = ::testing::TempDir() + "cut_cli.exo";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() * 9 / 10);
  const test::CommandResult r = test::run_cli("quality " + cut);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find(cut + ": "), std::string::npos) << r.output;
}

// The node set "fixed" is written last; its entries mark nodes, so one past the end must be
// refused, not written past the flags.
TEST(ExodusBroken, FixedNodeSetEntryOutOfRange) {
  const Written w = write_bracket("fixed_out_of_range.exo");
  const std::string var = "node_ns" + std::to_string(w.mesh.sets.node_sets.size() + 1);
  const int nn = w.mesh.num_nodes();
  put_int(w.path, var.c_str(), {0}, nn + 1);
  expect_input_error(w.path, {"node set 'fixed'", "entry 1", "node " + std::to_string(nn + 1),
                              "1.." + std::to_string(nn)});
  put_int(w.path, var.c_str(), {0}, 1 << 30);
  expect_input_error(w.path, {"node set 'fixed'", "node 1073741824"});
}

TEST(ExodusBroken, NodeSetEntryOutOfRange) {
  const Written w = write_bracket("node_set_out_of_range.exo");
  put_int(w.path, "node_ns1", {2}, 0);
  expect_input_error(w.path,
                     {"node set '" + w.mesh.sets.node_sets[0].name + "'", "entry 3", "node 0"});
  put_int(w.path, "node_ns1", {2}, -7);
  expect_input_error(w.path, {"entry 3", "node -7"});
}

TEST(ExodusBroken, SideSetElementOrSideOutOfRange) {
  const Written w = write_bracket("side_set_out_of_range.exo");
  const std::string name = "side set '" + w.mesh.sets.side_sets[0].name + "'";
  const int ne = w.mesh.num_hexes();
  put_int(w.path, "elem_ss1", {1}, ne + 1);
  expect_input_error(w.path, {name, "entry 2", "element " + std::to_string(ne + 1)});
  put_int(w.path, "elem_ss1", {1}, 1);
  for (int side : {0, 7, -1}) {
    put_int(w.path, "side_ss1", {4}, side);
    expect_input_error(w.path, {name, "entry 5", "side " + std::to_string(side), "1..6"});
  }
}

TEST(ExodusBroken, ConnectivityOutOfRange) {
  const Written w = write_bracket("connectivity_out_of_range.exo");
  const int nn = w.mesh.num_nodes();
  put_int(w.path, "connect1", {3, 5}, nn + 1);
  expect_input_error(w.path, {"element block 1", "element 4", "node " + std::to_string(nn + 1)});
  put_int(w.path, "connect1", {3, 5}, 0);
  expect_input_error(w.path, {"element block 1", "element 4", "node 0"});
}

TEST(ExodusBroken, NonFiniteCoordinateNamesTheNode) {
  const Written w = write_bracket("nan_coordinate.exo");
  put_double(w.path, "coordy", 16, std::numeric_limits<double>::quiet_NaN());
  expect_input_error(w.path, {"node 17", "y"});
  put_double(w.path, "coordy", 16, 0.5);
  put_double(w.path, "coordz", 0, -std::numeric_limits<double>::infinity());
  expect_input_error(w.path, {"node 1", "z"});
}

TEST(ExodusBroken, IdMapsWithDuplicatesOrNonPositiveIds) {
  const Written w = write_bracket("id_maps.exo");
  put_int(w.path, "node_num_map", {5}, int(w.mesh.node_gid[2] + 1));
  expect_input_error(
      w.path, {"node id map", "id " + std::to_string(w.mesh.node_gid[2] + 1), "more than once"});
  put_int(w.path, "node_num_map", {5}, 0);
  expect_input_error(w.path, {"node id map", "entry 6", "id 0"});
  put_int(w.path, "node_num_map", {5}, int(w.mesh.node_gid[5] + 1));
  put_int(w.path, "elem_num_map", {0}, -3);
  expect_input_error(w.path, {"element id map", "entry 1", "id -3"});
}

// The spellings Exodus writers use for an 8-node hexahedron, any case; anything else is refused
// naming the block and the type.
TEST(ExodusBroken, ElementTypeSpellings) {
  const Written w = write_bracket("element_types.exo");
  for (const char* type : {"HEX8", "HEX", "hex8", "hex", "Hex8", "HEXAHEDRON", "hexahedron"}) {
    put_text_attribute(w.path, "connect1", "elem_type", type);
    EXPECT_EQ(read_mesh(w.path).num_hexes(), w.mesh.num_hexes()) << type;
  }
  for (const char* type : {"TETRA", "QUAD", "HEX20", "HEX27", "hex8x", "SHELL8", "HEXA"}) {
    put_text_attribute(w.path, "connect1", "elem_type", type);
    SCOPED_TRACE(type);
    expect_input_error(w.path, {"element block 1", type});
  }
  // Longer than the library's buffer for it (which it would overrun).
  put_text_attribute(w.path, "connect1", "elem_type", "HEX8" + std::string(36, '_'));
  expect_input_error(w.path, {"element block 1", "40 characters"});
}

TEST(ExodusBroken, ElementCountOtherThanTheBlocksHold) {
  const Written w = write_bracket("element_count.exo");
  set_dimension(w.path, "num_elem", uint32_t(w.mesh.num_hexes() - 1));
  expect_input_error(w.path,
                     {std::to_string(w.mesh.num_hexes() - 1), std::to_string(w.mesh.num_hexes())});
}

TEST(ExodusBroken, DuplicateBlockIds) {
  const std::string path = std::string(HEXSMOOTH_DATA_DIR) + "/hex8-three-blocks.exo";
  const std::string copy = ::testing::TempDir() + "duplicate_block_ids.exo";
  std::ofstream(copy, std::ios::binary) << test::slurp(path);
  put_int(copy, "eb_prop1", {2}, 1);
  expect_input_error(copy, {"element block id 1", "more than once"});
}

// A count far beyond what the file can hold (a netCDF-4 file whose variables were never written,
// so HDF5 stores no bytes for them) is refused before anything is allocated for it.
TEST(ExodusBroken, CountsBeyondTheFileSize) {
  const std::string dir = std::string(HEXSMOOTH_SOURCE_DIR) + "/tests/malformed/exodus/";
  expect_input_error(dir + "huge-node-count.exo", {"nodes", "bytes"});
  expect_input_error(dir + "huge-block-count.exo", {"element block 1", "1000000000", "bytes"});
  expect_input_error(dir + "huge-node-set-count.exo", {"node set", "bytes"});
}

// Exodus reads coordinates whole into a buffer of the node count: a longer variable would be
// written past it, a shorter one leave zeros.
TEST(ExodusBroken, CoordinatesOfOtherLengthThanTheNodeCount) {
  const std::string dir = std::string(HEXSMOOTH_SOURCE_DIR) + "/tests/malformed/exodus/";
  expect_input_error(dir + "coordinates-too-long.exo", {"coordx holds 72 values", "say 36"});
  expect_input_error(dir + "coordinates-too-short.exo", {"coordx holds 20 values", "say 36"});
}

TEST(ExodusBroken, NoNodesOrNoElements) {
  const std::string dir = std::string(HEXSMOOTH_SOURCE_DIR) + "/tests/malformed/exodus/";
  expect_input_error(dir + "no-nodes.exo", {"no nodes"});
  expect_input_error(dir + "no-elements.exo", {"no elements"});
}

// automesh's way: a netCDF-4 file, three element blocks of lower-case "hex8", no sets, no maps.
TEST(Exodus, ReadsLowerCaseHex8ThreeBlocks) {
  const std::string path = std::string(HEXSMOOTH_DATA_DIR) + "/hex8-three-blocks.exo";
  const HexMesh m = read_mesh(path);
  EXPECT_EQ(m.num_hexes(), 3 * 2 * 2);
  EXPECT_EQ(m.num_nodes(), 4 * 3 * 3);
  const test::CommandResult r = test::run_cli("quality " + path);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("12"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace hexsmooth
