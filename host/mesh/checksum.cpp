#include "mesh/checksum.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <vector>

namespace hexsmooth {

uint64_t coordinate_checksum(const HexMesh& mesh) {
  std::vector<int32_t> order(mesh.num_nodes());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int32_t a, int32_t b) { return mesh.node_gid[a] < mesh.node_gid[b]; });
  uint64_t h = 1469598103934665603ull;
  for (int32_t n : order) {
    const double xyz[3] = {mesh.x[n], mesh.y[n], mesh.z[n]};
    unsigned char bytes[sizeof xyz];
    std::memcpy(bytes, xyz, sizeof xyz);
    for (unsigned char b : bytes) h = (h ^ b) * 1099511628211ull;
  }
  return h;
}

std::string checksum_hex(uint64_t value) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(value));
  return buf;
}

}  // namespace hexsmooth
