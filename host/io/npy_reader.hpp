// numpy .npy reader for labelled images (the reader itself: npy_reader.cpp).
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
LabelVolume parse_npy_labels(const std::string& bytes, const std::string& origin);

}  // namespace hexsmooth
