// Generation one stage at a time (host/generate/stages.hpp, overlay_grid.hpp): each stage run alone
// on an input whose answer is known (hand-made grids, a box whose faces lie on grid planes), the
// boundary-wide decisions on hand-made records, and the whole pipeline's numbering and sets.
#include "generate/stages.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

extern "C" {
#include "common/hex_topology.h"
}

namespace hexsmooth {
namespace {

Geometry spec(const std::string& shape) {
  return parse_geometry(R"({"geometry": )" + shape + "}", "test");
}

// A 2 x 2 x 2 box; at 8 cells (h = 1/4) its faces lie on grid planes.
Geometry aligned_box() { return spec(R"({"box": {"center": [0, 0, 0], "size": [2, 2, 2]}})"); }

Geometry example(const std::string& name) {
  return load_geometry(std::string(HEXSMOOTH_SOURCE_DIR) + "/examples/" + name + ".json");
}

// An n^3 grid of unit cells, the listed cells kept (fraction 64), the others empty (0).
OverlayGrid hand_grid(int n, const std::vector<std::array<int, 3>>& kept) {
  OverlayGrid grid;
  grid.size.nx = grid.size.ny = grid.size.nz = n;
  grid.size.h = 1;
  grid.inside.assign(grid.size.cells(), 0);
  grid.keep.assign(grid.size.cells(), 0);
  for (const auto& c : kept) {
    const int64_t id = grid.size.cell(c[0], c[1], c[2]);
    grid.keep[id] = 1, grid.inside[id] = 64;
  }
  return grid;
}

// The cells of [lo, hi) (per axis).
std::vector<std::array<int, 3>> block(std::array<int, 3> lo, std::array<int, 3> hi) {
  std::vector<std::array<int, 3>> cells;
  for (int k = lo[2]; k < hi[2]; ++k)
    for (int j = lo[1]; j < hi[1]; ++j)
      for (int i = lo[0]; i < hi[0]; ++i) cells.push_back({i, j, k});
  return cells;
}

int64_t kept_count(const OverlayGrid& g) { return std::count(g.keep.begin(), g.keep.end(), 1); }

TEST(KeptCells, AlignedBoxKeepsExactlyItsCellsAndNeedsNoRepair) {
  const Geometry g = aligned_box();
  const GridSize size = size_grid(g, 0, 8);
  ASSERT_EQ(size.nx, 10);
  const OverlayGrid grid = kept_cells(g, size);
  EXPECT_EQ(kept_count(grid), 512);
  for (int k = 0; k < size.nz; ++k)
    for (int j = 0; j < size.ny; ++j)
      for (int i = 0; i < size.nx; ++i) {
        const bool in = i >= 1 && i <= 8 && j >= 1 && j <= 8 && k >= 1 && k <= 8;
        EXPECT_EQ(grid.keep[size.cell(i, j, k)], in) << i << " " << j << " " << k;
        EXPECT_EQ(grid.inside[size.cell(i, j, k)], in ? 64 : 0);
      }
  OverlayGrid repaired = grid;
  repair_manifold(repaired);
  EXPECT_EQ(repaired.manifold_fixes, 0);
  EXPECT_EQ(repaired.keep, grid.keep);
}

TEST(ManifoldRepair, CellsMeetingOnlyAlongAnEdgeGetTheFullerCellBetweenThem) {
  OverlayGrid grid = hand_grid(6, {{2, 2, 2}, {3, 3, 2}});
  grid.inside[grid.size.cell(3, 2, 2)] = 20;  // the fuller of the two empty cells of the edge
  grid.inside[grid.size.cell(2, 3, 2)] = 10;
  repair_manifold(grid);
  EXPECT_EQ(grid.manifold_fixes, 1);
  EXPECT_EQ(kept_count(grid), 3);
  EXPECT_EQ(grid.keep[grid.size.cell(3, 2, 2)], 1);
  EXPECT_EQ(grid.keep[grid.size.cell(2, 3, 2)], 0);
}

TEST(ManifoldRepair, AFragmentOfTheLargestPartGoes) {
  std::vector<std::array<int, 3>> cells = block({1, 1, 1}, {3, 3, 3});
  cells.push_back({4, 4, 4});
  OverlayGrid grid = hand_grid(6, cells);
  repair_manifold(grid);
  EXPECT_EQ(kept_count(grid), 8);
  EXPECT_EQ(grid.keep[grid.size.cell(4, 4, 4)], 0);
  EXPECT_EQ(grid.keep[grid.size.cell(1, 1, 1)], 1);
}

TEST(ManifoldRepair, EverySolidOfSeveralStaysAndFragmentsGo) {
  std::vector<std::array<int, 3>> cells = block({1, 1, 1}, {5, 5, 5});  // 64 cells each
  for (const auto& c : block({7, 7, 7}, {11, 11, 11})) cells.push_back(c);
  cells.push_back({1, 9, 1});  // a fragment
  OverlayGrid grid = hand_grid(12, cells);
  repair_manifold(grid);
  EXPECT_EQ(kept_count(grid), 128);
  EXPECT_EQ(grid.keep[grid.size.cell(1, 9, 1)], 0);
}

TEST(GridHexes, NodesInGlobalIdOrderAndOutwardBoundaryFaces) {
  const OverlayGrid grid = hand_grid(5, block({1, 1, 1}, {4, 3, 2}));  // 3 x 2 x 1 cells
  CellBox owned = CellBox::whole(grid.size);
  owned.hi[0] = 2;  // cells with i < 2
  const GridHexes hexes = build_grid_hexes(grid, CellBox::whole(grid.size), owned);
  const HexMesh& m = hexes.mesh;
  ASSERT_EQ(m.num_nodes(), 4 * 3 * 2);
  ASSERT_EQ(m.num_hexes(), 6);
  ASSERT_EQ(hexes.faces.size(), size_t(2 * (3 * 2 + 3 * 1 + 2 * 1)));
  for (int32_t n = 0; n < m.num_nodes(); ++n) {
    const auto& p = hexes.ijk[n];
    EXPECT_EQ(m.node_gid[n], grid.size.point(p[0], p[1], p[2]));
    if (n > 0) {
      EXPECT_LT(m.node_gid[n - 1], m.node_gid[n]);
    }
    EXPECT_EQ(m.x[n], p[0]);
    EXPECT_EQ(m.y[n], p[1]);
    EXPECT_EQ(m.z[n], p[2]);
  }
  int owned_faces = 0;
  for (size_t b = 0; b < hexes.faces.size(); ++b) {
    const auto& f = hexes.faces.nodes[b];
    const int* dir = kFaceDir[hexes.faces.gid[b] % 6];
    const double u[3] = {m.x[f[1]] - m.x[f[0]], m.y[f[1]] - m.y[f[0]], m.z[f[1]] - m.z[f[0]]};
    const double v[3] = {m.x[f[2]] - m.x[f[0]], m.y[f[2]] - m.y[f[0]], m.z[f[2]] - m.z[f[0]]};
    const double normal[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                              u[0] * v[1] - u[1] * v[0]};
    EXPECT_GT(normal[0] * dir[0] + normal[1] * dir[1] + normal[2] * dir[2], 0) << "face " << b;
    owned_faces += hexes.faces.owned[b];
  }
  EXPECT_EQ(owned_faces, 8);  // cells (1,1,1) and (1,2,1): four boundary faces each
}

// A 3 x 3 x 3 block of cells: 64 grid nodes, 8 of them inside, 54 boundary faces.
struct PillowedBlock {
  OverlayGrid grid = hand_grid(5, block({1, 1, 1}, {4, 4, 4}));
  GridHexes hexes = build_grid_hexes(grid, CellBox::whole(grid.size), CellBox::whole(grid.size));
  PillowLayer pillow =
      add_pillow_layer(grid.size, CellBox::whole(grid.size), 1, hexes.ijk, hexes.faces, hexes.mesh);
};

TEST(PillowLayer, OneHexOnEachBoundaryFaceWithTheCopiesOnTop) {
  const PillowedBlock p;
  const HexMesh& m = p.hexes.mesh;
  const BoundaryFaces& faces = p.hexes.faces;
  ASSERT_EQ(faces.size(), 54u);
  ASSERT_EQ(p.pillow.grid_nodes, 64);
  ASSERT_EQ(m.num_nodes(), 64 + 56);
  ASSERT_EQ(m.num_hexes(), 27 + 54);
  ASSERT_EQ(p.pillow.boundary_hex.size(), faces.size());
  for (size_t b = 0; b < faces.size(); ++b) {
    const int32_t h = p.pillow.boundary_hex[b];
    EXPECT_EQ(h, 27 + int32_t(b));
    EXPECT_EQ(m.hex_gid[h], p.grid.size.cells() + faces.gid[b]);
    for (int a = 0; a < 4; ++a) {
      EXPECT_EQ(m.hex_nodes[8 * h + a], faces.nodes[b][a]);
      EXPECT_EQ(m.hex_nodes[8 * h + 4 + a], p.pillow.outer[faces.nodes[b][a]]);
    }
  }
  // After the layer, the faces on one hex are exactly the pillow hexes' tops, one per hex.
  std::map<std::array<int32_t, 4>, std::vector<int32_t>> hexes_of_face;
  for (int32_t h = 0; h < m.num_hexes(); ++h)
    for (const auto& f : hs_hex_faces) {
      std::array<int32_t, 4> key;
      for (int a = 0; a < 4; ++a) key[a] = m.hex_nodes[8 * h + f[a]];
      std::sort(key.begin(), key.end());
      hexes_of_face[key].push_back(h);
    }
  std::vector<int> on_boundary(m.num_hexes(), 0);
  int boundary = 0;
  for (const auto& [key, hexes] : hexes_of_face) {
    ASSERT_LE(hexes.size(), 2u);
    if (hexes.size() == 1) ++boundary, ++on_boundary[hexes[0]];
  }
  EXPECT_EQ(boundary, 54);
  for (int32_t h = 0; h < m.num_hexes(); ++h) EXPECT_EQ(on_boundary[h], h >= 27 ? 1 : 0);
  // Copies: fixed, id = point count + the grid node's, every node in global-id order.
  for (int32_t n = 0; n < m.num_nodes(); ++n) {
    EXPECT_EQ(m.fixed[n], n >= 64 ? 1 : 0);
    if (n > 0) {
      EXPECT_LT(m.node_gid[n - 1], m.node_gid[n]);
    }
  }
  for (int32_t n = 0; n < 64; ++n) {
    const int32_t o = p.pillow.outer[n];
    if (o < 0) continue;
    EXPECT_EQ(m.node_gid[o], p.grid.size.points() + m.node_gid[n]);
    EXPECT_TRUE(p.pillow.speaks_for(o));
  }
  EXPECT_EQ(std::count(p.pillow.outer.begin(), p.pillow.outer.end(), -1), 8);
}

TEST(PillowLayer, ThicknessPutsInnerNodesHalfACellBelowTheirCopies) {
  PillowedBlock p;
  HexMesh& m = p.hexes.mesh;
  const HexMesh before = m;
  set_pillow_thickness(p.grid.size, false, p.hexes.faces, p.pillow, m);
  for (int32_t n = 0; n < p.pillow.grid_nodes; ++n) {
    const int32_t o = p.pillow.outer[n];
    if (o < 0) {
      EXPECT_EQ(m.x[n], before.x[n]);
      EXPECT_EQ(m.y[n], before.y[n]);
      EXPECT_EQ(m.z[n], before.z[n]);
      continue;
    }
    const double d[3] = {m.x[o] - m.x[n], m.y[o] - m.y[n], m.z[o] - m.z[n]};
    EXPECT_NEAR(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), 0.5, 1e-15);
    // Inwards: towards the block's centre (2.5, 2.5, 2.5) on every axis the node is off it.
    const auto& q = p.hexes.ijk[n];
    for (int a = 0; a < 3; ++a) {
      const double off = q[a] - 2.5;
      if (std::fabs(off) == 1.5) {
        EXPECT_GT(d[a] * off, 0) << "node " << n << " axis " << a;
      }
    }
  }
  for (int32_t n = p.pillow.grid_nodes; n < m.num_nodes(); ++n) EXPECT_EQ(m.x[n], before.x[n]);
}

struct ClassifiedBox {
  Geometry g = aligned_box();
  GridSize size = size_grid(g, 0, 8);
  OverlayGrid grid = build_overlay_grid(g, size);
  GridHexes hexes = build_grid_hexes(grid, CellBox::whole(size), CellBox::whole(size));
  PillowLayer pillow =
      add_pillow_layer(size, CellBox::whole(size), 1, hexes.ijk, hexes.faces, hexes.mesh);
  Classification c = classify_boundary(g, size.h, hexes.mesh, hexes.faces, pillow);
};

TEST(Classification, BoxGives8VertexNodes12CurvesAnd6Surfaces) {
  const ClassifiedBox b;
  std::map<int, int> nodes_at_level;
  for (int32_t n = b.pillow.grid_nodes; n < b.hexes.mesh.num_nodes(); ++n)
    ++nodes_at_level[b.c.level[n]];
  EXPECT_EQ(nodes_at_level[3], 8);
  EXPECT_EQ(nodes_at_level[2], 12 * 7);
  EXPECT_EQ(nodes_at_level[1], 6 * 7 * 7);
  EXPECT_EQ(nodes_at_level.size(), 3u);
  for (int32_t n = 0; n < b.pillow.grid_nodes; ++n) EXPECT_EQ(b.c.level[n], 0);
  // Surface ids -x +x -y +y -z +z; kFaceDir order -z +z -y +x +y -x.
  const int surface_of_dir[6] = {4, 5, 2, 1, 3, 0};
  std::map<int, int> faces_of_surface;
  for (size_t f = 0; f < b.hexes.faces.size(); ++f) {
    EXPECT_EQ(b.c.face_surface[f], surface_of_dir[b.hexes.faces.gid[f] % 6]);
    ++faces_of_surface[b.c.face_surface[f]];
  }
  EXPECT_EQ(faces_of_surface.size(), 6u);
  for (const auto& [s, count] : faces_of_surface) EXPECT_EQ(count, 64) << "surface " << s;
}

TEST(Classification, RankedSurfacesMostFacesFirstTiesToTheLowerId) {
  const auto r = ranked_surfaces({{7, 1}, {2, 3}, {5, 3}, {0, 1}});
  const std::vector<std::pair<int, int>> want = {{-3, 2}, {-3, 5}, {-1, 0}, {-1, 7}};
  EXPECT_EQ(r, want);
}

TEST(Projection, OntoVertexCurveAndSurfaceOfTheBox) {
  const Geometry g = aligned_box();
  const double h = 0.25, tol = 1e-12;
  double p[3];
  int ids[3];
  const double corner[3] = {-1.1, -1.05, -0.9};
  ASSERT_TRUE(project_node(g, h, {{4, 1}, {0, 2}, {2, 1}}, corner, 3, p, ids));
  EXPECT_NEAR(p[0], -1, tol);
  EXPECT_NEAR(p[1], -1, tol);
  EXPECT_NEAR(p[2], -1, tol);
  EXPECT_EQ(ids[0], 0);
  EXPECT_EQ(ids[1], 2);
  EXPECT_EQ(ids[2], 4);
  const double edge[3] = {1.1, 1.05, 0.3};
  ASSERT_TRUE(project_node(g, h, {{3, 1}, {1, 2}}, edge, 2, p, ids));
  EXPECT_NEAR(p[0], 1, tol);
  EXPECT_NEAR(p[1], 1, tol);
  EXPECT_EQ(p[2], 0.3);
  const double top[3] = {0.3, 0.2, 1.1};
  ASSERT_TRUE(project_node(g, h, {{5, 4}}, top, 1, p, ids));
  EXPECT_EQ(p[0], 0.3);
  EXPECT_EQ(p[1], 0.2);
  EXPECT_NEAR(p[2], 1, tol);
  EXPECT_EQ(ids[0], 5);
  // More than two cells away from the vertex: refused.
  const double centre[3] = {0, 0, 0};
  EXPECT_FALSE(project_node(g, h, {{0, 1}, {2, 1}, {4, 1}}, centre, 3, p, ids));
  // Parallel faces (-x and +x) have no common point: J J^T is singular.
  const int parallel[2] = {0, 1};
  double q[3] = {0.5, 0, 0};
  EXPECT_FALSE(project_onto_faces(g, h, parallel, 2, q));
}

// The tolerances are relative to the cell size: the same geometry scaled by 2^k gives the same
// mesh scaled by 2^k, bit for bit.
TEST(Projection, ScalingTheGeometryBy2PowKScalesTheMeshExactly) {
  const std::string tube =
      R"({"difference": [{"cylinder": {"center": [0, 0, 0], "radius": 1, "height": 2}},
                         {"cylinder": {"center": [0, 0, 0], "radius": 0.4, "height": 3}}]})";
  const Geometry g1 = spec(tube);
  const GeneratedMesh a = generate_hex_mesh(g1, size_grid(g1, 0, 12));
  for (int k : {-20, 20}) {
    char scale[40];
    std::snprintf(scale, sizeof scale, "%.17g", std::ldexp(1.0, k));
    std::string scaled = tube;
    scaled.insert(scaled.size() - 1, std::string(R"(, "scale": )") + scale);
    const Geometry gk = spec(scaled);
    const GeneratedMesh b = generate_hex_mesh(gk, size_grid(gk, 0, 12));
    ASSERT_EQ(a.mesh.num_nodes(), b.mesh.num_nodes()) << k;
    EXPECT_EQ(a.kind, b.kind) << k;
    for (int32_t n = 0; n < a.mesh.num_nodes(); ++n) {
      ASSERT_EQ(std::ldexp(a.mesh.x[n], k), b.mesh.x[n]) << "node " << n << ", 2^" << k;
      ASSERT_EQ(std::ldexp(a.mesh.y[n], k), b.mesh.y[n]) << "node " << n << ", 2^" << k;
      ASSERT_EQ(std::ldexp(a.mesh.z[n], k), b.mesh.z[n]) << "node " << n << ", 2^" << k;
    }
  }
}

TEST(Decisions, NearestNodeKeepsTheVertexTiesToTheLowerGid) {
  const std::vector<VertexCandidate> all = {{{0, 2, 4}, 0.5, 40, {0, 0, 0}},
                                            {{0, 2, 4}, 0.25, 41, {0, 0, 0}},
                                            {{0, 2, 4}, 0.25, 12, {0, 0, 0}},
                                            {{1, 2, 4}, 0.75, 7, {1, 0, 0}}};
  const NearestToVertex nearest = nearest_to_each_vertex(all, 1.0);
  ASSERT_EQ(nearest.size(), 2u);
  EXPECT_EQ(nearest.at({0, 2, 4}), std::make_pair(0.25, int64_t(12)));
  EXPECT_EQ(nearest.at({1, 2, 4}), std::make_pair(0.75, int64_t(7)));
}

// Five patches meeting at one point make several surface triples with one vertex: one node keeps
// it (gears.stl at 32 cells had two fixed nodes on one point, a quad folded flat across them).
TEST(Decisions, TwoTriplesWithOneVertexPointKeepOneNode) {
  const std::vector<VertexCandidate> all = {{{1, 2, 3}, 0.5, 40, {0, 0, 0}},
                                            {{1, 3, 4}, 0.25, 41, {0.1, 0, 0}},  // same point
                                            {{1, 4, 5}, 0.75, 7, {0.4, 0, 0}}};  // 0.3 away
  const NearestToVertex nearest = nearest_to_each_vertex(all, 1.0);
  EXPECT_EQ(nearest.count({1, 2, 3}), 0u);  // 0.1 from the nearer gid 41's vertex
  EXPECT_EQ(nearest.at({1, 3, 4}), std::make_pair(0.25, int64_t(41)));
  EXPECT_EQ(nearest.at({1, 4, 5}), std::make_pair(0.75, int64_t(7)));
}

TEST(Decisions, ACurvePointWithinAQuarterCellOfANearerOneIsCrowded) {
  const double h = 1;
  const std::vector<CurveCandidate> all = {
      {{0, 1}, 0.3, 30, {0, 0, 1.0}},   // 0.1 from gid 15, which is nearer: crowded
      {{0, 1}, 0.1, 50, {0, 0, 0.0}},   // nearest (whatever its gid): kept
      {{0, 1}, 0.2, 20, {0, 0, 0.2}},   // 0.2 from the nearest (< 0.25): crowded
      {{0, 3}, 0.9, 90, {0, 0, 0.1}},   // another curve: kept
      {{0, 1}, 0.2, 15, {0, 0, 1.1}}};  // before gid 20 (same distance), 1.1 from 50: kept
  EXPECT_EQ(crowded_curve_nodes(all, {}, h), (std::set<int64_t>{20, 30}));
}

// A curve node that lands on a vertex node's point (past its polyline's end) is crowded too.
TEST(Decisions, ACurvePointAtAVertexNodeIsCrowded) {
  const std::vector<CurveCandidate> all = {{{0, 1}, 0.1, 50, {0, 0, 0.0}},   // on the vertex
                                           {{0, 1}, 0.2, 60, {0, 0, 0.3}},   // 0.3 away: kept
                                           {{2, 3}, 0.3, 70, {0, 0.2, 0}}};  // another curve's
  EXPECT_EQ(crowded_curve_nodes(all, {{0, 0, 0}}, 1.0), (std::set<int64_t>{50, 70}));
}

// Two staircase layers' outer nodes with one main surface land on one point of it: the nearer
// keeps it; a surface node on a curve node's point gives way whatever its distance.
TEST(Decisions, ASurfaceNodeOnAPointTakenBeforeItIsStacked) {
  const std::vector<PlacedNode> all = {{1, 0.9, 10, {0, 0, 0}},    // nearer 11 took the point
                                       {1, 0.1, 11, {0, 0, 0.1}},  // kept
                                       {1, 0.2, 12, {0, 0, 0.4}},  // 0.3 from 11: kept
                                       {0, 0.5, 13, {2, 0, 0}},    // a curve node: kept
                                       {1, 0.0, 14, {2.2, 0, 0}},  // on 13's point
                                       {0, 0.6, 15, {2, 0, 0.1}}};  // curve nodes never are
  EXPECT_EQ(stacked_surface_nodes(all, 1.0), (std::set<int64_t>{10, 14}));
}

TEST(Decisions, TheMiddleOfThreeCornersOnOneCurveBecomesASurfaceNode) {
  CurveQuad quad;
  quad.face_gid = 6;
  quad.surface = 4;
  quad.corners = {QuadCorner{100, 2, {0, 1}}, QuadCorner{101, 2, {0, 1}},
                  QuadCorner{102, 2, {0, 1}}, QuadCorner{103, 1, {-1, -1}}};
  CurveQuad other = quad;  // a quad whose curve nodes are on two different curves
  other.face_gid = 12;
  other.surface = 5;
  other.corners = {QuadCorner{200, 2, {0, 1}}, QuadCorner{201, 2, {0, 3}},
                   QuadCorner{202, 2, {0, 1}}, QuadCorner{203, 1, {-1, -1}}};
  const Unwrapped u = unwrap_quads({quad, other});
  const std::map<int64_t, int> want = {{100, 2}, {101, 1}, {102, 2}, {103, 1},
                                       {200, 2}, {201, 2}, {202, 2}, {203, 1}};
  EXPECT_EQ(u.level, want);
  EXPECT_EQ(u.surface, (std::map<int64_t, int32_t>{{101, 4}}));  // the quad that made it
}

// A second rank whose records are fixed bytes, after ours.
struct TwoRanks final : Communicator {
  std::vector<char> theirs;
  int rank() const override { return 0; }
  int ranks() const override { return 2; }
  bool distributed() const override { return true; }
  int rank_on_machine() override { return 0; }
  void allreduce(int64_t*, size_t, Op) override {}
  void allreduce(double*, size_t, Op) override {}
  void max_bytes(std::vector<uint8_t>&) override {}
  std::vector<char> allgather(const std::vector<char>& mine) override {
    std::vector<char> all = mine;
    all.insert(all.end(), theirs.begin(), theirs.end());
    return all;
  }
  std::vector<std::vector<char>> gather(const std::vector<char>& mine) override {
    return {mine, theirs};
  }
  void exchange(const std::vector<Outgoing>&, const std::vector<Incoming>&) override {}
};

TEST(Decisions, RecordsGatherInRankOrderAndReadBackWhole) {
  TwoRanks comm;
  BytePacker theirs;
  CurveQuad q{18, 7,
              {QuadCorner{1, 2, {3, 4}}, QuadCorner{5, 1, {-1, -1}}, QuadCorner{6, 3, {3, 4}},
               QuadCorner{7, 2, {4, 5}}}};
  q.put(theirs);
  comm.theirs = theirs.bytes();
  GenerationScope scope;
  scope.comm = &comm;
  CurveQuad mine = q;
  mine.face_gid = 2, mine.corners[3].gid = 9;
  const std::vector<CurveQuad> all = gather_records(scope, std::vector<CurveQuad>{mine});
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].face_gid, 2);
  EXPECT_EQ(all[1].face_gid, 18);
  EXPECT_EQ(all[0].corners[3].gid, 9);
  EXPECT_EQ(all[1].corners[3].gid, 7);
  for (int a = 0; a < 4; ++a) {
    EXPECT_EQ(all[1].corners[a].level, q.corners[a].level);
    EXPECT_EQ(all[1].corners[a].curve, q.corners[a].curve);
  }
}

TEST(Numbering, CurvesAndVerticesNumberedInTheOrderOfTheirSurfaces) {
  const EntityNumbering ids =
      number_entities({{{1, 2, -1}}, {{0, 3, -1}}, {{1, 2, -1}}, {{0, 1, 2}}, {{0, 1, -1}}});
  const std::map<std::array<int, 2>, int> curves = {{{0, 1}, 0}, {{0, 3}, 1}, {{1, 2}, 2}};
  const std::map<std::array<int, 3>, int> vertices = {{{0, 1, 2}, 0}};
  EXPECT_EQ(ids.curve_ids, curves);
  EXPECT_EQ(ids.vertex_ids, vertices);
}

TEST(Generated, BoxHas8VertexNodes12Curves6SurfacesAndTheirSets) {
  const Geometry g = aligned_box();
  const GeneratedMesh gen = generate_hex_mesh(g, size_grid(g, 0, 8));
  std::map<NodeKind, int> of_kind;
  for (NodeKind k : gen.kind) ++of_kind[k];
  EXPECT_EQ(of_kind[NodeKind::kVertex], 8);
  EXPECT_EQ(of_kind[NodeKind::kCurve], 12 * 7);
  EXPECT_EQ(of_kind[NodeKind::kSurface], 6 * 7 * 7);
  EXPECT_EQ(gen.vertices.size(), 8u);
  EXPECT_EQ(gen.curves.size(), 12u);
  EXPECT_EQ(gen.projection_fallbacks, 0);
  ASSERT_EQ(gen.mesh.sets.side_sets.size(), 6u);
  ASSERT_EQ(gen.mesh.sets.node_sets.size(), 6u + 12u);
  for (size_t s = 0; s < 6; ++s) {
    EXPECT_EQ(gen.mesh.sets.side_sets[s].hexes.size(), 64u);
    EXPECT_EQ(gen.mesh.sets.node_sets[s].nodes.size(), 81u);  // 9 x 9 outer nodes per face
  }
  for (size_t c = 6; c < 18; ++c) EXPECT_EQ(gen.mesh.sets.node_sets[c].nodes.size(), 9u);
}

class Pipeline : public ::testing::TestWithParam<std::string> {};

// Local node ids are 0..n-1 in global-id order; curve and vertex ids are 0..n-1 in the order of
// their surfaces, each used by a node.
TEST_P(Pipeline, NumberingIsABijectionInGlobalIdOrder) {
  const Geometry g = example(GetParam());
  const GeneratedMesh gen = generate_hex_mesh(g, size_grid(g, 0, 16));
  const HexMesh& m = gen.mesh;
  for (int32_t n = 1; n < m.num_nodes(); ++n) ASSERT_LT(m.node_gid[n - 1], m.node_gid[n]);
  std::vector<int> curve_nodes(gen.curves.size(), 0), vertex_nodes(gen.vertices.size(), 0);
  for (int32_t n = 0; n < m.num_nodes(); ++n) {
    if (gen.kind[n] == NodeKind::kCurve) ++curve_nodes.at(gen.entity[n]);
    if (gen.kind[n] == NodeKind::kVertex) ++vertex_nodes.at(gen.entity[n]);
  }
  for (size_t c = 0; c < gen.curves.size(); ++c) {
    EXPECT_GT(curve_nodes[c], 0) << "curve " << c;
    EXPECT_LT(gen.curves[c][0], gen.curves[c][1]);
    if (c > 0) {
      EXPECT_LT(gen.curves[c - 1], gen.curves[c]);
    }
  }
  for (size_t v = 0; v < gen.vertices.size(); ++v) {
    EXPECT_EQ(vertex_nodes[v], 1) << "vertex " << v;  // one node per vertex
    if (v > 0) {
      EXPECT_LT(gen.vertices[v - 1], gen.vertices[v]);
    }
  }
}

// Side sets: every pillow hex once, by its outer side; surface node sets: every boundary node;
// curve node sets: the curve's nodes and the vertices at its ends.
TEST_P(Pipeline, SetsCoverTheBoundary) {
  const Geometry g = example(GetParam());
  const GeneratedMesh gen = generate_hex_mesh(g, size_grid(g, 0, 16));
  const MeshSets& sets = gen.mesh.sets;
  std::multiset<int32_t> sided;
  for (const SideSet& s : sets.side_sets) {
    sided.insert(s.hexes.begin(), s.hexes.end());
    for (uint8_t side : s.sides) EXPECT_EQ(side, 6);
  }
  EXPECT_EQ(sided, std::multiset<int32_t>(gen.boundary_hex.begin(), gen.boundary_hex.end()));
  std::set<int32_t> in_surface_sets, boundary;
  for (size_t s = 0; s < sets.side_sets.size(); ++s) {
    const auto& nodes = sets.node_sets[s].nodes;
    EXPECT_TRUE(std::is_sorted(nodes.begin(), nodes.end()));
    in_surface_sets.insert(nodes.begin(), nodes.end());
  }
  for (int32_t n = 0; n < gen.mesh.num_nodes(); ++n)
    if (gen.kind[n] != NodeKind::kVolume) boundary.insert(n);
  EXPECT_EQ(in_surface_sets, boundary);
  ASSERT_EQ(sets.node_sets.size(), sets.side_sets.size() + gen.curves.size());
  for (size_t c = 0; c < gen.curves.size(); ++c) {
    const auto& nodes = sets.node_sets[sets.side_sets.size() + c].nodes;
    for (int32_t n = 0; n < gen.mesh.num_nodes(); ++n) {
      const bool listed = std::count(nodes.begin(), nodes.end(), n) > 0;
      if (gen.kind[n] == NodeKind::kCurve) {
        EXPECT_EQ(listed, gen.entity[n] == int(c));
      }
      if (gen.kind[n] == NodeKind::kSurface || gen.kind[n] == NodeKind::kVolume) {
        EXPECT_FALSE(listed);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, Pipeline, ::testing::Values("sphere", "tube", "bracket"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace hexsmooth
