/* Laplacian passes and the commit that ends a pass.
 *
 * hs_laplace_plain: one work-item per node of a node set (set_nodes[set_begin .. +set_count)).
 *   Reads  x, y, z (old positions), the edge-neighbour CSR, edge2 (the node's mean squared edge
 *          length from the input, the scale of the convergence measure); for boundary nodes
 *          (kind, sa, sb) their entity-neighbour CSR (gn) and the geometry (geometry.h).
 *   Writes nx, ny, nz at the set's nodes: the mean of the neighbours' old positions (boundary
 *          nodes: of their entity neighbours, relaxed onto the entity);
 *          group_moved / group_max_rel2: per work-group count of moved nodes and largest squared
 *          relative move, at entry group_base + group id. x, y, z must not alias nx, ny, nz.
 * hs_laplace_smart: the same, but a node keeps its old position where hs_laplace_accept refuses
 *   the move (it also reads the hex CSR). A separate kernel so that the plain sweep stays small.
 *   guarded = 1: the acceptance only where hs_guarded_smart says (smart_at: the nodes marked
 *   near bad hexes); the others move as in a plain step (host/backend/backend.hpp, LaplaceStep).
 *   Both run hs_laplace_step (common/node_steps.h) per work-item, as the reference backend does
 *   per node, where the node is due (common/active_set.h: changed, seen, last_moved, tick,
 *   epoch; a node that is not due writes its old position and its last moved flag);
 *   group_visited: per work-group count of nodes evaluated.
 * hs_commit: one work-item per node of the set; stamps changed[node] = tick where nx, ny, nz
 *   differ from x, y, z in any bit, then (copy = 1) copies them into x, y, z, ending the Jacobi
 *   pass (copy = 0: after a buffer swap, x already holds the new positions).
 * hs_pack_nodes / hs_unpack_nodes: one work-item per node of list[begin .. +count); the ghost
 *   exchange of a distributed run moves only these through the host: pack writes x, y, z of the
 *   nodes a rank sends into out (3 per node), unpack writes received positions into both
 *   buffers and stamps those nodes changed at tick. */
#pragma OPENCL FP_CONTRACT OFF
#include "common/active_set.h"
#include "common/node_steps.h"
#include "common/reduce.h"

__kernel void hs_laplace_plain(
    __global const double *x, __global const double *y, __global const double *z,
    __global double *nx, __global double *ny, __global double *nz, __global const int *nn_offsets,
    __global const int *nn_nodes, __global const double *edge2, __global const int *set_nodes,
    int set_begin, int set_count, __global int *group_moved, __global double *group_max_rel2,
    __local int *scratch_int, __local double *scratch_double, int group_base,
    __global const int *gn_offsets, __global const int *gn_nodes, HS_GEOMETRY_KERNEL_PARAMS,
    __global const unsigned char *kind, __global const int *sa, __global const int *sb,
    HS_ACTIVE_KERNEL_PARAMS) {
  const int i = (int)get_global_id(0);
  const hs_geometry geometry = HS_GEOMETRY_OF_KERNEL_PARAMS, *geom = &geometry;
  int moved = 0, visited = 0;
  double rel2 = 0.0;
  if (i < set_count) {
    const int node = set_nodes[set_begin + i];
    double p[3];
    if (hs_laplace_due(changed, seen, epoch, nn_offsets, nn_nodes, gn_offsets, gn_nodes, 0, 0, 0,
                       0, node)) {
      moved = hs_laplace_step(x, y, z, 0, 0, 0, 0, nn_offsets, nn_nodes, gn_offsets, gn_nodes,
                              edge2, geom, kind, sa, sb, 0, 0, node, p, &rel2);
      hs_note_evaluation(seen, last_moved, node, tick, moved);
      visited = 1;
    } else {
      moved = hs_step_not_due(x, y, z, last_moved, node, p, &rel2);
    }
    nx[node] = p[0];
    ny[node] = p[1];
    nz[node] = p[2];
  }
  hs_group_sum_max(scratch_int, scratch_double, moved, rel2, group_moved, group_max_rel2,
                   group_base);
  hs_group_sum(scratch_visited, visited, group_visited, group_base);
}

__kernel void hs_laplace_smart(
    __global const double *x, __global const double *y, __global const double *z,
    __global double *nx, __global double *ny, __global double *nz, __global const int *nn_offsets,
    __global const int *nn_nodes, __global const double *edge2, __global const int *set_nodes,
    int set_begin, int set_count, __global int *group_moved, __global double *group_max_rel2,
    __local int *scratch_int, __local double *scratch_double, int group_base,
    __global const int *hex_nodes, __global const int *nh_offsets, __global const int *nh_hexes,
    __global const unsigned char *nh_corner, int mode, __global const int *gn_offsets,
    __global const int *gn_nodes, HS_GEOMETRY_KERNEL_PARAMS, __global const unsigned char *kind,
    __global const int *sa, __global const int *sb, __global const unsigned char *smart_at,
    int guarded, HS_ACTIVE_KERNEL_PARAMS) {
  const int i = (int)get_global_id(0);
  const hs_geometry geometry = HS_GEOMETRY_OF_KERNEL_PARAMS, *geom = &geometry;
  int moved = 0, visited = 0;
  double rel2 = 0.0;
  if (i < set_count) {
    const int node = set_nodes[set_begin + i];
    double p[3];
    if (hs_laplace_due(changed, seen, epoch, nn_offsets, nn_nodes, gn_offsets, gn_nodes, hex_nodes,
                       nh_offsets, nh_hexes, 1, node)) {
      const int smart = guarded ? hs_guarded_smart(smart_at, kind, node) : 1;
      moved = hs_laplace_step(x, y, z, hex_nodes, nh_offsets, nh_hexes, nh_corner, nn_offsets,
                              nn_nodes, gn_offsets, gn_nodes, edge2, geom, kind, sa, sb, smart,
                              mode, node, p, &rel2);
      hs_note_evaluation(seen, last_moved, node, tick, moved);
      visited = 1;
    } else {
      moved = hs_step_not_due(x, y, z, last_moved, node, p, &rel2);
    }
    nx[node] = p[0];
    ny[node] = p[1];
    nz[node] = p[2];
  }
  hs_group_sum_max(scratch_int, scratch_double, moved, rel2, group_moved, group_max_rel2,
                   group_base);
  hs_group_sum(scratch_visited, visited, group_visited, group_base);
}

__kernel void hs_commit(__global double *x, __global double *y, __global double *z,
                        __global const double *nx, __global const double *ny,
                        __global const double *nz, __global const int *set_nodes, int set_begin,
                        int set_count, __global int *changed, int tick, int copy) {
  const int i = (int)get_global_id(0);
  if (i >= set_count) return;
  const int node = set_nodes[set_begin + i];
  if (hs_position_changes(x[node], y[node], z[node], nx[node], ny[node], nz[node]))
    changed[node] = tick;
  if (!copy) return;
  x[node] = nx[node];
  y[node] = ny[node];
  z[node] = nz[node];
}

__kernel void hs_pack_nodes(__global const double *x, __global const double *y,
                            __global const double *z, __global const int *list, int begin,
                            int count, __global double *out) {
  const int i = (int)get_global_id(0);
  if (i >= count) return;
  const int node = list[begin + i];
  out[3 * i] = x[node];
  out[3 * i + 1] = y[node];
  out[3 * i + 2] = z[node];
}

__kernel void hs_unpack_nodes(__global const double *in, __global const int *list, int begin,
                              int count, __global double *x, __global double *y, __global double *z,
                              __global double *nx, __global double *ny, __global double *nz,
                              __global int *changed, int tick) {
  const int i = (int)get_global_id(0);
  if (i >= count) return;
  const int node = list[begin + i];
  changed[node] = tick;
  x[node] = nx[node] = in[3 * i];
  y[node] = ny[node] = in[3 * i + 1];
  z[node] = nz[node] = in[3 * i + 2];
}
