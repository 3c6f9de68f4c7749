// Labelled images: the regions and interfaces of an image (geometry/image_geometry.hpp), the
// multi-material mesh generation makes of it (a node per material at each interface point, a
// pillow layer on both sides, one block per label), and `hexsmooth mesh IMAGE.npy` end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "generate/hex_generator.hpp"
#include "generate/phantoms.hpp"
#include "geometry/image_geometry.hpp"
#include "io/mesh_io.hpp"
#include "smooth/constraint_release.hpp"
#include "test_support.hpp"
#include "util/errors.hpp"

extern "C" {
#include "common/boundary_ops.h"
#include "common/hex_topology.h"
}

namespace hexsmooth {
namespace {

using test::json_line;
using test::run_cli;

LabelVolume tiny(const std::vector<int32_t>& labels, int nx, int ny, int nz) {
  LabelVolume v;
  v.nx = nx, v.ny = ny, v.nz = nz;
  v.labels = labels;
  v.origin = "tiny.npy";
  return v;
}

TEST(ImageGeometry, MaterialsVoidAndTheirInterfaces) {
  ImageOptions o;
  o.min_island = 0;
  const Geometry g = image_geometry(tiny({0, 3, 7, 3, 0, 7, 7, 3}, 2, 2, 2), o);
  ASSERT_TRUE(g.image);
  EXPECT_EQ(g.image->labels, (std::vector<int32_t>{3, 7}));
  EXPECT_EQ(g.image->void_slot, 2);
  // 3|7, 3|void, 3|six sides, 7|void, 7|six sides.
  EXPECT_EQ(g.surfaces(), 1 + 1 + 6 + 1 + 6);
  EXPECT_EQ(g.surface_names[0], "material_3|material_7");
  EXPECT_EQ(g.surface_names[1], "material_3|void");
  EXPECT_EQ(g.surface_names[2], "material_3|xmin");
  EXPECT_EQ(g.image->surface(1, 0), 0);  // either order
  EXPECT_EQ(g.volume, 6.0);

  o.has_void = false;  // --void none: label 0 is a material
  EXPECT_EQ(image_geometry(tiny({0, 3, 7, 3, 0, 7, 7, 3}, 2, 2, 2), o).image->labels,
            (std::vector<int32_t>{0, 3, 7}));
  o.has_void = true;
  o.remove = {7};
  const Geometry removed = image_geometry(tiny({0, 3, 7, 3, 0, 7, 7, 3}, 2, 2, 2), o);
  EXPECT_EQ(removed.image->labels, (std::vector<int32_t>{3}));
  EXPECT_EQ(removed.volume, 3.0);
}

TEST(ImageGeometry, NoMaterialOrABadVoxelSizeIsRefused) {
  EXPECT_THROW_MSG(image_geometry(tiny({0, 0}, 2, 1, 1), {}), InputError, "tiny.npy: no material");
  ImageOptions o;
  o.remove = {5};
  EXPECT_THROW_MSG(image_geometry(tiny({5, 0}, 2, 1, 1), o), InputError, "or removed");
  o = {};
  o.voxel_size = std::nan("");
  EXPECT_THROW_MSG(image_geometry(tiny({1, 1}, 2, 1, 1), o), InputError, "--voxel-size");
}

TEST(ImageGeometry, SmallIslandsJoinWhatSurroundsThem) {
  std::vector<int32_t> labels(27, 1);
  labels[13] = 2;  // the centre voxel
  ImageOptions o;
  o.min_island = 2;
  EXPECT_EQ(image_geometry(tiny(labels, 3, 3, 3), o).image->labels, (std::vector<int32_t>{1}));
  o.min_island = 1;
  EXPECT_EQ(image_geometry(tiny(labels, 3, 3, 3), o).image->labels, (std::vector<int32_t>{1, 2}));
}

TEST(ImageGeometry, AVoxelPlaneIsItsInterfaceAndTheBoxBoundsIt) {
  const LabelVolume v = test::phantom(12, [](double x, double, double) { return x < 6 ? 1 : 2; });
  const Geometry g = image_geometry(v, {});
  const hs_geometry view = g.buffers.view();
  const int between = g.image->surface(0, 1);
  for (double y : {0.3, 4.5, 7.25, 11.9}) {
    const double p[3] = {6.0, y, 0.5 * y};
    double grad[3];
    EXPECT_NEAR(hs_geometry_face_function(&view, between, p, grad), 0.0, 1e-12);
    EXPECT_NEAR(grad[0], 1.0, 1e-12);  // towards material 2, a unit vector
  }
  // A point of the interface's plane beyond the box's top slides onto the box's top.
  double p[3] = {6.3, 5.0, 12.4};
  ASSERT_TRUE(hs_geometry_relax_surface(&view, between, hs_relax_rule(1.0), p));
  EXPECT_NEAR(p[2], 12.0, 1e-12);
  // A curve node (the interface on the top) stays on both.
  double q[3] = {6.3, 5.0, 12.4};
  const int ids[2] = {between, g.image->surface(0, g.image->side_region(5))};
  ASSERT_TRUE(hs_geometry_project(&view, ids, 2, hs_relax_rule(1.0), q));
  EXPECT_NEAR(q[0], 6.0, 1e-9);
  EXPECT_NEAR(q[2], 12.0, 1e-12);
}

TEST(ImageGeometry, VoxelsTakeTheMaterialOfTheLargestField) {
  // A fin of material 1 one voxel thick (x = 6, y = 6) reaching into material 2: the fields wash
  // it out, so do the voxels the cells are made of; a fin three voxels thick stays.
  const LabelVolume v = test::phantom(12, [](double x, double y, double) {
    const bool thin = x > 6 && x < 7 && y > 6 && y<7, thick = x> 6 && x < 9 && y > 1 && y < 4;
    return x < 6 || thin || thick ? 1 : 2;
  });
  const Geometry g = image_geometry(v, {});
  const LabelImage& im = *g.image;
  auto slot_at = [&](int i, int j, int k) { return im.slot[i + 12 * (j + 12 * k)]; };
  for (int k = 0; k < 12; ++k) {
    EXPECT_EQ(slot_at(6, 6, k), 1) << k;  // washed out: material 2's slot
    EXPECT_EQ(slot_at(7, 2, k), 0) << k;  // the thick fin's middle
    EXPECT_EQ(slot_at(2, 6, k), 0) << k;
    EXPECT_EQ(slot_at(10, 6, k), 1) << k;
  }
}

TEST(ImageGeometry, MajorityChangesSmoothTheVoxelsNearThePointsOnly) {
  // 7 x 5 x 5 of label 1 with two odd voxels: label 2 at (1, 2, 2) and label 3 at (5, 2, 2), and
  // a voxel of each at corners out of the points' reach (so that neither label would vanish).
  std::vector<int32_t> labels(7 * 5 * 5, 1);
  auto at = [](int i, int j, int k) { return i + 7 * (j + 5 * k); };
  labels[size_t(at(1, 2, 2))] = 2;
  labels[size_t(at(5, 2, 2))] = 3;
  labels[size_t(at(0, 0, 0))] = 2;
  labels[size_t(at(6, 4, 4))] = 3;
  LabelVolume v = tiny(labels, 7, 5, 5);
  ImageOptions o;
  o.voxel_size = 2, o.origin = {10, 0, 0};
  // A point in voxel (1, 2, 2) (x in [12, 14)): only the odd voxel within one voxel changes.
  const std::vector<VoxelChange> near_first = majority_changes(v, o, {{13.0, 5.0, 5.0}}, 1);
  ASSERT_EQ(near_first.size(), 1u);
  EXPECT_EQ(near_first[0].voxel, at(1, 2, 2));
  EXPECT_EQ(near_first[0].from, 2);
  EXPECT_EQ(near_first[0].to, 1);
  // Outside the image: nothing; a radius reaching both: both, in voxel order.
  EXPECT_TRUE(majority_changes(v, o, {{9.0, 5.0, 5.0}}, 1).empty());
  const std::vector<VoxelChange> both = majority_changes(v, o, {{17.0, 5.0, 5.0}}, 2);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0].voxel, at(1, 2, 2));
  EXPECT_EQ(both[1].voxel, at(5, 2, 2));
  apply_changes(both, false, v);
  EXPECT_EQ(std::count(v.labels.begin(), v.labels.end(), 1), 7 * 5 * 5 - 2);
  apply_changes(both, true, v);
  EXPECT_EQ(v.labels, labels);
}

TEST(ImageGeometry, AMajorityLeavesEveryLabelSomeVoxels) {
  // 10 x 6 x 3 of label 1 with a rod of label 2, two voxels thick (x, y in [2, 4)), a slab of 3 at
  // x >= 8 and a lone 3 at (0, 0, 1). Every rod voxel has more 1s than 2s around it, yet the rod
  // stays; the lone 3 goes, as the slab keeps label 3.
  std::vector<int32_t> labels(10 * 6 * 3, 1);
  auto at = [](int i, int j, int k) { return i + 10 * (j + 6 * k); };
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 10; ++i) {
        if (i >= 2 && i < 4 && j >= 2 && j < 4) labels[size_t(at(i, j, k))] = 2;
        if (i >= 8) labels[size_t(at(i, j, k))] = 3;
      }
  labels[size_t(at(0, 0, 1))] = 3;
  const LabelVolume v = tiny(labels, 10, 6, 3);
  const std::vector<VoxelChange> c = majority_changes(v, {}, {{3.5, 3.5, 1.5}}, 3);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].voxel, at(0, 0, 1));
  EXPECT_EQ(c[0].from, 3);
  EXPECT_EQ(c[0].to, 1);
}

TEST(ImageGeometry, AWiderMajorityReachesWhatTheNarrowOneKeeps) {
  // 16 x 5 x 5 of label 1, a slab of label 2 two voxels thick (x = 4, 5) and a block of 2 at
  // x >= 12. Inside the slab 3x3x3 sees 18 of 27 voxels of 2, 5x5x5 only 50 of 125.
  std::vector<int32_t> labels(16 * 5 * 5, 1);
  for (size_t c = 0; c < labels.size(); ++c) {
    const int i = int(c % 16);
    if (i == 4 || i == 5 || i >= 12) labels[c] = 2;
  }
  const LabelVolume v = tiny(labels, 16, 5, 5);
  const std::vector<std::array<double, 3>> at_slab = {{5.0, 2.5, 2.5}};
  EXPECT_TRUE(majority_changes(v, {}, at_slab, 0, 1).empty());
  const std::vector<VoxelChange> wide = majority_changes(v, {}, at_slab, 0, 2);
  ASSERT_EQ(wide.size(), 1u);
  EXPECT_EQ(wide[0].voxel, 5 + 16 * (2 + 5 * 2));
  EXPECT_EQ(wide[0].to, 1);
}

TEST(ImageGeometry, AMajorityTieKeepsTheVoxelsOwnLabelElseTakesTheSmallest) {
  // 2 x 2 x 2: four voxels of 5 (z = 0) and four of 4 (z = 1): every voxel sees a tie.
  EXPECT_TRUE(
      majority_changes(tiny({5, 5, 5, 5, 4, 4, 4, 4}, 2, 2, 2), {}, {{0.5, 0.5, 0.5}}, 1).empty());
  // 5 x 3 x 1: voxel (1, 1) of label 9 sees four 7s and four 8s: it takes 7. (Another 9 at (4, 1)
  // keeps label 9 in the image.)
  const LabelVolume v = tiny({7, 7, 8, 1, 1,  //
                              7, 9, 8, 1, 9,  //
                              7, 8, 8, 1, 1},
                             5, 3, 1);
  const std::vector<VoxelChange> c = majority_changes(v, {}, {{1.5, 1.5, 0.5}}, 0);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].voxel, 6);
  EXPECT_EQ(c[0].to, 7);
}

TEST(ImageGeometry, ANodeTakenOffACurveStaysNearIt) {
  const LabelVolume v = test::phantom(12, [](double x, double, double) { return x < 6 ? 1 : 2; });
  const Geometry g = image_geometry(v, {});
  const hs_geometry view = g.buffers.view();
  const int between = g.image->surface(0, 1), top = g.image->surface(0, g.image->side_region(5));
  // On the top, a cell from the curve x = 6: pulled to HS_NEAR_CURVE_BOUND of it, still on the
  // top (the interface's field is flat a few cells away; there the top alone would hold it).
  double p[3] = {5.0, 5.0, 12.0};
  ASSERT_TRUE(hs_relax(&view, HS_KIND_SURFACE, top, between, 1.0, p));
  EXPECT_NEAR(p[0], 6.0 - HS_NEAR_CURVE_BOUND, 1e-9);
  EXPECT_EQ(p[1], 5.0);
  EXPECT_NEAR(p[2], 12.0, 1e-12);
  // Within the bound it stays where it is; without a curve (sb = -1) the top alone holds it.
  double q[3] = {5.9, 5.0, 12.0};
  ASSERT_TRUE(hs_relax(&view, HS_KIND_SURFACE, top, between, 1.0, q));
  EXPECT_EQ(q[0], 5.9);
  double r[3] = {5.0, 5.0, 12.0};
  ASSERT_TRUE(hs_relax(&view, HS_KIND_SURFACE, top, -1, 1.0, r));
  EXPECT_EQ(r[0], 5.0);
}

TEST(ImageRelease, TheBoxSidesStayFlat) {
  const LabelVolume v = test::phantom(12, [](double x, double, double) { return x < 6 ? 1 : 2; });
  const Geometry g = image_geometry(v, {});
  const int between = g.image->surface(0, 1), top = g.image->surface(0, g.image->side_region(5));
  HexMesh mesh;
  mesh.x.assign(4, 0.0), mesh.y.assign(4, 0.0), mesh.z.assign(4, 0.0), mesh.fixed.assign(4, 0);
  BoundaryModel model;
  model.geometry = g.buffers;
  model.releasable = true;
  model.kind = {HS_KIND_SURFACE, HS_KIND_CURVE, HS_KIND_SURFACE, HS_KIND_SURFACE};
  model.sa = {top, between, between, top};
  model.sb = {-1, top, -1, between};  // node 3: on the top, near its curve with the interface
  std::vector<uint8_t> level(4, 0);
  const std::vector<uint8_t> all(4, 1);
  // Round 0: the curve node keeps the side, not the interface.
  EXPECT_EQ(apply_release(all, 0, mesh, model, level, {}), 1);
  EXPECT_EQ(model.kind[1], HS_KIND_SURFACE);
  EXPECT_EQ(model.sa[1], top);
  // Later rounds free the interface's node only; the one near a curve lets go of the curve.
  EXPECT_EQ(apply_release(all, 1, mesh, model, level, {}), 2);
  EXPECT_EQ(model.kind[0], HS_KIND_SURFACE);
  EXPECT_EQ(model.kind[1], HS_KIND_SURFACE);
  EXPECT_EQ(model.kind[2], HS_KIND_FREED);
  EXPECT_EQ(model.kind[3], HS_KIND_SURFACE);
  EXPECT_EQ(model.sa[3], top);
  EXPECT_EQ(model.sb[3], -1);
  EXPECT_EQ(level, (std::vector<uint8_t>{0, kToSurface, kToVolume, kToSurface}));
}

TEST(ImageRelease, DistancesAreFromTheNodesOwnInterface) {
  const LabelVolume v = test::phantom(12, [](double x, double, double) { return x < 6 ? 1 : 2; });
  const Geometry g = image_geometry(v, {});
  const int between = g.image->surface(0, 1), top = g.image->surface(0, g.image->side_region(5));
  HexMesh mesh;
  mesh.x = {6.5, 5.8}, mesh.y = {5.0, 5.0}, mesh.z = {5.0, 11.6};
  BoundaryModel original;
  original.geometry = g.buffers;
  original.cell_size = 1.0;
  original.kind = {HS_KIND_SURFACE, HS_KIND_CURVE};
  original.sa = {between, between}, original.sb = {-1, top};
  const std::vector<uint8_t> level = {kToVolume, kToSurface};
  EXPECT_NEAR(largest_entity_distance(mesh, original, level, true, {1, 0}), 0.5, 1e-6);
  // The curve x = 6, z = 12: (0.2, 0.4) away.
  EXPECT_NEAR(largest_entity_distance(mesh, original, level, true, {0, 1}), std::sqrt(0.2), 1e-6);
  // Had the surface node kept its entity, it would count among the held ones instead.
  const std::vector<uint8_t> held = {kNotReleased, kToSurface};
  EXPECT_NEAR(largest_entity_distance(mesh, original, held, false, {}), 0.5, 1e-6);
  EXPECT_NEAR(largest_entity_distance(mesh, original, held, true, {}), std::sqrt(0.2), 1e-6);
}

// One hex of the box [x0, x1] x [5, 6] x [5, 6], VTK order; node 1 is (x1, 5, 5).
HexMesh box_hex(double x0, double x1) {
  HexMesh m;
  for (int c = 0; c < 8; ++c) {
    const int i = (c == 1 || c == 2 || c == 5 || c == 6),
              j = (c == 2 || c == 3 || c == 6 || c == 7);
    m.x.push_back(i ? x1 : x0), m.y.push_back(5.0 + j), m.z.push_back(5.0 + (c >= 4));
  }
  m.hex_nodes = {0, 1, 2, 3, 4, 5, 6, 7};
  m.node_gid = {0, 1, 2, 3, 4, 5, 6, 7}, m.hex_gid = {0};
  m.fixed.assign(8, 0);
  return m;
}

// The model of box_hex's nodes before any release on the image of two materials meeting at
// x = 6 (12^3 voxels): node 1 on that interface, the others volume nodes.
struct OneInterfaceNode {
  Geometry g =
      image_geometry(test::phantom(12, [](double x, double, double) { return x < 6 ? 1 : 2; }), {});
  BoundaryModel original;
  OneInterfaceNode() {
    original.geometry = g.buffers;
    original.cell_size = 1.0;
    original.kind.assign(8, HS_KIND_VOLUME), original.sa.assign(8, -1), original.sb.assign(8, -1);
    original.kind[1] = HS_KIND_SURFACE, original.sa[1] = g.image->surface(0, 1);  // x = 6
  }
};

// Four voxels from the interface x = 6 the fields are flat: the projection strays and gives up.
// Such a node has no distance to report and no point to return to.
TEST(ImageRelease, ANodeWhoseProjectionFailsIsNeitherMeasuredNorMoved) {
  const OneInterfaceNode model;
  const BoundaryModel& original = model.original;
  HexMesh far = box_hex(9.0, 10.0);
  std::vector<uint8_t> level(8, kNotReleased);
  level[1] = kToVolume;
  int64_t unmeasured = 0;
  EXPECT_EQ(largest_entity_distance(far, original, level, true, {}, &unmeasured), 0.0);
  EXPECT_EQ(unmeasured, 1);
  const HexMesh before = far;
  EXPECT_EQ(
      return_released_nodes(far, MeshAdjacency::build(far), {{1}}, original, level, 0.3, {}, {}),
      0);
  EXPECT_EQ(far.x, before.x);
  EXPECT_EQ(level[1], kToVolume);
}

TEST(ImageRelease, ReleasedNodesReturnWhereTheMeshAllows) {
  const OneInterfaceNode model;
  const BoundaryModel& original = model.original;
  const std::vector<std::vector<int32_t>> colours = {{1}};
  // Node 1 left the interface x = 6 for x = 6.5; all the way back keeps the hex a box.
  HexMesh near = box_hex(5.0, 6.0);
  near.x[1] = 6.5;
  std::vector<uint8_t> level(8, kNotReleased);
  level[1] = kToVolume;
  EXPECT_EQ(return_released_nodes(near, MeshAdjacency::build(near), colours, original, level, 0.3,
                                  {}, {}),
            1);
  EXPECT_NEAR(near.x[1], 6.0, 1e-6);
  EXPECT_EQ(level[1], kNotReleased);
  // In the box [6.1, 6.5] the way back would invert the hex: half of it, and still released.
  HexMesh thin = box_hex(6.1, 6.5);
  level[1] = kToVolume;
  const MeshAdjacency adj = MeshAdjacency::build(thin);
  EXPECT_EQ(return_released_nodes(thin, adj, colours, original, level, 0.3, {}, {}), 1);
  EXPECT_NEAR(thin.x[1], 6.25, 1e-6);
  EXPECT_EQ(level[1], kToVolume);
  // A floor of 1 lets no hex below its Js of 1: no step is taken.
  thin = box_hex(6.1, 6.5);
  EXPECT_EQ(return_released_nodes(thin, adj, colours, original, level, 1.0, {}, {}), 0);
  EXPECT_EQ(thin.x[1], 6.5);
}

// Faces of the mesh's hexes, by their sorted nodes: how many hexes and of which blocks.
std::map<std::array<int32_t, 4>, std::vector<int32_t>> faces_of(const HexMesh& m) {
  std::map<std::array<int32_t, 4>, std::vector<int32_t>> faces;
  for (int32_t h = 0; h < m.num_hexes(); ++h)
    for (int f = 0; f < 6; ++f) {
      std::array<int32_t, 4> key;
      for (int c = 0; c < 4; ++c) key[c] = m.hex_nodes[8 * h + hs_hex_faces[f][c]];
      std::sort(key.begin(), key.end());
      faces[key].push_back(block_of(m, h));
    }
  return faces;
}

TEST(ImageGeneration, OneBlockPerLabelConformalAcrossInterfaces) {
  const Geometry g = image_geometry(test::ball_and_rod(14), {});
  const GridSize size = size_grid(g, 1.0, 0);
  GeneratedMesh gen = generate_hex_mesh(g, size);
  const HexMesh& m = gen.mesh;
  ASSERT_EQ(m.sets.blocks.size(), 3u);
  EXPECT_EQ(m.sets.blocks[1].id, 2);
  EXPECT_EQ(m.sets.blocks[1].name, "material_2");
  check_blocks(m);
  // The staircase nodes taken off the rod's and the ball's curves stay near them: each keeps the
  // curve's other surface, never its own.
  const BoundaryModel model = boundary_model(g, gen, false);
  int near_curve = 0;
  for (int32_t n = 0; n < m.num_nodes(); ++n)
    if (model.kind[n] == HS_KIND_SURFACE && model.sb[n] >= 0) {
      ++near_curve;
      EXPECT_NE(model.sb[n], model.sa[n]);
    }
  EXPECT_GT(near_curve, 0);
  int interface_faces = 0, outer_faces = 0;
  for (const auto& [key, blocks] : faces_of(m)) {
    ASSERT_LE(blocks.size(), 2u);  // no face of three hexes
    if (blocks.size() == 2 && blocks[0] != blocks[1]) ++interface_faces;
    if (blocks.size() == 1) ++outer_faces;
  }
  EXPECT_GT(interface_faces, 0);
  // The only faces of one hex are on the box: 6 sides of 14 x 14 cells.
  EXPECT_EQ(outer_faces, 6 * 14 * 14);
  std::set<std::string> sets;
  for (const SideSet& s : m.sets.side_sets) sets.insert(s.name);
  EXPECT_TRUE(sets.count("material_1|material_2"));
  EXPECT_TRUE(sets.count("material_1|material_3"));
  EXPECT_TRUE(sets.count("material_3|zmax"));
  EXPECT_FALSE(sets.count("material_2|zmax"));  // the ball is inside
}

TEST(ImageGeneration, ARepairThatCannotFinishStopsAndSaysSo) {
  // Labels at random: every material is fragmented, the repairs of two materials undo each other.
  uint64_t state = 12345;
  const LabelVolume v = test::phantom(10, [&](double, double, double) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return int(state >> 62);  // 0 (void) .. 3
  });
  ImageOptions o;
  o.min_island = 0;
  const Geometry g = image_geometry(v, o);
  const GeneratedMesh gen = generate_hex_mesh(g, size_grid(g, 1.0, 0));
  EXPECT_LE(gen.manifold_fixes, 1000);  // cells that changed, each counted once
  EXPECT_GT(gen.non_manifold, 0);
  const Geometry phantom = image_geometry(test::ball_and_rod(14), {});
  EXPECT_EQ(generate_hex_mesh(phantom, size_grid(phantom, 1.0, 0)).non_manifold, 0);
}

TEST(ImageGeneration, TheVoidIsNotMeshed) {
  const LabelVolume v = test::nested_spheres(16);
  const Geometry g = image_geometry(v, {});
  const GeneratedMesh gen = generate_hex_mesh(g, size_grid(g, 1.0, 0));
  EXPECT_EQ(gen.mesh.sets.blocks.size(), 2u);
  for (const SideSet& s : gen.mesh.sets.side_sets) EXPECT_EQ(s.name.find("min"), std::string::npos);
  EXPECT_EQ(gen.kept_cells,
            std::count_if(v.labels.begin(), v.labels.end(), [](int32_t l) { return l != 0; }));
}

// ---- End to end ------------------------------------------------------------------------------

struct Phantom {
  std::string name;
  LabelVolume (*make)(int);
  int n;
};

class ImageMesh : public ::testing::TestWithParam<Phantom> {};

// Valid (no inverted hex, min Js >= 0.2: the default bar, so exit 0) and each block's volume
// within 3% of its voxels'.
TEST_P(ImageMesh, PassesTheBarWithTheVoxelsVolumes) {
  const Phantom& p = GetParam();
  const std::string d = test::fresh_dir("image_" + p.name);
  const LabelVolume v = p.make(p.n);
  test::write_npy(v, d + "/in.npy");
  const auto r = run_cli("mesh " + d + "/in.npy -o " + d + "/out.exo --json --backend reference");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = json_line(r.output);
  EXPECT_EQ(j["inverted"], 0);
  EXPECT_GE(j["min_js"].get<double>(), 0.2);
  const auto b = json_line(run_cli("quality " + d + "/out.exo --json").output);
  ASSERT_TRUE(b.contains("blocks")) << b.dump();
  std::map<int, int64_t> voxels;
  for (int32_t l : v.labels) ++voxels[l];
  for (const auto& block : b["blocks"]) {
    const int id = block["id"];
    EXPECT_NEAR(block["volume"].get<double>(), double(voxels[id]), 0.03 * voxels[id])
        << "block " << id;
  }
}

INSTANTIATE_TEST_SUITE_P(Phantoms, ImageMesh,
                         ::testing::Values(Phantom{"nested_spheres", test::nested_spheres, 30},
                                           Phantom{"three_sectors", test::three_sectors, 20},
                                           Phantom{"ball_and_rod", test::ball_and_rod, 30}),
                         [](const auto& info) { return info.param.name; });

TEST(ImageMesh, OpenclWritesTheReferenceBytes) {
  const std::string d = test::fresh_dir("image_backends");
  test::write_npy(test::three_sectors(12), d + "/in.npy");
  for (const char* backend : {"reference", "opencl"}) {
    const auto r =
        run_cli("mesh " + d + "/in.npy -q -o " + d + "/" + backend + ".vtk --backend " + backend);
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  EXPECT_EQ(test::slurp(d + "/reference.vtk"), test::slurp(d + "/opencl.vtk"));
}

// Where a mesh misses the bar the voxels near its hexes below it take their neighbourhood's most
// common label and the image is meshed again (--grid-tries): ball_rod at 12 cells and a bar of
// 0.5 misses on the image as read (min 0.457) and meets it after a few voxels changed.
TEST(ImageMesh, AMissedBarRelabelsVoxelsNearItsHexesAndTriesAgain) {
  const std::string d = test::fresh_dir("image_tries");
  const std::string image = std::string(HEXSMOOTH_DATA_DIR) + "/images/ball_rod_30.npy";
  const std::string common = "mesh " + image + " --cells 12 --min-quality 0.5 --json -o " + d;
  const auto once = run_cli(common + "/once.vtk --grid-tries 1");
  ASSERT_EQ(once.exit_code, 3) << once.output;
  const auto j1 = json_line(once.output);
  EXPECT_EQ(j1["relabelled_voxels"], 0);
  EXPECT_LT(j1["min_js"].get<double>(), 0.5);
  // Nodes whose projection strays are not measured (it stopped 28 cells away, which was reported).
  EXPECT_GT(j1["unmeasured_boundary_nodes"].get<int>(), 0);
  EXPECT_LT(j1["boundary_distance_cells"].get<double>(), 1.0);

  const auto tries = run_cli(common + "/tries.vtk");
  ASSERT_EQ(tries.exit_code, 0) << tries.output;
  const auto j = json_line(tries.output);
  EXPECT_GT(j["grid_placement"].get<int>(), 1);
  EXPECT_GT(j["relabelled_voxels"].get<int>(), 0);
  EXPECT_GE(j["min_js"].get<double>(), 0.5);
  EXPECT_NE(tries.output.find("image try 1 of 8 missed the bar"), std::string::npos);
  const auto q = json_line(run_cli("quality " + d + "/tries.vtk --json").output);
  EXPECT_EQ(q["hexes"], j["hexes"]);
  EXPECT_EQ(q["min_js"], j["min_js"]);

  // Two tries, both short of it: the better of the two is written.
  const auto two = run_cli(common + "/two.vtk --grid-tries 2");
  ASSERT_EQ(two.exit_code, 3) << two.output;
  EXPECT_GE(json_line(two.output)["min_js"].get<double>(), j1["min_js"].get<double>());
}

// A bar of 0.6 no try meets: the best of the 8 is made again from its image (the later tries'
// changes undone), the same bytes as the run that stops at it.
TEST(ImageMesh, NoTryMeetsTheBarSoTheBestIsMadeAgain) {
  const std::string d = test::fresh_dir("image_best_try");
  const std::string image = std::string(HEXSMOOTH_DATA_DIR) + "/images/ball_rod_30.npy";
  const std::string common = "mesh " + image + " --cells 12 --min-quality 0.6 --json -o " + d;
  const auto all = run_cli(common + "/all.vtk");
  ASSERT_EQ(all.exit_code, 3) << all.output;
  EXPECT_NE(all.output.find("none met the bar: image try"), std::string::npos) << all.output;
  const auto j = json_line(all.output);
  const int best = j["grid_placement"];
  ASSERT_LT(best, 8);
  const auto upto = run_cli(common + "/upto.vtk --grid-tries " + std::to_string(best));
  ASSERT_EQ(upto.exit_code, 3) << upto.output;
  const auto k = json_line(upto.output);
  EXPECT_EQ(k["grid_placement"], best);
  EXPECT_EQ(k["relabelled_voxels"], j["relabelled_voxels"]);
  EXPECT_EQ(test::slurp(d + "/all.vtk"), test::slurp(d + "/upto.vtk"));
}

// --grid-shift on an image: that grid, once.
TEST(ImageMesh, AGridShiftIsOnePlacement) {
  const std::string d = test::fresh_dir("image_shift");
  const std::string image = std::string(HEXSMOOTH_DATA_DIR) + "/images/ball_rod_30.npy";
  const auto r =
      run_cli("mesh " + image + " --cells 12 --grid-shift 0.5 0 0 --json -o " + d + "/s.vtk");
  const auto j = json_line(r.output);
  EXPECT_EQ(j["grid_shift"][0], 0.5);
  EXPECT_EQ(j["grid_placement"], 1);
  EXPECT_EQ(j["relabelled_voxels"], 0);
  EXPECT_EQ(r.output.find("image try"), std::string::npos) << r.output;
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.output;
  EXPECT_FALSE(test::slurp(d + "/s.vtk").empty());
}

TEST(ImageMesh, OriginAndVoxelSizePlaceTheMesh) {
  const std::string d = test::fresh_dir("image_origin");
  test::write_npy(test::nested_spheres(8), d + "/in.npy");
  const auto r =
      run_cli("mesh " + d + "/in.npy -q -o " + d + "/out.vtk --voxel-size 2 --origin 10 -20 30");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const HexMesh m = read_mesh(d + "/out.vtk");
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (int32_t n = 0; n < m.num_nodes(); ++n) {
    const double p[3] = {m.x[n], m.y[n], m.z[n]};
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  }
  const double origin[3] = {10, -20, 30};
  for (int a = 0; a < 3; ++a) {  // 8 voxels of 2 from the origin
    EXPECT_GE(lo[a], origin[a] - 1e-9) << a;
    EXPECT_LE(hi[a], origin[a] + 16 + 1e-9) << a;
    EXPECT_GT(hi[a] - lo[a], 8) << a;
  }
}

TEST(ImageMesh, BadImageOptionsExitTwoWithOneLine) {
  const std::string d = test::fresh_dir("image_options");
  test::write_npy(test::nested_spheres(8), d + "/in.npy");
  for (const char* opts :
       {"--void zero", "--voxel-size -1", "--remove 1 2", "--min-island -3", "--origin 1 2"}) {
    const auto r = run_cli("mesh " + d + "/in.npy -q -o " + d + "/x.vtk " + opts);
    EXPECT_EQ(r.exit_code, 2) << opts << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << opts << ": " << r.output;
  }
}

}  // namespace
}  // namespace hexsmooth
