"""Reads per-rank Exodus pieces with netCDF4 (not with hexsmooth) and checks their Nemesis data:
every piece names the same rank count, elements are owned once and cover the global count, and
every node communication map is matched by the neighbour's map over the same global ids.
Usage: /usr/bin/python3 check_nemesis.py PIECE...   (exit 0 when consistent)"""
import sys

import netCDF4


def main(paths):
    ranks = len(paths)
    elems, shared, global_elems = set(), {}, None
    for rank, path in enumerate(paths):
        d = netCDF4.Dataset(path)
        if d.dimensions["num_processors"].size != ranks:
            sys.exit(f"{path}: num_processors {d.dimensions['num_processors'].size} != {ranks}")
        def ids(name):  # an empty piece (a rank that owns no hex) has no maps
            return d.variables[name][:].tolist() if name in d.variables else []

        node_ids, elem_ids = ids("node_num_map"), ids("elem_num_map")
        if elems & set(elem_ids):
            sys.exit(f"{path}: an element is in two pieces")
        elems |= set(elem_ids)
        if "el_blk_cnt_global" in d.variables:
            global_elems = int(d.variables["el_blk_cnt_global"][:].sum())  # over the blocks
        internal, border = len(ids("elem_mapi")), len(ids("elem_mapb"))
        if internal + border != len(elem_ids):
            sys.exit(f"{path}: internal + border elements != elements")
        if "n_comm_ids" in d.variables:
            nids = d.variables["n_comm_nids"][:].tolist()
            procs = d.variables["n_comm_proc"][:].tolist()
            for n, p in zip(nids, procs):
                shared.setdefault((rank, p), set()).add(node_ids[n - 1])
        d.close()
    if len(elems) != global_elems:
        sys.exit(f"pieces hold {len(elems)} elements, the mesh has {global_elems}")
    for (a, b), gids in shared.items():
        if shared.get((b, a)) != gids:
            sys.exit(f"ranks {a} and {b}: communication maps do not match")
    if ranks > 1 and not shared:
        sys.exit("no communication maps")
    print(f"{ranks} pieces, {global_elems} elements, {len(shared)} communication maps: consistent")


main(sys.argv[1:])
