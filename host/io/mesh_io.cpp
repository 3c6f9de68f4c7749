// Legacy VTK (ASCII) and VTK XML (.vtu, ASCII) writers. Coordinates are written with the shortest
// decimal form that reads back to the same double, so a written mesh round-trips bit for bit. A
// mesh of several element blocks gets a cell array `block_id` (each hex's Exodus block id); a mesh
// of one block is written without it.
#include "io/mesh_io.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <string>

#include "io/isolated_read.hpp"
#include "util/errors.hpp"
#include "util/temp_files.hpp"

namespace hexsmooth {
namespace {

// Each hex's Exodus block id, or nothing for a mesh of one block.
std::vector<int64_t> hex_block_ids(const HexMesh& m) {
  if (m.sets.blocks.size() < 2) return {};
  check_blocks(m);
  std::vector<int64_t> ids(size_t(m.num_hexes()));
  for (int32_t h = 0; h < m.num_hexes(); ++h) ids[h] = m.sets.blocks[block_of(m, h)].id;
  return ids;
}

// Buffered writer to a FILE*, with shortest round-trip number formatting.
class Out {
 public:
  explicit Out(FILE* f) : f_(f) { buf_.reserve(1 << 16); }
  ~Out() { flush(); }
  Out& operator<<(const char* s) {
    buf_ += s;
    return spill();
  }
  Out& operator<<(const std::string& s) {
    buf_ += s;
    return spill();
  }
  Out& operator<<(char c) {
    buf_ += c;
    return spill();
  }
  template <typename T>
  Out& num(T v) {
    char tmp[32];
    auto [end, ec] = std::to_chars(tmp, tmp + sizeof tmp, v);
    buf_.append(tmp, end);
    return spill();
  }
  void flush() {
    if (!buf_.empty() && std::fwrite(buf_.data(), 1, buf_.size(), f_) != buf_.size()) ok_ = false;
    buf_.clear();
  }
  bool ok() const { return ok_; }

 private:
  Out& spill() {
    if (buf_.size() > (1 << 16)) flush();
    return *this;
  }
  FILE* f_;
  std::string buf_;
  bool ok_ = true;
};

void write_legacy(Out& o, const HexMesh& m, const std::vector<double>& js) {
  o << "# vtk DataFile Version 3.0\nhexsmooth\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  o << "POINTS " << std::to_string(m.num_nodes()) << " double\n";
  for (int32_t i = 0; i < m.num_nodes(); ++i)
    o.num(m.x[i]) << ' ', o.num(m.y[i]) << ' ', o.num(m.z[i]) << '\n';
  o << "CELLS " << std::to_string(m.num_hexes()) << ' ' << std::to_string(9 * size_t(m.num_hexes()))
    << '\n';
  for (int32_t h = 0; h < m.num_hexes(); ++h) {
    o << '8';
    for (int a = 0; a < 8; ++a) o << ' ', o.num(m.hex_nodes[8 * size_t(h) + a]);
    o << '\n';
  }
  o << "CELL_TYPES " << std::to_string(m.num_hexes()) << '\n';
  for (int32_t h = 0; h < m.num_hexes(); ++h) o << "12\n";
  o << "POINT_DATA " << std::to_string(m.num_nodes())
    << "\nSCALARS fixed int 1\nLOOKUP_TABLE default\n";
  for (uint8_t f : m.fixed) o << (f ? "1\n" : "0\n");
  o << "SCALARS GLOBAL_ID long 1\nLOOKUP_TABLE default\n";
  for (int64_t g : m.node_gid) o.num(g) << '\n';
  for (const NodeField& f : m.node_fields) {
    o << "SCALARS " << f.name << " int 1\nLOOKUP_TABLE default\n";
    for (int32_t v : f.values) o.num(v) << '\n';
  }
  o << "CELL_DATA " << std::to_string(m.num_hexes()) << '\n';
  if (!js.empty()) {
    o << "SCALARS scaled_jacobian double 1\nLOOKUP_TABLE default\n";
    for (double q : js) o.num(q) << '\n';
  }
  o << "SCALARS GLOBAL_ID long 1\nLOOKUP_TABLE default\n";
  for (int64_t g : m.hex_gid) o.num(g) << '\n';
  const std::vector<int64_t> blocks = hex_block_ids(m);
  if (!blocks.empty()) {
    o << "SCALARS block_id long 1\nLOOKUP_TABLE default\n";
    for (int64_t b : blocks) o.num(b) << '\n';
  }
}

template <typename T, typename F>
void xml_array(Out& o, const char* type, const char* name, int comps, size_t n, F value) {
  o << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\""
    << std::to_string(comps) << "\" format=\"ascii\">\n";
  for (size_t i = 0; i < n; ++i) o.num(static_cast<T>(value(i))) << ((i + 1) % 12 ? ' ' : '\n');
  o << "\n        </DataArray>\n";
}

void write_vtu(Out& o, const HexMesh& m, const std::vector<double>& js) {
  const size_t nn = m.num_nodes(), nh = m.num_hexes();
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
       "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n"
    << "    <Piece NumberOfPoints=\"" << std::to_string(nn) << "\" NumberOfCells=\""
    << std::to_string(nh) << "\">\n      <Points>\n";
  xml_array<double>(o, "Float64", "Points", 3, 3 * nn, [&](size_t i) {
    return i % 3 == 0 ? m.x[i / 3] : i % 3 == 1 ? m.y[i / 3] : m.z[i / 3];
  });
  o << "      </Points>\n      <Cells>\n";
  xml_array<int64_t>(o, "Int64", "connectivity", 1, 8 * nh,
                     [&](size_t i) { return m.hex_nodes[i]; });
  xml_array<int64_t>(o, "Int64", "offsets", 1, nh, [&](size_t i) { return 8 * (i + 1); });
  xml_array<int>(o, "UInt8", "types", 1, nh, [&](size_t) { return 12; });
  o << "      </Cells>\n      <PointData>\n";
  xml_array<int>(o, "Int32", "fixed", 1, nn, [&](size_t i) { return m.fixed[i]; });
  xml_array<int64_t>(o, "Int64", "GLOBAL_ID", 1, nn, [&](size_t i) { return m.node_gid[i]; });
  for (const NodeField& f : m.node_fields)
    xml_array<int>(o, "Int32", f.name.c_str(), 1, nn, [&](size_t i) { return f.values[i]; });
  o << "      </PointData>\n      <CellData Scalars=\"scaled_jacobian\">\n";
  if (!js.empty())
    xml_array<double>(o, "Float64", "scaled_jacobian", 1, nh, [&](size_t i) { return js[i]; });
  xml_array<int64_t>(o, "Int64", "GLOBAL_ID", 1, nh, [&](size_t i) { return m.hex_gid[i]; });
  const std::vector<int64_t> blocks = hex_block_ids(m);
  if (!blocks.empty())
    xml_array<int64_t>(o, "Int64", "block_id", 1, nh, [&](size_t i) { return blocks[i]; });
  o << "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
}

// A message about the temporary file, naming the file the user asked for instead.
std::string naming(std::string why, const std::string& temp, const std::string& path) {
  for (size_t at; !temp.empty() && (at = why.find(temp)) != std::string::npos;)
    why.replace(at, temp.size(), path);
  return why;
}

}  // namespace

std::string extension(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return path.substr(dot);
}

std::string piece_path(const std::string& base, int ranks, int rank) {
  std::string r = std::to_string(rank);
  const size_t width = std::to_string(ranks).size();
  if (r.size() < width) r.insert(0, width - r.size(), '0');
  return base + "." + std::to_string(ranks) + "." + r;
}

namespace {

// The Exodus library writes the file itself: into a temporary file beside path, renamed into
// place only when it was written (and, with all_written, when every rank's was); otherwise
// removed. Returns whether it renamed.
bool exodus_into_place(const std::string& path, const HexMesh& mesh, const NemesisMaps* maps,
                       const std::function<bool(bool)>& all_written) {
  TempOutput temp(path);
  std::exception_ptr failure;
  try {
    temp.close();
    write_exodus(temp.path(), mesh, maps);
  } catch (const InputError& e) {
    failure = std::make_exception_ptr(InputError(naming(e.what(), temp.path(), path)));
  } catch (...) {
    failure = std::current_exception();
  }
  const bool everyone = all_written ? all_written(!failure) : !failure;
  if (failure) std::rethrow_exception(failure);  // temp's destructor removes the file
  if (!everyone) return false;
  temp.commit();
  return true;
}

}  // namespace

bool write_exodus_piece(const std::string& path, const HexMesh& piece, const NemesisMaps& maps,
                        const std::function<bool(bool)>& all_written) {
  return exodus_into_place(path, piece, &maps, all_written);
}

void check_output_path(const std::string& path) {
  const std::string ext = extension(path);
  if (ext != ".vtk" && ext != ".vtu" && ext != ".exo" && ext != ".e")
    throw InputError(path + ": unknown output format '" + ext + "' (use .vtk, .vtu, .exo or .e)");
  TempOutput(path).discard();  // the folder is writable
}

void write_mesh(const std::string& path, const HexMesh& mesh, const std::vector<double>& hex_js) {
  check_output_path(path);
  if (extension(path) == ".exo" || extension(path) == ".e") {
    exodus_into_place(path, mesh, nullptr, {});
    return;
  }
  TempOutput temp(path);
  {
    Out o(temp.file());
    if (extension(path) == ".vtu")
      write_vtu(o, mesh, hex_js);
    else
      write_legacy(o, mesh, hex_js);
    o.flush();
    if (!o.ok()) throw InputError(path + ": write failed (" + std::strerror(errno) + ")");
  }
  temp.commit();
}

HexMesh read_mesh(const std::string& path) {
  const std::string ext = extension(path);
  HexMesh mesh;
  if (ext == ".vtk")
    mesh = read_vtk_legacy(path);
  else if (ext == ".vtu")
    mesh = read_vtu(path);
  else if (ext == ".exo" || ext == ".e")
    mesh = is_hdf5_file(path) ? read_exodus_isolated(path)  // libhdf5 may crash: a child reads
                              : read_exodus(path);          // checks the file and its netCDF header
  else
    throw InputError(path + ": unknown input format '" + ext +
                     "' (hexsmooth reads .vtk, .vtu, .exo and .e)");
  if (!mesh.has_fixed_array) mesh.fixed = boundary_nodes(mesh);  // no fixed array: boundary fixed
  return mesh;
}

}  // namespace hexsmooth
