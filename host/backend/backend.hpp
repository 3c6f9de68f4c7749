#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"

namespace hexsmooth {

// What one (sub-)pass did: moves are counts and a maximum, safe to reduce in any order.
struct PassResult {
  int64_t moved = 0;
  double max_rel_move2 = 0;  // largest squared move over the node's mean squared edge length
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

// Settings of the per-node operations (kernels/common/node_ops.h), fixed for a whole smoothing run.
struct NodeOpSettings {
  int objective_mode = 1;   // HS_OBJECTIVE_NODE_CORNERS or HS_OBJECTIVE_AFFECTED_CORNERS
  bool size_factor = true;  // S_f in the optimization objective
  double target_size = 0;   // constant S_t, or 0 for each node's mean edge length
  double eps_rel = 1e-6;
  int line_search_steps = 6;
};

// Runs the passes of the schedule on one device. The node sets (colours) are given once; every
// pass reads old positions and commits all its moves at its end.
class SmoothBackend {
 public:
  virtual ~SmoothBackend() = default;
  virtual const char* name() const = 0;
  // One Laplacian pass. Plain: one Jacobi pass over every free node (the paper's). Smart: a
  // sub-pass over each node set (colour) in turn, keeping a move only where hs_laplace_accept
  // allows it. Every (sub-)pass reads old positions and commits at its end.
  virtual PassResult laplace_pass(bool smart) = 0;
  // Fixes alpha_max and S_t per node from the current positions (the optimization's start).
  virtual void begin_optimization() = 0;
  // Marks the free nodes of hexes with Js <= threshold plus one layer of hexes; returns their
  // count.
  virtual int64_t mark_targets(double threshold) = 0;
  // One optimization pass: a sub-pass over the marked nodes of each set in turn.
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

// Builds the chosen backend; for kAuto without an fp64 device, the reference one, and *notice says
// so.
std::unique_ptr<SmoothBackend> make_backend(const BackendChoice& choice, const HexMesh& mesh,
                                            const MeshAdjacency& adj,
                                            const std::vector<std::vector<int32_t>>& sets,
                                            const NodeOpSettings& settings, std::string* notice);

std::unique_ptr<SmoothBackend> make_opencl_backend(int device, int work_group_size,
                                                   const HexMesh& mesh, const MeshAdjacency& adj,
                                                   const std::vector<std::vector<int32_t>>& sets,
                                                   const NodeOpSettings& settings);

std::unique_ptr<SmoothBackend> make_reference_backend(const HexMesh& mesh, const MeshAdjacency& adj,
                                                      std::vector<std::vector<int32_t>> sets,
                                                      const NodeOpSettings& settings);

}  // namespace hexsmooth
