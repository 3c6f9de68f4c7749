#!/usr/bin/python3
"""Writes the small numpy-written images of this folder (/usr/bin/python3 make_samples.py): shape
(2, 3, 4), indexed [x][y][z], voxel (i, j, k) labelled (i + 2 (j + 3 k)) * SCALE, so that
hexsmooth's x-fastest labels read back as 0, SCALE, 2 SCALE, ...; one dtype, byte order, memory
order and format version each (tests/io/npy_reader_test.cpp reads them). The phantoms beside them
come from bench/images/phantoms.py."""
import os

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SHAPE = (2, 3, 4)


def labels(dtype, scale, fortran):
    i, j, k = np.meshgrid(*[np.arange(n) for n in SHAPE], indexing="ij")
    a = ((i + 2 * (j + 3 * k)) * scale).astype(dtype)
    return np.asfortranarray(a) if fortran else np.ascontiguousarray(a)


def write(name, array, version=None):
    with open(os.path.join(HERE, name), "wb") as f:
        np.lib.format.write_array(f, array, version=version)


write("small_u1.npy", labels("|u1", 10, False))                            # np.save's default: 1.0
write("small_i2_be_fortran.npy", labels(">i2", 1000, True))
write("small_u4_v2.npy", labels("<u4", 90000000, False), version=(2, 0))
write("small_i8_be_fortran_v3.npy", labels(">i8", 90000000, True), version=(3, 0))
