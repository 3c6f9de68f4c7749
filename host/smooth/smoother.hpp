#pragma once

#include <functional>
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"
#include "smooth/smooth_options.hpp"

namespace hexsmooth {

struct PhaseReport {
  std::string name;
  int passes = 0;
  int64_t moves = 0;
  double seconds = 0;
};

struct SmoothReport {
  std::vector<PhaseReport> phases;
  int colours = 0;
};

// Called with one line of progress per pass ("laplace 12/200 ...").
using ProgressFn = std::function<void(const std::string&)>;

// Runs the schedule of paper Fig. 2 (volume nodes; fixed nodes never move) on the mesh in place.
SmoothReport smooth_mesh(HexMesh& mesh, const SmoothOptions& options,
                         const ProgressFn& progress = {});

}  // namespace hexsmooth
