/* The geometry interface: what generation and smoothing ask of a part, whatever its kind, on the
 * host and in the kernels with the same code. A geometry is two flat buffers (doubles and ints,
 * uploaded as they are to a device) and the kind that reads them; a new kind adds its plain-C
 * functions and one case in each dispatch below.
 *
 *   phi            inside (< 0) or outside, |phi| a distance bound near the boundary; its gradient;
 *                  the surface active at the point
 *   surface_distance  the signed distance-like function of one surface alone, with its gradient
 *   project_boundary  onto phi = 0, the volume's boundary
 *   project        onto an entity named by m = 1..3 surface ids: a surface, the curve where two
 *                  meet, the vertex where three meet
 *   relax_surface  back onto a surface node's surface during smoothing
 *   surface_normal / curve_direction  the normal of a surface and the direction of a curve at a
 *                  point (any length; the caller normalizes), for moves in the tangent plane
 *
 * Kinds:
 *   HS_GEOMETRY_CSG        csg_geometry.h: reals = the postfix program, count = its instructions.
 *   HS_GEOMETRY_TRIANGLES  triangle_geometry.h (an STL part): vertices, hierarchies, patches as
 *                          surfaces, feature curves and vertices; exact closest points, so the
 *                          projection rule does not apply. Its phi here is the unsigned distance:
 *                          inside/outside (winding numbers) is the host's (Geometry::host_phi),
 *                          and only generation asks it.
 *   HS_GEOMETRY_LABELS     label_geometry.h (a labelled image): smoothed indicator lattices;
 *                          surfaces are the interfaces between two regions. Generation takes the
 *                          cells' materials from the image (host), so its phi is only the box's. */
#ifndef HEXSMOOTH_GEOMETRY_H
#define HEXSMOOTH_GEOMETRY_H

#include "csg_geometry.h"
#include "label_geometry.h"
#include "triangle_geometry.h"

#define HS_GEOMETRY_CSG 0
#define HS_GEOMETRY_TRIANGLES 1
#define HS_GEOMETRY_LABELS 2

typedef struct {
  int kind;
  int count;
  HS_GLOBAL const double *reals;
  HS_GLOBAL const int *ints;
} hs_geometry;

/* A kernel's geometry arguments (an OpenCL 1.2 kernel takes no struct of pointers) and the view it
 * builds from them. */
#define HS_GEOMETRY_KERNEL_PARAMS \
  int geom_kind, int geom_count, HS_GLOBAL const double *geom_reals, HS_GLOBAL const int *geom_ints
#define HS_GEOMETRY_OF_KERNEL_PARAMS hs_geometry_of(geom_kind, geom_count, geom_reals, geom_ints)

HS_INLINE hs_geometry hs_geometry_of(int kind, int count, HS_GLOBAL const double *reals,
                                     HS_GLOBAL const int *ints) {
  hs_geometry g;
  g.kind = kind;
  g.count = count;
  g.reals = reals;
  g.ints = ints;
  return g;
}

HS_INLINE double hs_geometry_phi(const hs_geometry *g, const double p[3], double grad[3],
                                 int *surface) {
  if (g->kind == HS_GEOMETRY_TRIANGLES)
    return hs_tri_unsigned_distance(g->reals, g->ints, p, grad, surface);
  if (g->kind == HS_GEOMETRY_LABELS) return hs_label_phi(g->reals, p, grad, surface);
  return hs_geom_eval(g->reals, g->count, p, grad, surface);
}

/* phi and the active surface without the gradient, which CSG then never computes (a
 * classification of grid points needs only the sign). */
HS_INLINE double hs_geometry_value(const hs_geometry *g, const double p[3], int *surface) {
  if (g->kind == HS_GEOMETRY_CSG) {
    hs_geom_source source;
    return hs_geom_value(g->reals, g->count, p, surface, &source);
  }
  double grad[3];
  return hs_geometry_phi(g, p, grad, surface);
}

/* A surface's smooth face function (a distance near the surface) with its gradient: CSG's
 * primitive faces, an image's interfaces. */
HS_INLINE double hs_geometry_face_function(const hs_geometry *g, int surface, const double p[3],
                                           double grad[3]) {
  if (g->kind == HS_GEOMETRY_LABELS) return hs_label_face(g->reals, g->ints, surface, p, grad);
  return hs_geom_face(g->reals, g->count, surface, p, grad);
}

/* Least-norm Gauss-Newton p -= J^T (J J^T)^-1 f onto m = 1..3 face functions at once (one face, a
 * curve, a vertex): 1 when the point reached the rule's tol, 0 when the steps ran out or the step
 * had no solution. */
HS_INLINE int hs_project_face_functions(const hs_geometry *g, const int *ids, int m,
                                        hs_projection_rule rule, double p[3]) {
  const double p0[3] = {p[0], p[1], p[2]};
  for (int it = 0; it < rule.steps; ++it) {
    /* An image's fields are flat far from their interfaces, where a step can go anywhere: a
     * projection that strays beyond two voxels has lost its interface. */
    if (g->kind == HS_GEOMETRY_LABELS && hs_label_strayed(g->reals, p0, p)) return 0;
    double f[3], J[3][3], y[3];
    int far = 0;
    for (int r = 0; r < m; ++r) {
      f[r] = hs_geometry_face_function(g, ids[r], p, J[r]);
      far |= f[r] > rule.tol || f[r] < -rule.tol;
    }
    if (!far) return 1;
    if (!hs_gram_solve(J, f, m, rule.det_rel, y)) return 0;
    for (int c = 0; c < 3; ++c) {
      if (rule.summed) {
        double step = J[0][c] * y[0];
        for (int r = 1; r < m; ++r) step += J[r][c] * y[r];
        p[c] -= step;
      } else {
        for (int r = 0; r < m; ++r) p[c] -= J[r][c] * y[r];
      }
    }
  }
  return 0;
}

/* Labels (label_geometry.h): a curve or vertex restricted to where its regions lie: where the
 * point lands in another region, onto the vertex where the curve ends. A surface node slides on:
 * where it lands beyond its interface's regions, onto the interface between the region it is in
 * and the nearer of its own (as CSG's Newton on the whole phi slides onto the next face), at most
 * three times. */
HS_INLINE int hs_label_project_restricted(const hs_geometry *g, const int *ids, int m,
                                          hs_projection_rule rule, double p[3]) {
  int cur[3];
  for (int r = 0; r < m; ++r) cur[r] = ids[r];
  const int slide = m == 1;
  for (;;) {
    const int last = slide ? m - 1 : 0;
    if (!hs_project_face_functions(g, cur + last, slide ? 1 : m, rule, p)) return 0;
    if (m == 3) return 1;
    const int add = hs_label_worst_violation(g->reals, g->ints, cur, m, rule.tol, p);
    if (add < 0) return 1;
    cur[m++] = add;
  }
}

/* Triangles: the distance to the patch's closest point (never negative). */
HS_INLINE double hs_geometry_surface_distance(const hs_geometry *g, int surface, const double p[3],
                                              double grad[3]) {
  if (g->kind == HS_GEOMETRY_TRIANGLES) {
    double q[3];
    int t;
    grad[0] = grad[1] = grad[2] = 0.0;
    if (!hs_tri_closest(g->reals, g->ints, surface, p, q, &t)) return 0.0;
    const double d[3] = {p[0] - q[0], p[1] - q[1], p[2] - q[2]};
    const double len = hs_sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (len > 0.0) grad[0] = d[0] / len, grad[1] = d[1] / len, grad[2] = d[2] / len;
    return len;
  }
  return hs_geometry_face_function(g, surface, p, grad);
}

HS_INLINE int hs_geometry_project_boundary(const hs_geometry *g, hs_projection_rule rule,
                                           double p[3]) {
  if (g->kind == HS_GEOMETRY_TRIANGLES) {
    const int all = -1;
    return hs_tri_project(g->reals, g->ints, &all, 1, p);
  }
  if (g->kind == HS_GEOMETRY_LABELS) return 0; /* no one boundary: project onto an interface */
  return hs_project_phi(g->reals, g->count, rule, p);
}

HS_INLINE int hs_geometry_project(const hs_geometry *g, const int *ids, int m,
                                  hs_projection_rule rule, double p[3]) {
  if (g->kind == HS_GEOMETRY_TRIANGLES) return hs_tri_project(g->reals, g->ints, ids, m, p);
  if (g->kind == HS_GEOMETRY_LABELS) return hs_label_project_restricted(g, ids, m, rule, p);
  return hs_project_face_functions(g, ids, m, rule, p);
}

/* CSG and triangles: the closest point of the whole boundary (Newton on the whole phi; closest
 * point over all triangles) rather than of the node's own face or patch, so that a node near where
 * its face ends stays on the part's boundary instead of being clamped onto the face's edge line
 * (which made collinear quads and collapsed hexes on STL parts). Labels: the interface's own
 * function (there is no one phi of all interfaces). */
HS_INLINE int hs_geometry_relax_surface(const hs_geometry *g, int surface, hs_projection_rule rule,
                                        double p[3]) {
  if (g->kind == HS_GEOMETRY_LABELS) return hs_label_project_restricted(g, &surface, 1, rule, p);
  return hs_geometry_project_boundary(g, rule, p);
}

HS_INLINE void hs_geometry_surface_normal(const hs_geometry *g, int surface, const double p[3],
                                          double n[3]) {
  int active;
  if (g->kind == HS_GEOMETRY_TRIANGLES) {
    if (!hs_tri_normal(g->reals, g->ints, -1, p, n)) n[0] = n[1] = n[2] = 0.0;
    return;
  }
  if (g->kind == HS_GEOMETRY_LABELS) {
    hs_label_face(g->reals, g->ints, surface, p, n);
    return;
  }
  hs_geom_eval(g->reals, g->count, p, n, &active);
}

HS_INLINE void hs_geometry_curve_direction(const hs_geometry *g, int sa, int sb, const double p[3],
                                           double t[3]) {
  if (g->kind == HS_GEOMETRY_TRIANGLES) {
    if (!hs_tri_curve_tangent(g->reals, g->ints, sa, sb, p, t)) t[0] = t[1] = t[2] = 0.0;
    return;
  }
  double ga[3], gb[3];
  hs_geometry_face_function(g, sa, p, ga);
  hs_geometry_face_function(g, sb, p, gb);
  t[0] = ga[1] * gb[2] - ga[2] * gb[1];
  t[1] = ga[2] * gb[0] - ga[0] * gb[2];
  t[2] = ga[0] * gb[1] - ga[1] * gb[0];
}

#endif
