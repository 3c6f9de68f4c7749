// host/parallel: distributed smoothing. A rank keeps the hexes it owns plus two layers of ghost
// hexes (what the per-node operations and the targeted set read), updates only the nodes it
// owns, and receives its ghost nodes from their owners after every sub-pass. Every choice that
// shapes the result (neighbour order, colouring, reductions) depends on global ids only, so any
// rank count gives the same bits.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/hex_mesh.hpp"

namespace hexsmooth {

// METIS k-way partition of the hexes' face-neighbour graph: the part of each hex.
std::vector<int32_t> partition_hexes_metis(const HexMesh& mesh, int parts);

// Blocks of the overlay grid's cell index space, pi x pj x pk of them, for a generated mesh (hex
// global ids are cell indices; a pillow hex belongs to the cell its face came from).
std::vector<int32_t> partition_hexes_grid(const HexMesh& mesh, int nx, int ny, int nz, int pi,
                                          int pj, int pk);

// Three factors of `ranks`, as even as possible (for the grid decomposition by default).
void grid_factors(int ranks, int& pi, int& pj, int& pk);

struct LocalPart {
  HexMesh mesh;  // owned hexes, the hexes around owned nodes, one more layer; global ids kept
  std::vector<int32_t> global_node;              // local node -> node of the whole mesh
  std::vector<int32_t> global_hex;               // local hex -> hex of the whole mesh
  std::vector<int32_t> hex_part;                 // local hex -> the rank that owns it
  std::vector<uint8_t> owned_node;               // this rank updates it
  std::vector<uint8_t> owned_hex;                // this rank counts it in quality reductions
  std::vector<int> neighbours;                   // ranks this one exchanges with
  std::vector<std::vector<int32_t>> send, recv;  // local nodes, per neighbour, in global-id order
};

// A node belongs to the lowest part among its hexes.
std::vector<int32_t> node_owners(const HexMesh& mesh, const std::vector<int32_t>& hex_part);

LocalPart build_local_part(const HexMesh& mesh, const MeshAdjacency& adj,
                           const std::vector<int32_t>& hex_part, int rank, int ranks);

}  // namespace hexsmooth
