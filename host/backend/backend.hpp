#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "backend/sub_passes.hpp"
#include "mesh/boundary_model.hpp"
#include "mesh/hex_mesh.hpp"
#include "parallel/ghost_exchange.hpp"
#include "smooth/smooth_plan.hpp"

namespace hexsmooth {

// What one (sub-)pass did: moves are counts and a maximum, safe to reduce in any order.
struct PassResult {
  int64_t moved = 0;
  double max_rel_move2 = 0;  // largest squared move over the node's mean squared edge length
  int64_t visited = 0;       // nodes evaluated (the others' inputs had not changed: active sets)
};

// Mesh-wide quality from the device: a minimum and a count, safe to reduce in any order.
struct QualityStats {
  double min_js = 1;
  int64_t inverted = 0;  // hexes with Js <= 0
};

// Lexicographic: fewer inverted hexes first, then a higher minimum.
inline bool worse_than(const QualityStats& a, const QualityStats& b) {
  return a.inverted != b.inverted ? a.inverted > b.inverted : a.min_js < b.min_js;
}

// The neighbours of each surface or curve node on its entity, CSR in canonical order: a surface
// node's neighbours on the boundary, a curve node's on its curve or a vertex (none unless exactly
// two: the node then keeps its place in Laplacian passes). Volume nodes have none.
struct EntityNeighbours {
  std::vector<int32_t> offsets, nodes;
};

// A model for every node: the given one, or (model null or without kinds) all volume nodes; an
// empty program gets one instruction's room that no volume node reads.
BoundaryModel complete_model(const BoundaryModel* model, int32_t num_nodes);
EntityNeighbours entity_neighbours(const BoundaryModel& model, const MeshAdjacency& adj);

// Everything a backend needs, fixed for a smoothing run, set by name:
//   BackendInput in(mesh, adj);
//   in.plan = plan, in.sub_passes = ..., in.model = complete_model(...), ...
struct BackendInput {
  BackendInput(const HexMesh& mesh_, const MeshAdjacency& adj_) : mesh(mesh_), adj(adj_) {}
  const HexMesh& mesh;       // start positions, connectivity, fixed flags; outlives the backend
  const MeshAdjacency& adj;  // likewise
  SmoothPlan plan;           // the backends read its per-node settings
  SubPassPlan sub_passes;
  BoundaryModel model;      // complete (complete_model): a kind for every node
  EntityNeighbours entity;  // of model (entity_neighbours)
  // A distributed run (host/parallel): the ghost exchange after each sub-pass (its set ids those
  // of sub_passes), and what this rank counts (empty: everything).
  GhostExchange* parallel = nullptr;
  std::vector<uint8_t> owned_node, owned_hex;
};

// Runs the passes of the schedule on one device. The node sets (colours) are given once; every
// pass reads old positions and commits all its moves at its end.
class SmoothBackend {
 public:
  virtual ~SmoothBackend() = default;
  virtual const char* name() const = 0;
  // One Laplacian pass. Plain: the Jacobi sub-passes of plain_sets (all free nodes at once; with a
  // geometry curve nodes, then surface nodes, then volume nodes). Smart: the coloured sub-passes,
  // keeping a move only where hs_laplace_accept allows it. Every sub-pass reads old positions and
  // commits at its end; boundary nodes move to the mean of their entity neighbours, relaxed.
  virtual PassResult laplace_pass(bool smart) = 0;
  // Fixes alpha_max and S_t per node from the current positions (the optimization's start).
  virtual void begin_optimization() = 0;
  // Marks the free nodes of hexes with Js <= threshold plus one layer of hexes; returns their
  // count.
  // boundary_nodes: surface and curve nodes too (with a geometry); else volume nodes only.
  virtual int64_t mark_targets(double threshold, bool boundary_nodes) = 0;
  // One optimization pass: a sub-pass over the marked nodes of each coloured set in turn.
  virtual PassResult optimize_pass() = 0;
  virtual std::vector<double> hex_quality() = 0;
  virtual QualityStats quality_stats() = 0;
  // A copy of the coordinates to go back to when a pass made things worse.
  virtual void save_positions() = 0;
  virtual void restore_positions() = 0;
  // Copies the current coordinates into the mesh.
  virtual void download(HexMesh& mesh) = 0;
  // False when a kernel wrote past the end of a buffer (guard regions behind device buffers).
  virtual bool guards_intact() { return true; }
};

enum class BackendKind {
  kAuto,       // opencl where a device has fp64, else reference with a notice
  kReference,  // plain C++ loops
  kOpenCl,     // kernels on an OpenCL device
};

struct BackendChoice {
  BackendKind kind = BackendKind::kAuto;
  int device = -1;          // -1: HEXSMOOTH_DEVICE or the first fp64 device
  int work_group_size = 0;  // 0: chosen from the device limits
};

bool parse_backend(const std::string& name, BackendKind& out);

// Each node's mean squared edge length at the given positions (the shared hs_node_mean_edge2):
// the scale of the Laplacian convergence measure, computed once from the input by every backend.
std::vector<double> mean_edge2(const HexMesh& mesh, const MeshAdjacency& adj);

// Builds the chosen backend, which keeps what it needs of the input; for kAuto without an fp64
// device, the reference one, and *notice says so.
std::unique_ptr<SmoothBackend> make_backend(const BackendChoice& choice, BackendInput input,
                                            std::string* notice);

std::unique_ptr<SmoothBackend> make_opencl_backend(int device, int work_group_size,
                                                   const BackendInput& input);

std::unique_ptr<SmoothBackend> make_reference_backend(BackendInput input);

}  // namespace hexsmooth

