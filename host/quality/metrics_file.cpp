#include "quality/metrics_file.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <numeric>

#include "common/hex_metrics.h"
#include "common/hex_quality.h"
#include "io/mesh_io.hpp"
#include "util/errors.hpp"
#include "util/temp_files.hpp"

namespace hexsmooth {
namespace {

struct Row {
  int64_t gid;
  double js, edge_ratio, skew, volume;
};
static_assert(sizeof(Row) == 40, "the NPY record layout is five 8-byte fields");

std::vector<Row> metric_rows(const HexMesh& mesh) {
  std::vector<int32_t> order(mesh.num_hexes());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int32_t a, int32_t b) { return mesh.hex_gid[a] < mesh.hex_gid[b]; });
  std::vector<Row> rows;
  rows.reserve(order.size());
  double c[24];
  for (int32_t h : order) {
    mesh.hex_coords(h, c);
    rows.push_back({mesh.hex_gid[h], hs_hex_scaled_jacobian(c), hs_hex_edge_ratio(c),
                    hs_hex_skew(c), hs_hex_volume(c)});
  }
  return rows;
}

void append_number(std::string& out, double v) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  out.append(buf, end);
}

std::string csv(const std::vector<Row>& rows) {
  std::string out = "hex_id,scaled_jacobian,edge_ratio,skew,volume\n";
  for (const Row& r : rows) {
    out += std::to_string(r.gid);
    for (double v : {r.js, r.edge_ratio, r.skew, r.volume}) {
      out += ',';
      append_number(out, v);
    }
    out += '\n';
  }
  return out;
}

// NPY format 1.0: magic, version, header length, a Python dict literal padded to 64 bytes.
std::string npy(const std::vector<Row>& rows) {
  const std::string e = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ ? "<" : ">";  // as in memory
  std::string dict = "{'descr': [('hex_id', '" + e + "i8'), ('scaled_jacobian', '" + e +
                     "f8'), ('edge_ratio', '" + e + "f8'), ('skew', '" + e + "f8'), ('volume', '" +
                     e + "f8')], 'fortran_order': False, 'shape': (" + std::to_string(rows.size()) +
                     ",), }";
  const size_t unpadded = 10 + dict.size() + 1;
  dict.append((64 - unpadded % 64) % 64, ' ');
  dict += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  out += char(dict.size() & 0xFF);
  out += char(dict.size() >> 8);
  out += dict;
  const size_t at = out.size();
  out.resize(at + rows.size() * sizeof(Row));
  if (!rows.empty()) std::memcpy(&out[at], rows.data(), rows.size() * sizeof(Row));
  return out;
}

}  // namespace

void check_metrics_path(const std::string& path) {
  const std::string ext = extension(path);
  if (ext != ".csv" && ext != ".npy")
    throw InputError("--metrics " + path + ": unknown format '" + ext + "' (use .csv or .npy)");
  TempOutput(path).discard();
}

void write_metrics(const std::string& path, const HexMesh& mesh) {
  const std::vector<Row> rows = metric_rows(mesh);
  const std::string bytes = extension(path) == ".npy" ? npy(rows) : csv(rows);
  TempOutput temp(path);
  if (std::fwrite(bytes.data(), 1, bytes.size(), temp.file()) != bytes.size())
    throw InputError(path + ": write failed");
  temp.commit();
}

}  // namespace hexsmooth
