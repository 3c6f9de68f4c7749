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

#endif
