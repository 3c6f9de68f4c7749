// host/smooth: the smoothing schedule (paper Fig. 2) and the backends that run its passes. The
// schedule decides which passes run on which node sets; a backend runs one pass over old positions
// and commits the moves afterwards, so the result never depends on node, thread or rank order.
//
// SmoothOptions is what the user asked for (-1: the method's default); SmoothPlan::from resolves
// it once into the plan that the schedule and the backends read (smooth/smooth_plan.hpp).
#pragma once

#include <string>

#include "smooth/smooth_plan.hpp"

namespace hexsmooth {

struct SmoothOptions {
  Method method = Method::kGuarded;
  int laplace_iters = -1;     // -1: the method's default
  int opt_iters = -1;         // -1: the method's default
  double threshold = -1;      // Js at or below which a hex is targeted; -1: the method's default
  int line_search_steps = 6;  // binary-chop trials per node and pass
  double target_size =
      0;  // S_t of eq. 5; 0: each node's mean edge length at the optimization's start
  int size_factor = -1;     // 1: S_f (eq. 4) in the optimization objective, 0: not; -1: method's
  double eps_rel = 1e-6;    // gradient offset relative to the node's mean edge length
  bool surface_opt = true;  // optimize surface/curve nodes in their tangent space (with a geometry)
  double laplace_tol = 1e-4;   // smart Laplacian stops when no node moves further (relative)
  bool laplace_retry = false;  // guarded: every block tries plain, guarded, smart (SmoothPlan)

  // The plan these options give (SmoothPlan::from).
  SmoothPlan plan() const { return SmoothPlan::from(*this); }
  // The same options with every -1 filled with the plan's value: kept for the callers that still
  // carry resolved SmoothOptions (host/cli, host/parallel); new code takes plan().
  SmoothOptions resolved() const;
};

}  // namespace hexsmooth
