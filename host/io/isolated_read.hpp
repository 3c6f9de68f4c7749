// Exodus files in netCDF-4 form are HDF5 files, parsed by libhdf5, which crashes on some corrupt
// ones (fuzz_exodus found a free of an invalid pointer in H5G__link_release_table, HDF5 1.10.8).
// Such files are read in a child process that writes what it read as a netCDF classic Exodus
// file; the parent reads that with the checked reader. A child that crashes, or exceeds its
// memory limit, means the file cannot be read: one line naming it, exit 2 -- never a crash.
#pragma once

#include <string>

#include "mesh/hex_mesh.hpp"

namespace hexsmooth {

bool is_hdf5_file(const std::string& path);
// read_exodus(path) in a child process (for HDF5 files; others are read directly).
HexMesh read_exodus_isolated(const std::string& path);

}  // namespace hexsmooth
