// One rank's piece of the distributed mesh for `--per-rank` output: the hexes it owns, their nodes
// (smoothed coordinates), the named sets cut down to them, and the Nemesis communication maps.
#pragma once

#include "io/mesh_io.hpp"
#include "parallel/local_part.hpp"
#include "util/byte_pack.hpp"

namespace hexsmooth {

// `mesh` is the mesh the local part was cut from (its sets are cut down), `local` the smoothed
// local part. Every piece lists every block and set name (some empty), so that merged pieces keep
// the order. maps.node_set_sizes / side_set_sizes / block_sizes get this rank's share (owned
// nodes and hexes only), to be summed.
HexMesh rank_piece(const HexMesh& mesh, const LocalPart& lp, const HexMesh& local,
                   NemesisMaps& maps);

// A piece and its maps as bytes, to send to another rank, and back.
void pack_piece(BytePacker& out, const HexMesh& piece, const NemesisMaps& maps);
HexMesh unpack_piece(const std::vector<char>& bytes, NemesisMaps& maps);

}  // namespace hexsmooth
