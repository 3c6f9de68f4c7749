#!/usr/bin/python3
"""Checks bench/images/measure.py on meshes whose figures are known (numpy, meshio, netCDF4):

    /usr/bin/python3 bench/images/test_measure.py

- single hexes: the unit cube (volume 1, Js 1), a sheared one (Js 1/sqrt(1 + s^2), volume 1), the
  unit cube with corner 6 moved by d (trilinear volume 1 + (dx + dy + dz) / 4), an inside-out one
  (Js -1), one with a zero-length edge (Js -1);
- the voxel mesh of each N=30 phantom in tests/data/images, written as .vtu (cell array
  "material") and as Exodus (one block per label): hex counts and block volumes equal the voxel
  counts, Js 1, both files give the same line, every interface node of the voxel mesh lies within
  sqrt(3)/2 of its interface in the sphere phantoms, within 1.6 of its faces in the Voronoi one;
- two hexes whose shared face lies on the nested spheres' inner sphere: interface distance 0.
Prints "measure.py: all checks pass" or stops at the first failure.
"""
import json
import math
import os
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import measure  # noqa: E402

IMAGES = os.path.join(HERE, "..", "..", "tests", "data", "images")
UNIT = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0],
                 [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], dtype=float)
ONE = np.arange(8)[None, :]


def close(a, b, tol=1e-9, what=""):
    assert abs(a - b) <= tol * max(1.0, abs(b)), "%s: %r, expected %r" % (what, a, b)


def single_hexes():
    close(measure.volumes(UNIT, ONE)[0], 1.0, what="unit cube volume")
    close(measure.scaled_jacobians(UNIT, ONE)[0], 1.0, what="unit cube Js")
    s = 0.75
    sheared = UNIT + np.outer(UNIT[:, 1], [s, 0, 0])
    close(measure.volumes(sheared, ONE)[0], 1.0, what="sheared volume")
    close(measure.scaled_jacobians(sheared, ONE)[0], 1 / math.sqrt(1 + s * s), what="sheared Js")
    d = np.array([0.3, 0.2, 0.1])
    moved = UNIT.copy()
    moved[6] += d
    close(measure.volumes(moved, ONE)[0], 1 + d.sum() / 4, what="trilinear volume")
    inside_out = UNIT[[4, 5, 6, 7, 0, 1, 2, 3]]
    close(measure.scaled_jacobians(inside_out, ONE)[0], -1.0, what="inside-out Js")
    close(measure.volumes(inside_out, ONE)[0], -1.0, what="inside-out volume")
    collapsed = UNIT.copy()
    collapsed[1] = collapsed[0]
    close(measure.scaled_jacobians(collapsed, ONE)[0], -1.0, what="zero-length edge Js")


def voxel_mesh(labels, void=(0,)):
    """Every voxel whose label is not void as a hex, nodes at the integer points."""
    n = labels.shape
    ids = np.arange((n[0] + 1) * (n[1] + 1) * (n[2] + 1)).reshape(n[0] + 1, n[1] + 1, n[2] + 1)
    i, j, k = np.nonzero(~np.isin(labels, void))
    corners = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
    hexes = np.stack([ids[i + a, j + b, k + c] for a, b, c in corners], axis=1)
    x, y, z = np.meshgrid(*[np.arange(m + 1, dtype=float) for m in n], indexing="ij")
    xyz = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
    return xyz, hexes, labels[i, j, k].astype(int)


def write_vtu(path, xyz, hexes, labels):
    import meshio
    meshio.write(path, meshio.Mesh(xyz, [("hexahedron", hexes)], cell_data={"material": [labels]}))


def write_exodus(path, xyz, hexes, labels):
    """The least Exodus II file measure.py reads: coordinates, one HEX8 block per label."""
    import netCDF4
    blocks = sorted(set(labels.tolist()))
    with netCDF4.Dataset(path, "w", format="NETCDF3_64BIT_OFFSET") as d:
        d.createDimension("num_nodes", len(xyz))
        d.createDimension("num_el_blk", len(blocks))
        for axis, name in enumerate(("coordx", "coordy", "coordz")):
            d.createVariable(name, "f8", ("num_nodes",))[:] = xyz[:, axis]
        d.createVariable("eb_prop1", "i4", ("num_el_blk",))[:] = blocks
        for b, label in enumerate(blocks, start=1):
            sel = hexes[labels == label]
            d.createDimension("num_el_in_blk%d" % b, len(sel))
            d.createDimension("num_nod_per_el%d" % b, 8)
            c = d.createVariable("connect%d" % b, "i4", ("num_el_in_blk%d" % b, "num_nod_per_el%d" % b))
            c.elem_type = "HEX8"
            c[:] = sel + 1


def voxel_meshes(tmp):
    for name in ("nested_spheres_30", "ball_rod_30", "voronoi_30"):
        labels = np.load(os.path.join(IMAGES, name + ".npy"))
        phantom = os.path.join(IMAGES, name + ".json")
        doc = json.load(open(phantom))
        mesh = voxel_mesh(labels)
        write_vtu(os.path.join(tmp, name + ".vtu"), *mesh)
        write_exodus(os.path.join(tmp, name + ".exo"), *mesh)
        a = measure.measure(os.path.join(tmp, name + ".vtu"), phantom)
        b = measure.measure(os.path.join(tmp, name + ".exo"), phantom)
        a.pop("mesh"), b.pop("mesh")
        assert a == b, "%s: .vtu and .exo differ:\n%s\n%s" % (name, a, b)
        solid = {k: v for k, v in doc["voxels"].items() if k != "0"}
        assert a["hexes"] == sum(solid.values()), name
        for label, count in solid.items():
            assert a["blocks"][label]["hexes"] == count, (name, label)
            close(a["blocks"][label]["volume"], count, what=name + " volume")
        assert a["min_js"] == 1.0 and a["mean_js"] == 1.0 and a["inverted"] == 0, name
        if name != "voronoi_30":  # a voxel's corner is within sqrt(3)/2 of its centre
            assert a["distance_max"] <= math.sqrt(3) / 2 + 1e-9, (name, a["distance_max"])
        else:  # three or more grains at a node: the largest of the pairwise distances
            assert a["distance_max"] <= 1.6, (name, a["distance_max"])
        assert a["interface"]["nodes"] > 0, name
        assert (a["exterior"]["nodes"] > 0) == (name == "nested_spheres_30"), name
        print("voxel mesh %s: %s" % (name, json.dumps(
            {k: a[k] for k in ("hexes", "interface", "exterior", "volume_error_max_pct")})))


def face_on_the_sphere(tmp):
    phantom = os.path.join(IMAGES, "nested_spheres_30.json")
    doc = json.load(open(phantom))
    r = doc["interfaces"][1]["surface"]["radius"]
    c = np.array(doc["interfaces"][1]["surface"]["center"])
    s = 0.2
    top = [c + r * np.array([u, v, math.sqrt(1 - u * u - v * v)])
           for u, v in ((-s, -s), (s, -s), (s, s), (-s, s))]  # on the inner sphere
    below = [p - np.array([0, 0, 1.0]) for p in top]
    above = [p + np.array([0, 0, 1.0]) for p in top]
    xyz = np.array(below + top + above)
    hexes = np.array([[0, 1, 2, 3, 4, 5, 6, 7], [4, 5, 6, 7, 8, 9, 10, 11]])
    path = os.path.join(tmp, "two.vtu")
    write_vtu(path, xyz, hexes, np.array([2, 1]))
    m = measure.measure(path, phantom)
    assert m["interface"]["nodes"] == 4 and m["interface"]["max"] < 1e-9, m["interface"]
    expected = [abs(np.linalg.norm(p - c) - doc["interfaces"][0]["surface"]["radius"])
                for p in xyz]  # every node is on the outer boundary (the shared face's too)
    assert m["exterior"]["nodes"] == 12, m["exterior"]
    close(m["exterior"]["max"], max(expected), 1e-4, "exterior max")


def main():
    single_hexes()
    with tempfile.TemporaryDirectory() as tmp:
        voxel_meshes(tmp)
        face_on_the_sphere(tmp)
    print("measure.py: all checks pass")


if __name__ == "__main__":
    main()
