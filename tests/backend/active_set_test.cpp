// Active sets and worker threads change what a pass evaluates and who evaluates it, never the
// bits: the smoother with active sets on gives the coordinates (memcmp) and the per-phase pass
// and move counts of the full passes, on both backends and at 1, 2 and 3 reference threads, on
// generated meshes (examples/) and the shared Mesquite meshes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "generate/hex_generator.hpp"
#include "io/mesh_io.hpp"
#include "smooth/smoother.hpp"
#include "test_support.hpp"

namespace hexsmooth {
namespace {

using test::mesquite;
using test::same_bits;
using test::test_name;
using test::ThreadsFor;

struct Run {
  HexMesh mesh;
  SmoothReport report;
};

struct Variant {
  const char* name;
  BackendKind backend;
  bool active_sets;
  int threads;
};
// The first is the reference result: full passes, one thread.
const Variant kVariants[] = {
    {"reference full 1 thread", BackendKind::kReference, false, 1},
    {"reference active 1 thread", BackendKind::kReference, true, 1},
    {"reference active 2 threads", BackendKind::kReference, true, 2},
    {"reference active 3 threads", BackendKind::kReference, true, 3},
    {"reference full 3 threads", BackendKind::kReference, false, 3},
    {"opencl full", BackendKind::kOpenCl, false, 1},
    {"opencl active", BackendKind::kOpenCl, true, 1},
};

// A case: a mesh (and its model, for a generated one) and a plan to smooth it with.
struct Case {
  HexMesh mesh;
  bool has_model = false;
  BoundaryModel model;
  SmoothPlan plan;
};

Run smooth(const Case& c, const Variant& v) {
  ThreadsFor threads(v.threads);
  Run r{c.mesh, {}};
  SmoothPlan plan = c.plan;
  plan.active_sets = v.active_sets;
  r.report = smooth_mesh(r.mesh, plan, {}, {v.backend}, c.has_model ? &c.model : nullptr);
  return r;
}

void expect_all_variants_agree(const Case& c) {
  const Run full = smooth(c, kVariants[0]);
  for (const Variant& v : kVariants) {
    const Run r = smooth(c, v);
    EXPECT_TRUE(same_bits(r.mesh.x, full.mesh.x) && same_bits(r.mesh.y, full.mesh.y) &&
                same_bits(r.mesh.z, full.mesh.z))
        << v.name;
    ASSERT_EQ(r.report.phases.size(), full.report.phases.size()) << v.name;
    for (size_t i = 0; i < full.report.phases.size(); ++i) {
      const PhaseReport &a = r.report.phases[i], &b = full.report.phases[i];
      EXPECT_EQ(a.passes, b.passes) << v.name << " " << b.name;
      EXPECT_EQ(a.moves, b.moves) << v.name << " " << b.name;
      if (!v.active_sets) {
        EXPECT_EQ(a.visited, b.visited) << v.name << " " << b.name;
      }
      EXPECT_LE(a.visited, b.visited) << v.name << " " << b.name;
    }
  }
}

Case generated(const std::string& example, int cells) {
  Case c;
  const Geometry g =
      load_geometry(std::string(HEXSMOOTH_SOURCE_DIR) + "/examples/" + example + ".json");
  GeneratedMesh gen = generate_hex_mesh(g, size_grid(g, 0, cells));
  c.model = boundary_model(g, gen, false);
  c.has_model = true;
  c.mesh = gen.mesh;
  return c;
}

Case shared_mesh(const std::string& name, Method method) {
  Case c;
  c.mesh = read_mesh(mesquite(name));
  SmoothOptions o;
  o.method = method;
  c.plan = o.plan();
  if (method == Method::kPaper) c.plan.laplace_passes = 40;  // the swapped-buffer path, often
  return c;
}

struct GeneratedCase {
  const char* example;
  int cells;
};

class ActiveSetsGenerated : public ::testing::TestWithParam<GeneratedCase> {};

TEST_P(ActiveSetsGenerated, SameBitsAsFullPasses) {
  expect_all_variants_agree(generated(GetParam().example, GetParam().cells));
}

INSTANTIATE_TEST_SUITE_P(Examples, ActiveSetsGenerated,
                         ::testing::Values(GeneratedCase{"rimmed-hole", 24},
                                           GeneratedCase{"sphere", 16}, GeneratedCase{"tube", 20},
                                           GeneratedCase{"torus", 16},
                                           GeneratedCase{"bracket", 20}),
                         [](const auto& info) {
                           std::string n = info.param.example;
                           for (char& ch : n)
                             if (ch == '-') ch = '_';
                           return n + "_" + std::to_string(info.param.cells);
                         });

class ActiveSetsShared : public ::testing::TestWithParam<const char*> {};

TEST_P(ActiveSetsShared, SameBitsAsFullPassesGuarded) {
  expect_all_variants_agree(shared_mesh(GetParam(), Method::kGuarded));
}

TEST_P(ActiveSetsShared, SameBitsAsFullPassesGuardedRetry) {  // guarded Laplacian passes too
  Case c = shared_mesh(GetParam(), Method::kGuarded);
  c.plan.laplace_retry = true;
  expect_all_variants_agree(c);
}

TEST(ActiveSetsRetry, BracketSameBitsAsFullPasses) {  // guarded passes at boundary nodes too
  Case c = generated("bracket", 16);
  c.plan.laplace_retry = true;
  expect_all_variants_agree(c);
}

TEST_P(ActiveSetsShared, SameBitsAsFullPassesPaper) {
  expect_all_variants_agree(shared_mesh(GetParam(), Method::kPaper));
}

INSTANTIATE_TEST_SUITE_P(Mesquite, ActiveSetsShared,
                         ::testing::Values("pave2.e.vtk", "hex_5_tangled.vtk",
                                           "1000hex-block-internal-bias.vtk",
                                           "large_box_hex_1000.vtk",
                                           "par_original_hex_mesh.1.0.vtk"),
                         [](const auto& info) { return test_name(info.param); });

}  // namespace
}  // namespace hexsmooth
