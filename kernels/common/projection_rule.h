/* How far a projection onto the geometry iterates (geometry.h). One routine serves generation
 * (placing the pillow layer's outer nodes, host/generate/projection.cpp) and smoothing (hs_relax);
 * each caller brings its own rule, so each keeps the steps and the bits it always had. Kinds that
 * project exactly (closest points) ignore it.
 *   steps    at most this many steps
 *   tol      done when every |f| <= tol: a length, relative to the caller's scale (the smoother's
 *            node length, generation's cell size)
 *   det_rel  J J^T counts as singular when det <= det_rel * (the product of its diagonal); the face
 *            functions are distances, so their gradients are unit vectors and that ratio is the
 *            product of the squared sines of the angles between the faces, free of any scale
 *   summed   the step as one sum, p -= (J_0 y_0 + J_1 y_1 ...) (1), or one row at a time,
 *            p -= J_0 y_0, then p -= J_1 y_1 ... (0): the two round differently. */
#ifndef HEXSMOOTH_PROJECTION_RULE_H
#define HEXSMOOTH_PROJECTION_RULE_H

#include "hs_portable.h"

typedef struct {
  int steps;
  double tol;
  double det_rel;
  int summed;
} hs_projection_rule;

/* Solves (J J^T) y = f for the first m (1..3) rows of J by Cramer's rule; 0 where J J^T is
 * singular by the rule's det_rel. */
HS_INLINE int hs_gram_solve(double J[3][3], const double f[3], int m, double det_rel, double y[3]) {
  double A[3][3];
  for (int r = 0; r < m; ++r)
    for (int c = 0; c < m; ++c) A[r][c] = J[r][0] * J[c][0] + J[r][1] * J[c][1] + J[r][2] * J[c][2];
  if (m == 1) {
    if (!(A[0][0] > det_rel * A[0][0])) return 0;
    y[0] = f[0] / A[0][0];
    return 1;
  }
  if (m == 2) {
    const double det = A[0][0] * A[1][1] - A[0][1] * A[1][0];
    if (!(det > det_rel * (A[0][0] * A[1][1]))) return 0;
    y[0] = (f[0] * A[1][1] - A[0][1] * f[1]) / det;
    y[1] = (A[0][0] * f[1] - f[0] * A[1][0]) / det;
    return 1;
  }
  const double det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
                     A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
                     A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
  if (!(det > det_rel * (A[0][0] * A[1][1] * A[2][2]))) return 0;
  for (int col = 0; col < 3; ++col) {
    double B[3][3];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) B[r][c] = c == col ? f[r] : A[r][c];
    y[col] = (B[0][0] * (B[1][1] * B[2][2] - B[1][2] * B[2][1]) -
              B[0][1] * (B[1][0] * B[2][2] - B[1][2] * B[2][0]) +
              B[0][2] * (B[1][0] * B[2][1] - B[1][1] * B[2][0])) /
             det;
  }
  return 1;
}

#endif
