#include "parallel/rank_generation.hpp"

#include <algorithm>
#include <cstdlib>

#include "parallel/local_part.hpp"
#include "util/errors.hpp"

namespace hexsmooth {

void grid_blocks(int ranks, const GridSize& s, const int procs[3], int p[3]) {
  p[0] = procs[0], p[1] = procs[1], p[2] = procs[2];
  if (p[0] <= 0 && p[1] <= 0 && p[2] <= 0) {
    int f[3];
    grid_factors(ranks, f[0], f[1], f[2]);
    std::sort(f, f + 3);
    const int n[3] = {s.nx, s.ny, s.nz};
    int axis[3] = {0, 1, 2};  // axes by cell count, fewest first (ties: lower axis first)
    std::stable_sort(axis, axis + 3, [&](int a, int b) { return n[a] < n[b]; });
    for (int i = 0; i < 3; ++i) p[axis[i]] = f[i];
  }
  if (p[0] <= 0 || p[1] <= 0 || p[2] <= 0 || p[0] * p[1] * p[2] != ranks)
    throw InputError("--procs-i/-j/-k " + std::to_string(p[0]) + "x" + std::to_string(p[1]) + "x" +
                     std::to_string(p[2]) + " does not make the " + std::to_string(ranks) +
                     " ranks");
}

// Enough that every node and hex a rank's local part holds (owned hexes, two ghost layers, and
// what the neighbours hold of its nodes) is at least a cell inside the generated region, where
// generation gives the whole mesh's bits (docs/parallel.md); the override is for the test that
// shows why.
int generation_halo() {
  const char* env = std::getenv("HEXSMOOTH_GEN_HALO");
  return env ? std::max(0, std::atoi(env)) : 6;
}

namespace {

std::string blocks_name(const int p[3]) {
  return "grid " + std::to_string(p[0]) + "x" + std::to_string(p[1]) + "x" + std::to_string(p[2]);
}

// Rank r's block of cells (the blocks partition_hexes_grid assigns) and its region.
GenerationPart generation_part(const GridSize& s, const int p[3], int r, Communicator* comm) {
  const int b[3] = {r % p[0], r / p[0] % p[1], r / (p[0] * p[1])}, n[3] = {s.nx, s.ny, s.nz};
  const int halo = generation_halo();
  GenerationPart part;
  part.comm = comm;
  for (int a = 0; a < 3; ++a) {
    // Cell c is in block c * p / n: the first cell of block b is ceil(b * n / p).
    part.owned.lo[a] = int((int64_t(b[a]) * n[a] + p[a] - 1) / p[a]);
    part.owned.hi[a] = int((int64_t(b[a] + 1) * n[a] + p[a] - 1) / p[a]);
    part.region.lo[a] = std::max(0, part.owned.lo[a] - halo);
    part.region.hi[a] = std::min(n[a], part.owned.hi[a] + halo);
  }
  return part;
}

}  // namespace

RankGeneration generate_on_ranks(const Geometry& g, const GridSize& size, const std::string& decomp,
                                 const int procs[3], Communicator& comm) {
  if (decomp != "grid" && decomp != "metis")
    throw InputError("--decomp " + decomp + ": use grid or metis");
  RankGeneration out;
  if (decomp == "metis") {
    out.gen = generate_hex_mesh(g, size);
    out.hex_part = partition_hexes_metis(out.gen.mesh, comm.ranks());
    out.decomposition = "METIS";
    return out;
  }
  int p[3];
  grid_blocks(comm.ranks(), size, procs, p);
  const GenerationPart mine = generation_part(size, p, comm.rank(), &comm);
  out.gen = generate_hex_mesh(g, size, &mine);
  out.hex_part = partition_hexes_grid(out.gen.mesh, size.nx, size.ny, size.nz, p[0], p[1], p[2]);
  out.decomposition =
      blocks_name(p) + " (generated per rank, " + std::to_string(generation_halo()) + "-cell halo)";
  return out;
}

}  // namespace hexsmooth
