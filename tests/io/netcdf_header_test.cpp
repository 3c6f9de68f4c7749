// The netCDF classic header check: real Exodus files pass; headers that declare more than the
// file holds (names, attribute values, dimensions, variables) are refused before the netCDF
// library allocates what they declare.
#include "io/netcdf_header.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "io/isolated_read.hpp"
#include "io/mesh_io.hpp"
#include "test_support.hpp"
#include "util/errors.hpp"

namespace hexsmooth {
namespace {

const unsigned char kMagic[4] = {'C', 'D', 'F', 1};

// Big-endian header bytes, built field by field.
struct Bytes {
  std::vector<unsigned char> b = std::vector<unsigned char>(std::begin(kMagic), std::end(kMagic));
  Bytes& u32(uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) b.push_back((v >> s) & 0xFF);
    return *this;
  }
  Bytes& name(const std::string& n) {
    u32(n.size());
    b.insert(b.end(), n.begin(), n.end());
    while (b.size() % 4) b.push_back(0);
    return *this;
  }
};

std::string write(const std::string& name, const Bytes& bytes, size_t pad = 0) {
  const std::string path = test::fresh_dir("netcdf_" + name) + "/" + name + ".exo";
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(bytes.b.data()), bytes.b.size());
  for (size_t i = 0; i < pad; ++i) f.put(0);
  return path;
}

void expect_refused(const std::string& path, const std::string& must_say) {
  EXPECT_THROW_MSG(read_mesh(path), InputError, path + ":");
  EXPECT_THROW_MSG(read_mesh(path), InputError, must_say);
}

// numrecs, one dimension "num_nodes" of length n, no attributes, no variables.
Bytes one_dimension(uint32_t n) {
  Bytes h;
  h.u32(0).u32(10).u32(1).name("num_nodes").u32(n);
  h.u32(0).u32(0);  // no global attributes
  h.u32(0).u32(0);  // no variables
  return h;
}

TEST(NetcdfHeader, RealExodusFilesPass) {
  for (const char* f : {"sphere-5.exo", "bracket-6.exo", "hex_5_tangled.exo"}) {
    const std::string path = std::string(HEXSMOOTH_SOURCE_DIR) + "/tests/fuzz/seeds/exodus/" + f;
    const uint64_t size = test::slurp(path).size();
    EXPECT_EQ(check_netcdf_header(path, size), size) << f;  // netCDF-c writes the full length
  }
}

TEST(NetcdfHeader, NameLongerThanTheFileIsRefused) {
  Bytes h;
  h.u32(0).u32(10).u32(1).u32(200);  // a 200-byte dimension name in a 64-byte file
  expect_refused(write("long_name", h, 40), "runs past the end of the file");
}

// nc_inq_attname copies a whole name into NC_MAX_NAME + 1 bytes (found by fuzz_exodus: a stack
// overflow in the caller's buffer): names are limited to 256 bytes, as netCDF's are.
TEST(NetcdfHeader, NameLongerThanNetcdfAllowsIsRefused) {
  Bytes h;
  h.u32(0).u32(10).u32(1).name(std::string(300, 'n')).u32(4);
  expect_refused(write("huge_name", h, 64),
                 "a dimension name of 300 bytes, longer than netCDF's 256");
  Bytes g;
  g.u32(0).u32(10).u32(1).u32(3000000000u);
  expect_refused(write("giant_name", g, 64), "3000000000 bytes, longer than netCDF's 256");
}

TEST(NetcdfHeader, MoreDimensionsThanTheFileHoldsAreRefused) {
  Bytes h;
  h.u32(0).u32(10).u32(100000000u);
  expect_refused(write("many_dims", h), "100000000 dimensions cannot fit");
}

TEST(NetcdfHeader, AttributeValuesPastTheEndAreRefused) {
  Bytes h;
  h.u32(0).u32(0).u32(0);                                 // no dimensions
  h.u32(12).u32(1).name("title").u32(6).u32(500000000u);  // 500M doubles
  expect_refused(write("attr", h), "attribute values run past the end");
}

TEST(NetcdfHeader, VariableLargerThanTheFileIsRefused) {
  Bytes h;
  h.u32(0).u32(10).u32(1).name("num_nodes").u32(400000000u);
  h.u32(0).u32(0);
  h.u32(11).u32(1).name("coordx").u32(1).u32(0);  // coordx(num_nodes)
  h.u32(0).u32(0);                                // no attributes
  h.u32(6).u32(0).u32(200);                       // double, vsize, begin
  expect_refused(write("big_var", h, 64), "a variable is larger than the file");
}

TEST(NetcdfHeader, UnknownDimensionAndVersionAreRefused) {
  Bytes h;
  h.u32(0).u32(10).u32(1).name("n").u32(4);
  h.u32(0).u32(0);
  h.u32(11).u32(1).name("v").u32(1).u32(7);  // dimension 7 of 1
  expect_refused(write("bad_dimid", h, 64), "refers to dimension 7");
  Bytes v;
  v.b[3] = 9;
  v.u32(0);
  expect_refused(write("version", v), "version 9 is unknown");
}

TEST(NetcdfHeader, HeaderCutShortIsRefused) {
  const Bytes full = one_dimension(8);
  Bytes cut;
  cut.b.assign(full.b.begin(), full.b.begin() + 14);
  expect_refused(write("cut", cut), "the header ends early");
}

// netCDF-4 (HDF5) Exodus files are read in a child process: a file that crashes libhdf5 (found by
// fuzz_exodus) gives one InputError naming it, and a valid one reads as usual.
TEST(Hdf5Isolation, ACorruptFileThatCrashesLibhdf5IsAnInputError) {
  const std::string path = test::fresh_dir("hdf5_corrupt") + "/corrupt.exo";
  test::write_file(path, test::slurp(std::string(HEXSMOOTH_SOURCE_DIR) +
                                     "/tests/fuzz/corpus/exodus/hdf5-free-invalid-pointer"));
  ASSERT_TRUE(is_hdf5_file(path));
  // Under ASan the child dies of the invalid free ("the HDF5 library failed on this netCDF-4
  // file"); in a plain build glibc may let it pass and netCDF reports an HDF error. Either way:
  // one InputError naming the file, and this process lives on.
  expect_refused(path, "HDF");
}

TEST(Hdf5Isolation, AValidNetcdf4FileReadsThroughTheChild) {
  const std::string path = std::string(HEXSMOOTH_DATA_DIR) + "/hex8-three-blocks.exo";
  ASSERT_TRUE(is_hdf5_file(path));
  const HexMesh direct = read_exodus(path), isolated = read_mesh(path);
  EXPECT_EQ(isolated.num_hexes(), 12);
  EXPECT_TRUE(test::same_bits(isolated.x, direct.x));
  EXPECT_TRUE(test::same_bits(isolated.z, direct.z));
  EXPECT_EQ(isolated.hex_nodes, direct.hex_nodes);
  EXPECT_EQ(isolated.node_gid, direct.node_gid);
  EXPECT_FALSE(isolated.has_fixed_array);  // the file has no fixed set: the boundary is fixed
  EXPECT_EQ(isolated.fixed, boundary_nodes(isolated));
}

}  // namespace
}  // namespace hexsmooth
