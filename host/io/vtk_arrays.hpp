// The arrays a VTK unstructured grid carries, whatever its file format (legacy or XML), and the
// one place that turns them into a HexMesh: hexahedra only, node indices in range, finite
// coordinates, the optional `fixed` and `GLOBAL_ID` arrays.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"

namespace hexsmooth {

struct VtkArrays {
  std::vector<double> points;    // 3 per point
  std::vector<int64_t> offsets;  // CSR over connectivity: cells + 1 entries, from 0
  std::vector<int64_t> connectivity;
  std::vector<int64_t> types;                // VTK cell type per cell
  std::vector<double> fixed;                 // per point, optional
  std::vector<int64_t> point_gid, cell_gid;  // optional
  std::vector<int64_t> block_id;             // per cell, optional: the Exodus block ids
};

// Throws InputError naming path (and the point, cell or array) on anything a hex mesh cannot be.
HexMesh hex_mesh_from_vtk(const VtkArrays& a, const std::string& path);

// The element blocks of a `block_id` cell array (what hexsmooth writes for a mesh of several
// blocks): blocks in increasing id order, each hex's block. Ids must be integers from 1 to
// 2^31 - 1 (Exodus ids); returns what is wrong otherwise (the caller names file and line), or "".
std::string assign_blocks(HexMesh& mesh, const std::vector<int64_t>& block_id);

// A short name of a VTK cell type for messages ("tetra", "quad", ...).
const char* vtk_cell_name(int64_t type);

}  // namespace hexsmooth
