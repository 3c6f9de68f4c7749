// Triangle surfaces made in the tests (and the STL benchmark): boxes, cylinders and spheres as
// facet lists, and their binary and ASCII STL bytes.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace hexsmooth::test {

using Facet = std::array<double, 9>;  // three vertices, x y z each

// Turns a facet of a shape that is star-shaped around `centre` to face away from it.
inline Facet outward(Facet f, const double centre[3]) {
  double u[3], v[3], n[3], m[3];
  for (int a = 0; a < 3; ++a) {
    u[a] = f[3 + a] - f[a], v[a] = f[6 + a] - f[a];
    m[a] = (f[a] + f[3 + a] + f[6 + a]) / 3.0 - centre[a];
  }
  n[0] = u[1] * v[2] - u[2] * v[1], n[1] = u[2] * v[0] - u[0] * v[2],
  n[2] = u[0] * v[1] - u[1] * v[0];
  if (n[0] * m[0] + n[1] * m[1] + n[2] * m[2] < 0)
    for (int a = 0; a < 3; ++a) std::swap(f[3 + a], f[6 + a]);
  return f;
}

inline Facet facet(const double* a, const double* b, const double* c) {
  return {a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2]};
}

// An axis-aligned box, two triangles per face, facing out.
inline std::vector<Facet> box_facets(const double lo[3], const double hi[3]) {
  const double centre[3] = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
  std::vector<Facet> out;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      double q[4][3];
      for (int k = 0; k < 4; ++k) {
        q[k][axis] = side ? hi[axis] : lo[axis];
        q[k][u] = (k == 1 || k == 2) ? hi[u] : lo[u];
        q[k][v] = (k >= 2) ? hi[v] : lo[v];
      }
      out.push_back(outward(facet(q[0], q[1], q[2]), centre));
      out.push_back(outward(facet(q[0], q[2], q[3]), centre));
    }
  return out;
}

// A cylinder along z (centre at the origin): n side quads (two triangles each), fan caps.
inline std::vector<Facet> cylinder_facets(double r, double h, int n) {
  const double centre[3] = {0, 0, 0};
  std::vector<Facet> out;
  for (int i = 0; i < n; ++i) {
    const double a0 = 2 * M_PI * i / n, a1 = 2 * M_PI * ((i + 1) % n) / n;  // one seam vertex
    const double p0[3] = {r * std::cos(a0), r * std::sin(a0), -h / 2};
    const double p1[3] = {r * std::cos(a1), r * std::sin(a1), -h / 2};
    const double q0[3] = {p0[0], p0[1], h / 2}, q1[3] = {p1[0], p1[1], h / 2};
    const double bottom[3] = {0, 0, -h / 2}, top[3] = {0, 0, h / 2};
    out.push_back(outward(facet(p0, p1, q1), centre));
    out.push_back(outward(facet(p0, q1, q0), centre));
    out.push_back(outward(facet(bottom, p0, p1), centre));
    out.push_back(outward(facet(top, q0, q1), centre));
  }
  return out;
}

// A latitude-longitude sphere: 2 (rings - 1) x segments triangles.
inline std::vector<Facet> sphere_facets(double r, int rings, int segments) {
  const double centre[3] = {0, 0, 0};
  auto point = [&](int i, int j, double* p) {
    const double th = M_PI * i / rings, ph = 2 * M_PI * (j % segments) / segments;
    p[0] = r * std::sin(th) * std::cos(ph), p[1] = r * std::sin(th) * std::sin(ph);
    p[2] = r * std::cos(th);
    if (i == 0 || i == rings) p[0] = p[1] = 0.0;  // one pole vertex, merged
  };
  std::vector<Facet> out;
  out.reserve(2 * static_cast<size_t>(rings) * segments);
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      double a[3], b[3], c[3], d[3];
      point(i, j, a), point(i, j + 1, b), point(i + 1, j, c), point(i + 1, j + 1, d);
      if (i > 0) out.push_back(outward(facet(a, b, d), centre));
      if (i + 1 < rings) out.push_back(outward(facet(a, d, c), centre));
    }
  return out;
}

// Binary STL: an 80-byte header (starting with `header`), the count, 50 bytes per facet.
inline std::string binary_stl(const std::vector<Facet>& facets, const std::string& header = "") {
  std::string s(84 + 50 * facets.size(), '\0');
  std::memcpy(&s[0], header.data(), std::min<size_t>(header.size(), 80));
  const uint32_t n = static_cast<uint32_t>(facets.size());
  std::memcpy(&s[80], &n, 4);
  for (size_t t = 0; t < facets.size(); ++t)
    for (int k = 0; k < 9; ++k) {
      const float f = static_cast<float>(facets[t][k]);
      std::memcpy(&s[84 + 50 * t + 12 + 4 * k], &f, 4);
    }
  return s;
}

// ASCII STL with the given line end; coordinates printed exactly (as floats, like binary).
inline std::string ascii_stl(const std::vector<Facet>& facets, const std::string& eol = "\n") {
  std::string s = "solid test" + eol;
  char buf[160];
  for (const Facet& f : facets) {
    s += "  facet normal 0 0 0" + eol + "    outer loop" + eol;
    for (int k = 0; k < 3; ++k) {
      std::snprintf(buf, sizeof buf, "      vertex %.9g %.9g %.9g", static_cast<float>(f[3 * k]),
                    static_cast<float>(f[3 * k + 1]), static_cast<float>(f[3 * k + 2]));
      s += buf + eol;
    }
    s += "    endloop" + eol + "  endfacet" + eol;
  }
  return s + "endsolid test" + eol;
}

}  // namespace hexsmooth::test
