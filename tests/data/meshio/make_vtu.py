#!/usr/bin/python3
"""Writes tests/data/meshio/*.vtu: a real Mesquite mesh (hex_5_tangled.vtk, LGPL-2.1, see
../mesquite/README.md) written by meshio 5 (Debian's python3-meshio), another tool's VTU writer,
in each of its encodings. Run with Debian's /usr/bin/python3; the files are committed."""
import os
import meshio

here = os.path.dirname(os.path.abspath(__file__))
src = meshio.read(os.path.join(here, "..", "mesquite", "hex_5_tangled.vtk"))
mesh = meshio.Mesh(src.points, [("hexahedron", src.cells_dict["hexahedron"])],
                   point_data={"fixed": src.point_data["fixed"].astype("int32")})
for name, kw in [("ascii", dict(binary=False)),
                 ("binary-raw", dict(binary=True, compression=None)),
                 ("binary-zlib", dict(binary=True, compression="zlib"))]:
    meshio.write(os.path.join(here, f"hex_5_tangled-{name}.vtu"), mesh, file_format="vtu", **kw)
