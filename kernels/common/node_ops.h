/* Per-node smoothing operations shared verbatim by the reference backend and the OpenCL kernels:
 * Laplacian target, nodal objective (paper eqs. 3-6) and the smart-Laplacian acceptance (the
 * gradient and line search, for nodes of every kind, are in boundary_ops.h). Each reads the OLD
 * coordinates only and returns a proposed position; the caller commits proposals after the whole
 * (sub-)pass (Jacobi).
 *
 * Mesh arrays (CSR, every list in canonical global-id order so sums never depend on storage order):
 *   x, y, z             node coordinates (structure of arrays)
 *   hex_nodes           8 node indices per hex, VTK order
 *   nh_offsets/nh_hexes the hexes around each node; nh_corner: the node's corner in that hex
 *   nn_offsets/nn_nodes the edge neighbours of each node */
#ifndef HEXSMOOTH_NODE_OPS_H
#define HEXSMOOTH_NODE_OPS_H

#include "hex_quality.h"

#define HS_NODE_MESH_PARAMS                                                        \
  HS_GLOBAL const double *x, HS_GLOBAL const double *y, HS_GLOBAL const double *z, \
      HS_GLOBAL const int *hex_nodes, HS_GLOBAL const int *nh_offsets,             \
      HS_GLOBAL const int *nh_hexes, HS_GLOBAL const unsigned char *nh_corner
#define HS_NODE_MESH_ARGS x, y, z, hex_nodes, nh_offsets, nh_hexes, nh_corner

/* Which corners form a node's objective. */
#define HS_OBJECTIVE_NODE_CORNERS 0     /* paper eq. 3: the corner at the node in each hex */
#define HS_OBJECTIVE_AFFECTED_CORNERS 1 /* also the 3 corners whose edges end at the node */
/* Untangling: the affected corners' shortfall below HS_UNTANGLE_MARGIN, summed (in the canonical
 * order of the node's hexes) and negated. Where the minimum has ties a move that lifts one
 * corner and lowers another changes nothing, so the minimum stalls on a tangle; the sum sees
 * both. Moves may trade one corner's negativity for another's (no negative-count guard). To it
 * each corner adds its volume's shortfall below HS_UNTANGLE_VOLUME (hs_corner_volume_ratio
 * against the node's mean edge, passed as s_t): the scaled Jacobian does not see a corner that
 * collapses along an edge, which left pairs of nodes 0.01 cells apart in tangles on coarse
 * meshes, and the volume, affine in the moving node, has no flat spots to stall on (Knupp's
 * untangling function). 0.05 met the bar on 77 of 100 random parts at 12 cells against 57 with
 * the scaled Jacobian alone (0.02: 27 of 40, 0.1: 28 of 40; bench/sweep/FINDINGS.md). */
#define HS_OBJECTIVE_UNTANGLE 2
#define HS_UNTANGLE_MARGIN 0.2
#define HS_UNTANGLE_VOLUME 0.05

/* When a caller may stop evaluating an objective early: the running value (a minimum, or minus
 * a sum of shortfalls) only falls and the negative count only rises as corners are added, so once
 * the rule holds no further corner can change the caller's verdict.
 *   HS_STOP_NEVER         every corner (the value itself is used, e.g. in a difference)
 *   HS_STOP_AT_OR_BELOW   the caller wants value > bound and count <= neg_cap (a line search)
 *   HS_STOP_SHORT         the caller wants count < neg_cap, or count == neg_cap and value >= bound
 *                         (the smart Laplacian's acceptance) */
#define HS_STOP_NEVER 0
#define HS_STOP_AT_OR_BELOW 1
#define HS_STOP_SHORT 2

HS_INLINE int hs_objective_settled(int rule, double value, int neg, double bound, int neg_cap) {
  if (rule == HS_STOP_AT_OR_BELOW) return value <= bound || neg > neg_cap;
  if (rule == HS_STOP_SHORT) return neg > neg_cap || (neg == neg_cap && value < bound);
  return 0;
}

/* Nodal objective at trial position p: the minimum corner objective (S_f * det, eq. 4) over the
 * chosen corners of every hex around the node, with the node moved to p and all others at their old
 * positions. Counts the negative corners among them into *negatives. Where `rule` settles the
 * caller's verdict (hs_objective_settled) it returns early with the value and count so far. */
HS_INLINE double hs_node_objective_until(HS_NODE_MESH_PARAMS, int node, double px, double py,
                                         double pz, double s_t, int mode, int rule, double bound,
                                         int neg_cap, int *negatives) {
  const int untangle = mode == HS_OBJECTIVE_UNTANGLE;
  double worst = 2.0, shortfall = 0.0;
  int neg = 0;
  for (int i = nh_offsets[node]; i < nh_offsets[node + 1]; ++i) {
    const int h = nh_hexes[i];
    const int k = nh_corner[i];
    double c[24];
    for (int a = 0; a < HS_HEX_CORNERS; ++a) {
      const int n = hex_nodes[HS_HEX_CORNERS * h + a];
      c[3 * a + 0] = x[n];
      c[3 * a + 1] = y[n];
      c[3 * a + 2] = z[n];
    }
    c[3 * k + 0] = px;
    c[3 * k + 1] = py;
    c[3 * k + 2] = pz;
    const int count = mode == HS_OBJECTIVE_NODE_CORNERS ? 1 : 4;
    for (int j = 0; j < count; ++j) {
      const int corner = j == 0 ? k : hs_hex_corner_edges[k][j - 1];
      double q;
      if (untangle) { /* scaled Jacobian (no size factor) and volume from one set of edges */
        const double v = hs_corner_volume_ratio(c, corner, s_t, &q);
        if (q < HS_UNTANGLE_MARGIN) shortfall += HS_UNTANGLE_MARGIN - q;
        if (v < HS_UNTANGLE_VOLUME) shortfall += HS_UNTANGLE_VOLUME - v;
      } else {
        q = hs_corner_objective(c, corner, s_t);
      }
      if (q < 0.0) ++neg;
      if (q < worst) worst = q;
    }
    if (hs_objective_settled(rule, untangle ? -shortfall : worst, neg, bound, neg_cap)) break;
  }
  *negatives = neg;
  return untangle ? -shortfall : worst;
}

HS_INLINE double hs_node_objective(HS_NODE_MESH_PARAMS, int node, double px, double py, double pz,
                                   double s_t, int mode, int *negatives) {
  return hs_node_objective_until(HS_NODE_MESH_ARGS, node, px, py, pz, s_t, mode, HS_STOP_NEVER, 0.0,
                                 0, negatives);
}

/* Mean length of the edges at a node, summed in canonical neighbour order: alpha_max of the line
 * search and the scale of every epsilon, so a scaled mesh is smoothed to the scaled result. */
HS_INLINE double hs_node_mean_edge(HS_GLOBAL const double *x, HS_GLOBAL const double *y,
                                   HS_GLOBAL const double *z, HS_GLOBAL const int *nn_offsets,
                                   HS_GLOBAL const int *nn_nodes, int node) {
  double sum = 0.0;
  const int begin = nn_offsets[node], end = nn_offsets[node + 1];
  for (int i = begin; i < end; ++i) {
    const int n = nn_nodes[i];
    const double dx = x[n] - x[node], dy = y[n] - y[node], dz = z[n] - z[node];
    sum += hs_sqrt(dx * dx + dy * dy + dz * dz);
  }
  return end > begin ? sum / (double)(end - begin) : 0.0;
}

/* S_t of eq. 5 for a node whose mean edge length is mean_edge: the constant target_size where one
 * is given (> 0), else mean_edge; 0 without the size factor (size_factor = 0: S_f is not used). */
HS_INLINE double hs_target_size(int size_factor, double target_size, double mean_edge) {
  return !size_factor ? 0.0 : target_size > 0.0 ? target_size : mean_edge;
}

/* Laplacian target: the mean of the edge neighbours' old positions, summed in canonical order. */
HS_INLINE void hs_laplace_target(HS_GLOBAL const double *x, HS_GLOBAL const double *y,
                                 HS_GLOBAL const double *z, HS_GLOBAL const int *nn_offsets,
                                 HS_GLOBAL const int *nn_nodes, int node, double p[3]) {
  double sx = 0.0, sy = 0.0, sz = 0.0;
  const int begin = nn_offsets[node], end = nn_offsets[node + 1];
  for (int i = begin; i < end; ++i) {
    const int n = nn_nodes[i];
    sx += x[n];
    sy += y[n];
    sz += z[n];
  }
  const double count = (double)(end - begin);
  p[0] = end > begin ? sx / count : x[node];
  p[1] = end > begin ? sy / count : y[node];
  p[2] = end > begin ? sz / count : z[node];
}

/* Mean squared length of the edges at a node, in canonical order: the scale of the Laplacian
 * convergence measure, taken once from the input positions. */
HS_INLINE double hs_node_mean_edge2(HS_GLOBAL const double *x, HS_GLOBAL const double *y,
                                    HS_GLOBAL const double *z, HS_GLOBAL const int *nn_offsets,
                                    HS_GLOBAL const int *nn_nodes, int node) {
  double sum = 0.0;
  const int begin = nn_offsets[node], end = nn_offsets[node + 1];
  for (int i = begin; i < end; ++i) {
    const int n = nn_nodes[i];
    const double dx = x[n] - x[node], dy = y[n] - y[node], dz = z[n] - z[node];
    sum += dx * dx + dy * dy + dz * dz;
  }
  return end > begin ? sum / (double)(end - begin) : 0.0;
}

/* Squared length of a move from (x0, y0, z0) to p over the node's mean squared edge length: the
 * scale-free convergence measure of the Laplacian passes, free of square roots. */
HS_INLINE double hs_relative_move2(double x0, double y0, double z0, const double p[3],
                                   double edge2) {
  const double dx = p[0] - x0, dy = p[1] - y0, dz = p[2] - z0;
  return edge2 > 0.0 ? (dx * dx + dy * dy + dz * dz) / edge2 : 0.0;
}

/* "Smart" acceptance of a Laplacian target: keep it where it turns corners positive, or where it
 * keeps their count and does not lower the nodal objective. Returns 1 when the move is kept. */
HS_INLINE int hs_laplace_accept(HS_NODE_MESH_PARAMS, int node, const double p[3], double s_t,
                                int mode) {
  int neg0, neg1;
  const double f0 =
      hs_node_objective(HS_NODE_MESH_ARGS, node, x[node], y[node], z[node], s_t, mode, &neg0);
  const double f1 = hs_node_objective_until(HS_NODE_MESH_ARGS, node, p[0], p[1], p[2], s_t, mode,
                                            HS_STOP_SHORT, f0, neg0, &neg1);
  return neg1 < neg0 || (neg1 == neg0 && f1 >= f0);
}

/* Targeted set (paper: hexes with Js <= threshold, expanded by one layer of elements), in two
 * node-parallel steps over the per-hex Js: first the nodes of bad hexes, then every node of a hex
 * that holds such a node. */
HS_INLINE int hs_node_touches_bad_hex(HS_GLOBAL const int *nh_offsets,
                                      HS_GLOBAL const int *nh_hexes, HS_GLOBAL const double *hex_js,
                                      double threshold, int node) {
  for (int i = nh_offsets[node]; i < nh_offsets[node + 1]; ++i)
    if (hex_js[nh_hexes[i]] <= threshold) return 1;
  return 0;
}

HS_INLINE int hs_node_near_bad_hex(HS_GLOBAL const int *hex_nodes, HS_GLOBAL const int *nh_offsets,
                                   HS_GLOBAL const int *nh_hexes,
                                   HS_GLOBAL const unsigned char *touches_bad, int node) {
  for (int i = nh_offsets[node]; i < nh_offsets[node + 1]; ++i)
    for (int a = 0; a < HS_HEX_CORNERS; ++a)
      if (touches_bad[hex_nodes[HS_HEX_CORNERS * nh_hexes[i] + a]]) return 1;
  return 0;
}

/* Scaled Jacobian of hex h read straight from the node arrays. */
HS_INLINE double hs_hex_js_at(HS_GLOBAL const double *x, HS_GLOBAL const double *y,
                              HS_GLOBAL const double *z, HS_GLOBAL const int *hex_nodes, int h) {
  double c[24];
  for (int a = 0; a < HS_HEX_CORNERS; ++a) {
    const int n = hex_nodes[HS_HEX_CORNERS * h + a];
    c[3 * a + 0] = x[n];
    c[3 * a + 1] = y[n];
    c[3 * a + 2] = z[n];
  }
  return hs_hex_scaled_jacobian(c);
}

#endif
