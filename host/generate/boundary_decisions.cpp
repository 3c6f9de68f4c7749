// The decisions that need the whole boundary (docs/mesh-generation.md, step 7), each as records
// from the nodes and faces this rank speaks for, gathered from every rank, and one decision that
// every rank takes the same from all of them (ties broken by global id).
#include <algorithm>

#include "generate/stages.hpp"
#include "geometry/image_geometry.hpp"

namespace hexsmooth {
namespace {

double dist2(const double a[3], const double b[3]) {
  const double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  return d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
}

// The three best surfaces of a node, sorted.
std::array<int, 3> vertex_key(const SurfaceCounts& around) {
  const auto by_count = ranked_surfaces(around);
  std::array<int, 3> ids = {by_count[0].second, by_count[1].second, by_count[2].second};
  std::sort(ids.begin(), ids.end());
  return ids;
}

// A curve node's two main surfaces, sorted; {-1, -1} for a surface node.
std::array<int, 2> curve_key(const Classification& c, int32_t n) {
  if (c.level[n] < 2) return {-1, -1};
  const auto r = ranked_surfaces(c.around[n]);
  return {std::min(r[0].second, r[1].second), std::max(r[0].second, r[1].second)};
}

}  // namespace

void VertexCandidate::put(BytePacker& out) const {
  out.put(surfaces), out.put(dist2), out.put(gid), out.put(point);
}

VertexCandidate VertexCandidate::get(ByteUnpacker& in) {
  VertexCandidate v;
  v.surfaces = in.get<std::array<int, 3>>();
  v.dist2 = in.get<double>(), v.gid = in.get<int64_t>();
  v.point = in.get<std::array<double, 3>>();
  return v;
}

namespace {

// Calls add(n, p0, p, ids) for each outer node at `level` (3 vertex, 2 curve) that this rank
// speaks for and that projects onto its entity: p0 where it is, p the projection, ids the surfaces.
template <class Add>
void for_each_projected_node(const BoundaryView& b, const Classification& c, int level, Add&& add) {
  const HexMesh& m = b.mesh;
  for (int32_t n = b.pillow.grid_nodes; n < m.num_nodes(); ++n) {
    const double p0[3] = {m.x[n], m.y[n], m.z[n]};
    double p[3];
    int ids[3];
    if (c.level[n] != level || !b.pillow.speaks_for(n) ||
        !project_node(b.g, b.h, c.around[n], p0, level, p, ids))
      continue;
    add(n, p0, p, ids);
  }
}

// Of a node's surfaces, the one its grid point is nearest to (ties: the lower id): where a
// crowded node of an image goes, rather than its main surface by count, which may put it back on
// the curve beside the node that kept it. A node that two materials share belongs on an interface
// between materials (on the box's side or the void's, it would leave their interface).
int nearest_surface(const BoundaryView& b, const SurfaceCounts& around, int32_t n) {
  const bool shared = std::any_of(around.begin(), around.end(),
                                  [&](const auto& e) { return between_materials(b.g, e.first); });
  int best = around.begin()->first;
  double best_d2 = -1;
  for (const auto& [surface, count] : around) {
    if (shared && !between_materials(b.g, surface)) continue;
    double p[3] = {b.mesh.x[n], b.mesh.y[n], b.mesh.z[n]};
    const double p0[3] = {p[0], p[1], p[2]};
    if (!project_onto_faces(b.g, b.h, &surface, 1, p)) continue;
    const double d2 = dist2(p, p0);
    if (best_d2 < 0 || d2 < best_d2) best_d2 = d2, best = surface;
  }
  return best;
}

// For an image's node that leaves a curve for `surface`: the curve's other surface (its two main
// surfaces `key`), which with `surface` makes the curve again; an interface between materials
// first, never a side coplanar with `surface`.
int near_curve_surface(const BoundaryView& b, const std::array<int, 2>& key, int surface) {
  if (key[0] < 0) return -1;
  if (key[0] == surface) return key[1];
  if (key[1] == surface) return key[0];
  if (between_materials(b.g, key[0])) return key[0];
  if (between_materials(b.g, key[1])) return key[1];
  return -1;
}

}  // namespace

std::vector<VertexCandidate> vertex_candidates(const BoundaryView& b, const Classification& c) {
  std::vector<VertexCandidate> mine;
  for_each_projected_node(
      b, c, 3, [&](int32_t n, const double* p0, const double* p, const int* ids) {
        mine.push_back(
            {{ids[0], ids[1], ids[2]}, dist2(p, p0), b.mesh.node_gid[n], {p[0], p[1], p[2]}});
      });
  return mine;
}

NearestToVertex nearest_to_each_vertex(const std::vector<VertexCandidate>& all, double h) {
  std::map<std::array<int, 3>, const VertexCandidate*> best;
  for (const VertexCandidate& v : all) {
    const auto it = best.find(v.surfaces);
    if (it == best.end() || std::make_pair(v.dist2, v.gid) <
                                std::make_pair(it->second->dist2, it->second->gid))
      best[v.surfaces] = &v;
  }
  std::vector<const VertexCandidate*> winners;
  for (const auto& [key, v] : best) winners.push_back(v);
  std::sort(winners.begin(), winners.end(), [](const VertexCandidate* a, const VertexCandidate* b) {
    return std::make_pair(a->dist2, a->gid) < std::make_pair(b->dist2, b->gid);
  });
  NearestToVertex nearest;
  std::vector<const VertexCandidate*> kept;
  for (const VertexCandidate* v : winners) {
    const bool clash = std::any_of(kept.begin(), kept.end(), [&](const VertexCandidate* k) {
      return within_quarter_cell(v->point.data(), k->point.data(), h);
    });
    if (clash) continue;
    kept.push_back(v);
    nearest[v->surfaces] = {v->dist2, v->gid};
  }
  return nearest;
}

std::vector<std::array<double, 3>> keep_one_node_per_vertex(const GenerationScope& scope,
                                                            const BoundaryView& b,
                                                            Classification& c) {
  const std::vector<VertexCandidate> all = gather_records(scope, vertex_candidates(b, c));
  const NearestToVertex nearest = nearest_to_each_vertex(all, b.h);
  for (int32_t n = b.pillow.grid_nodes; n < b.mesh.num_nodes(); ++n) {
    if (c.level[n] != 3) continue;
    const auto it = nearest.find(vertex_key(c.around[n]));
    if (it == nearest.end() || it->second.second != b.mesh.node_gid[n]) c.level[n] = 2;
  }
  std::vector<std::array<double, 3>> kept;
  for (const VertexCandidate& v : all) {
    const auto it = nearest.find(v.surfaces);
    if (it != nearest.end() && it->second.second == v.gid) kept.push_back(v.point);
  }
  return kept;
}

void CurveCandidate::put(BytePacker& out) const {
  out.put(surfaces), out.put(dist2), out.put(gid), out.put(point);
}

CurveCandidate CurveCandidate::get(ByteUnpacker& in) {
  CurveCandidate v;
  v.surfaces = in.get<std::array<int, 2>>();
  v.dist2 = in.get<double>(), v.gid = in.get<int64_t>();
  v.point = in.get<std::array<double, 3>>();
  return v;
}

std::vector<CurveCandidate> curve_candidates(const BoundaryView& b, const Classification& c) {
  std::vector<CurveCandidate> mine;
  for_each_projected_node(
      b, c, 2, [&](int32_t n, const double* p0, const double* p, const int* ids) {
        mine.push_back({{ids[0], ids[1]}, dist2(p, p0), b.mesh.node_gid[n], {p[0], p[1], p[2]}});
      });
  return mine;
}

std::set<int64_t> crowded_curve_nodes(const std::vector<CurveCandidate>& all,
                                      const std::vector<std::array<double, 3>>& vertices,
                                      double h) {
  std::map<std::array<int, 2>, std::vector<const CurveCandidate*>> on_curve;
  for (const CurveCandidate& c : all) on_curve[c.surfaces].push_back(&c);
  std::set<int64_t> crowded;
  for (auto& [key, nodes] : on_curve) {
    std::sort(nodes.begin(), nodes.end(), [](const CurveCandidate* a, const CurveCandidate* b) {
      return a->dist2 != b->dist2 ? a->dist2 < b->dist2 : a->gid < b->gid;
    });
    std::vector<const CurveCandidate*> kept;
    for (const CurveCandidate* c : nodes) {
      bool clash = false;
      for (const auto& v : vertices) clash |= within_quarter_cell(c->point.data(), v.data(), h);
      for (const CurveCandidate* k : kept)
        clash |= within_quarter_cell(c->point.data(), k->point.data(), h);
      if (clash)
        crowded.insert(c->gid);
      else
        kept.push_back(c);
    }
  }
  return crowded;
}

int keep_one_node_per_curve_point(const GenerationScope& scope, const BoundaryView& b,
                                  const std::vector<std::array<double, 3>>& vertices,
                                  Classification& c) {
  const std::set<int64_t> crowded =
      crowded_curve_nodes(gather_records(scope, curve_candidates(b, c)), vertices, b.h);
  int changed = 0;
  for (int32_t n = b.pillow.grid_nodes; n < b.mesh.num_nodes(); ++n) {
    if (c.level[n] != 2 || !crowded.count(b.mesh.node_gid[n])) continue;
    const std::array<int, 2> key = curve_key(c, n);
    c.level[n] = 1, ++changed;
    if (!b.g.image) continue;
    const int surface = nearest_surface(b, c.around[n], n);
    c.around[n] = {{surface, 1}};
    c.near_surface[n] = near_curve_surface(b, key, surface);
  }
  return changed;
}

void CurveQuad::put(BytePacker& out) const {
  out.put(face_gid), out.put(surface);
  for (const QuadCorner& q : corners) out.put(q.gid), out.put(q.level), out.put(q.curve);
}

CurveQuad CurveQuad::get(ByteUnpacker& in) {
  CurveQuad quad;
  quad.face_gid = in.get<int64_t>();
  quad.surface = in.get<int32_t>();
  for (QuadCorner& q : quad.corners) {
    q.gid = in.get<int64_t>();
    q.level = in.get<int>();
    q.curve = in.get<std::array<int, 2>>();
  }
  return quad;
}

std::vector<CurveQuad> quads_with_curve_nodes(const BoundaryView& b, const Classification& c) {
  std::vector<CurveQuad> mine;
  for (size_t f = 0; f < b.faces.size(); ++f) {
    if (!b.faces.owned[f]) continue;
    bool curve = false;
    for (int32_t n : b.faces.nodes[f]) curve |= c.level[b.pillow.outer[n]] == 2;
    if (!curve) continue;
    CurveQuad quad;
    quad.face_gid = b.faces.gid[f];
    quad.surface = c.face_surface[f];
    for (int a = 0; a < 4; ++a) {
      const int32_t o = b.pillow.outer[b.faces.nodes[f][a]];
      quad.corners[a] = {b.mesh.node_gid[o], c.level[o], curve_key(c, o)};
    }
    mine.push_back(quad);
  }
  return mine;
}

Unwrapped unwrap_quads(const std::vector<CurveQuad>& all) {
  std::map<int64_t, std::array<int64_t, 4>> quads;  // face gid -> its outer nodes' gids
  std::map<int64_t, int32_t> quad_surface;           // face gid -> its surface
  Unwrapped out;
  std::map<int64_t, int>& lv = out.level;            // gid -> level
  std::map<int64_t, std::array<int, 2>> key_of;     // gid -> its two main surfaces
  for (const CurveQuad& quad : all) {
    quad_surface[quad.face_gid] = quad.surface;
    for (int a = 0; a < 4; ++a) {
      const QuadCorner& q = quad.corners[a];
      quads[quad.face_gid][a] = q.gid;
      lv[q.gid] = q.level;
      key_of[q.gid] = q.curve;
    }
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& [f, q] : quads)
      for (int a = 0; a < 4; ++a) {
        const int64_t mid = q[a], prev = q[(a + 3) % 4], next = q[(a + 1) % 4];
        if (lv[mid] != 2 || lv[prev] < 2 || lv[next] < 2) continue;
        const bool prev_on = lv[prev] == 3 || key_of[prev] == key_of[mid];
        const bool next_on = lv[next] == 3 || key_of[next] == key_of[mid];
        if (prev_on && next_on) lv[mid] = 1, out.surface[mid] = quad_surface[f], changed = true;
      }
  }
  return out;
}

int unwrap_quads_around_curves(const GenerationScope& scope, const BoundaryView& b,
                               Classification& c) {
  const Unwrapped u = unwrap_quads(gather_records(scope, quads_with_curve_nodes(b, c)));
  int changed = 0;
  for (int32_t n = b.pillow.grid_nodes; n < b.mesh.num_nodes(); ++n) {
    const int64_t gid = b.mesh.node_gid[n];
    const auto it = u.level.find(gid);
    if (it == u.level.end() || it->second == c.level[n]) continue;
    const std::array<int, 2> key = curve_key(c, n);
    c.level[n] = it->second, ++changed;
    const auto s = u.surface.find(gid);
    if (!b.g.image || s == u.surface.end()) continue;
    c.around[n] = {{s->second, 1}};
    c.near_surface[n] = near_curve_surface(b, key, s->second);
  }
  return changed;
}

}  // namespace hexsmooth
