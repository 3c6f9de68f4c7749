#!/usr/bin/env python3
"""Random CAD-like parts as hexsmooth geometry specs, for the mesher's robustness sweep.

    python3 bench/sweep/random_parts.py --seed 7 --count 5 --out DIR     DIR/part-7-0.json .. -4
    python3 bench/sweep/random_parts.py --seed 1-300 --count 1 --out DIR  DIR/part-1-0 .. part-300-0

Part i of seed S depends on (S, i) alone. Each part comes from one recipe (plate with holes, boss
on block, cone on plate, pipe tee, flange with fillet, rotated block, ball-cut cube, handle on
plate, L-bracket with fillet, domed post, cross-drilled block) with random parameters, and is
turned to a random orientation (about one part in eight stays grid-aligned) and moved off the
origin. Recipes use every primitive (sphere, box, cylinder, cone, torus, halfspace) and operator
and make bosses, pockets, through and blind holes, counterbores, reflex edges where curved surfaces
meet planes, near-tangent junctions (fillet tori and cylinders meeting faces), cone apexes, thin
walls down to about two cells at 48 cells, and features smaller than a cell at 12-20 cells.
Every part is one connected volume. The spec's "description" names the recipe and its features.
Standard library only.
"""

import argparse
import json
import math
import os
import random


# --- spec builders --------------------------------------------------------------------------------

def r6(x):
    return round(x, 6)


def v3(v):
    return [r6(x) for x in v]


def named(shape, body, name):
    return {shape: body, "name": name}


def box(c, size, name):
    return named("box", {"center": v3(c), "size": v3(size)}, name)


def cyl(c, r, h, name, axis=(0, 0, 1)):
    return named("cylinder", {"center": v3(c), "radius": r6(r), "height": r6(h), "axis": v3(axis)},
                 name)


def cone(c, r, h, name, axis=(0, 0, 1)):
    """c is the middle of the height: the base is h/2 below along axis, the apex h/2 above."""
    return named("cone", {"center": v3(c), "radius": r6(r), "height": r6(h), "axis": v3(axis)},
                 name)


def sph(c, r, name):
    return named("sphere", {"center": v3(c), "radius": r6(r)}, name)


def tor(c, R, r, name, axis=(0, 0, 1)):
    return named("torus", {"center": v3(c), "major_radius": r6(R), "minor_radius": r6(r),
                           "axis": v3(axis)}, name)


def half(point, normal, name):
    """The volume is the side opposite `normal`."""
    return named("halfspace", {"point": v3(point), "normal": v3(normal)}, name)


def op(kind, kids):
    kids = [k for k in kids if k is not None]
    return kids[0] if len(kids) == 1 else {kind: kids}


def U(*kids):
    return op("union", kids)


def I(*kids):
    return op("intersection", kids)


def D(first, *rest):
    rest = [k for k in rest if k is not None]
    return first if not rest else {"difference": [first] + rest}


def unit(v):
    n = math.sqrt(sum(x * x for x in v))
    return [x / n for x in v]


def tilted_axis(rng, max_deg):
    """+z tilted by up to max_deg degrees in a random direction."""
    t, p = math.radians(rng.uniform(0, max_deg)), rng.uniform(0, 2 * math.pi)
    return [math.sin(t) * math.cos(p), math.sin(t) * math.sin(p), math.cos(t)]


def concave_fillet_ring(center_z, r_in, f, name):
    """A fillet of radius f around the foot of a vertical cylinder of radius r_in standing on a
    face at z = center_z: the ring r_in..r_in+f, f high, less a torus tangent to both."""
    ring = cyl([0, 0, center_z + f / 2], r_in + f, f, name + "_ring")
    return D(ring, tor([0, 0, center_z + f], r_in + f, f, name))


# --- recipes: each returns (geometry in its own frame, size L, features) ------------------------
#
# `h` is the cell at 48 cells estimated from the part's size (the sweep's finest resolution), so
# thin walls can be made a few cells thick; `small` features are sized against 12-20 cells.

class Ctx:
    def __init__(self, rng, L):
        self.rng, self.L = rng, L
        self.h48 = 1.25 * L / 48  # a turned part's box is longer than L: a little over L / 48
        self.features = set()

    def u(self, a, b):
        return self.rng.uniform(a, b)

    def chance(self, p):
        return self.rng.random() < p

    def thin(self, lo_cells=2.0, hi_cells=3.5):
        self.features.add("thin wall")
        return self.u(lo_cells, hi_cells) * self.h48

    def small(self):
        """A length under a cell at 12-20 cells (L/12 .. L/20)."""
        self.features.add("small feature")
        return self.u(0.35, 0.9) * self.L / 20


def place_holes(ctx, a, b, n, rmin, rmax, margin):
    """Up to n non-overlapping circles in the rectangle [-a/2, a/2] x [-b/2, b/2]."""
    out = []
    for _ in range(60 * n):
        if len(out) == n:
            break
        r = ctx.u(rmin, rmax)
        x = ctx.u(-a / 2 + r + margin, a / 2 - r - margin)
        y = ctx.u(-b / 2 + r + margin, b / 2 - r - margin)
        if all(math.hypot(x - ox, y - oy) > r + orr + margin for ox, oy, orr in out):
            out.append((x, y, r))
    return out


def hole_cut(ctx, x, y, r, z_top, z_bot, name, kind):
    """A hole from the top face z_top down: through, blind, counterbored or countersunk."""
    depth = z_top - z_bot
    ax = [0, 0, 1] if ctx.chance(0.75) else tilted_axis(ctx.rng, 25)
    if ax[2] < 0.999:
        ctx.features.add("angled hole")
    if kind == "through":
        ctx.features.add("through hole")
        return cyl([x, y, (z_top + z_bot) / 2], r, 2.4 * depth + 4 * r, name, ax)
    if kind == "blind":
        ctx.features.add("blind hole")
        d = ctx.u(0.3, 0.8) * depth
        return cyl([x, y, z_top - d / 2 + depth], r, d + 2 * depth, name, [0, 0, 1])
    if kind == "counterbore":
        ctx.features.add("counterbore")
        d = ctx.u(0.2, 0.5) * depth
        return U(cyl([x, y, (z_top + z_bot) / 2], r * 0.55, 3 * depth, name),
                 cyl([x, y, z_top - d / 2 + depth], r, d + 2 * depth, name + "_cb"))
    ctx.features.add("countersink")  # a cone, apex down, wider than the hole at the top face
    hc = 2 * r * ctx.u(0.8, 1.4)
    return U(cyl([x, y, (z_top + z_bot) / 2], r * 0.5, 3 * depth, name),
             cone([x, y, z_top - hc / 2 + 0.3 * r], r * ctx.u(1.0, 1.3), hc, name + "_csk",
                  [0, 0, -1]))


def plate_with_holes(ctx):
    L = ctx.L
    a, b = L, L * ctx.u(0.45, 1.0)
    t = ctx.thin() if ctx.chance(0.3) else L * ctx.u(0.08, 0.3)
    plate = box([0, 0, 0], [a, b, t], "plate")
    cuts = []
    n = ctx.rng.randint(1, 5)
    kinds = ["through", "through", "blind", "counterbore", "countersink"]
    for i, (x, y, r) in enumerate(place_holes(ctx, a, b, n, 0.05 * L, 0.16 * L, 0.04 * L)):
        kind = ctx.rng.choice(kinds)
        if ctx.chance(0.15):
            r, kind = ctx.small(), "through"
        cuts.append(hole_cut(ctx, x, y, r, t / 2, -t / 2, "hole%d" % i, kind))
    if ctx.chance(0.4):  # a pocket from the top
        ctx.features.add("pocket")
        pw, pd = ctx.u(0.1, 0.25) * a, ctx.u(0.3, 0.6) * t
        px = ctx.u(-a / 2 + pw, a / 2 - pw)
        cuts.append(box([px, -b / 2 + 0.35 * b, t / 2 - pd / 2 + 0.5 * t], [pw, 0.3 * b, pd + t],
                        "pocket"))
    if ctx.chance(0.35):  # a chamfered corner
        ctx.features.add("chamfer")
        cuts.append(half([a / 2 - ctx.u(0.05, 0.2) * a, b / 2, 0], unit([-1, -ctx.u(0.5, 2), 0]),
                         "chamfer"))
    return D(plate, *cuts)


def boss_on_block(ctx):
    L = ctx.L
    a, b, c = L, L * ctx.u(0.5, 1.0), L * ctx.u(0.15, 0.4)
    block = box([0, 0, 0], [a, b, c], "block")
    rb = ctx.u(0.1, 0.3) * min(a, b)
    hb = ctx.u(0.2, 0.7) * L
    bx, by = ctx.u(-a / 2 + rb, a / 2 - rb) * 0.6, ctx.u(-b / 2 + rb, b / 2 - rb) * 0.6
    ctx.features.update(["boss", "reflex curved/flat edge"])
    boss = cyl([bx, by, c / 2 + hb / 2 - 0.01 * c], rb, hb + 0.02 * c, "boss")
    parts = [block, boss]
    if ctx.chance(0.5):
        ctx.features.add("fillet torus")
        f = ctx.u(0.1, 0.4) * rb
        parts.append({"translate": v3([bx, by, 0]), **concave_fillet_ring(c / 2, rb, f, "fillet")})
    if ctx.chance(0.3):
        ctx.features.add("sphere cap")
        parts.append(I(sph([bx, by, c / 2 + hb], rb * ctx.u(1.0, 1.3), "cap"),
                       half([bx, by, c / 2 + hb], [0, 0, -1], "cap_cut")))
    solid = U(*parts)
    cuts = []
    if ctx.chance(0.6):
        rh = rb * ctx.u(0.3, 0.7)
        if ctx.chance(0.5):
            ctx.features.add("through hole")
            cuts.append(cyl([bx, by, hb / 2], rh, 3 * (hb + c), "bore"))
        else:
            ctx.features.add("blind hole")
            d = ctx.u(0.3, 0.9) * hb
            cuts.append(cyl([bx, by, c / 2 + hb - d / 2 + L], rh, d + 2 * L, "bore"))
    if ctx.chance(0.4) and rb > 7 * ctx.h48:  # the boss made a cup with a thin wall
        ctx.features.discard("through hole"), ctx.features.discard("blind hole")
        cuts = [cyl([bx, by, c / 2 + hb / 2 + 0.5 * L], rb - ctx.thin(), hb + L, "bore")]
    return D(solid, *cuts)


def cone_on_plate(ctx):
    """The issue's case: a cone standing on a plate with four holes, and variants."""
    L = ctx.L
    a, b = L, L * ctx.u(0.6, 1.0)
    t = L * ctx.u(0.06, 0.2)
    plate = box([0, 0, 0], [a, b, t], "plate")
    rc = ctx.u(0.15, 0.3) * min(a, b)
    hc = ctx.u(0.4, 1.0) * L
    ctx.features.update(["cone apex", "reflex curved/flat edge", "through hole"])
    cn = cone([0, 0, t / 2 + hc / 2 - 0.01 * t], rc, hc + 0.02 * t, "cone")
    if ctx.chance(0.25):  # truncated: a flat top
        ctx.features.discard("cone apex")
        ctx.features.add("truncated cone")
        cn = I(cn, half([0, 0, t / 2 + hc * ctx.u(0.5, 0.85)], [0, 0, 1], "cone_top"))
    hr = ctx.u(0.03, 0.08) * L
    d = max(ctx.u(0.12, 0.2) * b, 1.6 * hr)
    holes = [cyl([sx * (a / 2 - d), sy * (b / 2 - d), 0], hr, 3 * t, "hole%d%d" % (i, j))
             for i, sx in enumerate((-1, 1)) for j, sy in enumerate((-1, 1))]
    extra = []
    if ctx.chance(0.3):
        ctx.features.add("blind hole")
        extra.append(cyl([0, 0, -t / 2], rc * 0.4, ctx.u(0.4, 1.2) * t + 0.3 * hc, "cone_bore"))
    return D(U(plate, cn), *holes, *extra)


def pipe_tee(ctx):
    L = ctx.L
    R = ctx.u(0.12, 0.25) * L
    Rb = R * ctx.u(0.5, 1.0)
    t = ctx.thin(2.0, 4.0) if ctx.chance(0.4) else R * ctx.u(0.2, 0.45)
    t = min(t, 0.5 * Rb)
    hb = ctx.u(0.5, 0.9) * L / 2 + R
    ax_b = [0, 0, 1] if ctx.chance(0.7) else unit([ctx.u(-0.5, 0.5), 0, 1])
    ctx.features.update(["pipe junction", "reflex curved/curved edge"])
    main = cyl([0, 0, 0], R, L, "main", [1, 0, 0])
    branch = cyl([ax_b[0] * hb / 2, 0, ax_b[2] * hb / 2], Rb, hb, "branch", ax_b)
    outer = U(main, branch)
    bores = [cyl([0, 0, 0], R - t, 1.2 * L, "main_bore", [1, 0, 0]),
             cyl([ax_b[0] * hb * 0.6, 0, ax_b[2] * hb * 0.6], Rb - t, hb * 1.2, "branch_bore",
                 ax_b)]
    if ctx.chance(0.4):  # a flange on the branch
        ctx.features.add("flange")
        outer = U(outer, cyl([ax_b[0] * (hb - t), 0, ax_b[2] * (hb - t)], Rb * ctx.u(1.3, 1.7),
                             2 * t, "flange", ax_b))
    return D(outer, *bores)


def flange_with_fillet(ctx):
    L = ctx.L
    Rf = L / 2
    tf = ctx.thin(2.5, 4) if ctx.chance(0.25) else ctx.u(0.08, 0.2) * L
    Rh = ctx.u(0.2, 0.45) * Rf
    hh = ctx.u(0.15, 0.5) * L
    disk = cyl([0, 0, tf / 2], Rf, tf, "disk")
    hub = cyl([0, 0, tf + hh / 2 - 0.01 * tf], Rh, hh + 0.02 * tf, "hub")
    parts = [disk, hub]
    ctx.features.update(["boss", "reflex curved/flat edge"])
    f = 0.0
    if ctx.chance(0.7):
        ctx.features.add("fillet torus")
        f = ctx.u(0.1, 0.5) * min(Rh, hh)
        parts.append(concave_fillet_ring(tf, Rh, f, "fillet"))
    if ctx.chance(0.4):  # a convex rim on the hub top, like the built-in default part
        ctx.features.add("torus rim")
        rr = ctx.u(0.08, 0.2) * Rh
        parts.append(tor([0, 0, tf + hh], Rh, min(rr, 0.45 * Rh), "rim"))
    cuts = [cyl([0, 0, tf], Rh * ctx.u(0.3, 0.7), 3 * (tf + hh), "bore")]
    ctx.features.add("through hole")
    n = ctx.rng.randint(3, 8)
    rbc = ctx.u(0.6, 0.85) * Rf
    rbolt = min(ctx.u(0.04, 0.1) * L, 0.8 * (Rf - rbc), 0.8 * rbc * math.sin(math.pi / n))
    if rbc - rbolt > Rh + f + 0.1 * Rf:
        phase = ctx.u(0, 2 * math.pi)
        for k in range(n):
            ang = phase + 2 * math.pi * k / n
            cuts.append(cyl([rbc * math.cos(ang), rbc * math.sin(ang), tf / 2], rbolt, 3 * tf,
                            "bolt%d" % k))
    return D(U(*parts), *cuts)


def rotated_block(ctx):
    L = ctx.L
    size = [L, L * ctx.u(0.4, 1.0), L * ctx.u(0.3, 0.8)]
    blk = box([0, 0, 0], size, "block")
    cuts = []
    if ctx.chance(0.7):  # a blind pocket, turned about z
        ctx.features.add("pocket")
        d = ctx.u(0.2, 0.7) * size[2]
        floor = size[2] / 2 - d
        wall = ctx.thin() if ctx.chance(0.3) else ctx.u(0.1, 0.2) * size[1]
        pocket = box([0, 0, floor + size[2] / 2], [size[0] - 2 * wall, size[1] - 2 * wall,
                                                    size[2]], "pocket")
        if ctx.chance(0.5) and wall > 0.1 * size[1]:
            pocket["rotate"] = {"axis": [0, 0, 1], "degrees": r6(ctx.u(-8, 8))}
        cuts.append(pocket)
    for k in range(ctx.rng.randint(0, 2)):
        ctx.features.add("chamfer")
        nrm = unit([ctx.rng.choice((-1, 1)), ctx.rng.choice((-1, 1)) * ctx.u(0.3, 1.5),
                    ctx.u(0.3, 1.5)])
        corner = [nrm[0] > 0 and size[0] / 2 or -size[0] / 2,
                  nrm[1] > 0 and size[1] / 2 or -size[1] / 2, size[2] / 2]
        back = ctx.u(0.08, 0.25) * L
        cuts.append(half([corner[a] - back * nrm[a] for a in range(3)], [-x for x in nrm],
                         "chamfer%d" % k))
    if ctx.chance(0.5):
        ctx.features.add("through hole")
        cuts.append(cyl([ctx.u(-0.3, 0.3) * L, 0, 0], ctx.u(0.04, 0.12) * L, 3 * L, "cross_hole",
                        [0, 1, 0]))
    if not cuts:
        return blk
    return D(blk, *cuts)


def ball_cut_cube(ctx):
    L = ctx.L
    c = box([0, 0, 0], [L, L, L], "cube")
    mode = ctx.rng.choice(("corner", "face", "round", "boss", "edge"))
    if mode == "corner":
        ctx.features.add("spherical pocket")
        return D(c, sph([L / 2, L / 2, L / 2], ctx.u(0.3, 0.8) * L, "ball"))
    if mode == "face":
        ctx.features.add("spherical pocket")
        r = ctx.u(0.15, 0.4) * L
        return D(c, sph([ctx.u(-0.15, 0.15) * L, ctx.u(-0.15, 0.15) * L, L / 2 + ctx.u(-0.5, 0.6) * r],
                        r, "ball"))
    if mode == "edge":
        ctx.features.add("spherical pocket")
        return D(c, sph([L / 2, 0, L / 2], ctx.u(0.2, 0.45) * L, "ball"))
    if mode == "round":
        ctx.features.add("rounded cube")  # curved surfaces meeting planes at shallow angles
        r = ctx.u(0.52, 0.8) * L
        if r < 0.6 * L:
            ctx.features.add("near-tangent junction")
        return I(c, sph([0, 0, 0], r, "ball"))
    ctx.features.update(["boss", "reflex curved/flat edge"])
    r = ctx.u(0.2, 0.45) * L
    return U(c, sph([0, 0, L / 2 + ctx.u(-0.6, 0.3) * r], r, "ball"))


def handle_on_plate(ctx):
    L = ctx.L
    a, b = L, L * ctx.u(0.4, 0.8)
    t = ctx.thin() if ctx.chance(0.3) else ctx.u(0.06, 0.15) * L
    plate = box([0, 0, 0], [a, b, t], "plate")
    R = ctx.u(0.2, 0.35) * a
    r = ctx.u(0.05, 0.12) * L if ctx.chance(0.8) else ctx.small()
    ctx.features.update(["torus handle", "reflex curved/flat edge"])
    handle = I(tor([0, 0, t / 2 - ctx.u(0, 0.3) * R], R, r, "handle", [0, 1, 0]),
               half([0, 0, 0], [0, 0, -1], "handle_cut"))
    return U(plate, handle)


def l_bracket(ctx):
    L = ctx.L
    w = L * ctx.u(0.4, 0.9)
    tb = ctx.thin() if ctx.chance(0.3) else ctx.u(0.08, 0.2) * L
    tu = ctx.u(0.08, 0.2) * L
    hu = ctx.u(0.4, 0.9) * L
    base = box([0, 0, tb / 2], [L, w, tb], "base")
    up = box([-L / 2 + tu / 2, 0, hu / 2], [tu, w, hu], "upright")
    parts = [base, up]
    if ctx.chance(0.6):  # a concave fillet: a cylinder tangent to both inner faces
        ctx.features.add("fillet cylinder")
        f = ctx.u(0.05, 0.2) * L
        x0, z0 = -L / 2 + tu, tb
        parts.append(D(box([x0 + f / 2 - 0.005 * L, 0, z0 + f / 2 - 0.005 * L],
                           [f + 0.01 * L, w, f + 0.01 * L], "fillet_block"),
                       cyl([x0 + f, 0, z0 + f], f, 2 * w, "fillet", [0, 1, 0])))
    cuts = []
    for k, (x, y, r) in enumerate(place_holes(ctx, L * 0.6, w, ctx.rng.randint(1, 3),
                                              0.04 * L, 0.1 * L, 0.05 * L)):
        cuts.append(cyl([x + 0.15 * L, y, tb / 2], r, 3 * tb, "bolt%d" % k))
        ctx.features.add("through hole")
    if ctx.chance(0.5):
        ctx.features.add("through hole")
        cuts.append(cyl([-L / 2 + tu / 2, 0, hu * 0.65], ctx.u(0.05, 0.15) * w, 3 * tu,
                        "upright_hole", [1, 0, 0]))
    if ctx.chance(0.4):
        ctx.features.add("chamfer")
        cuts.append(half([L / 2 - 0.15 * L, w / 2, 0], unit([-1, -ctx.u(0.5, 2), 0]), "chamfer"))
    return D(U(*parts), *cuts)


def domed_post(ctx):
    L = ctx.L
    R = ctx.u(0.15, 0.35) * L
    H = ctx.u(0.5, 1.0) * L
    post = cyl([0, 0, H / 2], R, H, "post")
    # A dome meeting the post's side at theta degrees (0: tangent) along the post's top circle.
    theta = math.radians(ctx.u(3, 30))
    ctx.features.add("near-tangent junction")
    dome = I(sph([0, 0, H - R * math.tan(theta)], R / math.cos(theta), "dome"),
             half([0, 0, H], [0, 0, -1], "dome_cut"))
    parts = [post, dome]
    if ctx.chance(0.6):
        ctx.features.update(["boss", "reflex curved/flat edge"])
        parts.append(cyl([0, 0, -0.04 * L], R * ctx.u(1.6, 2.5), 0.08 * L + 0.01 * R, "foot"))
        if ctx.chance(0.5):
            ctx.features.add("fillet torus")
            parts.append(concave_fillet_ring(0.0, R, ctx.u(0.15, 0.4) * R, "fillet"))
    cuts = []
    if ctx.chance(0.4):
        ctx.features.add("blind hole")
        cuts.append(cyl([0, 0, -L], R * ctx.u(0.3, 0.8), L + H * ctx.u(0.3, 0.8), "bore"))
    return D(U(*parts), *cuts)


def cross_drilled(ctx):
    L = ctx.L
    if ctx.chance(0.5):
        body = box([0, 0, 0], [L, L * ctx.u(0.6, 1), L * ctx.u(0.6, 1)], "block")
    else:  # Steinmetz-like: two or three cylinders intersected
        ctx.features.add("cylinder intersection")
        body = I(cyl([0, 0, 0], L / 2, 1.2 * L, "cyl_z"), cyl([0, 0, 0], L / 2, 1.2 * L, "cyl_x",
                                                             [1, 0, 0]))
        if ctx.chance(0.5):
            body = I(body, cyl([0, 0, 0], L / 2, 1.2 * L, "cyl_y", [0, 1, 0]))
    ctx.features.update(["through hole", "reflex curved/curved edge"])
    r1, r2 = ctx.u(0.06, 0.18) * L, ctx.u(0.06, 0.18) * L
    off = ctx.u(-0.5, 0.5) * min(r1, r2)
    cuts = [cyl([0, 0, 0], r1, 3 * L, "drill_z"),
            cyl([0, off, 0], r2, 3 * L, "drill_x", [1, 0, ctx.u(-0.2, 0.2)])]
    if ctx.chance(0.4):
        ctx.features.add("small feature")
        cuts.append(cyl([0, 0, 0], ctx.small(), 3 * L, "drill_y", [0, 1, 0]))
    return D(body, *cuts)


RECIPES = {
    "plate_with_holes": plate_with_holes,
    "boss_on_block": boss_on_block,
    "cone_on_plate": cone_on_plate,
    "pipe_tee": pipe_tee,
    "flange_with_fillet": flange_with_fillet,
    "rotated_block": rotated_block,
    "ball_cut_cube": ball_cut_cube,
    "handle_on_plate": handle_on_plate,
    "l_bracket": l_bracket,
    "domed_post": domed_post,
    "cross_drilled": cross_drilled,
}


def random_rotation(rng):
    """An axis uniform on the sphere and an angle kept away from multiples of 90 degrees."""
    z = rng.uniform(-1, 1)
    p = rng.uniform(0, 2 * math.pi)
    s = math.sqrt(1 - z * z)
    deg = rng.uniform(12, 78) + 90 * rng.randint(0, 3)
    return {"axis": v3([s * math.cos(p), s * math.sin(p), z]), "degrees": r6(deg)}


def make_part(seed, index):
    rng = random.Random("hexsmooth-part-%d-%d" % (seed, index))
    recipe = rng.choice(sorted(RECIPES))
    ctx = Ctx(rng, rng.uniform(2.0, 6.0))
    geom = RECIPES[recipe](ctx)
    aligned = rng.random() < 0.125
    top = {}
    if not aligned:
        top["rotate"] = random_rotation(rng)
    top["translate"] = v3([rng.uniform(-3, 3) for _ in range(3)])
    top.update(geom)
    feats = sorted(ctx.features)
    return {
        "name": "part-%d-%d" % (seed, index),
        "description": "recipe %s; %s; L %.3f; features: %s" % (
            recipe, "grid-aligned" if aligned else "turned", ctx.L, ", ".join(feats) or "-"),
        "geometry": top,
    }


def seeds(text):
    a, _, b = text.partition("-")
    return range(int(a), int(b or a) + 1)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seed", default="1", help="a seed S or a range A-B (default 1)")
    ap.add_argument("--count", type=int, default=10, help="parts per seed (default 10)")
    ap.add_argument("--out", required=True, help="folder for part-S-i.json")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    for s in seeds(args.seed):
        for i in range(args.count):
            part = make_part(s, i)
            path = os.path.join(args.out, "part-%d-%d.json" % (s, i))
            with open(path, "w") as f:
                json.dump(part, f, indent=1)
                f.write("\n")
            print(path)


if __name__ == "__main__":
    main()
