// Placeholder reader (C-order little-endian u1/u2/i4, version 1) until the hardened one lands.
#include "io/npy_reader.hpp"

#include <cstring>
#include <fstream>
#include <sstream>

#include "util/errors.hpp"

namespace hexsmooth {

LabelVolume parse_npy_labels(const std::string& bytes, const std::string& origin) {
  if (bytes.size() < 10 || bytes.compare(0, 6, "\x93NUMPY") != 0)
    throw InputError(origin + ": not an .npy file");
  const size_t hlen = uint8_t(bytes[8]) | (size_t(uint8_t(bytes[9])) << 8);
  const std::string header = bytes.substr(10, hlen);
  int item = 0;
  if (header.find("'|u1'") != std::string::npos) item = 1;
  if (header.find("'<u2'") != std::string::npos) item = 2;
  if (header.find("'<i4'") != std::string::npos) item = 4;
  if (!item) throw InputError(origin + ": unsupported dtype");
  const size_t sp = header.find("'shape': (");
  if (sp == std::string::npos) throw InputError(origin + ": no shape");
  LabelVolume v;
  v.origin = origin;
  if (std::sscanf(header.c_str() + sp + 10, "%d, %d, %d", &v.nx, &v.ny, &v.nz) != 3)
    throw InputError(origin + ": shape not 3-D");
  const size_t n = size_t(v.nx) * v.ny * v.nz;
  if (bytes.size() != 10 + hlen + n * item) throw InputError(origin + ": truncated");
  v.labels.resize(n);
  const char* d = bytes.data() + 10 + hlen;
  size_t c = 0;
  for (int i = 0; i < v.nx; ++i)
    for (int j = 0; j < v.ny; ++j)
      for (int k = 0; k < v.nz; ++k, ++c) {
        int32_t l = 0;
        std::memcpy(&l, d + c * item, item);
        v.labels[i + size_t(v.nx) * (j + size_t(v.ny) * k)] = l;
      }
  return v;
}

LabelVolume read_npy_labels(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path + ": cannot open");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_npy_labels(ss.str(), path);
}

}  // namespace hexsmooth
