// Fuzz target: the JSON geometry spec parser, then what the parsed program feeds: the grid size
// and the evaluator (phi, gradient and each surface's face function at points of the box), since
// a program the parser accepts must evaluate within the evaluator's fixed stack.
#include "fuzz_support.hpp"
#include "generate/overlay_grid.hpp"
#include "geometry/geometry.hpp"

namespace {

void evaluate_at_box_points(const hexsmooth::Geometry& g) {
  for (int c = 0; c < 27; ++c) {
    const int i[3] = {c % 3, (c / 3) % 3, c / 9};
    double p[3], grad[3];
    for (int d = 0; d < 3; ++d) p[d] = g.lo[d] + 0.5 * i[d] * (g.hi[d] - g.lo[d]);
    int surface = -1;
    g.phi(p, grad, &surface);
    if (surface >= 0 && surface < g.surfaces()) g.surface_distance(surface, p, grad);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hexsmooth;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expect_success_or_input_error([&] {
    const Geometry g = parse_geometry(text, "fuzz.json");
    evaluate_at_box_points(g);
    size_grid(g, 0, 16);
  });
  return 0;
}
