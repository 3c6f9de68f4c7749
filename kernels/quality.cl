/* Quality and the targeted node set.
 *
 * hs_hex_quality: one work-item per hex. Writes hex_js[h] (eq. 2), where all = 1 or a corner
 *   changed since js_seen[h] (common/active_set.h; then js_seen[h] = tick), and per work-group
 *   the minimum Js and the count of hexes with Js <= 0.
 * hs_mark_touching: one work-item per node: touches[n] = 1 where a hex around n has Js <=
 * threshold. hs_mark_targets: one work-item per node: marked[n] = 1 for free nodes of any hex that
 * holds a touching node (the paper's one extra layer). The host reads the marks back: it lists
 * the targets and counts them. */
#pragma OPENCL FP_CONTRACT OFF
#include "common/active_set.h"
#include "common/node_steps.h"
#include "common/reduce.h"

__kernel void hs_hex_quality(__global const double *x, __global const double *y,
                             __global const double *z, __global const int *hex_nodes, int num_hexes,
                             __global double *hex_js, __global double *group_min,
                             __global int *group_inverted, __local double *scratch_double,
                             __local int *scratch_int, __global const int *changed,
                             __global int *js_seen, int tick, int all) {
  const int h = (int)get_global_id(0);
  double js = 1.0;
  int inverted = 0;
  if (h < num_hexes) {
    if (all || hs_hex_due(changed, hex_nodes, h, js_seen[h])) {
      hex_js[h] = hs_hex_js_at(x, y, z, hex_nodes, h);
      js_seen[h] = tick;
    }
    js = hex_js[h];
    inverted = js <= 0.0;
  }
  hs_group_sum_min(scratch_int, scratch_double, inverted, js, group_inverted, group_min, 0);
}

__kernel void hs_mark_touching(__global const int *nh_offsets, __global const int *nh_hexes,
                               __global const double *hex_js, double threshold, int num_nodes,
                               __global unsigned char *touches) {
  const int n = (int)get_global_id(0);
  if (n >= num_nodes) return;
  touches[n] = (unsigned char)hs_node_touches_bad_hex(nh_offsets, nh_hexes, hex_js, threshold, n);
}

__kernel void hs_mark_targets(__global const int *hex_nodes, __global const int *nh_offsets,
                              __global const int *nh_hexes, __global const unsigned char *touches,
                              __global const unsigned char *fixed, int num_nodes,
                              __global unsigned char *marked, __global const unsigned char *kind,
                              int surface_opt) {
  const int n = (int)get_global_id(0);
  if (n < num_nodes)
    marked[n] = (unsigned char)hs_node_is_target(fixed, kind, surface_opt, hex_nodes, nh_offsets,
                                                 nh_hexes, touches, n);
}
