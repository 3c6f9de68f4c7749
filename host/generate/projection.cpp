// Projection (docs/mesh-generation.md, step 8): the outer nodes onto their surfaces, curves and
// vertices with the projection routine the smoother relaxes with (kernels/common/boundary_ops.h),
// under generation's own rule.
#include <algorithm>
#include <cmath>
#include <tuple>

#include "generate/stages.hpp"

extern "C" {
#include "common/boundary_ops.h"
}

namespace hexsmooth {
namespace {

// Up to 60 steps to within 1e-12 of a cell, J J^T singular below 1e-14 of its diagonal's product,
// the step row by row (the bits generation always had; hs_relax_rule is the smoother's).
hs_projection_rule generation_rule(double h) {
  hs_projection_rule rule;
  rule.steps = 60;
  rule.tol = 1e-12 * h;
  rule.det_rel = 1e-14;
  rule.summed = 0;
  return rule;
}

void sort_small(int* v, int n) {  // n <= 3
  for (int i = 1; i < n; ++i)
    for (int j = i; j > 0 && v[j - 1] > v[j]; --j) std::swap(v[j - 1], v[j]);
}

double dist2(const double a[3], const double b[3]) {
  const double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  return d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
}

// Where a projection from p0 landed: the squared jump and how far off the volume's boundary. It
// failed with a jump of more than two cells or more than 1e-9 of a cell off.
struct Landing {
  double jump2, off;
};
Landing landing(const Geometry& g, const double p0[3], const double p[3]) {
  double grad[3];
  int active;
  return {dist2(p, p0), std::fabs(g.phi(p, grad, &active))};
}
// Whether it landed: within two cells, on the boundary.
bool landed(const Landing& l, double h) { return l.jump2 <= 4 * h * h && l.off <= 1e-9 * h; }

// An image's interfaces have no one phi: a node goes onto its surfaces' own functions, failing
// with a jump of more than two cells, and a surface node whose projection fails stays at its grid
// point (the staircase) for smoothing to bring it onto its interface.
bool project_onto_interfaces(const Geometry& g, double h, const int* ids, int level,
                             const double p0[3], double p[3]) {
  std::copy(p0, p0 + 3, p);
  const bool ok = project_onto_faces(g, h, ids, level, p) && dist2(p, p0) <= 4 * h * h;
  if (!ok && level == 1) std::copy(p0, p0 + 3, p);
  return ok || level == 1;
}

}  // namespace

void project_onto_boundary(const Geometry& g, double h, double p[3]) {
  g.project_boundary(generation_rule(h), p);
}

bool project_onto_faces(const Geometry& g, double h, const int* ids, int m, double p[3]) {
  return g.project(ids, m, generation_rule(h), p);
}

bool project_node(const Geometry& g, double h, const SurfaceCounts& around, const double p0[3],
                  int level, double p[3], int ids[3]) {
  const auto by_count = ranked_surfaces(around);
  for (int r = 0; r < level; ++r) ids[r] = by_count[r].second;
  sort_small(ids, level);
  if (g.image) return project_onto_interfaces(g, h, ids, level, p0, p);
  std::copy(p0, p0 + 3, p);
  const bool ok = project_onto_faces(g, h, ids, level, p);
  const Landing l = landing(g, p0, p);
  if (level > 1) return ok && landed(l, h);
  // Onto the smooth face of the node's main surface, which cannot snap onto a neighbouring curve
  // the way a Newton walk on the CSG function (with its kinks) can; that walk only where the
  // face's point is not on the boundary.
  if (!ok || l.jump2 > 4 * h * h || l.off > 1e-9 * h) {
    std::copy(p0, p0 + 3, p);
    project_onto_boundary(g, h, p);
  }
  double grad[3];
  g.phi(p, grad, &ids[0]);
  return true;
}

ProjectedNodes project_outer_nodes(const BoundaryView& b, const Classification& c) {
  const HexMesh& m = b.mesh;
  ProjectedNodes out;
  out.placed.resize(m.num_nodes());
  out.kind.assign(m.num_nodes(), NodeKind::kVolume);
  out.entity_key.assign(m.num_nodes(), {-1, -1, -1});
  out.near_surface.assign(m.num_nodes(), -1);
  for (int32_t n = b.pillow.grid_nodes; n < m.num_nodes(); ++n) {
    const double p0[3] = {m.x[n], m.y[n], m.z[n]};
    double p[3];
    int ids[3];
    int lv = c.level[n];
    while (lv > 1 && !project_node(b.g, b.h, c.around[n], p0, lv, p, ids)) --lv, ++out.fallbacks;
    if (lv <= 1) project_node(b.g, b.h, c.around[n], p0, 1, p, ids);
    out.kind[n] = lv <= 1 ? NodeKind::kSurface : lv == 2 ? NodeKind::kCurve : NodeKind::kVertex;
    out.entity_key[n] = {ids[0], lv >= 2 ? ids[1] : -1, lv >= 3 ? ids[2] : -1};
    out.placed[n] = {p[0], p[1], p[2]};
    if (lv <= 1 && c.near_surface[n] != ids[0]) out.near_surface[n] = c.near_surface[n];
  }
  return out;
}

void PlacedNode::put(BytePacker& out) const {
  out.put(rank), out.put(dist2), out.put(gid), out.put(point);
}

PlacedNode PlacedNode::get(ByteUnpacker& in) {
  PlacedNode v;
  v.rank = in.get<int32_t>();
  v.dist2 = in.get<double>(), v.gid = in.get<int64_t>();
  v.point = in.get<std::array<double, 3>>();
  return v;
}

std::set<int64_t> stacked_surface_nodes(std::vector<PlacedNode> all, double h) {
  std::sort(all.begin(), all.end(), [](const PlacedNode& a, const PlacedNode& b) {
    return std::tie(a.rank, a.dist2, a.gid) < std::tie(b.rank, b.dist2, b.gid);
  });
  const double r = 0.25 * h;
  auto bin = [&](const std::array<double, 3>& p, int k) { return int64_t(std::floor(p[k] / r)); };
  std::map<std::array<int64_t, 3>, std::vector<const PlacedNode*>> kept;
  std::set<int64_t> stacked;
  for (const PlacedNode& v : all) {
    const std::array<int64_t, 3> c = {bin(v.point, 0), bin(v.point, 1), bin(v.point, 2)};
    bool clash = false;
    for (int64_t i = c[0] - 1; i <= c[0] + 1 && !clash; ++i)
      for (int64_t j = c[1] - 1; j <= c[1] + 1 && !clash; ++j)
        for (int64_t k = c[2] - 1; k <= c[2] + 1 && !clash; ++k) {
          const auto it = kept.find({i, j, k});
          if (it == kept.end()) continue;
          for (const PlacedNode* o : it->second)
            clash |= within_quarter_cell(v.point.data(), o->point.data(), h);
        }
    if (clash && v.rank == 1)
      stacked.insert(v.gid);
    else
      kept[c].push_back(&v);
  }
  return stacked;
}

int spread_stacked_surface_nodes(const GenerationScope& scope, const BoundaryView& b,
                                 const Classification& c, ProjectedNodes& projected) {
  if (b.g.image) return 0;
  const HexMesh& m = b.mesh;
  std::vector<PlacedNode> mine;
  for (int32_t n = b.pillow.grid_nodes; n < m.num_nodes(); ++n) {
    if (!b.pillow.speaks_for(n)) continue;
    const double p0[3] = {m.x[n], m.y[n], m.z[n]};
    const auto& p = projected.placed[n];
    mine.push_back({projected.kind[n] == NodeKind::kSurface ? 1 : 0, dist2(p.data(), p0),
                    m.node_gid[n], p});
  }
  const std::set<int64_t> stacked = stacked_surface_nodes(gather_records(scope, mine), b.h);
  int moved = 0;
  for (int32_t n = b.pillow.grid_nodes; n < m.num_nodes(); ++n) {
    if (projected.kind[n] != NodeKind::kSurface || !stacked.count(m.node_gid[n])) continue;
    const double p0[3] = {m.x[n], m.y[n], m.z[n]};
    for (const auto& [faces, surface] : ranked_surfaces(c.around[n])) {
      if (surface == projected.entity_key[n][0]) continue;
      double p[3] = {p0[0], p0[1], p0[2]};
      if (!project_onto_faces(b.g, b.h, &surface, 1, p)) continue;
      if (!landed(landing(b.g, p0, p), b.h)) continue;
      projected.placed[n] = {p[0], p[1], p[2]};
      projected.entity_key[n] = {surface, -1, -1};
      moved += b.pillow.speaks_for(n);
      break;
    }
  }
  return moved;
}

}  // namespace hexsmooth
