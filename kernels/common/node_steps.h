/* One node's step of each pass, for a node of any kind: what the reference backend's loops and
 * the kernels' work-items both run, so that a backend only loops or launches. Written once here
 * and shared verbatim (host: -ffp-contract=off; kernels: FP_CONTRACT OFF).
 *
 * A node's kind (boundary_ops.h) picks its entity: the whole space for a volume node, its surface
 * or curve otherwise. Vertices are never in a sub-pass's node set.
 *
 * Arrays besides node_ops.h's mesh arrays (HS_NODE_MESH_PARAMS):
 *   nn_offsets/nn_nodes  the edge neighbours of each node
 *   gn_offsets/gn_nodes  the neighbours of a surface or curve node on its entity
 *   edge2                each node's mean squared edge length at the input (hs_node_mean_edge2)
 *   geom                 the geometry (geometry.h; the kernels build it from their arguments)
 *   kind, sa, sb         each node's HS_KIND_* and surface ids (-1 where it has none) */
#ifndef HEXSMOOTH_NODE_STEPS_H
#define HEXSMOOTH_NODE_STEPS_H

#include "boundary_ops.h"

#define HS_NODE_KIND_PARAMS                                                              \
  const hs_geometry *geom, HS_GLOBAL const unsigned char *kind, HS_GLOBAL const int *sa, \
      HS_GLOBAL const int *sb
#define HS_NODE_KIND_ARGS geom, kind, sa, sb

/* Whether a guarded Laplacian pass takes the smart acceptance at a node: at the nodes marked near
 * bad hexes (smart_at), and at every boundary node, whose plain moves would flatten the part's
 * curved surfaces (a plain surface step shrank the bunny's meshed volume past 2% at 20 cells). */
HS_INLINE int hs_guarded_smart(HS_GLOBAL const unsigned char *smart_at,
                               HS_GLOBAL const unsigned char *kind, int node) {
  return smart_at[node] || kind[node] != HS_KIND_VOLUME;
}

/* Laplacian step (plain or smart pass): p = the node's Laplacian target (hs_entity_laplace_target);
 * in a smart pass (smart = 1; then the hex CSR must be given) the old position instead where
 * hs_laplace_accept refuses the move. Returns 1 when the node moves, with its squared move over
 * edge2 in *rel2 (0 otherwise). A caller passing a constant smart gets only its own branch. */
HS_INLINE int hs_laplace_step(HS_NODE_MESH_PARAMS, HS_GLOBAL const int *nn_offsets,
                              HS_GLOBAL const int *nn_nodes, HS_GLOBAL const int *gn_offsets,
                              HS_GLOBAL const int *gn_nodes, HS_GLOBAL const double *edge2,
                              HS_NODE_KIND_PARAMS, int smart, int mode, int node, double p[3],
                              double *rel2) {
  hs_entity_laplace_target(x, y, z, nn_offsets, nn_nodes, gn_offsets, gn_nodes, geom, kind[node],
                           sa[node], sb[node], edge2[node], node, p);
  if (smart && !hs_laplace_accept(HS_NODE_MESH_ARGS, node, p, 0.0, mode)) {
    p[0] = x[node];
    p[1] = y[node];
    p[2] = z[node];
    *rel2 = 0.0;
    return 0;
  }
  *rel2 = hs_relative_move2(x[node], y[node], z[node], p, edge2[node]);
  return 1;
}

/* The optimization's scales of a node at its start: alpha_max, the node's mean edge length, and
 * S_t (hs_target_size). */
HS_INLINE void hs_optimization_scales(HS_GLOBAL const double *x, HS_GLOBAL const double *y,
                                      HS_GLOBAL const double *z, HS_GLOBAL const int *nn_offsets,
                                      HS_GLOBAL const int *nn_nodes, int node, int size_factor,
                                      double target_size, double *alpha_max, double *s_t) {
  const double a = hs_node_mean_edge(x, y, z, nn_offsets, nn_nodes, node);
  *alpha_max = a;
  *s_t = hs_target_size(size_factor, target_size, a);
}

/* Whether the optimization targets a node: free, of a kind it may move (hs_may_optimize; with
 * boundary_nodes surface and curve nodes too), and in a hex that holds a node touching a hex at
 * or below the threshold (touches_bad: hs_node_touches_bad_hex per node). */
HS_INLINE int hs_node_is_target(HS_GLOBAL const unsigned char *fixed,
                                HS_GLOBAL const unsigned char *kind, int boundary_nodes,
                                HS_GLOBAL const int *hex_nodes, HS_GLOBAL const int *nh_offsets,
                                HS_GLOBAL const int *nh_hexes,
                                HS_GLOBAL const unsigned char *touches_bad, int node) {
  return !fixed[node] && hs_may_optimize(kind[node], boundary_nodes) &&
         hs_node_near_bad_hex(hex_nodes, nh_offsets, nh_hexes, touches_bad, node);
}

/* The s_t a step passes to the nodal objective: the untangling objective measures corner volumes
 * against the node's mean edge (alpha_max) and has no size factor; the others take S_t. */
HS_INLINE double hs_objective_scale(int mode, double s_t, double alpha_max) {
  return mode == HS_OBJECTIVE_UNTANGLE ? alpha_max : s_t;
}

/* The two halves of an optimization step for a node of any kind (boundary_ops.h): the objective
 * f0 and its negative-corner count at the old position and the unit ascent direction d (volume:
 * along x, y, z; surface: in the tangent plane; curve: along the curve); then the line search,
 * which writes p and returns 1 when the node moves. */
HS_INLINE int hs_gradient_step(HS_NODE_MESH_PARAMS, HS_NODE_KIND_PARAMS, int node, double s_t,
                               double alpha_max, double eps_rel, int mode, double *f0, int *neg0,
                               double d[3]) {
  return hs_entity_gradient(HS_NODE_MESH_ARGS, geom, kind[node], sa[node], sb[node], node,
                            hs_objective_scale(mode, s_t, alpha_max), alpha_max, eps_rel, mode, f0,
                            neg0, d);
}

HS_INLINE int hs_line_search_step(HS_NODE_MESH_PARAMS, HS_NODE_KIND_PARAMS, int node, double s_t,
                                  double alpha_max, int steps, int mode, double f0, int neg0,
                                  const double d[3], double p[3]) {
  return hs_entity_line_search(HS_NODE_MESH_ARGS, geom, kind[node], sa[node], sb[node], node,
                               hs_objective_scale(mode, s_t, alpha_max), alpha_max, steps, mode, f0,
                               neg0, d, p);
}

/* A whole optimization step (gradient, then line search) for a backend that needs no split. */
HS_INLINE int hs_optimize_step(HS_NODE_MESH_PARAMS, HS_NODE_KIND_PARAMS, int node, double s_t,
                               double alpha_max, double eps_rel, int steps, int mode, double p[3]) {
  double f0, d[3];
  int neg0;
  return hs_gradient_step(HS_NODE_MESH_ARGS, HS_NODE_KIND_ARGS, node, s_t, alpha_max, eps_rel, mode,
                          &f0, &neg0, d) &&
         hs_line_search_step(HS_NODE_MESH_ARGS, HS_NODE_KIND_ARGS, node, s_t, alpha_max, steps,
                             mode, f0, neg0, d, p);
}

#endif
