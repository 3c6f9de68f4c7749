// host/parallel: generation spread over ranks. With grid blocks each rank generates its block of
// the overlay grid and a halo around it; with METIS every rank generates the whole mesh (METIS
// needs the whole hex graph). On one rank either is the whole grid, in one part.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "generate/hex_generator.hpp"
#include "parallel/communicator.hpp"

namespace hexsmooth {

struct RankGeneration {
  GeneratedMesh gen;              // this rank's region of the mesh
  std::vector<int32_t> hex_part;  // the rank of each of its hexes
  std::string decomposition;      // in the summary's words
};

// decomp: "grid" or "metis" (else InputError); procs: grid blocks per axis (0: from the rank
// count).
RankGeneration generate_on_ranks(const Geometry& g, const GridSize& size, const std::string& decomp,
                                 const int procs[3], Communicator& comm);

// Grid blocks, p[0] x p[1] x p[2] of them (0: the most even factors of the rank count, the most
// blocks along the axis with the most cells, so that the interfaces stay small).
void grid_blocks(int ranks, const GridSize& s, const int procs[3], int p[3]);

// Cells of generation halo around a rank's block (HEXSMOOTH_GEN_HALO overrides the 6).
int generation_halo();

}  // namespace hexsmooth
