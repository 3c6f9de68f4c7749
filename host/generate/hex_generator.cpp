#include "generate/hex_generator.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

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

// Newton steps onto phi = 0 along the gradient.
void project_to_surface(const Geometry& g, double p[3], double tol) {
  for (int it = 0; it < 60; ++it) {
    double grad[3];
    int s;
    const double phi = g.eval(p, grad, &s);
    if (std::fabs(phi) <= tol) return;
    const double g2 = norm2(grad);
    if (!(g2 > 0)) return;
    for (int a = 0; a < 3; ++a) p[a] -= phi * grad[a] / g2;
  }
}

// Gauss-Newton onto the intersection of face functions (2: a curve, 3: a vertex): the
// least-norm step J^T (J J^T)^-1 f. Returns false when it does not converge.
bool project_to_faces(const Geometry& g, const int* ids, int m, double p[3], double tol) {
  for (int it = 0; it < 60; ++it) {
    double f[3], J[3][3];
    double worst = 0;
    for (int r = 0; r < m; ++r) {
      f[r] = g.face(ids[r], p, J[r]);
      worst = std::max(worst, std::fabs(f[r]));
    }
    if (worst <= tol) return true;
    double A[3][3] = {{0}};  // J J^T
    for (int r = 0; r < m; ++r)
      for (int c = 0; c < m; ++c)
        A[r][c] = J[r][0] * J[c][0] + J[r][1] * J[c][1] + J[r][2] * J[c][2];
    double y[3];  // solve A y = f by Cramer (m <= 3)
    if (m == 1) {
      if (!(A[0][0] > 0)) return false;
      y[0] = f[0] / A[0][0];
    } else if (m == 2) {
      const double det = A[0][0] * A[1][1] - A[0][1] * A[1][0];
      if (std::fabs(det) < 1e-14) return false;
      y[0] = (f[0] * A[1][1] - A[0][1] * f[1]) / det;
      y[1] = (A[0][0] * f[1] - f[0] * A[1][0]) / det;
    } else {
      const double det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
                         A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
                         A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
      if (std::fabs(det) < 1e-14) return false;
      for (int col = 0; col < 3; ++col) {
        double B[3][3];
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) B[r][c] = c == col ? f[r] : A[r][c];
        y[col] = (B[0][0] * (B[1][1] * B[2][2] - B[1][2] * B[2][1]) -
                  B[0][1] * (B[1][0] * B[2][2] - B[1][2] * B[2][0]) +
                  B[0][2] * (B[1][0] * B[2][1] - B[1][1] * B[2][0])) /
                 det;
      }
    }
    for (int a = 0; a < 3; ++a)
      for (int r = 0; r < m; ++r) p[a] -= J[r][a] * y[r];
  }
  return false;
}

}  // namespace

GeneratedMesh generate_hex_mesh(const Geometry& g, const GridSize& size) {
  const OverlayGrid grid = build_overlay_grid(g, size);
  GeneratedMesh out;
  out.grid = size;
  out.manifold_fixes = grid.manifold_fixes;
  const GridSize& s = size;
  HexMesh& m = out.mesh;

  // Grid nodes used by kept cells, numbered in grid order; global id = grid point index.
  std::vector<int32_t> local(s.points(), -1);
  for (int k = 0; k < s.nz; ++k)
    for (int j = 0; j < s.ny; ++j)
      for (int i = 0; i < s.nx; ++i) {
        if (!grid.keep[s.cell(i, j, k)]) continue;
        ++out.kept_cells;
        for (int c = 0; c < 8; ++c)
          local[s.point(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2))] = 0;
      }
  if (out.kept_cells == 0)
    throw InputError(g.name + ": no cell is inside the geometry at cell size " +
                     std::to_string(s.h) + " (the volume is empty or thinner than a cell)");
  for (int k = 0; k <= s.nz; ++k)
    for (int j = 0; j <= s.ny; ++j)
      for (int i = 0; i <= s.nx; ++i) {
        const int64_t pt = s.point(i, j, k);
        if (local[pt] < 0) continue;
        local[pt] = m.num_nodes();
        m.x.push_back(s.origin[0] + i * s.h);
        m.y.push_back(s.origin[1] + j * s.h);
        m.z.push_back(s.origin[2] + k * s.h);
        m.node_gid.push_back(pt);
      }
  const int32_t grid_nodes = m.num_nodes();

  // Grid hexes (VTK order) and the boundary faces, outward.
  std::vector<std::array<int32_t, 4>> faces;
  std::vector<int64_t> face_gid;
  for (int k = 0; k < s.nz; ++k)
    for (int j = 0; j < s.ny; ++j)
      for (int i = 0; i < s.nx; ++i) {
        const int64_t cell = s.cell(i, j, k);
        if (!grid.keep[cell]) continue;
        const int32_t h[8] = {local[s.point(i, j, k)],
                              local[s.point(i + 1, j, k)],
                              local[s.point(i + 1, j + 1, k)],
                              local[s.point(i, j + 1, k)],
                              local[s.point(i, j, k + 1)],
                              local[s.point(i + 1, j, k + 1)],
                              local[s.point(i + 1, j + 1, k + 1)],
                              local[s.point(i, j + 1, k + 1)]};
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
        }
      }

  // Pillow layer: each boundary grid node gets an outer copy; each boundary face a hex between
  // the face (bottom) and the copies of its nodes (top, the new boundary).
  // Copies are made in grid order, so every node is stored in global-id order.
  std::vector<int32_t> outer(grid_nodes, -1);
  for (const auto& f : faces)
    for (int32_t n : f) outer[n] = 0;
  for (int32_t n = 0; n < grid_nodes; ++n)
    if (outer[n] == 0) {
      outer[n] = m.num_nodes();
      m.x.push_back(m.x[n]), m.y.push_back(m.y[n]), m.z.push_back(m.z[n]);
      m.node_gid.push_back(s.points() + m.node_gid[n]);
    }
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
  // One node per geometric vertex: where several nodes touch the same three surfaces, the one
  // nearest the vertex keeps it and the others become curve nodes (else they would all land on
  // the same point).
  std::map<std::array<int, 3>, std::pair<double, int32_t>> nearest;
  for (int32_t n = grid_nodes; n < m.num_nodes(); ++n) {
    if (level[n] != 3) continue;
    double p[3];
    int ids[3];
    if (!project_level(n, 3, p, ids)) continue;
    const double d[3] = {p[0] - m.x[n], p[1] - m.y[n], p[2] - m.z[n]};
    const std::array<int, 3> key = {ids[0], ids[1], ids[2]};
    auto it = nearest.find(key);
    if (it == nearest.end() || norm2(d) < it->second.first) nearest[key] = {norm2(d), n};
  }
  for (int32_t n = grid_nodes; n < m.num_nodes(); ++n) {
    if (level[n] != 3) continue;
    const auto by_count = ranked(n);
    int ids[3] = {by_count[0].second, by_count[1].second, by_count[2].second};
    sort_small(ids, 3);
    const auto it = nearest.find({ids[0], ids[1], ids[2]});
    if (it == nearest.end() || it->second.second != n) level[n] = 2;
  }
  // Likewise along curves: staircase nodes stacked across a curve project onto the same curve
  // point. Per curve, nearest first, a node keeps the curve only where no kept node landed within
  // a quarter cell; the others become surface nodes.
  std::map<std::array<int, 2>, std::vector<std::pair<double, int32_t>>> on_curve;
  std::vector<std::array<double, 3>> curve_point(m.num_nodes());
  for (int32_t n = grid_nodes; n < m.num_nodes(); ++n) {
    if (level[n] != 2) continue;
    double p[3];
    int ids[3];
    if (!project_level(n, 2, p, ids)) continue;
    const double d[3] = {p[0] - m.x[n], p[1] - m.y[n], p[2] - m.z[n]};
    curve_point[n] = {p[0], p[1], p[2]};
    on_curve[{ids[0], ids[1]}].push_back({norm2(d), n});
  }
  for (auto& [key, nodes] : on_curve) {
    std::sort(nodes.begin(), nodes.end());
    std::vector<int32_t> kept;
    for (const auto& [dist2, n] : nodes) {
      bool clash = false;
      for (int32_t k : kept) {
        const double d[3] = {curve_point[n][0] - curve_point[k][0],
                             curve_point[n][1] - curve_point[k][1],
                             curve_point[n][2] - curve_point[k][2]};
        clash |= norm2(d) < 0.0625 * s.h * s.h;
      }
      if (clash)
        level[n] = 1, ++out.projection_fallbacks;
      else
        kept.push_back(n);
    }
  }
  // A boundary quad must not wrap around a curve: with three of its nodes on one curve it would
  // fold across the edge once projected. The middle one of such a run (both quad neighbours on the
  // same curve) becomes a surface node.
  auto pair_of = [&](int32_t n) {
    const auto r = ranked(n);
    return std::array<int, 2>{std::min(r[0].second, r[1].second),
                              std::max(r[0].second, r[1].second)};
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& f : faces) {
      int32_t q[4];
      for (int a = 0; a < 4; ++a) q[a] = outer[f[a]];
      for (int a = 0; a < 4; ++a) {
        const int32_t mid = q[a], prev = q[(a + 3) % 4], next = q[(a + 1) % 4];
        if (level[mid] != 2 || level[prev] < 2 || level[next] < 2) continue;
        const auto key = pair_of(mid);
        const bool prev_on = level[prev] == 3 || pair_of(prev) == key;
        const bool next_on = level[next] == 3 || pair_of(next) == key;
        if (prev_on && next_on) level[mid] = 1, ++out.projection_fallbacks, changed = true;
      }
    }
  }
  std::vector<std::array<double, 3>> placed(m.num_nodes());
  for (int32_t n = grid_nodes; n < m.num_nodes(); ++n) {
    double p[3];
    int ids[3];
    int lv = level[n];
    while (lv > 1 && !project_level(n, lv, p, ids)) --lv, ++out.projection_fallbacks;
    if (lv <= 1) project_level(n, 1, p, ids);
    if (lv <= 1) {
      out.kind[n] = NodeKind::kSurface;
      out.entity[n] = ids[0];
    } else if (lv == 2) {
      out.kind[n] = NodeKind::kCurve;
      out.entity[n] = curve_ids.emplace(std::array<int, 2>{ids[0], ids[1]}, int(curve_ids.size()))
                          .first->second;
    } else {
      out.kind[n] = NodeKind::kVertex;
      out.entity[n] =
          vertex_ids.emplace(std::array<int, 3>{ids[0], ids[1], ids[2]}, int(vertex_ids.size()))
              .first->second;
    }
    placed[n] = {p[0], p[1], p[2]};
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
    if (side.hexes.empty()) continue;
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
