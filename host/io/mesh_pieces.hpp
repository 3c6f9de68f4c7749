// host/io: a distributed mesh written as one Exodus piece per rank (BASE.P.R, Nemesis maps), and
// putting the pieces back together into the one mesh they came from.
#pragma once

#include <string>
#include <vector>

#include "io/mesh_io.hpp"
#include "mesh/hex_mesh.hpp"

namespace hexsmooth {

// The files BASE.P.0 .. BASE.P.(P-1) beside BASE; throws InputError when there are none, when
// several rank counts are present, or when one of the P files is missing.
std::vector<std::string> find_pieces(const std::string& base);

// Reads the pieces and merges them by global id: nodes and hexes in global-id order, element
// blocks by id, sets by name. Throws InputError naming the file when a piece disagrees with the
// others (rank count, global sizes, a shared node's coordinates, communication maps that do not
// match, a block's name) or when the pieces do not make the whole mesh.
HexMesh merge_pieces(const std::vector<std::string>& paths);
// The same for pieces in memory (names[p] names piece p in messages).
HexMesh merge_pieces(const std::vector<HexMesh>& pieces, const std::vector<NemesisMaps>& maps,
                     const std::vector<std::string>& names);

}  // namespace hexsmooth
