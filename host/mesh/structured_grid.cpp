#include "mesh/structured_grid.hpp"

#include <stdexcept>
#include <string>

namespace hexsmooth {
namespace {

// splitmix64 to a double in [-1, 1): the same bits on every platform, unlike <random>'s
// distributions, whose algorithms the standard leaves to the implementation.
double next_signed_unit(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

}  // namespace

HexMesh make_perturbed_grid(int nx, int ny, int nz, double amplitude, uint64_t seed) {
  if (nx < 1 || ny < 1 || nz < 1 || double(nx + 1) * (ny + 1) * (nz + 1) > 2e9)
    throw std::invalid_argument("grid size " + std::to_string(nx) + "x" + std::to_string(ny) + "x" +
                                std::to_string(nz) + " is not possible");
  HexMesh m;
  uint64_t state = seed;
  auto node = [&](int i, int j, int k) { return int32_t((k * (ny + 1) + j) * (nx + 1) + i); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const bool boundary = i == 0 || j == 0 || k == 0 || i == nx || j == ny || k == nz;
        const double dx = next_signed_unit(state), dy = next_signed_unit(state),
                     dz = next_signed_unit(state);
        m.x.push_back(i + (boundary ? 0.0 : amplitude * dx));
        m.y.push_back(j + (boundary ? 0.0 : amplitude * dy));
        m.z.push_back(k + (boundary ? 0.0 : amplitude * dz));
        m.fixed.push_back(boundary);
      }
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int32_t c[8] = {node(i, j, k),
                              node(i + 1, j, k),
                              node(i + 1, j + 1, k),
                              node(i, j + 1, k),
                              node(i, j, k + 1),
                              node(i + 1, j, k + 1),
                              node(i + 1, j + 1, k + 1),
                              node(i, j + 1, k + 1)};
        m.hex_nodes.insert(m.hex_nodes.end(), c, c + 8);
      }
  m.has_fixed_array = true;
  ensure_global_ids(m);
  return m;
}

}  // namespace hexsmooth
