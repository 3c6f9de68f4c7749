// Smoothing benchmark on the shared real meshes: for each mesh and method, the time per phase
// (best of --repeat runs, reading excluded) and the quality before and after, one JSON line each.
//
//   hexsmooth-bench-meshes [--data DIR] [--repeat N] [--method guarded|paper|all]
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "io/mesh_io.hpp"
#include "quality/quality.hpp"
#include "smooth/smoother.hpp"
#include "util/errors.hpp"

using namespace hexsmooth;

namespace {

struct Case {
  const char* file;
  double mesquite_min_js, mesquite_seconds;  // ShapeImprover, tests/data/mesquite/README.md
};

const Case kCases[] = {{"hex_5_tangled.vtk", 0.9989, 0.01},
                       {"pave2.e.vtk", 0.394, 2.3},
                       {"1000hex-block-internal-bias.vtk", 0.9999, 0.48},
                       {"large_box_hex_1000.vtk", 0.974, 0.10},
                       {"par_original_hex_mesh.1.0.vtk", 0, 0}};  // no Mesquite figure

double phase_seconds(const SmoothReport& r, const char* name) {
  for (const PhaseReport& p : r.phases)
    if (p.name == name) return p.seconds;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = std::string(HEXSMOOTH_DATA_DIR) + "/mesquite";
  int repeat = 5;
  std::vector<Method> methods = {Method::kGuarded, Method::kPaper};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--data" && i + 1 < argc)
      data = argv[++i];
    else if (a == "--repeat" && i + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++i]));
    else if (a == "--method" && i + 1 < argc) {
      const std::string m = argv[++i];
      Method one;
      if (m == "all") continue;
      if (!parse_method(m, one)) {
        std::fprintf(stderr, "hexsmooth-bench-meshes: --method %s: unknown method\n", m.c_str());
        return 2;
      }
      methods = {one};
    } else {
      std::fprintf(stderr, "hexsmooth-bench-meshes: %s: unknown option\n", a.c_str());
      return 2;
    }
  }
  try {
    for (const Case& c : kCases) {
      const HexMesh input = read_mesh(data + "/" + c.file);
      const QualitySummary before = summarize(input, hex_scaled_jacobians(input), 0.2);
      for (Method method : methods) {
        SmoothOptions o;
        o.method = method;
        double best_total = 1e300;
        SmoothReport best;
        HexMesh out;
        for (int r = 0; r < repeat; ++r) {
          HexMesh m = input;
          const SmoothReport rep = smooth_mesh(m, o);
          double total = 0;
          for (const PhaseReport& p : rep.phases) total += p.seconds;
          if (total < best_total) best_total = total, best = rep, out = std::move(m);
        }
        const QualitySummary after = summarize(out, hex_scaled_jacobians(out), 0.2);
        const bool known = c.mesquite_seconds > 0;
        const std::string mesquite_min = known ? std::to_string(c.mesquite_min_js) : "null";
        const std::string mesquite_s = known ? std::to_string(c.mesquite_seconds) : "null";
        std::printf(
            "{\"mesh\": \"%s\", \"method\": \"%s\", \"hexes\": %lld, \"setup_s\": %.6f, "
            "\"laplace_s\": %.6f, \"optimize_s\": %.6f, \"total_s\": %.6f, "
            "\"min_js_before\": %.6f, \"mean_js_before\": %.6f, \"inverted_before\": %lld, "
            "\"min_js_after\": %.6f, \"mean_js_after\": %.6f, \"inverted_after\": %lld, "
            "\"mesquite_min_js\": %s, \"mesquite_s\": %s}\n",
            c.file, method_name(method), (long long)before.hexes, phase_seconds(best, "setup"),
            phase_seconds(best, "laplace"), phase_seconds(best, "optimize"), best_total,
            before.min_js, before.mean_js, (long long)before.inverted, after.min_js, after.mean_js,
            (long long)after.inverted, mesquite_min.c_str(), mesquite_s.c_str());
      }
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "hexsmooth-bench-meshes: %s\n", e.what());
    return 2;
  }
  return 0;
}
