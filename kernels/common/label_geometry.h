/* The labelled-image kind of geometry (geometry.h): the interfaces of a multi-material image.
 *
 * Every material (and the void inside the image, where there is one) has a smoothed indicator
 * field sampled at the voxel centres (host/geometry/image_geometry.cpp says how it is smoothed);
 * between the centres it is trilinear, beyond the outer centres constant (the edge repeated). A region is a material slot 0..slots-1 or one of
 * the six half-spaces beyond the image box (slots + 0..5: -x, +x, -y, +y, -z, +z). A surface is a
 * pair of regions: between two slots the zero set of s_a - s_b, between a slot and a box side the
 * box's plane. Each surface's function is returned divided by its gradient's length, a distance
 * near the interface, so the projection rule's tolerances are lengths as for the other kinds. A
 * curve (a triple line, or an interface meeting the box) and a vertex are where two or three
 * surfaces' zero sets meet, reached by the Gauss-Newton of geometry.h as for CSG faces.
 *
 * An interface's zero set runs on past where it ends (into a third material, beyond the box), so
 * a projection onto an image's entity is restricted to where its regions lie: where a point lands
 * in another region (a material whose field is the largest there, a half-space beyond the box),
 * that region's interface is added and the point goes onto the curve or vertex where they meet
 * (hs_label_worst_violation says which, geometry.h does it).
 *
 * ints:  [0..2] lattice points along x, y, z (the image's voxels)  [3] slots  [4] surfaces
 *        [5] where the slot lists start; then per surface its two regions, then the surface
 *        between each slot and each region (slots x (slots + 6), -1 for none), then the slot
 *        lists: blocks along x, y, z, each block's first entry (+ the end), and per block of
 *        HS_LABEL_BLOCK^3 voxels the slots whose fields are not zero in it (a slot's field
 *        reaches 5 voxels beyond its voxels: 4 for the two blurs, 1 for the interpolation), so a
 *        point asks only those whether it lies in them
 * reals: [0..2] the image box's low corner  [3..5] its high corner  [6] voxel size
 *        then per slot its lattice, x fastest */
#ifndef HEXSMOOTH_LABEL_GEOMETRY_H
#define HEXSMOOTH_LABEL_GEOMETRY_H

#include "csg_geometry.h"

#define HS_LABEL_HEADER_INTS 6
#define HS_LABEL_BLOCK 4 /* voxels per side of a block of the slot lists */
#define HS_LABEL_HEADER_REALS 7

HS_INLINE int hs_label_slots(HS_GLOBAL const int *ints) { return ints[3]; }

/* Coordinate a (0..2) of p in lattice units, clamped to the lattice, split into a cell and a
 * fraction. */
HS_INLINE void hs_label_axis(HS_GLOBAL const double *reals, HS_GLOBAL const int *ints, int a,
                             const double p[3], int *cell, double *t) {
  const int n = ints[a];
  double u = (p[a] - reals[a]) / reals[6] - 0.5;
  if (!(u > 0.0)) u = 0.0;  /* NaN too */
  if (u > (double)(n - 1)) u = (double)(n - 1);
  int c = (int)u;
  if (c > n - 2) c = n - 2;
  if (c < 0) c = 0;
  *cell = c;
  *t = n > 1 ? u - (double)c : 0.0;
}

/* Slot s's smoothed indicator at p and its gradient. */
HS_INLINE double hs_label_field(HS_GLOBAL const double *reals, HS_GLOBAL const int *ints, int s,
                                const double p[3], double grad[3]) {
  const int nx = ints[0], ny = ints[1], nz = ints[2];
  int c[3];
  double t[3];
  for (int a = 0; a < 3; ++a) hs_label_axis(reals, ints, a, p, &c[a], &t[a]);
  const int step[3] = {nx > 1 ? 1 : 0, ny > 1 ? nx : 0, nz > 1 ? nx * ny : 0};
  HS_GLOBAL const double *v = reals + HS_LABEL_HEADER_REALS + (long)s * nx * ny * nz +
                              c[0] + (long)nx * (c[1] + (long)ny * c[2]);
  double w[8];
  for (int k = 0; k < 8; ++k) w[k] = v[(k & 1) * step[0] + ((k >> 1) & 1) * step[1] + (k >> 2) * step[2]];
  /* Trilinear: along x, then y, then z. */
  const double x00 = w[0] + t[0] * (w[1] - w[0]), x10 = w[2] + t[0] * (w[3] - w[2]);
  const double x01 = w[4] + t[0] * (w[5] - w[4]), x11 = w[6] + t[0] * (w[7] - w[6]);
  const double y0 = x00 + t[1] * (x10 - x00), y1 = x01 + t[1] * (x11 - x01);
  const double inv = 1.0 / reals[6];
  const double dx0 = (w[1] - w[0]) + t[1] * ((w[3] - w[2]) - (w[1] - w[0]));
  const double dx1 = (w[5] - w[4]) + t[1] * ((w[7] - w[6]) - (w[5] - w[4]));
  grad[0] = (dx0 + t[2] * (dx1 - dx0)) * inv;
  grad[1] = ((x10 - x00) + t[2] * ((x11 - x01) - (x10 - x00))) * inv;
  grad[2] = (y1 - y0) * inv;
  return y0 + t[2] * (y1 - y0);
}

/* Surface id's function at p, as a distance (positive on its second region's side), and its unit
 * gradient; 0 and a zero gradient where the function is flat. */
HS_INLINE double hs_label_face(HS_GLOBAL const double *reals, HS_GLOBAL const int *ints, int id,
                               const double p[3], double grad[3]) {
  const int slots = ints[3];
  const int ra = ints[HS_LABEL_HEADER_INTS + 2 * id], rb = ints[HS_LABEL_HEADER_INTS + 2 * id + 1];
  grad[0] = grad[1] = grad[2] = 0.0;
  if (rb >= slots) { /* the box's side rb - slots: -x, +x, -y, +y, -z, +z */
    const int side = rb - slots, a = side >> 1;
    if (side & 1) {
      grad[a] = 1.0;
      return p[a] - reals[3 + a];
    }
    grad[a] = -1.0;
    return reals[a] - p[a];
  }
  double ga[3], gb[3];
  const double f = hs_label_field(reals, ints, rb, p, gb) - hs_label_field(reals, ints, ra, p, ga);
  const double g[3] = {gb[0] - ga[0], gb[1] - ga[1], gb[2] - ga[2]};
  const double len = hs_sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  if (!(len > 0.0)) return f;
  grad[0] = g[0] / len, grad[1] = g[1] / len, grad[2] = g[2] / len;
  return f / len;
}

/* Whether a projection from p0 has gone more than two voxels. */
HS_INLINE int hs_label_strayed(HS_GLOBAL const double *reals, const double p0[3], const double p[3]) {
  const double d[3] = {p[0] - p0[0], p[1] - p0[1], p[2] - p0[2]};
  return !(d[0] * d[0] + d[1] * d[1] + d[2] * d[2] <= 4.0 * reals[6] * reals[6]);
}

/* Whether surface id is a side of the image's box (a plane beyond which lies no region). */
HS_INLINE int hs_label_is_side(HS_GLOBAL const int *ints, int id) {
  return ints[HS_LABEL_HEADER_INTS + 2 * id + 1] >= hs_label_slots(ints);
}

/* The surface between regions a and b, -1 for none. */
HS_INLINE int hs_label_surface_between(HS_GLOBAL const int *ints, int a, int b) {
  const int slots = ints[3];
  if (a >= slots) {
    const int t = a;
    a = b;
    b = t;
  }
  if (a >= slots || b < 0 || b >= slots + 6) return -1;
  return ints[HS_LABEL_HEADER_INTS + 2 * ints[4] + a * (slots + 6) + b];
}

/* Whether p lies in another region than those of the m surfaces ids (an entity's): the surface
 * to add for the region that p lies in farthest (as a distance, beyond tol), or -1. */
HS_INLINE int hs_label_worst_violation(HS_GLOBAL const double *reals, HS_GLOBAL const int *ints,
                                       const int *ids, int m, double tol, const double p[3]) {
  const int slots = ints[3];
  int regions[6], nr = 0;
  for (int r = 0; r < m; ++r)
    for (int e = 0; e < 2; ++e) {
      const int region = ints[HS_LABEL_HEADER_INTS + 2 * ids[r] + e];
      int seen = 0;
      for (int q = 0; q < nr; ++q) seen |= regions[q] == region;
      if (!seen) regions[nr++] = region;
    }
  int worst = -1, own = -1;
  double most = tol, own_value = -1e300, own_grad[3] = {0.0, 0.0, 0.0};
  for (int q = 0; q < nr; ++q) {
    if (regions[q] >= slots) continue;
    double g[3];
    const double v = hs_label_field(reals, ints, regions[q], p, g);
    if (v > own_value) own_value = v, own = regions[q], own_grad[0] = g[0], own_grad[1] = g[1], own_grad[2] = g[2];
  }
  if (own < 0) return -1;
  /* A box side runs on across every material: a node on it only leaves it past another side. */
  const int one_side = m == 1 && regions[0] < slots && regions[1] >= slots;
  for (int side = 0; side < 6; ++side) { /* beyond the box's sides */
    int mine = 0;
    for (int q = 0; q < nr; ++q) mine |= regions[q] == slots + side;
    const int a = side >> 1;
    const double beyond = (side & 1) ? p[a] - reals[3 + a] : reals[a] - p[a];
    if (!mine && beyond > most) most = beyond, worst = hs_label_surface_between(ints, own, slots + side);
  }
  /* The slots present in p's block (clamped into the image). */
  HS_GLOBAL const int *lists = ints + ints[5];
  int b[3];
  for (int a = 0; a < 3; ++a) {
    int cell;
    double t;
    hs_label_axis(reals, ints, a, p, &cell, &t);
    b[a] = (cell + (t > 0.5 ? 1 : 0)) / HS_LABEL_BLOCK;
    if (b[a] >= lists[a]) b[a] = lists[a] - 1;
  }
  const int block = b[0] + lists[0] * (b[1] + lists[1] * b[2]);
  HS_GLOBAL const int *first = lists + 3;
  const int nblocks = lists[0] * lists[1] * lists[2];
  for (int e = first[block]; e < first[block + 1] && !one_side; ++e) { /* in a third material */
    const int c = first[nblocks + 1 + e];
    int mine = 0;
    for (int q = 0; q < nr; ++q) mine |= regions[q] == c;
    if (mine) continue;
    double g[3];
    const double v = hs_label_field(reals, ints, c, p, g) - own_value;
    if (!(v > 0.0)) continue;
    const double d[3] = {g[0] - own_grad[0], g[1] - own_grad[1], g[2] - own_grad[2]};
    const double len = hs_sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (len > 0.0 && v / len > most) most = v / len, worst = hs_label_surface_between(ints, own, c);
  }
  return worst;
}

/* phi: the signed distance bound to the image box (what the memory guard samples); generation
 * takes each cell's material from the image itself. */
HS_INLINE double hs_label_phi(HS_GLOBAL const double *reals, const double p[3], double grad[3],
                              int *surface) {
  double best = -1e300;
  int axis = 0;
  double sign = 1.0;
  for (int a = 0; a < 3; ++a) {
    const double lo = reals[a] - p[a], hi = p[a] - reals[3 + a];
    if (lo > best) best = lo, axis = a, sign = -1.0;
    if (hi > best) best = hi, axis = a, sign = 1.0;
  }
  grad[0] = grad[1] = grad[2] = 0.0;
  grad[axis] = sign;
  *surface = 0;
  return best;
}

#endif
