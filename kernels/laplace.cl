/* Laplacian pass and commit.
 *
 * hs_laplace: one work-item per node of a node set (set_nodes[set_begin .. set_begin+set_count)).
 *   Reads  x, y, z (old positions), the edge-neighbour CSR, and for smart passes the hex CSR.
 *   Writes nx, ny, nz at the set's nodes: the mean of the neighbours' old positions, or, in a smart
 *          pass where hs_laplace_accept refuses it, the old position; group_moved / group_max_rel:
 *          per work-group count of moved nodes and largest relative move.
 *   x, y, z must not alias nx, ny, nz.
 * hs_commit: one work-item per node of the set; copies nx, ny, nz into x, y, z at those nodes,
 *   ending the Jacobi pass. */
#pragma OPENCL FP_CONTRACT OFF
#include "common/node_ops.h"
#include "common/reduce.h"

__kernel void hs_laplace(__global const double *x, __global const double *y,
                         __global const double *z, __global double *nx, __global double *ny,
                         __global double *nz, __global const int *nn_offsets,
                         __global const int *nn_nodes, __global const int *hex_nodes,
                         __global const int *nh_offsets, __global const int *nh_hexes,
                         __global const unsigned char *nh_corner, __global const int *set_nodes,
                         int set_begin, int set_count, int smart, int mode,
                         __global int *group_moved, __global double *group_max_rel,
                         __local int *scratch_int, __local double *scratch_double) {
  const int i = (int)get_global_id(0);
  int moved = 0;
  double rel = 0.0;
  if (i < set_count) {
    const int node = set_nodes[set_begin + i];
    double p[3];
    hs_laplace_target(x, y, z, nn_offsets, nn_nodes, node, p);
    if (!smart || hs_laplace_accept(HS_NODE_MESH_ARGS, node, p, 0.0, mode)) {
      moved = 1;
      rel = hs_relative_move(x, y, z, nn_offsets, nn_nodes, node, p);
    } else {
      p[0] = x[node];
      p[1] = y[node];
      p[2] = z[node];
    }
    nx[node] = p[0];
    ny[node] = p[1];
    nz[node] = p[2];
  }
  const int count = hs_group_sum_int(scratch_int, moved);
  const double largest = hs_group_max_double(scratch_double, rel);
  if (get_local_id(0) == 0) {
    group_moved[get_group_id(0)] = count;
    group_max_rel[get_group_id(0)] = largest;
  }
}

__kernel void hs_commit(__global double *x, __global double *y, __global double *z,
                        __global const double *nx, __global const double *ny,
                        __global const double *nz, __global const int *set_nodes, int set_begin,
                        int set_count) {
  const int i = (int)get_global_id(0);
  if (i >= set_count) return;
  const int node = set_nodes[set_begin + i];
  x[node] = nx[node];
  y[node] = ny[node];
  z[node] = nz[node];
}
