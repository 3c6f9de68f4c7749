#!/usr/bin/env python3
"""Writes the malformed legacy VTK files of this folder (ASCII and BINARY, big-endian).

Each NAME.vtk is a one-hex mesh (the unit cube) broken in one way, or a file that is no mesh at all;
NAME.vtk.expect holds a substring of the one-line error that `hexsmooth quality NAME.vtk` must print
(exit 2), mostly ":LINE: " and the words. Line numbers are worked out here from the bytes, as an
editor counts lines (newline bytes inside binary data included). a-directory.vtk and
dangling-link.vtk belong to the driver test and are not written here.
Run with any python3: python3 make_malformed.py
"""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

UNIT = [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1]


def text(*parts):
    return b"".join(p.encode("latin-1") if isinstance(p, str) else p for p in parts)


def head(mode="ASCII"):
    return text("# vtk DataFile Version 3.0\nmalformed\n", mode, "\nDATASET UNSTRUCTURED_GRID\n")


# ASCII sections: header lines 1-4, POINTS 5-6, CELLS 7-8, CELL_TYPES 9-10.
POINTS = text("POINTS 8 float\n", " ".join(map(str, UNIT)), "\n")
CELLS = text("CELLS 1 9\n8 0 1 2 3 4 5 6 7\n")
TYPES = text("CELL_TYPES 1\n12\n")
HEX = head() + POINTS + CELLS + TYPES
FLAGS = text("1 1 1 1 0 0 0 0\n")
FIXED = text("POINT_DATA 8\nSCALARS fixed int 1\nLOOKUP_TABLE default\n") + FLAGS


def be(fmt, values):
    return b"".join(struct.pack(">" + fmt, v) for v in values)


def bin_points(coords=UNIT, type_name="double"):
    return text("POINTS 8 ", type_name, "\n") + be("d" if type_name == "double" else "f", coords) + b"\n"


BIN_CELLS = text("CELLS 1 9\n") + be("i", [8, 0, 1, 2, 3, 4, 5, 6, 7]) + b"\n"
BIN_TYPES = text("CELL_TYPES 1\n") + be("i", [12]) + b"\n"
BIN_HEX = head("BINARY") + bin_points() + BIN_CELLS + BIN_TYPES


def line_of(content, needle, nth=1):
    """The line where the nth occurrence of needle starts."""
    at = -1
    for _ in range(nth):
        at = content.index(needle, at + 1)
    return content[:at].count(b"\n") + 1


def last_line(content):
    """The line of the last byte: where an end-of-file error is."""
    return content[:-1].count(b"\n") + 1


CASES = []


def case(name, content, expect):
    CASES.append((name, content, expect))


# Files that are no mesh at all.
case("empty", b"", ":1: empty file")
case("version-line-only", text("# vtk DataFile Version 3.0\n"),
     ":1: unexpected end of file, expected the title line")
case("header-only", head(), ":4: no POINTS section before the end of the file")
case("stl-not-vtk", text("solid cube\n  facet normal 0 0 1\n"), ":1: not a legacy VTK file")
case("mode-misspelt", text("# vtk DataFile Version 3.0\nt\nASCI\nDATASET UNSTRUCTURED_GRID\n"),
     ":3: expected ASCII or BINARY, found 'ASCI'")
case("mode-escape-codes", text("# vtk DataFile Version 3.0\nt\n\x1b[2J\x07\nDATASET UNSTRUCTURED_GRID\n"),
     ":3: expected ASCII or BINARY, found '\\x1B[2J\\x07'")
case("polydata", text("# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n") + POINTS,
     ":4: dataset is 'POLYDATA'; only UNSTRUCTURED_GRID is supported")
case("no-cell-types", head() + POINTS + CELLS, ":8: no CELL_TYPES section before the end of the file")

# Sections twice: a second POINTS used to be read past the end of the first one's POINT_DATA.
nine = text("POINTS 9 float\n", "0 " * 27, "\n")
c = HEX + FIXED + nine
case("second-points", c, ":%d: a second POINTS section (the first is on line 5)" % line_of(c, b"POINTS 9"))
case("second-cells", head() + POINTS + CELLS + CELLS + TYPES,
     ":9: a second CELLS section (the first is on line 7)")
case("second-cell-types", HEX + TYPES, ":11: a second CELL_TYPES section (the first is on line 9)")
case("second-point-data", HEX + FIXED + text("POINT_DATA 8\n"),
     ":15: a second POINT_DATA section (the first is on line 11)")
case("second-fixed-array", HEX + FIXED + text("SCALARS fixed float\nLOOKUP_TABLE default\n") + FLAGS,
     ":15: a second point array 'fixed' (the first is on line 12)")

# POINTS.
case("points-type-is-a-keyword", head() + text("POINTS 8 CELLS\n", " ".join(map(str, UNIT)), "\n"),
     ":5: unknown data type 'CELLS' for POINTS")
case("points-count-not-a-number", head() + text("POINTS eight float\n"),
     ":5: expected the number of points, found 'eight'")
case("points-count-zero", head() + text("POINTS 0 float\n") + CELLS + TYPES,
     ":5: POINTS count must be positive, found 0")
case("points-count-10e12", head() + text("POINTS 1000000000000 float\n0 0 0\n"),
     ":5: 1000000000000 points is more than hexsmooth can index")
case("points-count-times-3-overflows", head() + text("POINTS 3074457345618258603 double\n0 0 0\n"),
     ":5: 3074457345618258603 points is more than hexsmooth can index")
case("points-count-2e9-small-file", head() + text("POINTS 2000000000 float\n0 0 0\n"),
     ":6: unexpected end of file in POINTS (read 3 of 6000000000 values)")
c = head() + text("POINTS 8 float\n", " ".join(map(str, UNIT[:20])), "\n")
case("points-truncated", c, ":6: unexpected end of file in POINTS (read 20 of 24 values)")
case("points-count-too-large", head() + text("POINTS 9 float\n", " ".join(map(str, UNIT)), "\n") + CELLS,
     ":7: expected a number in POINTS (value 25 of 27), found 'CELLS'")
case("nan-coordinate", head() + text("POINTS 8 float\n0 0 0\n1 nan 0\n", " ".join(map(str, UNIT[6:])), "\n"),
     ":7: point 1 has a non-finite coordinate (nan)")
case("inf-coordinate", head() + text("POINTS 8 double\n", " ".join(map(str, UNIT[:23])), " -inf\n"),
     ":6: point 7 has a non-finite coordinate (-inf)")
case("coordinate-1e400", head() + text("POINTS 8 double\n1e400 ", " ".join(map(str, UNIT[1:])), "\n"),
     ":6: expected a number in POINTS (value 1 of 24), found '1e400'")

# CELLS, old style.
pts = head() + POINTS
case("cells-node-count-8.5", pts + text("CELLS 1 9\n8.5 0 1 2 3 4 5 6 7\n") + TYPES,
     ":8: expected an int in CELLS (value 1 of 9), found '8.5'")
case("cells-node-index-1.5", pts + text("CELLS 1 9\n8 0 1.5 2 3 4 5 6 7\n") + TYPES,
     ":8: expected an int in CELLS (value 3 of 9), found '1.5'")
case("cells-node-index-1e300", pts + text("CELLS 1 9\n8 0 1 2 3\n4 5 6 1e300\n") + TYPES,
     ":9: expected an int in CELLS (value 9 of 9), found '1e300'")
case("cells-node-index-nan", pts + text("CELLS 1 9\n8 0 1 2 nan 4 5 6 7\n") + TYPES,
     ":8: expected an int in CELLS (value 5 of 9), found 'nan'")
case("cells-node-out-of-range", pts + text("CELLS 1 9\n8 0 1 2 3\n4 5 6 8\n") + TYPES,
     ":9: cell 0 refers to node 8, but there are 8 points")
case("cells-node-negative", pts + text("CELLS 1 9\n8 0 1 2 -3 4 5 6 7\n") + TYPES,
     ":8: cell 0 refers to node -3, but there are 8 points")
case("cells-before-points-node-out-of-range", head() + text("CELLS 1 9\n8 0 1 2 3 4 5 6 99\n") + TYPES + POINTS,
     ":5: cell 0 refers to node 99, but there are 8 points")
case("cells-count-negative", pts + text("CELLS -1 9\n"),
     ":7: the number of cells must not be negative, found -1")
case("cells-size-not-a-number", pts + text("CELLS 1 nine\n"), ":7: expected the CELLS list size, found 'nine'")
case("cells-count-10e12", pts + text("CELLS 1000000000000 9000000000000\n8 0 1 2 3 4 5 6 7\n"),
     ":7: 1000000000000 cells is more than hexsmooth can index")
case("cells-size-1.8e9-small-file", pts + text("CELLS 200000000 1800000000\n8 0 1 2 3 4 5 6 7\n"),
     ":8: unexpected end of file in CELLS (read 9 of 1800000000 values)")
case("cells-node-count-past-the-list", pts + text("CELLS 1 9\n2147483647 0 1 2 3 4 5 6 7\n") + TYPES,
     ":8: CELLS declares size 9 but cell 0 with 2147483647 nodes runs past its end")
case("cells-fewer-than-declared", pts + text("CELLS 2 9\n8 0 1 2 3 4 5 6 7\n") + TYPES,
     ":8: CELLS declares size 9 but cell 1 of 2 starts past its end")
case("cells-more-than-declared", pts + text("CELLS 1 18\n8 0 1 2 3 4 5 6 7\n8 0 1 2 3 4 5 6 7\n") + TYPES,
     ":9: CELLS declares size 18 but its 1 cells use 9")

# CELLS, VTK 5 offsets and connectivity.
v5 = pts + text("CELLS 2 8\n")
case("offsets-int64-max", v5 + text("OFFSETS vtktypeint64\n0 9000000000000000000\n"),
     ":9: OFFSETS value 9000000000000000000 is past the CONNECTIVITY size 8")
case("offsets-fraction", v5 + text("OFFSETS vtktypeint64\n0 8.5\n"),
     ":9: expected a vtktypeint64 in OFFSETS (value 2 of 2), found '8.5'")
case("offsets-not-from-zero", v5 + text("OFFSETS int\n1 8\n"), ":9: OFFSETS must start at 0, found 1")
case("offsets-end-short", v5 + text("OFFSETS int\n0 4\nCONNECTIVITY int\n0 1 2 3 4 5 6 7\n"),
     ":9: OFFSETS end at 4, not at the CONNECTIVITY size 8")
case("offsets-decrease", pts + text("CELLS 3 8\nOFFSETS int\n0 8 4\n"),
     ":9: OFFSETS decrease at cell 2 (4 after 8)")
case("connectivity-missing", v5 + text("OFFSETS int\n0 8\nCELL_TYPES 1\n12\n"),
     ":10: expected CONNECTIVITY after OFFSETS, found 'CELL_TYPES'")
case("connectivity-infinite", v5 + text("OFFSETS int\n0 8\nCONNECTIVITY double\n0 1 2 3\n4 5 6 inf\n"),
     ":12: expected an integer in CONNECTIVITY, found inf")
case("offsets-type-bit", v5 + text("OFFSETS bit\n0 8\n"), ":8: unknown data type 'bit' for OFFSETS")

# CELL_TYPES.
cells = pts + CELLS
case("cell-type-12.5", cells + text("CELL_TYPES 1\n12.5\n"),
     ":10: expected an int in CELL_TYPES (value 1 of 1), found '12.5'")
case("cell-type-negative", cells + text("CELL_TYPES 1\n-12\n"),
     ":10: cell 0 is VTK type -12 (unknown, 8 nodes); only hexahedra (type 12) are supported")
case("cell-type-2-to-the-32-plus-12", cells + text("CELL_TYPES 1\n4294967308\n"),
     ":10: expected an int in CELL_TYPES (value 1 of 1), found '4294967308'")
case("cell-type-voxel", cells + text("CELL_TYPES 1\n11\n"), ":10: cell 0 is VTK type 11 (voxel, 8 nodes)")
case("cell-types-count-mismatch", cells + text("CELL_TYPES 2\n12 12\n"),
     ":9: CELL_TYPES 2 does not match the 1 cells")
case("cell-types-count-negative", pts + text("CELL_TYPES -1\n"),
     ":7: the number of cell types must not be negative, found -1")
case("cell-types-count-10e12", pts + text("CELL_TYPES 1000000000000\n12\n"),
     ":7: 1000000000000 cell types is more than hexsmooth can index")

# Attribute data.
case("point-data-before-points", head() + text("POINT_DATA 8\n") + POINTS + CELLS + TYPES,
     ":5: POINT_DATA before POINTS")
case("cell-data-before-cells", head() + POINTS + text("CELL_DATA 0\nSCALARS GLOBAL_ID int\n") + CELLS + TYPES,
     ":7: CELL_DATA before CELLS")
case("point-data-count-mismatch", HEX + text("POINT_DATA 9\n"), ":11: POINT_DATA 9 does not match the 8 points")
case("point-data-count-not-a-number", HEX + text("POINT_DATA 8.0\n"),
     ":11: expected the number of tuples, found '8.0'")
pd = HEX + text("POINT_DATA 8\n")
case("scalars-components-zero", pd + text("SCALARS fixed int 0\n") + FLAGS,
     ":12: SCALARS component count must be 1 to 4, found 0")
case("scalars-components-2e62", pd + text("SCALARS fixed int 4611686018427387904\n"),
     ":12: SCALARS component count must be 1 to 4, found 4611686018427387904")
case("scalars-components-not-a-number", pd + text("SCALARS fixed int one\n") + FLAGS,
     ":12: expected the SCALARS component count, found 'one'")
case("scalars-type-unknown", pd + text("SCALARS fixed integer\nLOOKUP_TABLE default\n") + FLAGS,
     ":12: unknown data type 'integer' for SCALARS 'fixed'")
case("scalars-fixed-nan", pd + text("SCALARS fixed float\nLOOKUP_TABLE default\n1 1 1 nan 0 0 0 0\n"),
     ":14: SCALARS 'fixed' value 4 is not a finite number, found nan")
case("scalars-truncated", pd + text("SCALARS fixed int\nLOOKUP_TABLE default\n1 1 1 1 0\n"),
     ":14: unexpected end of file in SCALARS 'fixed' (read 5 of 8 values)")
case("lookup-table-size-negative", pd + text("LOOKUP_TABLE colours -1\n"),
     ":12: the lookup table size must not be negative, found -1")
case("lookup-table-size-overflows", pd + text("LOOKUP_TABLE colours 4611686018427387904\n"),
     ":12: LOOKUP_TABLE: 4611686018427387904 x 4 values overflow 64 bits")
case("field-tuples-mismatch", pd + text("FIELD FieldData 1\nGLOBAL_ID 1 7 int\n1 2 3 4 5 6 7\n"),
     ":13: FIELD array 'GLOBAL_ID' has 7 tuples, but POINT_DATA has 8")
case("field-components-zero", pd + text("FIELD FieldData 1\nGLOBAL_ID 0 8 int\n"),
     ":13: FIELD array 'GLOBAL_ID' component count must be positive, found 0")
case("field-size-overflows", pd + text("FIELD FieldData 1\nGLOBAL_ID 2305843009213693952 8 int\n"),
     ":13: FIELD array 'GLOBAL_ID': 2305843009213693952 x 8 values overflow 64 bits")
case("field-array-count-negative", pd + text("FIELD FieldData -1\n"),
     ":12: the FIELD array count must not be negative, found -1")
case("global-id-fraction", HEX + text("CELL_DATA 1\nSCALARS GLOBAL_ID double\n2.5\n"),
     ":13: SCALARS 'GLOBAL_ID' value 1 is not a global id")
case("global-id-negative", pd + text("FIELD FieldData 1\nGLOBAL_ID 1 8 long\n0 1 2 3 4 5 6 -7\n"),
     ":14: FIELD array 'GLOBAL_ID' value 8 is not a global id")
case("global-id-repeated", pd + text("SCALARS GLOBAL_ID int\nLOOKUP_TABLE default\n1 2 3 4 5 6 7 3\n"),
     ":12: node global id 3 appears more than once")
case("vectors-truncated", pd + text("VECTORS velocity float\n0 0 0\n"),
     ":13: unexpected end of file in VECTORS 'velocity' (read 3 of 24 values)")

# Keywords and tokens that are not VTK's.
case("unknown-keyword", HEX + text("POLYGONS 1 5\n4 0 1 2 3\n"), ":11: unknown keyword 'POLYGONS'")
case("unknown-attribute", pd + text("COLOR_SCALARS rgb 3\n"), ":12: unknown keyword 'COLOR_SCALARS' in POINT_DATA")
case("keyword-of-control-bytes", HEX + b"\x01\x02\x7f\xff\x00\x1b[31m\n", ":11: unknown keyword '\\x01\\x02\\x7F\\xFF\\x00\\x1B[31m'")
case("keyword-10000-characters", HEX + b"K" * 10000 + b"\n", ":11: unknown keyword '" + "K" * 40 + "...'")

# BINARY (big-endian) files.
bh = head("BINARY")
case("binary-points-truncated", bh + text("POINTS 8 double\n") + be("d", UNIT[:12]),
     ":6: unexpected end of file in binary POINTS (need 192 bytes, 96 left)")
case("binary-points-claim-2.4GB", bh + text("POINTS 100000000 double\n") + be("d", [0]),
     ":6: unexpected end of file in binary POINTS (need 2400000000 bytes, 8 left)")
case("binary-nan-point", bh + bin_points(UNIT[:9] + [float("nan")] + UNIT[10:]) + BIN_CELLS + BIN_TYPES,
     ":6: point 3 has a non-finite coordinate (nan)")
case("binary-inf-float-point", bh + bin_points(UNIT[:23] + [float("inf")], "float") + BIN_CELLS + BIN_TYPES,
     ":6: point 7 has a non-finite coordinate (inf)")
c = bh + bin_points() + text("CELLS 1 9\n") + be("i", [8, 0, 1, 2, 3, 4, 5, 6, 99]) + b"\n" + BIN_TYPES
case("binary-node-out-of-range", c, ":%d: cell 0 refers to node 99, but there are 8 points" % (line_of(c, b"CELLS") + 1))
c = bh + bin_points() + text("CELLS 1 9\n") + be("i", [0x7FFFFFFF, 0, 1, 2, 3, 4, 5, 6, 7]) + b"\n" + BIN_TYPES
case("binary-node-count-huge", c, ":%d: CELLS declares size 9 but cell 0 with 2147483647 nodes" % (line_of(c, b"CELLS") + 1))
c = bh + bin_points() + text("CELLS 1 9\n") + be("i", [-8, 0, 1, 2, 3, 4, 5, 6, 7]) + b"\n" + BIN_TYPES
case("binary-node-count-negative", c, ":%d: CELLS declares size 9 but cell 0 with -8 nodes" % (line_of(c, b"CELLS") + 1))
c = bh + bin_points() + text("CELLS 100000000 900000000\n") + be("i", [8, 0, 1])
case("binary-cells-claim-3.6GB", c, ":%d: unexpected end of file in binary CELLS (need 3600000000 bytes, 12 left)" % (line_of(c, b"CELLS") + 1))
# The tetra's type 10 is the bytes 00 00 00 0A: a newline inside the value; the value starts on its line.
c = bh + bin_points() + BIN_CELLS + text("CELL_TYPES 1\n") + be("i", [10]) + b"\n"
case("binary-cell-type-tetra", c, ":%d: cell 0 is VTK type 10 (tetra, 8 nodes)" % (line_of(c, b"CELL_TYPES") + 1))
c = BIN_HEX + text("POINT_DATA 8\nSCALARS fixed int\nLOOKUP_TABLE default\n") + be("i", [10, 10, 0, 0, 0, 0, 0, 0]) + text("\nBOGUS 1\n")
case("binary-line-after-newline-bytes", c, ":%d: unknown keyword 'BOGUS' in POINT_DATA" % line_of(c, b"BOGUS"))
c = BIN_HEX + bin_points()
case("binary-second-points", c, ":%d: a second POINTS section (the first is on line 5)" % line_of(c, b"POINTS", 2))
c = bh + text("FIELD FieldData 1\nTIME 4294967296 4294967295 double\n")
case("binary-field-claims-2-to-the-67-bytes", c, ":7: unexpected end of file in binary FIELD array 'TIME' (need more than 2^64 bytes")
c = bh + bin_points() + text("CELLS 2 8\nOFFSETS vtktypeint64\n") + be("q", [0, 0x7FFFFFFFFFFFFFFF])
case("binary-offsets-int64-max", c, ":%d: OFFSETS value 9.2233720368547758e+18 is past the CONNECTIVITY size 8" % (line_of(c, b"OFFSETS") + 1))
c = BIN_HEX + text("POINT_DATA 8\nSCALARS GLOBAL_ID unsigned_long 1\nLOOKUP_TABLE default\n") + be("Q", [0, 1, 2, 3, 4, 5, 6, 2**63 + 5])
case("binary-global-id-2-to-the-63", c, ":%d: SCALARS 'GLOBAL_ID' value 8 is not a global id" % (line_of(c, b"LOOKUP_TABLE") + 1))
c = BIN_HEX + text("POINT_DATA 8\nSCALARS fixed float\nLOOKUP_TABLE default\n") + be("f", [1, 1, float("nan"), 1, 0, 0, 0, 0])
case("binary-fixed-nan", c, ":%d: SCALARS 'fixed' value 3 is not a finite number, found nan" % (line_of(c, b"LOOKUP_TABLE") + 1))
case("binary-points-type-bit", bh + text("POINTS 8 bit\n") + b"\xff" * 3, ":5: unknown data type 'bit' for POINTS")
c = BIN_HEX + b"\x00\x01\x02\x03\xfe\xff junk\n"
case("binary-trailing-garbage", c, ":%d: unknown keyword '\\x00\\x01\\x02\\x03\\xFE\\xFF'" % line_of(c, b"\x00\x01\x02\x03"))
c = bh + bin_points() + text("CELLS 1 9\n") + be("i", [8, 0, 1, 2])
case("binary-cells-truncated", c, ":%d: unexpected end of file in binary CELLS (need 36 bytes, 16 left)" % (line_of(c, b"CELLS") + 1))


def main():
    for name, content, expect in CASES:
        path = os.path.join(HERE, name + ".vtk")
        with open(path, "wb") as f:
            f.write(content)
        with open(path + ".expect", "w") as f:
            f.write(expect + "\n")
    print("wrote %d files" % len(CASES))


if __name__ == "__main__":
    main()
