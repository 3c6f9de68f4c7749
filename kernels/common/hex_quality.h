/* Scaled Jacobian and the nodal objective of the paper, written once in plain C for host and
 * device. Every function takes a flat array of 24 coordinates (x0 y0 z0 x1 ... z7) in VTK corner
 * order. */
#ifndef HEXSMOOTH_HEX_QUALITY_H
#define HEXSMOOTH_HEX_QUALITY_H

#include "hex_topology.h"

/* The three ordered edges leaving corner k (hs_hex_corner_edges) and their determinant. */
HS_INLINE double hs_corner_edges(const double c[24], int k, double e[3][3]) {
  for (int a = 0; a < 3; ++a) {
    const int n = hs_hex_corner_edges[k][a];
    e[a][0] = c[3 * n + 0] - c[3 * k + 0];
    e[a][1] = c[3 * n + 1] - c[3 * k + 1];
    e[a][2] = c[3 * n + 2] - c[3 * k + 2];
  }
  return e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) +
         e[0][1] * (e[1][2] * e[2][0] - e[1][0] * e[2][2]) +
         e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
}

/* Corner scaled Jacobian, paper eq. (1): det[E_i/|E_i|, E_j/|E_j|, E_k/|E_k|] of the three ordered
 * edges leaving corner k, computed as det[E_i, E_j, E_k] / sqrt(|E_i|^2 |E_j|^2 |E_k|^2): one
 * square root and one division instead of three and nine, the same value up to rounding. Range [-1,
 * 1]; 1 for every corner of the unit cube. A zero-length edge gives -1, the worst value, never inf
 * or NaN. Where min_edge is not null it receives the shortest of the three edges (e_s of eq. 6).
 * Exact under scaling by powers of two; edge lengths must stay within about 1e-50 .. 1e50. */
HS_INLINE double hs_scaled_jacobian_of_edges(const double e[3][3], double det, double *min_edge) {
  double len2[3];
  for (int a = 0; a < 3; ++a) len2[a] = e[a][0] * e[a][0] + e[a][1] * e[a][1] + e[a][2] * e[a][2];
  if (min_edge) {
    double m = len2[0];
    if (len2[1] < m) m = len2[1];
    if (len2[2] < m) m = len2[2];
    *min_edge = hs_sqrt(m);
  }
  const double norm2 = len2[0] * len2[1] * len2[2];
  if (!(norm2 > 0.0)) return -1.0;
  const double q = det / hs_sqrt(norm2);
  return q > 1.0 ? 1.0 : q < -1.0 ? -1.0 : q; /* rounding must not leave the range */
}

HS_INLINE double hs_corner_scaled_jacobian(const double c[24], int k, double *min_edge) {
  double e[3][3];
  const double det = hs_corner_edges(c, k, e);
  return hs_scaled_jacobian_of_edges(e, det, min_edge);
}

/* Corner volume against a length scale: det[E_i, E_j, E_k] / len^3, unnormalized by the corner's
 * own edges, so it is affine in the position of any one of the corner's nodes (the untangling
 * objective's second measure: a collapsed or flattened corner scores low even where its scaled
 * Jacobian does not). Where scaled_jacobian is not null it receives the corner's scaled Jacobian,
 * from the same edges (the untangling objective needs both). */
HS_INLINE double hs_corner_volume_ratio(const double c[24], int k, double len,
                                        double *scaled_jacobian) {
  double e[3][3];
  const double det = hs_corner_edges(c, k, e);
  if (scaled_jacobian) *scaled_jacobian = hs_scaled_jacobian_of_edges(e, det, 0);
  return det / (len * len * len);
}

/* Hex scaled Jacobian, paper eq. (2): minimum of the 8 corner values. Range [-1, 1]. */
HS_INLINE double hs_hex_scaled_jacobian(const double c[24]) {
  double worst = 1.0;
  for (int k = 0; k < HS_HEX_CORNERS; ++k) {
    const double q = hs_corner_scaled_jacobian(c, k, 0);
    if (q < worst) worst = q;
  }
  return worst;
}

/* Size factor S_f of paper eq. (5) for the shortest corner edge e_s against the target size s_t:
 * e_s / s_t below the target, s_t / e_s above it; 1 at the target, in (0, 1] otherwise. */
HS_INLINE double hs_size_factor(double e_s, double s_t) {
  return e_s <= s_t ? e_s / s_t : s_t / e_s;
}

/* Corner value of the nodal objective, paper eq. (4): S_f * det. s_t <= 0 means no size factor. */
HS_INLINE double hs_corner_objective(const double c[24], int k, double s_t) {
  if (!(s_t > 0.0)) return hs_corner_scaled_jacobian(c, k, 0);
  double e_s;
  const double det = hs_corner_scaled_jacobian(c, k, &e_s);
  return e_s > 0.0 ? hs_size_factor(e_s, s_t) * det : det;
}

#endif
