/* One point's worth of triangle-geometry queries, written once for the host and for the OpenCL
 * test kernel (triangle_opencl_test.cpp), so the two results can be compared bit for bit.
 * Point i asks about patch i % (patches + 1) - 1, curve i % curves, feature vertex i % vertices.
 * out: closest q (3), distance, gradient (3), normal (3), curve projection (3), tangent (3),
 * vertex projection (3), patch projection (3); iout: the eight return values and ids. */
#ifndef HEXSMOOTH_TRIANGLE_QUERIES_H
#define HEXSMOOTH_TRIANGLE_QUERIES_H

#include "common/triangle_geometry.h"

#define HS_TRI_TEST_REALS 22
#define HS_TRI_TEST_INTS 8

HS_INLINE void hs_tri_test_copy3(const double a[3], double *out) {
  out[0] = a[0], out[1] = a[1], out[2] = a[2];
}

HS_INLINE void hs_tri_test_queries(HS_GLOBAL const double *reals, HS_GLOBAL const int *ints,
                                   const double p[3], int i, double out[HS_TRI_TEST_REALS],
                                   int iout[HS_TRI_TEST_INTS]) {
  const int patches = ints[HS_TRI_H_PATCHES], curves = ints[HS_TRI_H_CURVES];
  const int vertices = ints[HS_TRI_H_FVERTICES];
  const int patch = i % (patches + 1) - 1;
  double q[3] = {0.0, 0.0, 0.0}, g[3] = {0.0, 0.0, 0.0}, n[3] = {0.0, 0.0, 0.0};
  int t = -1, pa = -1;
  iout[0] = hs_tri_closest(reals, ints, patch, p, q, &t);
  iout[1] = t;
  hs_tri_test_copy3(q, out);
  out[3] = hs_tri_unsigned_distance(reals, ints, p, g, &pa);
  iout[2] = pa;
  hs_tri_test_copy3(g, out + 4);
  iout[3] = hs_tri_normal(reals, ints, patch, p, n);
  hs_tri_test_copy3(n, out + 7);
  int ids[3] = {0, 0, 0};
  if (curves > 0) {
    HS_GLOBAL const int *c = ints + ints[HS_TRI_H_CURVE] + 4 * (i % curves);
    ids[0] = c[1], ids[1] = c[0]; /* reversed: either order names the curve */
  }
  double pc[3] = {p[0], p[1], p[2]}, tc[3] = {0.0, 0.0, 0.0};
  iout[4] = hs_tri_project(reals, ints, ids, 2, pc);
  hs_tri_test_copy3(pc, out + 10);
  iout[5] = hs_tri_curve_tangent(reals, ints, ids[0], ids[1], p, tc);
  hs_tri_test_copy3(tc, out + 13);
  if (vertices > 0) {
    HS_GLOBAL const int *f = ints + ints[HS_TRI_H_FVERTEX] + 3 * (i % vertices);
    HS_GLOBAL const int *list = ints + ints[HS_TRI_H_FVPATCH] + f[1];
    for (int k = 0; k < 3; ++k) ids[k] = list[k < f[2] ? k : f[2] - 1];
  }
  double pv[3] = {p[0], p[1], p[2]};
  iout[6] = hs_tri_project(reals, ints, ids, 3, pv);
  hs_tri_test_copy3(pv, out + 16);
  double pp[3] = {p[0], p[1], p[2]};
  ids[0] = patch < 0 ? 0 : patch;
  iout[7] = hs_tri_project(reals, ints, ids, 1, pp);
  hs_tri_test_copy3(pp, out + 19);
}

#endif
