/* A node's entity and the moves it allows (paper Fig. 2: curve and surface smoothing that project
 * to the geometry; optimization of surface nodes in the tangent plane), shared verbatim by the
 * reference backend and the kernels, for any kind of geometry (geometry.h). Every node has a kind
 * and up to two surface ids:
 *   HS_KIND_VOLUME   moves freely            HS_KIND_SURFACE  on surface a (with b >= 0:
 *                                                              and near its curve with b)
 *   HS_KIND_CURVE    on surfaces a and b     HS_KIND_VERTEX   never moves
 *   HS_KIND_FREED    a boundary node whose constraint was released (host/smooth/
 *                    constraint_release.cpp): moves as a volume node, but within
 *                    HS_FREED_BOUND of its length scale from surface a (with b >= 0:
 *                    and within HS_FREED_CURVE_BOUND of its old curve with b)
 * A volume node's entity is the whole space: its tangents are x, y, z and its relax is the
 * identity, so the one gradient and line search below serve every kind. "Relaxing" a point puts it
 * back on its entity (hs_geometry_relax_surface, hs_geometry_project onto the curve) with a fixed
 * number of steps and a tolerance relative to the node's length scale, so host and device take the
 * same steps. */
#ifndef HEXSMOOTH_BOUNDARY_OPS_H
#define HEXSMOOTH_BOUNDARY_OPS_H

#include "geometry.h"
#include "node_ops.h"

#define HS_KIND_VOLUME 0
#define HS_KIND_SURFACE 1
#define HS_KIND_CURVE 2
#define HS_KIND_VERTEX 3
#define HS_KIND_FREED 4
#define HS_FREED_BOUND 0.5
/* A staircase node that generation took off a curve (an image's interface meeting a box side or
 * another interface, host/generate/boundary_decisions.cpp) stays on its surface within this many
 * of its length scale of that curve: far enough to keep its quads from folding flat, near enough
 * that the interface it also bounds stays on the material boundary. */
#define HS_NEAR_CURVE_BOUND 0.25
/* A freed node that was a curve node (its sb kept) also stays within this many of its length
 * scale of that curve: free enough to untangle, but it does not wander along its surfaces. */
#define HS_FREED_CURVE_BOUND 1.0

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

/* Moves p towards q until it is within `bound` of it (along the line from q); returns whether it
 * moved. */
HS_INLINE int hs_pull_within(const double q[3], double bound, double p[3]) {
  const double d[3] = {p[0] - q[0], p[1] - q[1], p[2] - q[2]};
  const double len = hs_sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(len > bound)) return 0;
  const double t = bound / len;
  p[0] = q[0] + t * d[0], p[1] = q[1] + t * d[1], p[2] = q[2] + t * d[2];
  return 1;
}

/* Pulls p back to within HS_FREED_BOUND * scale of surface sa (a freed node); 0 where the
 * projection failed (p unbounded). */
HS_INLINE int hs_bound_to_surface(const hs_geometry *geom, int sa, hs_projection_rule rule,
                                  double scale, double p[3]) {
  double q[3] = {p[0], p[1], p[2]};
  if (!hs_geometry_relax_surface(geom, sa, rule, q)) return 0;
  hs_pull_within(q, HS_FREED_BOUND * scale, p);
  return 1;
}

/* Pulls p to within `bound` of its closest point on the curve where sa meets sb; returns whether
 * it moved (not where the curve has no point near p). */
HS_INLINE int hs_pull_near_curve(const hs_geometry *geom, int sa, int sb, hs_projection_rule rule,
                                 double bound, double p[3]) {
  double q[3] = {p[0], p[1], p[2]};
  const int ids[2] = {sa, sb};
  return hs_geometry_project(geom, ids, 2, rule, q) && hs_pull_within(q, bound, p);
}

/* Pulls p (on surface sa) to within HS_NEAR_CURVE_BOUND * scale of the curve where sa meets sb,
 * back on sa; where the curve has no point near p, the surface alone holds it. */
HS_INLINE int hs_bound_to_curve(const hs_geometry *geom, int sa, int sb, hs_projection_rule rule,
                                double scale, double p[3]) {
  if (!hs_pull_near_curve(geom, sa, sb, rule, HS_NEAR_CURVE_BOUND * scale, p)) return 1;
  return hs_geometry_relax_surface(geom, sa, rule, p);
}

/* Puts p back on a surface node's surface or a curve node's curve (a freed node within its bound);
 * other kinds stay where they are. Returns 0 where the projection failed. The caller drops such a point only for an image's
 * interfaces, whose fields are flat far from them (label_geometry.h); the other kinds keep what
 * they always did with it, and their bits. */
HS_INLINE int hs_relax(const hs_geometry *geom, int kind, int sa, int sb, double scale,
                       double p[3]) {
  const hs_projection_rule rule = hs_relax_rule(scale);
  if (kind == HS_KIND_FREED) {
    if (sb >= 0) hs_pull_near_curve(geom, sa, sb, rule, HS_FREED_CURVE_BOUND * scale, p);
    return hs_bound_to_surface(geom, sa, rule, scale, p);
  }
  if (kind == HS_KIND_SURFACE) {
    const int on = hs_geometry_relax_surface(geom, sa, rule, p);
    return on && sb >= 0 ? hs_bound_to_curve(geom, sa, sb, rule, scale, p) : on;
  }
  if (kind == HS_KIND_CURVE) {
    const int ids[2] = {sa, sb};
    return hs_geometry_project(geom, ids, 2, rule, p);
  }
  return 1;
}

/* Whether a point whose relax failed is not to be used (see hs_relax). */
HS_INLINE int hs_drop_unrelaxed(const hs_geometry *geom, int relaxed) {
  return !relaxed && geom->kind == HS_GEOMETRY_LABELS;
}

/* Laplacian target of a node of any kind: the mean of its neighbours on its entity (volume: all
 * its edge neighbours, nn; surface and curve: its entity neighbours, gn; CSR in canonical order),
 * relaxed onto the entity. */
HS_INLINE void hs_entity_laplace_target(HS_GLOBAL const double *x, HS_GLOBAL const double *y,
                                        HS_GLOBAL const double *z, HS_GLOBAL const int *nn_offsets,
                                        HS_GLOBAL const int *nn_nodes,
                                        HS_GLOBAL const int *gn_offsets,
                                        HS_GLOBAL const int *gn_nodes, const hs_geometry *geom,
                                        int kind, int sa, int sb, double edge2, int node,
                                        double p[3]) {
  if (kind == HS_KIND_VOLUME) {
    hs_laplace_target(x, y, z, nn_offsets, nn_nodes, node, p);
    return;
  }
  if (kind == HS_KIND_FREED)
    hs_laplace_target(x, y, z, nn_offsets, nn_nodes, node, p);
  else
    hs_laplace_target(x, y, z, gn_offsets, gn_nodes, node, p);
  if (hs_drop_unrelaxed(geom, hs_relax(geom, kind, sa, sb, hs_sqrt(edge2), p)))
    p[0] = x[node], p[1] = y[node], p[2] = z[node];  /* the node stays */
}

/* The unit directions a node may move in at p: x, y, z for a volume node; two orthogonal ones of
 * the tangent plane for a surface node; one along the curve for a curve node. Returns how many
 * (0 where the geometry gives no normal or direction there). */
HS_INLINE int hs_tangents(const hs_geometry *geom, int kind, int sa, int sb, const double p[3],
                          double t[3][3]) {
  double n[3];
  if (kind == HS_KIND_VOLUME || kind == HS_KIND_FREED) {
    for (int k = 0; k < 3; ++k) t[k][0] = t[k][1] = t[k][2] = 0.0, t[k][k] = 1.0;
    return 3;
  }
  if (kind == HS_KIND_CURVE) {
    hs_geometry_curve_direction(geom, sa, sb, p, n);
    const double len = hs_sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(len > 0.0)) return 0;
    t[0][0] = n[0] / len, t[0][1] = n[1] / len, t[0][2] = n[2] / len;
    return 1;
  }
  hs_geometry_surface_normal(geom, sa, p, n);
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
  double *t1 = t[0], *t2 = t[1];
  t1[0] = e[0] - d * n[0], t1[1] = e[1] - d * n[1], t1[2] = e[2] - d * n[2];
  const double l1 = hs_sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
  t1[0] /= l1, t1[1] /= l1, t1[2] /= l1;
  t2[0] = n[1] * t1[2] - n[2] * t1[1];
  t2[1] = n[2] * t1[0] - n[0] * t1[2];
  t2[2] = n[0] * t1[1] - n[1] * t1[0];
  return 2;
}

/* Gradient half of an optimization step (paper section 2, eq. 7): forward differences of the
 * nodal objective with offset eps = eps_rel * alpha_max along each of the node's tangents, each
 * offset point relaxed onto the entity before J_s is evaluated. Writes the objective f0 and its
 * negative-corner count at the old position, and the unit ascent direction d. Returns 0 where the
 * gradient vanishes (the node stays). */
HS_INLINE int hs_entity_gradient(HS_NODE_MESH_PARAMS, const hs_geometry *geom, int kind, int sa,
                                 int sb, int node, double s_t, double alpha_max, double eps_rel,
                                 int mode, double *f0, int *neg0, double d[3]) {
  const double p0[3] = {x[node], y[node], z[node]};
  *f0 = hs_node_objective(HS_NODE_MESH_ARGS, node, p0[0], p0[1], p0[2], s_t, mode, neg0);
  const double eps = eps_rel * alpha_max;
  if (!(eps > 0.0)) return 0;
  double t[3][3];
  const int m = hs_tangents(geom, kind, sa, sb, p0, t);
  double dir[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k < m; ++k) {
    double q[3] = {p0[0] + eps * t[k][0], p0[1] + eps * t[k][1], p0[2] + eps * t[k][2]};
    if (hs_drop_unrelaxed(geom, hs_relax(geom, kind, sa, sb, alpha_max, q))) continue;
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

/* Line-search half: trial points x0 + alpha * d for alpha = alpha_max, alpha_max/2, ... (steps of
 * them, a binary chop; d is a unit vector, so alpha is a length), each relaxed onto the entity;
 * the best trial that raises the objective above f0 without raising the count of negative corners
 * above neg0 wins (untangling: without that guard). Returns 1 and writes p when the node moves;
 * p is untouched otherwise. */
HS_INLINE int hs_entity_line_search(HS_NODE_MESH_PARAMS, const hs_geometry *geom, int kind, int sa,
                                    int sb, int node, double s_t, double alpha_max, int steps,
                                    int mode, double f0, int neg0, const double d[3], double p[3]) {
  const double x0 = x[node], y0 = y[node], z0 = z[node];
  double best = f0;
  int moved = 0;
  double alpha = alpha_max;
  const int neg_cap = mode == HS_OBJECTIVE_UNTANGLE ? 0x7fffffff : neg0; /* untangling: any count */
  for (int s = 0; s < steps; ++s) {
    double q[3] = {x0 + alpha * d[0], y0 + alpha * d[1], z0 + alpha * d[2]};
    const int relaxed = hs_relax(geom, kind, sa, sb, alpha_max, q);
    int neg;
    const double f = hs_node_objective_until(HS_NODE_MESH_ARGS, node, q[0], q[1], q[2], s_t, mode,
                                             HS_STOP_AT_OR_BELOW, best, neg_cap, &neg);
    if ((neg <= neg0 || mode == HS_OBJECTIVE_UNTANGLE) && f > best &&
        !hs_drop_unrelaxed(geom, relaxed)) {
      best = f;
      p[0] = q[0], p[1] = q[1], p[2] = q[2];
      moved = 1;
    }
    alpha *= 0.5;
  }
  return moved;
}

/* Whether the optimization may move a node of this kind. */
HS_INLINE int hs_may_optimize(int kind, int surface_opt) {
  return kind == HS_KIND_VOLUME || kind == HS_KIND_FREED ||
         (surface_opt && kind != HS_KIND_VERTEX);
}

#endif
