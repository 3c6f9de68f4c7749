// host/io: reading and writing hex meshes. Legacy VTK (ASCII and binary), VTK XML (.vtu) and
// Exodus II (.exo, .e), in and out; the format follows the file extension. Every writer goes
// through a temporary file in the target folder that is renamed at the end, so an output is never
// left half-written.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"

namespace hexsmooth {

// The file name's extension with its dot (".exo"), or "" when it has none.
std::string extension(const std::string& path);

// Reads a mesh; throws InputError naming the file (and line) on anything malformed.
HexMesh read_mesh(const std::string& path);
HexMesh read_vtk_legacy(const std::string& path);
HexMesh read_vtu(const std::string& path);  // VTK XML: ascii, base64 or appended, zlib or not
HexMesh read_exodus(const std::string& path);
// One rank's piece of a distributed mesh, the Nemesis way (as Sculpt and nem_slice write them):
// the hexes the rank owns and their nodes, with global ids, plus the node communication maps
// that say which nodes each neighbouring rank's piece shares.
struct NemesisMaps {
  int rank = 0, ranks = 1;
  int64_t global_nodes = 0, global_hexes = 0;
  std::vector<int> neighbours;               // ranks whose pieces share nodes with this one
  std::vector<std::vector<int32_t>> shared;  // per neighbour: those nodes, in global-id order
  // Sizes in the whole mesh: of each node set (then of the "fixed" set) and each side set; of
  // each element block (needed when the mesh has several; one block has global_hexes).
  std::vector<int64_t> node_set_sizes, side_set_sizes, block_sizes;
};
// BASE.P.R with R zero-padded to the width of P (the Nemesis file naming).
std::string piece_path(const std::string& base, int ranks, int rank);
// Writes straight to path (write_mesh and write_exodus_piece wrap it in the temporary-file
// rename); with maps, the file is a Nemesis piece.
void write_exodus(const std::string& path, const HexMesh& mesh, const NemesisMaps* maps = nullptr);
// Writes the piece through a temporary file and a rename. With all_written (given whether this
// piece was written, says whether every rank's was), the rename happens only when all were, so a
// failing rank leaves no piece of this run and no temporary file; returns whether it renamed.
bool write_exodus_piece(const std::string& path, const HexMesh& piece, const NemesisMaps& maps,
                        const std::function<bool(bool)>& all_written = {});
// Reads a piece; maps gets the rank, rank count, global sizes and communication maps.
HexMesh read_exodus_piece(const std::string& path, NemesisMaps& maps);

// Throws InputError unless the extension names a format we write (.vtk, .vtu, .exo, .e) and the
// folder accepts a new file. Called before any long work so that a bad path fails fast.
void check_output_path(const std::string& path);

// Writes mesh with the per-hex scaled Jacobian as cell data (empty: not written).
void write_mesh(const std::string& path, const HexMesh& mesh, const std::vector<double>& hex_js);

}  // namespace hexsmooth
