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

std::vector<std::vector<int32_t>> colour_free_nodes(const HexMesh& m,
                                                    const std::vector<uint8_t>& owned_node,
                                                    ParallelHooks& hooks) {
  const int32_t nn = m.num_nodes();
  const MeshAdjacency adj = MeshAdjacency::build(m);
  std::vector<uint64_t> priority(nn);
  for (int32_t n = 0; n < nn; ++n) priority[n] = hash_global_id(m.node_gid[n]);
  auto higher = [&](int32_t a, int32_t b) {
    return priority[a] != priority[b] ? priority[a] > priority[b] : m.node_gid[a] > m.node_gid[b];
  };
  // Colours travel through the coordinate exchange as small integers held exactly in doubles.
  std::vector<double> colour(nn, -1), unused_y(nn, 0), unused_z(nn, 0);
  std::vector<int32_t> pending;
  for (int32_t n = 0; n < nn; ++n)
    if (owned_node[n] && !m.fixed[n]) pending.push_back(n);
  std::vector<uint8_t> used;
  while (hooks.sum(int64_t(pending.size())) > 0) {
    std::vector<std::pair<int32_t, int32_t>> ready;
    std::vector<int32_t> waiting;
    for (int32_t n : pending) {
      bool blocked = false;
      std::fill(used.begin(), used.end(), 0);
      for (int32_t i = adj.nh_offsets[n]; i < adj.nh_offsets[n + 1] && !blocked; ++i) {
        const int32_t* corners = &m.hex_nodes[8 * size_t(adj.nh_hexes[i])];
        for (int a = 0; a < 8 && !blocked; ++a) {
          const int32_t q = corners[a];
          if (q == n || m.fixed[q] || !higher(q, n)) continue;
          if (colour[q] < 0) {
            blocked = true;
            break;
          }
          const size_t c = size_t(colour[q]);
          if (c >= used.size()) used.resize(c + 1, 0);
          used[c] = 1;
        }
      }
      if (blocked)
        waiting.push_back(n);
      else
        ready.push_back({n, int32_t(std::find(used.begin(), used.end(), 0) - used.begin())});
    }
    for (const auto& [n, c] : ready) colour[n] = c;
    pending.swap(waiting);
    hooks.exchange(colour, unused_y, unused_z);
  }
  std::vector<std::vector<int32_t>> sets;
  for (int32_t n = 0; n < nn; ++n) {
    if (!owned_node[n] || colour[n] < 0) continue;
    const size_t c = size_t(colour[n]);
    if (c >= sets.size()) sets.resize(c + 1);
    sets[c].push_back(n);
  }
  // Every rank runs every colour's sub-pass (and its exchange), even with no node of it.
  sets.resize(size_t(hooks.max(double(sets.size()))));
  return sets;
}

std::vector<std::vector<int32_t>> single_free_set(const HexMesh& mesh) {
  std::vector<int32_t> all;
  for (int32_t n = 0; n < mesh.num_nodes(); ++n)
    if (!mesh.fixed[n]) all.push_back(n);
  return {all};
}

}  // namespace hexsmooth
