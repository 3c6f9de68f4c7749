// host/io: reading and writing hex meshes. Legacy VTK (ASCII and binary) and Exodus II (.exo, .e)
// in; legacy VTK, VTK XML (.vtu) and Exodus II out; the format follows the file extension. Every
// writer goes through a temporary file in the target folder that is renamed at the end, so an
// output is never left half-written.
#pragma once

#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"

namespace hexsmooth {

// Reads a mesh; throws InputError naming the file (and line) on anything malformed.
HexMesh read_mesh(const std::string& path);
HexMesh read_vtk_legacy(const std::string& path);
HexMesh read_exodus(const std::string& path);
// Writes straight to path (write_mesh wraps it in the temporary-file rename).
void write_exodus(const std::string& path, const HexMesh& mesh);

// Throws InputError unless the extension names a format we write (.vtk, .vtu) and the folder
// accepts a new file. Called before any long work so that a bad path fails fast.
void check_output_path(const std::string& path);

// Writes mesh with the per-hex scaled Jacobian as cell data (empty: not written).
void write_mesh(const std::string& path, const HexMesh& mesh, const std::vector<double>& hex_js);

}  // namespace hexsmooth
