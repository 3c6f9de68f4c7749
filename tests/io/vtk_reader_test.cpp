// The reader on every shared Mesquite mesh (figures from tests/data/mesquite/README.md) and on
// hand-made files of each dialect, ASCII and binary.
#include <gtest/gtest.h>
#include <sys/stat.h>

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

// ---- Files built by hand for the cases below. ----

// ASan, TSan and MSan reserve terabytes of address space: no `ulimit -v` under them.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
constexpr bool kSanitized = __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) ||
                            __has_feature(memory_sanitizer);
#else
constexpr bool kSanitized = false;
#endif

// A one-hex ASCII file in sections, with the lines they take: header 1-4, POINTS 5-6, CELLS 7-8,
// CELL_TYPES 9-10; what follows kHex starts on line 11.
const std::string kHead = "# vtk DataFile Version 3.0\nbad\nASCII\nDATASET UNSTRUCTURED_GRID\n";
const std::string kPoints = "POINTS 8 float\n0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1\n";
const std::string kCells = "CELLS 1 9\n8 0 1 2 3 4 5 6 7\n";
const std::string kTypes = "CELL_TYPES 1\n12\n";
const std::string kHex = kHead + kPoints + kCells + kTypes;
const std::string kFlags = "1 1 1 1 0 0 0 0\n";
const std::string kBinHead = "# vtk DataFile Version 3.0\nbad\nBINARY\nDATASET UNSTRUCTURED_GRID\n";

// Values as big-endian bytes, as BINARY files hold them.
template <typename T>
std::string big_endian(std::initializer_list<T> values) {
  std::string s;
  for (T v : values) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    for (int i = sizeof(T) - 1; i >= 0; --i) s += static_cast<char>(b[i]);
  }
  return s;
}
std::string be32(std::initializer_list<int32_t> v) { return big_endian(v); }
std::string be64(std::initializer_list<int64_t> v) { return big_endian(v); }

// POINTS of the unit cube in BINARY doubles, coordinate x of point `bad` replaced by `x`.
std::string binary_points(int bad = -1, double x = 0) {
  const double unit[24] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
  std::string s = "POINTS 8 double\n";
  for (int i = 0; i < 24; ++i) s += big_endian({i == 3 * bad ? x : unit[i]});
  return s + "\n";
}
std::string binary_cells() { return "CELLS 1 9\n" + be32({8, 0, 1, 2, 3, 4, 5, 6, 7}) + "\n"; }

// The line of byte `offset`, as an editor numbers lines.
int line_at(const std::string& s, size_t offset) {
  return 1 + static_cast<int>(std::count(s.begin(), s.begin() + offset, '\n'));
}

// In a file of the running test's own (ctest runs tests side by side).
std::string write_vtk(const std::string& name, const std::string& content) {
  const std::string path = ::testing::TempDir() +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "-" +
                           name + ".vtk";
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

// Reading path must throw InputError with one printable line that starts with the path and
// contains `text` (a line number as ":7: " and words). gtest's EXPECT_THROW checks no message.
::testing::AssertionResult refused_path(const std::string& path, const std::string& text) {
  try {
    read_vtk_legacy(path);
  } catch (const InputError& e) {
    const std::string m = e.what();
    if (m.rfind(path + ":", 0) != 0)
      return ::testing::AssertionFailure() << "message does not start with the path: " << m;
    for (char c : m)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
        return ::testing::AssertionFailure() << "message has a control character: " << m;
    if (m.find(text) == std::string::npos)
      return ::testing::AssertionFailure() << "expected '" << text << "' in\n" << m;
    return ::testing::AssertionSuccess();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "not an InputError: " << e.what();
  }
  return ::testing::AssertionFailure() << "read without an error, expected '" << text << "'";
}
::testing::AssertionResult refused(const std::string& content, const std::string& text) {
  return refused_path(write_vtk("refused", content), text);
}

TEST(VtkReader, ScalarsComponentCountIsOnlyReadFromTheScalarsLine) {
  // Without LOOKUP_TABLE the first value must not be taken for a component count.
  const std::string path = ::testing::TempDir() + "no_lut.vtk";
  std::ofstream(path) << kHex << "POINT_DATA 8\nSCALARS fixed int\n1 1 1 1 0 0 0 0\n";
  const HexMesh m = read_vtk_legacy(path);
  EXPECT_EQ(std::count(m.fixed.begin(), m.fixed.end(), 1), 4);
}

TEST(VtkReader, BinaryVtkIdTypeIsFourBytes) {
  // VTK's legacy writer writes vtkIdType arrays as 32-bit ints, and its reader reads them so.
  const std::string path = ::testing::TempDir() + "idtype.vtk";
  std::ofstream(path, std::ios::binary)
      << kBinHead << binary_points() << "CELLS 2 8\nOFFSETS vtkIdType\n"
      << be32({0, 8}) << "\nCONNECTIVITY vtkIdType\n"
      << be32({0, 1, 2, 3, 4, 5, 6, 7}) << "\nCELL_TYPES 1\n"
      << be32({12}) << "\n";
  const HexMesh m = read_vtk_legacy(path);
  EXPECT_EQ(m.num_hexes(), 1);
  EXPECT_EQ(m.hex_nodes[7], 7);
}

TEST(VtkReader, DatasetFieldDataIsSkipped) {
  // ParaView writes the time as field data of the whole dataset, before POINTS.
  const std::string path = ::testing::TempDir() + "time.vtk";
  std::ofstream(path) << kHead << "FIELD FieldData 2\nTIME 1 1 double\n0.5\nCYCLE 1 1 int\n3\n"
                      << kPoints << kCells << kTypes;
  EXPECT_EQ(read_vtk_legacy(path).num_hexes(), 1);
}

// ---- Bad input. Each refusal is an InputError with one printable line "PATH:LINE: what". ----

// A second POINTS section after the POINT_DATA of the first was read past its end (heap overflow).
TEST(VtkReaderRefuses, SecondPointsCellsOrCellTypesSection) {
  std::string nine_points = "POINTS 9 double\n";
  for (int i = 0; i < 27; ++i) nine_points += "0 ";
  EXPECT_TRUE(refused(one_hex_file(false) + nine_points + "\n",
                      ":18: a second POINTS section (the first is on line 5)"));
  EXPECT_TRUE(refused(kHead + kPoints + kCells + kCells + kTypes,
                      ":9: a second CELLS section (the first is on line 7)"));
  EXPECT_TRUE(refused(kHex + kTypes, ":11: a second CELL_TYPES section (the first is on line 9)"));
  EXPECT_TRUE(refused(kHex + "POINT_DATA 8\nPOINT_DATA 8\n",
                      ":12: a second POINT_DATA section (the first is on line 11)"));
  EXPECT_TRUE(refused(kHex + "POINT_DATA 8\nSCALARS fixed int\nLOOKUP_TABLE default\n" + kFlags +
                          "SCALARS fixed float\nLOOKUP_TABLE default\n" + kFlags,
                      ":15: a second point array 'fixed' (the first is on line 12)"));
}

// 3 * n, tuples * ncomp, ncomp * ntuples, 4 * size, pos + 1 + npts and offsets overflowed.
TEST(VtkReaderRefuses, CountsWhoseProductsOverflow) {
  EXPECT_TRUE(refused(kHead + "POINTS 3074457345618258603 float\n0 0 0\n",
                      ":5: 3074457345618258603 points is more than hexsmooth can index"));
  EXPECT_TRUE(refused(kHex + "POINT_DATA 8\nSCALARS fixed int 4611686018427387904\n",
                      ":12: SCALARS component count must be 1 to 4, found 4611686018427387904"));
  EXPECT_TRUE(refused(kHex + "POINT_DATA 8\nFIELD f 1\nGLOBAL_ID 2305843009213693952 8 int\n",
                      ":13: FIELD array 'GLOBAL_ID': 2305843009213693952 x 8 values overflow"));
  EXPECT_TRUE(refused(kHead + "FIELD f 1\nTIME 4294967296 4294967296 double\n",
                      ":6: FIELD array 'TIME': 4294967296 x 4294967296 values overflow"));
  EXPECT_TRUE(refused(kHex + "POINT_DATA 8\nLOOKUP_TABLE lut 4611686018427387904\n",
                      ":12: LOOKUP_TABLE: 4611686018427387904 x 4 values overflow 64 bits"));
  EXPECT_TRUE(refused(kHead + kPoints + "CELLS 1 9\n9223372036854775807 0 1 2 3 4 5 6 7\n",
                      ":8: expected an int in CELLS (value 1 of 9), found '9223372036854775807'"));
  EXPECT_TRUE(refused(kHead + kPoints + "CELLS 1 9\n2147483647 0 1 2 3 4 5 6 7\n",
                      ":8: CELLS declares size 9 but cell 0 with 2147483647 nodes runs past"));
  EXPECT_TRUE(refused(kHead + kPoints + "CELLS 2 8\nOFFSETS vtktypeint64\n0 9000000000000000000\n",
                      ":9: OFFSETS value 9000000000000000000 is past the CONNECTIVITY size 8"));
  EXPECT_TRUE(refused(kBinHead + "CELLS 2 8\nOFFSETS vtktypeint64\n" + be64({0, INT64_MAX}),
                      ":7: OFFSETS value 9.2233720368547758e+18 is past the CONNECTIVITY size"));
}

// Counts of 10^12 ended in std::bad_alloc or length_error; smaller ones allocated gigabytes.
TEST(VtkReaderRefuses, CountsLargerThanTheFileCanHold) {
  EXPECT_TRUE(refused(kHead + "POINTS 1000000000000 float\n0 0 0\n",
                      ":5: 1000000000000 points is more than hexsmooth can index (2147483647)"));
  EXPECT_TRUE(refused(kHead + kPoints + "CELLS 1000000000000 9000000000000\n",
                      ":7: 1000000000000 cells is more than hexsmooth can index"));
  EXPECT_TRUE(refused(kHead + kPoints + "CELL_TYPES 1000000000000\n12\n",
                      ":7: 1000000000000 cell types is more than hexsmooth can index"));
  EXPECT_TRUE(refused(kHead + "POINTS 2000000000 float\n0 0 0\n",
                      ":6: unexpected end of file in POINTS (read 3 of 6000000000 values)"));
  EXPECT_TRUE(refused(kHex + "POINT_DATA 8\nFIELD f 1\nbig 1000000000000 8 double\n",
                      ":13: unexpected end of file in FIELD array 'big' (read 0 of 8000000000000"));
  EXPECT_TRUE(
      refused(kBinHead + "POINTS 100000000 double\n" + be64({0}),
              ":6: unexpected end of file in binary POINTS (need 2400000000 bytes, 8 left)"));
  EXPECT_TRUE(refused(kBinHead + "FIELD f 1\nTIME 4294967296 4294967295 double\n",
                      ":7: unexpected end of file in binary FIELD array 'TIME' (need more than "
                      "2^64 bytes, 0 left)"));
}

// The same through the CLI with the address space capped at 1 GB: the 2.4 GB these files used to
// ask for before they were refused ended in std::bad_alloc and exit code 1.
TEST(VtkReaderRefuses, DeclaredSizesAllocateNothingTheFileCannotHold) {
  if (kSanitized) GTEST_SKIP() << "sanitizers reserve more address space than the cap";
  const std::string files[] = {
      kBinHead + "POINTS 100000000 double\n" + be64({0}),
      kHead + "POINTS 2000000000 float\n0 0 0\n",
      kBinHead + binary_points() + "CELLS 100000000 900000000\n" + be32({8, 0, 1}),
      kHead + kPoints + "CELLS 200000000 1800000000\n8 0 1 2 3 4 5 6 7\n",
      kHex + "POINT_DATA 8\nFIELD f 1\nbig 1000000000 100 double\n0\n"};
  int i = 0;
  for (const std::string& content : files) {
    const std::string path = write_vtk("capped" + std::to_string(i++), content);
    const test::CommandResult r = test::run_cli("quality " + path, "ulimit -v 1000000;");
    EXPECT_EQ(r.exit_code, 2) << path << ": " << r.output;
    EXPECT_NE(r.output.find(path + ":"), std::string::npos) << r.output;
  }
}

// The whole stream was read: /dev/zero grew to 4 GB, a FIFO blocked, a directory read as empty.
TEST(VtkReaderRefuses, WhatIsNotARegularFileAndTheEmptyFile) {
  const std::string dir = test::fresh_dir("vtk_not_files");
  EXPECT_TRUE(refused_path(dir, dir + ": is a directory, not a file"));
  EXPECT_TRUE(refused_path("/dev/zero", "/dev/zero: not a regular file"));
  const std::string fifo = dir + "/fifo.vtk";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_TRUE(refused_path(fifo, fifo + ": not a regular file"));
  EXPECT_TRUE(refused("", ":1: empty file, not a legacy VTK file"));
  EXPECT_TRUE(refused(kHead, ":4: no POINTS section before the end of the file"));
  EXPECT_TRUE(refused("# vtk DataFile Version 3.0\n",
                      ":1: unexpected end of file, expected the "
                      "title line"));
}

// POINTS 216 CELLS was read as if CELLS were a type; the type must be a VTK type name.
TEST(VtkReaderRefuses, DataTypesThatAreNotVtkTypeNames) {
  EXPECT_TRUE(refused(kHead + "POINTS 8 CELLS\n" + kPoints.substr(15),
                      ":5: unknown data type 'CELLS' for POINTS (expected float, double"));
  EXPECT_TRUE(refused(kHex + "POINT_DATA 8\nSCALARS fixed integer\n" + kFlags,
                      ":12: unknown data type 'integer' for SCALARS 'fixed'"));
  EXPECT_TRUE(refused(kHead + kPoints + "CELLS 2 8\nOFFSETS bit\n0 8\n",
                      ":8: unknown data type 'bit' for OFFSETS"));
  EXPECT_TRUE(refused(kBinHead + "POINTS 8 string\n", ":5: unknown data type 'string' for POINTS"));
}

// 8.5 nodes or cell type 12.5 were truncated to 8 and 12 and accepted.
TEST(VtkReaderRefuses, NonIntegersInIntegerArrays) {
  const std::string pts = kHead + kPoints;
  EXPECT_TRUE(refused(pts + "CELLS 1 9\n8.5 0 1 2 3 4 5 6 7\n" + kTypes,
                      ":8: expected an int in CELLS (value 1 of 9), found '8.5'"));
  EXPECT_TRUE(refused(pts + "CELLS 1 9\n8 0 1.5 2 3 4 5 6 7\n" + kTypes,
                      ":8: expected an int in CELLS (value 3 of 9), found '1.5'"));
  EXPECT_TRUE(refused(pts + "CELLS 1 9\n8 0 1 2 3 4 5 6\n1e300\n" + kTypes,
                      ":9: expected an int in CELLS (value 9 of 9), found '1e300'"));
  EXPECT_TRUE(refused(pts + "CELLS 1 9\n8 0 1 2 nan 4 5 6 7\n" + kTypes,
                      ":8: expected an int in CELLS (value 5 of 9), found 'nan'"));
  EXPECT_TRUE(refused(pts + kCells + "CELL_TYPES 1\n12.5\n",
                      ":10: expected an int in CELL_TYPES (value 1 of 1), found '12.5'"));
  EXPECT_TRUE(refused(pts + "CELLS 2 8\nOFFSETS vtktypeint64\n0 8.5\n",
                      ":9: expected a vtktypeint64 in OFFSETS (value 2 of 2), found '8.5'"));
  EXPECT_TRUE(refused(pts + "CELLS 2 8\nOFFSETS float\n0\n7.5\n",
                      ":10: expected an integer in OFFSETS, found 7.5"));
  EXPECT_TRUE(
      refused(pts + "CELLS 2 8\nOFFSETS int\n0 8\nCONNECTIVITY double\n0 1 2 3\n4 5 6 inf\n",
              ":12: expected an integer in CONNECTIVITY, found inf"));
  EXPECT_TRUE(refused(kHex + "CELL_DATA 1\nSCALARS GLOBAL_ID double\n2.5\n",
                      ":13: SCALARS 'GLOBAL_ID' value 1 is not a global id (an integer from 0 to "
                      "2^53), found 2.5"));
  EXPECT_TRUE(refused(kHex + "POINT_DATA 8\nFIELD f 1\nGLOBAL_ID 1 8 long\n0 1 2 3 4 5 6 -7\n",
                      ":14: FIELD array 'GLOBAL_ID' value 8 is not a global id"));
}

// NaN coordinates were refused without a line; a NaN flag fixed its node.
TEST(VtkReaderRefuses, NonFiniteValuesNameThePointAndTheLine) {
  EXPECT_TRUE(refused(kHead + "POINTS 8 float\n0 0 0\n1 nan 0\n" + kPoints.substr(27),
                      ":7: point 1 has a non-finite coordinate (nan)"));
  EXPECT_TRUE(refused(kHead + "POINTS 8 double\n0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 -inf",
                      ":6: point 7 has a non-finite coordinate (-inf)"));
  EXPECT_TRUE(
      refused(kBinHead + binary_points(3, NAN), ":6: point 3 has a non-finite coordinate (nan)"));
  EXPECT_TRUE(refused(kHex + "POINT_DATA 8\nSCALARS fixed float\n1 1 1 nan 0 0 0 0\n",
                      ":13: SCALARS 'fixed' value 4 is not a finite number, found nan"));
}

// A cell type of -12 or 2^32 + 12 was refused without a line, or cast to int (undefined).
TEST(VtkReaderRefuses, CellTypesThatAreNotHexahedra) {
  const std::string cells = kHead + kPoints + kCells;
  EXPECT_TRUE(refused(cells + "CELL_TYPES 1\n-12\n",
                      ":10: cell 0 is VTK type -12 (unknown, 8 nodes); only hexahedra (type 12)"));
  EXPECT_TRUE(refused(cells + "CELL_TYPES 1\n4294967308\n",
                      ":10: expected an int in CELL_TYPES (value 1 of 1), found '4294967308'"));
  EXPECT_TRUE(refused(cells + "CELL_TYPES 1\n11\n", ":10: cell 0 is VTK type 11 (voxel, 8 nodes)"));
  EXPECT_TRUE(refused(kHead + "CELL_TYPES 1\n25\n" + kPoints + kCells,
                      ":6: cell 0 is VTK type 25 (quadratic hexahedron); only hexahedra"));
  EXPECT_TRUE(refused(kHead + "CELL_TYPES 1\n12\n" + kPoints + "CELLS 1 5\n4 0 1 2 3\n",
                      ":5: cell 0 is VTK type 12 (hexahedron, 4 nodes); only hexahedra"));
  const std::string bin = kBinHead + binary_points() + binary_cells() + "CELL_TYPES 1\n";
  EXPECT_TRUE(refused(bin + be32({10}) + "\n",
                      ":" + std::to_string(line_at(bin, bin.size())) + ": cell 0 is VTK type 10"));
}

// Counts that are not numbers, or negative ones (CELL_TYPES -1 before CELLS allocated 2^64).
TEST(VtkReaderRefuses, CountsThatAreNotCounts) {
  EXPECT_TRUE(
      refused(kHead + "POINTS eight float\n", ":5: expected the number of points, found 'eight'"));
  EXPECT_TRUE(refused(kHead + "POINTS 0 float\n", ":5: POINTS count must be positive, found 0"));
  EXPECT_TRUE(
      refused(kHead + kPoints + "CELLS 1 9.0\n", ":7: expected the CELLS list size, found '9.0'"));
  EXPECT_TRUE(refused(kHead + kPoints + "CELLS -1 9\n",
                      ":7: the number of cells must not be negative, found -1"));
  EXPECT_TRUE(refused(kHead + "CELL_TYPES -1\n",
                      ":5: the number of cell types must not be negative, found -1"));
  EXPECT_TRUE(
      refused(kHex + "POINT_DATA 8e0\n", ":11: expected the number of tuples, found '8e0'"));
  EXPECT_TRUE(refused(kHex + "POINT_DATA -8\n", ":11: POINT_DATA -8 does not match the 8 points"));
  EXPECT_TRUE(refused(kHex + "POINT_DATA 8\nFIELD f x\n",
                      ":12: expected the FIELD array count, found 'x'"));
  EXPECT_TRUE(refused(kHex + "POINT_DATA 8\nFIELD f -1\n",
                      ":12: the FIELD array count must not be negative, found -1"));
  EXPECT_TRUE(refused(kHex + "POINT_DATA 8\nSCALARS fixed int one\n",
                      ":12: expected the SCALARS component count, found 'one'"));
}

// CELL_DATA 0 before CELLS was accepted; POINT_DATA before POINTS said "does not match 0 points".
TEST(VtkReaderRefuses, AttributeDataBeforeItsGeometry) {
  EXPECT_TRUE(refused(kHead + "POINT_DATA 8\n" + kPoints, ":5: POINT_DATA before POINTS"));
  EXPECT_TRUE(refused(kHead + kPoints + "CELL_DATA 0\nSCALARS GLOBAL_ID int\n" + kCells + kTypes,
                      ":7: CELL_DATA before CELLS"));
}

// Component counts of 0 made the data read as keywords; field tuples that did not match were
// silently dropped; a negative lookup table size asked for 2^64 values.
TEST(VtkReaderRefuses, ComponentTupleAndTableSizes) {
  const std::string pd = kHex + "POINT_DATA 8\n";
  EXPECT_TRUE(refused(pd + "SCALARS fixed int 0\n" + kFlags,
                      ":12: SCALARS component count must be 1 to 4, found 0"));
  EXPECT_TRUE(refused(pd + "SCALARS fixed int 5\n" + kFlags,
                      ":12: SCALARS component count must be 1 to 4, found 5"));
  EXPECT_TRUE(refused(pd + "LOOKUP_TABLE lut -1\n",
                      ":12: the lookup table size must not be negative, found -1"));
  EXPECT_TRUE(refused(pd + "LOOKUP_TABLE lut 2\n0 0 0 1 1 1 1\n",
                      ":13: unexpected end of file in LOOKUP_TABLE (read 7 of 8 values)"));
  EXPECT_TRUE(refused(pd + "FIELD f 1\nGLOBAL_ID 1 7 int\n1 2 3 4 5 6 7\n",
                      ":13: FIELD array 'GLOBAL_ID' has 7 tuples, but POINT_DATA has 8"));
  EXPECT_TRUE(refused(pd + "FIELD f 1\nGLOBAL_ID 0 8 int\n",
                      ":13: FIELD array 'GLOBAL_ID' component count must be positive, found 0"));
  EXPECT_TRUE(refused(pd + "VECTORS v float\n0 0 0\n", ":13: unexpected end of file in VECTORS"));
  EXPECT_TRUE(refused(pd + "COLOR_SCALARS c 3\n",
                      ":12: unknown keyword 'COLOR_SCALARS' in "
                      "POINT_DATA"));
}

// Ids that repeat are refused on the line of the array that gave them.
TEST(VtkReaderRefuses, GlobalIdsThatRepeat) {
  EXPECT_TRUE(refused(kHex + "POINT_DATA 8\nSCALARS GLOBAL_ID int\nLOOKUP_TABLE default\n"
                             "1 2 3 4 5 6 7 3\n",
                      ":12: node global id 3 appears more than once"));
}

// A binary token or a long one in the message must not break the one-line rule.
TEST(VtkReaderRefuses, MessagesStayOnOneLine) {
  const std::string junk =
      std::string("\x01\x7f\xff", 3) + std::string(1, '\0') + std::string(100, 'x');
  EXPECT_TRUE(refused(kHex + junk + "\n", ":11: unknown keyword '\\x01\\x7F\\xFF\\x00xxxx"));
  EXPECT_TRUE(
      refused(kHex + std::string(100, 'K'), "unknown keyword '" + std::string(40, 'K') + "...'"));
  EXPECT_TRUE(refused("# vtk DataFile Version 3.0\nt\nASCI\x1b[2J\n",
                      ":3: expected ASCII or BINARY, found 'ASCI\\x1B[2J'"));
  EXPECT_TRUE(refused("# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n",
                      ":4: dataset is 'POLYDATA'; only UNSTRUCTURED_GRID is supported"));
  EXPECT_TRUE(refused("# vtk DataFile Version 3.0\nt\nASCII\nDATA SET\n",
                      ":4: expected DATASET, found 'DATA'"));
  EXPECT_TRUE(refused(kHex + "POINTS\r\n", ":11: a second POINTS section"));
}

// Errors found after the data name the line of the data, not the line after it; in BINARY files
// the lines are counted as an editor counts them, newline bytes in the data included.
TEST(VtkReaderRefuses, LineNumbersNameTheOffendingLine) {
  const std::string bin = kBinHead + binary_points() + binary_cells() + "CELL_TYPES 1\n" +
                          be32({12}) + "\nPOINT_DATA 8\nSCALARS fixed int\nLOOKUP_TABLE default\n" +
                          be32({10, 10, 0, 0, 0, 0, 0, 0}) + "\nBOGUS\n";  // 10 is 00 00 00 0A
  EXPECT_TRUE(refused(bin, ":" + std::to_string(line_at(bin, bin.find("BOGUS"))) +
                               ": unknown keyword 'BOGUS' in POINT_DATA"));
  EXPECT_TRUE(refused(kHead +
                          "POINTS 8 float\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1"
                          "\nCELLS 1 9\n8 0 1 2 3\n4 5 6 8\n",
                      ":16: cell 0 refers to node 8, but there are 8 points"));
  EXPECT_TRUE(refused(kHead + kPoints + "CELLS 2 9\n8 0 1 2 3 4 5 6 7\n" + kTypes,
                      ":8: CELLS declares size 9 but cell 1 of 2 starts past its end"));
  EXPECT_TRUE(refused(kHead + kPoints + "CELLS 1 10\n8 0 1 2 3 4 5 6 7\n0\n" + kTypes,
                      ":9: CELLS declares size 10 but its 1 cells use 9"));
  EXPECT_TRUE(refused(kHead + "CELLS 1 9\n8 0 1 2 3 4 5 6 9\n" + kTypes + kPoints,
                      ":5: cell 0 refers to node 9, but there are 8 points"));
  EXPECT_TRUE(refused(kHead + kPoints +
                          "CELLS 2 8\nOFFSETS int\n0 4\nCONNECTIVITY int\n0 1 2 3 4 "
                          "5 6 7\n",
                      ":9: OFFSETS end at 4, not at the CONNECTIVITY size 8"));
  EXPECT_TRUE(refused(kHead + kPoints + "CELLS 2 8\nOFFSETS int\n0 8\nCELLS_TYPES int\n",
                      ":10: expected CONNECTIVITY after OFFSETS, found 'CELLS_TYPES'"));
}

}  // namespace
}  // namespace hexsmooth
