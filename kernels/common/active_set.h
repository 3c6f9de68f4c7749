/* Active sets: which nodes a Jacobi (sub-)pass must evaluate. A node's step reads only old
 * positions in its neighbourhood (its inputs, below) and settings fixed for a kind of pass, so a
 * node none of whose inputs changed since its last evaluation would produce the same bits again:
 * it stays where it is (its position is an input too, so that evaluation did not move it) and
 * counts as moved exactly when that evaluation did. Shared verbatim by both backends.
 *
 * Stamps, one sub-pass one tick:
 *   changed[m]     the tick whose commit last changed m's bits (or a ghost exchange wrote it)
 *   seen[n]        the tick of n's last evaluation; valid from `epoch` on (an earlier one was of
 *                  another kind of pass, other settings, or positions since restored)
 *   last_moved[n]  what that evaluation returned
 * A node is due when its stamp is not valid or some input changed at or after it. */
#ifndef HEXSMOOTH_ACTIVE_SET_H
#define HEXSMOOTH_ACTIVE_SET_H

#include "hex_topology.h"
#include "hs_portable.h"

/* The stamps as a kernel takes them after its own arguments, and the per-group visited count. */
#ifdef __OPENCL_C_VERSION__
#define HS_ACTIVE_KERNEL_PARAMS                                                                 \
  __global const int *changed, __global int *seen, __global unsigned char *last_moved, int tick, \
      int epoch, __global int *group_visited, __local int *scratch_visited
#endif

/* Whether any of nodes[offsets[node] .. offsets[node + 1]) changed at or after tick `since`. */
HS_INLINE int hs_any_changed(HS_GLOBAL const int *changed, HS_GLOBAL const int *offsets,
                             HS_GLOBAL const int *nodes, int node, int since) {
  for (int i = offsets[node]; i < offsets[node + 1]; ++i)
    if (changed[nodes[i]] >= since) return 1;
  return 0;
}

/* Whether a corner of any hex around the node (the node itself among them) changed at or after
 * `since`: the inputs of the nodal objective, hence of the smart acceptance and the optimization. */
HS_INLINE int hs_hex_corner_changed(HS_GLOBAL const int *changed, HS_GLOBAL const int *hex_nodes,
                                    HS_GLOBAL const int *nh_offsets,
                                    HS_GLOBAL const int *nh_hexes, int node, int since) {
  for (int i = nh_offsets[node]; i < nh_offsets[node + 1]; ++i)
    for (int a = 0; a < HS_HEX_CORNERS; ++a)
      if (changed[hex_nodes[HS_HEX_CORNERS * nh_hexes[i] + a]] >= since) return 1;
  return 0;
}

/* Whether a Laplacian step of the node is due. Inputs: the node, its edge neighbours (a volume
 * node's target) and entity neighbours (a boundary node's, whose relax starts from their mean);
 * in a smart pass (smart = 1, hex CSR given) also the corners of its hexes. */
HS_INLINE int hs_laplace_due(HS_GLOBAL const int *changed, HS_GLOBAL const int *seen, int epoch,
                             HS_GLOBAL const int *nn_offsets, HS_GLOBAL const int *nn_nodes,
                             HS_GLOBAL const int *gn_offsets, HS_GLOBAL const int *gn_nodes,
                             HS_GLOBAL const int *hex_nodes, HS_GLOBAL const int *nh_offsets,
                             HS_GLOBAL const int *nh_hexes, int smart, int node) {
  const int since = seen[node];
  if (since < epoch || changed[node] >= since) return 1;
  if (smart) return hs_hex_corner_changed(changed, hex_nodes, nh_offsets, nh_hexes, node, since) ||
                    hs_any_changed(changed, gn_offsets, gn_nodes, node, since);
  return hs_any_changed(changed, nn_offsets, nn_nodes, node, since) ||
         hs_any_changed(changed, gn_offsets, gn_nodes, node, since);
}

/* Whether an optimization step of the node is due: its inputs are the corners of its hexes (the
 * objective), its scales alpha_max and S_t (fixed from begin_optimization on: a new epoch). */
HS_INLINE int hs_optimize_due(HS_GLOBAL const int *changed, HS_GLOBAL const int *seen, int epoch,
                              HS_GLOBAL const int *hex_nodes, HS_GLOBAL const int *nh_offsets,
                              HS_GLOBAL const int *nh_hexes, int node) {
  const int since = seen[node];
  return since < epoch ||
         hs_hex_corner_changed(changed, hex_nodes, nh_offsets, nh_hexes, node, since);
}

/* Whether hex h's Js must be computed again: a corner changed after tick `since`, the tick of
 * the last commit before its Js was computed (a cache of every hex's Js between sweeps). */
HS_INLINE int hs_hex_due(HS_GLOBAL const int *changed, HS_GLOBAL const int *hex_nodes, int h,
                         int since) {
  for (int a = 0; a < HS_HEX_CORNERS; ++a)
    if (changed[hex_nodes[HS_HEX_CORNERS * h + a]] > since) return 1;
  return 0;
}

/* Records an evaluation of the node at `tick` that returned `moved`. */
HS_INLINE void hs_note_evaluation(HS_GLOBAL int *seen, HS_GLOBAL unsigned char *last_moved,
                                  int node, int tick, int moved) {
  seen[node] = tick;
  last_moved[node] = (unsigned char)moved;
}

/* What a step that is not due gives: the node where it stands, as moved as its last evaluation
 * said (a node may "move" to its own position), relative move 0. */
HS_INLINE int hs_step_not_due(HS_GLOBAL const double *x, HS_GLOBAL const double *y,
                              HS_GLOBAL const double *z, HS_GLOBAL const unsigned char *last_moved,
                              int node, double p[3], double *rel2) {
  p[0] = x[node];
  p[1] = y[node];
  p[2] = z[node];
  *rel2 = 0.0;
  return last_moved[node];
}

/* Whether a commit changes bits (not ==: -0.0 and 0.0 differ, and a sum may tell them apart). */
HS_INLINE int hs_bits_differ(double a, double b) {
  union {
    double d;
    HS_U64 u; /* one compare, not eight of bytes */
  } ua, ub;
  ua.d = a;
  ub.d = b;
  return ua.u != ub.u;
}

HS_INLINE int hs_position_changes(double x0, double y0, double z0, double x1, double y1,
                                  double z1) {
  return hs_bits_differ(x0, x1) || hs_bits_differ(y0, y1) || hs_bits_differ(z0, z1);
}

#endif
