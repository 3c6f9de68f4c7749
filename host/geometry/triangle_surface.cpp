#include "geometry/triangle_surface.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geometry/triangle_parts.hpp"
#include "util/errors.hpp"

extern "C" {
#include "common/triangle_geometry.h"
}

namespace hexsmooth {
namespace {

// The device buffers index with int: keep every offset well inside it.
constexpr int kMaxTriangles = 100000000;

// A lower bound of the distance from p to the surface, above `radius`; 0 as soon as a triangle
// lies within radius. Cheaper than the closest point where all triangles are about equally far
// (inside a sphere), which the blocks of phi_on_grid often are.
double distance_beyond(const tri::Soup& s, const tri::Bvh& bvh, const double p[3], double radius) {
  double bound = HUGE_VAL;
  std::vector<int> stack = {bvh.roots[0]};
  while (!stack.empty()) {
    const int node = stack.back();
    stack.pop_back();
    const std::array<double, 6>& box = bvh.boxes[node];
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double d = std::max({box[a] - p[a], p[a] - box[3 + a], 0.0});
      d2 += d * d;
    }
    if (d2 > radius * radius) {
      bound = std::min(bound, std::sqrt(d2));
      continue;
    }
    const std::array<int, 4>& n = bvh.nodes[node];
    if (n[3] == 0) {
      stack.push_back(n[1]);
      stack.push_back(n[0]);
      continue;
    }
    for (int i = n[2]; i < n[2] + n[3]; ++i) {
      const tri::Tri& t = s.tris[bvh.items[i]];
      double q[3];
      hs_tri_closest_on_triangle(p, s.v(t[0]), s.v(t[1]), s.v(t[2]), q);
      const double d = std::sqrt(hs_tri_dist2(p, q));
      if (d <= radius) return 0.0;
      bound = std::min(bound, d);
    }
  }
  return bound;
}

}  // namespace

std::string SurfaceReport::summary() const {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%d triangles (%d degenerate and %d duplicate dropped), %d open edges, %d "
                "non-manifold edges, %d flipped triangles, %d of %d shells turned over; %d "
                "patches, %d curves, %d vertices; volume %.10g",
                triangles, degenerate, duplicate, open_edges, nonmanifold_edges, flipped,
                inverted_components, components, patches, curves, feature_vertices, volume);
  return buf;
}

TriangleSurface::TriangleSurface(const IndexedTriangles& input, const TriangleSurfaceOptions& opt) {
  if (input.triangle_count() > kMaxTriangles)
    throw InputError(input.origin + ": " + std::to_string(input.triangle_count()) +
                     " triangles, more than the " + std::to_string(kMaxTriangles) +
                     " a surface may have");
  auto impl = std::make_unique<Impl>();
  impl->soup = tri::clean_triangles(input, report_);
  if (impl->soup.tris.empty())
    throw InputError(input.origin + ": no triangle of positive area (" +
                     std::to_string(report_.input_triangles) + " given)");
  const tri::EdgeTable edges = tri::build_edges(impl->soup);
  tri::orient_outward(impl->soup, edges, report_);
  impl->features = tri::find_features(impl->soup, edges, opt, report_);
  impl->bvh = tri::build_hierarchies(impl->soup, impl->features.patch, report_.patches);
  impl->winding = tri::build_winding_tree(impl->soup, impl->bvh);
  tri::flatten(impl->soup, impl->features, impl->bvh, reals_, ints_);
  const std::array<double, 6>& root = impl->bvh.boxes[impl->bvh.roots[0]];
  lo_ = {root[0], root[1], root[2]};
  hi_ = {root[3], root[4], root[5]};
  impl_ = std::move(impl);
}

TriangleSurface::~TriangleSurface() = default;
TriangleSurface::TriangleSurface(TriangleSurface&&) noexcept = default;
TriangleSurface& TriangleSurface::operator=(TriangleSurface&&) noexcept = default;

const std::vector<double>& TriangleSurface::vertices() const { return impl_->soup.xyz; }
const std::vector<std::array<int, 3>>& TriangleSurface::triangles() const {
  return impl_->soup.tris;
}
const std::vector<int>& TriangleSurface::triangle_patch() const { return impl_->features.patch; }
const std::vector<FeatureCurve>& TriangleSurface::curves() const { return impl_->features.curves; }
const std::vector<FeatureVertex>& TriangleSurface::feature_vertices() const {
  return impl_->features.vertices;
}

double TriangleSurface::winding_number(const double p[3]) const {
  return tri::winding_number(impl_->soup, impl_->bvh, impl_->winding, p);
}

double TriangleSurface::phi(const double p[3], double grad[3], int* patch) const {
  const double d = hs_tri_unsigned_distance(reals_.data(), ints_.data(), p, grad, patch);
  if (!(d > 0.0) || !inside(p)) return d;  // on the surface grad is the outward normal already
  for (int a = 0; a < 3; ++a) grad[a] = -grad[a];
  return -d;
}

std::vector<double> TriangleSurface::phi_on_grid(const std::array<double, 3>& origin, double h,
                                                 const std::array<int, 3>& dims,
                                                 double band) const {
  std::array<std::vector<double>, 3> axes;
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < dims[a]; ++i) axes[a].push_back(origin[a] + h * i);
  return phi_on_grid(axes, band);
}

std::vector<double> TriangleSurface::phi_on_grid(const std::array<std::vector<double>, 3>& axes,
                                                 double band) const {
  struct Block {
    int lo[3], hi[3];  // point index ranges [lo, hi)
    double sign;       // -1 inside, +1 outside, 0 not known yet
  };
  const int dims[3] = {int(axes[0].size()), int(axes[1].size()), int(axes[2].size())};
  const size_t nx = dims[0], ny = dims[1];
  std::vector<double> phi(nx * ny * static_cast<size_t>(dims[2]), 0.0);
  auto at = [&](int i, int j, int k) -> double& { return phi[i + nx * (j + ny * k)]; };
  std::vector<Block> todo;
  if (dims[0] > 0 && dims[1] > 0 && dims[2] > 0)
    todo.push_back({{0, 0, 0}, {dims[0], dims[1], dims[2]}, 0.0});
  while (!todo.empty()) {
    Block b = todo.back();
    todo.pop_back();
    double c[3], r2 = 0.0, longest = 0.0;
    int axis = -1;
    for (int a = 0; a < 3; ++a) {
      const double first = axes[a][b.lo[a]], last = axes[a][b.hi[a] - 1];
      c[a] = b.hi[a] - b.lo[a] == 1 ? first : 0.5 * (first + last);
      r2 += 0.25 * (last - first) * (last - first);
      if (b.hi[a] - b.lo[a] > 1 && (axis < 0 || last - first > longest))
        axis = a, longest = last - first;
    }
    const double r = std::sqrt(r2);
    if (axis < 0) {  // one point: its distance, and its sign if not known
      double g[3];
      int patch;
      at(b.lo[0], b.lo[1], b.lo[2]) =
          b.sign == 0.0
              ? this->phi(c, g, &patch)
              : b.sign * hs_tri_unsigned_distance(reals_.data(), ints_.data(), c, g, &patch);
      continue;
    }
    const double d = distance_beyond(impl_->soup, impl_->bvh, c, r + band);
    if (b.sign == 0.0 && d > r) b.sign = inside(c) ? -1.0 : 1.0;  // no surface in the block
    if (d > r + band) {  // every point at least d - r > band away
      for (int k = b.lo[2]; k < b.hi[2]; ++k)
        for (int j = b.lo[1]; j < b.hi[1]; ++j)
          for (int i = b.lo[0]; i < b.hi[0]; ++i) at(i, j, k) = b.sign * (d - r);
      continue;
    }
    if (b.sign == 0.0 && distance_beyond(impl_->soup, impl_->bvh, c, r) > r)
      b.sign = inside(c) ? -1.0 : 1.0;
    Block low = b, high = b;
    low.hi[axis] = high.lo[axis] = b.lo[axis] + (b.hi[axis] - b.lo[axis]) / 2;
    todo.push_back(high);
    todo.push_back(low);
  }
  return phi;
}

}  // namespace hexsmooth
