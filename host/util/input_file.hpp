// Input files are checked once, before any reader opens them: a missing path, a directory, a
// device or FIFO (/dev/zero would stream forever) gets one line naming the path.
#pragma once

#include <cstdint>
#include <string>

namespace hexsmooth {

// Throws InputError unless path names a readable regular file; returns its size in bytes.
uint64_t check_input_file(const std::string& path);

}  // namespace hexsmooth
