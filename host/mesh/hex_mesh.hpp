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
// An Exodus element block: its id and its name ("" when the file gives none).
struct ElementBlock {
  int64_t id = 1;
  std::string name;
};
struct MeshSets {
  std::string block_name = "hexes";  // the block's name while blocks is empty
  // The element blocks in file order. Empty: one block, id 1, named block_name (a generated mesh,
  // a VTK file); an Exodus file gives each of its blocks, one or several.
  std::vector<ElementBlock> blocks;
  std::vector<NodeSet> node_sets;
  std::vector<SideSet> side_sets;
};

// A per-node integer written beside the mesh for inspection: a point array in .vtk / .vtu, and
// in Exodus a node set of the nodes where it is non-zero. Not read back.
struct NodeField {
  std::string name;
  std::vector<int32_t> values;  // per node
};

struct HexMesh {
  std::vector<double> x, y, z;         // node coordinates
  std::vector<int32_t> hex_nodes;      // 8 local node indices per hex, VTK/Exodus order
  std::vector<int64_t> node_gid;       // global node ids (unique)
  std::vector<int64_t> hex_gid;        // global hex ids (unique)
  std::vector<uint8_t> fixed;          // 1 = the node never moves
  bool has_fixed_array = false;        // the input said which nodes are fixed
  MeshSets sets;                       // blocks, named node/side sets (permuted() keeps the blocks)
  std::vector<int32_t> hex_block;      // each hex's index in sets.blocks; empty: all in the first
  std::vector<NodeField> node_fields;  // output only (permuted() drops them)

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

// The nodes of the flagged hexes (1 per node).
std::vector<uint8_t> nodes_of(const HexMesh& mesh, const std::vector<uint8_t>& hexes);
// Flags every hex around a flagged node (nodes: 1 per node).
void add_hexes_around(const MeshAdjacency& adj, const std::vector<uint8_t>& nodes,
                      std::vector<uint8_t>& hexes);
// Adds one layer to the flagged hexes: every hex that shares a node with one of them.
void add_hex_layer(const HexMesh& mesh, const MeshAdjacency& adj, std::vector<uint8_t>& hexes);

// Nodes on boundary faces (faces that belong to exactly one hex).
std::vector<uint8_t> boundary_nodes(const HexMesh& mesh);

// The mesh's element blocks: sets.blocks, or the one block {1, sets.block_name} when it is empty.
std::vector<ElementBlock> element_blocks(const HexMesh& mesh);
// Hex h's index in element_blocks(mesh).
inline int32_t block_of(const HexMesh& mesh, int32_t h) {
  return mesh.hex_block.empty() ? 0 : mesh.hex_block[size_t(h)];
}
// Throws std::invalid_argument unless hex_block is empty or gives every hex a block of
// element_blocks(mesh), and the block ids are unique.
void check_blocks(const HexMesh& mesh);

// Interface nodes of a mesh of several blocks: 1 for a node used by hexes of two or more blocks.
// All 0 for a mesh of one block.
std::vector<uint8_t> block_interface_nodes(const HexMesh& mesh);

// Fills the global ids with 0..n-1 where they are missing and checks that they are unique; throws
// std::runtime_error naming the duplicate otherwise.
void ensure_global_ids(HexMesh& mesh);

// Reorders nodes and hexes by the given permutations (new index -> old index), keeping global ids
// and blocks: the same mesh stored as a decomposition might store it.
HexMesh permuted(const HexMesh& mesh, const std::vector<int32_t>& node_order,
                 const std::vector<int32_t>& hex_order);

}  // namespace hexsmooth
