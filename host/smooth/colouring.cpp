#include "smooth/colouring.hpp"

#include <algorithm>
#include <numeric>

namespace hexsmooth {

uint64_t hash_global_id(int64_t gid) {
  uint64_t z = static_cast<uint64_t>(gid) + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

std::vector<std::vector<int32_t>> colour_free_nodes(const HexMesh& mesh, const MeshAdjacency& adj) {
  const int32_t nn = mesh.num_nodes();
  std::vector<int32_t> order;
  for (int32_t n = 0; n < nn; ++n)
    if (!mesh.fixed[n]) order.push_back(n);
  std::sort(order.begin(), order.end(), [&](int32_t a, int32_t b) {
    const uint64_t ha = hash_global_id(mesh.node_gid[a]), hb = hash_global_id(mesh.node_gid[b]);
    return ha != hb ? ha > hb : mesh.node_gid[a] > mesh.node_gid[b];
  });
  std::vector<int32_t> colour(nn, -1);
  std::vector<uint8_t> used;
  for (int32_t n : order) {
    used.assign(used.size(), 0);
    for (int32_t i = adj.nh_offsets[n]; i < adj.nh_offsets[n + 1]; ++i) {
      const int32_t* corners = &mesh.hex_nodes[8 * size_t(adj.nh_hexes[i])];
      for (int a = 0; a < 8; ++a) {
        const int32_t c = colour[corners[a]];
        if (c >= 0) {
          if (size_t(c) >= used.size()) used.resize(c + 1, 0);
          used[c] = 1;
        }
      }
    }
    colour[n] = static_cast<int32_t>(std::find(used.begin(), used.end(), 0) - used.begin());
  }
  std::vector<std::vector<int32_t>> sets;
  for (int32_t n = 0; n < nn; ++n) {
    if (colour[n] < 0) continue;
    if (size_t(colour[n]) >= sets.size()) sets.resize(colour[n] + 1);
    sets[colour[n]].push_back(n);
  }
  return sets;
}

std::vector<std::vector<int32_t>> single_free_set(const HexMesh& mesh) {
  std::vector<int32_t> all;
  for (int32_t n = 0; n < mesh.num_nodes(); ++n)
    if (!mesh.fixed[n]) all.push_back(n);
  return {all};
}

}  // namespace hexsmooth
