// Labelled-image phantoms with known interfaces, built in the tests (bench/images/phantoms.py makes
// the larger ones): a label per voxel from the material at its centre, and an .npy writer.
#pragma once

#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <string>

#include "io/npy_reader.hpp"

namespace hexsmooth::test {

// n^3 voxels of size 1; label(x, y, z) at each voxel's centre.
inline LabelVolume phantom(int n, const std::function<int(double, double, double)>& label) {
  LabelVolume v;
  v.nx = v.ny = v.nz = n;
  v.origin = "phantom";
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) v.labels.push_back(label(i + 0.5, j + 0.5, k + 0.5));
  return v;
}

// Void outside a sphere of radius 0.42 n (label 1) around a sphere of radius 0.22 n (label 2).
inline LabelVolume nested_spheres(int n) {
  return phantom(n, [n](double x, double y, double z) {
    const double c = 0.5 * n, r = std::sqrt((x - c) * (x - c) + (y - c) * (y - c) + (z - c) * (z - c));
    return r < 0.22 * n ? 2 : r < 0.42 * n ? 1 : 0;
  });
}

// Three materials in sectors around a line parallel to z (triple line), none grid-aligned.
inline LabelVolume three_sectors(int n) {
  return phantom(n, [n](double x, double y, double) {
    const double a = std::atan2(y - 0.5 * n - 0.3, x - 0.5 * n - 0.2) + 0.4 + 4 * M_PI;
    return 1 + int(std::fmod(a, 2 * M_PI) / (2 * M_PI / 3));
  });
}

// The cube (label 1) with a ball (2) and a rod along z through it (3).
inline LabelVolume ball_and_rod(int n) {
  return phantom(n, [n](double x, double y, double z) {
    const auto sq = [](double v) { return v * v; };
    if (sq(x - 0.7 * n) + sq(y - 0.5 * n) < sq(0.12 * n)) return 3;
    if (sq(x - 0.35 * n) + sq(y - 0.5 * n) + sq(z - 0.5 * n) < sq(0.2 * n)) return 2;
    return 1;
  });
}

// Writes v as a numpy .npy file (version 1.0, uint8, C order: [x][y][z], z fastest).
inline void write_npy(const LabelVolume& v, const std::string& path) {
  std::string header = "{'descr': '|u1', 'fortran_order': False, 'shape': (" +
                       std::to_string(v.nx) + ", " + std::to_string(v.ny) + ", " +
                       std::to_string(v.nz) + "), }";
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::ofstream f(path, std::ios::binary);
  f.write("\x93NUMPY\x01\x00", 8);
  const uint16_t len = uint16_t(header.size());
  f.put(char(len & 0xff)), f.put(char(len >> 8));
  f << header;
  for (int i = 0; i < v.nx; ++i)
    for (int j = 0; j < v.ny; ++j)
      for (int k = 0; k < v.nz; ++k) f.put(char(v.labels[i + size_t(v.nx) * (j + size_t(v.ny) * k)]));
}

}  // namespace hexsmooth::test
