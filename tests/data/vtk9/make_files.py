#!/usr/bin/python3
"""Writes tests/data/vtk9/: a real Mesquite mesh (hex_5_tangled.vtk, LGPL-2.1, see
../mesquite/README.md) through VTK 9's own writer (Debian's python3-vtk9) in the encodings
ParaView uses -- appended raw, appended base64, inline base64; zlib or none; UInt32 or UInt64
headers -- and VTK's verdict metrics of pave2.e.vtk (vtkMeshQuality: scaled Jacobian, edge
ratio, skew, volume) to check hexsmooth's against. Run with /usr/bin/python3; outputs committed."""
import os
import vtk

here = os.path.dirname(os.path.abspath(__file__))
mesquite = os.path.join(here, "..", "mesquite")


def read(name):
    r = vtk.vtkUnstructuredGridReader()
    r.SetFileName(os.path.join(mesquite, name))
    r.ReadAllScalarsOn()
    r.Update()
    return r.GetOutput()


grid = read("hex_5_tangled.vtk")
for name, mode, header64, zlib in [
    ("appended-raw-zlib", "appended-raw", False, True),
    ("appended-raw", "appended-raw", True, False),
    ("appended-base64", "appended-base64", False, False),
    ("appended-base64-zlib", "appended-base64", True, True),
    ("inline-base64", "binary", True, False),
    ("inline-base64-zlib", "binary", False, True),
]:
    w = vtk.vtkXMLUnstructuredGridWriter()
    w.SetInputData(grid)
    w.SetFileName(os.path.join(here, f"hex_5_tangled-{name}.vtu"))
    if mode == "binary":
        w.SetDataModeToBinary()
    else:
        w.SetDataModeToAppended()
        w.SetEncodeAppendedData(mode == "appended-base64")
    if header64:
        w.SetHeaderTypeToUInt64()
    if zlib:
        w.SetCompressorTypeToZLib()
    else:
        w.SetCompressorTypeToNone()
    w.Write()

pave = read("pave2.e.vtk")
measures = [("scaled_jacobian", "SetHexQualityMeasureToScaledJacobian"),
            ("edge_ratio", "SetHexQualityMeasureToEdgeRatio"),
            ("skew", "SetHexQualityMeasureToSkew"),
            ("volume", "SetHexQualityMeasureToVolume")]
columns = []
for label, setter in measures:
    q = vtk.vtkMeshQuality()
    q.SetInputData(pave)
    getattr(q, setter)()
    q.Update()
    a = q.GetOutput().GetCellData().GetArray("Quality")
    columns.append([a.GetValue(i) for i in range(a.GetNumberOfTuples())])
with open(os.path.join(here, "pave2-verdict-metrics.csv"), "w") as f:
    f.write("cell," + ",".join(m for m, _ in measures) + "\n")
    for i in range(len(columns[0])):
        f.write(str(i) + "," + ",".join(repr(c[i]) for c in columns) + "\n")
