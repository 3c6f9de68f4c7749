// host/cli: what `smooth` and `mesh` do once they have a mesh: spread it over the ranks, smooth
// it, gather and write the result. On one rank (a serial run) every step is the plain one: the
// local part is the mesh, the summaries are its own, the merged mesh is the smoothed one.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "cli/commands.hpp"
#include "parallel/communicator.hpp"
#include "quality/quality.hpp"

namespace hexsmooth {

using Phases = std::vector<std::pair<std::string, double>>;

struct OutputChoice {
  std::vector<std::string> paths;  // the mesh files rank 0 writes (the pieces go beside paths[0])
  bool per_rank = false;           // each rank writes its Exodus piece instead
  bool checksum = false;
  std::string histogram_svg;  // rank 0 draws the before/after histogram
  std::string metrics;        // rank 0 writes the result's per-hex metrics
  // Rank 0 needs the whole mesh: to write it, or for the checksum or the metrics.
  bool needs_merged() const { return !per_rank || checksum || !metrics.empty(); }
};

// Checks the outputs before any work: mesh files of known formats, or Exodus pieces.
OutputChoice output_choice(const SmoothArgs& a, std::vector<std::string> paths);

struct RankRun {
  SmoothReport report;                             // empty when not smoothed
  QualitySummary before, after;                    // of the whole mesh, on rank 0
  Phases phases_before, phases_after;              // the distributed steps, slowest rank
  HexMesh merged;                                  // on rank 0 when the output needs it
  std::vector<double> merged_js;                   // each merged hex's Js, computed once
  int64_t exchanges = 0, messages = 0, bytes = 0;  // the ghost exchange, over all ranks
};

// Smooths (unless !smooth) the local part of `mesh` given each hex's rank, then writes the pieces
// or gathers the merged mesh on rank 0. `model` (or null) is indexed like `mesh`.
RankRun smooth_on_ranks(const HexMesh& mesh, const std::vector<int32_t>& hex_part,
                        const SmoothPlan& plan, SmoothArgs args, const BoundaryModel* model,
                        bool smooth, const OutputChoice& output, Communicator& comm);

// Rank 0 writes the merged mesh to every path (not with per_rank) and the metrics file.
void write_merged(const RankRun& run, const OutputChoice& output, const Communicator& comm);

// The summary of a run under mpirun, on rank 0. source: what was smoothed (a file or a
// geometry's name), title: the histogram's; decomposition and interfaces in the summary's words.
void print_distributed_run(const RankRun& run, const std::string& source, const std::string& title,
                           const SmoothPlan& plan, const OutputChoice& output,
                           const std::string& decomposition, const std::string& interfaces,
                           int ranks);

}  // namespace hexsmooth
