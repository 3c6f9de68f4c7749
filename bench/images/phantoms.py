#!/usr/bin/python3
"""Labelled-image phantoms with exact analytic interfaces, for `hexsmooth mesh IMAGE.npy`.

    /usr/bin/python3 bench/images/phantoms.py [-o DIR] [--sizes 30 50 100] [--kinds ...]

writes DIR/KIND_N.npy (uint8, C order, indexed [x][y][z]) and DIR/KIND_N.json beside it for each
kind and size N (numpy only). Voxel size 1: voxel (i, j, k) spans [i, i+1] x [j, j+1] x [k, k+1],
and its label is the material at its centre (i + 1/2, j + 1/2, k + 1/2).

  nested_spheres_N  label 0 (void) outside, 1 in the sphere of radius 0.42 N about the box centre,
                    2 in the concentric sphere of radius 0.22 N
  ball_rod_N        label 1 fills the box, 2 a ball of radius 0.2 N centred at (0.35, 0.5, 0.5) N,
                    3 a rod: the cylinder of radius 0.12 N along z through (0.7, 0.5) N, full height
  voronoi_N         12 grains, label 1 + the index of the nearest seed (seeds from
                    numpy.random.default_rng(0), uniform in the unit cube, times N): every
                    interface is part of a bisector plane, the whole box filled

The JSON gives the exact geometry (what each material is, each pairwise interface as a surface, the
labels that reach the box's faces), the voxel count of every label and the exact volume of every
material within the box (but the Voronoi grains'); bench/images/measure.py reads it.
"""
import argparse
import json
import math
import os

import numpy as np

GRAINS = 12
VORONOI_SEED = 0  # of seeds 0-15, one with no near-degenerate Voronoi vertex (see voronoi())


def centres(n):
    """The voxel centres along one axis."""
    return np.arange(n, dtype=np.float64) + 0.5


def grid(n):
    """x, y, z of every voxel centre, each an (n, n, n) array indexed [x][y][z]."""
    c = centres(n)
    return np.meshgrid(c, c, c, indexing="ij")


def sphere_ball_volume(r):
    return 4.0 / 3.0 * math.pi * r ** 3


def nested_spheres(n):
    c = [n / 2.0] * 3
    r1, r2 = 0.42 * n, 0.22 * n
    x, y, z = grid(n)
    d2 = (x - c[0]) ** 2 + (y - c[1]) ** 2 + (z - c[2]) ** 2
    labels = np.zeros((n, n, n), dtype=np.uint8)
    labels[d2 < r1 * r1] = 1
    labels[d2 < r2 * r2] = 2
    outer = {"type": "sphere", "center": c, "radius": r1}
    inner = {"type": "sphere", "center": c, "radius": r2}
    geometry = {
        "materials": {
            "0": "void: outside the outer sphere",
            "1": "inside the outer sphere, outside the inner one",
            "2": "inside the inner sphere",
        },
        "interfaces": [{"materials": [0, 1], "surface": outer},
                       {"materials": [1, 2], "surface": inner}],
        "volumes": {"0": n ** 3 - sphere_ball_volume(r1),
                    "1": sphere_ball_volume(r1) - sphere_ball_volume(r2),
                    "2": sphere_ball_volume(r2)},
    }
    return labels, geometry


def ball_rod(n):
    ball_c, ball_r = [0.35 * n, 0.5 * n, 0.5 * n], 0.2 * n
    rod_c, rod_r = [0.7 * n, 0.5 * n], 0.12 * n
    x, y, z = grid(n)
    labels = np.ones((n, n, n), dtype=np.uint8)
    labels[(x - ball_c[0]) ** 2 + (y - ball_c[1]) ** 2 + (z - ball_c[2]) ** 2 < ball_r ** 2] = 2
    labels[(x - rod_c[0]) ** 2 + (y - rod_c[1]) ** 2 < rod_r ** 2] = 3
    ball = {"type": "sphere", "center": ball_c, "radius": ball_r}
    rod = {"type": "cylinder_z", "center": rod_c, "radius": rod_r}
    assert ball_c[0] + ball_r < rod_c[0] - rod_r, "the ball and the rod must not touch"
    geometry = {
        "materials": {
            "1": "the box, outside the ball and the rod",
            "2": "inside the ball",
            "3": "inside the rod (the ball and rod do not touch)",
        },
        "interfaces": [{"materials": [1, 2], "surface": ball},
                       {"materials": [1, 3], "surface": rod}],
        "volumes": {"1": n ** 3 - sphere_ball_volume(ball_r) - math.pi * rod_r ** 2 * n,
                    "2": sphere_ball_volume(ball_r),
                    "3": math.pi * rod_r ** 2 * n},
    }
    return labels, geometry


def voronoi_seeds(n):
    return np.random.default_rng(VORONOI_SEED).uniform(0.0, 1.0, size=(GRAINS, 3)) * n


def voronoi(n):
    """Seed 0: the voxel mesh's interface nodes lie within 1.6 voxels of their exact faces at N =
    30, 50 and 100. The first choice, 2024, had two grains whose cells come within a fraction of
    a voxel of each other along a thin wedge of two others: they touched in the voxels 4, 7 and
    10 voxels (N = 30, 50, 100) from their exact face, a maximum that says nothing of a mesher."""
    seeds = voronoi_seeds(n)
    x, y, z = grid(n)
    best = np.full((n, n, n), np.inf)
    labels = np.zeros((n, n, n), dtype=np.uint8)
    for g, s in enumerate(seeds):  # ties go to the lower index, as argmin would
        d2 = (x - s[0]) ** 2 + (y - s[1]) ** 2 + (z - s[2]) ** 2
        nearer = d2 < best
        best[nearer] = d2[nearer]
        labels[nearer] = 1 + g
    geometry = {
        "materials": {str(1 + g): "grain %d: nearer seed %d than any other" % (1 + g, g)
                      for g in range(GRAINS)},
        # Grain a meets grain b on the part of their bisector plane that is nearer a and b than
        # any other seed (a face of the Voronoi diagram, clipped to the box); measure.py builds it.
        "interfaces": [{"materials": [1 + a, 1 + b],
                        "surface": {"type": "voronoi_face", "seeds": [a, b]}}
                       for a in range(GRAINS) for b in range(a + 1, GRAINS)],
        "seeds": seeds.tolist(),
        "rng": "numpy.random.default_rng(%d).uniform(0, 1, size=(%d, 3)) * N" % (VORONOI_SEED,
                                                                               GRAINS),
        "volumes": None,  # no closed form; the voxel counts converge to it
    }
    return labels, geometry


KINDS = {"nested_spheres": nested_spheres, "ball_rod": ball_rod, "voronoi": voronoi}


def write(kind, n, out_dir):
    labels, geometry = KINDS[kind](n)
    name = "%s_%d" % (kind, n)
    values, counts = np.unique(labels, return_counts=True)
    doc = {
        "name": name,
        "kind": kind,
        "n": n,
        "shape": [n, n, n],
        "dtype": "uint8",
        "convention": "array indexed [x][y][z]; voxel (i, j, k) spans [i, i+1] x [j, j+1] x "
                      "[k, k+1] (voxel size 1, the box [0, N]^3); its label is the material at "
                      "its centre",
        "box": [[0, 0, 0], [n, n, n]],
        "voxels": {str(int(v)): int(c) for v, c in zip(values, counts)},
        "on_box": sorted(int(v) for v in np.unique(np.concatenate(
            [labels[[0, -1], :, :].ravel(), labels[:, [0, -1], :].ravel(),
             labels[:, :, [0, -1]].ravel()]))),  # the labels with a voxel on the box's faces
    }
    doc.update(geometry)
    if doc["volumes"] is None:
        del doc["volumes"]
    np.save(os.path.join(out_dir, name + ".npy"), labels)
    with open(os.path.join(out_dir, name + ".json"), "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    return name


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("-o", "--out", default=".", help="folder for the .npy and .json files")
    ap.add_argument("--sizes", type=int, nargs="+", default=[30], help="N (default 30)")
    ap.add_argument("--kinds", nargs="+", default=list(KINDS), choices=list(KINDS))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    for n in a.sizes:
        for kind in a.kinds:
            print(os.path.join(a.out, write(kind, n, a.out) + ".npy"))


if __name__ == "__main__":
    main()
