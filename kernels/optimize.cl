/* Targeted optimization (paper section 2), as two launches per node set:
 *
 * hs_gradient: one work-item per node of the set. For marked nodes, the objective f0 and its
 *   negative-corner count at the old position and the unit finite-difference gradient (eq. 7);
 *   for surface and curve nodes in the tangent plane / along the curve (boundary_ops.h).
 *   Reads x, y, z, the hex CSR, marked, alpha (alpha_max per node), target (S_t per node).
 *   Only a node that is due (common/active_set.h: changed, seen, epoch) is evaluated, stamped
 *   seen at tick. Writes f0, neg0, dir (3 per slot), has_dir (HS_STEP_*) at the set slot i.
 * hs_line_search: one work-item per node of the set. Binary-chop trials along dir; writes the best
 *   accepted position (or the old one) to nx, ny, nz at the node, last_moved at an evaluated node,
 *   and the per-group move and evaluated-node counts at entry group_base + group id (a node not
 *   due counts as moved as its last evaluation did).
 *   x, y, z must not alias nx, ny, nz; hs_commit (laplace.cl) then ends the pass.
 * hs_begin_optimization: one work-item per node: alpha = mean edge length at the node, target =
 *   the constant S_t, the node's alpha, or 0 (no size factor).
 * The per-node work is that of common/node_steps.h, the same the reference backend runs. */
#pragma OPENCL FP_CONTRACT OFF
#include "common/active_set.h"
#include "common/node_steps.h"

/* What hs_gradient leaves in has_dir[i] for the line search. */
#define HS_STEP_NOT_TAKEN 0 /* not a target */
#define HS_STEP_SEARCH 1    /* evaluated, with a direction */
#define HS_STEP_STAYS 2     /* evaluated, no direction: stays */
#define HS_STEP_NOT_DUE 3   /* inputs unchanged (active_set.h): as moved as last time */
#include "common/reduce.h"

__kernel void hs_gradient(__global const double *x, __global const double *y,
                          __global const double *z, __global const int *hex_nodes,
                          __global const int *nh_offsets, __global const int *nh_hexes,
                          __global const unsigned char *nh_corner, __global const int *set_nodes,
                          int set_begin, int set_count, __global const unsigned char *marked,
                          __global const double *alpha, __global const double *target,
                          double eps_rel, int mode, __global double *f0, __global int *neg0,
                          __global double *dir, __global unsigned char *has_dir,
                          HS_GEOMETRY_KERNEL_PARAMS, __global const unsigned char *kind,
                          __global const int *sa, __global const int *sb,
                          __global const int *changed, __global int *seen,
                          __global unsigned char *last_moved, int tick, int epoch) {
  const int i = (int)get_global_id(0);
  const hs_geometry geometry = HS_GEOMETRY_OF_KERNEL_PARAMS, *geom = &geometry;
  if (i >= set_count) return;
  const int node = set_nodes[set_begin + i];
  int ok = HS_STEP_NOT_TAKEN;
  double f = 0.0, d[3] = {0.0, 0.0, 0.0};
  int neg = 0;
  if (marked[node] && !hs_optimize_due(changed, seen, epoch, hex_nodes, nh_offsets, nh_hexes, node))
    ok = HS_STEP_NOT_DUE;
  else if (marked[node]) {
    ok = hs_gradient_step(HS_NODE_MESH_ARGS, HS_NODE_KIND_ARGS, node, target[node], alpha[node],
                          eps_rel, mode, &f, &neg, d)
             ? HS_STEP_SEARCH
             : HS_STEP_STAYS;
    hs_note_evaluation(seen, last_moved, node, tick, 0);  /* the line search sets a move */
  }
  f0[i] = f;
  neg0[i] = neg;
  dir[3 * i + 0] = d[0];
  dir[3 * i + 1] = d[1];
  dir[3 * i + 2] = d[2];
  has_dir[i] = (unsigned char)ok;
}

__kernel void hs_line_search(__global const double *x, __global const double *y,
                             __global const double *z, __global const int *hex_nodes,
                             __global const int *nh_offsets, __global const int *nh_hexes,
                             __global const unsigned char *nh_corner, __global const int *set_nodes,
                             int set_begin, int set_count, __global const double *alpha,
                             __global const double *target, int steps, int mode,
                             __global const double *f0, __global const int *neg0,
                             __global const double *dir, __global const unsigned char *has_dir,
                             __global double *nx, __global double *ny, __global double *nz,
                             __global int *group_moved, __local int *scratch_int, int group_base,
                             HS_GEOMETRY_KERNEL_PARAMS, __global const unsigned char *kind,
                             __global const int *sa, __global const int *sb,
                             __global unsigned char *last_moved, __global int *group_visited,
                             __local int *scratch_visited) {
  const int i = (int)get_global_id(0);
  const hs_geometry geometry = HS_GEOMETRY_OF_KERNEL_PARAMS, *geom = &geometry;
  int moved = 0, visited = 0;
  if (i < set_count) {
    const int node = set_nodes[set_begin + i];
    double p[3] = {x[node], y[node], z[node]};
    visited = has_dir[i] == HS_STEP_SEARCH || has_dir[i] == HS_STEP_STAYS;
    if (has_dir[i] == HS_STEP_NOT_DUE) moved = last_moved[node];
    if (has_dir[i] == HS_STEP_SEARCH) {
      const double d[3] = {dir[3 * i + 0], dir[3 * i + 1], dir[3 * i + 2]};
      moved = hs_line_search_step(HS_NODE_MESH_ARGS, HS_NODE_KIND_ARGS, node, target[node],
                                  alpha[node], steps, mode, f0[i], neg0[i], d, p);
      last_moved[node] = (unsigned char)moved;
    }
    nx[node] = p[0];
    ny[node] = p[1];
    nz[node] = p[2];
  }
  hs_group_sum(scratch_int, moved, group_moved, group_base);
  hs_group_sum(scratch_visited, visited, group_visited, group_base);
}

__kernel void hs_begin_optimization(__global const double *x, __global const double *y,
                                    __global const double *z, __global const int *nn_offsets,
                                    __global const int *nn_nodes, int num_nodes, int size_factor,
                                    double target_size, __global double *alpha,
                                    __global double *target) {
  const int n = (int)get_global_id(0);
  if (n >= num_nodes) return;
  double a, s_t;
  hs_optimization_scales(x, y, z, nn_offsets, nn_nodes, n, size_factor, target_size, &a, &s_t);
  alpha[n] = a;
  target[n] = s_t;
}
