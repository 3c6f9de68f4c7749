#pragma once

#include <cstdint>

#include "mesh/hex_mesh.hpp"

namespace hexsmooth {

// An nx x ny x nz block of unit hexes whose interior nodes are moved by up to `amplitude` (in
// edge lengths) in each direction, from a portable generator seeded by `seed`: the same mesh on
// every machine. The boundary nodes are fixed. amplitude > 0.5 tangles the block.
HexMesh make_perturbed_grid(int nx, int ny, int nz, double amplitude, uint64_t seed);

}  // namespace hexsmooth
