#!/usr/bin/python3
"""Measures a hex mesh of a phantom (bench/images/phantoms.py) against its exact geometry.

    /usr/bin/python3 bench/images/measure.py MESH PHANTOM.json [--name TOOL] [--scale S]
                                             [--translate X Y Z]

MESH: .exo / .e (netCDF4; one element block per label, block id = label, as hexsmooth and
automesh write them) or anything meshio reads, .vtu above all (hexes with a cell array
"material", else "block_id", the label per hex). Mesh coordinates are taken as voxel coordinates
(voxel (i, j, k) spans [i, i+1] x [j, j+1] x [k, k+1]) after p -> (p - translate) / scale.

Prints one JSON line:
  hexes, nodes; per block (label): hexes, volume (exact trilinear volume: the 8-point Gauss rule,
  exact for a trilinear hex), the voxel count of that label and the error against it in %, and
  against the exact volume where the phantom has one; volume_error_max_pct (against the voxels);
  min_js, mean_js, inverted (Js <= 0): the corner scaled Jacobian det[e1/|e1|, e2/|e2|, e3/|e3|]
  of the three edges leaving each corner (VTK corner order), the hex's value the minimum of its 8
  corners (verdict's and hexsmooth's definition; a zero-length edge gives -1);
  interface: every node used by hexes of two or more blocks, its distance to the exact interface
  between those materials (three or more: the largest of its distances to the pairwise
  interfaces; a pair that does not touch in the phantom: the larger of the two materials'
  distances to their own boundaries); exterior: every node on the mesh's outer boundary that is
  not on the image box, its distance to the exact exterior surface of the meshed materials (their
  interfaces with the materials left out of the mesh, and the box's faces where a meshed material
  reaches them); distance_mean / distance_max over both sets; all distances in voxels. A real
  segmentation (JSON "kind": "real", bench/images/real_segmentation.py) has no exact interfaces:
  its distances are null.
"""
import argparse
import itertools
import json
import math
import os
import sys

import numpy as np

# VTK / Exodus HEX8 corner order: the three edges leaving each corner, right-handed.
CORNER_EDGES = np.array([[1, 3, 4], [2, 0, 5], [3, 1, 6], [0, 2, 7],
                         [7, 5, 0], [4, 6, 1], [5, 7, 2], [6, 4, 3]])
FACES = np.array([[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4],
                  [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]])
REF = np.array([[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1],
                [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]], dtype=float)


# ---------------------------------------------------------------------------------------- reading
def read_exodus(path):
    import netCDF4
    with netCDF4.Dataset(path) as d:
        v = d.variables
        if "coordx" in v:
            xyz = np.stack([np.asarray(v[c][:], dtype=float) for c in ("coordx", "coordy", "coordz")], 1)
        else:
            xyz = np.asarray(v["coord"][:], dtype=float).T
        ids = np.asarray(v["eb_prop1"][:]).astype(int)
        hexes, labels = [], []
        for b, block_id in enumerate(ids, start=1):
            name = "connect%d" % b
            if name not in v:
                continue  # an empty block
            c = v[name]
            kind = c.getncattr("elem_type").upper() if "elem_type" in c.ncattrs() else "?"
            if not kind.startswith("HEX") or c.shape[1] != 8:
                sys.exit("%s: block %d holds %s elements, not 8-node hexes" % (path, block_id, kind))
            hexes.append(np.asarray(c[:], dtype=np.int64) - 1)
            labels.append(np.full(c.shape[0], block_id))
    return xyz, np.concatenate(hexes), np.concatenate(labels)


def read_meshio(path):
    import meshio
    m = meshio.read(path)
    hexes, labels = [], []
    for name in ("material", "block_id", "gmsh:physical", "medit:ref"):
        if name in m.cell_data:
            break
    else:
        sys.exit("%s: no cell array 'material' (or 'block_id') giving the label per hex" % path)
    for block, data in zip(m.cells, m.cell_data[name]):
        if block.type != "hexahedron":
            sys.exit("%s: %s cells, not hexahedra" % (path, block.type))
        hexes.append(np.asarray(block.data, dtype=np.int64))
        labels.append(np.asarray(data).astype(int).ravel())
    return np.asarray(m.points, dtype=float), np.concatenate(hexes), np.concatenate(labels)


def read_mesh(path):
    if path.lower().endswith((".exo", ".e")):
        return read_exodus(path)
    return read_meshio(path)


# ------------------------------------------------------------------------------------ hex metrics
def scaled_jacobians(xyz, hexes):
    """min over the 8 corners of det[e1, e2, e3] / (|e1| |e2| |e3|); -1 for a zero-length edge."""
    c = xyz[hexes]  # (h, 8, 3)
    worst = np.ones(len(hexes))
    for k in range(8):
        e = c[:, CORNER_EDGES[k], :] - c[:, k:k + 1, :]  # (h, 3, 3): the three edges
        norm2 = np.prod((e * e).sum(axis=2), axis=1)
        det = np.linalg.det(e)
        with np.errstate(divide="ignore", invalid="ignore"):
            q = np.where(norm2 > 0, det / np.sqrt(norm2), -1.0)
        worst = np.minimum(worst, np.clip(q, -1.0, 1.0))
    return worst


def volumes(xyz, hexes):
    """Exact trilinear volume: the sum of det J at the 2x2x2 Gauss points on [-1, 1]^3."""
    g = 1.0 / math.sqrt(3.0)
    c = xyz[hexes]
    total = np.zeros(len(hexes))
    for p in itertools.product((-g, g), repeat=3):
        f = 1.0 + REF * np.array(p)  # (8, 3): 1 + xi_i xi etc.
        dn = np.stack([REF[:, 0] * f[:, 1] * f[:, 2], REF[:, 1] * f[:, 0] * f[:, 2],
                       REF[:, 2] * f[:, 0] * f[:, 1]]) / 8.0  # (3, 8)
        total += np.linalg.det(np.einsum("an,hnd->had", dn, c))
    return total


def boundary_nodes(hexes, n_nodes):
    faces = np.sort(hexes[:, FACES].reshape(-1, 4), axis=1)
    key = np.ascontiguousarray(faces).view(np.dtype((np.void, faces.dtype.itemsize * 4))).ravel()
    _, first, counts = np.unique(key, return_index=True, return_counts=True)
    mask = np.zeros(n_nodes, dtype=bool)
    mask[faces[first[counts == 1]].ravel()] = True
    return mask


# ------------------------------------------------------------------------------- exact distances
def box_distance(p, lo, hi):
    inside = np.minimum(p - lo, hi - p)  # per axis; negative outside
    outside = np.linalg.norm(np.maximum(-inside, 0.0), axis=1)
    return np.where((inside >= 0).all(axis=1), inside.min(axis=1), outside)


def voronoi_face(seeds, a, b, lo, hi):
    """The face of grains a and b: their bisector plane where no other seed is nearer, within the
    box; (unit normal, offset, vertices counter-clockwise about the normal) or None if empty."""
    sa, sb = seeds[a], seeds[b]
    n = sb - sa
    n = n / np.linalg.norm(n)
    d = n @ (sa + sb) / 2.0
    u = np.cross(n, [1.0, 0, 0] if abs(n[0]) < 0.9 else [0, 1.0, 0])
    u /= np.linalg.norm(u)
    v = np.cross(n, u)
    centre = (lo + hi) / 2.0
    o = centre - (n @ centre - d) * n
    r = 2.0 * np.linalg.norm(hi - lo)
    poly = [o + r * (su * u + sv * v) for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    halfspaces = [(2.0 * (seeds[c] - sa), seeds[c] @ seeds[c] - sa @ sa)
                  for c in range(len(seeds)) if c not in (a, b)]
    for axis in range(3):
        e = np.eye(3)[axis]
        halfspaces += [(e, hi[axis]), (-e, -lo[axis])]
    for g, h in halfspaces:  # Sutherland-Hodgman: keep g . x <= h
        out = []
        for i, p in enumerate(poly):
            q = poly[(i + 1) % len(poly)]
            fp, fq = g @ p - h, g @ q - h
            if fp <= 0:
                out.append(p)
            if (fp <= 0) != (fq <= 0):
                out.append(p + (q - p) * (fp / (fp - fq)))
        poly = out
        if len(poly) < 3:
            return None
    area = np.linalg.norm(sum(np.cross(poly[i], poly[(i + 1) % len(poly)])
                              for i in range(len(poly)))) / 2.0
    return (n, d, np.array(poly)) if area > 1e-9 * r * r else None


def polygon_distance(p, face):
    n, d, poly = face
    h = p @ n - d
    q = p - np.outer(h, n)
    inside = np.ones(len(p), dtype=bool)
    edge = np.full(len(p), np.inf)
    for i in range(len(poly)):
        a, b = poly[i], poly[(i + 1) % len(poly)]
        inside &= (np.cross(b - a, q - a) @ n) >= 0
        t = np.clip(((p - a) @ (b - a)) / ((b - a) @ (b - a)), 0.0, 1.0)
        edge = np.minimum(edge, np.linalg.norm(p - a - np.outer(t, b - a), axis=1))
    return np.where(inside, np.abs(h), edge)


class Phantom:
    def __init__(self, doc):
        self.doc = doc
        self.lo, self.hi = (np.array(c, dtype=float) for c in doc["box"])
        self.labels = sorted(int(k) for k in doc["voxels"])
        self.surfaces = {}  # frozenset({a, b}) -> distance function
        seeds = np.array(doc["seeds"]) if "seeds" in doc else None
        for item in doc["interfaces"]:
            s = item["surface"]
            key = frozenset(item["materials"])
            if s["type"] == "sphere":
                c, r = np.array(s["center"]), s["radius"]
                self.surfaces[key] = lambda p, c=c, r=r: np.abs(np.linalg.norm(p - c, axis=1) - r)
            elif s["type"] == "cylinder_z":
                c, r = np.array(s["center"]), s["radius"]
                self.surfaces[key] = (
                    lambda p, c=c, r=r: np.abs(np.linalg.norm(p[:, :2] - c, axis=1) - r))
            elif s["type"] == "voronoi_face":
                face = voronoi_face(seeds, *s["seeds"], self.lo, self.hi)
                if face is not None:
                    self.surfaces[key] = lambda p, f=face: polygon_distance(p, f)
            else:
                sys.exit("unknown interface surface type %r" % s["type"])

    def own_boundary(self, p, a):
        """Distance to the boundary of material a: its interfaces, and the box if it reaches it."""
        d = [f(p) for key, f in self.surfaces.items() if a in key]
        if a in self.doc.get("on_box", []):
            d.append(box_distance(p, self.lo, self.hi))
        return np.min(d, axis=0) if d else np.full(len(p), np.inf)

    def pair(self, p, a, b):
        f = self.surfaces.get(frozenset((a, b)))
        if f is not None:
            return f(p)
        return np.maximum(self.own_boundary(p, a), self.own_boundary(p, b))

    def exterior(self, p, meshed):
        d = [f(p) for key, f in self.surfaces.items() if len(key & meshed) == 1]
        if any(a in meshed for a in self.doc.get("on_box", [])):
            d.append(box_distance(p, self.lo, self.hi))
        return np.min(d, axis=0) if d else np.full(len(p), np.inf)


def stats(values):
    values = np.asarray(values, dtype=float)
    if len(values) == 0:
        return {"nodes": 0, "mean": None, "max": None}
    return {"nodes": int(len(values)), "mean": round(float(values.mean()), 5),
            "max": round(float(values.max()), 5)}


def measure(mesh_path, phantom_path, scale=1.0, translate=(0.0, 0.0, 0.0)):
    with open(phantom_path) as f:
        doc = json.load(f)
    ph = Phantom(doc)
    xyz, hexes, labels = read_mesh(mesh_path)
    xyz = (xyz - np.array(translate)) / scale
    used = np.unique(hexes)
    out = {"mesh": os.path.basename(mesh_path), "phantom": doc["name"], "hexes": int(len(hexes)),
           "nodes": int(len(used))}

    vol = volumes(xyz, hexes)
    blocks, worst = {}, 0.0
    for label in np.unique(labels):
        sel = labels == label
        b = {"hexes": int(sel.sum()), "volume": round(float(vol[sel].sum()), 4)}
        voxels = doc["voxels"].get(str(int(label)))
        if voxels is None:
            b["voxels"] = None  # a label the phantom does not have
        else:
            b["voxels"] = voxels
            b["volume_error_pct"] = round(100.0 * (b["volume"] / voxels - 1.0), 4)
            worst = max(worst, abs(b["volume_error_pct"]))
        exact = doc.get("volumes", {}).get(str(int(label)))
        if exact is not None:
            b["exact_volume"] = round(exact, 4)
            b["exact_error_pct"] = round(100.0 * (b["volume"] / exact - 1.0), 4)
        blocks[str(int(label))] = b
    out["blocks"] = blocks
    out["volume_error_max_pct"] = round(worst, 4)

    js = scaled_jacobians(xyz, hexes)
    out["min_js"] = round(float(js.min()), 5)
    out["mean_js"] = round(float(js.mean()), 5)
    out["inverted"] = int((js <= 0).sum())

    # The blocks of each node, as a bit mask over the labels present (at most 63 of them).
    present = [int(x) for x in np.unique(labels)]
    if len(present) > 63:
        sys.exit("%s: more than 63 blocks" % mesh_path)
    bit = {a: np.int64(1) << i for i, a in enumerate(present)}
    masks = np.zeros(len(xyz), dtype=np.int64)
    for a in present:
        np.bitwise_or.at(masks, hexes[labels == a].ravel(), bit[a])
    if doc.get("kind") == "real":  # a real segmentation: no exact interfaces to measure against
        out["interface"] = out["exterior"] = stats([])
        out["distance_mean"] = out["distance_max"] = None
        return out
    interface = []
    for m in np.unique(masks):
        members = [a for a in present if m & bit[a]]
        if len(members) < 2:
            continue
        p = xyz[masks == m]
        interface.append(np.max([ph.pair(p, a, b) for a, b in itertools.combinations(members, 2)],
                                axis=0))
    interface = np.concatenate(interface) if interface else np.zeros(0)

    on_boundary = boundary_nodes(hexes, len(xyz))
    tol = 1e-6 * np.linalg.norm(ph.hi - ph.lo)
    on_box = ((np.abs(xyz - ph.lo) <= tol) | (np.abs(xyz - ph.hi) <= tol)).any(axis=1)
    p = xyz[on_boundary & ~on_box]
    exterior = ph.exterior(p, set(present)) if len(p) else np.zeros(0)

    out["interface"] = stats(interface)
    out["exterior"] = stats(exterior)
    both = np.concatenate([interface, exterior])
    out["distance_mean"] = stats(both)["mean"]
    out["distance_max"] = stats(both)["max"]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("mesh")
    ap.add_argument("phantom", help="the phantom's .json (bench/images/phantoms.py)")
    ap.add_argument("--name", help="a tool name to put in the JSON line")
    ap.add_argument("--scale", type=float, default=1.0)
    ap.add_argument("--translate", type=float, nargs=3, default=(0.0, 0.0, 0.0))
    a = ap.parse_args()
    out = measure(a.mesh, a.phantom, a.scale, a.translate)
    if a.name:
        out = {"tool": a.name, **out}
    print(json.dumps(out))


if __name__ == "__main__":
    main()
