#include "mesh/hex_mesh.hpp"

#include <algorithm>
#include <array>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "util/worker_pool.hpp"

extern "C" {
#include "common/hex_topology.h"
}

namespace hexsmooth {

void HexMesh::hex_coords(int32_t h, double c[24]) const {
  for (int a = 0; a < 8; ++a) {
    const int32_t n = hex_nodes[8 * static_cast<size_t>(h) + a];
    c[3 * a + 0] = x[n];
    c[3 * a + 1] = y[n];
    c[3 * a + 2] = z[n];
  }
}

namespace {

// Node n's edge neighbours, appended to `out` by global id, each once: the union over its hexes
// of the corner's three edge neighbours. Returns how many.
int32_t list_edge_neighbours(const HexMesh& mesh, const MeshAdjacency& adj, int32_t n,
                             std::vector<int32_t>& scratch, std::vector<int32_t>& out) {
  scratch.clear();
  for (int32_t i = adj.nh_offsets[n]; i < adj.nh_offsets[n + 1]; ++i) {
    const int32_t* corners = &mesh.hex_nodes[8 * size_t(adj.nh_hexes[i])];
    for (int j = 0; j < 3; ++j)
      scratch.push_back(corners[hs_hex_corner_edges[adj.nh_corner[i]][j]]);
  }
  std::sort(scratch.begin(), scratch.end(),
            [&](int32_t a, int32_t b) { return mesh.node_gid[a] < mesh.node_gid[b]; });
  scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
  out.insert(out.end(), scratch.begin(), scratch.end());
  return int32_t(scratch.size());
}

}  // namespace

MeshAdjacency MeshAdjacency::build(const HexMesh& mesh) {
  const int32_t nn = mesh.num_nodes(), nh = mesh.num_hexes();
  MeshAdjacency adj;

  adj.nh_offsets.assign(nn + 1, 0);
  for (int32_t n : mesh.hex_nodes) ++adj.nh_offsets[n + 1];
  std::partial_sum(adj.nh_offsets.begin(), adj.nh_offsets.end(), adj.nh_offsets.begin());
  adj.nh_hexes.resize(mesh.hex_nodes.size());
  {
    std::vector<int32_t> fill(adj.nh_offsets.begin(), adj.nh_offsets.end() - 1);
    for (int32_t h = 0; h < nh; ++h)
      for (int a = 0; a < 8; ++a) adj.nh_hexes[fill[mesh.hex_nodes[8 * size_t(h) + a]]++] = h;
  }
  // Each node's lists on the worker threads: a node's own, or a range of nodes' joined in order,
  // are the same whichever thread makes them.
  WorkerPool pool(WorkerPool::default_workers());
  adj.nh_corner.resize(adj.nh_hexes.size());
  pool.run(size_t(nn), [&](int, size_t begin, size_t end) {
    for (size_t n = begin; n < end; ++n) {
      const auto first = adj.nh_hexes.begin() + adj.nh_offsets[n];
      std::sort(first, adj.nh_hexes.begin() + adj.nh_offsets[n + 1],
                [&](int32_t a, int32_t b) { return mesh.hex_gid[a] < mesh.hex_gid[b]; });
      for (int32_t i = adj.nh_offsets[n]; i < adj.nh_offsets[n + 1]; ++i) {
        const int32_t* corners = &mesh.hex_nodes[8 * size_t(adj.nh_hexes[i])];
        adj.nh_corner[i] = uint8_t(std::find(corners, corners + 8, int32_t(n)) - corners);
      }
    }
  });

  // Room for the ranges' lists reserved here, at one neighbour per node-hex incidence (0.75 in
  // a grid's interior): lists grown on the worker threads would leave their freed memory in the
  // threads' malloc arenas.
  const size_t ranges = size_t(std::min<int64_t>(nn, 16 * int64_t(pool.workers()))) + 1;
  const auto range_begin = [&](size_t r) {
    return int32_t(int64_t(nn) * int64_t(r) / int64_t(ranges));
  };
  std::vector<std::vector<int32_t>> listed(ranges);
  for (size_t r = 0; r < ranges; ++r)
    listed[r].reserve(size_t(adj.nh_offsets[range_begin(r + 1)] - adj.nh_offsets[range_begin(r)]) +
                      64);
  adj.nn_offsets.assign(nn + 1, 0);
  pool.run(
      ranges,
      [&](int, size_t first, size_t last) {
        std::vector<int32_t> scratch;
        for (size_t r = first; r < last; ++r)
          for (int32_t n = range_begin(r); n < range_begin(r + 1); ++n)
            adj.nn_offsets[n + 1] = list_edge_neighbours(mesh, adj, n, scratch, listed[r]);
      },
      1);
  std::partial_sum(adj.nn_offsets.begin(), adj.nn_offsets.end(), adj.nn_offsets.begin());
  adj.nn_nodes.reserve(size_t(adj.nn_offsets[nn]));
  for (std::vector<int32_t>& l : listed) {
    adj.nn_nodes.insert(adj.nn_nodes.end(), l.begin(), l.end());
    std::vector<int32_t>().swap(l);
  }
  return adj;
}

std::vector<uint8_t> nodes_of(const HexMesh& mesh, const std::vector<uint8_t>& hexes) {
  std::vector<uint8_t> in(size_t(mesh.num_nodes()), 0);
  for (int32_t h = 0; h < mesh.num_hexes(); ++h)
    if (hexes[h])
      for (int a = 0; a < 8; ++a) in[mesh.hex_nodes[8 * size_t(h) + a]] = 1;
  return in;
}

void add_hexes_around(const MeshAdjacency& adj, const std::vector<uint8_t>& nodes,
                      std::vector<uint8_t>& hexes) {
  for (size_t n = 0; n < nodes.size(); ++n)
    if (nodes[n])
      for (int32_t i = adj.nh_offsets[n]; i < adj.nh_offsets[n + 1]; ++i)
        hexes[adj.nh_hexes[i]] = 1;
}

void add_hex_layer(const HexMesh& mesh, const MeshAdjacency& adj, std::vector<uint8_t>& hexes) {
  add_hexes_around(adj, nodes_of(mesh, hexes), hexes);
}

std::vector<uint8_t> boundary_nodes(const HexMesh& mesh) {
  struct QuadHash {
    size_t operator()(const std::array<int32_t, 4>& q) const {
      size_t h = 1469598103934665603ull;
      for (int32_t v : q) h = (h ^ static_cast<uint32_t>(v)) * 1099511628211ull;
      return h;
    }
  };
  std::unordered_map<std::array<int32_t, 4>, int, QuadHash> count;
  count.reserve(mesh.hex_nodes.size());
  for (int32_t h = 0; h < mesh.num_hexes(); ++h) {
    for (const auto& face : hs_hex_faces) {
      std::array<int32_t, 4> key;
      for (int a = 0; a < 4; ++a) key[a] = mesh.hex_nodes[8 * size_t(h) + face[a]];
      std::sort(key.begin(), key.end());
      ++count[key];
    }
  }
  std::vector<uint8_t> on_boundary(mesh.num_nodes(), 0);
  for (const auto& [key, c] : count)
    if (c == 1)
      for (int32_t n : key) on_boundary[n] = 1;
  return on_boundary;
}

std::vector<ElementBlock> element_blocks(const HexMesh& mesh) {
  if (!mesh.sets.blocks.empty()) return mesh.sets.blocks;
  return {ElementBlock{1, mesh.sets.block_name}};
}

void check_blocks(const HexMesh& mesh) {
  const std::vector<ElementBlock> blocks = element_blocks(mesh);
  std::vector<int64_t> ids;
  for (const ElementBlock& b : blocks) ids.push_back(b.id);
  std::sort(ids.begin(), ids.end());
  const auto dup = std::adjacent_find(ids.begin(), ids.end());
  if (dup != ids.end())
    throw std::invalid_argument("element block id " + std::to_string(*dup) +
                                " appears more than once");
  if (mesh.hex_block.empty()) return;
  if (mesh.hex_block.size() != size_t(mesh.num_hexes()))
    throw std::invalid_argument("hex blocks: " + std::to_string(mesh.hex_block.size()) +
                                " given for " + std::to_string(mesh.num_hexes()) + " hexes");
  for (size_t h = 0; h < mesh.hex_block.size(); ++h)
    if (mesh.hex_block[h] < 0 || size_t(mesh.hex_block[h]) >= blocks.size())
      throw std::invalid_argument("hex " + std::to_string(h) + " is in block " +
                                  std::to_string(mesh.hex_block[h]) + " of " +
                                  std::to_string(blocks.size()));
}

std::vector<uint8_t> block_interface_nodes(const HexMesh& mesh) {
  std::vector<uint8_t> interface(mesh.num_nodes(), 0);
  if (mesh.hex_block.empty()) return interface;
  std::vector<int32_t> first(mesh.num_nodes(), -1);  // the first block seen at each node
  for (int32_t h = 0; h < mesh.num_hexes(); ++h)
    for (int a = 0; a < 8; ++a) {
      const int32_t n = mesh.hex_nodes[8 * size_t(h) + a];
      if (first[n] < 0)
        first[n] = mesh.hex_block[h];
      else if (first[n] != mesh.hex_block[h])
        interface[n] = 1;
    }
  return interface;
}

namespace {
void fill_or_check(std::vector<int64_t>& gid, size_t count, const char* what) {
  if (gid.empty()) {
    gid.resize(count);
    std::iota(gid.begin(), gid.end(), int64_t{0});
    return;
  }
  if (gid.size() != count)
    throw std::runtime_error(std::string(what) + " global ids: " + std::to_string(gid.size()) +
                             " given for " + std::to_string(count) + " entries");
  std::vector<int64_t> sorted(gid);
  std::sort(sorted.begin(), sorted.end());
  auto dup = std::adjacent_find(sorted.begin(), sorted.end());
  if (dup != sorted.end())
    throw std::runtime_error(std::string(what) + " global id " + std::to_string(*dup) +
                             " appears more than once");
}
}  // namespace

void ensure_global_ids(HexMesh& mesh) {
  fill_or_check(mesh.node_gid, mesh.x.size(), "node");
  fill_or_check(mesh.hex_gid, mesh.hex_nodes.size() / 8, "hex");
}

HexMesh permuted(const HexMesh& mesh, const std::vector<int32_t>& node_order,
                 const std::vector<int32_t>& hex_order) {
  HexMesh out;
  out.has_fixed_array = mesh.has_fixed_array;
  out.sets.block_name = mesh.sets.block_name;
  out.sets.blocks = mesh.sets.blocks;
  std::vector<int32_t> new_index(node_order.size());
  for (size_t i = 0; i < node_order.size(); ++i) {
    const int32_t old = node_order[i];
    new_index[old] = static_cast<int32_t>(i);
    out.x.push_back(mesh.x[old]);
    out.y.push_back(mesh.y[old]);
    out.z.push_back(mesh.z[old]);
    out.node_gid.push_back(mesh.node_gid[old]);
    out.fixed.push_back(mesh.fixed[old]);
  }
  for (int32_t old : hex_order) {
    for (int a = 0; a < 8; ++a)
      out.hex_nodes.push_back(new_index[mesh.hex_nodes[8 * size_t(old) + a]]);
    out.hex_gid.push_back(mesh.hex_gid[old]);
    if (!mesh.hex_block.empty()) out.hex_block.push_back(mesh.hex_block[old]);
  }
  return out;
}

}  // namespace hexsmooth
