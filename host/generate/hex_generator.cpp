#include "generate/hex_generator.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

#include "util/byte_pack.hpp"
#include "util/errors.hpp"

extern "C" {
#include "common/boundary_ops.h"
}

namespace hexsmooth {
namespace {

// Outward neighbour offset of each face of hs_hex_faces, and its Exodus side number.
constexpr int kFaceDir[6][3] = {{0, 0, -1}, {0, 0, 1}, {0, -1, 0},
                                {1, 0, 0},  {0, 1, 0}, {-1, 0, 0}};
constexpr uint8_t kPillowOuterSide = 6;  // the outer face of a pillow hex is VTK's top = Exodus 6

void sort_small(int* v, int n) {  // n <= 3
  for (int i = 1; i < n; ++i)
    for (int j = i; j > 0 && v[j - 1] > v[j]; --j) std::swap(v[j - 1], v[j]);
}

double norm2(const double v[3]) { return v[0] * v[0] + v[1] * v[1] + v[2] * v[2]; }

// Generation's projection rule (kernels/common/boundary_ops.h): up to 60 steps to within 1e-12 of
// a cell (tol), J J^T singular below 1e-14 of its diagonal's product, the step row by row.
hs_projection_rule generation_rule(double tol) {
  hs_projection_rule rule;
  rule.steps = 60;
  rule.tol = tol;
  rule.det_rel = 1e-14;
  rule.summed = 0;
  return rule;
}

// Newton steps onto phi = 0 along the gradient.
void project_to_surface(const Geometry& g, double p[3], double tol) {
  hs_project_phi(g.program.data(), g.count, generation_rule(tol), p);
}

// Gauss-Newton onto the intersection of face functions (2: a curve, 3: a vertex): the
// least-norm step J^T (J J^T)^-1 f. Returns false when it does not converge.
bool project_to_faces(const Geometry& g, const int* ids, int m, double p[3], double tol) {
  return hs_project_faces(g.program.data(), g.count, ids, m, generation_rule(tol), p) != 0;
}

}  // namespace

GeneratedMesh generate_hex_mesh(const Geometry& g, const GridSize& size,
                                const GenerationPart* part) {
  const OverlayGrid grid = build_overlay_grid(g, size, part ? part->comm : nullptr);
  GeneratedMesh out;
  out.grid = size;
  out.manifold_fixes = grid.manifold_fixes;
  const GridSize& s = size;
  const CellBox region = part ? part->region : CellBox::whole(s);
  const CellBox owned = part ? part->owned : CellBox::whole(s);
  GenerationComm* comm = part ? part->comm : nullptr;
  // Every rank's records, in rank order (just ours without comm).
  auto gather = [&](BytePacker& mine) {
    return comm ? comm->allgather(mine.bytes()) : mine.bytes();
  };
  HexMesh& m = out.mesh;
  out.kept_cells = std::count(grid.keep.begin(), grid.keep.end(), uint8_t(1));
  if (out.kept_cells == 0)
    throw InputError((g.origin.empty() ? g.name : g.origin) +
                     ": no cell is inside the geometry at cell size " + std::to_string(s.h) +
                     " (the volume is empty or thinner than a cell)");

  // Grid nodes used by kept cells of the region, numbered in grid order; global id = grid point
  // index. `local` is indexed by the point's place in the region's box of points.
  const int rx = region.hi[0] - region.lo[0] + 1, ry = region.hi[1] - region.lo[1] + 1,
            rz = region.hi[2] - region.lo[2] + 1;
  auto region_point = [&](int i, int j, int k) {
    return (i - region.lo[0]) +
           int64_t(rx) * ((j - region.lo[1]) + int64_t(ry) * (k - region.lo[2]));
  };
  std::vector<int32_t> local(size_t(rx) * ry * rz, -1);
  for (int k = region.lo[2]; k < region.hi[2]; ++k)
    for (int j = region.lo[1]; j < region.hi[1]; ++j)
      for (int i = region.lo[0]; i < region.hi[0]; ++i) {
        if (!grid.keep[s.cell(i, j, k)]) continue;
        for (int c = 0; c < 8; ++c)
          local[region_point(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2))] = 0;
      }
  std::vector<std::array<int, 3>> grid_ijk;  // per grid node: its point
  for (int k = region.lo[2]; k <= region.hi[2]; ++k)
    for (int j = region.lo[1]; j <= region.hi[1]; ++j)
      for (int i = region.lo[0]; i <= region.hi[0]; ++i) {
        int32_t& l = local[region_point(i, j, k)];
        if (l < 0) continue;
        l = m.num_nodes();
        m.x.push_back(s.origin[0] + i * s.h);
        m.y.push_back(s.origin[1] + j * s.h);
        m.z.push_back(s.origin[2] + k * s.h);
        m.node_gid.push_back(s.point(i, j, k));
        grid_ijk.push_back({i, j, k});
      }
  const int32_t grid_nodes = m.num_nodes();

  // Grid hexes (VTK order) and the boundary faces, outward.
  std::vector<std::array<int32_t, 4>> faces;
  std::vector<int64_t> face_gid;
  std::vector<uint8_t> face_owned;  // its cell is in the owned block
  for (int k = region.lo[2]; k < region.hi[2]; ++k)
    for (int j = region.lo[1]; j < region.hi[1]; ++j)
      for (int i = region.lo[0]; i < region.hi[0]; ++i) {
        const int64_t cell = s.cell(i, j, k);
        if (!grid.keep[cell]) continue;
        const int32_t h[8] = {local[region_point(i, j, k)],
                              local[region_point(i + 1, j, k)],
                              local[region_point(i + 1, j + 1, k)],
                              local[region_point(i, j + 1, k)],
                              local[region_point(i, j, k + 1)],
                              local[region_point(i + 1, j, k + 1)],
                              local[region_point(i + 1, j + 1, k + 1)],
                              local[region_point(i, j + 1, k + 1)]};
        m.hex_nodes.insert(m.hex_nodes.end(), h, h + 8);
        m.hex_gid.push_back(cell);
        for (int f = 0; f < 6; ++f) {
          const int ni = i + kFaceDir[f][0], nj = j + kFaceDir[f][1], nk = k + kFaceDir[f][2];
          const bool inside = ni >= 0 && nj >= 0 && nk >= 0 && ni < s.nx && nj < s.ny &&
                              nk < s.nz && grid.keep[s.cell(ni, nj, nk)];
          if (inside) continue;
          // As hs_hex_faces lists it: right-hand normal pointing out of the volume.
          faces.push_back({h[hs_hex_faces[f][0]], h[hs_hex_faces[f][1]], h[hs_hex_faces[f][2]],
                           h[hs_hex_faces[f][3]]});
          face_gid.push_back(6 * cell + f);
          face_owned.push_back(owned.has_cell(i, j, k));
        }
      }

  // Pillow layer: each boundary grid node gets an outer copy; each boundary face a hex between
  // the face (bottom) and the copies of its nodes (top, the new boundary).
  // Copies are made in grid order, so every node is stored in global-id order.
  std::vector<int32_t> outer(grid_nodes, -1);
  for (const auto& f : faces)
    for (int32_t n : f) outer[n] = 0;
  std::vector<uint8_t> speaks;  // per outer node: this rank speaks for it (its point is owned)
  for (int32_t n = 0; n < grid_nodes; ++n)
    if (outer[n] == 0) {
      outer[n] = m.num_nodes();
      m.x.push_back(m.x[n]), m.y.push_back(m.y[n]), m.z.push_back(m.z[n]);
      m.node_gid.push_back(s.points() + m.node_gid[n]);
      speaks.push_back(owned.owns_point(s, grid_ijk[n][0], grid_ijk[n][1], grid_ijk[n][2]));
    }
  auto speaks_for = [&](int32_t n) { return speaks[n - grid_nodes] != 0; };
  for (size_t b = 0; b < faces.size(); ++b) {
    const auto& f = faces[b];
    // VTK's bottom face (0,1,2,3) has its right-hand normal towards the top (4,5,6,7): here the
    // outward boundary face, with the outer copies above it.
    const int32_t h[8] = {f[0],        f[1],        f[2],        f[3],
                          outer[f[0]], outer[f[1]], outer[f[2]], outer[f[3]]};
    out.boundary_hex.push_back(m.num_hexes());
    m.hex_nodes.insert(m.hex_nodes.end(), h, h + 8);
    m.hex_gid.push_back(s.cells() + face_gid[b]);
  }
  m.fixed.assign(m.num_nodes(), 0);
  for (int32_t n = grid_nodes; n < m.num_nodes(); ++n) m.fixed[n] = 1;
  m.has_fixed_array = true;

  // Surface of each boundary face: the active surface at its centre projected onto the geometry.
  const double tol = 1e-12 * s.h;
  out.boundary_surface.resize(faces.size());
  for (size_t b = 0; b < faces.size(); ++b) {
    double c[3] = {0, 0, 0};
    for (int32_t n : faces[b]) c[0] += m.x[n] / 4, c[1] += m.y[n] / 4, c[2] += m.z[n] / 4;
    project_to_surface(g, c, tol);
    double grad[3];
    int surface;
    g.eval(c, grad, &surface);
    out.boundary_surface[b] = surface;
  }

  // Classify and project the outer nodes by the surfaces of the faces around them.
  std::vector<std::map<int, int>> around(m.num_nodes());  // surface -> faces
  for (size_t b = 0; b < faces.size(); ++b)
    for (int32_t n : faces[b]) ++around[outer[n]][out.boundary_surface[b]];
  out.kind.assign(m.num_nodes(), NodeKind::kVolume);
  out.entity.assign(m.num_nodes(), -1);
  std::map<std::array<int, 2>, int> curve_ids;
  std::map<std::array<int, 3>, int> vertex_ids;
  // The surfaces around a node, most faces first (ties: lower id).
  auto ranked = [&](int32_t n) {
    std::vector<std::pair<int, int>> by_count;  // (-faces, surface)
    for (const auto& [surface, count] : around[n]) by_count.push_back({-count, surface});
    std::sort(by_count.begin(), by_count.end());
    return by_count;
  };
  // Projects p onto the intersection of the node's `level` best surfaces; false if that fails
  // (no convergence, a jump of more than two cells, or off the volume's boundary).
  auto project_level = [&](int32_t n, int level, double p[3], int ids[3]) {
    const auto by_count = ranked(n);
    for (int r = 0; r < level; ++r) ids[r] = by_count[r].second;
    sort_small(ids, level);
    const double p0[3] = {m.x[n], m.y[n], m.z[n]};
    std::copy(p0, p0 + 3, p);
    if (level == 1) {
      // Onto the smooth face of the node's main surface, which cannot snap onto a neighbouring
      // curve the way a Newton walk on the CSG function (with its kinks) can; that walk only
      // where the face's point is not on the boundary.
      double grad[3];
      int active;
      const bool ok = project_to_faces(g, ids, 1, p, tol);
      const double d[3] = {p[0] - p0[0], p[1] - p0[1], p[2] - p0[2]};
      if (!ok || norm2(d) > 4 * s.h * s.h || std::fabs(g.eval(p, grad, &active)) > 1e-9 * s.h) {
        std::copy(p0, p0 + 3, p);
        project_to_surface(g, p, tol);
      }
      g.eval(p, grad, &ids[0]);
      return true;
    }
    const bool ok = project_to_faces(g, ids, level, p, tol);
    const double d[3] = {p[0] - p0[0], p[1] - p0[1], p[2] - p0[2]};
    double grad[3];
    int active;
    return ok && norm2(d) <= 4 * s.h * s.h && std::fabs(g.eval(p, grad, &active)) <= 1e-9 * s.h;
  };
  std::vector<int> level(m.num_nodes(), 0);
  for (int32_t n = grid_nodes; n < m.num_nodes(); ++n)
    level[n] = std::min<int>(3, int(around[n].size()));
  // The decisions below need nodes from all over the boundary: each rank contributes the nodes
  // and faces it speaks for, every rank takes the same decisions from all of them (ties broken
  // by global id), and applies them to the nodes it holds.

  // One node per geometric vertex: where several nodes touch the same three surfaces, the one
  // nearest the vertex keeps it and the others become curve nodes (else they would all land on
  // the same point).
  std::map<std::array<int, 3>, std::pair<double, int64_t>> nearest;  // -> (distance^2, gid)
  {
    BytePacker mine;
    for (int32_t n = grid_nodes; n < m.num_nodes(); ++n) {
      double p[3];
      int ids[3];
      if (level[n] != 3 || !speaks_for(n) || !project_level(n, 3, p, ids)) continue;
      const double d[3] = {p[0] - m.x[n], p[1] - m.y[n], p[2] - m.z[n]};
      mine.put(std::array<int, 3>{ids[0], ids[1], ids[2]}), mine.put(norm2(d));
      mine.put(m.node_gid[n]);
    }
    const std::vector<char> all = gather(mine);
    for (ByteUnpacker in(all); !in.done();) {
      const auto key = in.get<std::array<int, 3>>();
      const std::pair<double, int64_t> cand{in.get<double>(), in.get<int64_t>()};
      auto it = nearest.find(key);
      if (it == nearest.end() || cand < it->second) nearest[key] = cand;
    }
  }
  for (int32_t n = grid_nodes; n < m.num_nodes(); ++n) {
    if (level[n] != 3) continue;
    const auto by_count = ranked(n);
    int ids[3] = {by_count[0].second, by_count[1].second, by_count[2].second};
    sort_small(ids, 3);
    const auto it = nearest.find({ids[0], ids[1], ids[2]});
    if (it == nearest.end() || it->second.second != m.node_gid[n]) level[n] = 2;
  }
  // Likewise along curves: staircase nodes stacked across a curve project onto the same curve
  // point. Per curve, nearest first, a node keeps the curve only where no kept node landed within
  // a quarter cell; the others become surface nodes.
  {
    struct Candidate {
      double dist2;
      int64_t gid;
      std::array<double, 3> point;
    };
    std::map<std::array<int, 2>, std::vector<Candidate>> on_curve;
    BytePacker mine;
    for (int32_t n = grid_nodes; n < m.num_nodes(); ++n) {
      double p[3];
      int ids[3];
      if (level[n] != 2 || !speaks_for(n) || !project_level(n, 2, p, ids)) continue;
      const double d[3] = {p[0] - m.x[n], p[1] - m.y[n], p[2] - m.z[n]};
      mine.put(std::array<int, 2>{ids[0], ids[1]}), mine.put(norm2(d)), mine.put(m.node_gid[n]);
      mine.put(std::array<double, 3>{p[0], p[1], p[2]});
    }
    const std::vector<char> all = gather(mine);
    for (ByteUnpacker in(all); !in.done();) {
      const auto key = in.get<std::array<int, 2>>();
      Candidate c;
      c.dist2 = in.get<double>(), c.gid = in.get<int64_t>();
      c.point = in.get<std::array<double, 3>>();
      on_curve[key].push_back(c);
    }
    std::set<int64_t> demoted;
    for (auto& [key, nodes] : on_curve) {
      std::sort(nodes.begin(), nodes.end(), [](const Candidate& a, const Candidate& b) {
        return a.dist2 != b.dist2 ? a.dist2 < b.dist2 : a.gid < b.gid;
      });
      std::vector<const Candidate*> kept;
      for (const Candidate& c : nodes) {
        bool clash = false;
        for (const Candidate* k : kept) {
          const double d[3] = {c.point[0] - k->point[0], c.point[1] - k->point[1],
                               c.point[2] - k->point[2]};
          clash |= norm2(d) < 0.0625 * s.h * s.h;
        }
        if (clash)
          demoted.insert(c.gid);
        else
          kept.push_back(&c);
      }
    }
    for (int32_t n = grid_nodes; n < m.num_nodes(); ++n)
      if (level[n] == 2 && demoted.count(m.node_gid[n])) level[n] = 1, ++out.projection_fallbacks;
  }
  // A boundary quad must not wrap around a curve: with three of its nodes on one curve it would
  // fold across the edge once projected. The middle one of such a run (both quad neighbours on the
  // same curve) becomes a surface node. Only quads with a curve node take part; they are visited
  // in global face order until nothing changes.
  {
    auto pair_of = [&](int32_t n) {
      if (level[n] < 2) return std::array<int, 2>{-1, -1};
      const auto r = ranked(n);
      return std::array<int, 2>{std::min(r[0].second, r[1].second),
                                std::max(r[0].second, r[1].second)};
    };
    BytePacker mine;
    for (size_t b = 0; b < faces.size(); ++b) {
      if (!face_owned[b]) continue;
      bool curve = false;
      for (int32_t n : faces[b]) curve |= level[outer[n]] == 2;
      if (!curve) continue;
      mine.put(face_gid[b]);
      for (int32_t n : faces[b]) {
        const int32_t o = outer[n];
        mine.put(m.node_gid[o]), mine.put(level[o]), mine.put(pair_of(o));
      }
    }
    const std::vector<char> all = gather(mine);
    std::map<int64_t, std::array<int64_t, 4>> quads;  // face gid -> its outer nodes' gids
    std::map<int64_t, int> lv;                        // gid -> level
    std::map<int64_t, std::array<int, 2>> key_of;     // gid -> its two main surfaces
    for (ByteUnpacker in(all); !in.done();) {
      const int64_t f = in.get<int64_t>();
      for (int a = 0; a < 4; ++a) {
        const int64_t gid = in.get<int64_t>();
        quads[f][a] = gid;
        lv[gid] = in.get<int>();
        key_of[gid] = in.get<std::array<int, 2>>();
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
          if (prev_on && next_on) lv[mid] = 1, changed = true;
        }
    }
    for (int32_t n = grid_nodes; n < m.num_nodes(); ++n) {
      const auto it = lv.find(m.node_gid[n]);
      if (it != lv.end() && it->second != level[n])
        level[n] = it->second, ++out.projection_fallbacks;
    }
  }
  // Final projection; curves and vertices are numbered in the order of their surface ids.
  std::vector<std::array<double, 3>> placed(m.num_nodes());
  std::vector<std::array<int, 3>> entity_key(m.num_nodes(), {-1, -1, -1});
  for (int32_t n = grid_nodes; n < m.num_nodes(); ++n) {
    double p[3];
    int ids[3];
    int lv = level[n];
    while (lv > 1 && !project_level(n, lv, p, ids)) --lv, ++out.projection_fallbacks;
    if (lv <= 1) project_level(n, 1, p, ids);
    out.kind[n] = lv <= 1 ? NodeKind::kSurface : lv == 2 ? NodeKind::kCurve : NodeKind::kVertex;
    entity_key[n] = {ids[0], lv >= 2 ? ids[1] : -1, lv >= 3 ? ids[2] : -1};
    placed[n] = {p[0], p[1], p[2]};
  }
  {
    BytePacker mine;
    for (int32_t n = grid_nodes; n < m.num_nodes(); ++n)
      if (out.kind[n] != NodeKind::kSurface && speaks_for(n)) mine.put(entity_key[n]);
    const std::vector<char> all = gather(mine);
    for (ByteUnpacker in(all); !in.done();) {
      const auto k = in.get<std::array<int, 3>>();
      if (k[2] >= 0)
        vertex_ids.emplace(k, 0);
      else
        curve_ids.emplace(std::array<int, 2>{k[0], k[1]}, 0);
    }
    int next = 0;
    for (auto& [k, id] : curve_ids) id = next++;
    next = 0;
    for (auto& [k, id] : vertex_ids) id = next++;
  }
  for (int32_t n = grid_nodes; n < m.num_nodes(); ++n) {
    // A node on the region's edge (not all its faces here; never used) may name a curve or
    // vertex no rank found: it stays a surface node.
    const auto& k = entity_key[n];
    const auto curve = curve_ids.find({k[0], k[1]});
    const auto vertex = vertex_ids.find(k);
    if (out.kind[n] == NodeKind::kCurve && curve != curve_ids.end())
      out.entity[n] = curve->second;
    else if (out.kind[n] == NodeKind::kVertex && vertex != vertex_ids.end())
      out.entity[n] = vertex->second;
    else
      out.kind[n] = NodeKind::kSurface, out.entity[n] = k[0];
  }
  for (int32_t n = grid_nodes; n < m.num_nodes(); ++n)
    m.x[n] = placed[n][0], m.y[n] = placed[n][1], m.z[n] = placed[n][2];
  // Pillow thickness: each inner node (the old boundary grid node) goes half a cell below its
  // outer copy, against the mean outward normal of the grid faces around it. Left at its grid
  // position it would coincide with its copy wherever the surface runs along a grid plane,
  // giving zero-length edges (Js = -1, with no gradient to climb).
  std::vector<std::array<double, 3>> normal(grid_nodes, {0.0, 0.0, 0.0});
  for (size_t b = 0; b < faces.size(); ++b) {
    const int f = int(face_gid[b] % 6);
    for (int32_t n : faces[b])
      for (int a = 0; a < 3; ++a) normal[n][a] += kFaceDir[f][a];
  }
  for (int32_t n = 0; n < grid_nodes; ++n) {
    if (outer[n] < 0) continue;
    const double len = std::sqrt(norm2(normal[n].data()));
    if (!(len > 0)) continue;  // faces whose normals cancel: leave the node where it is
    const int32_t o = outer[n];
    m.x[n] = m.x[o] - 0.5 * s.h * normal[n][0] / len;
    m.y[n] = m.y[o] - 0.5 * s.h * normal[n][1] / len;
    m.z[n] = m.z[o] - 0.5 * s.h * normal[n][2] / len;
  }

  out.curves.resize(curve_ids.size());
  for (const auto& [key, id] : curve_ids) out.curves[id] = key;
  out.vertices.resize(vertex_ids.size());
  for (const auto& [key, id] : vertex_ids) out.vertices[id] = key;

  // Exodus sets: a side set and a node set per surface, a node set per curve.
  m.sets = MeshSets{};
  m.sets.block_name = "volume";
  std::vector<uint8_t> surface_used(g.surfaces(), 0);  // by a face of the whole boundary
  for (size_t b = 0; b < faces.size(); ++b)
    if (face_owned[b]) surface_used[out.boundary_surface[b]] = 1;
  if (comm) comm->max_bytes(surface_used);
  for (int sid = 0; sid < g.surfaces(); ++sid) {
    SideSet side{g.surface_names[sid], {}, {}};
    NodeSet nodes{g.surface_names[sid], {}};
    std::vector<uint8_t> seen(m.num_nodes(), 0);
    for (size_t b = 0; b < faces.size(); ++b) {
      if (out.boundary_surface[b] != sid) continue;
      side.hexes.push_back(out.boundary_hex[b]);
      side.sides.push_back(kPillowOuterSide);
      for (int32_t n : faces[b])
        if (!seen[outer[n]]) seen[outer[n]] = 1, nodes.nodes.push_back(outer[n]);
    }
    if (!surface_used[sid]) continue;
    std::sort(nodes.nodes.begin(), nodes.nodes.end());
    m.sets.side_sets.push_back(std::move(side));
    m.sets.node_sets.push_back(std::move(nodes));
  }
  for (size_t c = 0; c < out.curves.size(); ++c) {
    NodeSet nodes{
        "curve:" + g.surface_names[out.curves[c][0]] + "/" + g.surface_names[out.curves[c][1]], {}};
    for (int32_t n = grid_nodes; n < m.num_nodes(); ++n) {
      const bool on = out.kind[n] == NodeKind::kCurve && out.entity[n] == int(c);
      bool at_vertex = false;
      if (out.kind[n] == NodeKind::kVertex) {
        const auto& v = out.vertices[out.entity[n]];
        at_vertex = std::count(v.begin(), v.end(), out.curves[c][0]) &&
                    std::count(v.begin(), v.end(), out.curves[c][1]);
      }
      if (on || at_vertex) nodes.nodes.push_back(n);
    }
    m.sets.node_sets.push_back(std::move(nodes));
  }
  return out;
}

BoundaryModel boundary_model(const Geometry& g, GeneratedMesh& gen, bool fix_boundary) {
  BoundaryModel model;
  model.program = g.program;
  model.count = g.count;
  const int32_t nn = gen.mesh.num_nodes();
  model.kind.assign(nn, HS_KIND_VOLUME);
  model.sa.assign(nn, -1), model.sb.assign(nn, -1);
  for (int32_t n = 0; n < nn; ++n) {
    switch (gen.kind[n]) {
      case NodeKind::kVolume:
        break;
      case NodeKind::kSurface:
        model.kind[n] = HS_KIND_SURFACE, model.sa[n] = gen.entity[n];
        break;
      case NodeKind::kCurve:
        model.kind[n] = HS_KIND_CURVE;
        model.sa[n] = gen.curves[gen.entity[n]][0], model.sb[n] = gen.curves[gen.entity[n]][1];
        break;
      case NodeKind::kVertex:
        model.kind[n] = HS_KIND_VERTEX;
        break;
    }
    gen.mesh.fixed[n] =
        fix_boundary ? gen.kind[n] != NodeKind::kVolume : gen.kind[n] == NodeKind::kVertex;
  }
  return model;
}

}  // namespace hexsmooth
