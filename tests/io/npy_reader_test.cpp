// The NPY label reader: every integer dtype in both byte orders, C and fortran order, format
// versions 1.0, 2.0 and 3.0 (bytes built here), numpy-written files (tests/data/images), the
// header's spacing and padding as numpy and other writers leave them, and every kind of bad input
// as one InputError naming the file and the value.
#include "io/npy_reader.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <map>

#include "test_support.hpp"
#include "util/errors.hpp"

namespace hexsmooth {
namespace {

constexpr int kShape[3] = {2, 3, 4};  // odd extents, all different: an axis mix-up shows
constexpr int kVoxels = 24;

// An .npy file as numpy writes it: magic, version, header length, the dict padded with spaces to
// a multiple of 64 bytes and ended by a newline, then the data.
std::string npy(const std::string& dict, const std::string& data, int version = 1) {
  const size_t prefix = version == 1 ? 10 : 12;
  std::string header = dict;
  header.append((64 - (prefix + header.size() + 1) % 64) % 64, ' ');
  header += '\n';
  std::string out("\x93NUMPY", 6);
  out += char(version);
  out += '\0';
  for (size_t b = 0; b < prefix - 8; ++b) out += char((header.size() >> (8 * b)) & 0xFF);
  return out + header + data;
}

std::string dict(const std::string& descr, bool fortran, const std::string& shape) {
  return "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") +
         ", 'shape': " + shape + ", }";
}

// `bytes` bytes of v, little- or big-endian.
std::string encode(uint64_t v, int bytes, bool big) {
  std::string s(static_cast<size_t>(bytes), '\0');
  for (int b = 0; b < bytes; ++b) s[big ? bytes - 1 - b : b] = char((v >> (8 * b)) & 0xFF);
  return s;
}

// The data of a (2, 3, 4) array whose voxel (i, j, k) holds value(i + 2 (j + 3 k)), in the
// file's order: C (z fastest) or fortran (x fastest).
template <class F>
std::string data_of(F value, int bytes, bool big, bool fortran) {
  std::string s;
  if (fortran) {
    for (int e = 0; e < kVoxels; ++e) s += encode(value(e), bytes, big);
  } else {
    for (int i = 0; i < kShape[0]; ++i)
      for (int j = 0; j < kShape[1]; ++j)
        for (int k = 0; k < kShape[2]; ++k)
          s += encode(value(i + kShape[0] * (j + kShape[1] * k)), bytes, big);
  }
  return s;
}

void expect_scaled_index(const LabelVolume& v, int64_t scale) {
  EXPECT_EQ(v.nx, 2);
  EXPECT_EQ(v.ny, 3);
  EXPECT_EQ(v.nz, 4);
  ASSERT_EQ(v.labels.size(), size_t(kVoxels));
  for (int e = 0; e < kVoxels; ++e) EXPECT_EQ(v.labels[e], e * scale) << "voxel index " << e;
}

TEST(NpyReader, EveryDtypeByteOrderMemoryOrderAndVersion) {
  struct Type {
    const char* code;
    int bytes;
    int64_t scale;  // fills the high bytes: 23 * scale stays within the type and int32
  };
  const Type types[] = {{"u1", 1, 10},       {"i1", 1, 5},        {"u2", 2, 2000},
                        {"i2", 2, 1000},     {"u4", 4, 90000000}, {"i4", 4, 90000000},
                        {"u8", 8, 90000000}, {"i8", 8, 90000000}};
  for (const Type& t : types)
    for (const char* order : {"<", ">", "|"})
      for (bool fortran : {false, true})
        for (int version : {1, 2, 3}) {
          if (order[0] == '|' && t.bytes > 1) continue;
          const std::string descr = order + std::string(t.code);
          SCOPED_TRACE(descr + (fortran ? " fortran" : " C") + " v" + std::to_string(version));
          const std::string data = data_of([&](int e) { return uint64_t(e * t.scale); }, t.bytes,
                                           order[0] == '>', fortran);
          const LabelVolume v =
              parse_npy_labels(npy(dict(descr, fortran, "(2, 3, 4)"), data, version), "typed.npy");
          EXPECT_EQ(v.origin, "typed.npy");
          expect_scaled_index(v, t.scale);
        }
}

std::string image(const std::string& name) {
  return std::string(HEXSMOOTH_SOURCE_DIR) + "/tests/data/images/" + name;
}

TEST(NpyReader, ReadsNumpyWrittenFiles) {
  expect_scaled_index(read_npy_labels(image("small_u1.npy")), 10);
  expect_scaled_index(read_npy_labels(image("small_i2_be_fortran.npy")), 1000);
  expect_scaled_index(read_npy_labels(image("small_u4_v2.npy")), 90000000);
  expect_scaled_index(read_npy_labels(image("small_i8_be_fortran_v3.npy")), 90000000);
}

TEST(NpyReader, PhantomsHaveTheVoxelCountsOfTheirJson) {
  for (const char* name : {"nested_spheres_30", "ball_rod_30", "voronoi_30"}) {
    SCOPED_TRACE(name);
    const LabelVolume v = read_npy_labels(image(std::string(name) + ".npy"));
    EXPECT_EQ(v.nx, 30);
    EXPECT_EQ(v.ny, 30);
    EXPECT_EQ(v.nz, 30);
    std::map<int, int64_t> counts;
    for (int32_t l : v.labels) ++counts[l];
    const auto doc = nlohmann::json::parse(test::slurp(image(std::string(name) + ".json")));
    std::map<int, int64_t> expected;
    for (const auto& [label, count] : doc["voxels"].items())
      expected[std::stoi(label)] = count.get<int64_t>();
    EXPECT_EQ(counts, expected);
  }
}

// ball_rod_30 is not symmetric in x: every voxel's label, evaluated here as phantoms.py does at
// the voxel's centre, shows that numpy's first index is x and that labels are stored x fastest.
TEST(NpyReader, BallRodVoxelsAreWhereTheGeometrySaysAlongEachAxis) {
  const LabelVolume v = read_npy_labels(image("ball_rod_30.npy"));
  const double n = 30, ball_r = 0.2 * n, rod_r = 0.12 * n;
  const double ball[3] = {0.35 * n, 0.5 * n, 0.5 * n}, rod[2] = {0.7 * n, 0.5 * n};
  int wrong = 0;
  for (int k = 0; k < v.nz; ++k)
    for (int j = 0; j < v.ny; ++j)
      for (int i = 0; i < v.nx; ++i) {
        const double x = i + 0.5, y = j + 0.5, z = k + 0.5;
        int label = 1;
        const double dx = x - ball[0], dy = y - ball[1], dz = z - ball[2];
        if (dx * dx + dy * dy + dz * dz < ball_r * ball_r) label = 2;
        const double rx = x - rod[0], ry = y - rod[1];
        if (rx * rx + ry * ry < rod_r * rod_r) label = 3;
        wrong += v.labels[size_t(i + v.nx * (j + v.ny * k))] != label;
      }
  EXPECT_EQ(wrong, 0);
}

TEST(NpyReader, HeaderSpacingQuotesAndPaddingAsWritersLeaveThem) {
  const std::string data = data_of([](int e) { return uint64_t(e); }, 1, false, false);
  for (const std::string& header : {
           std::string("{'descr':'|u1','fortran_order':False,'shape':(2,3,4)}"),
           std::string("{\"descr\": \"|u1\", \"fortran_order\": False, \"shape\": (2, 3, 4,)}"),
           std::string("{'shape': (2, 3, 4), 'fortran_order': False, 'descr': '<u1'}"),
           std::string(
               "{ 'descr' : '|u1' ,\n\t'fortran_order' : False ,\n 'shape' : ( 2 , 3 , 4 ) , }"),
           std::string("{'descr': '|u1', 'fortran_order': False, 'shape': (2L, 3L, 4L), }"),
       }) {
    SCOPED_TRACE(header);
    expect_scaled_index(parse_npy_labels(npy(header, data), "spaced.npy"), 1);
  }
  // No padding and no newline at all, and the 16-byte alignment of numpy before 1.19.
  const std::string bare = "{'descr': '|u1', 'fortran_order': False, 'shape': (2, 3, 4)}";
  std::string raw = std::string("\x93NUMPY\x01\x00", 8) + char(bare.size()) + '\0' + bare;
  expect_scaled_index(parse_npy_labels(raw + data, "bare.npy"), 1);
  std::string old = bare.substr(0, bare.size() - 1) + ", }";
  old.append((16 - (10 + old.size() + 1) % 16) % 16, ' ');
  old += '\n';
  raw = std::string("\x93NUMPY\x01\x00", 8) + char(old.size()) + '\0' + old;
  expect_scaled_index(parse_npy_labels(raw + data, "old.npy"), 1);
}

TEST(NpyReader, LabelsUpTo2To31Minus1AndNoFurther) {
  const auto one = [](uint64_t first, const char* descr, int bytes) {
    std::string data = encode(first, bytes, descr[0] == '>');
    for (int e = 1; e < kVoxels; ++e) data += encode(0, bytes, false);
    return npy(dict(descr, false, "(2, 3, 4)"), data);
  };
  EXPECT_EQ(parse_npy_labels(one(2147483647, "<u4", 4), "max.npy").labels[0], 2147483647);
  EXPECT_EQ(parse_npy_labels(one(2147483647, ">i8", 8), "max.npy").labels[0], 2147483647);
  EXPECT_THROW_MSG(parse_npy_labels(one(2147483648u, "<u4", 4), "big.npy"), InputError,
                   "big.npy: label 2147483648 at voxel (0, 0, 0) is above 2147483647");
  EXPECT_THROW_MSG(parse_npy_labels(one(~uint64_t{0}, "<u8", 8), "u8.npy"), InputError,
                   "u8.npy: label 18446744073709551615 at voxel (0, 0, 0) is above 2147483647");
  EXPECT_THROW_MSG(parse_npy_labels(one(~uint64_t{0}, ">i8", 8), "i8.npy"), InputError,
                   "i8.npy: label -1 at voxel (0, 0, 0) is negative");
  EXPECT_THROW_MSG(parse_npy_labels(one(0x80, "|i1", 1), "i1.npy"), InputError,
                   "i1.npy: label -128 at voxel (0, 0, 0) is negative");
  EXPECT_THROW_MSG(parse_npy_labels(one(0xFFFE, ">i2", 2), "i2.npy"), InputError,
                   "i2.npy: label -2 at voxel (0, 0, 0) is negative");
  EXPECT_THROW_MSG(parse_npy_labels(one(uint64_t{1} << 40, "<i8", 8), "i8.npy"), InputError,
                   "label 1099511627776 at voxel (0, 0, 0) is above 2147483647");
  // The voxel named is (i, j, k) whatever the file's order: the last one is (1, 2, 3) in both.
  for (bool fortran : {false, true}) {
    const std::string data =
        data_of([](int e) { return e == kVoxels - 1 ? uint64_t(0xFF) : 0; }, 1, false, fortran);
    EXPECT_THROW_MSG(parse_npy_labels(npy(dict("|i1", fortran, "(2, 3, 4)"), data), "last.npy"),
                     InputError, "last.npy: label -1 at voxel (1, 2, 3) is negative");
  }
}

std::string u1(const std::string& shape, const std::string& data) {
  return npy(dict("|u1", false, shape), data);
}

TEST(NpyReader, BadPrefixAndVersion) {
  EXPECT_THROW_MSG(parse_npy_labels("", "empty.npy"), InputError,
                   "empty.npy: not an .npy file (it does not start with \\x93NUMPY)");
  EXPECT_THROW_MSG(parse_npy_labels("PK\x03\x04 a zip, an .npz", "z.npy"), InputError,
                   "z.npy: not an .npy file but a zip archive (an .npz? numpy.save writes one "
                   "array as .npy)");
  EXPECT_THROW_MSG(parse_npy_labels("P5\n30 30\n255\n", "pgm.npy"), InputError,
                   "pgm.npy: not an .npy file (it does not start with \\x93NUMPY)");
  EXPECT_THROW_MSG(parse_npy_labels(std::string("\x93NUMPY\x01", 7), "short.npy"), InputError,
                   "short.npy: truncated .npy file: it ends inside the version");
  EXPECT_THROW_MSG(parse_npy_labels(std::string("\x93NUMPY\x02\x00\x10\x00", 10), "v2.npy"),
                   InputError, "v2.npy: truncated .npy file: it ends inside the header length");
  std::string v4 = u1("(2, 3, 4)", std::string(24, '\0'));
  v4[6] = 4;
  EXPECT_THROW_MSG(parse_npy_labels(v4, "v4.npy"), InputError,
                   "v4.npy: .npy format version 4.0 is not supported (1.0, 2.0 or 3.0)");
  v4[6] = 1, v4[7] = 1;
  EXPECT_THROW_MSG(parse_npy_labels(v4, "v11.npy"), InputError, "version 1.1 is not supported");
  std::string long_header = std::string("\x93NUMPY\x02\x00", 8) + encode(0xFFFFFFFF, 4, false);
  EXPECT_THROW_MSG(parse_npy_labels(long_header + "{}", "long.npy"), InputError,
                   "long.npy: truncated .npy file: its header length 4294967295 runs past the "
                   "end of the file (14 bytes)");
  const std::string huge = npy("{" + std::string(10000, ' ') + "}", std::string(24, '\0'));
  EXPECT_THROW_MSG(parse_npy_labels(huge, "huge.npy"), InputError,
                   "huge.npy: .npy header of 10038 bytes, longer than the 10000 numpy.load reads "
                   "by default");
}

TEST(NpyReader, MalformedHeaders) {
  const std::string d(24, '\0');
  const auto header_error = [&](const std::string& dict_text, const std::string& part) {
    EXPECT_THROW_MSG(parse_npy_labels(npy(dict_text, d), "h.npy"), InputError, part);
  };
  header_error("",
               "h.npy: malformed .npy header at column 55: ends early: expected '{' (the "
               "header is a Python dict)");
  header_error("[1, 2]", "at column 1: expected '{'");
  header_error("{'descr': '|u1', 'fortran_order': False}",
               "h.npy: malformed .npy header: no "
               "'shape' key");
  header_error("{'descr': '|u1', 'fortran_order': False, 'shape': (2, 3, 4), 'x': 1}",
               "h.npy: malformed .npy header: unknown key 'x' (expected descr, fortran_order, "
               "shape)");
  header_error("{'descr': '|u1', 'descr': '|u1', 'fortran_order': False, 'shape': (2, 3, 4)}",
               "at column 18: key 'descr' appears twice");
  header_error("{'descr': '|u1, 'fortran_order': False, 'shape': (2, 3, 4)}",
               "at column 18: expected ',' or '}', found 'fortran_orde'");
  header_error("{'descr: '|u1'}", "expected ':' after the key 'descr: '");
  header_error("{'descr': '|u1', 'fortran_order': false, 'shape': (2, 3, 4)}",
               "at column 35: expected a string, an integer, True, False, a tuple or a list, "
               "found 'false, 'shap'");
  header_error("{'descr': '|u1', 'fortran_order': 0, 'shape': (2, 3, 4)}",
               "h.npy: malformed .npy header: 'fortran_order' is not True or False");
  header_error("{'descr': '|u1', 'fortran_order': False, 'shape': [2, 3, 4]}",
               "h.npy: malformed .npy header: 'shape' is not a tuple");
  header_error("{'descr': '|u1', 'fortran_order': False, 'shape': (2, 3.5, 4)}",
               "expected a decimal integer (3 followed by more)");
  header_error("{'descr': '|u1', 'fortran_order': False, 'shape': (2, '3', 4)}",
               "'shape' holds something not an integer");
  header_error("{'descr': 5, 'fortran_order': False, 'shape': (2, 3, 4)}",
               "h.npy: malformed .npy header: 'descr' is not a string");
  header_error("{'descr': '|u1', 'fortran_order': False, 'shape': (2, 3, 4)} x",
               "expected only spaces and a newline after the dict, found 'x'");
  header_error("{'descr': '|u1', 'fortran_order': False, 'shape': (2, 3, 4)", "ends early");
  header_error("{'descr': '|u1",
               "h.npy: malformed .npy header at column 11: a string with no "
               "closing quote");
  header_error(
      "{'descr': '|u1', 'fortran_order': False, 'shape': (2, 3, 4" + std::string(100, ')') + "}",
      "expected ',' or '}', found ')))");
  header_error("{'descr': " + std::string(40, '[') + "'|u1'" + std::string(40, ']') + "}",
               "at column 28: nested deeper than 16");
  header_error("{'descr': '|u1', 'fortran_order': False, 'shape': (2, -3, 4)}",
               "h.npy: shape (2, -3, 4) has a negative extent");
  header_error("{'descr': '|u1', 'fortran_order': False, 'shape': (2, 3, 99999999999999999999)}",
               "h.npy: shape (2, 3, 99999999999999999999) has an extent 99999999999999999999 "
               "that does not fit in 64 bits");
}

TEST(NpyReader, UnsupportedDtypes) {
  const std::string d(8 * kVoxels, '\0');
  for (const char* descr :
       {"<f4", "<f8", "|b1", "|O", "<c16", "<U3", "|S4", "<M8[s]", "<i3", "<int32", "i4"}) {
    SCOPED_TRACE(descr);
    EXPECT_THROW_MSG(parse_npy_labels(npy(dict(descr, false, "(2, 3, 4)"), d), "t.npy"), InputError,
                     "t.npy: unsupported dtype '" + std::string(descr) +
                         "' (labels must be integers: u1, i1, u2, i2, u4, i4, u8, i8)");
  }
  EXPECT_THROW_MSG(parse_npy_labels(npy(dict("|i4", false, "(2, 3, 4)"), d), "t.npy"), InputError,
                   "t.npy: unsupported dtype '|i4' (byte order must be '<' or '>')");
  EXPECT_THROW_MSG(parse_npy_labels(npy(dict("=u1", false, "(2, 3, 4)"), d), "t.npy"), InputError,
                   "t.npy: unsupported dtype '=u1' (byte order must be '<' or '>', or '|')");
  const std::string structured =
      "{'descr': [('label', '<i4'), ('phase', '|u1')], 'fortran_order': False, 'shape': (2, 3, "
      "4), }";
  EXPECT_THROW_MSG(parse_npy_labels(npy(structured, d), "s.npy"), InputError,
                   "s.npy: unsupported dtype: a structured array (descr lists fields); labels "
                   "must be one integer per voxel");
}

TEST(NpyReader, ShapesAndSizes) {
  EXPECT_THROW_MSG(parse_npy_labels(u1("(24,)", std::string(24, '\0')), "s.npy"), InputError,
                   "s.npy: shape (24,) is not 3-D (labels are an array [x][y][z])");
  EXPECT_THROW_MSG(parse_npy_labels(u1("()", std::string(1, '\0')), "s.npy"), InputError,
                   "s.npy: shape () is not 3-D");
  EXPECT_THROW_MSG(parse_npy_labels(u1("(2, 3, 4, 1)", std::string(24, '\0')), "s.npy"), InputError,
                   "s.npy: shape (2, 3, 4, 1) is not 3-D");
  EXPECT_THROW_MSG(parse_npy_labels(u1("(2, 0, 4)", ""), "s.npy"), InputError,
                   "s.npy: shape (2, 0, 4) has an extent 0 (each must be at least 1)");
  EXPECT_THROW_MSG(parse_npy_labels(u1("(2, 3, 4)", std::string(23, '\0')), "s.npy"), InputError,
                   "s.npy: shape (2, 3, 4) of '|u1' needs 24 data bytes, the file has 23 after "
                   "its header (truncated)");
  EXPECT_THROW_MSG(parse_npy_labels(u1("(2, 3, 4)", std::string(25, '\0')), "s.npy"), InputError,
                   "needs 24 data bytes, the file has 25 after its header (trailing bytes)");
  // Counts far beyond the file, checked before anything is allocated.
  EXPECT_THROW_MSG(parse_npy_labels(npy(dict("<i8", false, "(1000, 1000, 1000)"), ""), "s.npy"),
                   InputError, "needs 8000000000 data bytes, the file has 0 after its header");
  EXPECT_THROW_MSG(parse_npy_labels(u1("(2048, 1024, 1024)", ""), "s.npy"), InputError,
                   "s.npy: shape (2048, 1024, 1024) has 2147483648 voxels, more than 2147483647");
  EXPECT_THROW_MSG(
      parse_npy_labels(u1("(4294967296, 4294967296, 4294967296)", ""), "s.npy"), InputError,
      "s.npy: shape (4294967296, 4294967296, 4294967296): the voxel count overflows 64 bits");
}

TEST(NpyReader, HexsmoothsOwnMetricsFileIsRefusedAsStructured) {
  const std::string dir = test::fresh_dir("npy_metrics");
  const test::CommandResult r =
      test::run_cli("quality " + test::mesquite("pave2.e.vtk") + " --metrics " + dir + "/m.npy");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THROW_MSG(read_npy_labels(dir + "/m.npy"), InputError,
                   dir + "/m.npy: unsupported dtype: a structured array");
}

TEST(NpyReader, FilesThatCannotBeRead) {
  EXPECT_THROW_MSG(read_npy_labels("/nonexistent/x.npy"), InputError,
                   "/nonexistent/x.npy: cannot open file");
  EXPECT_THROW_MSG(read_npy_labels(std::string(HEXSMOOTH_SOURCE_DIR) + "/tests/data/images"),
                   InputError, "is a directory, not a file");
}

}  // namespace
}  // namespace hexsmooth
