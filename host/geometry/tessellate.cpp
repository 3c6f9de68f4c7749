#include "geometry/tessellate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "util/errors.hpp"
#include "util/temp_files.hpp"

namespace hexsmooth {
namespace {

// The grid is moved off the part's round coordinates by these shares of a cell, so that no grid
// point lies on a face of a box at a round coordinate.
constexpr double kShift[3] = {0.0173, 0.0291, 0.0347};
constexpr int kBisections = 60;
// QEF eigenvalues below this share of the largest are dropped (the directions the crossings'
// normals do not pin down stay at the crossings' mean).
constexpr double kDropEigen = 0.05;

using Vec = std::array<double, 3>;

Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

struct Crossing {
  Vec p, n;  // where phi changes sign on the edge, and the unit normal there
  int surface;
};

// Eigen-decomposition of a symmetric 3x3 matrix by cyclic Jacobi rotations: a becomes diagonal
// (the eigenvalues), v's columns the eigenvectors.
void jacobi3(double a[3][3], double v[3][3]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) v[i][j] = i == j;
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    if (off < 1e-30 * (a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2]) || off == 0)
      return;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0.0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t =
            (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1.0 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < 3; ++k) {  // a = J^T a J
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq, a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk, a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq, v[k][q] = s * vkp + c * vkq;
        }
      }
  }
}

// The point nearest the crossings' mean that minimises the sum of squared distances to their
// tangent planes.
Vec qef_vertex(const std::vector<const Crossing*>& xs) {
  Vec mean = {0, 0, 0};
  for (const Crossing* x : xs)
    for (int a = 0; a < 3; ++a) mean[a] += x->p[a] / xs.size();
  double ata[3][3] = {}, atb[3] = {};
  for (const Crossing* x : xs) {
    const double r = dot(x->n, sub(x->p, mean));
    for (int i = 0; i < 3; ++i) {
      atb[i] += x->n[i] * r;
      for (int j = 0; j < 3; ++j) ata[i][j] += x->n[i] * x->n[j];
    }
  }
  double v[3][3];
  jacobi3(ata, v);
  const double top = std::max({ata[0][0], ata[1][1], ata[2][2]});
  Vec p = mean;
  for (int e = 0; e < 3; ++e) {
    if (!(ata[e][e] > kDropEigen * top)) continue;
    const double c = (v[0][e] * atb[0] + v[1][e] * atb[1] + v[2][e] * atb[2]) / ata[e][e];
    for (int a = 0; a < 3; ++a) p[a] += c * v[a][e];
  }
  return p;
}

struct Lattice {
  double origin[3], h;
  int n[3];  // cells; points n + 1
  int64_t point(int i, int j, int k) const { return i + (n[0] + 1) * (j + int64_t(n[1] + 1) * k); }
  int64_t cell(int i, int j, int k) const { return i + n[0] * (j + int64_t(n[1]) * k); }
  Vec at(int i, int j, int k) const {
    return {origin[0] + h * i, origin[1] + h * j, origin[2] + h * k};
  }
};

double phi_at(const Geometry& g, const Vec& p, Vec* n = nullptr, int* surface = nullptr) {
  double grad[3];
  int s;
  const double v = g.phi(p.data(), grad, &s);
  if (n) {
    const double len = std::sqrt(grad[0] * grad[0] + grad[1] * grad[1] + grad[2] * grad[2]);
    *n = len > 0 ? Vec{grad[0] / len, grad[1] / len, grad[2] / len} : Vec{0, 0, 0};
  }
  if (surface) *surface = s;
  return v;
}

Crossing find_crossing(const Geometry& g, Vec in, Vec out) {
  for (int it = 0; it < kBisections; ++it) {
    const Vec mid = {0.5 * (in[0] + out[0]), 0.5 * (in[1] + out[1]), 0.5 * (in[2] + out[2])};
    (phi_at(g, mid) < 0 ? in : out) = mid;
  }
  Crossing x;
  x.p = {0.5 * (in[0] + out[0]), 0.5 * (in[1] + out[1]), 0.5 * (in[2] + out[2])};
  phi_at(g, x.p, &x.n, &x.surface);
  return x;
}

// The cell's vertex: the QEF point projected onto the surfaces its crossings name, where that
// stays within half a cell of the cell; else the QEF point where it does; else the mean.
Vec cell_vertex(const Geometry& g, const Lattice& l, const int c[3],
                const std::vector<const Crossing*>& xs) {
  const Vec qef = qef_vertex(xs);
  auto near_cell = [&](const Vec& p) {
    for (int a = 0; a < 3; ++a) {
      const double lo = l.origin[a] + l.h * c[a];
      if (!(p[a] >= lo - 0.5 * l.h && p[a] <= lo + 1.5 * l.h)) return false;
    }
    return true;
  };
  int ids[64], m = 0;
  for (const Crossing* x : xs)
    if (std::find(ids, ids + m, x->surface) == ids + m) ids[m++] = x->surface;
  std::sort(ids, ids + m);
  if (m <= 3) {
    hs_projection_rule rule;
    rule.steps = 60;
    rule.tol = 1e-12 * l.h;
    rule.det_rel = 1e-14;
    rule.summed = 0;
    Vec p = qef;
    if (g.project(ids, m, rule, p.data()) && near_cell(p) && std::fabs(phi_at(g, p)) <= 1e-9 * l.h)
      return p;
  }
  if (near_cell(qef)) return qef;
  Vec mean = {0, 0, 0};
  for (const Crossing* x : xs)
    for (int a = 0; a < 3; ++a) mean[a] += x->p[a] / xs.size();
  return mean;
}

// How well a triangle follows the surface: its normal against grad phi at its centroid.
double fit(const Geometry& g, const Tessellation& t, int a, int b, int c) {
  const Vec pa = {t.xyz[3 * a], t.xyz[3 * a + 1], t.xyz[3 * a + 2]};
  const Vec pb = {t.xyz[3 * b], t.xyz[3 * b + 1], t.xyz[3 * b + 2]};
  const Vec pc = {t.xyz[3 * c], t.xyz[3 * c + 1], t.xyz[3 * c + 2]};
  const Vec n = cross(sub(pb, pa), sub(pc, pa));
  const double len = std::sqrt(dot(n, n));
  if (!(len > 0)) return -1.0;
  Vec centroid, normal;
  for (int k = 0; k < 3; ++k) centroid[k] = (pa[k] + pb[k] + pc[k]) / 3.0;
  phi_at(g, centroid, &normal);
  return dot(n, normal) / len;
}

void add_triangle(Tessellation& t, int a, int b, int c) {
  if (a == b || b == c || a == c) return;
  t.triangles.push_back({a, b, c});
}

}  // namespace

Tessellation tessellate(const Geometry& g, int cells) {
  if (cells < 4) throw InputError("tessellate: --cells " + std::to_string(cells) + ": at least 4");
  Lattice l;
  double longest = 0;
  for (int a = 0; a < 3; ++a) longest = std::max(longest, g.hi[a] - g.lo[a]);
  l.h = longest / cells;
  for (int a = 0; a < 3; ++a) {
    l.n[a] = int(std::ceil((g.hi[a] - g.lo[a]) / l.h - 1e-9)) + 2;
    l.origin[a] = 0.5 * (g.lo[a] + g.hi[a]) - 0.5 * l.n[a] * l.h + kShift[a] * l.h;
  }
  GridAxes axes;
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i <= l.n[a]; ++i) axes[a].push_back(l.origin[a] + l.h * i);
  const std::vector<double> phi = g.phi_on_grid(axes, 0.0);
  auto inside = [&](int i, int j, int k) { return phi[l.point(i, j, k)] < 0; };

  // Crossings, each with the cells around its edge.
  std::vector<Crossing> crossings;
  std::vector<std::pair<int64_t, int>> cell_crossing;
  struct Quad {
    int64_t cells[4];
  };
  std::vector<Quad> quads;
  for (int k = 0; k <= l.n[2]; ++k)
    for (int j = 0; j <= l.n[1]; ++j)
      for (int i = 0; i <= l.n[0]; ++i)
        for (int a = 0; a < 3; ++a) {
          int p0[3] = {i, j, k}, p1[3] = {i, j, k};
          if (++p1[a] > l.n[a]) continue;
          const bool in0 = inside(i, j, k), in1 = inside(p1[0], p1[1], p1[2]);
          if (in0 == in1) continue;
          const int b = (a + 1) % 3, c = (a + 2) % 3;
          if (p0[b] == 0 || p0[c] == 0 || p0[b] == l.n[b] || p0[c] == l.n[c])
            throw std::logic_error("tessellate: the surface reaches the grid's padding");
          const Vec q0 = l.at(p0[0], p0[1], p0[2]), q1 = l.at(p1[0], p1[1], p1[2]);
          crossings.push_back(in0 ? find_crossing(g, q0, q1) : find_crossing(g, q1, q0));
          // Around the edge, counterclockwise about +a: (b-1, c-1), (b, c-1), (b, c), (b-1, c).
          Quad q;
          const int db[4] = {-1, 0, 0, -1}, dc[4] = {-1, -1, 0, 0};
          for (int m = 0; m < 4; ++m) {
            int cc[3];
            cc[a] = p0[a], cc[b] = p0[b] + db[m], cc[c] = p0[c] + dc[m];
            q.cells[m] = l.cell(cc[0], cc[1], cc[2]);
            cell_crossing.push_back({q.cells[m], int(crossings.size()) - 1});
          }
          if (!in0) std::reverse(q.cells, q.cells + 4);  // facing -a
          quads.push_back(q);
        }
  std::sort(cell_crossing.begin(), cell_crossing.end());

  Tessellation t;
  std::vector<std::pair<int64_t, int>> vertex_of;  // cell -> vertex, sorted by cell
  for (size_t s = 0; s < cell_crossing.size();) {
    size_t e = s;
    std::vector<const Crossing*> xs;
    while (e < cell_crossing.size() && cell_crossing[e].first == cell_crossing[s].first)
      xs.push_back(&crossings[cell_crossing[e++].second]);
    const int64_t id = cell_crossing[s].first;
    const int c[3] = {int(id % l.n[0]), int(id / l.n[0] % l.n[1]),
                      int(id / (int64_t(l.n[0]) * l.n[1]))};
    const Vec v = cell_vertex(g, l, c, xs);
    vertex_of.push_back({id, int(t.xyz.size() / 3)});
    t.xyz.insert(t.xyz.end(), v.begin(), v.end());
    s = e;
  }
  auto vertex = [&](int64_t cell) {
    return std::lower_bound(vertex_of.begin(), vertex_of.end(), std::pair<int64_t, int>{cell, -1})
        ->second;
  };
  for (const Quad& q : quads) {
    const int v[4] = {vertex(q.cells[0]), vertex(q.cells[1]), vertex(q.cells[2]),
                      vertex(q.cells[3])};
    const double along02 = fit(g, t, v[0], v[1], v[2]) + fit(g, t, v[0], v[2], v[3]);
    const double along13 = fit(g, t, v[0], v[1], v[3]) + fit(g, t, v[1], v[2], v[3]);
    if (along02 >= along13) {
      add_triangle(t, v[0], v[1], v[2]);
      add_triangle(t, v[0], v[2], v[3]);
    } else {
      add_triangle(t, v[0], v[1], v[3]);
      add_triangle(t, v[1], v[2], v[3]);
    }
  }
  return t;
}

void write_binary_stl(const std::string& path, const Tessellation& t, const std::string& name) {
  std::vector<char> bytes(84 + 50 * t.triangles.size(), 0);
  const std::string header = "hexsmooth tessellate " + name;
  std::memcpy(bytes.data(), header.data(), std::min<size_t>(header.size(), 80));
  const uint32_t count = uint32_t(t.triangles.size());
  std::memcpy(bytes.data() + 80, &count, 4);
  char* at = bytes.data() + 84;
  for (const auto& tri : t.triangles) {
    Vec p[3];
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) p[k][a] = float(t.xyz[3 * tri[k] + a]);
    Vec n = cross(sub(p[1], p[0]), sub(p[2], p[0]));
    const double len = std::sqrt(dot(n, n));
    float f[12];
    for (int a = 0; a < 3; ++a) f[a] = len > 0 ? float(n[a] / len) : 0.0f;
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) f[3 + 3 * k + a] = float(p[k][a]);
    std::memcpy(at, f, sizeof f);
    at += 50;
  }
  TempOutput out(path);
  if (std::fwrite(bytes.data(), 1, bytes.size(), out.file()) != bytes.size())
    throw InputError(path + ": could not write");
  out.commit();
}

}  // namespace hexsmooth
