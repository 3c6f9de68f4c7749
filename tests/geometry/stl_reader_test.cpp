// The STL reader: binary, ASCII (LF and CRLF), binary with a "solid" header, exact vertex merging,
// and every kind of bad input as one InputError naming the file.
#include "io/stl_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "geometry/stl_shapes.hpp"
#include "test_support.hpp"
#include "util/errors.hpp"

namespace hexsmooth {
namespace {

std::vector<test::Facet> unit_box() {
  const double lo[3] = {0, 0, 0}, hi[3] = {1, 2, 0.5};
  return test::box_facets(lo, hi);
}

void expect_same(const IndexedTriangles& a, const IndexedTriangles& b) {
  EXPECT_TRUE(test::same_bits(a.vertices, b.vertices));
  EXPECT_EQ(a.triangles, b.triangles);
}

TEST(StlReader, BinaryBoxMergesToEightVertices) {
  const IndexedTriangles t = parse_stl(test::binary_stl(unit_box()), "box.stl");
  EXPECT_EQ(t.triangle_count(), 12);
  EXPECT_EQ(t.vertex_count(), 8);
  for (double c : t.vertices) EXPECT_TRUE(c == 0 || c == 1 || c == 2 || c == 0.5) << c;
}

TEST(StlReader, AsciiLfCrlfAndSolidHeaderBinaryReadTheSame) {
  const IndexedTriangles binary = parse_stl(test::binary_stl(unit_box()), "a.stl");
  expect_same(parse_stl(test::ascii_stl(unit_box()), "b.stl"), binary);
  expect_same(parse_stl(test::ascii_stl(unit_box(), "\r\n"), "c.stl"), binary);
  expect_same(parse_stl(test::binary_stl(unit_box(), "solid box, but binary"), "d.stl"), binary);
}

TEST(StlReader, AsciiKeywordsInAnyCaseSeveralSolidsAndPlusSigns) {
  const std::string text =
      "SOLID one\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX +1 0 0\nVERTEX 0 1e0 0\n"
      "ENDLOOP\nENDFACET\nENDSOLID one\nsolid two\nfacet normal nan nan nan\nouter loop\n"
      "vertex 0 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\nendsolid\n";
  const IndexedTriangles t = parse_stl(text, "two.stl");
  EXPECT_EQ(t.triangle_count(), 2);
  EXPECT_EQ(t.vertex_count(), 4);  // (0,0,0) and (0,1,0) shared
  EXPECT_EQ(t.triangles, (std::vector<int>{0, 1, 2, 0, 2, 3}));
}

TEST(StlReader, MergesExactlyEqualCoordinatesOnly) {
  const float next = std::nextafter(1.0f, 2.0f);
  const std::vector<test::Facet> f = {{0, 0, 0, 1, 0, 0, 0, 1, 0},
                                      {-0.0, 0, 0, next, 0, 0, 0, 1, 0}};
  const IndexedTriangles t = parse_stl(test::binary_stl(f), "m.stl");
  EXPECT_EQ(t.vertex_count(), 4);  // -0 is +0; 1 and the next float are two vertices
  EXPECT_EQ(t.triangles, (std::vector<int>{0, 1, 2, 0, 3, 2}));
  EXPECT_FALSE(std::signbit(t.vertices[0]));
}

std::string with_count(std::string bytes, uint32_t n) {
  std::memcpy(&bytes[80], &n, 4);
  return bytes;
}

TEST(StlReader, BadBinaryInput) {
  const std::string good = test::binary_stl(unit_box());
  EXPECT_THROW_MSG(parse_stl(good.substr(0, good.size() - 7), "cut.stl"), InputError,
                   "cut.stl: not an STL file, or a truncated one: its binary header counts 12 "
                   "triangles (684 bytes) but the file has 677 bytes");
  EXPECT_THROW_MSG(parse_stl(with_count(good, 0xFFFFFFFFu), "huge.stl"), InputError,
                   "counts 4294967295 triangles (214748364834 bytes)");
  EXPECT_THROW_MSG(parse_stl(good.substr(0, 84).replace(80, 4, 4, '\0'), "empty.stl"), InputError,
                   "empty.stl: binary STL with no triangles");
  for (float bad :
       {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    std::string b = good;
    std::memcpy(&b[84 + 50 * 3 + 12 + 4 * 5], &bad, 4);
    EXPECT_THROW_MSG(parse_stl(b, "nan.stl"), InputError, "nan.stl: triangle 4: vertex coordinate");
  }
}

TEST(StlReader, BadAsciiInputNamesTheLine) {
  const std::string good = test::ascii_stl(unit_box(), "\r\n");
  EXPECT_THROW_MSG(parse_stl(good.substr(0, good.size() / 2), "half.stl"), InputError,
                   "ends early (truncated?)");
  EXPECT_THROW_MSG(parse_stl("solid x\r\nendsolid x\r\n", "none.stl"), InputError,
                   "none.stl: ASCII STL with no triangles");
  std::string nan = good;
  nan.replace(nan.find("vertex 0 0 0"), 12, "vertex 0 nan 0");
  EXPECT_THROW_MSG(parse_stl(nan, "nan.stl"), InputError, "nan.stl:4: vertex coordinate");
  std::string word = good;
  word.replace(word.find("endloop"), 7, "endlooq");
  EXPECT_THROW_MSG(parse_stl(word, "word.stl"), InputError,
                   "word.stl:7: expected 'endloop', found 'endlooq'");
  EXPECT_THROW_MSG(parse_stl("solid x\nfacet normal 0 0 one\n", "n.stl"), InputError,
                   "n.stl:2: expected a normal component, found 'one'");
  EXPECT_THROW_MSG(parse_stl("hello", "hello.stl"), InputError, "hello.stl: not an STL file");
  EXPECT_THROW_MSG(parse_stl(std::string(200, 'x'), "x.stl"), InputError,
                   "x.stl: not an STL file, or a truncated one");
  EXPECT_THROW_MSG(read_stl("/nonexistent/part.stl"), InputError, "/nonexistent/part.stl");
}

// The hand-made malformed files (tests/malformed/stl, made by make_malformed.py) run through
// `hexsmooth mesh` in the malformed-input driver, each with the message of its .expect file.

}  // namespace
}  // namespace hexsmooth
