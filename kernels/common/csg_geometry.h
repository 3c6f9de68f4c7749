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
 * the larger one inside. Writes which one is active and, with w given, the weights of a and b in
 * the gradient. */
HS_INLINE double hs_slab2(double a, double b, double w[2], int *which_b) {
  if (a > 0.0 && b > 0.0) {
    const double d = hs_sqrt(a * a + b * b);
    if (w) w[0] = a / d, w[1] = b / d;
    *which_b = b > a;
    return d;
  }
  if (a >= b) {
    if (w) w[0] = 1.0, w[1] = 0.0;
    *which_b = 0;
    return a;
  }
  if (w) w[0] = 0.0, w[1] = 1.0;
  *which_b = 1;
  return b;
}

/* The unit direction of (x, y), (1, 0) at the origin. */
HS_INLINE void hs_radial_unit(double x, double y, double rho, double u[2]) {
  u[0] = rho > 0.0 ? x / rho : 1.0;
  u[1] = rho > 0.0 ? y / rho : 0.0;
}

/* phi_local and the local face index of a primitive at local point q, with its gradient (local)
 * in g where g is given: a caller that needs only phi (a classification, a convergence check)
 * passes 0 and skips the gradient's divisions; phi and the face are the same bits either way. */
HS_INLINE double hs_prim_eval(int kind, HS_GLOBAL const double *par, const double q[3], double g[3],
                              int *face) {
  if (g) g[0] = g[1] = g[2] = 0.0;
  *face = 0;
  if (kind == HS_PRIM_SPHERE) {
    const double len = hs_sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    if (g && len > 0.0)
      g[0] = q[0] / len, g[1] = q[1] / len, g[2] = q[2] / len;
    else if (g)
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
      if (g)
        for (int a = 0; a < 3; ++a) g[a] = d[a] > 0.0 ? (q[a] < 0.0 ? -d[a] : d[a]) / len : 0.0;
      return len;
    }
    if (g) g[best] = q[best] < 0.0 ? -1.0 : 1.0;
    return inside;
  }
  if (kind == HS_PRIM_CYLINDER || kind == HS_PRIM_TORUS) {
    const double rho = hs_sqrt(q[0] * q[0] + q[1] * q[1]);
    double u[2] = {1.0, 0.0}; /* set below where g is given */
    if (g) hs_radial_unit(q[0], q[1], rho, u);
    if (kind == HS_PRIM_TORUS) {
      const double a = rho - par[0], b = q[2];
      const double len = hs_sqrt(a * a + b * b);
      if (g) {
        const double wa = len > 0.0 ? a / len : 1.0, wb = len > 0.0 ? b / len : 0.0;
        g[0] = wa * u[0], g[1] = wa * u[1], g[2] = wb;
      }
      return len - par[1];
    }
    double w[2];
    int cap;
    const double zabs = q[2] < 0.0 ? -q[2] : q[2];
    const double phi = hs_slab2(rho - par[0], zabs - par[1], g ? w : 0, &cap);
    if (g) {
      const double sz = q[2] < 0.0 ? -1.0 : 1.0;
      g[0] = w[0] * u[0], g[1] = w[0] * u[1], g[2] = w[1] * sz;
    }
    *face = cap ? (q[2] < 0.0 ? 1 : 2) : 0;
    return phi;
  }
  if (kind == HS_PRIM_CONE) {
    /* side: distance to the infinite cone through (r, -h) and the apex (0, +h) */
    const double r = par[0], h = par[1];
    const double slant = hs_sqrt(4.0 * h * h + r * r);
    const double c = 2.0 * h / slant;
    const double rho = hs_sqrt(q[0] * q[0] + q[1] * q[1]);
    const double side = (rho - r * (h - q[2]) / (2.0 * h)) * c;
    const double base = -q[2] - h;
    if (side >= base) {
      if (g) {
        double u[2];
        hs_radial_unit(q[0], q[1], rho, u);
        g[0] = c * u[0], g[1] = c * u[1], g[2] = r / slant;
      }
      return side;
    }
    if (g) g[2] = -1.0;
    *face = 1;
    return base;
  }
  /* half-space */
  if (g) g[2] = 1.0;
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
  /* x / 1 is x to the bit: most primitives have no scale, and three divisions cost more than
   * the rest of a box's evaluation */
  for (int r = 0; r < 3; ++r) {
    const double v = ins[3 + 3 * r] * d0 + ins[4 + 3 * r] * d1 + ins[5 + 3 * r] * d2;
    q[r] = s == 1.0 ? v : v / s;
  }
}

HS_INLINE void hs_geom_to_world(HS_GLOBAL const double *ins, const double gl[3], double g[3]) {
  for (int c = 0; c < 3; ++c) g[c] = ins[3 + c] * gl[0] + ins[6 + c] * gl[1] + ins[9 + c] * gl[2];
}

/* Where the whole program's phi comes from: one primitive's (the instruction `at`), negated
 * where `negated` (it came through the subtracted side of an odd number of differences). */
typedef struct {
  int at;
  int negated;
} hs_geom_source;

/* phi and active surface id of the whole program at world point p, and where phi came from:
 * every primitive's phi, none's gradient (hs_geom_gradient takes the one it needs). */
HS_INLINE double hs_geom_value(HS_GLOBAL const double *prog, int count, const double p[3],
                               int *surface, hs_geom_source *source) {
  double phi[HS_GEOM_MAX_STACK];
  int sid[HS_GEOM_MAX_STACK];
  hs_geom_source from[HS_GEOM_MAX_STACK];
  int top = 0;
  /* an empty program: phi 0 from no primitive (the first primitive overwrites these) */
  phi[0] = 0.0, sid[0] = -1, from[0].at = -1, from[0].negated = 0;
  for (int i = 0; i < count; ++i) {
    HS_GLOBAL const double *ins = prog + HS_GEOM_STRIDE * i;
    const int op = (int)ins[0];
    if (op == HS_GEOM_PRIMITIVE) {
      double q[3];
      int face;
      hs_geom_to_local(ins, p, q);
      phi[top] = ins[15] * hs_prim_eval((int)ins[1], ins + 16, q, 0, &face);
      sid[top] = (int)ins[2] + face;
      from[top].at = i, from[top].negated = 0;
      ++top;
      continue;
    }
    /* binary: b on top, a below; the result replaces a */
    const int a = top - 2, b = top - 1;
    const int difference = op == HS_GEOM_DIFFERENCE;
    const double vb = difference ? -phi[b] : phi[b];
    const int take_b = op == HS_GEOM_UNION ? vb < phi[a] : vb > phi[a];
    if (take_b) {
      phi[a] = vb, sid[a] = sid[b];
      from[a].at = from[b].at, from[a].negated = from[b].negated ^ difference;
    }
    --top;
  }
  *surface = sid[0];
  *source = from[0];
  return phi[0];
}

/* The gradient of the program's phi at p, from the primitive it came from (hs_geom_value): that
 * primitive's gradient, to the world, negated as often as its phi was. */
HS_INLINE void hs_geom_gradient(HS_GLOBAL const double *prog, hs_geom_source source,
                                const double p[3], double grad[3]) {
  if (source.at < 0) {
    grad[0] = grad[1] = grad[2] = 0.0;
    return;
  }
  HS_GLOBAL const double *ins = prog + HS_GEOM_STRIDE * source.at;
  double q[3], gl[3];
  int face;
  hs_geom_to_local(ins, p, q);
  hs_prim_eval((int)ins[1], ins + 16, q, gl, &face);
  hs_geom_to_world(ins, gl, grad);
  if (source.negated) grad[0] = -grad[0], grad[1] = -grad[1], grad[2] = -grad[2];
}

/* phi, gradient and active surface id of the whole program at world point p. */
HS_INLINE double hs_geom_eval(HS_GLOBAL const double *prog, int count, const double p[3],
                              double grad[3], int *surface) {
  hs_geom_source source;
  const double phi = hs_geom_value(prog, count, p, surface, &source);
  hs_geom_gradient(prog, source, p, grad);
  return phi;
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
    hs_geom_source source;
    const double phi = hs_geom_value(prog, count, p, &s, &source);
    if (!(phi > rule.tol || phi < -rule.tol)) return 1; /* no gradient needed */
    hs_geom_gradient(prog, source, p, g);
    const double g2 = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
    if (!(g2 > 0.0)) return 0;
    p[0] -= phi * g[0] / g2;
    p[1] -= phi * g[1] / g2;
    p[2] -= phi * g[2] / g2;
  }
  return 0;
}

#endif
