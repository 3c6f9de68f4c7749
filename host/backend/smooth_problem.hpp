// host/backend: the earlier positional form of a backend's input, kept only because
// bench/kernel_bench.cpp still builds one by position (SmoothProblem{mesh, adj, plain, coloured,
// {}, ...}). New code builds a BackendInput by name (backend.hpp). Remove this header once the
// benchmark does too.
#pragma once

#include "backend/backend.hpp"

namespace hexsmooth {

// The per-node settings as the benchmark passes them ({}: these defaults).
struct NodeOpSettings {
  int objective_mode = 1;  // HS_OBJECTIVE_NODE_CORNERS or HS_OBJECTIVE_AFFECTED_CORNERS
  bool size_factor = true;
  double target_size = 0;
  double eps_rel = 1e-6;
  int line_search_steps = 6;
};

struct SmoothProblem {
  const HexMesh& mesh;
  const MeshAdjacency& adj;
  std::vector<std::vector<int32_t>> plain_sets;
  std::vector<std::vector<int32_t>> coloured_sets;
  NodeOpSettings settings;
  BoundaryModel model;
  std::vector<int32_t> gn_offsets, gn_nodes;
  ParallelHooks* parallel = nullptr;
  std::vector<uint8_t> owned_node, owned_hex;
};

// Completes the model and builds the entity neighbours (complete_model, entity_neighbours).
void prepare_problem(SmoothProblem& problem);

// make_backend on the BackendInput with the same contents.
std::unique_ptr<SmoothBackend> make_backend(const BackendChoice& choice,
                                            const SmoothProblem& problem, std::string* notice);

}  // namespace hexsmooth
