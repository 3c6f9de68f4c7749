/* The CSG kind of geometry (geometry.h): a CSG tree over analytic primitives, flattened into a
 * postfix program of fixed-size instructions that host code and OpenCL kernels evaluate with the
 * same code.
 *
 * Evaluation gives phi (< 0 inside; the primitives are distance functions, combined by min / max,
 * so phi is a distance bound near the surface), its gradient, and the id of the surface active at
 * the point. Every primitive face has its own smooth "face function" (plane, infinite cylinder,
 * ...) for projecting onto one surface, or onto the curve / vertex where two or three meet.
 *
 * Instruction layout (HS_GEOM_STRIDE doubles):
 *   [0] op: HS_GEOM_PRIMITIVE, HS_GEOM_UNION, HS_GEOM_INTERSECTION, HS_GEOM_DIFFERENCE
 *   [1] primitive kind (HS_PRIM_*)       [2] id of the primitive's first surface
 *   [3..11] world-to-local rotation, row-major   [12..14] translation t   [15] uniform scale s
 *   [16..21] parameters in local coordinates; local q = Rinv (p - t) / s, phi = s * phi_local(q)
 * Primitive faces (local frame, axis z):
 *   sphere   r                   1 surface
 *   box      hx hy hz (half)     6: -x +x -y +y -z +z
 *   cylinder r h (half height)   3: side, bottom (z = -h), top (z = +h)
 *   cone     r h                 2: side (radius r at z = -h, apex at z = +h), base (z = -h)
 *   torus    R r                 1 (around the z axis)
 *   halfspace                    1: the plane z = 0, inside z < 0 */
#ifndef HEXSMOOTH_CSG_GEOMETRY_H
#define HEXSMOOTH_CSG_GEOMETRY_H

#include "projection_rule.h"

#define HS_GEOM_STRIDE 24
#define HS_GEOM_MAX_STACK 32

#define HS_GEOM_PRIMITIVE 0
#define HS_GEOM_UNION 1
#define HS_GEOM_INTERSECTION 2
#define HS_GEOM_DIFFERENCE 3

#define HS_PRIM_SPHERE 0
#define HS_PRIM_BOX 1
#define HS_PRIM_CYLINDER 2
#define HS_PRIM_CONE 3
#define HS_PRIM_TORUS 4
#define HS_PRIM_HALFSPACE 5

HS_INLINE int hs_prim_surface_count(int kind) {
  return kind == HS_PRIM_BOX ? 6 : kind == HS_PRIM_CYLINDER ? 3 : kind == HS_PRIM_CONE ? 2 : 1;
}

/* A 2D "box" distance over two slab distances a, b (each <= 0 inside): exact outside the corner,
 * the larger one inside. Writes the weights of a and b in the gradient, and which one is active. */
HS_INLINE double hs_slab2(double a, double b, double *wa, double *wb, int *which_b) {
  if (a > 0.0 && b > 0.0) {
    const double d = hs_sqrt(a * a + b * b);
    *wa = a / d;
    *wb = b / d;
    *which_b = b > a;
    return d;
  }
  if (a >= b) {
    *wa = 1.0, *wb = 0.0, *which_b = 0;
    return a;
  }
  *wa = 0.0, *wb = 1.0, *which_b = 1;
  return b;
}

/* phi_local, its gradient g (local) and the local face index of a primitive at local point q. */
HS_INLINE double hs_prim_eval(int kind, HS_GLOBAL const double *par, const double q[3], double g[3],
                              int *face) {
  g[0] = g[1] = g[2] = 0.0;
  *face = 0;
  if (kind == HS_PRIM_SPHERE) {
    const double len = hs_sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    if (len > 0.0)
      g[0] = q[0] / len, g[1] = q[1] / len, g[2] = q[2] / len;
    else
      g[2] = 1.0;
    return len - par[0];
  }
  if (kind == HS_PRIM_BOX) {
    double d[3], outside2 = 0.0, inside = -1e300;
    int best = 0;
    for (int a = 0; a < 3; ++a) {
      d[a] = (q[a] < 0.0 ? -q[a] : q[a]) - par[a];
      if (d[a] > 0.0) outside2 += d[a] * d[a];
      if (d[a] > inside) inside = d[a], best = a;
    }
    *face = 2 * best + (q[best] > 0.0);
    if (outside2 > 0.0) {
      const double len = hs_sqrt(outside2);
      for (int a = 0; a < 3; ++a) g[a] = d[a] > 0.0 ? (q[a] < 0.0 ? -d[a] : d[a]) / len : 0.0;
      return len;
    }
    g[best] = q[best] < 0.0 ? -1.0 : 1.0;
    return inside;
  }
  if (kind == HS_PRIM_CYLINDER || kind == HS_PRIM_TORUS) {
    const double rho = hs_sqrt(q[0] * q[0] + q[1] * q[1]);
    const double ux = rho > 0.0 ? q[0] / rho : 1.0, uy = rho > 0.0 ? q[1] / rho : 0.0;
    if (kind == HS_PRIM_TORUS) {
      const double a = rho - par[0], b = q[2];
      const double len = hs_sqrt(a * a + b * b);
      const double wa = len > 0.0 ? a / len : 1.0, wb = len > 0.0 ? b / len : 0.0;
      g[0] = wa * ux, g[1] = wa * uy, g[2] = wb;
      return len - par[1];
    }
    double wa, wb;
    int cap;
    const double zabs = q[2] < 0.0 ? -q[2] : q[2];
    const double phi = hs_slab2(rho - par[0], zabs - par[1], &wa, &wb, &cap);
    const double sz = q[2] < 0.0 ? -1.0 : 1.0;
    g[0] = wa * ux, g[1] = wa * uy, g[2] = wb * sz;
    *face = cap ? (q[2] < 0.0 ? 1 : 2) : 0;
    return phi;
  }
  if (kind == HS_PRIM_CONE) {
    /* side: distance to the infinite cone through (r, -h) and the apex (0, +h) */
    const double r = par[0], h = par[1];
    const double slant = hs_sqrt(4.0 * h * h + r * r);
    const double c = 2.0 * h / slant, s = r / slant;
    const double rho = hs_sqrt(q[0] * q[0] + q[1] * q[1]);
    const double ux = rho > 0.0 ? q[0] / rho : 1.0, uy = rho > 0.0 ? q[1] / rho : 0.0;
    const double side = (rho - r * (h - q[2]) / (2.0 * h)) * c;
    const double base = -q[2] - h;
    if (side >= base) {
      g[0] = c * ux, g[1] = c * uy, g[2] = s;
      return side;
    }
    g[2] = -1.0;
    *face = 1;
    return base;
  }
  /* half-space */
  g[2] = 1.0;
  return q[2];
}

/* The smooth function whose zero set holds local face `face` of a primitive. */
HS_INLINE double hs_prim_face(int kind, HS_GLOBAL const double *par, int face, const double q[3],
                              double g[3]) {
  g[0] = g[1] = g[2] = 0.0;
  if (kind == HS_PRIM_BOX) {
    const int a = face / 2;
    const double sgn = (face & 1) ? 1.0 : -1.0;
    g[a] = sgn;
    return sgn * q[a] - par[a];
  }
  if ((kind == HS_PRIM_CYLINDER && face > 0) || (kind == HS_PRIM_CONE && face == 1)) {
    const double sgn = (kind == HS_PRIM_CYLINDER && face == 2) ? 1.0 : -1.0;
    g[2] = sgn;
    return sgn * q[2] - par[1];
  }
  if (kind == HS_PRIM_CYLINDER) {
    const double rho = hs_sqrt(q[0] * q[0] + q[1] * q[1]);
    g[0] = rho > 0.0 ? q[0] / rho : 1.0;
    g[1] = rho > 0.0 ? q[1] / rho : 0.0;
    return rho - par[0];
  }
  if (kind == HS_PRIM_CONE) {
    const double r = par[0], h = par[1];
    const double slant = hs_sqrt(4.0 * h * h + r * r);
    const double c = 2.0 * h / slant, s = r / slant;
    const double rho = hs_sqrt(q[0] * q[0] + q[1] * q[1]);
    g[0] = c * (rho > 0.0 ? q[0] / rho : 1.0);
    g[1] = c * (rho > 0.0 ? q[1] / rho : 0.0);
    g[2] = s;
    return (rho - r * (h - q[2]) / (2.0 * h)) * c;
  }
  int f;
  return hs_prim_eval(kind, par, q, g, &f); /* sphere, torus, half-space: one smooth face */
}

/* World point to the primitive's local frame, and a local gradient back to the world. */
HS_INLINE void hs_geom_to_local(HS_GLOBAL const double *ins, const double p[3], double q[3]) {
  const double s = ins[15];
  const double d0 = p[0] - ins[12], d1 = p[1] - ins[13], d2 = p[2] - ins[14];
  for (int r = 0; r < 3; ++r)
    q[r] = (ins[3 + 3 * r] * d0 + ins[4 + 3 * r] * d1 + ins[5 + 3 * r] * d2) / s;
}

HS_INLINE void hs_geom_to_world(HS_GLOBAL const double *ins, const double gl[3], double g[3]) {
  for (int c = 0; c < 3; ++c) g[c] = ins[3 + c] * gl[0] + ins[6 + c] * gl[1] + ins[9 + c] * gl[2];
}

/* phi, gradient and active surface id of the whole program at world point p. */
HS_INLINE double hs_geom_eval(HS_GLOBAL const double *prog, int count, const double p[3],
                              double grad[3], int *surface) {
  double phi[HS_GEOM_MAX_STACK], gx[HS_GEOM_MAX_STACK], gy[HS_GEOM_MAX_STACK],
      gz[HS_GEOM_MAX_STACK];
  int sid[HS_GEOM_MAX_STACK];
  int top = 0;
  for (int i = 0; i < count; ++i) {
    HS_GLOBAL const double *ins = prog + HS_GEOM_STRIDE * i;
    const int op = (int)ins[0];
    if (op == HS_GEOM_PRIMITIVE) {
      double q[3], gl[3], g[3];
      int face;
      hs_geom_to_local(ins, p, q);
      const double v = hs_prim_eval((int)ins[1], ins + 16, q, gl, &face);
      hs_geom_to_world(ins, gl, g);
      phi[top] = ins[15] * v, gx[top] = g[0], gy[top] = g[1], gz[top] = g[2];
      sid[top] = (int)ins[2] + face;
      ++top;
      continue;
    }
    /* binary: b on top, a below; the result replaces a */
    const int a = top - 2, b = top - 1;
    double vb = phi[b], bx = gx[b], by = gy[b], bz = gz[b];
    if (op == HS_GEOM_DIFFERENCE) vb = -vb, bx = -bx, by = -by, bz = -bz;
    const int take_b = op == HS_GEOM_UNION ? vb < phi[a] : vb > phi[a];
    if (take_b) phi[a] = vb, gx[a] = bx, gy[a] = by, gz[a] = bz, sid[a] = sid[b];
    --top;
  }
  grad[0] = gx[0], grad[1] = gy[0], grad[2] = gz[0];
  *surface = sid[0];
  return phi[0];
}

/* Face function of one surface id (world), with its gradient; 0 with a zero gradient for an id
 * that no primitive has. */
HS_INLINE double hs_geom_face(HS_GLOBAL const double *prog, int count, int surface,
                              const double p[3], double grad[3]) {
  grad[0] = grad[1] = grad[2] = 0.0;
  for (int i = 0; i < count; ++i) {
    HS_GLOBAL const double *ins = prog + HS_GEOM_STRIDE * i;
    if ((int)ins[0] != HS_GEOM_PRIMITIVE) continue;
    const int kind = (int)ins[1], first = (int)ins[2];
    if (surface < first || surface >= first + hs_prim_surface_count(kind)) continue;
    double q[3], gl[3];
    hs_geom_to_local(ins, p, q);
    const double v = hs_prim_face(kind, ins + 16, surface - first, q, gl);
    hs_geom_to_world(ins, gl, grad);
    return ins[15] * v;
  }
  return 0.0;
}

/* Newton along grad phi onto phi = 0, the volume's boundary: 1 when the point reached the rule's
 * tol, 0 when the steps ran out or the step had no solution. (Onto one to three face functions at
 * once: geometry.h, hs_project_face_functions.) */
HS_INLINE int hs_project_phi(HS_GLOBAL const double *prog, int count, hs_projection_rule rule,
                             double p[3]) {
  for (int it = 0; it < rule.steps; ++it) {
    double g[3];
    int s;
    const double phi = hs_geom_eval(prog, count, p, g, &s);
    if (!(phi > rule.tol || phi < -rule.tol)) return 1;
    const double g2 = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
    if (!(g2 > 0.0)) return 0;
    p[0] -= phi * g[0] / g2;
    p[1] -= phi * g[1] / g2;
    p[2] -= phi * g[2] / g2;
  }
  return 0;
}

#endif
