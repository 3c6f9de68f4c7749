// Per-hex metrics for scripts (`--metrics FILE.csv` or `FILE.npy`): one row per hex in global-id
// order with its global id, scaled Jacobian, edge ratio, skew and volume (kernels/common/
// hex_quality.h, hex_metrics.h). CSV has a header line; NPY is a structured array with those
// field names, so numpy.load gives named columns.
#pragma once

#include <string>

#include "mesh/hex_mesh.hpp"

namespace hexsmooth {

// Throws InputError unless path ends in .csv or .npy and its folder accepts a new file.
void check_metrics_path(const std::string& path);
// Writes through a temporary file and a rename.
void write_metrics(const std::string& path, const HexMesh& mesh);

}  // namespace hexsmooth
