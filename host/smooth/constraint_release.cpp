#include "smooth/constraint_release.hpp"

#include <algorithm>
#include <cmath>

extern "C" {
#include "common/boundary_ops.h"
#include "common/node_ops.h"
}

namespace hexsmooth {

std::vector<uint8_t> nodes_to_release(const HexMesh& mesh, const MeshAdjacency& adj,
                                      const std::vector<double>& hex_js, int round,
                                      const ShareFlags& share) {
  const int32_t nh = mesh.num_hexes();
  std::vector<uint8_t> hexes(size_t(nh), 0);
  for (int32_t h = 0; h < nh; ++h) hexes[h] = hex_js[h] < HS_UNTANGLE_MARGIN;
  std::vector<uint8_t> nodes = nodes_of(mesh, hexes);
  if (share) share(nodes);
  for (int layer = 1; layer < round; ++layer) {  // round - 1 layers
    add_hexes_around(adj, nodes, hexes);
    nodes = nodes_of(mesh, hexes);
    if (share) share(nodes);
  }
  return nodes;
}

int64_t apply_release(const std::vector<uint8_t>& flags, int round, const HexMesh& mesh,
                      BoundaryModel& model, std::vector<uint8_t>& level,
                      const std::vector<uint8_t>& count) {
  if (!model.releasable) return 0;
  const hs_geometry g = model.geometry.view();
  auto box_side = [&](int s) {
    return g.kind == HS_GEOMETRY_LABELS && s >= 0 && hs_label_is_side(g.ints, s);
  };
  int64_t changed = 0;
  for (int32_t n = 0; n < mesh.num_nodes(); ++n) {
    const uint8_t k = model.kind[n];
    if (!flags[n] || mesh.fixed[n] || (k != HS_KIND_SURFACE && k != HS_KIND_CURVE)) continue;
    const bool to_volume = round > 0;
    // An image's box sides stay flat: a node on one keeps it, letting go of a curve only.
    const int side = box_side(model.sa[n]) ? model.sa[n] : box_side(model.sb[n]) ? model.sb[n] : -1;
    if (side >= 0 && (to_volume || k == HS_KIND_CURVE)) {
      if (k == HS_KIND_SURFACE && model.sa[n] == side && model.sb[n] < 0) continue;
      model.kind[n] = HS_KIND_SURFACE, model.sa[n] = side, model.sb[n] = -1;
      level[n] = std::max<uint8_t>(level[n], kToSurface);
      changed += count.empty() || count[n];
      continue;
    }
    if (!to_volume && k == HS_KIND_SURFACE) continue;
    model.kind[n] = to_volume ? HS_KIND_FREED : HS_KIND_SURFACE;
    // sa: the surface it keeps, or stays near; sb (a curve node's, or a surface node's near
    // curve): the curve it stays near (hs_relax)
    level[n] = std::max<uint8_t>(level[n], to_volume ? kToVolume : kToSurface);
    changed += count.empty() || count[n];
  }
  return changed;
}

namespace {

double distance(const double a[3], const double b[3]) {
  const double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

// Where node n at p belongs on the curve or surface it was on (`original`): its projection there,
// false (q = p) where the projection does not converge. An image's entity is the zero set of its
// fields' differences where that projection converges, else the restricted one's (it may slide
// on to other interfaces); where both fail the point they stopped at can be voxels away (a step
// where a field is flat), nowhere a node belongs.
bool entity_point(const hs_geometry& g, const BoundaryModel& original, int32_t n, const double p[3],
                  double q[3]) {
  const int kind = original.kind[n];
  q[0] = p[0], q[1] = p[1], q[2] = p[2];
  const hs_projection_rule rule = hs_relax_rule(original.cell_size);
  const int ids[2] = {original.sa[n], original.sb[n]};
  const int m = kind == HS_KIND_CURVE ? 2 : 1;
  if (g.kind == HS_GEOMETRY_LABELS && hs_project_face_functions(&g, ids, m, rule, q)) return true;
  q[0] = p[0], q[1] = p[1], q[2] = p[2];
  const bool on = kind == HS_KIND_CURVE ? hs_geometry_project(&g, ids, 2, rule, q)
                                        : hs_geometry_relax_surface(&g, original.sa[n], rule, q);
  if (!on) q[0] = p[0], q[1] = p[1], q[2] = p[2];
  return on;
}

// The Js of each hex around node n, in the order of its hex list.
void hexes_around(const HexMesh& mesh, const MeshAdjacency& adj, int32_t n,
                  std::vector<double>& js) {
  js.clear();
  for (int32_t i = adj.nh_offsets[n]; i < adj.nh_offsets[n + 1]; ++i)
    js.push_back(hs_hex_js_at(mesh.x.data(), mesh.y.data(), mesh.z.data(), mesh.hex_nodes.data(),
                              adj.nh_hexes[i]));
}

// Node n's step towards q (the whole way, else a half, a quarter, an eighth of it; the whole way
// only where `whole_only`), the longest that keeps each hex around it at least min(its Js now,
// floor); 0 when none does. Leaves the node where it ends up and returns the fraction taken.
// `before` and `after` are scratch, kept by the caller so that no node allocates.
double step_towards(HexMesh& mesh, const MeshAdjacency& adj, int32_t n, const double q[3],
                    double floor, bool whole_only, std::vector<double>& before,
                    std::vector<double>& after) {
  const double p[3] = {mesh.x[n], mesh.y[n], mesh.z[n]};
  hexes_around(mesh, adj, n, before);
  for (double& js : before) js = std::min(js, floor);
  for (double t = 1.0; t >= (whole_only ? 1.0 : 0.125); t *= 0.5) {
    mesh.x[n] = t == 1.0 ? q[0] : p[0] + t * (q[0] - p[0]);
    mesh.y[n] = t == 1.0 ? q[1] : p[1] + t * (q[1] - p[1]);
    mesh.z[n] = t == 1.0 ? q[2] : p[2] + t * (q[2] - p[2]);
    hexes_around(mesh, adj, n, after);
    bool kept = true;
    for (size_t i = 0; i < after.size(); ++i) kept = kept && after[i] >= before[i];
    if (kept) return t;
  }
  mesh.x[n] = p[0], mesh.y[n] = p[1], mesh.z[n] = p[2];
  return 0.0;
}

}  // namespace

int64_t return_released_nodes(HexMesh& mesh, const MeshAdjacency& adj,
                              const std::vector<std::vector<int32_t>>& colours,
                              const BoundaryModel& original, std::vector<uint8_t>& level,
                              double floor, const std::vector<uint8_t>& count,
                              const ShareCoordinates& share) {
  const hs_geometry g = original.geometry.view();
  int64_t moved = 0;
  std::vector<double> before, after;  // step_towards' scratch
  for (const std::vector<int32_t>& colour : colours) {
    for (int32_t n : colour) {
      if (level[n] == kNotReleased || !(count.empty() || count[n])) continue;
      const double p[3] = {mesh.x[n], mesh.y[n], mesh.z[n]};
      double q[3];
      if (!entity_point(g, original, n, p, q)) continue;  // no point to return to
      // A curve node released to its surface is on that surface: a part step towards the curve
      // would take it off it (a chord), so it goes the whole way or stays.
      const double t = step_towards(mesh, adj, n, q, floor, level[n] == kToSurface, before, after);
      moved += t > 0;
      if (t == 1.0) level[n] = kNotReleased;
    }
    if (share) share(mesh);  // the next colour's checks see this one's moves on every rank
  }
  return moved;
}

double largest_entity_distance(const HexMesh& mesh, const BoundaryModel& original,
                               const std::vector<uint8_t>& level, bool released,
                               const std::vector<uint8_t>& count, int64_t* unmeasured) {
  if (!(original.cell_size > 0)) return 0;
  const hs_geometry g = original.geometry.view();
  double worst = 0;
  for (int32_t n = 0; n < mesh.num_nodes(); ++n) {
    const uint8_t k = original.kind[n];
    if (k != HS_KIND_SURFACE && k != HS_KIND_CURVE) continue;
    if ((level[n] != kNotReleased) != released || !(count.empty() || count[n])) continue;
    const double p[3] = {mesh.x[n], mesh.y[n], mesh.z[n]};
    double q[3];
    if (entity_point(g, original, n, p, q))
      worst = std::max(worst, distance(p, q));
    else if (unmeasured)
      ++*unmeasured;
  }
  return worst / original.cell_size;
}

}  // namespace hexsmooth
