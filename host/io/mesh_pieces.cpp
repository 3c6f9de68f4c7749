#include "io/mesh_pieces.hpp"

#include <dirent.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <stdexcept>

#include "io/mesh_io.hpp"
#include "util/errors.hpp"

namespace hexsmooth {
namespace {

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Closes the folder however find_pieces leaves it.
struct DirCloser {
  DIR* dir;
  ~DirCloser() { closedir(dir); }
};

// The rank count P of a file BASE.P.R; more digits than an int holds are refused, not wrapped.
int rank_count(const std::string& base, const std::string& file, const std::string& digits) {
  if (digits.size() > 9)
    throw InputError(base + ": " + file + " names a rank count of " + digits + "; remove it");
  return std::stoi(digits);
}

// What merge follows in a piece must index the piece's own nodes and hexes: pieces made in
// memory come through no reader's checks. name names the piece in messages.
void check_piece_arrays(const HexMesh& piece, const std::string& name) {
  const size_t nn = piece.x.size(), nh = piece.hex_nodes.size() / 8;
  if (piece.y.size() != nn || piece.z.size() != nn || piece.fixed.size() != nn ||
      piece.node_gid.size() != nn || piece.hex_gid.size() != nh || piece.hex_nodes.size() % 8)
    throw InputError(name + ": the piece's node and hex arrays differ in length");
  for (int32_t n : piece.hex_nodes)
    if (n < 0 || size_t(n) >= nn)
      throw InputError(name + ": a hex refers to node " + std::to_string(n) + " of a piece with " +
                       std::to_string(nn) + " nodes");
  try {
    check_blocks(piece);
  } catch (const std::invalid_argument& e) {
    throw InputError(name + ": " + e.what());
  }
}

// The merged mesh's blocks: every piece's, by id, in the order they first appear (a piece lists
// every block of the mesh, so that is the mesh's order). A block must have one name in all.
struct MergedBlocks {
  std::vector<ElementBlock> blocks;
  bool listed = false;  // some piece lists its blocks (a generated mesh's pieces do not)

  // Piece block b's index among the merged blocks, for each b of the piece.
  std::vector<int32_t> add(const HexMesh& piece, const std::string& name) {
    listed |= !piece.sets.blocks.empty();
    std::vector<int32_t> index;
    for (const ElementBlock& b : element_blocks(piece)) {
      size_t i = 0;
      while (i < blocks.size() && blocks[i].id != b.id) ++i;
      if (i == blocks.size())
        blocks.push_back(b);
      else if (blocks[i].name != b.name)
        throw InputError(name + ": element block " + std::to_string(b.id) + " is named '" + b.name +
                         "'; an earlier piece names it '" + blocks[i].name + "'");
      index.push_back(int32_t(i));
    }
    return index;
  }
};

void check_piece_sets(const HexMesh& piece, const std::string& name) {
  const size_t nn = piece.x.size(), nh = piece.hex_nodes.size() / 8;
  const auto entry = [&](const std::string& set, size_t i) {
    return name + ": " + set + " entry " + std::to_string(i + 1);
  };
  for (const NodeSet& s : piece.sets.node_sets)
    for (size_t i = 0; i < s.nodes.size(); ++i)
      if (s.nodes[i] < 0 || size_t(s.nodes[i]) >= nn)
        throw InputError(entry("node set '" + s.name + "'", i) + " is node " +
                         std::to_string(s.nodes[i]) + " of a piece with " + std::to_string(nn) +
                         " nodes");
  for (const SideSet& s : piece.sets.side_sets) {
    const std::string set = "side set '" + s.name + "'";
    if (s.sides.size() != s.hexes.size())
      throw InputError(name + ": " + set + " has " + std::to_string(s.hexes.size()) +
                       " hexes and " + std::to_string(s.sides.size()) + " sides");
    for (size_t i = 0; i < s.hexes.size(); ++i) {
      if (s.hexes[i] < 0 || size_t(s.hexes[i]) >= nh)
        throw InputError(entry(set, i) + " is hex " + std::to_string(s.hexes[i]) +
                         " of a piece with " + std::to_string(nh) + " hexes");
      if (s.sides[i] < 1 || s.sides[i] > 6)
        throw InputError(entry(set, i) + " has side " + std::to_string(s.sides[i]) +
                         "; hex sides are 1..6");
    }
  }
}

// Piece p of ranks: each communication map names another rank and nodes of this piece.
void check_piece_maps(const HexMesh& piece, const NemesisMaps& maps, int p, int ranks,
                      const std::string& name) {
  if (maps.neighbours.size() != maps.shared.size())
    throw InputError(name + ": its communication maps name " +
                     std::to_string(maps.neighbours.size()) + " ranks for " +
                     std::to_string(maps.shared.size()) + " node lists");
  for (size_t i = 0; i < maps.neighbours.size(); ++i) {
    const std::string map =
        name + ": communication map with rank " + std::to_string(maps.neighbours[i]);
    if (maps.neighbours[i] < 0 || maps.neighbours[i] >= ranks || maps.neighbours[i] == p)
      throw InputError(map + ": not another rank of 0.." + std::to_string(ranks - 1));
    for (int32_t n : maps.shared[i])
      if (n < 0 || n >= piece.num_nodes())
        throw InputError(map + " names node " + std::to_string(n) + " of a piece with " +
                         std::to_string(piece.num_nodes()) + " nodes");
  }
}

}  // namespace

std::vector<std::string> find_pieces(const std::string& base) {
  const size_t slash = base.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "." : base.substr(0, slash);
  const std::string name = slash == std::string::npos ? base : base.substr(slash + 1);
  DIR* dir = opendir(folder.c_str());
  if (!dir) throw InputError(base + ": cannot list the folder " + folder);
  const DirCloser closer{dir};
  std::set<int> counts;
  while (const dirent* e = readdir(dir)) {
    const std::string f = e->d_name;
    if (f.size() <= name.size() + 1 || f.compare(0, name.size() + 1, name + ".") != 0) continue;
    const std::string rest = f.substr(name.size() + 1);
    const size_t dot = rest.find('.');
    if (dot == std::string::npos || !all_digits(rest.substr(0, dot)) ||
        !all_digits(rest.substr(dot + 1)))
      continue;
    counts.insert(rank_count(base, f, rest.substr(0, dot)));
  }
  if (counts.empty())
    throw InputError(base + ": no per-rank pieces " + base + ".P.R found (written by --per-rank)");
  if (counts.size() > 1)
    throw InputError(base + ": pieces for several rank counts (" + std::to_string(*counts.begin()) +
                     " and " + std::to_string(*counts.rbegin()) + "); remove the stale ones");
  const int ranks = *counts.begin();
  if (ranks == 0)
    throw InputError(base + ": pieces " + base + ".0.R claim a mesh of 0 ranks; remove them");
  std::vector<std::string> paths;
  for (int r = 0; r < ranks; ++r) {
    paths.push_back(piece_path(base, ranks, r));
    if (FILE* f = std::fopen(paths.back().c_str(), "rb"))
      std::fclose(f);
    else
      throw InputError(paths.back() + ": missing (" + std::to_string(ranks) + " pieces expected)");
  }
  return paths;
}

HexMesh merge_pieces(const std::vector<std::string>& paths) {
  std::vector<HexMesh> pieces(paths.size());
  std::vector<NemesisMaps> maps(paths.size());
  for (size_t p = 0; p < paths.size(); ++p) pieces[p] = read_exodus_piece(paths[p], maps[p]);
  return merge_pieces(pieces, maps, paths);
}

HexMesh merge_pieces(const std::vector<HexMesh>& pieces, const std::vector<NemesisMaps>& all_maps,
                     const std::vector<std::string>& paths) {
  if (paths.empty()) throw InputError("merge: no pieces to merge");
  if (pieces.size() != paths.size() || all_maps.size() != paths.size())
    throw std::invalid_argument("merge_pieces: " + std::to_string(pieces.size()) + " pieces, " +
                                std::to_string(all_maps.size()) + " maps and " +
                                std::to_string(paths.size()) + " names");
  struct Node {
    double x, y, z;
    uint8_t fixed;
  };
  std::map<int64_t, Node> nodes;
  struct Hex {
    std::array<int64_t, 8> nodes;
    int32_t block;  // index in blocks.blocks
  };
  std::map<int64_t, Hex> hexes;
  MergedBlocks blocks;
  std::vector<std::string> node_set_names, side_set_names;
  std::map<std::string, std::set<int64_t>> node_sets;                      // by node global id
  std::map<std::string, std::set<std::pair<int64_t, uint8_t>>> side_sets;  // (hex gid, side)
  std::string block_name;
  std::vector<std::map<int, std::vector<int64_t>>> shared(paths.size());  // piece -> rank -> gids
  NemesisMaps first;
  for (size_t p = 0; p < paths.size(); ++p) {
    const NemesisMaps& maps = all_maps[p];
    const HexMesh& piece = pieces[p];
    if (p == 0) first = maps, block_name = piece.sets.block_name;
    check_piece_arrays(piece, paths[p]);
    check_piece_sets(piece, paths[p]);
    check_piece_maps(piece, maps, int(p), int(paths.size()), paths[p]);
    if (maps.ranks != int(paths.size()) || maps.global_nodes != first.global_nodes ||
        maps.global_hexes != first.global_hexes)
      throw InputError(paths[p] + ": its Nemesis info (" + std::to_string(maps.ranks) + " ranks, " +
                       std::to_string(maps.global_hexes) +
                       " hexes) does not match the other pieces");
    for (int32_t n = 0; n < piece.num_nodes(); ++n) {
      const Node v{piece.x[n], piece.y[n], piece.z[n], piece.fixed[n]};
      auto [it, inserted] = nodes.emplace(piece.node_gid[n], v);
      if (!inserted && std::memcmp(&it->second, &v, 3 * sizeof(double)) != 0)
        throw InputError(paths[p] + ": node " + std::to_string(piece.node_gid[n] + 1) +
                         " has other coordinates than in an earlier piece");
    }
    const std::vector<int32_t> block_index = blocks.add(piece, paths[p]);
    for (int32_t h = 0; h < piece.num_hexes(); ++h) {
      Hex c{{}, block_index[size_t(block_of(piece, h))]};
      for (int a = 0; a < 8; ++a) c.nodes[a] = piece.node_gid[piece.hex_nodes[8 * size_t(h) + a]];
      if (!hexes.emplace(piece.hex_gid[h], c).second)
        throw InputError(paths[p] + ": element " + std::to_string(piece.hex_gid[h] + 1) +
                         " is in two pieces");
    }
    for (const NodeSet& s : piece.sets.node_sets) {
      if (!node_sets.count(s.name)) node_set_names.push_back(s.name);
      auto& all = node_sets[s.name];
      for (int32_t n : s.nodes) all.insert(piece.node_gid[n]);
    }
    for (const SideSet& s : piece.sets.side_sets) {
      if (!side_sets.count(s.name)) side_set_names.push_back(s.name);
      auto& all = side_sets[s.name];
      for (size_t i = 0; i < s.hexes.size(); ++i)
        all.insert({piece.hex_gid[s.hexes[i]], s.sides[i]});
    }
    for (size_t i = 0; i < maps.neighbours.size(); ++i)
      for (int32_t n : maps.shared[i]) shared[p][maps.neighbours[i]].push_back(piece.node_gid[n]);
  }
  // Communication maps are symmetric: what piece p shares with q, q shares with p.
  for (size_t p = 0; p < paths.size(); ++p)
    for (const auto& [q, gids] : shared[p]) {
      if (q < 0 || q >= int(paths.size()) || shared[q][int(p)] != gids)
        throw InputError(paths[p] + ": its communication map with rank " + std::to_string(q) +
                         " does not match that rank's piece");
    }
  if (int64_t(nodes.size()) != first.global_nodes || int64_t(hexes.size()) != first.global_hexes)
    throw InputError(paths[0] + ": the pieces hold " + std::to_string(nodes.size()) +
                     " nodes and " + std::to_string(hexes.size()) + " hexes; the mesh has " +
                     std::to_string(first.global_nodes) + " and " +
                     std::to_string(first.global_hexes));

  HexMesh m;
  std::map<int64_t, int32_t> index;
  for (const auto& [gid, v] : nodes) {
    index[gid] = m.num_nodes();
    m.x.push_back(v.x), m.y.push_back(v.y), m.z.push_back(v.z);
    m.fixed.push_back(v.fixed);
    m.node_gid.push_back(gid);
  }
  std::map<int64_t, int32_t> hex_index;
  for (const auto& [gid, c] : hexes) {
    hex_index[gid] = m.num_hexes();
    for (int64_t n : c.nodes) m.hex_nodes.push_back(index.at(n));
    m.hex_gid.push_back(gid);
    if (blocks.blocks.size() > 1) m.hex_block.push_back(c.block);
  }
  m.has_fixed_array = true;
  m.sets.block_name = block_name;
  if (blocks.listed) m.sets.blocks = blocks.blocks;
  for (const std::string& name : node_set_names) {
    NodeSet s{name, {}};
    for (int64_t gid : node_sets[name]) s.nodes.push_back(index.at(gid));
    m.sets.node_sets.push_back(std::move(s));
  }
  for (const std::string& name : side_set_names) {
    SideSet s{name, {}, {}};
    for (const auto& [gid, side] : side_sets[name])
      s.hexes.push_back(hex_index.at(gid)), s.sides.push_back(side);
    m.sets.side_sets.push_back(std::move(s));
  }
  return m;
}

}  // namespace hexsmooth
