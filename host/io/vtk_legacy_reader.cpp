// Legacy VTK unstructured-grid reader, ASCII and BINARY (big-endian), the dialects of the shared
// Mesquite meshes included: SCALARS with or without a component count and LOOKUP_TABLE, FIELD data,
// float or double points, old-style CELLS or the 5.x OFFSETS/CONNECTIVITY form.
//
// The file is trusted for nothing. Anything wrong is one InputError line, "PATH:LINE: what", LINE
// being the line of the offending token (in BINARY files the line as an editor counts it, newline
// bytes inside binary data included), with echoed tokens cut to 40 printable characters. Counts
// are multiplied with overflow checks and allocate no more than the rest of the file can hold;
// every value is checked as it is read (integers where VTK means integers, finite coordinates,
// node indices in range); each section appears once.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string_view>

#include "io/mesh_io.hpp"
#include "io/vtk_arrays.hpp"
#include "io/vtk_legacy_cursor.hpp"
#include "util/checked.hpp"
#include "util/errors.hpp"
#include "util/input_file.hpp"

namespace hexsmooth {
namespace {

using namespace vtk_legacy;

// count_a * count_b values, refused when the product does not fit in 64 bits.
// Both are counts already checked to be non-negative.
uint64_t times(const Cursor& in, int64_t a, int64_t b, const std::string& what) {
  uint64_t n = 0;
  if (!checked_mul<uint64_t>(static_cast<uint64_t>(a), static_cast<uint64_t>(b), &n))
    in.fail(what + ": " + std::to_string(a) + " x " + std::to_string(b) +
            " values overflow 64 bits");
  return n;
}

// A kept array: its values and the line of its header (0: none in the file).
struct Kept {
  std::vector<double> values;
  int64_t line = 0;
};

struct Sections {
  std::vector<double> points;
  std::vector<int64_t> cell_offsets;  // CSR over cell_conn
  std::vector<double> cell_conn;
  std::vector<double> cell_types;
  Kept fixed, point_gid, cell_gid, block_id;
  // The line of each section's keyword, 0 while it has not been seen.
  int64_t points_line = 0, cells_line = 0, types_line = 0, point_data_line = 0, cell_data_line = 0;

  int64_t num_points() const { return static_cast<int64_t>(points.size() / 3); }
  int64_t num_cells() const { return static_cast<int64_t>(cell_offsets.size()) - 1; }
};

// Each section may appear once: a second POINTS would no longer match the POINT_DATA of the first.
void first_time(const Cursor& in, int64_t& seen_line, const std::string& section) {
  if (seen_line != 0)
    in.fail("a second " + section + " section (the first is on line " + std::to_string(seen_line) +
            ")");
  seen_line = in.line();
}

void refuse_beyond_index(const Cursor& in, int64_t n, const char* what) {
  if (n > kMaxCount)
    in.fail(std::to_string(n) + " " + what + " is more than hexsmooth can index (" +
            std::to_string(kMaxCount) + ")");
}

// Why cell c, of VTK type `type` with npts nodes (-1: not known yet), is not a hexahedron; "" if it
// is.
std::string not_a_hex(uint64_t c, double type, int64_t npts) {
  if (type == kVtkHexahedron && (npts == 8 || npts < 0)) return {};
  return "cell " + std::to_string(c) + " is VTK type " + number(type) + " (" +
         vtk_cell_name(static_cast<int64_t>(type)) +
         (npts < 0 ? "" : ", " + std::to_string(npts) + " nodes") +
         "); only hexahedra (type 12) are supported";
}

// Why `v` is not a node index of a mesh with nn points (-1: POINTS not read yet); "" if it is one.
std::string not_a_node(int64_t cell, double v, int64_t nn) {
  if (v >= 0 && (nn < 0 ? v < kMaxCount : v < double(nn))) return {};
  return "cell " + std::to_string(cell) + " refers to node " + number(v) +
         (nn < 0 ? "" : ", but there are " + std::to_string(nn) + " points");
}

void read_points(Cursor& in, Sections& s) {
  const int64_t n = in.integer("the number of points");
  if (n <= 0) in.fail("POINTS count must be positive, found " + std::to_string(n));
  refuse_beyond_index(in, n, "points");
  const DataType& type = in.data_type("POINTS");
  s.points = in.values(times(in, n, 3, "POINTS"), type, "POINTS", [](double v, uint64_t i) {
    if (std::isfinite(v)) return std::string();
    return "point " + std::to_string(i / 3) + " has a non-finite coordinate (" + number(v) + ")";
  });
}

// Old-style CELLS: each cell is its node count followed by that many node indices.
void read_cell_list(Cursor& in, Sections& s, int64_t n, int64_t size) {
  const std::string declared = "CELLS declares size " + std::to_string(size);
  const int64_t nn = s.points_line ? s.num_points() : -1;
  int64_t cell = -1;
  uint64_t next_count = 0;  // where the next cell's node count is
  // Counts are checked as they come, so no cell runs past the list.
  const std::vector<double> raw =
      in.values(size, kInt, "CELLS", [&](double v, uint64_t i) -> std::string {
        if (i != next_count) return not_a_node(cell, v, nn);
        if (++cell == n)
          return declared + " but its " + std::to_string(n) + " cells use " + std::to_string(i);
        if (v < 0 || v > double(size) - double(i) - 1)
          return declared + " but cell " + std::to_string(cell) + " with " + number(v) +
                 " nodes runs past its end";
        next_count = i + 1 + static_cast<uint64_t>(v);
        return {};
      });
  if (cell + 1 < n)
    in.fail(declared + " but cell " + std::to_string(cell + 1) + " of " + std::to_string(n) +
            " starts past its end");
  s.cell_offsets.assign(1, 0);
  s.cell_conn.reserve(raw.size() - static_cast<size_t>(n));
  for (size_t pos = 0; pos < raw.size(); pos += 1 + static_cast<size_t>(raw[pos])) {
    s.cell_conn.insert(s.cell_conn.end(), raw.begin() + pos + 1,
                       raw.begin() + pos + 1 + static_cast<size_t>(raw[pos]));
    s.cell_offsets.push_back(static_cast<int64_t>(s.cell_conn.size()));
  }
}

// VTK 5.x: CELLS n size, then n offsets (one more than the cells) and size connectivity entries.
void read_offsets_connectivity(Cursor& in, Sections& s, int64_t n, int64_t size) {
  in.token("OFFSETS");
  if (n == 0) in.fail("CELLS 0 with OFFSETS: the offsets need at least their leading 0");
  const DataType& otype = in.data_type("OFFSETS");
  double last = 0;
  const std::vector<double> off =
      in.values(n, otype, "OFFSETS", [&](double v, uint64_t i) -> std::string {
        if (!is_integer(v)) return "expected an integer in OFFSETS, found " + number(v);
        if (i == 0 && v != 0) return "OFFSETS must start at 0, found " + number(v);
        if (v < last)
          return "OFFSETS decrease at cell " + std::to_string(i) + " (" + number(v) + " after " +
                 number(last) + ")";
        if (v > double(size))
          return "OFFSETS value " + number(v) + " is past the CONNECTIVITY size " +
                 std::to_string(size);
        last = v;
        return {};
      });
  if (last != double(size))
    in.fail("OFFSETS end at " + number(last) + ", not at the CONNECTIVITY size " +
            std::to_string(size));
  const std::string_view keyword = in.token("CONNECTIVITY");
  if (keyword != "CONNECTIVITY")
    in.fail("expected CONNECTIVITY after OFFSETS, found " + quoted(keyword));
  const DataType& ctype = in.data_type("CONNECTIVITY");
  const int64_t nn = s.points_line ? s.num_points() : -1;
  s.cell_conn = in.values(size, ctype, "CONNECTIVITY", [&](double v, uint64_t i) -> std::string {
    if (!is_integer(v)) return "expected an integer in CONNECTIVITY, found " + number(v);
    const int64_t cell = std::upper_bound(off.begin(), off.end(), double(i)) - off.begin() - 1;
    return not_a_node(cell, v, nn);
  });
  s.cell_offsets.assign(off.begin(), off.end());  // integers in [0, size]
}

void read_cells(Cursor& in, Sections& s) {
  const int64_t n = in.count("the number of cells");
  const int64_t size = in.count("the CELLS list size");
  const bool vtk5 = in.peek_token() == "OFFSETS";
  refuse_beyond_index(in, vtk5 ? n - 1 : n, "cells");
  if (vtk5)
    read_offsets_connectivity(in, s, n, size);
  else
    read_cell_list(in, s, n, size);
}

void read_cell_types(Cursor& in, Sections& s) {
  const int64_t n = in.count("the number of cell types");
  if (s.cells_line && n != s.num_cells())
    in.fail("CELL_TYPES " + std::to_string(n) + " does not match the " +
            std::to_string(s.num_cells()) + " cells");
  refuse_beyond_index(in, n, "cell types");
  s.cell_types = in.values(n, kInt, "CELL_TYPES", [&](double v, uint64_t c) {
    return not_a_hex(c, v, s.cells_line ? s.cell_offsets[c + 1] - s.cell_offsets[c] : -1);
  });
}

// POINT_DATA n or CELL_DATA n: n must be the number of points or cells, read before.
int64_t start_attributes(Cursor& in, Sections& s, bool point_data) {
  const char* keyword = point_data ? "POINT_DATA" : "CELL_DATA";
  first_time(in, point_data ? s.point_data_line : s.cell_data_line, keyword);
  if (point_data ? !s.points_line : !s.cells_line)
    in.fail(std::string(keyword) + (point_data ? " before POINTS" : " before CELLS"));
  const int64_t tuples = in.integer("the number of tuples");
  const int64_t expected = point_data ? s.num_points() : s.num_cells();
  if (tuples != expected)
    in.fail(std::string(keyword) + " " + std::to_string(tuples) + " does not match the " +
            std::to_string(expected) + (point_data ? " points" : " cells"));
  return tuples;
}

// Where a named attribute array goes, if we keep it: point `fixed`, point or cell GLOBAL_ID,
// cell block_id.
Kept* kept_array(Sections& s, bool point_data, std::string_view name) {
  if (point_data && name == "fixed") return &s.fixed;
  if (name == "GLOBAL_ID") return point_data ? &s.point_gid : &s.cell_gid;
  if (!point_data && name == "block_id") return &s.block_id;
  return nullptr;
}

// Reads one attribute array of `count` values; a kept one (single component, one tuple per point
// or cell) must hold flags or ids, and appear once.
void read_array(Cursor& in, Sections& s, bool point_data, const std::string& name, int64_t line,
                uint64_t count, const DataType& type, const std::string& what, bool keepable) {
  Kept* kept = keepable ? kept_array(s, point_data, name) : nullptr;
  if (kept && kept->line != 0)
    in.fail_at(line, "a second " + std::string(point_data ? "point" : "cell") + " array " +
                         quoted(name) + " (the first is on line " + std::to_string(kept->line) +
                         ")");
  const bool ids = kept && (name == "GLOBAL_ID" || name == "block_id");
  std::vector<double> v = in.values(count, type, what, [&](double x, uint64_t i) -> std::string {
    if (!kept) return {};
    const std::string place = what + " value " + std::to_string(i + 1);
    if (ids && !(is_integer(x) && x >= 0 && x < kExactIntegers))
      return place + " is not a global id (an integer from 0 to 2^53), found " + number(x);
    if (!std::isfinite(x)) return place + " is not a finite number, found " + number(x);
    return {};
  });
  if (kept) *kept = {std::move(v), line};
}

// Skips a METADATA block: the rest of its line, then lines up to an empty one.
void skip_metadata(Cursor& in) {
  in.line_text();
  while (!in.at_end_of_text() && !in.line_text().empty()) {
  }
}

// FIELD name count, then per array: name components tuples type, values. Under POINT_DATA or
// CELL_DATA (tuples >= 0) every array has one tuple per point or cell; dataset-level field data
// (TIME, CYCLE, ...) is read and dropped.
void read_field(Cursor& in, Sections& s, bool point_data, int64_t tuples) {
  in.token("the FIELD name");
  const int64_t arrays = in.count("the FIELD array count");
  for (int64_t a = 0; a < arrays; ++a) {
    if (in.peek_token() == "METADATA") {  // VTK 5.1 writes it after an array
      in.token("METADATA");
      skip_metadata(in);
    }
    const std::string name(in.token("the field array name"));
    if (name == "NULL_ARRAY") continue;  // VTK's placeholder for an array it could not write
    const int64_t line = in.line();
    const std::string what = "FIELD array " + quoted(name);
    const int64_t ncomp = in.integer("the field component count");
    if (ncomp < 1)
      in.fail(what + " component count must be positive, found " + std::to_string(ncomp));
    const int64_t ntuples = in.count("the field tuple count");
    if (tuples >= 0 && ntuples != tuples)
      in.fail(what + " has " + std::to_string(ntuples) + " tuples, but " +
              (point_data ? "POINT_DATA" : "CELL_DATA") + " has " + std::to_string(tuples));
    const DataType& type = in.data_type(what);
    read_array(in, s, point_data, name, line, times(in, ncomp, ntuples, what), type, what,
               tuples >= 0 && ncomp == 1);
  }
}

void read_attributes(Cursor& in, Sections& s, bool point_data, int64_t tuples,
                     const std::string& keyword) {
  const int64_t line = in.line();
  if (keyword == "SCALARS") {
    const std::string name(in.token("the SCALARS name"));
    const std::string what = "SCALARS " + quoted(name);
    const DataType& type = in.data_type(what);
    int64_t ncomp = 1;  // optional, on the SCALARS line
    const std::string_view next = in.peek_on_this_line();
    if (!next.empty() && next != "LOOKUP_TABLE") {
      ncomp = in.integer("the SCALARS component count");
      if (ncomp < 1 || ncomp > 4)
        in.fail("SCALARS component count must be 1 to 4, found " + std::to_string(ncomp));
    }
    if (in.peek_token() == "LOOKUP_TABLE") {
      in.token("LOOKUP_TABLE");
      in.token("the lookup table name");
    }
    read_array(in, s, point_data, name, line, times(in, tuples, ncomp, what), type, what,
               ncomp == 1);
  } else if (keyword == "VECTORS" || keyword == "NORMALS" || keyword == "TENSORS" ||
             keyword == "TENSORS6") {
    const std::string name(in.token("the array name"));
    const std::string what = keyword + " " + quoted(name);
    const DataType& type = in.data_type(what);
    const int ncomp = keyword == "TENSORS" ? 9 : keyword == "TENSORS6" ? 6 : 3;
    in.values(times(in, tuples, ncomp, what), type, what);
  } else if (keyword == "FIELD") {
    read_field(in, s, point_data, tuples);
  } else if (keyword == "LOOKUP_TABLE") {  // a colour table: size RGBA entries
    in.token("the lookup table name");
    const int64_t size = in.count("the lookup table size");
    in.values(times(in, size, 4, "LOOKUP_TABLE"), in.binary() ? kUnsignedChar : kFloat,
              "LOOKUP_TABLE");
  } else {
    in.fail("unknown keyword " + quoted(keyword) + " in " +
            (point_data ? "POINT_DATA" : "CELL_DATA"));
  }
}

// The first duplicate among ids, or -1.
int64_t first_duplicate(std::vector<int64_t> ids) {
  std::sort(ids.begin(), ids.end());
  const auto dup = std::adjacent_find(ids.begin(), ids.end());
  return dup == ids.end() ? -1 : *dup;
}

std::vector<int64_t> global_ids(const Cursor& in, const Kept& gid, const char* what) {
  std::vector<int64_t> ids(gid.values.begin(), gid.values.end());  // integers below 2^53
  const int64_t dup = first_duplicate(ids);
  if (dup >= 0)
    in.fail_at(gid.line,
               std::string(what) + " global id " + std::to_string(dup) + " appears more than once");
  return ids;
}

HexMesh assemble(Cursor& in, Sections& s) {
  if (!s.points_line) in.fail_at_end("no POINTS section before the end of the file");
  if (!s.cells_line) in.fail_at_end("no CELLS section before the end of the file");
  if (!s.types_line) in.fail_at_end("no CELL_TYPES section before the end of the file");
  const int64_t ncells = s.num_cells();
  if (static_cast<int64_t>(s.cell_types.size()) != ncells)
    in.fail_at(s.types_line, "CELL_TYPES has " + std::to_string(s.cell_types.size()) +
                                 " entries for " + std::to_string(ncells) + " cells");
  if (ncells == 0) in.fail_at(s.cells_line, "the file has no cells");
  HexMesh mesh;
  const int64_t nn = s.num_points();
  mesh.x.resize(nn), mesh.y.resize(nn), mesh.z.resize(nn);
  for (int64_t i = 0; i < nn; ++i)
    mesh.x[i] = s.points[3 * i], mesh.y[i] = s.points[3 * i + 1], mesh.z[i] = s.points[3 * i + 2];
  // Checked again here for files whose CELL_TYPES or CELLS came before CELLS or POINTS.
  mesh.hex_nodes.reserve(8 * ncells);
  for (int64_t c = 0; c < ncells; ++c) {
    const std::string problem =
        not_a_hex(c, s.cell_types[c], s.cell_offsets[c + 1] - s.cell_offsets[c]);
    if (!problem.empty()) in.fail_at(s.types_line, problem);
    for (int64_t j = s.cell_offsets[c]; j < s.cell_offsets[c + 1]; ++j) {
      const std::string bad_node = not_a_node(c, s.cell_conn[j], nn);
      if (!bad_node.empty()) in.fail_at(s.cells_line, bad_node);
      mesh.hex_nodes.push_back(static_cast<int32_t>(s.cell_conn[j]));
    }
  }
  mesh.fixed.assign(nn, 0);
  if (s.fixed.line != 0) {
    mesh.has_fixed_array = true;
    for (int64_t i = 0; i < nn; ++i) mesh.fixed[i] = s.fixed.values[i] != 0.0;  // one per point
  }
  mesh.node_gid = global_ids(in, s.point_gid, "node");
  mesh.hex_gid = global_ids(in, s.cell_gid, "hex");
  try {
    ensure_global_ids(mesh);
  } catch (const std::runtime_error& e) {
    in.fail_at_end(e.what());
  }
  if (s.block_id.line != 0) {
    const std::string problem = assign_blocks(
        mesh, std::vector<int64_t>(s.block_id.values.begin(), s.block_id.values.end()));
    if (!problem.empty()) in.fail_at(s.block_id.line, problem);
  }
  return mesh;
}

// The four header lines: version, title, ASCII or BINARY, DATASET UNSTRUCTURED_GRID. Returns
// whether the file is BINARY.
bool read_header(Cursor& in) {
  if (in.at_end_of_text()) in.fail("empty file, not a legacy VTK file");
  if (in.line_text().rfind("# vtk DataFile Version", 0) != 0)
    in.fail_at(1, "not a legacy VTK file (first line must start with '# vtk DataFile Version')");
  if (in.at_end_of_text()) in.fail_at_end("unexpected end of file, expected the title line");
  in.line_text();
  if (in.at_end_of_text()) in.fail_at_end("unexpected end of file, expected ASCII or BINARY");
  const int64_t mode_line = in.line();
  const std::string mode = in.line_text();
  const bool binary = mode.rfind("BINARY", 0) == 0;
  if (!binary && mode.rfind("ASCII", 0) != 0)
    in.fail_at(mode_line, "expected ASCII or BINARY, found " + quoted(mode));
  const std::string_view dataset = in.token("DATASET");
  if (dataset != "DATASET") in.fail("expected DATASET, found " + quoted(dataset));
  const std::string_view kind = in.token("the dataset type");
  if (kind != "UNSTRUCTURED_GRID")
    in.fail("dataset is " + quoted(kind) + "; only UNSTRUCTURED_GRID is supported");
  return binary;
}

}  // namespace

HexMesh read_vtk_legacy(const std::string& path) {
  Cursor in(path, read_input_file(path));
  in.set_binary(read_header(in));
  Sections s;
  int attributes = 0;  // 0 none, 1 point data, 2 cell data
  int64_t tuples = 0;
  while (!in.at_end()) {
    const std::string keyword(in.token("a section keyword"));
    if (keyword == "POINTS") {
      first_time(in, s.points_line, keyword);
      read_points(in, s);
    } else if (keyword == "CELLS") {
      first_time(in, s.cells_line, keyword);
      read_cells(in, s);
    } else if (keyword == "CELL_TYPES") {
      first_time(in, s.types_line, keyword);
      read_cell_types(in, s);
    } else if (keyword == "POINT_DATA" || keyword == "CELL_DATA") {
      attributes = keyword == "POINT_DATA" ? 1 : 2;
      tuples = start_attributes(in, s, attributes == 1);
    } else if (keyword == "METADATA") {
      skip_metadata(in);
    } else if (attributes != 0) {
      read_attributes(in, s, attributes == 1, tuples, keyword);
    } else if (keyword == "FIELD") {  // dataset field data, before any POINT_DATA or CELL_DATA
      read_field(in, s, false, -1);
    } else {
      in.fail("unknown keyword " + quoted(keyword));
    }
  }
  return assemble(in, s);
}

}  // namespace hexsmooth
