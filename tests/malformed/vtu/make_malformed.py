#!/usr/bin/env python3
"""Writes the malformed .vtu inputs beside this script (each with NAME.vtu.expect, a substring
of the one-line error): hand-made defects of the VTK XML files in tests/data (VTK 9's and
hexsmooth's own). Run from anywhere; the outputs are committed."""
import base64, os, struct, zlib

here = os.path.dirname(os.path.abspath(__file__))
data = os.path.join(here, "..", "..", "data")
raw_zlib = open(os.path.join(data, "vtk9", "hex_5_tangled-appended-raw-zlib.vtu"), "rb").read()
inline = open(os.path.join(data, "vtk9", "hex_5_tangled-inline-base64.vtu"), "rb").read()

CUBE = """<VTKFile type="UnstructuredGrid" byte_order="LittleEndian"{attrs}>
<UnstructuredGrid><Piece NumberOfPoints="{np}" NumberOfCells="1">
<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">
{points}
</DataArray></Points>
<Cells><DataArray type="Int64" Name="connectivity" format="{cfmt}">{conn}</DataArray>
<DataArray type="Int64" Name="offsets" format="ascii">{off}</DataArray>
<DataArray type="UInt8" Name="types" format="ascii">{types}</DataArray>
</Cells></Piece></UnstructuredGrid></VTKFile>
"""
POINTS = "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1"


def cube(**kw):
    v = dict(attrs="", np="8", points=POINTS, cfmt="ascii", conn="0 1 2 3 4 5 6 7", off="8",
             types="12")
    v.update(kw)
    return CUBE.format(**v).encode()


def b64(header, payload):
    return (base64.b64encode(header) + base64.b64encode(payload)).decode()


cases = {
    "empty": (b"", ":1: malformed XML"),
    "not-xml": (b"\x00\x01\x02binary junk\xff", ":1: malformed XML"),
    "html": (b"<html><body>hi</body></html>", "not a VTK XML file"),
    "polydata": (b'<VTKFile type="PolyData"></VTKFile>', "only UnstructuredGrid"),
    "no-piece": (b'<VTKFile type="UnstructuredGrid"><UnstructuredGrid/></VTKFile>',
                 "no UnstructuredGrid/Piece"),
    "unclosed": (cube()[:-40], "malformed XML"),
    "points-count-word": (cube(np="eight"), "NumberOfPoints 'eight' is not a count"),
    "points-count-huge": (cube(np="18446744073709551615"), "more than the file can hold"),
    "points-count-negative": (cube(np="-8"), "NumberOfPoints '-8' is not a count"),
    "too-few-points": (cube(points="0 0 0 1 0 0"), "cannot fit"),
    "nan-point": (cube(points=POINTS.replace("1 1 1", "nan 1 1")), "non-finite coordinate"),
    "point-not-number": (cube(points=POINTS.replace("1 1 1", "1 x 1")), "is not a number: 'x'"),
    "tetra": (cube(conn="0 1 2 3", off="4", types="10"), "(tetra, 4 nodes)"),
    "node-out-of-range": (cube(conn="0 1 2 3 4 5 6 8"), "refers to node 8"),
    "node-negative": (cube(conn="0 1 2 3 4 5 6 -1"), "refers to node -1"),
    "node-fraction": (cube(conn="0 1 2 3 4 5 6 6.5"), "is not an integer"),
    "offset-beyond": (cube(off="800"), "is not 8 per cell"),
    "extra-values": (cube(conn="0 1 2 3 4 5 6 7 0"), "more than 8 values"),
    "unknown-type": (cube(conn="0 1 2 3 4 5 6 7").replace(b'Int64" Name="connectivity"',
                                                          b'Int65" Name="connectivity"'),
                     "DataArray type 'Int65' is unknown"),
    "unknown-format": (cube(cfmt="hex"), "DataArray format 'hex' is unknown"),
    "lz4": (cube(attrs=' compressor="vtkLZ4DataCompressor"'), "'vtkLZ4DataCompressor' is not supported"),
    "header-uint16": (cube(attrs=' header_type="UInt16"'), "neither UInt32 nor UInt64"),
    "byte-order": (cube(attrs=' byte_order="Middle"').replace(b' byte_order="LittleEndian"', b""),
                   "neither LittleEndian nor BigEndian"),
    "binary-claims-2GB": (cube(cfmt="binary", conn=b64(struct.pack("<I", 2**31), b"\0" * 8)),
                          "holds 2147483648 bytes, expected 64"),
    "binary-cut": (cube(cfmt="binary", conn=b64(struct.pack("<I", 64), b"\0" * 16)),
                   "binary data ends early"),
    "binary-bad-base64": (cube(cfmt="binary", conn="QAAAAA==" + "!" * 88), "invalid base64"),
    "zlib-bomb-header": (cube(attrs=' compressor="vtkZLibDataCompressor"', cfmt="binary",
                              conn=b64(struct.pack("<4I", 1, 1 << 30, 1 << 30, 20),
                                       zlib.compress(b"\0" * 64))),
                         "holds 1073741824 bytes, expected 64"),
    "zlib-garbage": (cube(attrs=' compressor="vtkZLibDataCompressor"', cfmt="binary",
                          conn=b64(struct.pack("<4I", 1, 64, 64, 12), b"not zlib at all")),
                     "does not inflate"),
    "appended-no-data": (inline.replace(b'format="binary"', b'format="appended" offset="0"', 1),
                         "format appended but no AppendedData"),
    "appended-offset-past-end": (raw_zlib.replace(b'offset="36"', b'offset="99999"', 1),
                                 "appended offset lies past the end"),
    "appended-truncated": (raw_zlib[: len(raw_zlib) // 2], "compressed block"),
    "appended-no-marker": (raw_zlib[: raw_zlib.index(b"<AppendedData")] +
                           b'<AppendedData encoding="raw">', "without its '_' marker"),
    "two-pieces": (cube().replace(b"</Piece>", b"</Piece><Piece/>"), "more than one Piece"),
}
for name, (content, expect) in cases.items():
    with open(os.path.join(here, name + ".vtu"), "wb") as f:
        f.write(content if isinstance(content, bytes) else content.encode())
    with open(os.path.join(here, name + ".vtu.expect"), "w") as f:
        f.write(expect + "\n")
