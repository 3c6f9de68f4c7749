/* Work-group reductions for the kernels (OpenCL only): each work-item stores its values in local
 * memory, and after one barrier work-item 0 combines them into entry base + group id of the
 * output (so the sub-passes of one pass can each write their own range and be read back once). One
 * barrier instead of a log-depth tree: on CPU devices every barrier splits the work-group loop, and
 * the serial combine is a few cycles per item. Works for any work-group size. The combined values
 * are integer sums, minima and maxima, so the results do not depend on the work-group size or on
 * the order the host combines groups. */
#ifndef HEXSMOOTH_REDUCE_H
#define HEXSMOOTH_REDUCE_H

#ifdef __OPENCL_C_VERSION__
#pragma OPENCL FP_CONTRACT OFF

/* Sum of an int and the maximum (want_max) or minimum of a double over the group; work-item 0
 * writes them to out_sum / out_extreme. */
static inline void hs_group_sum_extreme(__local int *si, __local double *sd, int count,
                                        double value, __global int *out_sum,
                                        __global double *out_extreme, int base, int want_max) {
  const int lid = (int)get_local_id(0);
  si[lid] = count;
  sd[lid] = value;
  barrier(CLK_LOCAL_MEM_FENCE);
  if (lid == 0) {
    int sum = 0;
    double m = sd[0];
    for (int i = 0; i < (int)get_local_size(0); ++i) {
      sum += si[i];
      if (want_max ? sd[i] > m : sd[i] < m) m = sd[i];
    }
    out_sum[base + (int)get_group_id(0)] = sum;
    out_extreme[base + (int)get_group_id(0)] = m;
  }
}

#define hs_group_sum_max(si, sd, count, value, out_sum, out_max, base) \
  hs_group_sum_extreme(si, sd, count, value, out_sum, out_max, base, 1)
#define hs_group_sum_min(si, sd, count, value, out_sum, out_min, base) \
  hs_group_sum_extreme(si, sd, count, value, out_sum, out_min, base, 0)

/* Sum of an int over the group. */
static inline void hs_group_sum(__local int *si, int count, __global int *out_sum, int base) {
  const int lid = (int)get_local_id(0);
  si[lid] = count;
  barrier(CLK_LOCAL_MEM_FENCE);
  if (lid == 0) {
    int sum = 0;
    for (int i = 0; i < (int)get_local_size(0); ++i) sum += si[i];
    out_sum[base + (int)get_group_id(0)] = sum;
  }
}
#endif

#endif
