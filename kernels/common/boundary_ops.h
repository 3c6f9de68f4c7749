/* Geometry-aware node operations (paper Fig. 2: curve and surface smoothing that project to the
 * implicit geometry; optimization of surface nodes in the tangent plane), shared verbatim by the
 * reference backend and the kernels. Every node has a kind and up to two surface ids:
 *   HS_KIND_VOLUME   moves freely            HS_KIND_SURFACE  on surface a (relaxed onto phi = 0)
 *   HS_KIND_CURVE    on surfaces a and b     HS_KIND_VERTEX   never moves
 * "Relaxing" a point puts it back on its entity: Newton on the CSG phi for surface nodes (so it
 * stays on the volume's boundary), least-norm Gauss-Newton on the two face functions for curves.
 * A fixed number of steps with a tolerance relative to the node's length scale, so host and
 * device take the same steps. */
#ifndef HEXSMOOTH_BOUNDARY_OPS_H
#define HEXSMOOTH_BOUNDARY_OPS_H

#include "geometry.h"
#include "node_ops.h"

#define HS_KIND_VOLUME 0
#define HS_KIND_SURFACE 1
#define HS_KIND_CURVE 2
#define HS_KIND_VERTEX 3

/* Projection onto the geometry: one routine serves generation (placing the pillow layer's outer
 * nodes, host/generate/projection.cpp) and smoothing (hs_relax). hs_project_phi: Newton along
 * grad phi onto phi = 0, the volume's boundary. hs_project_faces: least-norm Gauss-Newton
 * p -= J^T (J J^T)^-1 f onto m = 1..3 face functions at once (one face, a curve, a vertex).
 * Each caller brings its own rule, so each keeps the steps and the bits it always had:
 *   steps    at most this many steps
 *   tol      done when every |f| <= tol: a length, relative to the caller's scale (the smoother's
 *            node length, generation's cell size)
 *   det_rel  J J^T counts as singular when det <= det_rel * (the product of its diagonal); the face
 *            functions are distances, so their gradients are unit vectors and that ratio is the
 *            product of the squared sines of the angles between the faces, free of any scale
 *   summed   the step as one sum, p -= (J_0 y_0 + J_1 y_1 ...) (1), or one row at a time,
 *            p -= J_0 y_0, then p -= J_1 y_1 ... (0): the two round differently.
 * Both return 1 when the point reached tol, 0 when the steps ran out or the step had no solution.
 */
typedef struct {
  int steps;
  double tol;
  double det_rel;
  int summed;
} hs_projection_rule;

HS_INLINE int hs_project_phi(HS_GLOBAL const double *prog, int count, hs_projection_rule rule,
                             double p[3]) {
  for (int it = 0; it < rule.steps; ++it) {
    double g[3];
    int s;
    const double phi = hs_geom_eval(prog, count, p, g, &s);
    if (!(phi > rule.tol || phi < -rule.tol)) return 1;
    const double g2 = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
    if (!(g2 > 0.0)) return 0;
    p[0] -= phi * g[0] / g2;
    p[1] -= phi * g[1] / g2;
    p[2] -= phi * g[2] / g2;
  }
  return 0;
}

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

HS_INLINE int hs_project_faces(HS_GLOBAL const double *prog, int count, const int *ids, int m,
                               hs_projection_rule rule, double p[3]) {
  for (int it = 0; it < rule.steps; ++it) {
    double f[3], J[3][3], y[3];
    int far = 0;
    for (int r = 0; r < m; ++r) {
      f[r] = hs_geom_face(prog, count, ids[r], p, J[r]);
      far |= f[r] > rule.tol || f[r] < -rule.tol;
    }
    if (!far) return 1;
    if (!hs_gram_solve(J, f, m, rule.det_rel, y)) return 0;
    for (int c = 0; c < 3; ++c) {
      if (rule.summed) {
        double step = J[0][c] * y[0];
        for (int r = 1; r < m; ++r) step += J[r][c] * y[r];
        p[c] -= step;
      } else {
        for (int r = 0; r < m; ++r) p[c] -= J[r][c] * y[r];
      }
    }
  }
  return 0;
}

/* The smoother's rule: 40 steps, a tolerance of 1e-13 of the node's length scale, stopping only
 * where J J^T is not positive, the step as one sum. */
#define HS_RELAX_STEPS 40

HS_INLINE hs_projection_rule hs_relax_rule(double scale) {
  hs_projection_rule rule;
  rule.steps = HS_RELAX_STEPS;
  rule.tol = 1e-13 * scale;
  rule.det_rel = 0.0;
  rule.summed = 1;
  return rule;
}

/* Puts p back on a surface node's surface (Newton on phi) or a curve node's curve (its two face
 * functions); other kinds stay where they are. */
HS_INLINE void hs_relax(HS_GLOBAL const double *prog, int count, int kind, int sa, int sb,
                        double scale, double p[3]) {
  const hs_projection_rule rule = hs_relax_rule(scale);
  if (kind == HS_KIND_SURFACE) {
    hs_project_phi(prog, count, rule, p);
  } else if (kind == HS_KIND_CURVE) {
    const int ids[2] = {sa, sb};
    hs_project_faces(prog, count, ids, 2, rule, p);
  }
}

/* Laplacian target of a boundary node: the mean of its neighbours on the same entity (gn CSR,
 * canonical order), relaxed onto the entity. Volume nodes use hs_laplace_target. */
HS_INLINE void hs_boundary_laplace_target(HS_GLOBAL const double *x, HS_GLOBAL const double *y,
                                          HS_GLOBAL const double *z,
                                          HS_GLOBAL const int *gn_offsets,
                                          HS_GLOBAL const int *gn_nodes,
                                          HS_GLOBAL const double *prog, int count, int kind, int sa,
                                          int sb, double scale, int node, double p[3]) {
  hs_laplace_target(x, y, z, gn_offsets, gn_nodes, node, p);
  hs_relax(prog, count, kind, sa, sb, scale, p);
}

/* Unit tangents of a boundary node at p: for a surface node two orthogonal ones (t1, t2) of the
 * plane normal to grad phi; for a curve node one (t1), along grad f_a x grad f_b. Returns how many.
 */
HS_INLINE int hs_tangents(HS_GLOBAL const double *prog, int count, int kind, int sa, int sb,
                          const double p[3], double t1[3], double t2[3]) {
  double n[3];
  if (kind == HS_KIND_CURVE) {
    double ga[3], gb[3];
    hs_geom_face(prog, count, sa, p, ga);
    hs_geom_face(prog, count, sb, p, gb);
    n[0] = ga[1] * gb[2] - ga[2] * gb[1];
    n[1] = ga[2] * gb[0] - ga[0] * gb[2];
    n[2] = ga[0] * gb[1] - ga[1] * gb[0];
    const double len = hs_sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(len > 0.0)) return 0;
    t1[0] = n[0] / len, t1[1] = n[1] / len, t1[2] = n[2] / len;
    return 1;
  }
  int s;
  hs_geom_eval(prog, count, p, n, &s);
  const double len = hs_sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(len > 0.0)) return 0;
  n[0] /= len, n[1] /= len, n[2] /= len;
  /* t1: the coordinate axis least aligned with n, made orthogonal to it */
  const double ax = n[0] < 0 ? -n[0] : n[0], ay = n[1] < 0 ? -n[1] : n[1],
               az = n[2] < 0 ? -n[2] : n[2];
  double e[3] = {0.0, 0.0, 0.0};
  if (ax <= ay && ax <= az)
    e[0] = 1.0;
  else if (ay <= az)
    e[1] = 1.0;
  else
    e[2] = 1.0;
  const double d = e[0] * n[0] + e[1] * n[1] + e[2] * n[2];
  t1[0] = e[0] - d * n[0], t1[1] = e[1] - d * n[1], t1[2] = e[2] - d * n[2];
  const double l1 = hs_sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
  t1[0] /= l1, t1[1] /= l1, t1[2] /= l1;
  t2[0] = n[1] * t1[2] - n[2] * t1[1];
  t2[1] = n[2] * t1[0] - n[0] * t1[2];
  t2[2] = n[0] * t1[1] - n[1] * t1[0];
  return 2;
}

/* Gradient half for a boundary node (paper: gradient on the tangent plane, offsets eps T_u and
 * eps T_v, each offset point relaxed to the surface before J_s is evaluated). Writes f0, neg0 and
 * the unit descent direction d (in the tangent plane / along the curve). */
HS_INLINE int hs_boundary_gradient(HS_NODE_MESH_PARAMS, HS_GLOBAL const double *prog, int count,
                                   int kind, int sa, int sb, int node, double s_t, double alpha_max,
                                   double eps_rel, int mode, double *f0, int *neg0, double d[3]) {
  const double p0[3] = {x[node], y[node], z[node]};
  *f0 = hs_node_objective(HS_NODE_MESH_ARGS, node, p0[0], p0[1], p0[2], s_t, mode, neg0);
  const double eps = eps_rel * alpha_max;
  if (!(eps > 0.0)) return 0;
  double t[2][3];
  const int m = hs_tangents(prog, count, kind, sa, sb, p0, t[0], t[1]);
  double dir[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k < m; ++k) {
    double q[3] = {p0[0] + eps * t[k][0], p0[1] + eps * t[k][1], p0[2] + eps * t[k][2]};
    hs_relax(prog, count, kind, sa, sb, alpha_max, q);
    int neg;
    const double gk =
        (hs_node_objective(HS_NODE_MESH_ARGS, node, q[0], q[1], q[2], s_t, mode, &neg) - *f0) / eps;
    dir[0] += gk * t[k][0], dir[1] += gk * t[k][1], dir[2] += gk * t[k][2];
  }
  const double gn = hs_sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  if (!(gn > 0.0)) return 0;
  d[0] = dir[0] / gn, d[1] = dir[1] / gn, d[2] = dir[2] / gn;
  return 1;
}

/* Line-search half for a boundary node: like hs_node_line_search, each trial relaxed first. */
HS_INLINE int hs_boundary_line_search(HS_NODE_MESH_PARAMS, HS_GLOBAL const double *prog, int count,
                                      int kind, int sa, int sb, int node, double s_t,
                                      double alpha_max, int steps, int mode, double f0, int neg0,
                                      const double d[3], double p[3]) {
  const double x0 = x[node], y0 = y[node], z0 = z[node];
  double best = f0;
  int moved = 0;
  double alpha = alpha_max;
  for (int s = 0; s < steps; ++s) {
    double q[3] = {x0 + alpha * d[0], y0 + alpha * d[1], z0 + alpha * d[2]};
    hs_relax(prog, count, kind, sa, sb, alpha_max, q);
    int neg;
    const double f = hs_node_objective(HS_NODE_MESH_ARGS, node, q[0], q[1], q[2], s_t, mode, &neg);
    if (neg <= neg0 && f > best) {
      best = f;
      p[0] = q[0], p[1] = q[1], p[2] = q[2];
      moved = 1;
    }
    alpha *= 0.5;
  }
  return moved;
}

/* Dispatch on the node's kind, so that the backends make the same choice in one place. */
HS_INLINE void hs_any_laplace_target(HS_GLOBAL const double *x, HS_GLOBAL const double *y,
                                     HS_GLOBAL const double *z, HS_GLOBAL const int *nn_offsets,
                                     HS_GLOBAL const int *nn_nodes, HS_GLOBAL const int *gn_offsets,
                                     HS_GLOBAL const int *gn_nodes, HS_GLOBAL const double *prog,
                                     int count, HS_GLOBAL const unsigned char *kind,
                                     HS_GLOBAL const int *sa, HS_GLOBAL const int *sb,
                                     HS_GLOBAL const double *edge2, int node, double p[3]) {
  if (kind[node] == HS_KIND_VOLUME) {
    hs_laplace_target(x, y, z, nn_offsets, nn_nodes, node, p);
    return;
  }
  hs_boundary_laplace_target(x, y, z, gn_offsets, gn_nodes, prog, count, kind[node], sa[node],
                             sb[node], hs_sqrt(edge2[node]), node, p);
}

HS_INLINE int hs_any_optimize(HS_NODE_MESH_PARAMS, HS_GLOBAL const double *prog, int count,
                              int kind, int sa, int sb, int node, double s_t, double alpha_max,
                              double eps_rel, int steps, int mode, double p[3]) {
  double f0, d[3];
  int neg0;
  if (kind == HS_KIND_VOLUME)
    return hs_node_gradient(HS_NODE_MESH_ARGS, node, s_t, alpha_max, eps_rel, mode, &f0, &neg0,
                            d) &&
           hs_node_line_search(HS_NODE_MESH_ARGS, node, s_t, alpha_max, steps, mode, f0, neg0, d,
                               p);
  return hs_boundary_gradient(HS_NODE_MESH_ARGS, prog, count, kind, sa, sb, node, s_t, alpha_max,
                              eps_rel, mode, &f0, &neg0, d) &&
         hs_boundary_line_search(HS_NODE_MESH_ARGS, prog, count, kind, sa, sb, node, s_t, alpha_max,
                                 steps, mode, f0, neg0, d, p);
}

/* Whether the optimization may move a node of this kind. */
HS_INLINE int hs_may_optimize(int kind, int surface_opt) {
  return kind == HS_KIND_VOLUME || (surface_opt && kind != HS_KIND_VERTEX);
}

#endif
