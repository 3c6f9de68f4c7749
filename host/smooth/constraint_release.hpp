// Constraint release: where the optimization cannot untangle the mesh with every boundary node on
// its geometric entity, the nodes of the hexes still inverted give that entity up one level at a
// time, and the optimization runs again (docs/geometry-smoothing.md). What was released is
// reported: how many nodes left their entity and how far, in cell sizes.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "mesh/boundary_model.hpp"
#include "mesh/hex_mesh.hpp"

namespace hexsmooth {

// Per node, how far its constraint was released.
enum ReleaseLevel : uint8_t {
  kNotReleased = 0,
  kToSurface = 1,  // a curve node became a surface node
  kToVolume = 2,   // a boundary node moves as a volume node, within half a cell of its surface
};

// Rounds after the first optimization; each releases more than the one before. Rounds 4 and 5 (two
// and three layers) met the bar on 9 more of 200 random parts than three rounds did, eight
// rounds on 1 more than five (bench/sweep/FINDINGS.md).
constexpr int kReleaseRounds = 5;

// The nodes whose constraint round `round` releases (1 per node): the nodes of the hexes below
// the untangling margin (inverted or crushed), and from round 2 on those of round - 1 layers of
// hexes around them too. `share` gives ghosts their owners' flags (a distributed run; empty:
// one rank): after the first flags and after each layer, so an owned node sees as many layers as
// on one rank, however far the bad hexes are beyond the ghost layer.
using ShareFlags = std::function<void(std::vector<uint8_t>&)>;
std::vector<uint8_t> nodes_to_release(const HexMesh& mesh, const MeshAdjacency& adj,
                                      const std::vector<double>& hex_js, int round,
                                      const ShareFlags& share);

// Applies a round to the flagged nodes in `model`: round 0 turns curve nodes into surface nodes,
// later rounds free surface and curve nodes (HS_KIND_FREED: they move as volume nodes, within
// HS_FREED_BOUND of their length scale from their surface). Only where the model lets go
// (model.releasable) and never a fixed node: vertices stay (the colour sets hold free nodes
// only). `level` (per node) records the highest release. Returns how many nodes changed among those
// counted (count: 1 per node; empty: all).
int64_t apply_release(const std::vector<uint8_t>& flags, int round, const HexMesh& mesh,
                      BoundaryModel& model, std::vector<uint8_t>& level,
                      const std::vector<uint8_t>& count);

// One pass that returns released nodes towards the curve or surface they were on (`original`),
// where the mesh allows: colour by colour (`colours`: no two nodes of a hex share one, so each
// node's check sees the positions its neighbours have after the colours before it), each
// released node counted (count: 1 per node; empty: all) steps towards its projection there, the
// whole way or a half, a quarter or an eighth of it (a curve node released to its surface: the
// whole way only), the longest step that keeps each hex around it at least min(its Js before,
// floor); a node whose projection does not converge stays. So no hex gets worse below the floor and
// none inverts. A node that gets the whole way is back on its entity: its level becomes
// kNotReleased. `share` gives ghosts their owners' coordinates after each colour (empty: one rank).
// Returns how many counted nodes moved.
using ShareCoordinates = std::function<void(HexMesh&)>;
int64_t return_released_nodes(HexMesh& mesh, const MeshAdjacency& adj,
                              const std::vector<std::vector<int32_t>>& colours,
                              const BoundaryModel& original, std::vector<uint8_t>& level,
                              double floor, const std::vector<uint8_t>& count,
                              const ShareCoordinates& share);

// The largest distance of a surface or curve node from the curve or surface it was on
// (`original`: the model before any release), over the nodes counted (count: 1 per node; empty:
// all) that were released (`released`) or kept their entity (not), in units of the model's cell
// size. For the nodes that kept theirs it says how well relaxation holds them on the geometry.
// A node whose projection onto its entity does not converge (such as an image's node where a
// field is flat) is not measured: counted in *unmeasured where given.
double largest_entity_distance(const HexMesh& mesh, const BoundaryModel& original,
                               const std::vector<uint8_t>& level, bool released,
                               const std::vector<uint8_t>& count, int64_t* unmeasured = nullptr);

}  // namespace hexsmooth
