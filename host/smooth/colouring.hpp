#pragma once

#include <cstdint>
#include <vector>

#include "mesh/hex_mesh.hpp"
#include "parallel/ghost_exchange.hpp"

namespace hexsmooth {

// Colours the free nodes so that no two nodes of one hex share a colour. Greedy in the order of a
// hash of the global id (what Jones-Plassmann with hashed priorities computes in parallel), so the
// colouring depends only on topology and global ids, never on storage order or decomposition.
// Returns the nodes of each colour, in local index order.
std::vector<std::vector<int32_t>> colour_free_nodes(const HexMesh& mesh, const MeshAdjacency& adj);

// The same colouring across the ranks of a distributed run, for the nodes this rank owns (the
// local mesh holds every hex around them): Jones-Plassmann, in rounds. In each round every owned
// free node whose higher-priority free neighbours all have a colour takes the smallest colour
// they leave; then the ghosts' colours are exchanged (as ints). Every rank gets every colour
// (some empty).
std::vector<std::vector<int32_t>> colour_in_rounds(const HexMesh& mesh, const MeshAdjacency& adj,
                                                   const std::vector<uint8_t>& owned_node,
                                                   GhostExchange& exchange);
// colour_in_rounds, or on one rank (where the rounds give the greedy colouring) the greedy one.
std::vector<std::vector<int32_t>> colour_free_nodes(const HexMesh& mesh, const MeshAdjacency& adj,
                                                    const std::vector<uint8_t>& owned_node,
                                                    GhostExchange& exchange);

// All free nodes (of those owned, where owned is given) as one set: the single Jacobi pass of
// the paper.
std::vector<std::vector<int32_t>> single_free_set(const HexMesh& mesh,
                                                  const std::vector<uint8_t>* owned = nullptr);

// Deterministic 64-bit mix of a global id (splitmix64): the colouring priority.
uint64_t hash_global_id(int64_t gid);

}  // namespace hexsmooth
