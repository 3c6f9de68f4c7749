#!/usr/bin/env python3
"""Writes the malformed .npy labelled images of this folder and their .expect files (python3
make_malformed.py; the standard library only). Each is small and broken in one way;
tests/io/npy_reader_test.cpp checks the reader's messages in full, and
tests/cli/malformed_inputs_test.cpp runs these through `hexsmooth mesh` (exit 2, one line naming
the file, the .expect text in it)."""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def npy(header, data=b"", version=1, header_length=None):
    """numpy's layout: magic, version, header length, the dict padded with spaces to a multiple of
    64 bytes and ended by a newline, the data."""
    prefix = 10 if version == 1 else 12
    h = header.encode()
    h += b" " * ((64 - (prefix + len(h) + 1) % 64) % 64) + b"\n"
    n = len(h) if header_length is None else header_length
    size = struct.pack("<H", n) if version == 1 else struct.pack("<I", n)
    return b"\x93NUMPY" + bytes([version, 0]) + size + h + data


def dict_text(descr="|u1", fortran="False", shape="(4, 4, 4)"):
    return "{'descr': %s, 'fortran_order': %s, 'shape': %s, }" % (
        descr if descr.startswith("[") else repr(descr), fortran, shape)


def image(descr="|u1", fortran="False", shape="(4, 4, 4)", data=None, voxels=64, item=1):
    return npy(dict_text(descr, fortran, shape), bytes(voxels * item) if data is None else data)


def write(name, data, expect):
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)
    with open(os.path.join(HERE, name + ".expect"), "w") as f:
        f.write(expect + "\n")


good = image()
write("not-an-npy.npy", b"P5\n4 4\n255\n" + bytes(16), "not an .npy file")
write("empty.npy", b"", "not an .npy file")
write("npz-archive.npy", b"PK\x03\x04\x14\x00\x00\x00" + bytes(40),
      "not an .npy file but a zip archive (an .npz?")
write("truncated-in-version.npy", b"\x93NUMPY\x01", "ends inside the version")
write("version-4.npy", good[:6] + b"\x04" + good[7:], "format version 4.0 is not supported")
write("version-1-1.npy", good[:7] + b"\x01" + good[8:], "format version 1.1 is not supported")
write("header-length-past-end.npy", npy(dict_text(), bytes(64), header_length=0xFFFF),
      "its header length 65535 runs past the end of the file")
write("header-length-4-billion-v2.npy", npy(dict_text(), bytes(64), 2, header_length=0xFFFFFFFF),
      "its header length 4294967295 runs past the end of the file")
write("header-longer-than-numpy-reads.npy",
      npy("{'descr': '|u1', 'fortran_order': False, 'shape': (4, 4, 4), }" + " " * 10000, bytes(64)),
      ".npy header of 10102 bytes, longer than the 10000 numpy.load reads by default")
write("header-not-a-dict.npy", npy("[('descr', '|u1')]", bytes(64)),
      "malformed .npy header at column 1: expected '{'")
write("header-no-shape.npy", npy("{'descr': '|u1', 'fortran_order': False, }", bytes(64)),
      "malformed .npy header: no 'shape' key")
write("header-unknown-key.npy",
      npy("{'descr': '|u1', 'order': 'C', 'fortran_order': False, 'shape': (4, 4, 4), }",
          bytes(64)), "unknown key 'order'")
write("header-duplicate-key.npy",
      npy("{'descr': '|u1', 'shape': (4, 4, 4), 'fortran_order': False, 'shape': (4, 4, 4), }",
          bytes(64)), "at column 62: key 'shape' appears twice")
write("header-unterminated-string.npy",
      npy("{'descr': '|u1, 'fortran_order': False, 'shape': (4, 4, 4), }", bytes(64)),
      "expected ',' or '}', found 'fortran_orde'")
write("header-unterminated-string-at-end.npy", npy("{'descr': '|u1", bytes(64)),
      "at column 11: a string with no closing quote")
write("header-lowercase-false.npy", image(fortran="false"),
      "expected a string, an integer, True, False, a tuple or a list, found 'false")
write("header-junk-after-dict.npy",
      npy(dict_text() + " # numpy", bytes(64)),
      "expected only spaces and a newline after the dict, found '# numpy'")
write("header-deep-nesting.npy", npy("{'descr': " + "(" * 5000, bytes(64)), "nested deeper than 16")
write("header-shape-list.npy", image(shape="[4, 4, 4]"), "'shape' is not a tuple")
write("header-shape-float.npy", image(shape="(4, 4.0, 4)"),
      "expected a decimal integer (4 followed by more)")
write("header-fortran-order-int.npy", image(fortran="0"), "'fortran_order' is not True or False")
write("header-cut-short.npy",  # the header length ends the dict after 40 characters
      b"\x93NUMPY\x01\x00" + struct.pack("<H", 40) + dict_text().encode()[:40] + bytes(64),
      "malformed .npy header at column 41: ends early: expected a quoted key or '}'")
write("dtype-float32.npy", image("<f4", item=4), "unsupported dtype '<f4' (labels must be integers")
write("dtype-float64-big-endian.npy", image(">f8", item=8), "unsupported dtype '>f8'")
write("dtype-bool.npy", image("|b1"), "unsupported dtype '|b1'")
write("dtype-object.npy", image("|O", item=8), "unsupported dtype '|O'")
write("dtype-structured.npy", image("[('label', '<i4'), ('phase', '|u1')]", item=5),
      "unsupported dtype: a structured array")
write("dtype-int32-no-byte-order.npy", image("|i4", item=4),
      "unsupported dtype '|i4' (byte order must be '<' or '>')")
write("shape-2d.npy", image(shape="(8, 8)"), "shape (8, 8) is not 3-D")
write("shape-4d.npy", image(shape="(4, 4, 2, 2)"), "shape (4, 4, 2, 2) is not 3-D")
write("shape-scalar.npy", image(shape="()", voxels=1), "shape () is not 3-D")
write("shape-zero-extent.npy", image(shape="(4, 0, 4)", voxels=0), "shape (4, 0, 4) has an extent 0")
write("shape-negative-extent.npy", image(shape="(4, -4, -4)"), "has a negative extent")
write("shape-extent-over-64-bits.npy", image(shape="(4, 4, 18446744073709551616)"),
      "has an extent 18446744073709551616 that does not fit in 64 bits")
write("count-overflows-64-bits.npy", image(shape="(4294967296, 4294967296, 4294967296)"),
      "the voxel count overflows 64 bits")
write("count-over-int32.npy", image(shape="(2048, 1024, 1024)"),
      "has 2147483648 voxels, more than 2147483647")
write("count-exceeds-file.npy", image("<i8", shape="(1000, 1000, 1000)", voxels=3, item=8),
      "needs 8000000000 data bytes, the file has 24 after its header (truncated)")
write("data-truncated.npy", image(data=bytes(60)),
      "needs 64 data bytes, the file has 60 after its header (truncated)")
write("data-trailing-bytes.npy", image(data=bytes(65)),
      "needs 64 data bytes, the file has 65 after its header (trailing bytes)")
write("label-negative-int8.npy", image("|i1", data=bytes(63) + b"\xff"),
      "label -1 at voxel (3, 3, 3) is negative")
write("label-negative-int8-fortran.npy", image("|i1", "True", data=bytes(1) + b"\xfe" + bytes(62)),
      "label -2 at voxel (1, 0, 0) is negative")
write("label-negative-int64-big-endian.npy",
      image(">i8", data=bytes(8 * 5) + struct.pack(">q", -5) + bytes(8 * 58)),
      "label -5 at voxel (0, 1, 1) is negative")
write("label-above-int32-uint32.npy", image("<u4", data=struct.pack("<I", 2 ** 31) + bytes(4 * 63)),
      "label 2147483648 at voxel (0, 0, 0) is above 2147483647")
write("label-huge-uint64.npy", image("<u8", data=bytes(8 * 16) + b"\xff" * 8 + bytes(8 * 47)),
      "label 18446744073709551615 at voxel (1, 0, 0) is above 2147483647")
