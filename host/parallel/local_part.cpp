#include "parallel/local_part.hpp"

#include <metis.h>

#include <algorithm>
#include <array>
#include <map>
#include <stdexcept>
#include <string>

extern "C" {
#include "common/hex_topology.h"
}

namespace hexsmooth {

std::vector<int32_t> partition_hexes_metis(const HexMesh& mesh, int parts) {
  const int32_t nh = mesh.num_hexes();
  std::vector<int32_t> part(nh, 0);
  if (parts <= 1) return part;
  std::map<std::array<int32_t, 4>, int32_t> first;  // face -> the first hex seen with it
  std::vector<std::vector<idx_t>> nbrs(nh);
  for (int32_t h = 0; h < nh; ++h)
    for (const auto& f : hs_hex_faces) {
      std::array<int32_t, 4> key;
      for (int a = 0; a < 4; ++a) key[a] = mesh.hex_nodes[8 * size_t(h) + f[a]];
      std::sort(key.begin(), key.end());
      auto [it, inserted] = first.emplace(key, h);
      if (!inserted) nbrs[h].push_back(it->second), nbrs[it->second].push_back(h);
    }
  std::vector<idx_t> xadj(1, 0), adjncy;
  for (auto& n : nbrs) {
    std::sort(n.begin(), n.end());
    adjncy.insert(adjncy.end(), n.begin(), n.end());
    xadj.push_back(static_cast<idx_t>(adjncy.size()));
  }
  idx_t nv = nh, ncon = 1, np = parts, cut = 0;
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1;  // the same partition on every rank
  std::vector<idx_t> result(nh);
  const int status =
      METIS_PartGraphKway(&nv, &ncon, xadj.data(), adjncy.data(), nullptr, nullptr, nullptr, &np,
                          nullptr, nullptr, options, &cut, result.data());
  if (status != METIS_OK)
    throw std::runtime_error("METIS partitioning failed (" + std::to_string(status) + ")");
  for (int32_t h = 0; h < nh; ++h) part[h] = static_cast<int32_t>(result[h]);
  return part;
}

std::vector<int32_t> partition_hexes_grid(const HexMesh& mesh, int nx, int ny, int nz, int pi,
                                          int pj, int pk) {
  const int64_t cells = int64_t(nx) * ny * nz;
  std::vector<int32_t> part(mesh.num_hexes());
  for (int32_t h = 0; h < mesh.num_hexes(); ++h) {
    const int64_t gid = mesh.hex_gid[h];
    const int64_t cell = gid < cells ? gid : (gid - cells) / 6;  // pillow hex: its face's cell
    const int i = int(cell % nx), j = int(cell / nx % ny), k = int(cell / (int64_t(nx) * ny));
    part[h] =
        int32_t((int64_t(k) * pk / nz * pj + int64_t(j) * pj / ny) * pi + int64_t(i) * pi / nx);
  }
  return part;
}

void grid_factors(int ranks, int& pi, int& pj, int& pk) {
  pi = ranks, pj = 1, pk = 1;
  int best = ranks + 2;
  for (int a = 1; a <= ranks; ++a)
    for (int b = 1; a * b <= ranks; ++b)
      if (ranks % (a * b) == 0) {
        const int c = ranks / (a * b);
        const int spread = std::max({a, b, c}) - std::min({a, b, c});
        if (spread < best) best = spread, pi = a, pj = b, pk = c;
      }
}

std::vector<int32_t> node_owners(const HexMesh& mesh, const std::vector<int32_t>& hex_part) {
  std::vector<int32_t> owner(mesh.num_nodes(), INT32_MAX);
  for (int32_t h = 0; h < mesh.num_hexes(); ++h)
    for (int a = 0; a < 8; ++a) {
      int32_t& o = owner[mesh.hex_nodes[8 * size_t(h) + a]];
      o = std::min(o, hex_part[h]);
    }
  return owner;
}

namespace {

// The hexes rank r holds: those it owns and every hex around a node it owns (layer 1), then every
// hex around a node of those (layer 2).
std::vector<uint8_t> held_hexes(const HexMesh& mesh, const MeshAdjacency& adj,
                                const std::vector<int32_t>& hex_part,
                                const std::vector<int32_t>& owner, int r) {
  std::vector<uint8_t> held(mesh.num_hexes(), 0);
  for (int32_t h = 0; h < mesh.num_hexes(); ++h) held[h] = hex_part[h] == r;
  for (int32_t n = 0; n < mesh.num_nodes(); ++n)
    if (owner[n] == r)
      for (int32_t i = adj.nh_offsets[n]; i < adj.nh_offsets[n + 1]; ++i) held[adj.nh_hexes[i]] = 1;
  add_hex_layer(mesh, adj, held);
  return held;
}

}  // namespace

LocalPart build_local_part(const HexMesh& mesh, const MeshAdjacency& adj,
                           const std::vector<int32_t>& hex_part, int rank, int ranks) {
  const std::vector<int32_t> owner = node_owners(mesh, hex_part);
  const std::vector<uint8_t> held = held_hexes(mesh, adj, hex_part, owner, rank);
  const std::vector<uint8_t> present = nodes_of(mesh, held);
  LocalPart lp;
  std::vector<int32_t> local(mesh.num_nodes(), -1);
  for (int32_t n = 0; n < mesh.num_nodes(); ++n) {
    if (!present[n]) continue;
    local[n] = static_cast<int32_t>(lp.global_node.size());
    lp.global_node.push_back(n);
    lp.mesh.x.push_back(mesh.x[n]), lp.mesh.y.push_back(mesh.y[n]), lp.mesh.z.push_back(mesh.z[n]);
    lp.mesh.node_gid.push_back(mesh.node_gid[n]);
    lp.mesh.fixed.push_back(mesh.fixed[n]);
    lp.owned_node.push_back(owner[n] == rank);
  }
  for (int32_t h = 0; h < mesh.num_hexes(); ++h) {
    if (!held[h]) continue;
    for (int a = 0; a < 8; ++a)
      lp.mesh.hex_nodes.push_back(local[mesh.hex_nodes[8 * size_t(h) + a]]);
    lp.mesh.hex_gid.push_back(mesh.hex_gid[h]);
    lp.global_hex.push_back(h);
    lp.hex_part.push_back(hex_part[h]);
    lp.owned_hex.push_back(hex_part[h] == rank);
  }
  lp.mesh.has_fixed_array = true;
  // Exchange lists: what each other rank holds of ours (send), what we hold of theirs (recv).
  auto by_gid = [&](std::vector<int32_t>& v) {
    std::sort(v.begin(), v.end(),
              [&](int32_t a, int32_t b) { return mesh.node_gid[a] < mesh.node_gid[b]; });
  };
  // Ranks with something here: a node or a hex (a rank can own hexes whose every node belongs to
  // a lower rank; it still holds them and waits for their nodes).
  std::vector<uint8_t> owns_here(ranks, 0);
  for (int32_t o : owner)
    if (o < ranks) owns_here[o] = 1;  // (a node in no hex has no owner)
  for (int32_t p : hex_part) owns_here[p] = 1;
  for (int q = 0; q < ranks; ++q) {
    if (q == rank || !owns_here[q]) continue;
    const std::vector<uint8_t> theirs = nodes_of(mesh, held_hexes(mesh, adj, hex_part, owner, q));
    std::vector<int32_t> send, recv;
    for (int32_t n = 0; n < mesh.num_nodes(); ++n) {
      if (owner[n] == rank && theirs[n]) send.push_back(n);
      if (owner[n] == q && present[n]) recv.push_back(n);
    }
    if (send.empty() && recv.empty()) continue;
    by_gid(send), by_gid(recv);
    for (int32_t& n : send) n = local[n];
    for (int32_t& n : recv) n = local[n];
    lp.neighbours.push_back(q);
    lp.send.push_back(std::move(send));
    lp.recv.push_back(std::move(recv));
  }
  return lp;
}

}  // namespace hexsmooth
