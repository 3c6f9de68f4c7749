#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "backend/backend.hpp"
#include "geometry/geometry.hpp"
#include "parallel/communicator.hpp"
#include "smooth/smooth_options.hpp"
#include "smooth/smoother.hpp"

namespace hexsmooth {

struct QualityArgs {
  std::string mesh;
  bool json = false;
  double threshold = 0.2;
  std::string histogram_svg;
  std::string metrics;  // per-hex metrics, .csv or .npy
};

struct MergeArgs {
  std::string base, output;  // pieces BASE.P.R
  bool checksum = false;
};

struct TessellateArgs {
  std::string geometry, output;  // a spec (.json) -> a binary STL
  int cells = 64;                // grid cells along the longest side
};

struct DevicesArgs {
  bool json = false;
};

struct SmoothArgs {
  std::string input, output;
  SmoothOptions options;
  std::string method = "guarded";
  std::string backend = "auto";
  BackendChoice choice;
  bool checksum = false;
  bool quiet = false;
  bool per_rank = false;  // under mpirun: one Exodus piece per rank instead of one merged file
  bool move_interfaces = false;  // nodes shared by two element blocks may move
  std::string histogram_svg;
  std::string metrics;  // per-hex metrics of the result, .csv or .npy
};

// Grid placements `mesh` may try (--grid-tries): the centred grid, then shifts of it
// (mesh_command.cpp's table).
constexpr int kGridPlacements = 8;
// Finer grids `mesh` may try (--refine-tries) where no placement of the cell asked meets the bar.
constexpr int kMaxRefinements = 4;

struct MeshArgs {
  std::string geometry;  // empty: the built-in default part
  std::string output;
  double cell_size = 0;
  int cells = 0;
  bool no_smooth = false;
  bool fix_boundary = false;  // the boundary stays where generation put it
  std::string surface_opt = "on";
  std::string decomp = "grid";   // under mpirun: grid blocks or metis
  int procs[3] = {0, 0, 0};      // grid blocks per axis (0: from the rank count)
  SmoothArgs smooth;             // the smoothing options (input/output unused)
  double min_quality = 0.2;      // the bar: every hex's Js at least this (and none inverted)
  double feature_angle = 35;     // STL: sharp edges (curves) beyond this dihedral angle, degrees
  ImageOptions image;            // .npy: voxel size, origin, void, removed labels, islands
  std::string void_label = "0";  // --void: a label or "none"
  bool json = false;             // one JSON object instead of the summary
  int grid_tries = kGridPlacements;    // placements tried until one meets the bar (1: centred only)
  int refine_tries = kMaxRefinements;  // finer grids tried after the placements (0: the cell asked)
  std::array<double, 3> grid_shift{0, 0, 0};  // --grid-shift: this placement only, in cells
  bool grid_shift_given = false;
};

// Shared by the commands that smooth: option checks, the run with a progress line, the phase table.
void resolve_smooth_args(SmoothArgs& a, const Communicator& comm);
// The same for `mesh`: the smoothing options, --surface-opt, one of --cells / --cell-size.
void resolve_mesh_args(MeshArgs& a, const Communicator& comm);
// The block interface rule of `smooth` on a file: nodes shared by hexes of two or more element
// blocks are fixed, whatever the file's fixed array says, unless a.move_interfaces. Returns the
// summary's words for them ("" for a mesh of one block).
std::string fix_block_interfaces(HexMesh& mesh, const SmoothArgs& a);
// The backend that ran, in the summary's words: "opencl", or "reference (auto: ...)" where
// --backend auto chose it.
std::string backend_words(const SmoothReport& rep);
// In a distributed run (parallel set) only the speaker (rank 0) shows progress.
SmoothReport smooth_with_progress(HexMesh& mesh, const SmoothPlan& plan, const SmoothArgs& a,
                                  const BoundaryModel* model = nullptr,
                                  const ParallelSetup* parallel = nullptr, bool speaker = true);
void print_phases(const std::vector<std::pair<std::string, double>>& before,
                  const SmoothReport& rep,
                  const std::vector<std::pair<std::string, double>>& after);

// The file name without its folders (a histogram's title).
std::string base_name(const std::string& path);

// Writes a small text file (an SVG picture) through a temporary file and a rename.
void write_text_atomically(const std::string& path, const std::string& text);

// Each returns the process exit code; bad input surfaces as InputError. `smooth` and `mesh` run on
// the ranks of comm: a serial run is a run on one rank (SerialCommunicator).
int run_quality(const QualityArgs& args);
int run_smooth(SmoothArgs args, Communicator& comm);
int run_devices(const DevicesArgs& args);
int run_mesh(MeshArgs args, Communicator& comm);
int run_merge(const MergeArgs& args);
int run_tessellate(const TessellateArgs& args);

}  // namespace hexsmooth
