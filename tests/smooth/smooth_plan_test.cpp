// SmoothPlan: the options resolved once. The method's defaults fill the -1 fields, given values
// stay, a default plan is the guarded method's, and the CLI's resolved() options give the same
// plan.
#include <gtest/gtest.h>

#include "smooth/smooth_options.hpp"

namespace hexsmooth {
namespace {

void expect_same(const SmoothPlan& a, const SmoothPlan& b) {
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(a.laplace_passes, b.laplace_passes);
  EXPECT_EQ(a.guarded_laplace, b.guarded_laplace);
  EXPECT_EQ(a.laplace_tol, b.laplace_tol);
  EXPECT_EQ(a.opt_passes, b.opt_passes);
  EXPECT_EQ(a.threshold, b.threshold);
  EXPECT_EQ(a.worst_first, b.worst_first);
  EXPECT_EQ(a.surface_opt, b.surface_opt);
  EXPECT_EQ(a.colour_sub_passes, b.colour_sub_passes);
  EXPECT_EQ(a.objective_mode, b.objective_mode);
  EXPECT_EQ(a.size_factor, b.size_factor);
  EXPECT_EQ(a.target_size, b.target_size);
  EXPECT_EQ(a.eps_rel, b.eps_rel);
  EXPECT_EQ(a.line_search_steps, b.line_search_steps);
}

TEST(SmoothPlan, DefaultPlanIsTheGuardedMethods) {
  const SmoothPlan p = SmoothOptions{}.plan();
  expect_same(SmoothPlan{}, p);
  EXPECT_EQ(p.laplace_passes, 200);
  EXPECT_EQ(p.opt_passes, 100);
  EXPECT_EQ(p.threshold, 0.6);
  EXPECT_FALSE(p.size_factor);
  EXPECT_EQ(p.objective_mode, 1);  // HS_OBJECTIVE_AFFECTED_CORNERS
  EXPECT_TRUE(p.guarded_laplace && p.worst_first && p.colour_sub_passes);
}

TEST(SmoothPlan, PaperMethodAsWritten) {
  SmoothOptions o;
  o.method = Method::kPaper;
  const SmoothPlan p = o.plan();
  EXPECT_EQ(p.laplace_passes, 2);
  EXPECT_EQ(p.opt_passes, 3);
  EXPECT_EQ(p.threshold, 0.2);
  EXPECT_TRUE(p.size_factor);
  EXPECT_EQ(p.objective_mode, 0);  // HS_OBJECTIVE_NODE_CORNERS
  EXPECT_FALSE(p.guarded_laplace || p.worst_first || p.colour_sub_passes);
}

TEST(SmoothPlan, GivenValuesStay) {
  SmoothOptions o;
  o.method = Method::kPaper;
  o.laplace_iters = 0, o.opt_iters = 7, o.threshold = 0.45, o.size_factor = 0;
  o.target_size = 2.5, o.eps_rel = 1e-7, o.line_search_steps = 9, o.surface_opt = false;
  o.laplace_tol = 1e-3;
  const SmoothPlan p = o.plan();
  EXPECT_EQ(p.laplace_passes, 0);
  EXPECT_EQ(p.opt_passes, 7);
  EXPECT_EQ(p.threshold, 0.45);
  EXPECT_FALSE(p.size_factor);
  EXPECT_EQ(p.target_size, 2.5);
  EXPECT_EQ(p.eps_rel, 1e-7);
  EXPECT_EQ(p.line_search_steps, 9);
  EXPECT_FALSE(p.surface_opt);
  EXPECT_EQ(p.laplace_tol, 1e-3);
}

TEST(SmoothPlan, ResolvedOptionsGiveTheSamePlan) {
  for (Method m : {Method::kGuarded, Method::kPaper})
    for (int size_factor : {-1, 0, 1}) {
      SmoothOptions o;
      o.method = m, o.size_factor = size_factor;
      const SmoothOptions r = o.resolved();
      EXPECT_GE(r.laplace_iters, 0);
      EXPECT_GE(r.opt_iters, 0);
      EXPECT_GE(r.threshold, 0);
      EXPECT_GE(r.size_factor, 0);
      expect_same(o.plan(), r.plan());
    }
}

}  // namespace
}  // namespace hexsmooth
