// SubPassPlan: the sub-pass sets and their ids, coloured first, then plain.
#include "backend/sub_passes.hpp"

#include <gtest/gtest.h>

extern "C" {
#include "common/boundary_ops.h"
}

namespace hexsmooth {
namespace {

std::vector<int> ids(const SubPassPlan& plan, SubPassPlan::Pass pass) {
  std::vector<int> out;
  for (int id : plan.ids(pass)) out.push_back(id);
  return out;
}

TEST(SubPassPlan, ByKindCurvesThenSurfacesThenVolumeColouredFirst) {
  // Nodes 0..6: kinds V S C V S V C; colours {5, 1, 0, 6} and {3, 2, 4}.
  const std::vector<uint8_t> kind = {HS_KIND_VOLUME, HS_KIND_SURFACE, HS_KIND_CURVE,
                                     HS_KIND_VOLUME, HS_KIND_SURFACE, HS_KIND_VOLUME,
                                     HS_KIND_CURVE};
  const SubPassPlan plan = SubPassPlan::by_kind({{5, 1, 0, 6}, {3, 2, 4}}, kind, false);
  using V = std::vector<int32_t>;
  const std::vector<V> want = {{6},    {2},    {1},
                               {4},    {5, 0}, {3},  // coloured: curve, surface, volume, per colour
                               {2, 6}, {1, 4}, {0, 3, 5}};  // plain: per kind, index order
  EXPECT_EQ(plan.sets(), want);
  EXPECT_EQ(ids(plan, SubPassPlan::Pass::kColoured), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(ids(plan, SubPassPlan::Pass::kPlain), (std::vector<int>{6, 7, 8}));
  EXPECT_EQ(plan.nodes(8), (V{0, 3, 5}));
  EXPECT_EQ(plan.largest(), 3u);
}

TEST(SubPassPlan, EmptySetsOnlyWhereKept) {
  const std::vector<uint8_t> kind(4, HS_KIND_VOLUME);
  const SubPassPlan serial = SubPassPlan::by_kind({{0, 2}, {1, 3}}, kind, false);
  EXPECT_EQ(serial.ids(SubPassPlan::Pass::kColoured).size(), 2);
  EXPECT_EQ(serial.ids(SubPassPlan::Pass::kPlain).size(), 1);
  // A distributed run keeps every (kind, colour) set, empty or not: every rank runs the same.
  const SubPassPlan ranks = SubPassPlan::by_kind({{0, 2}, {1, 3}}, kind, true);
  EXPECT_EQ(ranks.ids(SubPassPlan::Pass::kColoured).size(), 6);
  EXPECT_EQ(ranks.ids(SubPassPlan::Pass::kPlain).size(), 3);
  EXPECT_TRUE(ranks.nodes(0).empty());
  EXPECT_EQ(ranks.nodes(ranks.count() - 1), (std::vector<int32_t>{0, 1, 2, 3}));
  EXPECT_EQ(SubPassPlan::kAllNodes, -1);  // what host/parallel's exchange takes for every node
}

}  // namespace
}  // namespace hexsmooth
