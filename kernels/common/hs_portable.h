/* Portability shims so one plain-C source compiles as OpenCL C 1.2 and as host C/C++.
 * Everything bit-identical between host and device is written against these macros. */
#ifndef HEXSMOOTH_HS_PORTABLE_H
#define HEXSMOOTH_HS_PORTABLE_H

#ifdef __OPENCL_C_VERSION__
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
#pragma OPENCL FP_CONTRACT OFF
#define HS_GLOBAL __global
#define HS_CONSTANT __constant
#define HS_INLINE static inline
#define hs_sqrt sqrt
#define HS_U64 ulong
#else
#include <math.h>
#include <stdint.h>
#define HS_U64 uint64_t
#define HS_GLOBAL
#define HS_CONSTANT static const
#define HS_INLINE static inline
#define hs_sqrt sqrt
#endif

#endif
