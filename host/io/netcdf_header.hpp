// The netCDF classic header (CDF-1, CDF-2 and CDF-5, the formats Exodus II files use) checked
// against the file's length before the netCDF library reads it: the library allocates what the
// header declares (names, attribute values, dimension sizes), so a 100-byte file could claim
// gigabytes. Every declared name, value list and fixed-size variable must lie inside the file.
// netCDF-4 (HDF5) files are left to the library.
#pragma once

#include <cstdint>
#include <string>

namespace hexsmooth {

// Throws InputError naming path and the offending header entry; returns normally for a header
// that fits in file_size bytes, or for a file that is not netCDF classic at all.
void check_netcdf_header(const std::string& path, uint64_t file_size);

}  // namespace hexsmooth
