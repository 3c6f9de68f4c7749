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
  // Greedy colouring in decreasing priority order: colour(n) = the smallest colour not taken by a
  // neighbour (a node sharing a hex) of higher priority. Evaluated by a depth-first walk from each
  // node in storage order towards its higher-priority neighbours, so every step touches nodes that
  // are close in the mesh (and in memory); the result is the same as sorting by priority.
  const int32_t nn = mesh.num_nodes();
  std::vector<uint64_t> priority(nn);
  for (int32_t n = 0; n < nn; ++n) priority[n] = hash_global_id(mesh.node_gid[n]);
  auto higher = [&](int32_t a, int32_t b) {  // a before b in the greedy order
    return priority[a] != priority[b] ? priority[a] > priority[b]
                                      : mesh.node_gid[a] > mesh.node_gid[b];
  };
  std::vector<int32_t> colour(nn, -1);
  std::vector<uint8_t> used;
  std::vector<int32_t> stack;
  for (int32_t start = 0; start < nn; ++start) {
    if (mesh.fixed[start] || colour[start] >= 0) continue;
    stack.push_back(start);
    while (!stack.empty()) {
      const int32_t n = stack.back();
      bool waiting = false;  // a higher-priority neighbour still needs its colour
      std::fill(used.begin(), used.end(), 0);
      for (int32_t i = adj.nh_offsets[n]; i < adj.nh_offsets[n + 1] && !waiting; ++i) {
        const int32_t* corners = &mesh.hex_nodes[8 * size_t(adj.nh_hexes[i])];
        for (int a = 0; a < 8; ++a) {
          const int32_t m = corners[a];
          if (m == n || mesh.fixed[m] || !higher(m, n)) continue;
          if (colour[m] < 0) {
            stack.push_back(m);
            waiting = true;
            break;
          }
          if (size_t(colour[m]) >= used.size()) used.resize(colour[m] + 1, 0);
          used[colour[m]] = 1;
        }
      }
      if (waiting) continue;
      colour[n] = static_cast<int32_t>(std::find(used.begin(), used.end(), 0) - used.begin());
      stack.pop_back();
    }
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
