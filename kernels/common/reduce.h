/* Work-group reductions for the kernels (OpenCL only): every work-item calls them with its value,
 * work-item 0 gets the group's result. Any work-group size, power of two or not. Counts are sums of
 * integers and the rest are maxima or minima, so the mesh-wide results do not depend on the
 * work-group size or on the order in which the host combines the groups. */
#ifndef HEXSMOOTH_REDUCE_H
#define HEXSMOOTH_REDUCE_H

#ifdef __OPENCL_C_VERSION__
#pragma OPENCL FP_CONTRACT OFF

#define HS_DEFINE_GROUP_REDUCE(NAME, T, COMBINE)                                    \
  static inline T NAME(__local T *scratch, T value) {                              \
    const int lid = (int)get_local_id(0), size = (int)get_local_size(0);            \
    scratch[lid] = value;                                                          \
    barrier(CLK_LOCAL_MEM_FENCE);                                                  \
    for (int step = 1; step < size; step <<= 1) {                                  \
      if (lid % (2 * step) == 0 && lid + step < size)                              \
        scratch[lid] = COMBINE(scratch[lid], scratch[lid + step]);                  \
      barrier(CLK_LOCAL_MEM_FENCE);                                                \
    }                                                                              \
    return scratch[0];                                                             \
  }

#define HS_ADD(a, b) ((a) + (b))
#define HS_MAX(a, b) ((a) > (b) ? (a) : (b))
#define HS_MIN(a, b) ((a) < (b) ? (a) : (b))
HS_DEFINE_GROUP_REDUCE(hs_group_sum_int, int, HS_ADD)
HS_DEFINE_GROUP_REDUCE(hs_group_max_double, double, HS_MAX)
HS_DEFINE_GROUP_REDUCE(hs_group_min_double, double, HS_MIN)
#endif

#endif
