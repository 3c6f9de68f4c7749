// host/mesh: the hex mesh core. Owns the node and hex arrays (structure of arrays, VTK corner
// order), global ids, fixed flags, and the CSR adjacency every backend reads. Nothing here knows
// about files, quality or smoothing.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hexsmooth {

// Named node and side sets (Exodus II): a generated mesh has one side set per geometric surface
// and one node set per surface and per curve; a file read back carries them too.
struct NodeSet {
  std::string name;
  std::vector<int32_t> nodes;  // local node indices
};
struct SideSet {
  std::string name;
  std::vector<int32_t> hexes;  // local hex indices
  std::vector<uint8_t> sides;  // Exodus side numbers, 1..6
};
struct MeshSets {
  std::string block_name = "hexes";
  std::vector<NodeSet> node_sets;
  std::vector<SideSet> side_sets;
};

struct HexMesh {
  std::vector<double> x, y, z;     // node coordinates
  std::vector<int32_t> hex_nodes;  // 8 local node indices per hex, VTK/Exodus order
  std::vector<int64_t> node_gid;   // global node ids (unique)
  std::vector<int64_t> hex_gid;    // global hex ids (unique)
  std::vector<uint8_t> fixed;      // 1 = the node never moves
  bool has_fixed_array = false;    // the input said which nodes are fixed
  MeshSets sets;                   // named node/side sets (not kept by permuted())

  int32_t num_nodes() const { return static_cast<int32_t>(x.size()); }
  int32_t num_hexes() const { return static_cast<int32_t>(hex_nodes.size() / 8); }
  // The 24 coordinates of hex h, corner-major (x0 y0 z0 x1 ...).
  void hex_coords(int32_t h, double c[24]) const;
};

// Node-to-hex and node-to-node (edge neighbour) adjacency in CSR form. Each node's lists are sorted
// by global id, so every sum over them is the same whatever order the nodes are stored in.
struct MeshAdjacency {
  std::vector<int32_t> nh_offsets, nh_hexes;  // hexes around each node
  std::vector<uint8_t> nh_corner;             // the node's corner index in that hex
  std::vector<int32_t> nn_offsets, nn_nodes;  // edge neighbours of each node

  static MeshAdjacency build(const HexMesh& mesh);
};

// Nodes on boundary faces (faces that belong to exactly one hex).
std::vector<uint8_t> boundary_nodes(const HexMesh& mesh);

// Fills the global ids with 0..n-1 where they are missing and checks that they are unique; throws
// std::runtime_error naming the duplicate otherwise.
void ensure_global_ids(HexMesh& mesh);

// Reorders nodes and hexes by the given permutations (new index -> old index), keeping global ids:
// the same mesh stored as a decomposition might store it.
HexMesh permuted(const HexMesh& mesh, const std::vector<int32_t>& node_order,
                 const std::vector<int32_t>& hex_order);

}  // namespace hexsmooth
