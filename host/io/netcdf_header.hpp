// The netCDF classic header (CDF-1, CDF-2 and CDF-5, the formats Exodus II files use) checked
// against the file's length before the netCDF library reads it: the library allocates what the
// header declares (names, attribute values, dimension sizes), so a 100-byte file could claim
// gigabytes. Every declared name and value list must lie inside the file, and no variable may be
// larger than it. netCDF-4 (HDF5) files are left to the library.
#pragma once

#include <cstdint>
#include <string>

namespace hexsmooth {

// Throws InputError naming path and the offending header entry. Returns the least length the
// header implies: its own bytes, each fixed variable's data padded to 4, and numrecs records of
// the record variables (netCDF-c writes a file out to that length even without fill, so a
// shorter file was cut); UINT64_MAX when that overflows, 0 for a file that is not netCDF classic.
uint64_t check_netcdf_header(const std::string& path, uint64_t file_size);

}  // namespace hexsmooth
