// One descriptor per benchmarked kernel pass: the fewest bytes it must move between memory and the
// processor (each array element read or written once), the yardstick for its effective GB/s.
#pragma once

#include <cstdint>

#include "mesh/hex_mesh.hpp"

namespace hexsmooth::bench {

struct PassSize {
  int64_t items = 0;  // nodes or hexes the pass works on
  double bytes = 0;   // fewest bytes it must move
};

// Laplacian pass over all `nodes` free nodes (one launch; the buffers then swap): per node its set
// index, its CSR offset and neighbour list, its old position and edge scale read, its new position
// written.
inline PassSize laplace_pass(const MeshAdjacency& adj, int64_t nodes) {
  const double mean_degree = double(adj.nn_nodes.size()) / double(adj.nn_offsets.size() - 1);
  return {nodes, nodes * (4 + 4 + 4 * mean_degree + 24 + 8 + 24)};
}

// Gradient + line-search pass over all `nodes` free nodes (two launches; the buffers then swap):
// per node its set index (twice), the CSR of its hexes (their 8 node indices and corner index),
// its coordinates read, alpha and target (twice), the slot data written and read back (f0, neg0,
// dir, has_dir), its new position written.
inline PassSize optimize_pass(const HexMesh& mesh, const MeshAdjacency& adj, int64_t nodes) {
  const double hexes_per_node = double(adj.nh_hexes.size()) / double(mesh.num_nodes());
  const double per_node =
      2 * 4 + 4 + hexes_per_node * (4 + 1 + 32) + 24 + 2 * 16 + 2 * (8 + 4 + 24 + 1) + 24;
  return {nodes, nodes * per_node};
}

// Quality pass: per hex its 8 node indices and (once per node) the coordinates; Js written.
inline PassSize quality_pass(const HexMesh& mesh) {
  return {mesh.num_hexes(), mesh.num_hexes() * (32.0 + 8.0) + mesh.num_nodes() * 24.0};
}

}  // namespace hexsmooth::bench
