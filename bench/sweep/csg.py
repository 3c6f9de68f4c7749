"""Plain-python evaluation of hexsmooth geometry specs (docs/mesh-generation.md).

Mirrors host/geometry/geometry.cpp (transforms: scale, then rotate, then translate; a primitive's
`axis` turns local +z; its `center` places it) and the distance functions of
kernels/common/geometry.h closely enough to say which primitive surfaces lie near a point and on
which side the volume is: the surface active at a point (as hs_geom_eval picks it), each
surface's face function, Newton onto the boundary, the share of a small ball inside. Used by
classify.py (where the worst hexes are). Standard library only.
"""

import math

SHAPES = ("sphere", "box", "cylinder", "cone", "torus", "halfspace")
OPS = ("union", "intersection", "difference")


# --- 3x3 rotations and similarities (p_world = s * R q + t) --------------------------------------

def mat_mul(a, b):
    return [[sum(a[r][k] * b[k][c] for k in range(3)) for c in range(3)] for r in range(3)]


def mat_vec(a, v):
    return [a[r][0] * v[0] + a[r][1] * v[1] + a[r][2] * v[2] for r in range(3)]


def transpose(a):
    return [[a[c][r] for c in range(3)] for r in range(3)]


IDENTITY = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]


def rotation(axis, radians):
    n = math.sqrt(sum(x * x for x in axis))
    x, y, z = (a / n for a in axis)
    c, s = math.cos(radians), math.sin(radians)
    C = 1 - c
    return [[c + x * x * C, x * y * C - z * s, x * z * C + y * s],
            [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
            [z * x * C - y * s, z * y * C + x * s, c + z * z * C]]


def z_to(axis):
    n = math.sqrt(sum(x * x for x in axis))
    a = [v / n for v in axis]
    cross = [-a[1], a[0], 0.0]
    sin_t = math.hypot(cross[0], cross[1])
    if sin_t < 1e-15:
        return IDENTITY if a[2] > 0 else rotation([1, 0, 0], math.pi)
    return rotation(cross, math.atan2(sin_t, a[2]))


class Sim:
    """p = s * R q + t"""

    def __init__(self, R=None, t=None, s=1.0):
        self.R = R or IDENTITY
        self.t = t or [0.0, 0.0, 0.0]
        self.s = s

    def then(self, inner):  # self applied after inner
        Rt = mat_vec(self.R, inner.t)
        return Sim(mat_mul(self.R, inner.R), [self.s * Rt[i] + self.t[i] for i in range(3)],
                   self.s * inner.s)

    def apply(self, q):
        Rq = mat_vec(self.R, q)
        return [self.s * Rq[i] + self.t[i] for i in range(3)]

    def to_local(self, p):
        d = [(p[i] - self.t[i]) / self.s for i in range(3)]
        return mat_vec(transpose(self.R), d)


# --- the tree, flattened into primitives with their world frames ---------------------------------

class Prim:
    def __init__(self, kind, par, world, name, index):
        self.kind, self.par, self.world, self.name, self.index = kind, par, world, name, index

    def local_phi(self, q):
        """(phi_local, face) as in hs_prim_eval; phi in local units."""
        k, par = self.kind, self.par
        if k == "sphere":
            return math.sqrt(q[0] ** 2 + q[1] ** 2 + q[2] ** 2) - par[0], "sphere"
        if k == "box":
            d = [abs(q[a]) - par[a] for a in range(3)]
            out = math.sqrt(sum(max(x, 0.0) ** 2 for x in d))
            a = max(range(3), key=lambda i: d[i])
            face = ("-x", "+x", "-y", "+y", "-z", "+z")[2 * a + (q[a] > 0)]
            return (out if out > 0 else max(d)), face
        if k == "cylinder":
            rho = math.hypot(q[0], q[1])
            a, b = rho - par[0], abs(q[2]) - par[1]
            face = "side" if a >= b else ("top" if q[2] > 0 else "bottom")
            if a > 0 and b > 0:
                return math.hypot(a, b), face
            return max(a, b), face
        if k == "cone":
            r, h = par[0], par[1]
            slant = math.sqrt(4 * h * h + r * r)
            c = 2 * h / slant
            rho = math.hypot(q[0], q[1])
            side = (rho - r * (h - q[2]) / (2 * h)) * c
            base = -q[2] - h
            return (side, "side") if side >= base else (base, "base")
        if k == "torus":
            R, r = par
            return math.hypot(math.hypot(q[0], q[1]) - R, q[2]) - r, "torus"
        return q[2], "plane"  # halfspace

    def phi(self, p):
        d, face = self.local_phi(self.world.to_local(p))
        return d * self.world.s, face

    def faces(self):
        """The names of its surfaces, as hexsmooth numbers them (box: -x +x -y +y -z +z)."""
        return {"box": ["-x", "+x", "-y", "+y", "-z", "+z"], "cylinder": ["side", "bottom", "top"],
                "cone": ["side", "base"]}.get(self.kind, [self.local_phi([1, 0, 0])[1]])

    def face_fn(self, face, p):
        """The smooth function whose zero set holds `face` (hs_prim_face), world units."""
        q = self.world.to_local(p)
        k, par = self.kind, self.par
        if k == "box":
            a, sgn = "xyz".index(face[1]), 1.0 if face[0] == "+" else -1.0
            d = sgn * q[a] - par[a]
        elif k == "cylinder" and face != "side":
            d = (q[2] if face == "top" else -q[2]) - par[1]
        elif k == "cylinder":
            d = math.hypot(q[0], q[1]) - par[0]
        elif k == "cone" and face == "base":
            d = -q[2] - par[1]
        elif k == "cone":
            r, h = par
            c = 2 * h / math.sqrt(4 * h * h + r * r)
            d = (math.hypot(q[0], q[1]) - r * (h - q[2]) / (2 * h)) * c
        else:
            d = self.local_phi(q)[0]
        return d * self.world.s

    def curved(self, face):
        return self.kind in ("sphere", "torus") or face == "side"

    def radius(self):
        """The radius of its tightest curved surface (world units): a sphere's, a cylinder's or
        cone base's, a torus tube's; infinite for boxes and half-spaces (thin ones are walls)."""
        s = self.world.s
        if self.kind in ("sphere", "cylinder", "cone"):
            return self.par[0] * s
        if self.kind == "torus":
            return self.par[1] * s
        return math.inf

    def apex(self):
        if self.kind != "cone":
            return None
        return self.world.apply([0.0, 0.0, self.par[1]])


def _prim_params(kind, body):
    if kind == "sphere":
        return [body["radius"]], [body["radius"]] * 3
    if kind == "box":
        half = [x / 2 for x in body["size"]]
        return half, half
    if kind in ("cylinder", "cone"):
        return [body["radius"], body["height"] / 2], [body["radius"], body["radius"],
                                                      body["height"] / 2]
    if kind == "torus":
        R, r = body["major_radius"], body["minor_radius"]
        return [R, r], [R + r, R + r, r]
    return [], None


class Spec:
    """A parsed spec: the CSG tree (nested tuples) and its primitives in program order."""

    def __init__(self, doc):
        self.prims = []
        self.tree, self.lo, self.hi = self._node(doc["geometry"], Sim())

    def _node(self, j, parent):
        scale = Sim(s=j.get("scale", 1.0))
        rot = Sim()
        if "rotate" in j:
            rot = Sim(R=rotation(j["rotate"]["axis"], math.radians(j["rotate"]["degrees"])))
        tr = Sim(t=list(j.get("translate", [0.0, 0.0, 0.0])))
        frame = parent.then(tr.then(rot.then(scale)))
        for op in OPS:
            if op in j:
                kids = [self._node(c, frame) for c in j[op]]
                lo, hi = list(kids[0][1]), list(kids[0][2])
                for _, clo, chi in kids[1:]:
                    for a in range(3):
                        if op == "union":
                            lo[a], hi[a] = min(lo[a], clo[a]), max(hi[a], chi[a])
                        elif op == "intersection":
                            lo[a], hi[a] = max(lo[a], clo[a]), min(hi[a], chi[a])
                return (op, [k[0] for k in kids]), lo, hi
        kind = next(k for k in SHAPES if k in j)
        body = j[kind]
        if kind == "halfspace":
            place = Sim(R=z_to(body["normal"]), t=list(body["point"]))
        else:
            place = Sim(R=z_to(body.get("axis", [0, 0, 1])), t=list(body.get("center", [0, 0, 0])))
        world = frame.then(place)
        par, ext = _prim_params(kind, body)
        name = j.get("name", kind + str(len(self.prims) + 1))
        prim = Prim(kind, par, world, name, len(self.prims))
        self.prims.append(prim)
        if ext is None:
            lo, hi = [-math.inf] * 3, [math.inf] * 3
        else:
            lo, hi = [math.inf] * 3, [-math.inf] * 3
            for c in range(8):
                q = [ext[0] if c & 1 else -ext[0], ext[1] if c & 2 else -ext[1],
                     ext[2] if c & 4 else -ext[2]]
                p = world.apply(q)
                for a in range(3):
                    lo[a], hi[a] = min(lo[a], p[a]), max(hi[a], p[a])
        return ("prim", prim), lo, hi

    def longest(self):
        return max(self.hi[a] - self.lo[a] for a in range(3))

    def phi(self, p, node=None):
        node = node or self.tree
        if node[0] == "prim":
            return node[1].phi(p)[0]
        vals = [self.phi(p, k) for k in node[1]]
        if node[0] == "union":
            return min(vals)
        if node[0] == "intersection":
            return max(vals)
        v = vals[0]
        for b in vals[1:]:
            v = max(v, -b)
        return v

    def eval(self, p, node=None):
        """(phi, primitive, face) with the surface active at p, as hs_geom_eval picks it."""
        node = node or self.tree
        if node[0] == "prim":
            d, face = node[1].phi(p)
            return d, node[1], face
        vals = [self.eval(p, k) for k in node[1]]
        if node[0] == "union":
            return min(vals, key=lambda v: v[0])
        if node[0] == "intersection":
            return max(vals, key=lambda v: v[0])
        v = vals[0]
        for b in vals[1:]:
            if -b[0] > v[0]:
                v = (-b[0], b[1], b[2])
        return v

    def project(self, p, h, steps=12):
        """Newton on phi (finite-difference gradient): a point of the boundary near p."""
        q = list(p)
        for _ in range(steps):
            d = self.phi(q)
            if abs(d) < 1e-9 * h:
                break
            eps = 1e-4 * h
            g = []
            for a in range(3):
                q1, q2 = list(q), list(q)
                q1[a] += eps
                q2[a] -= eps
                g.append((self.phi(q1) - self.phi(q2)) / (2 * eps))
            n2 = sum(x * x for x in g) or 1.0
            q = [q[a] - d * g[a] / n2 for a in range(3)]
        return q

    def inside_fraction(self, p, radius, n=5):
        """Share of an n^3 lattice in the ball of `radius` around p that lies inside."""
        inside = total = 0
        for i in range(n):
            for j in range(n):
                for k in range(n):
                    o = [(2 * (x + 0.5) / n - 1) for x in (i, j, k)]
                    if o[0] ** 2 + o[1] ** 2 + o[2] ** 2 > 1:
                        continue
                    total += 1
                    inside += self.phi([p[a] + radius * o[a] for a in range(3)]) < 0
        return inside / max(total, 1)
