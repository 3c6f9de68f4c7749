/* hs_triad: the STREAM triad a[i] = b[i] + s * c[i], one work-item per element. Not part of the
 * smoother: the benchmarks' yardstick for the memory bandwidth the device reaches. a must not
 * alias b or c. */
#pragma OPENCL FP_CONTRACT OFF
#include "common/hs_portable.h"

__kernel void hs_triad(__global double *a, __global const double *b, __global const double *c,
                       double s, int n) {
  const int i = (int)get_global_id(0);
  if (i < n) a[i] = b[i] + s * c[i];
}
