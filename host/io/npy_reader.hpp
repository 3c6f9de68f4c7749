// NPY reader: a labelled image (one integer material label per voxel) from a numpy .npy file.
//
// Format versions 1.0, 2.0 and 3.0 (magic "\x93NUMPY", version, header length, then a Python dict
// literal with exactly the keys 'descr', 'fortran_order' and 'shape', padded with spaces and a
// newline). The header is parsed strictly as the Python literal numpy writes (single or double
// quotes, any spacing, an optional trailing comma), not evaluated. Dtypes: u1, i1, u2, i2, u4, i4,
// u8, i8 in either byte order ('<', '>'; '|' for the one-byte types). The array is indexed
// [x][y][z]: C order (z fastest in the file) or fortran_order True (x fastest); shape 3-D, every
// extent at least 1.
//
// Refused with one InputError line naming the file and the problem (with the offending value): not
// an .npy file (an .npz said so), an unsupported version, a header over 10000 bytes or malformed
// (with its column), an unsupported dtype (float, bool, complex, object, string, structured), a
// shape that is not 3-D or has an extent 0, more than 2^31-1 voxels, data bytes other than the
// voxel count times the item size (truncated, or trailing bytes), a negative label or one above
// 2^31-1 (with its voxel). Every count is checked, overflow included, against the bytes the file
// holds before anything is allocated.
//
// Size: at most 2^31-1 voxels and a header of at most 10000 bytes (numpy.load's own default
// limit); no file-size limit of its own: util/input_file reads the file whole, by its size,
// without a cap (as for STL), so an image needs its file size plus 4 bytes per voxel of memory (a
// 1000^3 uint8 image: a 1 GB file and 4 GB of labels).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hexsmooth {

// A labelled image: voxel (i, j, k) of a numpy array indexed [x][y][z].
struct LabelVolume {
  int nx = 0, ny = 0, nz = 0;   // voxels along x, y, z
  std::vector<int32_t> labels;  // label of voxel (i, j, k) at i + nx * (j + ny * k) (x fastest)
  std::string origin;           // the file, for messages
};

LabelVolume read_npy_labels(const std::string& path);

// The same from the file's bytes; `origin` names it in messages.
LabelVolume parse_npy_labels(const std::string& bytes, const std::string& origin);

}  // namespace hexsmooth
