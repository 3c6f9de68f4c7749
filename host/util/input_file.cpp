#include "util/input_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "util/errors.hpp"

namespace hexsmooth {

uint64_t check_input_file(const std::string& path) {
  struct stat st;
  if (stat(path.c_str(), &st) != 0)
    throw InputError(path + ": cannot open file (" + std::strerror(errno) + ")");
  if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, not a file");
  if (!S_ISREG(st.st_mode))
    throw InputError(path + ": not a regular file (a device, FIFO or socket cannot be read)");
  // Permission bits say nothing for root; opening is the real check.
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(path + ": cannot open file (" + std::strerror(errno) + ")");
  std::fclose(f);
  return static_cast<uint64_t>(st.st_size);
}

}  // namespace hexsmooth
