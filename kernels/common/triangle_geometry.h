/* Triangle-surface (STL) geometry, evaluated by host code and OpenCL kernels with the same code:
 * closest points on a patch's triangles through a bounding-volume hierarchy, projection onto a
 * patch, a feature curve or a feature vertex, normals and curve tangents. Built and flattened by
 * host/geometry/triangle_surface (which also owns inside/outside: that is host-only).
 *
 * Every query returns the lexicographic minimum of (squared distance, triangle or segment id),
 * so the answer is the brute-force one to the last bit whatever order the hierarchy is walked in:
 * a node is skipped only when its box is strictly farther than the best distance so far, and the
 * builder pads every box by a few ulps of the coordinates so that a triangle's computed distance
 * is never below its box's.
 *
 * Buffers: `ints` (int32) starts with a header of HS_TRI_HEADER ints, indexed by HS_TRI_H_*;
 * the offsets in it are in ints (of `ints`) or doubles (of `reals`):
 *   reals[R_VERTS + 3 v + a]      coordinate a of vertex v
 *   reals[R_BOXES + 6 n + 0..5]   node n's box: lo x y z, hi x y z (padded)
 *   ints[TRI_VERTS + 3 t + k]     vertex k of triangle t, counter-clockwise seen from outside
 *   ints[TRI_PATCH + t]           patch (surface id) of triangle t
 *   ints[NODE + 4 n + 0..3]       node n: left child, right child, first item, item count;
 *                                 a leaf has count > 0 (its triangles are items[first, +count)),
 *                                 an inner node count 0 and two children
 *   ints[ITEMS + i]               triangle ids, each leaf's in increasing order
 *   ints[ROOTS + 1 + s]           root node of patch s's hierarchy (ROOTS + 0: all triangles)
 *   ints[CURVE + 4 c + 0..3]      curve c: patches sa < sb, first segment, segment count;
 *                                 curves sorted by (sa, sb)
 *   ints[SEGMENT + 2 g + 0..1]    segment g: vertex ids from, to (chained along the curve)
 *   ints[FVERTEX + 3 f + 0..2]    feature vertex f: vertex id, first patch, patch count
 *   ints[FVPATCH + i]             those patches, increasing
 * A root-to-leaf path has at most HS_TRI_STACK - 1 edges (checked by the builder), so the
 * traversal stack, which holds at most depth + 1 nodes, never overflows. */
#ifndef HEXSMOOTH_TRIANGLE_GEOMETRY_H
#define HEXSMOOTH_TRIANGLE_GEOMETRY_H

#include "hs_portable.h"

#define HS_TRI_STACK 64
#define HS_TRI_MAGIC 0x53544C31 /* "STL1" */

#define HS_TRI_H_MAGIC 0
#define HS_TRI_H_VERTICES 1
#define HS_TRI_H_TRIANGLES 2
#define HS_TRI_H_PATCHES 3
#define HS_TRI_H_CURVES 4
#define HS_TRI_H_FVERTICES 5
#define HS_TRI_H_NODES 6
#define HS_TRI_H_SEGMENTS 7
#define HS_TRI_H_DEPTH 8
#define HS_TRI_H_TRI_VERTS 9
#define HS_TRI_H_TRI_PATCH 10
#define HS_TRI_H_NODE 11
#define HS_TRI_H_ITEMS 12
#define HS_TRI_H_ROOTS 13
#define HS_TRI_H_CURVE 14
#define HS_TRI_H_SEGMENT 15
#define HS_TRI_H_FVERTEX 16
#define HS_TRI_H_FVPATCH 17
#define HS_TRI_H_R_VERTS 18
#define HS_TRI_H_R_BOXES 19
#define HS_TRI_HEADER 20

HS_INLINE double hs_tri_dot(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

HS_INLINE void hs_tri_vertex(HS_GLOBAL const double *reals, HS_GLOBAL const int *ints, int v,
                             double out[3]) {
  HS_GLOBAL const double *x = reals + ints[HS_TRI_H_R_VERTS] + 3 * v;
  out[0] = x[0], out[1] = x[1], out[2] = x[2];
}

/* Closest point q to p on segment ab (a == b allowed). */
HS_INLINE void hs_tri_closest_on_segment(const double p[3], const double a[3], const double b[3],
                                         double q[3]) {
  const double ab[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double ap[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
  const double len2 = hs_tri_dot(ab, ab);
  double t = len2 > 0.0 ? hs_tri_dot(ap, ab) / len2 : 0.0;
  t = t < 0.0 ? 0.0 : t > 1.0 ? 1.0 : t;
  q[0] = a[0] + t * ab[0], q[1] = a[1] + t * ab[1], q[2] = a[2] + t * ab[2];
}

HS_INLINE double hs_tri_dist2(const double p[3], const double q[3]) {
  const double d[3] = {p[0] - q[0], p[1] - q[1], p[2] - q[2]};
  return hs_tri_dot(d, d);
}

/* Closest point q to p on triangle abc: the Voronoi-region test of Ericson, Real-Time Collision
 * Detection 5.1.5 (vertex, edge or face region, in that order). A triangle too thin for the face
 * formula (its barycentric denominator not positive) is treated as its three edges. */
HS_INLINE void hs_tri_closest_on_triangle(const double p[3], const double a[3], const double b[3],
                                          const double c[3], double q[3]) {
  const double ab[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double ac[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double ap[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
  const double d1 = hs_tri_dot(ab, ap), d2 = hs_tri_dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) {
    q[0] = a[0], q[1] = a[1], q[2] = a[2];
    return;
  }
  const double bp[3] = {p[0] - b[0], p[1] - b[1], p[2] - b[2]};
  const double d3 = hs_tri_dot(ab, bp), d4 = hs_tri_dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) {
    q[0] = b[0], q[1] = b[1], q[2] = b[2];
    return;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    q[0] = a[0] + v * ab[0], q[1] = a[1] + v * ab[1], q[2] = a[2] + v * ab[2];
    return;
  }
  const double cp[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
  const double d5 = hs_tri_dot(ab, cp), d6 = hs_tri_dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) {
    q[0] = c[0], q[1] = c[1], q[2] = c[2];
    return;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    q[0] = a[0] + w * ac[0], q[1] = a[1] + w * ac[1], q[2] = a[2] + w * ac[2];
    return;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    q[0] = b[0] + w * (c[0] - b[0]), q[1] = b[1] + w * (c[1] - b[1]),
    q[2] = b[2] + w * (c[2] - b[2]);
    return;
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) { /* a sliver: the nearest of its edges, first found on a tie */
    double e[3];
    hs_tri_closest_on_segment(p, a, b, q);
    hs_tri_closest_on_segment(p, b, c, e);
    if (hs_tri_dist2(p, e) < hs_tri_dist2(p, q)) q[0] = e[0], q[1] = e[1], q[2] = e[2];
    hs_tri_closest_on_segment(p, c, a, e);
    if (hs_tri_dist2(p, e) < hs_tri_dist2(p, q)) q[0] = e[0], q[1] = e[1], q[2] = e[2];
    return;
  }
  const double v = vb / sum, w = vc / sum;
  q[0] = a[0] + ab[0] * v + ac[0] * w;
  q[1] = a[1] + ab[1] * v + ac[1] * w;
  q[2] = a[2] + ab[2] * v + ac[2] * w;
}

/* Closest point on triangle t, and its squared distance. */
HS_INLINE double hs_tri_closest_on(HS_GLOBAL const double *reals, HS_GLOBAL const int *ints, int t,
                                   const double p[3], double q[3]) {
  HS_GLOBAL const int *tv = ints + ints[HS_TRI_H_TRI_VERTS] + 3 * t;
  double a[3], b[3], c[3];
  hs_tri_vertex(reals, ints, tv[0], a);
  hs_tri_vertex(reals, ints, tv[1], b);
  hs_tri_vertex(reals, ints, tv[2], c);
  hs_tri_closest_on_triangle(p, a, b, c, q);
  return hs_tri_dist2(p, q);
}

HS_INLINE double hs_tri_box_dist2(HS_GLOBAL const double *reals, HS_GLOBAL const int *ints,
                                  int node, const double p[3]) {
  HS_GLOBAL const double *box = reals + ints[HS_TRI_H_R_BOXES] + 6 * node;
  double d2 = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double d = p[a] < box[a] ? box[a] - p[a] : p[a] > box[3 + a] ? p[a] - box[3 + a] : 0.0;
    d2 += d * d;
  }
  return d2;
}

/* Closest point q on the triangles of one patch (-1: all), and the triangle (*tri): the one of
 * smallest squared distance, the smallest id among equals. 0 where the patch has no triangles. */
HS_INLINE int hs_tri_closest(HS_GLOBAL const double *reals, HS_GLOBAL const int *ints, int patch,
                             const double p[3], double q[3], int *tri) {
  if (patch < -1 || patch >= ints[HS_TRI_H_PATCHES]) return 0;
  const int root = ints[ints[HS_TRI_H_ROOTS] + 1 + patch];
  if (root < 0) return 0;
  HS_GLOBAL const int *nodes = ints + ints[HS_TRI_H_NODE];
  HS_GLOBAL const int *items = ints + ints[HS_TRI_H_ITEMS];
  int stack[HS_TRI_STACK];
  int top = 0, best_tri = -1;
  double best = 0.0;
  stack[top++] = root;
  while (top > 0) {
    const int node = stack[--top];
    if (best_tri >= 0 && hs_tri_box_dist2(reals, ints, node, p) > best) continue;
    HS_GLOBAL const int *rec = nodes + 4 * node;
    if (rec[3] > 0) {
      for (int i = rec[2]; i < rec[2] + rec[3]; ++i) {
        const int t = items[i];
        double c[3];
        const double d2 = hs_tri_closest_on(reals, ints, t, p, c);
        if (best_tri < 0 || d2 < best || (d2 == best && t < best_tri)) {
          best = d2, best_tri = t;
          q[0] = c[0], q[1] = c[1], q[2] = c[2];
        }
      }
      continue;
    }
    if (top + 2 > HS_TRI_STACK) return 0; /* the builder's depth check makes this unreachable */
    const int near_left =
        hs_tri_box_dist2(reals, ints, rec[0], p) <= hs_tri_box_dist2(reals, ints, rec[1], p);
    stack[top++] = near_left ? rec[1] : rec[0]; /* the nearer child is popped first */
    stack[top++] = near_left ? rec[0] : rec[1];
  }
  *tri = best_tri;
  return best_tri >= 0;
}

/* Unit normal of triangle t (outward: the builder orients the triangles); 0 for a zero one. */
HS_INLINE int hs_tri_triangle_normal(HS_GLOBAL const double *reals, HS_GLOBAL const int *ints,
                                     int t, double n[3]) {
  HS_GLOBAL const int *tv = ints + ints[HS_TRI_H_TRI_VERTS] + 3 * t;
  double a[3], b[3], c[3];
  hs_tri_vertex(reals, ints, tv[0], a);
  hs_tri_vertex(reals, ints, tv[1], b);
  hs_tri_vertex(reals, ints, tv[2], c);
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  n[0] = u[1] * v[2] - u[2] * v[1];
  n[1] = u[2] * v[0] - u[0] * v[2];
  n[2] = u[0] * v[1] - u[1] * v[0];
  const double len = hs_sqrt(hs_tri_dot(n, n));
  if (!(len > 0.0)) return 0;
  n[0] /= len, n[1] /= len, n[2] /= len;
  return 1;
}

/* Outward unit normal of a patch at the closest point to p: that of the triangle found. */
HS_INLINE int hs_tri_normal(HS_GLOBAL const double *reals, HS_GLOBAL const int *ints, int patch,
                            const double p[3], double n[3]) {
  double q[3] = {0.0, 0.0, 0.0};
  int t;
  return hs_tri_closest(reals, ints, patch, p, q, &t) && hs_tri_triangle_normal(reals, ints, t, n);
}

/* Index of the curve between patches sa and sb (either order; binary search over the sorted
 * records), -1 where there is none. */
HS_INLINE int hs_tri_find_curve(HS_GLOBAL const int *ints, int sa, int sb) {
  const int a = sa < sb ? sa : sb, b = sa < sb ? sb : sa;
  HS_GLOBAL const int *rec = ints + ints[HS_TRI_H_CURVE];
  int lo = 0, hi = ints[HS_TRI_H_CURVES];
  while (lo < hi) {
    const int mid = lo + (hi - lo) / 2;
    const int ma = rec[4 * mid], mb = rec[4 * mid + 1];
    if (ma < a || (ma == a && mb < b))
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo < ints[HS_TRI_H_CURVES] && rec[4 * lo] == a && rec[4 * lo + 1] == b ? lo : -1;
}

/* Closest point q on curve c's polyline; returns its segment (smallest id among equals). */
HS_INLINE int hs_tri_closest_segment(HS_GLOBAL const double *reals, HS_GLOBAL const int *ints,
                                     int c, const double p[3], double q[3]) {
  HS_GLOBAL const int *rec = ints + ints[HS_TRI_H_CURVE] + 4 * c;
  HS_GLOBAL const int *seg = ints + ints[HS_TRI_H_SEGMENT];
  int best_seg = -1;
  double best = 0.0;
  for (int g = rec[2]; g < rec[2] + rec[3]; ++g) {
    double a[3], b[3], e[3];
    hs_tri_vertex(reals, ints, seg[2 * g], a);
    hs_tri_vertex(reals, ints, seg[2 * g + 1], b);
    hs_tri_closest_on_segment(p, a, b, e);
    const double d2 = hs_tri_dist2(p, e);
    if (best_seg < 0 || d2 < best) {
      best = d2, best_seg = g;
      q[0] = e[0], q[1] = e[1], q[2] = e[2];
    }
  }
  return best_seg;
}

/* Whether feature vertex f touches all of the m patches in ids. */
HS_INLINE int hs_tri_vertex_touches(HS_GLOBAL const int *ints, int f, const int *ids, int m) {
  HS_GLOBAL const int *rec = ints + ints[HS_TRI_H_FVERTEX] + 3 * f;
  HS_GLOBAL const int *patches = ints + ints[HS_TRI_H_FVPATCH] + rec[1];
  for (int k = 0; k < m; ++k) {
    int found = 0;
    for (int i = 0; i < rec[2]; ++i) found |= patches[i] == ids[k];
    if (!found) return 0;
  }
  return 1;
}

/* Projection of p onto m = 1..3 patches at once: m = 1 the closest point of patch ids[0]; m = 2
 * the closest point of the curve between ids[0] and ids[1]; m = 3 the nearest feature vertex
 * touching all three (smallest index among equals). 1 on success, 0 (p unchanged) where no such
 * patch, curve or vertex exists. */
HS_INLINE int hs_tri_project(HS_GLOBAL const double *reals, HS_GLOBAL const int *ints,
                             const int *ids, int m, double p[3]) {
  double q[3] = {0.0, 0.0, 0.0};
  if (m == 1) {
    int t;
    if (!hs_tri_closest(reals, ints, ids[0], p, q, &t)) return 0;
  } else if (m == 2) {
    const int c = hs_tri_find_curve(ints, ids[0], ids[1]);
    if (c < 0 || hs_tri_closest_segment(reals, ints, c, p, q) < 0) return 0;
  } else if (m == 3) {
    int best_f = -1;
    double best = 0.0;
    for (int f = 0; f < ints[HS_TRI_H_FVERTICES]; ++f) {
      if (!hs_tri_vertex_touches(ints, f, ids, 3)) continue;
      double v[3];
      hs_tri_vertex(reals, ints, ints[ints[HS_TRI_H_FVERTEX] + 3 * f], v);
      const double d2 = hs_tri_dist2(p, v);
      if (best_f < 0 || d2 < best) best = d2, best_f = f, q[0] = v[0], q[1] = v[1], q[2] = v[2];
    }
    if (best_f < 0) return 0;
  } else {
    return 0;
  }
  p[0] = q[0], p[1] = q[1], p[2] = q[2];
  return 1;
}

/* Unit tangent of the curve between sa and sb at its closest segment to p, pointing along the
 * chain (segments run from -> to, as the builder chained them). 0 where there is no such curve. */
HS_INLINE int hs_tri_curve_tangent(HS_GLOBAL const double *reals, HS_GLOBAL const int *ints, int sa,
                                   int sb, const double p[3], double t[3]) {
  const int c = hs_tri_find_curve(ints, sa, sb);
  double q[3] = {0.0, 0.0, 0.0}, a[3], b[3];
  const int g = c < 0 ? -1 : hs_tri_closest_segment(reals, ints, c, p, q);
  if (g < 0) return 0;
  HS_GLOBAL const int *seg = ints + ints[HS_TRI_H_SEGMENT] + 2 * g;
  hs_tri_vertex(reals, ints, seg[0], a);
  hs_tri_vertex(reals, ints, seg[1], b);
  t[0] = b[0] - a[0], t[1] = b[1] - a[1], t[2] = b[2] - a[2];
  const double len = hs_sqrt(hs_tri_dot(t, t));
  if (!(len > 0.0)) return 0;
  t[0] /= len, t[1] /= len, t[2] /= len;
  return 1;
}

/* Distance from p to the surface, its gradient (p - q) / d (the closest triangle's normal where
 * p lies on the surface) and the patch of the closest triangle; -1 for an empty surface. */
HS_INLINE double hs_tri_unsigned_distance(HS_GLOBAL const double *reals, HS_GLOBAL const int *ints,
                                          const double p[3], double grad[3], int *patch) {
  double q[3] = {0.0, 0.0, 0.0};
  int t;
  grad[0] = grad[1] = grad[2] = 0.0;
  *patch = -1;
  if (!hs_tri_closest(reals, ints, -1, p, q, &t)) return -1.0;
  *patch = ints[ints[HS_TRI_H_TRI_PATCH] + t];
  const double d = hs_sqrt(hs_tri_dist2(p, q));
  if (d > 0.0) {
    grad[0] = (p[0] - q[0]) / d, grad[1] = (p[1] - q[1]) / d, grad[2] = (p[2] - q[2]) / d;
  } else {
    hs_tri_triangle_normal(reals, ints, t, grad);
  }
  return d;
}

#endif
