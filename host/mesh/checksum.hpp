#pragma once

#include <cstdint>
#include <string>

#include "mesh/hex_mesh.hpp"

namespace hexsmooth {

// FNV-1a over the bytes of (x, y, z) of every node in global-id order: equal checksums mean
// bitwise equal coordinates, whatever order the nodes are stored in.
uint64_t coordinate_checksum(const HexMesh& mesh);
std::string checksum_hex(uint64_t value);

}  // namespace hexsmooth
