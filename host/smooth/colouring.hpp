#pragma once

#include <cstdint>
#include <vector>

#include "mesh/hex_mesh.hpp"

namespace hexsmooth {

// Colours the free nodes so that no two nodes of one hex share a colour. Greedy in the order of a
// hash of the global id (what Jones-Plassmann with hashed priorities computes in parallel), so the
// colouring depends only on topology and global ids, never on storage order or decomposition.
// Returns the nodes of each colour, in local index order.
std::vector<std::vector<int32_t>> colour_free_nodes(const HexMesh& mesh, const MeshAdjacency& adj);

// All free nodes as one set: the single Jacobi pass of the paper.
std::vector<std::vector<int32_t>> single_free_set(const HexMesh& mesh);

// Deterministic 64-bit mix of a global id (splitmix64): the colouring priority.
uint64_t hash_global_id(int64_t gid);

}  // namespace hexsmooth
