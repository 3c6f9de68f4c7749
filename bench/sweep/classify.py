#!/usr/bin/env python3
"""Where the worst hexes of a mesh are: which feature of the part's geometry they sit on.

    python3 bench/sweep/classify.py PART.json MESH.vtk --cell H [--below 0.2] [--limit 40]

Reads the spec (bench/sweep/csg.py evaluates it) and a legacy ASCII VTK written by
`hexsmooth mesh -o X.vtk` (its `scaled_jacobian` cell array), takes the hexes below --below (at
least the 5 worst), and names, for each, the feature at its centre, first match wins:

  cone apex            a cone's apex on the boundary within 2.5 cells
  thin wall            the material under it is less than 3 cells thick
  small feature        a curved surface near it has a radius under 1.5 cells (a small hole, a
                       thin torus tube)
  near-tangent         two boundary surfaces meet within 1.5 cells at under 30 degrees (a fillet
                       torus or cylinder meeting its faces, a dome on a post)
  reflex corner        three or more surfaces, concave (more than half of a small ball inside)
  corner               three or more surfaces, convex
  reflex X/Y edge      two surfaces meet at a concave edge, X, Y curved or flat
  convex X/Y edge      two surfaces meet at a convex edge
  curved|flat surface  one surface
  interior             no surface within 1.5 cells

Surfaces are the primitives' faces, each on its own as hexsmooth numbers them; coincident ones
(the coplanar faces of a union) count once and add the tag "coplanar faces". Every class that
applies is listed under "also".

Prints one JSON object: the count per class over the hexes looked at, and the worst hexes with
their centre, Js, class, the primitive surfaces near them, the shortest edge in cells (under 0.1:
"collapsed", two nodes almost on one point) and, given --pillow, whether it is a pillow hex and
whether its outer (boundary) face is "folded": its normal against grad phi at its centre, the
boundary itself tangled there; whether its worst corner is at a boundary node (4-7) and whether its
boundary quad has nodes on two or more surfaces (it spans an edge of the geometry).
Standard library only.
"""

import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import csg  # noqa: E402


def read_vtk(path):
    """Points, hex connectivity and the scaled_jacobian cell array of an ASCII legacy VTK."""
    with open(path) as f:
        tokens = f.read().split()
    i = tokens.index("POINTS")
    n = int(tokens[i + 1])
    vals = tokens[i + 3:i + 3 + 3 * n]
    pts = [(float(vals[3 * k]), float(vals[3 * k + 1]), float(vals[3 * k + 2])) for k in range(n)]
    i = tokens.index("CELLS")
    nc = int(tokens[i + 1])
    j = i + 3
    cells = []
    for _ in range(nc):
        m = int(tokens[j])
        cells.append([int(x) for x in tokens[j + 1:j + 1 + m]])
        j += 1 + m
    i = tokens.index("scaled_jacobian")
    js = [float(x) for x in tokens[i + 5:i + 5 + nc]]  # SCALARS scaled_jacobian double 1 LOOKUP_TABLE default
    return pts, cells, js


def unit(v):
    n = math.sqrt(sum(x * x for x in v)) or 1.0
    return [x / n for x in v]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


class Classifier:
    def __init__(self, spec, h):
        self.spec, self.h = spec, h

    def normal(self, prim, face, p):
        eps = 1e-4 * self.h
        g = []
        for a in range(3):
            q1, q2 = list(p), list(p)
            q1[a] += eps
            q2[a] -= eps
            g.append((prim.face_fn(face, q1) - prim.face_fn(face, q2)) / (2 * eps))
        return unit(g)

    def project(self, prim, face, p):
        """Newton onto the face function of one surface."""
        q = list(p)
        for _ in range(8):
            d = prim.face_fn(face, q)
            if abs(d) < 1e-9 * self.h:
                break
            g = self.normal(prim, face, q)
            q = [q[a] - d * g[a] for a in range(3)]
        return q

    def active(self, p, radius):
        """The surfaces of the boundary within about `radius` of p: p and 14 points around it
        (axes and diagonals) projected onto the boundary (Newton on phi), each landing's active
        surface (as hexsmooth classifies a face), nearest first."""
        found = {}
        dirs = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
        dirs += [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
        starts = [list(p)] + [[p[a] + radius * d[a] / math.sqrt(sum(c * c for c in d))
                               for a in range(3)] for d in dirs]
        for s in starts:
            q = self.spec.project(s, self.h)
            dist = math.dist(q, p)
            if dist > 1.5 * radius or abs(self.spec.phi(q)) > 1e-3 * self.h:
                continue
            _, prim, face = self.spec.eval(q)
            key = (prim.index, face)
            if key not in found or found[key][0] > dist:
                found[key] = (dist, prim, face, q)
        return sorted(found.values(), key=lambda x: x[0])

    def edge_point(self, a, fa, b, fb, p):
        """Alternating projection onto two surfaces: a point on their curve, or None."""
        q = list(p)
        for _ in range(40):
            q = self.project(a, fa, q)
            q = self.project(b, fb, q)
        if abs(a.face_fn(fa, q)) < 0.05 * self.h and abs(b.face_fn(fb, q)) < 0.05 * self.h:
            return q
        return None

    def thickness(self, p, inward):
        """Distance through the material from p along `inward` to where it ends (cap 6 cells)."""
        step = 0.1 * self.h
        for k in range(1, 61):
            q = [p[a] + k * step * inward[a] for a in range(3)]
            if self.spec.phi(q) > 0:
                return k * step
        return math.inf

    def coincident(self, a, fa, b, fb, q):
        """Two surfaces on one plane or cylinder (a union's coplanar faces)."""
        if abs(b.face_fn(fb, q)) > 0.01 * self.h:
            return False
        return abs(dot(self.normal(a, fa, q), self.normal(b, fb, q))) > 0.999

    def classify(self, p):
        """(class, tags, the surfaces near p): the first of the classes that apply, and all."""
        tags = []
        names = self._classify(p, tags)
        cls = next(t for t in tags if t != "coplanar faces")
        return cls, [t for t in tags if t != cls], names

    def _classify(self, p, tags):
        h = self.h
        near = self.active(p, 1.5 * h)
        names = ["%s.%s" % (pr.name, face) for _, pr, face, _ in near]
        # one surface per coincident group: coplanar faces of a union are one face
        merged = []
        for item in near:
            _, pr, face, q = item
            if any(self.coincident(pr, face, m[1], m[2], q) for m in merged):
                tags.append("coplanar faces")
                continue
            merged.append(item)
        near = merged
        for prim in self.spec.prims:
            ap = prim.apex()
            if ap and math.dist(ap, p) < 2.5 * h and abs(self.spec.phi(ap)) < 0.2 * h:
                tags.append("cone apex")
        if not near:
            tags.append("interior")
            return names
        # thin wall: through the material from the nearest surface point, inwards
        _, prim, face, q = near[0]
        g = self.normal(prim, face, q)
        sgn = 1.0 if self.spec.phi([q[a] - 0.3 * h * g[a] for a in range(3)]) < 0 else -1.0
        inward = [-sgn * x for x in g]
        start = [q[a] + 0.05 * h * inward[a] for a in range(3)]
        if self.thickness(start, inward) < 3 * h:
            tags.append("thin wall")
        if any(prim.radius() < 1.5 * h for _, prim, _, _ in near):
            tags.append("small feature")
        surfs = [(pr, face, qq) for _, pr, face, qq in near]
        if len(surfs) == 1:
            pr, face, _ = surfs[0]
            tags.append("curved surface" if pr.curved(face) else "flat surface")
            return names
        (pa, fa, _), (pb, fb, _) = surfs[0], surfs[1]
        e = self.edge_point(pa, fa, pb, fb, p)
        if e is not None:
            na, nb = self.normal(pa, fa, e), self.normal(pb, fb, e)
            if abs(dot(na, nb)) > math.cos(math.radians(30)):
                tags.append("near-tangent")
        kind = "/".join(sorted("curved" if pr.curved(f) else "flat" for pr, f, _ in surfs[:2]))
        where = e if e is not None else p
        frac = self.spec.inside_fraction(where, 0.8 * h, 7)
        edge = ("reflex %s edge" if frac > 0.55 else "convex %s edge") % kind
        if len(surfs) >= 3:
            tags.append("reflex corner" if frac > 0.55 else "corner")
        tags.append(edge)
        return names


def spec_grad(spec, p, h):
    eps = 1e-3 * h
    g = []
    for a in range(3):
        q1, q2 = list(p), list(p)
        q1[a] += eps
        q2[a] -= eps
        g.append((spec.phi(q1) - spec.phi(q2)) / (2 * eps))
    return unit(g)


# Each VTK hex corner's three edge neighbours, right-handed (kernels/common/hex_topology.h).
CORNER_NEIGHBOURS = ((1, 3, 4), (2, 0, 5), (3, 1, 6), (0, 2, 7), (7, 5, 0), (4, 6, 1), (5, 7, 2),
                     (6, 4, 3))


def corner_js(p, k):
    e = [[p[n][i] - p[k][i] for i in range(3)] for n in CORNER_NEIGHBOURS[k]]
    ln = [math.sqrt(sum(x * x for x in v)) or 1e-300 for v in e]
    det = (e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
           e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
           e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]))
    return det / (ln[0] * ln[1] * ln[2])


EDGES = ((0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6),
         (3, 7))


def classify_mesh(spec_path, vtk_path, h, below=0.2, limit=40, worst=5, pillow=None):
    """pillow: the number of pillow hexes (hexsmooth stores them last), to tag the hexes."""
    with open(spec_path) as f:
        spec = csg.Spec(json.load(f))
    pts, cells, js = read_vtk(vtk_path)
    order = sorted(range(len(js)), key=lambda k: js[k])
    pick = [k for k in order if js[k] < below][:limit]
    if len(pick) < worst:
        pick = order[:worst]
    c = Classifier(spec, h)
    counts, tag_counts, hexes, collapsed, in_pillow, n_folded = {}, {}, [], 0, 0, 0
    n_outer = n_straddle = 0
    first_pillow = len(cells) - pillow if pillow is not None else None
    for k in pick:
        cen = [sum(pts[n][a] for n in cells[k]) / len(cells[k]) for a in range(3)]
        cls, tags, names = c.classify(cen)
        counts[cls] = counts.get(cls, 0) + 1
        for t in tags:
            tag_counts[t] = tag_counts.get(t, 0) + 1
        shortest = min(math.dist(pts[cells[k][a]], pts[cells[k][b]]) for a, b in EDGES) / h
        collapsed += shortest < 0.1
        is_pillow = first_pillow is not None and k >= first_pillow
        in_pillow += is_pillow
        folded = at_outer = straddles = None
        if is_pillow:  # its outer face (corners 4-7, outward like 0-3) against grad phi there
            q = [pts[cells[k][a]] for a in (4, 5, 6, 7)]
            d1 = [q[2][a] - q[0][a] for a in range(3)]
            d2 = [q[3][a] - q[1][a] for a in range(3)]
            n = [d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
                 d1[0] * d2[1] - d1[1] * d2[0]]
            fc = [sum(x[a] for x in q) / 4 for a in range(3)]
            g = spec_grad(spec, fc, h)
            folded = dot(unit(n), g) < 0
            n_folded += folded
            # which corners are the bad ones: at the boundary nodes (4-7) or the grid side (0-3);
            # and whether the boundary quad spans two surfaces (its nodes' active surfaces)
            cj = [corner_js([pts[m] for m in cells[k]], a) for a in range(8)]
            worst_corner = min(range(8), key=lambda a: cj[a])
            at_outer = worst_corner >= 4
            n_outer += at_outer
            on = {(spec.eval(pts[cells[k][a]])[1].index, spec.eval(pts[cells[k][a]])[2])
                  for a in (4, 5, 6, 7)}
            straddles = len(on) > 1
            n_straddle += straddles
        if len(hexes) < worst:
            hexes.append({"index": k, "js": round(js[k], 4), "center": [round(x, 4) for x in cen],
                          "class": cls, "also": tags, "surfaces": names, "shortest_edge_h": round(shortest, 4), "folded": folded,
                          "worst_corner_on_boundary": at_outer, "quad_on_two_surfaces": straddles,
                          "pillow": is_pillow if first_pillow is not None else None})
    top = max(counts, key=lambda k: counts[k]) if counts else None
    return {"class": hexes[0]["class"] if hexes else None, "majority": top, "counts": counts,
            "also": tag_counts,
            "looked_at": len(pick), "collapsed": collapsed, "folded": n_folded,
            "worst_corner_on_boundary": n_outer, "quad_on_two_surfaces": n_straddle,
            "in_pillow": in_pillow if first_pillow is not None else None, "worst": hexes}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("spec")
    ap.add_argument("vtk")
    ap.add_argument("--cell", type=float, required=True, help="the overlay grid's cell size h")
    ap.add_argument("--below", type=float, default=0.2)
    ap.add_argument("--limit", type=int, default=40)
    ap.add_argument("--pillow", type=int, help="pillow hexes in the mesh (hexsmooth's log)")
    a = ap.parse_args()
    print(json.dumps(classify_mesh(a.spec, a.vtk, a.cell, a.below, a.limit, pillow=a.pillow)))


if __name__ == "__main__":
    main()
