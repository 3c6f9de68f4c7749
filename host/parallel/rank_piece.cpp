#include "parallel/rank_piece.hpp"

#include <algorithm>
#include <map>

#include "util/byte_pack.hpp"

namespace hexsmooth {

HexMesh rank_piece(const HexMesh& mesh, const LocalPart& lp, const HexMesh& local,
                   NemesisMaps& maps) {
  HexMesh piece;
  std::vector<int32_t> piece_of(local.num_nodes(), -1);  // local node -> piece node
  std::vector<int32_t> hex_of_global(mesh.num_hexes(), -1);
  std::vector<int32_t> node_of_global(mesh.num_nodes(), -1);
  for (int32_t h = 0; h < local.num_hexes(); ++h)
    if (lp.owned_hex[h])
      for (int a = 0; a < 8; ++a) piece_of[local.hex_nodes[8 * size_t(h) + a]] = 0;
  // Nodes in local order, which is the whole mesh's order.
  for (int32_t n = 0; n < local.num_nodes(); ++n) {
    if (piece_of[n] < 0) continue;
    piece_of[n] = piece.num_nodes();
    node_of_global[lp.global_node[n]] = piece.num_nodes();
    piece.x.push_back(local.x[n]), piece.y.push_back(local.y[n]), piece.z.push_back(local.z[n]);
    piece.node_gid.push_back(local.node_gid[n]);
    piece.fixed.push_back(local.fixed[n]);
  }
  for (int32_t h = 0; h < local.num_hexes(); ++h) {
    if (!lp.owned_hex[h]) continue;
    hex_of_global[lp.global_hex[h]] = piece.num_hexes();
    for (int a = 0; a < 8; ++a)
      piece.hex_nodes.push_back(piece_of[local.hex_nodes[8 * size_t(h) + a]]);
    piece.hex_gid.push_back(local.hex_gid[h]);
    if (!mesh.hex_block.empty()) piece.hex_block.push_back(mesh.hex_block[lp.global_hex[h]]);
  }
  piece.has_fixed_array = true;
  piece.sets.block_name = mesh.sets.block_name;
  piece.sets.blocks = mesh.sets.blocks;  // every block, some perhaps empty here
  maps.block_sizes.assign(element_blocks(mesh).size(), 0);
  for (int32_t h = 0; h < piece.num_hexes(); ++h) ++maps.block_sizes[size_t(block_of(piece, h))];
  std::vector<uint8_t> owned_global(mesh.num_nodes(), 0);
  for (int32_t n = 0; n < local.num_nodes(); ++n)
    owned_global[lp.global_node[n]] = lp.owned_node[n];
  maps.node_set_sizes.clear(), maps.side_set_sizes.clear();
  for (const NodeSet& set : mesh.sets.node_sets) {
    NodeSet cut{set.name, {}};
    int64_t owned = 0;
    for (int32_t n : set.nodes)
      if (node_of_global[n] >= 0) cut.nodes.push_back(node_of_global[n]), owned += owned_global[n];
    maps.node_set_sizes.push_back(owned);
    std::sort(cut.nodes.begin(), cut.nodes.end());
    piece.sets.node_sets.push_back(std::move(cut));
  }
  for (const SideSet& set : mesh.sets.side_sets) {
    SideSet cut{set.name, {}, {}};
    for (size_t i = 0; i < set.hexes.size(); ++i)
      if (hex_of_global[set.hexes[i]] >= 0)
        cut.hexes.push_back(hex_of_global[set.hexes[i]]), cut.sides.push_back(set.sides[i]);
    maps.side_set_sizes.push_back(int64_t(cut.hexes.size()));
    piece.sets.side_sets.push_back(std::move(cut));
  }
  int64_t fixed = 0;
  for (int32_t n = 0; n < local.num_nodes(); ++n) fixed += lp.owned_node[n] && local.fixed[n];
  maps.node_set_sizes.push_back(fixed);

  // A piece node is shared with every other rank that owns a hex around it (all of them are in
  // the local part: the second ghost layer holds every hex around a node of an owned hex).
  std::map<int, std::vector<int32_t>> shared;
  for (int32_t h = 0; h < local.num_hexes(); ++h) {
    if (lp.hex_part[h] == maps.rank) continue;
    for (int a = 0; a < 8; ++a) {
      const int32_t n = piece_of[local.hex_nodes[8 * size_t(h) + a]];
      if (n >= 0) shared[lp.hex_part[h]].push_back(n);
    }
  }
  maps.neighbours.clear(), maps.shared.clear();
  for (auto& [rank, nodes] : shared) {
    std::sort(nodes.begin(), nodes.end(),
              [&](int32_t a, int32_t b) { return piece.node_gid[a] < piece.node_gid[b]; });
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    maps.neighbours.push_back(rank);
    maps.shared.push_back(std::move(nodes));
  }
  return piece;
}

void pack_piece(BytePacker& out, const HexMesh& m, const NemesisMaps& maps) {
  out.put_vector(m.x), out.put_vector(m.y), out.put_vector(m.z);
  out.put_vector(m.hex_nodes), out.put_vector(m.node_gid), out.put_vector(m.hex_gid);
  out.put_vector(m.fixed), out.put_string(m.sets.block_name);
  out.put<uint64_t>(m.sets.blocks.size());
  for (const ElementBlock& b : m.sets.blocks) out.put(b.id), out.put_string(b.name);
  out.put_vector(m.hex_block);
  out.put<uint64_t>(m.sets.node_sets.size());
  for (const NodeSet& s : m.sets.node_sets) out.put_string(s.name), out.put_vector(s.nodes);
  out.put<uint64_t>(m.sets.side_sets.size());
  for (const SideSet& s : m.sets.side_sets)
    out.put_string(s.name), out.put_vector(s.hexes), out.put_vector(s.sides);
  out.put(maps.rank), out.put(maps.ranks), out.put(maps.global_nodes), out.put(maps.global_hexes);
  out.put_vector(maps.neighbours);
  for (const auto& list : maps.shared) out.put_vector(list);
  out.put_vector(maps.node_set_sizes), out.put_vector(maps.side_set_sizes);
  out.put_vector(maps.block_sizes);
}

HexMesh unpack_piece(const std::vector<char>& bytes, NemesisMaps& maps) {
  ByteUnpacker in(bytes);
  HexMesh m;
  m.x = in.get_vector<double>(), m.y = in.get_vector<double>(), m.z = in.get_vector<double>();
  m.hex_nodes = in.get_vector<int32_t>(), m.node_gid = in.get_vector<int64_t>();
  m.hex_gid = in.get_vector<int64_t>(), m.fixed = in.get_vector<uint8_t>();
  m.has_fixed_array = true;
  m.sets.block_name = in.get_string();
  m.sets.blocks.resize(in.get<uint64_t>());
  for (ElementBlock& b : m.sets.blocks) b.id = in.get<int64_t>(), b.name = in.get_string();
  m.hex_block = in.get_vector<int32_t>();
  m.sets.node_sets.resize(in.get<uint64_t>());
  for (NodeSet& s : m.sets.node_sets) s.name = in.get_string(), s.nodes = in.get_vector<int32_t>();
  m.sets.side_sets.resize(in.get<uint64_t>());
  for (SideSet& s : m.sets.side_sets)
    s.name = in.get_string(), s.hexes = in.get_vector<int32_t>(),
    s.sides = in.get_vector<uint8_t>();
  maps.rank = in.get<int>(), maps.ranks = in.get<int>();
  maps.global_nodes = in.get<int64_t>(), maps.global_hexes = in.get<int64_t>();
  maps.neighbours = in.get_vector<int>();
  for (size_t i = 0; i < maps.neighbours.size(); ++i)
    maps.shared.push_back(in.get_vector<int32_t>());
  maps.node_set_sizes = in.get_vector<int64_t>(), maps.side_set_sizes = in.get_vector<int64_t>();
  maps.block_sizes = in.get_vector<int64_t>();
  return m;
}

}  // namespace hexsmooth
