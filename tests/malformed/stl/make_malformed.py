#!/usr/bin/env python3
"""Writes the malformed STL files of this folder (python3 make_malformed.py). Each is small and
broken in one way; tests/geometry/stl_reader_test.cpp lists what the reader must say about each,
and tests/cli/malformed_inputs_test.cpp runs them through the CLI (exit 2, one line)."""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
TRIANGLES = [((0, 0, 0), (1, 0, 0), (0, 1, 0)), ((0, 0, 0), (0, 1, 0), (0, 0, 1)),
             ((0, 0, 0), (0, 0, 1), (1, 0, 0)), ((1, 0, 0), (0, 0, 1), (0, 1, 0))]


def binary(tris, header=b"hexsmooth malformed", count=None):
    out = header.ljust(80, b" ") + struct.pack("<I", len(tris) if count is None else count)
    for t in tris:
        out += struct.pack("<3f", 0, 0, 0)
        for v in t:
            out += struct.pack("<3f", *v)
        out += b"\0\0"
    return out


def ascii(tris):
    lines = ["solid malformed"]
    for t in tris:
        lines += ["facet normal 0 0 0", "outer loop"]
        lines += ["vertex %s %s %s" % v for v in t]
        lines += ["endloop", "endfacet"]
    return ("\n".join(lines + ["endsolid malformed"]) + "\n").encode()


def write(name, data):
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


nan_tris = [TRIANGLES[0], ((0, 0, 0), (0, float("nan"), 0), (0, 0, 1))] + TRIANGLES[2:]
write("truncated-binary.stl", binary(TRIANGLES)[:-20])
write("truncated-ascii.stl", ascii(TRIANGLES)[:150])
write("nan-vertex-binary.stl", binary(nan_tris))
write("nan-vertex-ascii.stl", ascii([((0, 0, 0), (1, 0, 0), ("nan", 1, 0))]))
write("zero-triangles-binary.stl", binary([]))
write("zero-triangles-ascii.stl", b"solid empty\r\nendsolid empty\r\n")
write("count-4-billion.stl", binary(TRIANGLES[:1], count=0xFFFFFFFF))
write("not-an-stl.stl", b"ply\nformat ascii 1.0\nelement vertex 3\n" + b"0 0 0\n" * 30)
write("solid-header-truncated-binary.stl", binary(TRIANGLES, header=b"solid cad export")[:-7])
