#pragma once

#include <functional>
#include <string>
#include <vector>

#include "backend/backend.hpp"
#include "mesh/hex_mesh.hpp"
#include "smooth/smooth_options.hpp"

namespace hexsmooth {

struct PhaseReport {
  std::string name;
  int passes = 0;
  int64_t moves = 0;
  double seconds = 0;
  int64_t visited = 0;  // node evaluations (active sets skip the rest)
};

struct SmoothReport {
  std::vector<PhaseReport> phases;
  int colours = 0;
  std::string backend;         // which backend ran
  std::string backend_reason;  // what --backend auto decided by ("auto: ..."); empty otherwise
  bool guards_intact = true;   // no kernel wrote past a buffer
  // Constraint release (smooth/constraint_release.hpp): per local node its ReleaseLevel (empty
  // when nothing was released), how many nodes left their entity (owned ones, over every rank)
  // and the largest distance from it, in cell sizes.
  std::vector<uint8_t> released;
  int64_t released_nodes = 0;
  double release_distance = 0;
  // The largest distance of a surface or curve node that kept its entity from it, in cell sizes
  // (-1: not measured, without a geometry).
  double held_distance = -1;
  // Surface and curve nodes whose projection onto their entity did not converge (such as an
  // image's nodes where a field is flat), so in neither distance, over every rank.
  int64_t unmeasured_nodes = 0;
};

// Called with one line of progress per pass ("laplace 12/200 ...").
using ProgressFn = std::function<void(const std::string&)>;

// A rank's share of a distributed run (host/parallel): its ghost exchange (and through it the
// communicator) and what it owns (local indices). On one rank: no neighbours, everything owned.
struct ParallelSetup {
  GhostExchange* exchange = nullptr;
  std::vector<uint8_t> owned_node, owned_hex;
};

// Runs the schedule of paper Fig. 2 (fixed nodes never move) on the mesh in place. The backend
// defaults to the reference one; the CLI passes the user's choice. kAuto is decided once, from
// the hexes over every rank (resolve_backend), and the report says what it chose and why.
// With a model (a generated mesh's geometry), curve and surface nodes slide on their entities.
// With a parallel setup, the mesh is a rank's local part; only owned nodes move.
SmoothReport smooth_mesh(HexMesh& mesh, const SmoothPlan& plan, const ProgressFn& progress = {},
                         const BackendChoice& backend = {BackendKind::kReference},
                         const BoundaryModel* model = nullptr,
                         const ParallelSetup* parallel = nullptr);

// The same with the plan of these options (SmoothPlan::from).
SmoothReport smooth_mesh(HexMesh& mesh, const SmoothOptions& options,
                         const ProgressFn& progress = {},
                         const BackendChoice& backend = {BackendKind::kReference},
                         const BoundaryModel* model = nullptr,
                         const ParallelSetup* parallel = nullptr);

}  // namespace hexsmooth
