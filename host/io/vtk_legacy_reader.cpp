// Legacy VTK unstructured-grid reader, ASCII and BINARY (big-endian), the dialects of the shared
// Mesquite meshes included: SCALARS with or without a component count and LOOKUP_TABLE, FIELD data,
// float or double points, old-style CELLS or the 5.x OFFSETS/CONNECTIVITY form.
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>

#include "io/mesh_io.hpp"
#include "util/errors.hpp"

namespace hexsmooth {
namespace {

constexpr int kVtkHexahedron = 12;

const char* vtk_cell_name(int type) {
  switch (type) {
    case 1:
      return "vertex";
    case 3:
      return "line";
    case 5:
      return "triangle";
    case 7:
      return "polygon";
    case 8:
      return "pixel";
    case 9:
      return "quad";
    case 10:
      return "tetra";
    case 11:
      return "voxel";
    case 12:
      return "hexahedron";
    case 13:
      return "wedge";
    case 14:
      return "pyramid";
    case 25:
      return "quadratic hexahedron";
    default:
      return "unknown";
  }
}

// Bytes per value of a legacy type name in BINARY files; 0 for names we do not know.
int type_size(std::string_view t) {
  if (t == "double" || t == "long" || t == "unsigned_long" || t == "vtktypeint64" ||
      t == "vtktypeuint64" || t == "vtkIdType")
    return 8;
  if (t == "float" || t == "int" || t == "unsigned_int" || t == "vtktypeint32" ||
      t == "vtktypeuint32")
    return 4;
  if (t == "short" || t == "unsigned_short") return 2;
  if (t == "char" || t == "unsigned_char" || t == "signed_char") return 1;
  return 0;
}

class Cursor {
 public:
  Cursor(std::string path, std::string text) : path_(std::move(path)), text_(std::move(text)) {}

  [[noreturn]] void fail(const std::string& msg) const {
    throw InputError(path_ + ":" + std::to_string(line_) + ": " + msg);
  }
  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  std::string_view token(const char* what) {
    skip_space();
    if (pos_ >= text_.size()) fail(std::string("unexpected end of file, expected ") + what);
    const size_t begin = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return std::string_view(text_).substr(begin, pos_ - begin);
  }
  std::string_view peek_token() {
    const size_t pos = pos_;
    const int line = line_;
    skip_space();
    size_t end = pos_;
    while (end < text_.size() && !is_space(text_[end])) ++end;
    std::string_view t = std::string_view(text_).substr(pos_, end - pos_);
    pos_ = pos;
    line_ = line;
    return t;
  }
  std::string line_text() {
    const size_t end = text_.find('\n', pos_);
    std::string s = text_.substr(pos_, end == std::string::npos ? std::string::npos : end - pos_);
    pos_ = end == std::string::npos ? text_.size() : end + 1;
    ++line_;
    if (!s.empty() && s.back() == '\r') s.pop_back();
    return s;
  }
  int64_t integer(const char* what) {
    std::string_view t = token(what);
    int64_t v = 0;
    auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size())
      fail(std::string("expected ") + what + ", found '" + std::string(t) + "'");
    return v;
  }
  // Reads count values of the given legacy type as doubles (exact for integers below 2^53).
  std::vector<double> values(size_t count, std::string_view type, bool binary, const char* what) {
    std::vector<double> out(count);
    if (binary) {
      read_binary(out, type, what);
      return out;
    }
    for (size_t i = 0; i < count; ++i) {
      skip_space();
      if (pos_ >= text_.size())
        fail(std::string("unexpected end of file in ") + what + " (read " + std::to_string(i) +
             " of " + std::to_string(count) + " values)");
      const size_t begin = pos_;
      while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
      auto [end, ec] = std::from_chars(text_.data() + begin, text_.data() + pos_, out[i]);
      if (ec != std::errc() || end != text_.data() + pos_)
        fail(std::string("expected a number in ") + what + " (value " + std::to_string(i + 1) +
             " of " + std::to_string(count) + "), found '" + text_.substr(begin, pos_ - begin) +
             "'");
    }
    return out;
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  void read_binary(std::vector<double>& out, std::string_view type, const char* what) {
    // Binary data starts right after the newline that ends the header line.
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    if (pos_ < text_.size()) ++pos_, ++line_;
    const int size = type_size(type);
    if (size == 0) fail("unsupported data type '" + std::string(type) + "' in " + what);
    if (text_.size() - pos_ < out.size() * size)
      fail(std::string("unexpected end of file in binary ") + what + " (need " +
           std::to_string(out.size() * size) + " bytes, " + std::to_string(text_.size() - pos_) +
           " left)");
    const unsigned char* p = reinterpret_cast<const unsigned char*>(text_.data()) + pos_;
    for (size_t i = 0; i < out.size(); ++i, p += size) {
      uint64_t bits = 0;
      for (int b = 0; b < size; ++b) bits = (bits << 8) | p[b];  // big-endian
      out[i] = decode(bits, type, size);
    }
    pos_ += out.size() * size;
  }
  static double decode(uint64_t bits, std::string_view type, int size) {
    if (type == "double") {
      double d;
      std::memcpy(&d, &bits, 8);
      return d;
    }
    if (type == "float") {
      const uint32_t b32 = static_cast<uint32_t>(bits);
      float f;
      std::memcpy(&f, &b32, 4);
      return f;
    }
    const bool is_unsigned =
        type.rfind("unsigned", 0) == 0 || type == "vtktypeuint64" || type == "vtktypeuint32";
    if (is_unsigned || size == 8) return static_cast<double>(static_cast<int64_t>(bits));
    const int shift = 64 - 8 * size;  // sign-extend
    return static_cast<double>(static_cast<int64_t>(bits << shift) >> shift);
  }

  std::string path_;
  std::string text_;
  size_t pos_ = 0;
  int line_ = 1;
};

struct Sections {
  std::vector<double> points;
  std::vector<int64_t> cell_offsets;  // CSR over cell_conn
  std::vector<double> cell_conn;
  std::vector<double> cell_types;
  std::vector<double> fixed, point_gid, cell_gid;
  bool has_points = false, has_cells = false, has_types = false;
};

void read_cells(Cursor& in, Sections& s, bool binary) {
  const int64_t n = in.integer("the number of cells");
  const int64_t size = in.integer("the CELLS list size");
  if (n < 0 || size < 0) in.fail("negative CELLS counts");
  if (in.peek_token() == "OFFSETS") {  // VTK 5.x: n offsets, size connectivity entries
    in.token("OFFSETS");
    const std::string otype(in.token("the OFFSETS type"));
    std::vector<double> off = in.values(n, otype, binary, "OFFSETS");
    if (in.token("CONNECTIVITY") != "CONNECTIVITY") in.fail("expected CONNECTIVITY after OFFSETS");
    const std::string ctype(in.token("the CONNECTIVITY type"));
    s.cell_conn = in.values(size, ctype, binary, "CONNECTIVITY");
    if (n == 0 || off.front() != 0 || off.back() != double(size))
      in.fail("OFFSETS do not match CONNECTIVITY size");
    s.cell_offsets.assign(off.begin(), off.end());
    for (size_t i = 1; i < s.cell_offsets.size(); ++i)
      if (s.cell_offsets[i] < s.cell_offsets[i - 1])
        in.fail("OFFSETS decrease at cell " + std::to_string(i));
  } else {
    std::vector<double> raw = in.values(size, "int", binary, "CELLS");
    s.cell_offsets.assign(1, 0);
    size_t pos = 0;
    for (int64_t c = 0; c < n; ++c) {
      if (pos >= raw.size())
        in.fail("CELLS declares size " + std::to_string(size) + " but cell " + std::to_string(c) +
                " of " + std::to_string(n) + " starts past its end");
      const int64_t npts = static_cast<int64_t>(raw[pos]);
      if (npts < 0 || pos + 1 + npts > raw.size())
        in.fail("CELLS declares size " + std::to_string(size) + " but cell " + std::to_string(c) +
                " with " + std::to_string(npts) + " nodes runs past its end");
      s.cell_conn.insert(s.cell_conn.end(), raw.begin() + pos + 1, raw.begin() + pos + 1 + npts);
      pos += 1 + npts;
      s.cell_offsets.push_back(static_cast<int64_t>(s.cell_conn.size()));
    }
    if (pos != raw.size())
      in.fail("CELLS declares size " + std::to_string(size) + " but its " + std::to_string(n) +
              " cells use " + std::to_string(pos));
  }
  s.has_cells = true;
}

// One attribute array (SCALARS, FIELD member, VECTORS...) of `tuples` tuples.
void keep_array(Sections& s, bool point_data, std::string_view name, std::vector<double>&& v) {
  if (point_data && name == "fixed")
    s.fixed = std::move(v);
  else if (point_data && name == "GLOBAL_ID")
    s.point_gid = std::move(v);
  else if (!point_data && name == "GLOBAL_ID")
    s.cell_gid = std::move(v);
}

void read_attributes(Cursor& in, Sections& s, bool binary, bool point_data, int64_t tuples,
                     std::string_view keyword) {
  if (keyword == "SCALARS") {
    const std::string name(in.token("the SCALARS name"));
    const std::string type(in.token("the SCALARS type"));
    int64_t ncomp = 1;
    const std::string_view next = in.peek_token();
    if (!next.empty() && next.find_first_not_of("0123456789") == std::string_view::npos)
      ncomp = in.integer("the SCALARS component count");
    if (in.peek_token() == "LOOKUP_TABLE") {
      in.token("LOOKUP_TABLE");
      in.token("the lookup table name");
    }
    std::vector<double> v = in.values(tuples * ncomp, type, binary, ("SCALARS " + name).c_str());
    if (ncomp == 1) keep_array(s, point_data, name, std::move(v));
  } else if (keyword == "VECTORS" || keyword == "NORMALS" || keyword == "TENSORS") {
    const std::string name(in.token("the array name"));
    const std::string type(in.token("the array type"));
    in.values(tuples * (keyword == "TENSORS" ? 9 : 3), type, binary, std::string(keyword).c_str());
  } else if (keyword == "FIELD") {
    in.token("the FIELD name");
    const int64_t arrays = in.integer("the FIELD array count");
    for (int64_t a = 0; a < arrays; ++a) {
      const std::string name(in.token("the field array name"));
      const int64_t ncomp = in.integer("the field component count");
      const int64_t ntuples = in.integer("the field tuple count");
      const std::string type(in.token("the field array type"));
      std::vector<double> v =
          in.values(ncomp * ntuples, type, binary, ("FIELD array " + name).c_str());
      if (ncomp == 1 && ntuples == tuples) keep_array(s, point_data, name, std::move(v));
    }
  } else if (keyword == "LOOKUP_TABLE") {
    in.token("the lookup table name");
    const int64_t size = in.integer("the lookup table size");
    in.values(4 * size, binary ? "unsigned_char" : "float", binary, "LOOKUP_TABLE");
  } else {
    in.fail("unknown keyword '" + std::string(keyword) + "' in " +
            (point_data ? "POINT_DATA" : "CELL_DATA"));
  }
}

HexMesh assemble(Cursor& in, Sections& s, const std::string& path) {
  if (!s.has_points) in.fail("no POINTS section");
  if (!s.has_cells) in.fail("no CELLS section");
  if (!s.has_types) in.fail("no CELL_TYPES section");
  const size_t ncells = s.cell_offsets.size() - 1;
  if (s.cell_types.size() != ncells)
    in.fail("CELL_TYPES has " + std::to_string(s.cell_types.size()) + " entries for " +
            std::to_string(ncells) + " cells");
  if (ncells == 0) in.fail("the file has no cells");
  HexMesh mesh;
  const size_t nn = s.points.size() / 3;
  mesh.x.resize(nn), mesh.y.resize(nn), mesh.z.resize(nn);
  for (size_t i = 0; i < nn; ++i) {
    mesh.x[i] = s.points[3 * i], mesh.y[i] = s.points[3 * i + 1], mesh.z[i] = s.points[3 * i + 2];
    if (!std::isfinite(mesh.x[i]) || !std::isfinite(mesh.y[i]) || !std::isfinite(mesh.z[i]))
      throw InputError(path + ": point " + std::to_string(i) + " has a non-finite coordinate");
  }
  mesh.hex_nodes.reserve(8 * ncells);
  for (size_t c = 0; c < ncells; ++c) {
    const int type = static_cast<int>(s.cell_types[c]);
    const int64_t npts = s.cell_offsets[c + 1] - s.cell_offsets[c];
    if (type != kVtkHexahedron || npts != 8)
      throw InputError(path + ": cell " + std::to_string(c) + " is VTK type " +
                       std::to_string(type) + " (" + vtk_cell_name(type) + ", " +
                       std::to_string(npts) + " nodes); only hexahedra (type 12) are supported");
    for (int64_t j = s.cell_offsets[c]; j < s.cell_offsets[c + 1]; ++j) {
      const double v = s.cell_conn[j];
      if (!(v >= 0 && v < double(nn)) || v != std::floor(v))
        throw InputError(path + ": cell " + std::to_string(c) + " refers to node " +
                         std::to_string(v) + ", but there are " + std::to_string(nn) + " points");
      mesh.hex_nodes.push_back(static_cast<int32_t>(v));
    }
  }
  mesh.fixed.assign(nn, 0);
  if (!s.fixed.empty()) {
    mesh.has_fixed_array = true;
    for (size_t i = 0; i < nn; ++i) mesh.fixed[i] = s.fixed[i] != 0.0;
  }
  mesh.node_gid.assign(s.point_gid.begin(), s.point_gid.end());
  mesh.hex_gid.assign(s.cell_gid.begin(), s.cell_gid.end());
  try {
    ensure_global_ids(mesh);
  } catch (const std::runtime_error& e) {
    throw InputError(path + ": " + e.what());
  }
  return mesh;
}

}  // namespace

HexMesh read_vtk_legacy(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path + ": cannot open file (" + std::strerror(errno) + ")");
  std::ostringstream buf;
  buf << file.rdbuf();
  Cursor in(path, buf.str());
  if (in.line_text().rfind("# vtk DataFile Version", 0) != 0)
    throw InputError(
        path + ":1: not a legacy VTK file (first line must start with '# vtk DataFile Version')");
  in.line_text();  // title
  const std::string mode = in.line_text();
  bool binary = false;
  if (mode.rfind("BINARY", 0) == 0)
    binary = true;
  else if (mode.rfind("ASCII", 0) != 0)
    in.fail("expected ASCII or BINARY, found '" + mode + "'");
  if (in.token("DATASET") != "DATASET") in.fail("expected DATASET");
  const std::string_view dataset = in.token("the dataset type");
  if (dataset != "UNSTRUCTURED_GRID")
    in.fail("dataset is " + std::string(dataset) + "; only UNSTRUCTURED_GRID is supported");

  Sections s;
  int attributes = 0;  // 0 none, 1 point data, 2 cell data
  int64_t tuples = 0;
  while (!in.at_end()) {
    const std::string keyword(in.token("a section keyword"));
    if (keyword == "POINTS") {
      const int64_t n = in.integer("the number of points");
      if (n <= 0) in.fail("POINTS count must be positive, found " + std::to_string(n));
      const std::string type(in.token("the POINTS type"));
      s.points = in.values(3 * n, type, binary, "POINTS");
      s.has_points = true;
    } else if (keyword == "CELLS") {
      read_cells(in, s, binary);
    } else if (keyword == "CELL_TYPES") {
      const int64_t n = in.integer("the number of cell types");
      if (s.has_cells && size_t(n) != s.cell_offsets.size() - 1)
        in.fail("CELL_TYPES " + std::to_string(n) + " does not match the " +
                std::to_string(s.cell_offsets.size() - 1) + " cells");
      s.cell_types = in.values(n, "int", binary, "CELL_TYPES");
      s.has_types = true;
    } else if (keyword == "POINT_DATA" || keyword == "CELL_DATA") {
      attributes = keyword == "POINT_DATA" ? 1 : 2;
      tuples = in.integer("the number of tuples");
      const size_t expected = attributes == 1 ? s.points.size() / 3 : s.cell_types.size();
      if (size_t(tuples) != expected)
        in.fail(keyword + " " + std::to_string(tuples) + " does not match the " +
                std::to_string(expected) + (attributes == 1 ? " points" : " cells"));
    } else if (keyword == "METADATA") {
      in.line_text();  // rest of the METADATA line; the block ends at an empty line
      for (std::string l = in.line_text(); !l.empty(); l = in.line_text()) {
      }
    } else if (attributes != 0) {
      read_attributes(in, s, binary, attributes == 1, tuples, keyword);
    } else {
      in.fail("unknown keyword '" + keyword + "'");
    }
  }
  return assemble(in, s, path);
}

}  // namespace hexsmooth
