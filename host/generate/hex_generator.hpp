#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "generate/overlay_grid.hpp"
#include "mesh/boundary_model.hpp"
#include "mesh/hex_mesh.hpp"

namespace hexsmooth {

// What a node lies on (the paper's G^0..G^3).
enum class NodeKind : uint8_t { kVolume = 0, kSurface = 1, kCurve = 2, kVertex = 3 };

struct GeneratedMesh {
  HexMesh mesh;                 // grid hexes then pillow hexes; outer pillow nodes fixed
  std::vector<NodeKind> kind;   // per node
  std::vector<int32_t> entity;  // surface id, curve id or vertex id (-1 for volume nodes)
  std::vector<int32_t> near_surface;  // per surface node kept near a curve: its other surface
  std::vector<std::array<int, 2>> curves;    // curve id -> its two surfaces
  std::vector<std::array<int, 3>> vertices;  // vertex id -> its three surfaces
  std::vector<int32_t> boundary_hex;         // per boundary face: its pillow hex
  std::vector<int32_t> boundary_surface;     // per boundary face: its surface id
  GridSize grid;
  int64_t kept_cells = 0;  // in the whole grid
  int manifold_fixes = 0;
  int64_t non_manifold = 0;  // an image's configurations that stay non-manifold
  int projection_fallbacks = 0;  // curve/vertex nodes that had to be projected as less
};

// The geometry model for geometry-aware smoothing (kinds and surfaces per node) of a generated
// mesh; fixes its vertex nodes (or, with fix_boundary, every boundary node) in the mesh.
BoundaryModel boundary_model(const Geometry& g, GeneratedMesh& gen, bool fix_boundary);

// One rank's share of a generation spread over ranks: it builds the hexes of `region` (its block
// of cells with a halo around it) and speaks for the nodes and faces of `owned` (its block) in
// the few decisions that need the whole boundary, which go through comm.
struct GenerationPart {
  CellBox region, owned;
  Communicator* comm = &one_rank();
};

// Overlay grid -> kept cells -> manifold repair -> hexes -> one pillow layer along the whole
// boundary -> classification and the boundary-wide decisions -> outer nodes projected onto their
// surface, curve or vertex -> numbering -> sets: the stages of generate/stages.hpp, in that order
// (docs/mesh-generation.md). Throws InputError for an empty volume.
// With a part, only the part's region is built; every node and hex of it at least one cell
// inside the region's edge is the same, bit for bit and by global id, as in the whole mesh.
GeneratedMesh generate_hex_mesh(const Geometry& g, const GridSize& size,
                                const GenerationPart* part = nullptr);

}  // namespace hexsmooth
