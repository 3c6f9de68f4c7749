// The OpenCL backend against the reference backend: after the full schedule, coordinates equal
// bit for bit (memcmp), quality summaries equal, and no kernel writes past a buffer, for every
// shared mesh and odd-sized perturbed grids, at work-group sizes 1, 7 and the device default.
#include <gtest/gtest.h>

#include "backend/opencl/devices.hpp"
#include "io/mesh_io.hpp"
#include "mesh/structured_grid.hpp"
#include "quality/quality.hpp"
#include "smooth/smoother.hpp"
#include "test_support.hpp"

namespace hexsmooth {
namespace {

struct Input {
  std::string name;
  HexMesh (*make)();
};

struct Case {
  Input input;
  Method method;
  int work_group;      // 0: device default
  bool retry = false;  // SmoothOptions::laplace_retry (guarded Laplacian passes)
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.input.name << " " << method_name(c.method) << " wg " << c.work_group
      << (c.retry ? " retry" : "");
}

class OpenClMatchesReference : public ::testing::TestWithParam<Case> {};

TEST_P(OpenClMatchesReference, Bitwise) {
  ASSERT_TRUE(have_fp64_device()) << "the tests need an OpenCL fp64 device (PoCL)";
  const Case& c = GetParam();
  const HexMesh input = c.input.make();
  SmoothOptions o;
  o.method = c.method;
  o.laplace_retry = c.retry;
  HexMesh ref = input, dev = input;
  const SmoothReport r1 = smooth_mesh(ref, o, {}, {BackendKind::kReference});
  const SmoothReport r2 = smooth_mesh(dev, o, {}, {BackendKind::kOpenCl, -1, c.work_group});
  ASSERT_EQ(r2.backend, "opencl");
  EXPECT_TRUE(r2.guards_intact);
  EXPECT_TRUE(test::same_bits(ref.x, dev.x));
  EXPECT_TRUE(test::same_bits(ref.y, dev.y));
  EXPECT_TRUE(test::same_bits(ref.z, dev.z));
  for (size_t p = 0; p < r1.phases.size(); ++p) {
    EXPECT_EQ(r1.phases[p].passes, r2.phases[p].passes) << r1.phases[p].name;
    EXPECT_EQ(r1.phases[p].moves, r2.phases[p].moves) << r1.phases[p].name;
  }
  const QualitySummary a = summarize(ref, hex_scaled_jacobians(ref), 0.2);
  const QualitySummary b = summarize(dev, hex_scaled_jacobians(dev), 0.2);
  EXPECT_EQ(a.min_js, b.min_js);
  EXPECT_EQ(a.mean_js, b.mean_js);
  EXPECT_EQ(a.histogram, b.histogram);
  EXPECT_EQ(a.worst, b.worst);
  // The input moved: the comparison is not between two untouched copies.
  EXPECT_FALSE(test::same_bits(input.x, dev.x));
}

HexMesh shared(const char* f) { return read_mesh(test::mesquite(f)); }

const Input kInputs[] = {
    {"hex_5_tangled", [] { return shared("hex_5_tangled.vtk"); }},
    {"pave2", [] { return shared("pave2.e.vtk"); }},
    {"par_original", [] { return shared("par_original_hex_mesh.1.0.vtk"); }},
    {"block_bias", [] { return shared("1000hex-block-internal-bias.vtk"); }},
    {"large_box", [] { return shared("large_box_hex_1000.vtk"); }},
    {"grid_7x9x11", [] { return make_perturbed_grid(7, 9, 11, 0.65, 7); }},
    {"grid_13x5x3", [] { return make_perturbed_grid(13, 5, 3, 0.45, 93); }},
};

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (const Input& in : kInputs)
    for (Method m : {Method::kGuarded, Method::kPaper}) cases.push_back({in, m, 0});
  // Work-group sizes that are not the device's: results must not move a bit.
  for (int wg : {1, 7})
    for (int i : {1, 5}) cases.push_back({kInputs[i], Method::kGuarded, wg});
  cases.push_back({kInputs[6], Method::kPaper, 7});
  // Guarded Laplacian passes: par_original keeps some, pave2 refuses them and goes smart.
  for (int i : {1, 2}) cases.push_back({kInputs[i], Method::kGuarded, 0, true});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(AllInputs, OpenClMatchesReference, ::testing::ValuesIn(all_cases()),
                         [](const auto& info) {
                           return info.param.input.name + "_" + method_name(info.param.method) +
                                  "_wg" + std::to_string(info.param.work_group) +
                                  (info.param.retry ? "_retry" : "");
                         });

}  // namespace
}  // namespace hexsmooth
