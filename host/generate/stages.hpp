// The stages of generate_hex_mesh after the overlay grid (overlay_grid.hpp: size_grid, kept_cells,
// repair_manifold), in the order it runs them (docs/mesh-generation.md, "Steps"). Each is a
// function of explicit inputs with its result in a struct (or a mesh it is given to fill), so that
// a test can run one alone:
//   build_grid_hexes             grid nodes (global-id order) and hexes of the kept cells, and
//                                the boundary faces
//   add_pillow_layer             an outer copy of each boundary node, a hex on each boundary face
//   classify_boundary            each face's surface; each outer node's surfaces and level
//   keep_one_node_per_vertex, keep_one_node_per_curve_point, unwrap_quads_around_curves
//                                boundary-wide decisions: records, gather, decide
//   project_outer_nodes          onto surfaces, curves and vertices, a level lower where that fails
//   number_curves_and_vertices   curve and vertex ids (gathered) in the order of their surfaces,
//   name_entities                given to the nodes
//   place_outer_nodes, set_pillow_thickness
//   boundary_sets                Exodus side and node sets
// A decision that needs the whole boundary takes records from the nodes and faces this rank speaks
// for, gathers every rank's (GenerationScope::gather) and decides the same on every rank from
// them, ties broken by global id; the decide functions are pure and take the gathered records.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "generate/hex_generator.hpp"
#include "util/byte_pack.hpp"

namespace hexsmooth {

// Outward neighbour offset of each face of hs_hex_faces (a boundary face's gid is 6 x cell + face).
inline constexpr int kFaceDir[6][3] = {{0, 0, -1}, {0, 0, 1}, {0, -1, 0},
                                       {1, 0, 0},  {0, 1, 0}, {-1, 0, 0}};

// Where a generation runs: its grid, the cells it builds (region) and those it speaks for (owned);
// both the whole grid in a run of one process.
struct GenerationScope {
  GridSize size;
  CellBox region, owned;
  Communicator* comm = &one_rank();  // the ranks that share the generation

  static GenerationScope of(const GridSize& size, const GenerationPart* part);
  // Every rank's bytes in rank order (ours alone on one rank).
  std::vector<char> gather(BytePacker& mine) const;
};

// Every rank's records (Record::put / Record::get), in rank order.
template <class Record>
std::vector<Record> gather_records(const GenerationScope& scope, const std::vector<Record>& mine) {
  BytePacker out;
  for (const Record& r : mine) r.put(out);
  const std::vector<char> all = scope.gather(out);
  std::vector<Record> records;
  for (ByteUnpacker in(all); !in.done();) records.push_back(Record::get(in));
  return records;
}

// ---- Grid hexes --------------------------------------------------------------------------------

// The faces of kept cells whose neighbour is not kept, as hs_hex_faces lists them (right-hand
// normal out of the volume), in cell order.
struct BoundaryFaces {
  std::vector<std::array<int32_t, 4>> nodes;  // grid nodes
  std::vector<int64_t> gid;                   // 6 x cell + face
  std::vector<uint8_t> owned;                 // its cell is in the owned block
  std::vector<int32_t> material;              // its cell's material slot
  // The neighbour's: a material slot, or (< 0) not kept: OverlayGrid::material's kVoid or
  // kOutside for an image, -1 for a part (-2 beyond the grid for either).
  std::vector<int32_t> beyond;
  size_t size() const { return nodes.size(); }
};

struct GridHexes {
  HexMesh mesh;  // a node per grid point used by kept cells of the region and material around it
                 // (global id = slot x grid points + point index, in that order) and the kept
                 // cells' hexes (VTK order, hex id = cell index)
  std::vector<std::array<int, 3>> ijk;  // per node: its grid point
  BoundaryFaces faces;                  // between cells of two materials: one from each side
  int slots = 1;                        // materials
  std::vector<int32_t> hex_material;    // per hex: its material slot (an image's; else empty)
};

// With several materials (an image's), a grid point where they meet has a node for each, so that
// each material's cells get their own pillow layer on the interface.
GridHexes build_grid_hexes(const OverlayGrid& grid, const CellBox& region, const CellBox& owned,
                           int slots = 1);

// ---- Pillow layer ------------------------------------------------------------------------------

struct PillowLayer {
  int32_t grid_nodes = 0;             // nodes [0, grid_nodes) are grid nodes, the rest outer copies
  std::vector<int32_t> outer;         // per grid node: its point's outer copy, -1 off the boundary
  std::vector<uint8_t> speaks;        // per outer copy n, at n - grid_nodes: its point is owned
  std::vector<int32_t> boundary_hex;  // per boundary face: its pillow hex

  bool speaks_for(int32_t n) const { return speaks[size_t(n - grid_nodes)] != 0; }
};

// Appends to mesh (the grid hexes') an outer copy of each grid point with boundary nodes, in grid
// order (so every node stays in global-id order; id = slots x point count + the point's index),
// shared by the nodes of every material there, and a hex on each boundary face, the face at its
// bottom and the copies on top (id = cell count + the face's gid): an interface between two
// materials gets a hex on each side. The copies are fixed, every other node free.
PillowLayer add_pillow_layer(const GridSize& s, const CellBox& owned, int slots,
                             const std::vector<std::array<int, 3>>& ijk, const BoundaryFaces& faces,
                             HexMesh& mesh);

// Pillow thickness: each inner node (an old boundary grid node) goes half a cell below its outer
// copy, against the mean outward normal of its grid faces; left at its grid position it would
// coincide with its copy wherever the surface runs along a grid plane (zero-length edges). With
// thin_layers (an image's materials, pillowed on both sides), a third of a cell where the
// material is one cell thick there, so that its two layers do not meet.
void set_pillow_thickness(const GridSize& s, bool thin_layers, const BoundaryFaces& faces,
                          const PillowLayer& pillow, HexMesh& mesh);

// ---- Classification ----------------------------------------------------------------------------

using SurfaceCounts = std::map<int, int>;  // surface id -> boundary faces of it around a node

struct Classification {
  std::vector<int32_t> face_surface;  // per boundary face: the surface active at its centre
  std::vector<SurfaceCounts> around;  // per node (empty for grid nodes)
  std::vector<int> level;             // per node: 3 vertex, 2 curve, 1 surface; 0 for grid nodes
  // Per node: for an image's node taken off a curve, the curve's other surface (it stays near the
  // curve, HS_NEAR_CURVE_BOUND); -1 otherwise.
  std::vector<int32_t> near_surface;
};

// Each face's surface (the active one at its centre projected onto the geometry), and each outer
// node's surfaces and level: min(3, how many surfaces its faces have).
Classification classify_boundary(const Geometry& g, double h, const HexMesh& mesh,
                                 const BoundaryFaces& faces, const PillowLayer& pillow);

// The surfaces around a node as (-faces, surface), most faces first (ties: lower id).
std::vector<std::pair<int, int>> ranked_surfaces(const SurfaceCounts& around);

// ---- Projection (kernels/common/boundary_ops.h with generation's rule) --------------------------

// Newton on phi onto the volume's boundary (60 steps, to within 1e-12 h).
void project_onto_boundary(const Geometry& g, double h, double p[3]);
// Gauss-Newton onto m (1..3) face functions at once; false when it does not converge.
bool project_onto_faces(const Geometry& g, double h, const int* ids, int m, double p[3]);

// Projects p0 (an outer node's grid position) onto its `level` best surfaces (ids: their ids,
// sorted): level 1 onto the main surface's face function, or by Newton on phi where that lands off
// the boundary (ids[0]: the surface active there); 2 onto a curve, 3 onto a vertex. False where
// that fails: no convergence, a jump of more than two cells, or off the volume's boundary.
bool project_node(const Geometry& g, double h, const SurfaceCounts& around, const double p0[3],
                  int level, double p[3], int ids[3]);

// What the decisions and the projection read of this rank's part of the boundary.
struct BoundaryView {
  const Geometry& g;
  double h;
  const HexMesh& mesh;  // outer copies still at their grid points
  const BoundaryFaces& faces;
  const PillowLayer& pillow;
};

struct ProjectedNodes {
  std::vector<std::array<double, 3>> placed;   // per node: where an outer copy goes
  std::vector<NodeKind> kind;                  // per node (volume for grid nodes)
  std::vector<std::array<int, 3>> entity_key;  // surfaces of its entity: {a, -1, -1} surface,
                                               // {a, b, -1} curve, {a, b, c} vertex
  std::vector<int32_t> near_surface;           // per node: Classification's, for surface nodes
  int fallbacks = 0;                           // nodes projected a level lower than decided
};

// Each outer node at its level, falling back one level at a time where the projection fails.
ProjectedNodes project_outer_nodes(const BoundaryView& b, const Classification& c);

// ---- Boundary-wide decisions -------------------------------------------------------------------

// Two outer nodes closer than a quarter cell would make a collapsed hex: the one crowding rule of
// the decisions below.
inline bool within_quarter_cell(const double a[3], const double b[3], double h) {
  const double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  return d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < 0.0625 * h * h;
}

// One node per geometric vertex: an outer node of level 3 that this rank speaks for and that
// reaches its vertex.
struct VertexCandidate {
  std::array<int, 3> surfaces;
  double dist2;  // squared distance to the vertex
  int64_t gid;
  std::array<double, 3> point;  // the vertex
  void put(BytePacker& out) const;
  static VertexCandidate get(ByteUnpacker& in);
};
using NearestToVertex = std::map<std::array<int, 3>, std::pair<double, int64_t>>;  // (dist2, gid)

std::vector<VertexCandidate> vertex_candidates(const BoundaryView& b, const Classification& c);
// Per vertex, the nearest candidate (ties: lower gid). Where several surface triples meet at one
// point (a vertex of four or more surfaces, common on STL parts), their winners would land on one
// point: nearest first, a winner within a quarter cell of a kept one's vertex loses its vertex.
NearestToVertex nearest_to_each_vertex(const std::vector<VertexCandidate>& all, double h);
// Where several nodes touch the same three surfaces, the nearest keeps the vertex and the others
// become curve nodes (else they would all land on one point). Returns the kept vertices' points
// (every rank's).
std::vector<std::array<double, 3>> keep_one_node_per_vertex(const GenerationScope& scope,
                                                            const BoundaryView& b,
                                                            Classification& c);

// One node per curve point: an outer node of level 2 that this rank speaks for and that reaches
// its curve.
struct CurveCandidate {
  std::array<int, 2> surfaces;
  double dist2;  // squared distance to its curve point
  int64_t gid;
  std::array<double, 3> point;
  void put(BytePacker& out) const;
  static CurveCandidate get(ByteUnpacker& in);
};

std::vector<CurveCandidate> curve_candidates(const BoundaryView& b, const Classification& c);
// Per curve, nearest first (ties: lower gid), a candidate keeps the curve only where no kept one
// and no vertex node (`vertices`: where they go) landed within a quarter cell; returns the gids of
// the others. (A node past a curve's end projects onto the end, the vertex: STL polylines.)
std::set<int64_t> crowded_curve_nodes(const std::vector<CurveCandidate>& all,
                                      const std::vector<std::array<double, 3>>& vertices,
                                      double h);
// Staircase nodes stacked across a curve would land on one curve point: the crowded ones become
// surface nodes. Returns how many of this rank's nodes did.
// `vertices`: keep_one_node_per_vertex's points.
int keep_one_node_per_curve_point(const GenerationScope& scope, const BoundaryView& b,
                                  const std::vector<std::array<double, 3>>& vertices,
                                  Classification& c);

// A boundary quad with a curve node, as its outer nodes' gids, levels and main surface pairs.
struct QuadCorner {
  int64_t gid;
  int level;
  std::array<int, 2> curve;  // its two main surfaces, sorted ({-1, -1} below level 2)
};
struct CurveQuad {
  int64_t face_gid;
  int32_t surface;                    // the face's
  std::array<QuadCorner, 4> corners;  // in the face's order
  void put(BytePacker& out) const;
  static CurveQuad get(ByteUnpacker& in);
};

std::vector<CurveQuad> quads_with_curve_nodes(const BoundaryView& b, const Classification& c);
// Quads in face gid order until nothing changes: a curve node whose two quad neighbours are on its
// curve (or vertices) becomes a surface node. Returns every corner's level (by gid) after that,
// and for the nodes that became surface nodes the surface of the quad that made them.
struct Unwrapped {
  std::map<int64_t, int> level;
  std::map<int64_t, int32_t> surface;
};
Unwrapped unwrap_quads(const std::vector<CurveQuad>& all);
// A boundary quad must not wrap around a curve: with three of its nodes on one curve it would
// fold across the edge once projected. Returns how many of this rank's nodes changed level. On an
// image the node becomes a node of that quad's surface (an interface's main surface by count would
// put it back on the curve, where an interface meets the box or two others).
int unwrap_quads_around_curves(const GenerationScope& scope, const BoundaryView& b,
                               Classification& c);

// Where an outer node landed, for spread_stacked_surface_nodes: curve and vertex nodes first
// (rank 0), then surface nodes (rank 1), nearest to their grid point first, ties by gid.
struct PlacedNode {
  int32_t rank;
  double dist2;
  int64_t gid;
  std::array<double, 3> point;
  void put(BytePacker& out) const;
  static PlacedNode get(ByteUnpacker& in);
};
// The gids of the surface nodes that landed within a quarter cell of a node before them.
std::set<int64_t> stacked_surface_nodes(std::vector<PlacedNode> all, double h);
// Staircase nodes stacked across a face (two grid layers' outer nodes with one main surface) land
// on one point of it, and a surface node past a triangle patch's edge lands on that edge's curve
// node: such a surface node goes onto the next of its surfaces (by face count) where that lands
// within two cells, else it stays. Not for images. Returns how many of this rank's nodes moved.
int spread_stacked_surface_nodes(const GenerationScope& scope, const BoundaryView& b,
                                 const Classification& c, ProjectedNodes& projected);

// ---- Numbering ---------------------------------------------------------------------------------

// A curve or vertex node's entity as three surfaces ({a, b, -1} for a curve).
struct EntityKey {
  std::array<int, 3> surfaces;
  void put(BytePacker& out) const { out.put(surfaces); }
  static EntityKey get(ByteUnpacker& in) { return {in.get<std::array<int, 3>>()}; }
};
struct EntityNumbering {
  std::map<std::array<int, 2>, int> curve_ids;   // two surfaces -> curve id
  std::map<std::array<int, 3>, int> vertex_ids;  // three surfaces -> vertex id
};

// Curve ids 0..n-1 and vertex ids 0..m-1 in the order of their surface ids.
EntityNumbering number_entities(const std::vector<EntityKey>& all);
// The same from every rank's curve and vertex nodes.
EntityNumbering number_curves_and_vertices(const GenerationScope& scope, const PillowLayer& pillow,
                                           const ProjectedNodes& p);
// Fills gen's kind, entity, curves and vertices. A node whose curve or vertex no rank found (on
// the region's edge, never used) stays a surface node of its main surface.
void name_entities(const EntityNumbering& ids, const PillowLayer& pillow, const ProjectedNodes& p,
                   GeneratedMesh& gen);
// Moves the outer copies to their projected positions.
void place_outer_nodes(const PillowLayer& pillow, const ProjectedNodes& p, HexMesh& mesh);

// ---- Sets --------------------------------------------------------------------------------------

// Exodus sets of a generated mesh (block "volume"): a side set (pillow hexes' outer sides) and a
// node set per surface that a face of the whole boundary has (gathered through comm), and a node
// set per curve: its curve nodes and the vertex nodes at its ends.
MeshSets boundary_sets(const Geometry& g, Communicator& comm, const BoundaryFaces& faces,
                       const PillowLayer& pillow, const GeneratedMesh& gen);

}  // namespace hexsmooth
