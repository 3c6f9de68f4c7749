// STL geometry benchmark: a tessellated sphere of about --triangles triangles (default 1M) written
// as binary STL, then read and built stage by stage (min of --repeat runs, seconds), the closest
// point rate and the grid classification at --cells points along each axis. One JSON line.
//
//   hexsmooth-bench-stl [--triangles 1000000] [--repeat 3] [--cells 64] [--file PART.stl]
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "geometry/stl_shapes.hpp"
#include "geometry/triangle_parts.hpp"
#include "util/timing.hpp"

extern "C" {
#include "common/triangle_geometry.h"
}

using namespace hexsmooth;
using Clock = std::chrono::steady_clock;

namespace {

struct Stages {
  double read = 1e300, clean = 1e300, edges = 1e300, orient = 1e300, features = 1e300, bvh = 1e300,
         caps = 1e300, flatten = 1e300, total = 1e300;
};

// Times one pass through the stages of TriangleSurface's constructor; keeps the fastest of each.
void time_stages(const std::string& path, Stages& best) {
  auto t = Clock::now();
  auto lap = [&t](double& slot) {
    slot = std::min(slot, seconds_since(t));
    t = Clock::now();
  };
  const auto t0 = t;
  const IndexedTriangles in = read_stl(path);
  lap(best.read);
  SurfaceReport report;
  tri::Soup soup = tri::clean_triangles(in, report);
  lap(best.clean);
  const tri::EdgeTable edges = tri::build_edges(soup);
  lap(best.edges);
  tri::orient_outward(soup, edges, report);
  lap(best.orient);
  const tri::Features f = tri::find_features(soup, edges, {}, report);
  lap(best.features);
  const tri::Bvh bvh = tri::build_hierarchies(soup, f.patch, report.patches);
  lap(best.bvh);
  const tri::WindingTree winding = tri::build_winding_tree(soup, bvh);
  lap(best.caps);
  std::vector<double> reals;
  std::vector<int> ints;
  tri::flatten(soup, f, bvh, reals, ints);
  lap(best.flatten);
  best.total = std::min(best.total, seconds_since(t0));
}

}  // namespace

int main(int argc, char** argv) {
  long triangles = 1000000;
  int repeat = 3, cells = 64;
  std::string path;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--triangles"))
      triangles = std::atol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--repeat"))
      repeat = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--cells"))
      cells = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--file"))
      path = argv[i + 1];
    else {
      std::fprintf(stderr, "hexsmooth-bench-stl: %s: unknown option\n", argv[i]);
      return 2;
    }
  }
  std::string made;
  if (path.empty()) {  // rings x 2 rings segments: 4 rings^2 triangles
    const int rings = std::max(2, static_cast<int>(std::lround(std::sqrt(triangles / 4.0))));
    made = "/tmp/hexsmooth-bench-sphere-" + std::to_string(getpid()) + ".stl";
    std::ofstream(made, std::ios::binary)
        << test::binary_stl(test::sphere_facets(1.0, rings, 2 * rings));
    path = made;
  }
  try {
    Stages s;
    for (int r = 0; r < repeat; ++r) time_stages(path, s);
    const TriangleSurface surface(read_stl(path));
    // Closest points at random-looking points of the box, and a grid classification.
    const auto lo = surface.lo(), hi = surface.hi();
    const int queries = 100000;
    auto t = Clock::now();
    double sink = 0.0;
    for (int i = 0; i < queries; ++i) {
      double p[3], q[3] = {0.0, 0.0, 0.0};
      for (int a = 0; a < 3; ++a)
        p[a] = lo[a] + (hi[a] - lo[a]) * std::fmod(0.618034 * (i * 3 + a + 1), 1.0);
      int tri;
      hs_tri_closest(surface.reals().data(), surface.ints().data(), -1, p, q, &tri);
      sink += q[0];
    }
    const double closest_s = seconds_since(t);
    const double h = (hi[0] - lo[0]) / (cells - 1);
    t = Clock::now();
    const std::vector<double> phi =
        surface.phi_on_grid({lo[0], lo[1], lo[2]}, h, {cells, cells, cells}, h);
    const double grid_s = seconds_since(t);
    std::printf(
        "{\"file\": \"%s\", \"triangles\": %d, \"read_s\": %.3f, \"clean_s\": %.3f, \"edges_s\": "
        "%.3f, "
        "\"orient_s\": %.3f, \"features_s\": %.3f, \"bvh_s\": %.3f, \"winding_tree_s\": %.3f, "
        "\"flatten_s\": %.3f, \"read_to_buffers_s\": %.3f, \"read_plus_bvh_s\": %.3f, "
        "\"closest_per_s\": %.0f, \"grid_points\": %d, \"grid_s\": %.3f, \"volume\": %.9f, "
        "\"sink\": %g}\n",
        made.empty() ? path.c_str() : "generated sphere", surface.report().triangles, s.read,
        s.clean, s.edges, s.orient, s.features, s.bvh, s.caps, s.flatten, s.total, s.read + s.bvh,
        queries / closest_s, cells * cells * cells, grid_s, surface.report().volume, sink + phi[0]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hexsmooth-bench-stl: %s\n", e.what());
    if (!made.empty()) std::remove(made.c_str());
    return 1;
  }
  if (!made.empty()) std::remove(made.c_str());
  return 0;
}
