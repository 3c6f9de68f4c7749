// Generation + geometry-aware smoothing benchmark on the example geometries: one JSON line per
// example with hexes, time per phase, quality before and after, and the largest |phi| / h left
// on a boundary node.
//
//   hexsmooth-bench-examples [--cells 64] [--backend opencl|reference] [--examples DIR]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "generate/hex_generator.hpp"
#include "quality/quality.hpp"
#include "smooth/smoother.hpp"
#include "util/errors.hpp"

using namespace hexsmooth;

int main(int argc, char** argv) {
  int cells = 64;
  BackendKind backend = BackendKind::kAuto;
  std::string dir = std::string(HEXSMOOTH_SOURCE_DIR) + "/examples";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--cells"))
      cells = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--examples"))
      dir = argv[i + 1];
    else if (!std::strcmp(argv[i], "--backend") && parse_backend(argv[i + 1], backend))
      continue;
    else {
      std::fprintf(stderr, "hexsmooth-bench-examples: %s %s: unknown option\n", argv[i],
                   argv[i + 1]);
      return 2;
    }
  }
  try {
    for (const char* name : {"sphere", "tube", "torus", "bracket", "rimmed-hole"}) {
      const Geometry g = load_geometry(dir + "/" + name + ".json");
      const auto t0 = std::chrono::steady_clock::now();
      GeneratedMesh gen = generate_hex_mesh(g, size_grid(g, 0, cells));
      const double gen_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const QualitySummary before = summarize(gen.mesh, hex_scaled_jacobians(gen.mesh), 0.2);
      const BoundaryModel model = boundary_model(g, gen, false);
      const SmoothReport rep = smooth_mesh(gen.mesh, SmoothOptions{}, {}, {backend}, &model);
      const QualitySummary after = summarize(gen.mesh, hex_scaled_jacobians(gen.mesh), 0.2);
      double worst_phi = 0;
      for (int32_t n = 0; n < gen.mesh.num_nodes(); ++n) {
        if (gen.kind[n] == NodeKind::kVolume) continue;
        const double p[3] = {gen.mesh.x[n], gen.mesh.y[n], gen.mesh.z[n]};
        double grad[3];
        int s;
        worst_phi = std::max(worst_phi, std::fabs(g.phi(p, grad, &s)) / gen.grid.h);
      }
      std::printf(
          "{\"example\": \"%s\", \"cells\": %d, \"backend\": \"%s\", \"hexes\": %d, "
          "\"generate_s\": %.4f",
          name, cells, rep.backend.c_str(), gen.mesh.num_hexes(), gen_s);
      for (const PhaseReport& p : rep.phases)
        std::printf(", \"%s_s\": %.4f", p.name.c_str(), p.seconds);
      std::printf(
          ", \"min_js_before\": %.4f, \"inverted_before\": %lld, \"min_js_after\": %.4f, "
          "\"mean_js_after\": %.4f, \"inverted_after\": %lld, \"max_boundary_phi_over_h\": %.3g}\n",
          before.min_js, (long long)before.inverted, after.min_js, after.mean_js,
          (long long)after.inverted, worst_phi);
      std::fflush(stdout);
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "hexsmooth-bench-examples: %s\n", e.what());
    return 2;
  }
  return 0;
}
