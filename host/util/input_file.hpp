// Input files are opened in one place: a missing path, a directory, a device or FIFO (/dev/zero
// would stream forever, a FIFO would block) gets one line naming the path, and a regular file is
// read by its size, so nothing is allocated beyond what the file holds.
#pragma once

#include <cstdint>
#include <limits>
#include <string>

namespace hexsmooth {

// Throws InputError unless path names a readable regular file; returns its size in bytes. For
// readers that open the file themselves (the Exodus library).
uint64_t check_input_file(const std::string& path);

// The whole regular file; InputError as above, or when it is larger than max_bytes (whole MiB).
std::string read_input_file(const std::string& path,
                            uint64_t max_bytes = std::numeric_limits<uint64_t>::max());

}  // namespace hexsmooth
