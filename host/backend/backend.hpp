#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "backend/sub_passes.hpp"
#include "mesh/boundary_model.hpp"
#include "mesh/hex_mesh.hpp"
#include "parallel/communicator.hpp"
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

// How a Laplacian pass treats a node's move: always kept (plain, the Jacobi sub-passes), kept only
// where hs_laplace_accept allows it (smart, the coloured sub-passes), or smart only at the nodes
// the last mark_targets marked and at boundary nodes, kept elsewhere (guarded, the coloured
// sub-passes; hs_guarded_smart).
enum class LaplaceStep { kPlain, kSmart, kGuarded };

// Runs the passes of the schedule on one device. The node sets (colours) are given once; every
// pass reads old positions and commits all its moves at its end.
class SmoothBackend {
 public:
  virtual ~SmoothBackend() = default;
  virtual const char* name() const = 0;
  // One Laplacian pass. Plain: the Jacobi sub-passes of plain_sets (all free nodes at once; with a
  // geometry curve nodes, then surface nodes, then volume nodes). Smart and guarded: the coloured
  // sub-passes (LaplaceStep). Every sub-pass reads old positions and commits at its end; boundary
  // nodes move to the mean of their entity neighbours, relaxed.
  virtual PassResult laplace_pass(LaplaceStep step) = 0;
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
  kAuto,       // the faster one for the device and the mesh size (opencl_pays_off)
  kReference,  // plain C++ loops on the worker pool (HEXSMOOTH_THREADS)
  kOpenCl,     // kernels on an OpenCL device
};

struct BackendChoice {
  BackendKind kind = BackendKind::kAuto;
  int device = -1;          // -1: HEXSMOOTH_DEVICE or the first fp64 device (auto: fp64 GPU)
  int work_group_size = 0;  // 0: chosen from the device limits
};

bool parse_backend(const std::string& name, BackendKind& out);

// The hex count from which --backend auto runs OpenCL on a GPU (bench/README.md, "backend auto":
// the default part at 8-96 cells, 2-core VM). OpenCL's cost before any work, its start-up
// (0.06-0.19 s) and about 1 ms of launches and reads per pass, came to 0.26-0.74 s; the whole
// reference run (2 threads) took under half of that up to 4,200 hexes, 1.6-3.2x it at 9,164 and
// 16,496 hexes and 4-9x from 21,660 hexes up. Below the threshold even free kernels would gain
// little.
constexpr int64_t kAutoOpenClMinHexes = 20000;

// --backend auto's rule, decided here and nowhere else: OpenCL only when a GPU OpenCL device with
// double precision exists (CL_DEVICE_TYPE_GPU with cl_khr_fp64) and the mesh has at least
// kAutoOpenClMinHexes hexes; otherwise the reference backend. On CPU devices (PoCL) the threaded
// reference backend was faster at every size measured, so there auto means reference. Both
// backends give the same bits: the rule decides the speed only.
bool opencl_pays_off(bool fp64_gpu, int64_t hexes);

// A choice made concrete for one run (never kAuto), and for auto why, in the summary's words
// ("auto: no OpenCL GPU with fp64").
struct ResolvedBackend {
  BackendChoice choice;
  std::string reason;  // empty unless auto decided
};

// Applies opencl_pays_off to a mesh of `hexes` hexes (over every rank) the same way on every rank
// of comm: the GPU test is "every rank has a GPU with fp64" (its named device, --device or
// HEXSMOOTH_DEVICE, or else any of its devices). OpenCL then runs on that GPU, the ranks of one
// machine spread over its GPUs. The size is tested first, so a small run never starts OpenCL.
// Other kinds come back as given. Collective for kAuto (every rank calls it).
ResolvedBackend resolve_backend(const BackendChoice& asked, int64_t hexes, Communicator& comm);

// Each node's mean squared edge length at the given positions (the shared hs_node_mean_edge2):
// the scale of the Laplacian convergence measure, computed once from the input by every backend.
std::vector<double> mean_edge2(const HexMesh& mesh, const MeshAdjacency& adj);

// Builds the chosen backend, which keeps what it needs of the input. kAuto is resolved here for
// this one mesh on one rank (resolve_backend with one_rank()); a distributed run resolves it
// before, over its ranks.
std::unique_ptr<SmoothBackend> make_backend(const BackendChoice& choice, BackendInput input);

std::unique_ptr<SmoothBackend> make_opencl_backend(int device, int work_group_size,
                                                   const BackendInput& input);

std::unique_ptr<SmoothBackend> make_reference_backend(BackendInput input);

}  // namespace hexsmooth
