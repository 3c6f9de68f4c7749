#!/usr/bin/python3
"""Writes the malformed Exodus II files of this folder, and the valid tests/data/hex8-three-blocks.exo.

Each NAME.exo here is a small mesh (a 3x2x2 grid of hexes, 36 nodes) broken in one way; NAME.exo.expect
holds a substring of the one-line error that `hexsmooth quality NAME.exo` must print (exit 2).
Run with Debian's python3 (python3-netcdf4, python3-numpy): /usr/bin/python3 make_malformed.py
"""
import os

import netCDF4
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "..", "data")
CLASSIC = "NETCDF3_64BIT_OFFSET"  # what Exodus 6 writes by default
NETCDF4 = "NETCDF4"  # what automesh (Rust netcdf crate) writes


def grid(nx=3, ny=2, nz=2):
    """Coordinates (n x 3) and 1-based Exodus hex connectivity (e x 8) of a unit-spaced grid."""
    node = lambda i, j, k: (k * (ny + 1) + j) * (nx + 1) + i + 1
    coords = [(i, j, k) for k in range(nz + 1) for j in range(ny + 1) for i in range(nx + 1)]
    conn = []
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                conn.append([node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k), node(i, j + 1, k),
                             node(i, j, k + 1), node(i + 1, j, k + 1), node(i + 1, j + 1, k + 1),
                             node(i, j + 1, k + 1)])
    return np.array(coords, dtype=float), np.array(conn, dtype=np.int32)


def names_var(ds, var, dim, names):
    v = ds.createVariable(var, "S1", (dim, "len_name"))
    for i, n in enumerate(names):
        width = len(ds.dimensions["len_name"])
        v[i, :] = netCDF4.stringtochar(np.array([n.ljust(width, "\0")], dtype="S%d" % width))[0]


def write(path, coords=None, blocks=None, node_sets=(), side_sets=(), node_map=None, elem_map=None,
          fmt=CLASSIC, num_dim=3, num_elem=None, num_nodes=None, write_coords=True,
          id_type="i4", maps=True, records=True, name_length=81, coord_count=None,
          connectivity=True):
    """An Exodus II file as libexodus 6 lays it out. blocks: [(id, type, conn)];
    node_sets: [(id, name, nodes)]; side_sets: [(id, name, elems, sides)]."""
    if coords is None or blocks is None:
        c, conn = grid()
        coords = c if coords is None else coords
        blocks = [(1, "HEX8", conn)] if blocks is None else blocks
    ds = netCDF4.Dataset(path, "w", format=fmt)
    ds.setncattr("api_version", np.float32(6.02))
    ds.setncattr("version", np.float32(6.02))
    ds.setncattr("floating_point_word_size", np.int32(8))
    ds.setncattr("file_size", np.int32(1))
    ds.setncattr("maximum_name_length", np.int32(32))
    ds.setncattr("title", "hexsmooth malformed test input")
    for d, n in (("len_string", 33), ("len_line", 81), ("four", 4), ("len_name", name_length)):
        ds.createDimension(d, n)
    ds.createDimension("time_step", None)
    ds.createDimension("num_dim", num_dim)
    nn = len(coords) if num_nodes is None else num_nodes
    ne = sum(len(b[2]) for b in blocks) if num_elem is None else num_elem
    if nn:
        ds.createDimension("num_nodes", nn)
    if ne:
        ds.createDimension("num_elem", ne)
    if records:  # without it (as automesh writes), no variable starts at the end of the file
        ds.createVariable("time_whole", "f8", ("time_step",))
    if blocks:  # a dimension of length 0 would be the (second) unlimited one
        ds.createDimension("num_el_blk", len(blocks))
        ds.createVariable("eb_status", "i4", ("num_el_blk",))[:] = 1
        prop = ds.createVariable("eb_prop1", id_type, ("num_el_blk",))
        prop.setncattr("name", "ID")
        prop[:] = [b[0] for b in blocks]
        names_var(ds, "eb_names", "num_el_blk", ["block%d" % b[0] for b in blocks])
    if nn:
        coord_dim = "num_nodes"
        if coord_count is not None:  # coordinates on a dimension of their own, shorter
            coord_dim = "num_coords"
            ds.createDimension(coord_dim, coord_count)
        for axis, name in enumerate("xyz"):
            v = ds.createVariable("coord" + name, "f8", (coord_dim,))
            if write_coords:
                v[:] = coords[: len(ds.dimensions[coord_dim]), axis]
    names_var(ds, "coor_names", "num_dim", ["x", "y", "z"][:num_dim])
    for b, (bid, etype, conn) in enumerate(blocks, start=1):
        ds.createDimension("num_el_in_blk%d" % b, len(conn) if not isinstance(conn, int) else conn)
        per = conn.shape[1] if not isinstance(conn, int) else 8
        ds.createDimension("num_nod_per_el%d" % b, per)
        if not connectivity:
            continue
        v = ds.createVariable("connect%d" % b, id_type, ("num_el_in_blk%d" % b, "num_nod_per_el%d" % b))
        v.setncattr("elem_type", etype)
        if not isinstance(conn, int):
            v[:] = conn
    if maps and nn:
        ds.createVariable("node_num_map", "i4", ("num_nodes",))[:] = (
            np.arange(1, nn + 1) if node_map is None else node_map)
    if maps and ne:
        ds.createVariable("elem_num_map", "i4", ("num_elem",))[:] = (
            np.arange(1, ne + 1) if elem_map is None else elem_map)
    for kind, sets in (("ns", node_sets), ("ss", side_sets)):
        if not sets:
            continue
        ds.createDimension("num_%s_sets" % ("node" if kind == "ns" else "side"), len(sets))
        dim = "num_%s_sets" % ("node" if kind == "ns" else "side")
        ds.createVariable(kind + "_status", "i4", (dim,))[:] = 1
        prop = ds.createVariable(kind + "_prop1", "i4", (dim,))
        prop.setncattr("name", "ID")
        prop[:] = [s[0] for s in sets]
        names_var(ds, kind + "_names", dim, [s[1] for s in sets])
        for i, s in enumerate(sets, start=1):
            if kind == "ns":
                count = len(s[2]) if not isinstance(s[2], int) else s[2]
                ds.createDimension("num_nod_ns%d" % i, count)
                v = ds.createVariable("node_ns%d" % i, "i4", ("num_nod_ns%d" % i,))
                if not isinstance(s[2], int):
                    v[:] = s[2]
            else:
                ds.createDimension("num_side_ss%d" % i, len(s[2]))
                ds.createVariable("elem_ss%d" % i, "i4", ("num_side_ss%d" % i,))[:] = s[2]
                ds.createVariable("side_ss%d" % i, "i4", ("num_side_ss%d" % i,))[:] = s[3]
    ds.close()


def cut(path, fraction):
    with open(path, "rb") as f:
        data = f.read()
    with open(path, "wb") as f:
        f.write(data[: int(len(data) * fraction)])


def patch_dimension(path, name, length):
    """Sets a dimension's length in a classic file's header bytes (netCDF cannot change one)."""
    with open(path, "rb") as f:
        data = bytearray(f.read())
    key = len(name).to_bytes(4, "big") + name.encode() + b"\0" * ((4 - len(name) % 4) % 4)
    at = data.index(key) + len(key)
    data[at:at + 4] = length.to_bytes(4, "big")
    with open(path, "wb") as f:
        f.write(data)


def main():
    coords, conn = grid()
    nn, ne = len(coords), len(conn)
    bottom = [n for n in range(1, nn + 1) if coords[n - 1, 2] == 0]
    cases = {}  # name -> expected substring of the error

    def case(name, expect, **kw):
        write(os.path.join(HERE, name + ".exo"), **kw)
        cases[name] = expect

    # Sets whose entries name nodes, elements or sides that do not exist.
    case("fixed-set-node-out-of-range", "node set 'fixed' (id 2) entry 3 is node 37",
         node_sets=[(1, "bottom", bottom), (2, "fixed", [1, 2, nn + 1])])
    case("fixed-set-node-far-out", "node set 'fixed' (id 1) entry 1 is node 1073741824",
         node_sets=[(1, "fixed", [1 << 30])])
    case("node-set-node-zero", "node set 'bottom' (id 7) entry 1 is node 0",
         node_sets=[(7, "bottom", [0] + bottom)])
    case("node-set-node-negative", "entry 2 is node -5", node_sets=[(3, "bottom", [1, -5])])
    case("side-set-element-out-of-range", "side set 'base' (id 1) entry 2 is element 13",
         side_sets=[(1, "base", [1, ne + 1], [5, 5])])
    case("side-set-side-seven", "side set 'base' (id 4) entry 1 has side 7",
         side_sets=[(4, "base", [1], [7])])
    case("side-set-side-zero", "has side 0", side_sets=[(4, "base", [1, 2], [5, 0])])
    # Connectivity, coordinates, id maps.
    bad = conn.copy()
    bad[4, 6] = nn + 1
    case("connectivity-out-of-range", "element block 10, element 5 refers to node 37",
         blocks=[(10, "HEX8", bad)], coords=coords)
    bad = conn.copy()
    bad[0, 0] = 0
    case("connectivity-node-zero", "refers to node 0", blocks=[(1, "HEX8", bad)], coords=coords)
    c = coords.copy()
    c[4, 1] = np.nan
    case("nan-coordinate", "node 5 has a non-finite y", coords=c, blocks=[(1, "HEX8", conn)])
    c = coords.copy()
    c[35, 0] = np.inf
    case("inf-coordinate", "node 36 has a non-finite x", coords=c, blocks=[(1, "HEX8", conn)])
    ids = np.arange(1, nn + 1)
    ids[9] = 3
    case("duplicate-node-ids", "node id map: id 3 appears more than once", node_map=ids)
    ids = np.arange(1, ne + 1)
    ids[2] = 0
    case("element-id-zero", "element id map entry 3 is id 0", elem_map=ids)
    # Element types and counts.
    case("tetra-block", "element block 1 is TETRA",
         blocks=[(1, "TETRA", conn[:, :4].copy())], coords=coords)
    case("quad-block", "element block 2 is QUAD4",
         blocks=[(1, "HEX8", conn), (2, "QUAD4", conn[:, :4].copy())], coords=coords)
    hex20 = np.concatenate([conn, conn[:, :8], conn[:, :4]], axis=1)
    case("hex20-block", "element block 1 is HEX20", blocks=[(1, "HEX20", hex20)], coords=coords)
    case("hex-with-20-nodes", "element block 1 is HEX with 20 nodes",
         blocks=[(1, "HEX", hex20)], coords=coords)
    case("long-element-type", "element block 1 has an element type name of 42 characters",
         blocks=[(1, "HEXAHEDRON_WITH_A_VERY_LONG_NAME_INDEED_40", conn)], coords=coords)
    case("two-dimensional", "2-dimensional", num_dim=2)
    # Variables with other lengths than their counts: Exodus reads coordinates whole, so a longer
    # one would write past the buffer, a shorter one leave zeros.
    case("coordinates-too-short", "netCDF variable coordx holds 20 values where the counts say 36",
         coord_count=20)
    case("coordinates-too-long", "netCDF variable coordx holds 72 values where the counts say 36",
         coords=np.concatenate([coords, coords]), blocks=[(1, "HEX8", conn)], num_nodes=nn,
         coord_count=2 * nn)
    case("no-connectivity", "ex_get_block failed", connectivity=False)
    case("duplicate-block-ids", "element block id 5 appears more than once",
         blocks=[(5, "HEX8", conn[:6]), (5, "HEX8", conn[6:])], coords=coords)
    case("element-count-mismatch", "the element blocks hold 12 elements; the file says 11",
         num_elem=ne - 1, maps=False)
    case("no-nodes", "no nodes", coords=np.zeros((0, 3)), blocks=[(1, "HEX8", conn)], maps=False)
    case("no-elements", "no elements", blocks=[], coords=coords, maps=False)
    # Counts no file of this size can hold: netCDF-4 variables never written take no bytes.
    case("huge-node-count", "2000000000 nodes", fmt=NETCDF4, num_nodes=2000000000,
         write_coords=False, maps=False, blocks=[(1, "HEX8", conn)], coords=coords)
    case("huge-block-count", "element block 1 holds 1000000000 elements", fmt=NETCDF4,
         blocks=[(1, "HEX8", 1000000000)], coords=coords, num_elem=ne, maps=False)
    case("huge-node-set-count", "node set 'fixed' (id 1) holds 1500000000 entries", fmt=NETCDF4,
         node_sets=[(1, "fixed", 1500000000)])
    # Counts that read as -16 in 32 bits: 2^32 - 16 elements in a netCDF-4 block, and a classic
    # header's dimension set to that (caught by the header check: its variable would not fit).
    case("block-count-wraps-int32", "element block 1 holds 4294967280 elements", fmt=NETCDF4,
         blocks=[(1, "HEX8", 2**32 - 16)], coords=coords, num_elem=ne, maps=False)
    case("negative-looking-count", "netCDF header", node_sets=[(1, "fixed", bottom)])
    patch_dimension(os.path.join(HERE, "negative-looking-count.exo"), "num_nod_ns1", 2**32 - 16)
    # Cut short, or not netCDF at all.
    case("truncated-90-percent", "past the end of the file", node_sets=[(1, "fixed", bottom)],
         side_sets=[(1, "base", [1, 2, 3], [5, 5, 5])])
    cut(os.path.join(HERE, "truncated-90-percent.exo"), 0.9)
    case("truncated-last-bytes", "truncated", node_sets=[(1, "fixed", bottom)], records=False)
    cut(os.path.join(HERE, "truncated-last-bytes.exo"), 0.998)
    case("truncated-in-header", "netCDF header")
    cut(os.path.join(HERE, "truncated-in-header.exo"), 0.05)
    case("truncated-netcdf4", "cannot open as an Exodus II file", fmt=NETCDF4)
    cut(os.path.join(HERE, "truncated-netcdf4.exo"), 0.7)
    with open(os.path.join(HERE, "not-netcdf.exo"), "w") as f:
        f.write("# vtk DataFile Version 3.0\nthis is not an Exodus file\n")
    cases["not-netcdf"] = "cannot open as an Exodus II file"

    for name, expect in cases.items():
        with open(os.path.join(HERE, name + ".exo.expect"), "w") as f:
            f.write(expect + "\n")

    # Valid: three blocks of lower-case hex8, the way automesh writes them (netCDF-4, unsigned
    # connectivity, no sets, no id maps).
    write(os.path.join(DATA, "hex8-three-blocks.exo"), fmt=NETCDF4, id_type="u4", maps=False,
          coords=coords, blocks=[(1, "hex8", conn[:4]), (2, "hex8", conn[4:8]),
                                 (3, "hex8", conn[8:])])


if __name__ == "__main__":
    main()
