// VTK XML unstructured grid (.vtu) reader: what hexsmooth writes (ascii), and what ParaView, VTK
// and meshio write: inline base64 ("binary") or appended data (raw or base64), UInt32 or UInt64
// headers, little- or big-endian, uncompressed or zlib-compressed. XML through pugixml; every
// declared size is checked against the bytes that hold it before anything is allocated.
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <pugixml.hpp>
#include <string_view>

#include "io/mesh_io.hpp"
#include "io/vtk_arrays.hpp"
#include "util/errors.hpp"
#include "util/input_file.hpp"

namespace hexsmooth {
namespace {

// zlib cannot expand data by more than about 1032:1; a block claiming more is a lie.
constexpr uint64_t kMaxZlibRatio = 1032;

struct Format {
  bool big_endian = false;
  int header_bytes = 4;  // UInt32 or UInt64 block headers
  bool zlib = false;
};

class VtuReader {
 public:
  VtuReader(std::string path, std::string text) : path_(std::move(path)), text_(std::move(text)) {}

  HexMesh read() {
    parse_xml();
    const pugi::xml_node file = doc_.child("VTKFile");
    if (!file) fail(0, "not a VTK XML file (no VTKFile element)");
    if (std::string_view(file.attribute("type").value()) != "UnstructuredGrid")
      fail(file, std::string("VTKFile type is '") + file.attribute("type").value() +
                     "'; only UnstructuredGrid is supported");
    read_format(file);
    const pugi::xml_node piece = file.child("UnstructuredGrid").child("Piece");
    if (!piece) fail(file, "no UnstructuredGrid/Piece element");
    if (piece.next_sibling("Piece"))
      fail(piece.next_sibling("Piece"), "more than one Piece (merge the pieces first)");
    const uint64_t points = count_attribute(piece, "NumberOfPoints");
    const uint64_t cells = count_attribute(piece, "NumberOfCells");

    VtkArrays a;
    a.points = read_array<double>(array_in(piece.child("Points"), nullptr, piece), 3 * points);
    const pugi::xml_node c = piece.child("Cells");
    if (!c) fail(piece, "no Cells element");
    a.types = read_array<int64_t>(array_in(c, "types", c), cells);
    std::vector<int64_t> ends = read_array<int64_t>(array_in(c, "offsets", c), cells);
    a.offsets.assign(1, 0);
    a.offsets.insert(a.offsets.end(), ends.begin(), ends.end());
    const int64_t conn_size = cells ? ends.back() : 0;
    if (conn_size < 0 || uint64_t(conn_size) > 8 * cells)
      fail(c, "the last cell offset " + std::to_string(conn_size) + " is not 8 per cell");
    a.connectivity = read_array<int64_t>(array_in(c, "connectivity", c), conn_size);
    read_optional(piece.child("PointData"), "fixed", points, a.fixed);
    read_optional(piece.child("PointData"), "GLOBAL_ID", points, a.point_gid);
    read_optional(piece.child("CellData"), "GLOBAL_ID", cells, a.cell_gid);
    read_optional(piece.child("CellData"), "block_id", cells, a.block_id);
    return hex_mesh_from_vtk(a, path_);
  }

 private:
  [[noreturn]] void fail(size_t offset, const std::string& msg) const {
    throw InputError(path_ + ":" + std::to_string(line_at(offset)) + ": " + msg);
  }
  [[noreturn]] void fail(const pugi::xml_node& n, const std::string& msg) const {
    fail(n ? size_t(n.offset_debug()) : 0, msg);
  }
  int line_at(size_t offset) const {
    offset = std::min(offset, xml_size_);
    return 1 + static_cast<int>(std::count(text_.begin(), text_.begin() + offset, '\n'));
  }

  // The XML part ends where raw appended data begins (binary bytes are not XML).
  void parse_xml() {
    xml_size_ = text_.size();
    const size_t appended = text_.find("<AppendedData");
    std::string xml = text_;
    if (appended != std::string::npos) {
      const size_t close = text_.find('>', appended);
      const size_t mark = close == std::string::npos ? close : text_.find('_', close);
      if (mark == std::string::npos) fail(appended, "AppendedData without its '_' marker");
      appended_ = std::string_view(text_).substr(mark + 1);
      const std::string tag = text_.substr(appended, close + 1 - appended);
      xml = text_.substr(0, appended) + tag + "</AppendedData></VTKFile>";
      xml_size_ = appended;
    }
    const pugi::xml_parse_result r = doc_.load_buffer(xml.data(), xml.size());
    if (!r) fail(size_t(r.offset), std::string("malformed XML (") + r.description() + ")");
    const pugi::xml_node ad = doc_.child("VTKFile").child("AppendedData");
    appended_base64_ = ad && std::string_view(ad.attribute("encoding").value()) == "base64";
  }

  void read_format(const pugi::xml_node& file) {
    const std::string_view order = file.attribute("byte_order").value();
    if (order == "BigEndian")
      format_.big_endian = true;
    else if (!order.empty() && order != "LittleEndian")
      fail(file, "byte_order '" + std::string(order) + "' is neither LittleEndian nor BigEndian");
    const std::string_view header = file.attribute("header_type").value();
    if (header == "UInt64")
      format_.header_bytes = 8;
    else if (!header.empty() && header != "UInt32")
      fail(file, "header_type '" + std::string(header) + "' is neither UInt32 nor UInt64");
    const std::string_view comp = file.attribute("compressor").value();
    if (comp == "vtkZLibDataCompressor")
      format_.zlib = true;
    else if (!comp.empty())
      fail(file, "compressor '" + std::string(comp) + "' is not supported (zlib or none)");
  }

  uint64_t count_attribute(const pugi::xml_node& n, const char* name) {
    const std::string_view v = n.attribute(name).value();
    uint64_t out = 0;
    auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
    if (v.empty() || ec != std::errc() || end != v.data() + v.size())
      fail(n, std::string(name) + " '" + std::string(v.substr(0, 40)) + "' is not a count");
    // Each point or cell needs at least a byte in the file (zlib can shrink data 1032 times).
    if (out > text_.size() * kMaxZlibRatio)
      fail(n, std::string(name) + " " + std::to_string(out) + " is more than the file can hold");
    return out;
  }

  // The DataArray of a section: the named one, or (name null) the only one.
  pugi::xml_node array_in(const pugi::xml_node& section, const char* name,
                          const pugi::xml_node& where) {
    if (!section) fail(where, std::string("no ") + (name ? name : "Points") + " section");
    for (pugi::xml_node d : section.children("DataArray"))
      if (!name || std::string_view(d.attribute("Name").value()) == name) return d;
    fail(section, std::string("no DataArray ") + (name ? name : "") + " in " + section.name());
  }

  template <typename T>
  void read_optional(const pugi::xml_node& section, const char* name, uint64_t n,
                     std::vector<T>& out) {
    for (pugi::xml_node d : section.children("DataArray"))
      if (std::string_view(d.attribute("Name").value()) == name &&
          d.attribute("NumberOfComponents").as_int(1) == 1) {
        out = read_array<T>(d, n);
        return;
      }
  }

  static int type_bytes(std::string_view t) {
    if (t == "Float64" || t == "Int64" || t == "UInt64") return 8;
    if (t == "Float32" || t == "Int32" || t == "UInt32") return 4;
    if (t == "Int16" || t == "UInt16") return 2;
    if (t == "Int8" || t == "UInt8") return 1;
    return 0;
  }

  template <typename T>
  std::vector<T> read_array(const pugi::xml_node& d, uint64_t count) {
    const std::string type = d.attribute("type").value();
    const int size = type_bytes(type);
    if (size == 0) fail(d, "DataArray type '" + type.substr(0, 40) + "' is unknown");
    const std::string_view format = d.attribute("format").value();
    if (format == "ascii") return ascii_values<T>(d, type, count);
    std::string bytes;
    if (format == "binary")
      bytes = block_data(d, base64_text(d.child_value()), count * size);
    else if (format == "appended")
      bytes = appended_data(d, count * size);
    else
      fail(d, "DataArray format '" + std::string(format.substr(0, 40)) + "' is unknown");
    // base64 padding inside the data decodes to fewer bytes than its characters promise
    if (bytes.size() < count * size) fail(d, "binary data ends early");
    std::vector<T> out(count);
    for (uint64_t i = 0; i < count; ++i) out[i] = convert<T>(d, type, bytes.data() + i * size, i);
    return out;
  }

  template <typename T>
  std::vector<T> ascii_values(const pugi::xml_node& d, const std::string& type, uint64_t count) {
    const std::string_view s = d.child_value();
    if (count > s.size() / 2 + 1)
      fail(d, std::to_string(count) + " values cannot fit in " + std::to_string(s.size()) +
                  " characters");
    std::vector<T> out(count);
    size_t pos = 0;
    for (uint64_t i = 0; i < count; ++i) {
      while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos]))) ++pos;
      size_t end = pos;
      while (end < s.size() && !std::isspace(static_cast<unsigned char>(s[end]))) ++end;
      double v = 0;
      auto [stop, ec] = std::from_chars(s.data() + pos, s.data() + end, v);
      if (pos == end || ec != std::errc() || stop != s.data() + end)
        fail(d, "value " + std::to_string(i + 1) + " of " + std::to_string(count) + " in " +
                    d.attribute("Name").value() + " is not a number: '" +
                    printable(s.substr(pos, std::min<size_t>(end - pos, 40))) + "'");
      out[i] = checked<T>(d, v, i);
      pos = end;
    }
    while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos]))) ++pos;
    if (pos != s.size())
      fail(d, std::string("more than ") + std::to_string(count) + " values in " +
                  d.attribute("Name").value() + " (" + type + ")");
    return out;
  }

  static std::string printable(std::string_view s) {
    std::string out(s);
    for (char& c : out)
      if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
    return out;
  }

  template <typename T>
  T checked(const pugi::xml_node& d, double v, uint64_t i) {
    if constexpr (std::is_integral_v<T>) {
      if (!(v == std::floor(v) && std::fabs(v) < 9.2e18))
        fail(d, std::string(d.attribute("Name").value()) + " value " + std::to_string(i + 1) +
                    " is not an integer");
      return static_cast<T>(v);
    } else {
      return v;
    }
  }

  uint64_t unsigned_at(const char* p, int bytes) const {
    uint64_t v = 0;
    for (int b = 0; b < bytes; ++b) {
      const unsigned char c = p[format_.big_endian ? b : bytes - 1 - b];
      v = (v << 8) | c;
    }
    return v;
  }

  template <typename T>
  T convert(const pugi::xml_node& d, const std::string& type, const char* p, uint64_t i) {
    const int size = type_bytes(type);
    const uint64_t bits = unsigned_at(p, size);
    if (type == "Float64") {
      double v;
      std::memcpy(&v, &bits, 8);
      if constexpr (std::is_integral_v<T>) return checked<T>(d, v, i);
      return v;
    }
    if (type == "Float32") {
      const uint32_t b = static_cast<uint32_t>(bits);
      float f;
      std::memcpy(&f, &b, 4);
      if constexpr (std::is_integral_v<T>) return checked<T>(d, f, i);
      return f;
    }
    if (type[0] == 'U') {
      if (bits > uint64_t(std::numeric_limits<int64_t>::max()))
        fail(d, std::string(d.attribute("Name").value()) + " value " + std::to_string(i + 1) +
                    " is out of range");
      return static_cast<T>(static_cast<int64_t>(bits));
    }
    const int shift = 64 - 8 * size;  // sign-extend
    return static_cast<T>(static_cast<int64_t>(bits << shift) >> shift);
  }

  static int base64_value(char c) {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  }

  std::string base64_text(std::string_view s) const {
    std::string out;
    out.reserve(s.size());
    for (char c : s)
      if (!std::isspace(static_cast<unsigned char>(c))) out += c;
    return out;
  }

  // Decodes base64 groups of 4 characters; '=' padding ends a group.
  std::string decode_base64(const pugi::xml_node& d, std::string_view s) const {
    if (s.size() % 4 != 0) fail(d, "base64 data length is not a multiple of 4");
    std::string out;
    out.reserve(s.size() / 4 * 3);
    for (size_t g = 0; g < s.size(); g += 4) {
      int v[4], pad = 0;
      for (int k = 0; k < 4; ++k) {
        const char c = s[g + k];
        v[k] = c == '=' ? (++pad, 0) : base64_value(c);
        if (v[k] < 0 || (c != '=' && pad)) fail(d, "invalid base64 data");
      }
      const uint32_t bits = (v[0] << 18) | (v[1] << 12) | (v[2] << 6) | v[3];
      out += char(bits >> 16);
      if (pad < 2) out += char((bits >> 8) & 0xFF);
      if (pad < 1) out += char(bits & 0xFF);
    }
    return out;
  }

  // Characters of base64 that encode n bytes.
  static uint64_t base64_chars(uint64_t n) { return (n + 2) / 3 * 4; }

  std::string decode_prefix(const pugi::xml_node& d, std::string_view s, uint64_t from,
                            uint64_t bytes) const {
    const uint64_t chars = base64_chars(bytes);
    if (from > s.size() || chars > s.size() - from) fail(d, "binary data ends early");
    return decode_base64(d, s.substr(from, chars));
  }

  // Base64 (inline "binary", or appended base64): the header, then the data. VTK and meshio
  // encode the header on its own (so its padding shows); some writers encode both together.
  // Only the characters the declared sizes need are decoded (appended arrays follow each other).
  std::string block_data(const pugi::xml_node& d, const std::string& s, uint64_t expected) {
    const int hb = format_.header_bytes;
    if (!format_.zlib) {
      const bool separate = s.size() >= base64_chars(hb) && s[base64_chars(hb) - 1] == '=';
      check_byte_count(d, unsigned_at(decode_prefix(d, s, 0, hb).data(), hb), expected);
      if (separate) return decode_prefix(d, s, base64_chars(hb), expected).substr(0, expected);
      return decode_prefix(d, s, 0, hb + expected).substr(hb, expected);
    }
    // Compressed: [blocks][block size][last block size][compressed sizes...], then the blocks.
    const std::string lead = decode_prefix(d, s, 0, hb);
    const uint64_t blocks = unsigned_at(lead.data(), hb);
    if (blocks > s.size())
      fail(d, "the compressed header declares " + std::to_string(blocks) + " blocks");
    const uint64_t header_bytes = (3 + blocks) * hb;
    const std::string header = decode_prefix(d, s, 0, header_bytes);
    check_block_sizes(d, header, expected);
    const std::string data =
        decode_prefix(d, s, base64_chars(header_bytes), compressed_bytes(header, blocks));
    return inflate_blocks(d, header, data, expected);
  }

  uint64_t compressed_bytes(const std::string& header, uint64_t blocks) const {
    const int hb = format_.header_bytes;
    uint64_t sum = 0;
    for (uint64_t b = 0; b < blocks; ++b)
      sum += std::min<uint64_t>(unsigned_at(header.data() + (3 + b) * hb, hb), text_.size());
    return std::min<uint64_t>(sum, text_.size());
  }

  // Appended: at the array's offset, the same header and data as inline, raw or base64.
  std::string appended_data(const pugi::xml_node& d, uint64_t expected) {
    if (!doc_.child("VTKFile").child("AppendedData"))
      fail(d, "format appended but no AppendedData");
    const uint64_t offset = d.attribute("offset").as_ullong(~0ull);
    if (offset >= appended_.size()) fail(d, "appended offset lies past the end of the file");
    std::string_view rest = appended_.substr(offset);
    if (appended_base64_) {
      size_t end = rest.find_first_of("_<");
      return block_data(d, base64_text(rest.substr(0, end)), expected);
    }
    const int hb = format_.header_bytes;
    if (!format_.zlib) {  // raw: the byte count, then the bytes
      if (rest.size() < size_t(hb)) fail(d, "appended data shorter than its header");
      check_byte_count(d, unsigned_at(rest.data(), hb), expected);
      if (rest.size() - hb < expected) fail(d, "appended data ends early");
      return std::string(rest.substr(hb, expected));
    }
    if (rest.size() < size_t(3 * hb)) fail(d, "appended data shorter than its header");
    const uint64_t blocks = unsigned_at(rest.data(), hb);
    if (blocks > rest.size() / hb)
      fail(d, "the compressed header declares " + std::to_string(blocks) + " blocks");
    const size_t header_bytes = (3 + blocks) * hb;
    if (header_bytes > rest.size()) fail(d, "appended data shorter than its compressed header");
    return inflate_blocks(d, std::string(rest.substr(0, header_bytes)),
                          std::string(rest.substr(header_bytes)), expected);
  }

  void check_byte_count(const pugi::xml_node& d, uint64_t declared, uint64_t expected) const {
    if (declared != expected)
      fail(d, std::string(d.attribute("Name").value()) + " holds " + std::to_string(declared) +
                  " bytes, expected " + std::to_string(expected));
  }

  // The compressed header's block sizes must add up to what the array needs.
  void check_block_sizes(const pugi::xml_node& d, const std::string& header,
                         uint64_t expected) const {
    const int hb = format_.header_bytes;
    const uint64_t blocks = unsigned_at(header.data(), hb);
    const uint64_t block_size = unsigned_at(header.data() + hb, hb);
    const uint64_t last_size = unsigned_at(header.data() + 2 * hb, hb);
    uint64_t total = 0;
    if (blocks > 0) {
      // block_size is the nominal size (larger than the data when there is one block).
      if ((blocks > 1 && block_size > expected) || last_size > block_size ||
          __builtin_mul_overflow(blocks - 1, block_size, &total))
        fail(d, "compressed block sizes do not add up");
      total += last_size ? last_size : block_size;
    }
    check_byte_count(d, total, expected);
  }

  std::string inflate_blocks(const pugi::xml_node& d, const std::string& header,
                             const std::string& data, uint64_t expected) {
    check_block_sizes(d, header, expected);
    const int hb = format_.header_bytes;
    const uint64_t blocks = unsigned_at(header.data(), hb);
    const uint64_t block_size = unsigned_at(header.data() + hb, hb);
    const uint64_t last_size = unsigned_at(header.data() + 2 * hb, hb);
    std::string out(expected, '\0');
    uint64_t in_pos = 0, out_pos = 0;
    for (uint64_t b = 0; b < blocks; ++b) {
      const uint64_t csize = unsigned_at(header.data() + (3 + b) * hb, hb);
      const uint64_t usize = (b + 1 == blocks && last_size) ? last_size : block_size;
      if (csize > data.size() - in_pos || usize > expected - out_pos ||
          usize > csize * kMaxZlibRatio)
        fail(d, "compressed block " + std::to_string(b) + " runs past the data");
      uLongf got = usize;
      if (uncompress(reinterpret_cast<Bytef*>(&out[out_pos]), &got,
                     reinterpret_cast<const Bytef*>(data.data() + in_pos), csize) != Z_OK ||
          got != usize)
        fail(d, "compressed block " + std::to_string(b) + " does not inflate to " +
                    std::to_string(usize) + " bytes");
      in_pos += csize;
      out_pos += usize;
    }
    return out;
  }

  std::string path_, text_;
  size_t xml_size_ = 0;
  std::string_view appended_;
  bool appended_base64_ = false;
  Format format_;
  pugi::xml_document doc_;
};

}  // namespace

HexMesh read_vtu(const std::string& path) { return VtuReader(path, read_input_file(path)).read(); }

}  // namespace hexsmooth
