/* Laplacian passes and the commit that ends a pass.
 *
 * hs_laplace_plain: one work-item per node of a node set (set_nodes[set_begin .. +set_count)).
 *   Reads  x, y, z (old positions), the edge-neighbour CSR, edge2 (the node's mean squared edge
 *          length from the input, the scale of the convergence measure); for boundary nodes
 *          (kind, sa, sb) their entity-neighbour CSR (gn) and the geometry program.
 *   Writes nx, ny, nz at the set's nodes: the mean of the neighbours' old positions (boundary
 *          nodes: of their entity neighbours, relaxed onto the entity);
 *          group_moved / group_max_rel2: per work-group count of moved nodes and largest squared
 *          relative move, at entry group_base + group id. x, y, z must not alias nx, ny, nz.
 * hs_laplace_smart: the same, but a node keeps its old position where hs_laplace_accept refuses
 *   the move (it also reads the hex CSR). A separate kernel so that the plain sweep stays small.
 * hs_commit: one work-item per node of the set; copies nx, ny, nz into x, y, z at those nodes,
 *   ending the Jacobi pass.
 * hs_pack_nodes / hs_unpack_nodes: one work-item per node of list[begin .. +count); the ghost
 *   exchange of a distributed run moves only these through the host: pack writes x, y, z of the
 *   nodes a rank sends into out (3 per node), unpack writes received positions into both
 *   buffers. */
#pragma OPENCL FP_CONTRACT OFF
#include "common/boundary_ops.h"
#include "common/reduce.h"

/* One node of a Laplacian sub-pass: the target of its kind, in a smart pass the acceptance test
 * (a refused node keeps its old position), the write to nx/ny/nz. Returns 1 when it moved, with
 * its squared relative move in *rel2. smart is a constant at each call, so each kernel gets only
 * its own branch. */
static inline int hs_laplace_node(
    __global const double *x, __global const double *y, __global const double *z,
    __global double *nx, __global double *ny, __global double *nz, __global const int *nn_offsets,
    __global const int *nn_nodes, __global const double *edge2, __global const int *gn_offsets,
    __global const int *gn_nodes, __global const double *prog, int geom_count,
    __global const unsigned char *kind, __global const int *sa, __global const int *sb,
    __global const int *hex_nodes, __global const int *nh_offsets, __global const int *nh_hexes,
    __global const unsigned char *nh_corner, int mode, int smart, int node, double *rel2) {
  double p[3];
  hs_any_laplace_target(x, y, z, nn_offsets, nn_nodes, gn_offsets, gn_nodes, prog, geom_count,
                        kind, sa, sb, edge2, node, p);
  int moved = 1;
  if (smart && !hs_laplace_accept(HS_NODE_MESH_ARGS, node, p, 0.0, mode)) {
    moved = 0;
    p[0] = x[node];
    p[1] = y[node];
    p[2] = z[node];
  }
  *rel2 = moved ? hs_relative_move2(x[node], y[node], z[node], p, edge2[node]) : 0.0;
  nx[node] = p[0];
  ny[node] = p[1];
  nz[node] = p[2];
  return moved;
}

__kernel void hs_laplace_plain(__global const double *x, __global const double *y,
                               __global const double *z, __global double *nx, __global double *ny,
                               __global double *nz, __global const int *nn_offsets,
                               __global const int *nn_nodes, __global const double *edge2,
                               __global const int *set_nodes, int set_begin, int set_count,
                               __global int *group_moved, __global double *group_max_rel2,
                               __local int *scratch_int, __local double *scratch_double,
                               int group_base, __global const int *gn_offsets,
                               __global const int *gn_nodes, __global const double *prog,
                               int geom_count, __global const unsigned char *kind,
                               __global const int *sa, __global const int *sb) {
  const int i = (int)get_global_id(0);
  int moved = 0;
  double rel2 = 0.0;
  if (i < set_count)
    moved = hs_laplace_node(x, y, z, nx, ny, nz, nn_offsets, nn_nodes, edge2, gn_offsets, gn_nodes,
                            prog, geom_count, kind, sa, sb, 0, 0, 0, 0, 0, 0,
                            set_nodes[set_begin + i], &rel2);
  hs_group_sum_max(scratch_int, scratch_double, moved, rel2, group_moved, group_max_rel2,
                   group_base);
}

__kernel void hs_laplace_smart(__global const double *x, __global const double *y,
                               __global const double *z, __global double *nx, __global double *ny,
                               __global double *nz, __global const int *nn_offsets,
                               __global const int *nn_nodes, __global const double *edge2,
                               __global const int *set_nodes, int set_begin, int set_count,
                               __global int *group_moved, __global double *group_max_rel2,
                               __local int *scratch_int, __local double *scratch_double,
                               int group_base, __global const int *hex_nodes,
                               __global const int *nh_offsets, __global const int *nh_hexes,
                               __global const unsigned char *nh_corner, int mode,
                               __global const int *gn_offsets, __global const int *gn_nodes,
                               __global const double *prog, int geom_count,
                               __global const unsigned char *kind, __global const int *sa,
                               __global const int *sb) {
  const int i = (int)get_global_id(0);
  int moved = 0;
  double rel2 = 0.0;
  if (i < set_count)
    moved = hs_laplace_node(x, y, z, nx, ny, nz, nn_offsets, nn_nodes, edge2, gn_offsets, gn_nodes,
                            prog, geom_count, kind, sa, sb, hex_nodes, nh_offsets, nh_hexes,
                            nh_corner, mode, 1, set_nodes[set_begin + i], &rel2);
  hs_group_sum_max(scratch_int, scratch_double, moved, rel2, group_moved, group_max_rel2,
                   group_base);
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
                              int count, __global double *x, __global double *y,
                              __global double *z, __global double *nx, __global double *ny,
                              __global double *nz) {
  const int i = (int)get_global_id(0);
  if (i >= count) return;
  const int node = list[begin + i];
  x[node] = nx[node] = in[3 * i];
  y[node] = ny[node] = in[3 * i + 1];
  z[node] = nz[node] = in[3 * i + 2];
}
