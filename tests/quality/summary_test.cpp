#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "mesh/structured_grid.hpp"
#include "quality/quality.hpp"

namespace hexsmooth {
namespace {

TEST(QualitySummary, CountsHistogramAndWorst) {
  HexMesh mesh = make_perturbed_grid(7, 9, 11, 0.7, 3);
  const std::vector<double> js = hex_scaled_jacobians(mesh);
  const QualitySummary q = summarize(mesh, js, 0.2, 5);
  EXPECT_EQ(q.hexes, 7 * 9 * 11);
  EXPECT_EQ(q.min_js, *std::min_element(js.begin(), js.end()));
  EXPECT_EQ(q.inverted, std::count_if(js.begin(), js.end(), [](double v) { return v <= 0; }));
  EXPECT_EQ(q.below_threshold,
            std::count_if(js.begin(), js.end(), [](double v) { return v < 0.2; }));
  EXPECT_EQ(std::accumulate(q.histogram.begin(), q.histogram.end(), int64_t{0}), q.hexes);
  EXPECT_EQ(q.histogram[0], q.inverted);
  ASSERT_EQ(q.worst.size(), 5u);
  EXPECT_EQ(q.worst[0].second, q.min_js);
  for (size_t i = 1; i < q.worst.size(); ++i) EXPECT_LE(q.worst[i - 1].second, q.worst[i].second);
  const double mean = std::accumulate(js.begin(), js.end(), 0.0) / js.size();
  EXPECT_NEAR(q.mean_js, mean, 1e-9);
}

TEST(QualitySummary, IndependentOfStorageOrder) {
  HexMesh mesh = make_perturbed_grid(5, 6, 7, 0.6, 11);
  std::vector<int32_t> nodes(mesh.num_nodes()), hexes(mesh.num_hexes());
  std::iota(nodes.begin(), nodes.end(), 0);
  std::iota(hexes.begin(), hexes.end(), 0);
  std::mt19937 rng(5);
  std::shuffle(nodes.begin(), nodes.end(), rng);
  std::shuffle(hexes.begin(), hexes.end(), rng);
  const HexMesh other = permuted(mesh, nodes, hexes);
  const QualitySummary a = summarize(mesh, hex_scaled_jacobians(mesh), 0.2);
  const QualitySummary b = summarize(other, hex_scaled_jacobians(other), 0.2);
  EXPECT_EQ(a.mean_js, b.mean_js);  // exact: fixed-point integer sum
  EXPECT_EQ(a.min_js, b.min_js);
  EXPECT_EQ(a.histogram, b.histogram);
  EXPECT_EQ(a.worst, b.worst);
}

TEST(QualitySummary, JsonAndSvgCarryTheFigures) {
  HexMesh mesh = make_perturbed_grid(3, 3, 3, 0.8, 1);
  const QualitySummary q = summarize(mesh, hex_scaled_jacobians(mesh), 0.2);
  const std::string json = quality_json(q);
  EXPECT_NE(json.find("\"hexes\": 27"), std::string::npos) << json;
  EXPECT_NE(json.find("\"inverted\": " + std::to_string(q.inverted)), std::string::npos) << json;
  const std::string svg = histogram_svg("a & b", q, &q);
  EXPECT_NE(svg.find(">&lt;= 0</text>"), std::string::npos) << "labels must be XML-escaped";
  EXPECT_NE(svg.find("a &amp; b"), std::string::npos);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(std::count(svg.begin(), svg.end(), '\n') > 20, true);
}

}  // namespace
}  // namespace hexsmooth

namespace hexsmooth {
namespace {

// What a distributed run does: each rank summarizes its hexes, rank 0 combines; the same figures,
// to the bit, as summarizing the whole mesh.
TEST(QualitySummary, PartsCombineToTheWhole) {
  const HexMesh mesh = make_perturbed_grid(7, 9, 11, 0.7, 3);
  const std::vector<double> js = hex_scaled_jacobians(mesh);
  const QualitySummary whole = summarize(mesh, js, 0.2);
  std::vector<QualitySummary> parts;
  for (int p = 0; p < 3; ++p) {  // hexes h with h % 3 == p
    std::vector<int64_t> gids;
    std::vector<double> mine;
    for (int32_t h = p; h < mesh.num_hexes(); h += 3)
      gids.push_back(mesh.hex_gid[h]), mine.push_back(js[h]);
    parts.push_back(summarize(gids, p == 0 ? mesh.num_nodes() : 0, mine, 0.2));
  }
  const QualitySummary q = combine(parts);
  EXPECT_EQ(q.hexes, whole.hexes);
  EXPECT_EQ(q.nodes, whole.nodes);
  EXPECT_EQ(q.min_js, whole.min_js);
  EXPECT_EQ(q.mean_js, whole.mean_js);  // exact: the fixed-point sums add up
  EXPECT_EQ(q.inverted, whole.inverted);
  EXPECT_EQ(q.below_threshold, whole.below_threshold);
  EXPECT_EQ(q.histogram, whole.histogram);
  EXPECT_EQ(q.worst, whole.worst);
}

}  // namespace
}  // namespace hexsmooth
