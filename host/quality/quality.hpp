// host/quality: per-hex scaled Jacobian over a mesh and its summary (min, mean, counts, histogram,
// worst hexes), printed as a table, as JSON, or drawn as an SVG histogram. Every figure is
// independent of the order hexes are stored in: the mean is an exact fixed-point integer sum.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "mesh/hex_mesh.hpp"

namespace hexsmooth {

std::vector<double> hex_scaled_jacobians(const HexMesh& mesh);

struct QualitySummary {
  int64_t hexes = 0, nodes = 0;
  double min_js = 0, mean_js = 0;
  int64_t inverted = 0;         // Js <= 0
  int64_t below_threshold = 0;  // Js < threshold
  double threshold = 0.2;
  std::vector<int64_t> histogram;                 // bin 0: Js <= 0; bin b: (b-1)/10 < Js <= b/10
  std::vector<std::pair<int64_t, double>> worst;  // (global hex id, Js), worst first
  int64_t js_sum = 0;  // sum of Js in fixed point (exact, so parts of a mesh add up)
};

constexpr int kHistogramBins = 11;

QualitySummary summarize(const HexMesh& mesh, const std::vector<double>& js, double threshold,
                         int worst_count = 10);
// The same from global hex ids and their Js (a rank's owned hexes, say).
QualitySummary summarize(const std::vector<int64_t>& hex_gid, int64_t nodes,
                         const std::vector<double>& js, double threshold, int worst_count = 10);
// Sums summaries of disjoint parts of one mesh (the worst hexes merged, as summarize keeps them).
QualitySummary combine(const std::vector<QualitySummary>& parts, int worst_count = 10);
std::string histogram_label(int bin);

// Per element block of a mesh of several (a labelled image's materials): its hexes, min Js and
// volume (kernels/common/hex_metrics.h's hex volumes summed in hex order). Empty for one block.
struct BlockSummary {
  int64_t id = 0;
  std::string name;
  int64_t hexes = 0;
  double min_js = 0, volume = 0;
};
std::vector<BlockSummary> block_summaries(const HexMesh& mesh, const std::vector<double>& js);
// A table, and a JSON array, of the blocks.
std::string format_blocks(const std::vector<BlockSummary>& blocks);
std::string blocks_json(const std::vector<BlockSummary>& blocks);

std::string format_quality_table(const QualitySummary& q);
std::string format_before_after(const QualitySummary& before, const QualitySummary& after);
std::string quality_json(const QualitySummary& q);
// A bar chart of one or two histograms (before/after) as a standalone SVG document.
std::string histogram_svg(const std::string& title, const QualitySummary& first,
                          const QualitySummary* second);

}  // namespace hexsmooth
