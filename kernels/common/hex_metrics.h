/* The usual hex quality metrics besides the scaled Jacobian (hex_quality.h), as verdict and
 * Cubit define them, for per-element reports (`--metrics`). Plain C on a flat array of 24
 * coordinates in VTK corner order, like the scaled Jacobian, so a kernel can use them too. */
#ifndef HEXSMOOTH_HEX_METRICS_H
#define HEXSMOOTH_HEX_METRICS_H

#include "hex_topology.h"

/* Edge ratio: longest over shortest of the 12 edges. Range [1, inf); 1 for the unit cube. A
 * zero-length edge gives the worst value, +inf (the ratio is unbounded). */
HS_INLINE double hs_hex_edge_ratio(const double c[24]) {
  double lo2 = -1.0, hi2 = 0.0;
  for (int e = 0; e < HS_HEX_EDGES; ++e) {
    const int a = hs_hex_edges[e][0], b = hs_hex_edges[e][1];
    const double dx = c[3 * b] - c[3 * a], dy = c[3 * b + 1] - c[3 * a + 1],
                 dz = c[3 * b + 2] - c[3 * a + 2];
    const double l2 = dx * dx + dy * dy + dz * dz;
    if (lo2 < 0.0 || l2 < lo2) lo2 = l2;
    if (l2 > hi2) hi2 = l2;
  }
  if (!(lo2 > 0.0)) return INFINITY;
  return hs_sqrt(hi2 / lo2);
}

/* Principal axis a (0: corners 0->1 direction, 1: 0->3, 2: 0->4): the sum of the four parallel
 * edges, verdict's X1, X2, X3. */
HS_INLINE void hs_hex_principal_axis(const double c[24], int a, double out[3]) {
  HS_CONSTANT int from[3][4] = {{0, 3, 4, 7}, {0, 1, 4, 5}, {0, 1, 2, 3}};
  HS_CONSTANT int to[3][4] = {{1, 2, 5, 6}, {3, 2, 7, 6}, {4, 5, 6, 7}};
  for (int d = 0; d < 3; ++d) {
    double s = 0.0;
    for (int k = 0; k < 4; ++k) s += c[3 * to[a][k] + d] - c[3 * from[a][k] + d];
    out[d] = s;
  }
}

/* Skew: the largest |cos| of the angles between the three principal axes (verdict's hex skew).
 * Range [0, 1]; 0 for the unit cube (and any box). A zero axis gives the worst value, 1. */
HS_INLINE double hs_hex_skew(const double c[24]) {
  double x[3][3];
  for (int a = 0; a < 3; ++a) {
    hs_hex_principal_axis(c, a, x[a]);
    const double len = hs_sqrt(x[a][0] * x[a][0] + x[a][1] * x[a][1] + x[a][2] * x[a][2]);
    if (!(len > 0.0)) return 1.0;
    for (int d = 0; d < 3; ++d) x[a][d] /= len;
  }
  double worst = 0.0;
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) {
      const double dot = x[a][0] * x[b][0] + x[a][1] * x[b][1] + x[a][2] * x[b][2];
      const double v = dot < 0.0 ? -dot : dot;
      if (v > worst) worst = v;
    }
  return worst > 1.0 ? 1.0 : worst;
}

/* Volume of the trilinear hex: the integral of det J over the reference cube [0,1]^3, by 2x2x2
 * Gauss points, exact since det J has degree at most 2 in each reference coordinate. 1 for the
 * unit cube; negative where the hex is inverted; the volumes of a mesh add up to its volume.
 * (verdict's hex volume is the Jacobian at the centre, exact only for parallelepipeds.) */
HS_INLINE double hs_hex_volume(const double c[24]) {
  const double g[2] = {0.5 - 0.5 / 1.7320508075688772, 0.5 + 0.5 / 1.7320508075688772};
  /* Reference coordinates of the corners, VTK order. */
  HS_CONSTANT int ref[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                               {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  double volume = 0.0;
  for (int q = 0; q < 8; ++q) {
    const double p[3] = {g[q & 1], g[(q >> 1) & 1], g[(q >> 2) & 1]};
    double j[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}; /* j[d][r] = dx_d / dxi_r */
    for (int k = 0; k < 8; ++k) {
      double w[3], dw[3];
      for (int r = 0; r < 3; ++r) {
        w[r] = ref[k][r] ? p[r] : 1.0 - p[r];
        dw[r] = ref[k][r] ? 1.0 : -1.0;
      }
      const double dn[3] = {dw[0] * w[1] * w[2], w[0] * dw[1] * w[2], w[0] * w[1] * dw[2]};
      for (int d = 0; d < 3; ++d)
        for (int r = 0; r < 3; ++r) j[d][r] += c[3 * k + d] * dn[r];
    }
    const double det = j[0][0] * (j[1][1] * j[2][2] - j[1][2] * j[2][1]) +
                       j[0][1] * (j[1][2] * j[2][0] - j[1][0] * j[2][2]) +
                       j[0][2] * (j[1][0] * j[2][1] - j[1][1] * j[2][0]);
    volume += det / 8.0;
  }
  return volume;
}

#endif
