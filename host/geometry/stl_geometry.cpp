#include "geometry/stl_geometry.hpp"

#include <memory>

#include "util/errors.hpp"

namespace hexsmooth {
namespace {

// Generation's inside/outside: the winding number's sign on the distance to the surface.
class WindingPhi final : public HostPhi {
 public:
  explicit WindingPhi(std::shared_ptr<const TriangleSurface> s) : s_(std::move(s)) {}
  double phi(const double p[3], double grad[3], int* surface) const override {
    return s_->phi(p, grad, surface);
  }
  std::vector<double> phi_on_grid(const GridAxes& axes, double band) const override {
    return s_->phi_on_grid(axes, band);
  }

 private:
  std::shared_ptr<const TriangleSurface> s_;
};

std::string stem(const std::string& path) {
  std::string s = path.substr(path.find_last_of('/') + 1);
  return s.substr(0, s.find_last_of('.'));
}

}  // namespace

Geometry stl_geometry(const IndexedTriangles& triangles, const TriangleSurfaceOptions& options) {
  auto surface = std::make_shared<const TriangleSurface>(triangles, options);
  const SurfaceReport& r = surface->report();
  if (r.triangles == 0)
    throw InputError(triangles.origin + ": no triangle with an area: no volume to mesh");
  const std::array<double, 3> lo = surface->lo(), hi = surface->hi();
  const double box = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
  if (!(r.volume > 1e-9 * box))
    throw InputError(triangles.origin + ": the surface encloses no volume (" + r.summary() + ")");
  Geometry g;
  g.name = stem(triangles.origin);
  g.origin = triangles.origin;
  g.buffers.kind = HS_GEOMETRY_TRIANGLES;
  g.buffers.count = r.triangles;
  g.buffers.reals = surface->reals();
  g.buffers.ints.assign(surface->ints().begin(), surface->ints().end());
  for (int s = 0; s < r.patches; ++s) g.surface_names.push_back("patch_" + std::to_string(s));
  g.lo = lo, g.hi = hi;
  g.volume = r.volume;
  g.report = r.summary();
  g.host_phi = std::make_shared<WindingPhi>(surface);
  return g;
}

}  // namespace hexsmooth
