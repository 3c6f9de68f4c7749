#include "io/vtk_arrays.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "util/errors.hpp"

namespace hexsmooth {

const char* vtk_cell_name(int64_t type) {
  static const char* const kNames[] = {"empty",      "vertex",   "poly vertex",    "line",
                                       "poly line",  "triangle", "triangle strip", "polygon",
                                       "pixel",      "quad",     "tetra",          "voxel",
                                       "hexahedron", "wedge",    "pyramid"};
  if (type >= 0 && type < 15) return kNames[type];
  return type == 25 ? "quadratic hexahedron" : "unknown";
}

namespace {

constexpr int64_t kVtkHexahedron = 12;

void check_sizes(const VtkArrays& a, const std::string& path) {
  const size_t cells = a.types.size();
  if (a.points.empty() || a.points.size() % 3 != 0)
    throw InputError(path + ": the points array is empty or not 3 components");
  if (cells == 0) throw InputError(path + ": the file has no cells");
  if (a.offsets.size() != cells + 1)
    throw InputError(path + ": " + std::to_string(a.offsets.size() - 1) + " cell offsets for " +
                     std::to_string(cells) + " cell types");
  const size_t points = a.points.size() / 3;
  if (!a.fixed.empty() && a.fixed.size() != points)
    throw InputError(path + ": the fixed array has " + std::to_string(a.fixed.size()) +
                     " values for " + std::to_string(points) + " points");
  if (!a.point_gid.empty() && a.point_gid.size() != points)
    throw InputError(path + ": the point GLOBAL_ID array has " +
                     std::to_string(a.point_gid.size()) + " values for " + std::to_string(points) +
                     " points");
  if (!a.block_id.empty() && a.block_id.size() != cells)
    throw InputError(path + ": the block_id array has " + std::to_string(a.block_id.size()) +
                     " values for " + std::to_string(cells) + " cells");
  if (!a.cell_gid.empty() && a.cell_gid.size() != cells)
    throw InputError(path + ": the cell GLOBAL_ID array has " + std::to_string(a.cell_gid.size()) +
                     " values for " + std::to_string(cells) + " cells");
}

}  // namespace

HexMesh hex_mesh_from_vtk(const VtkArrays& a, const std::string& path) {
  check_sizes(a, path);
  const size_t nn = a.points.size() / 3, ncells = a.types.size();
  HexMesh mesh;
  mesh.x.resize(nn), mesh.y.resize(nn), mesh.z.resize(nn);
  for (size_t i = 0; i < nn; ++i) {
    mesh.x[i] = a.points[3 * i], mesh.y[i] = a.points[3 * i + 1], mesh.z[i] = a.points[3 * i + 2];
    if (!std::isfinite(mesh.x[i]) || !std::isfinite(mesh.y[i]) || !std::isfinite(mesh.z[i]))
      throw InputError(path + ": point " + std::to_string(i) + " has a non-finite coordinate");
  }
  mesh.hex_nodes.reserve(8 * ncells);
  for (size_t c = 0; c < ncells; ++c) {
    const int64_t begin = a.offsets[c], end = a.offsets[c + 1];
    if (begin < 0 || end < begin || end > int64_t(a.connectivity.size()))
      throw InputError(path + ": cell " + std::to_string(c) + " has offsets " +
                       std::to_string(begin) + ".." + std::to_string(end) + " outside the " +
                       std::to_string(a.connectivity.size()) + " connectivity entries");
    if (a.types[c] != kVtkHexahedron || end - begin != 8)
      throw InputError(path + ": cell " + std::to_string(c) + " is VTK type " +
                       std::to_string(a.types[c]) + " (" + vtk_cell_name(a.types[c]) + ", " +
                       std::to_string(end - begin) +
                       " nodes); only hexahedra (type 12) are supported");
    for (int64_t j = begin; j < end; ++j) {
      const int64_t v = a.connectivity[j];
      if (v < 0 || v >= int64_t(nn))
        throw InputError(path + ": cell " + std::to_string(c) + " refers to node " +
                         std::to_string(v) + ", but there are " + std::to_string(nn) + " points");
      mesh.hex_nodes.push_back(static_cast<int32_t>(v));
    }
  }
  mesh.fixed.assign(nn, 0);
  if (!a.fixed.empty()) {
    mesh.has_fixed_array = true;
    for (size_t i = 0; i < nn; ++i) mesh.fixed[i] = a.fixed[i] != 0.0;
  }
  mesh.node_gid = a.point_gid;
  mesh.hex_gid = a.cell_gid;
  if (!a.block_id.empty()) {
    const std::string problem = assign_blocks(mesh, a.block_id);
    if (!problem.empty()) throw InputError(path + ": " + problem);
  }
  try {
    ensure_global_ids(mesh);
  } catch (const std::runtime_error& e) {
    throw InputError(path + ": " + e.what());
  }
  return mesh;
}

std::string assign_blocks(HexMesh& mesh, const std::vector<int64_t>& block_id) {
  for (size_t c = 0; c < block_id.size(); ++c)
    if (block_id[c] < 1 || block_id[c] > INT32_MAX)
      return "cell " + std::to_string(c) + " has block_id " + std::to_string(block_id[c]) +
             " (an Exodus block id is 1 to 2^31 - 1)";
  std::vector<int64_t> ids = block_id;
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  if (ids.size() == 1) {  // one block: keep its id, as an Exodus file of one block does
    mesh.sets.blocks = {ElementBlock{ids[0], ""}};
    mesh.hex_block.clear();
    return "";
  }
  mesh.sets.blocks.clear();
  for (int64_t id : ids) mesh.sets.blocks.push_back(ElementBlock{id, ""});
  mesh.hex_block.resize(block_id.size());
  for (size_t c = 0; c < block_id.size(); ++c)
    mesh.hex_block[c] =
        int32_t(std::lower_bound(ids.begin(), ids.end(), block_id[c]) - ids.begin());
  return "";
}

}  // namespace hexsmooth
