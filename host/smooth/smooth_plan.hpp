// host/smooth: the smoothing plan: every setting of a smoothing run, resolved once from the user's
// SmoothOptions (whose -1 fields mean "the method's default") into plain values. The schedule
// (smoother.cpp) and the backends read only the plan.
#pragma once

#include <string>

namespace hexsmooth {

enum class Method {
  kPaper,    // the paper as written: plain Jacobi Laplacian, then Jacobi optimization of the
             // node's own corners with the size factor, threshold 0.2
  kGuarded,  // default: colour sub-passes (no two nodes of a hex move together), "smart" Laplacian
             // that keeps only moves that do not lower the local minimum, optimization of every
             // corner a node moves, higher threshold
};

const char* method_name(Method m);
bool parse_method(const std::string& name, Method& out);

struct SmoothOptions;

// A default plan is the guarded method's (SmoothPlan::from(SmoothOptions{})).
struct SmoothPlan {
  Method method = Method::kGuarded;  // what the switches below were made from (for reports)

  // Laplacian phase.
  int laplace_passes = 200;  // at most
  // Guarded: plain passes in blocks, each kept only if the mesh-wide (inverted, min Js) does not
  // get worse, then smart passes; the phase stops once converged (largest relative move below
  // laplace_tol). Off (paper): laplace_passes plain passes.
  bool guarded_laplace = true;
  double laplace_tol = 1e-4;
  // Guarded: after a refused plain block the rest are smart passes (false), or every block tries
  // plain passes, then guarded ones (smart only near bad hexes), then smart ones (true).
  bool laplace_retry = false;

  // Optimization phase.
  int opt_passes = 100;     // at most, per threshold and stage
  double threshold = 0.6;   // Js at or below which a hex is targeted
  bool worst_first = true;  // with a geometry: hexes up to 0.3 first, then up to the threshold
  bool surface_opt = true;  // with a geometry: a second stage moves surface and curve nodes too

  // Sub-passes: the free nodes in colours (no two nodes of a hex share one) for the smart and
  // optimization passes; off (paper): all free nodes in one set.
  bool colour_sub_passes = true;

  // The per-node operations (kernels/common/node_ops.h).
  int objective_mode = 1;     // HS_OBJECTIVE_AFFECTED_CORNERS; paper: HS_OBJECTIVE_NODE_CORNERS
  bool size_factor = false;   // S_f (eq. 4) in the optimization objective
  double target_size = 0;     // S_t of eq. 5: > 0 a constant, 0 each node's mean edge length
  double eps_rel = 1e-6;      // gradient offset over the node's mean edge length
  int line_search_steps = 6;  // binary-chop trials per node and pass

  // Internal, not an option: passes evaluate only the nodes whose inputs changed
  // (kernels/common/active_set.h); off, every node of every pass, for the tests that compare.
  bool active_sets = true;

  // The one place where an option left at -1 gets its method's value (smooth_options.cpp).
  static SmoothPlan from(const SmoothOptions& options);
};

}  // namespace hexsmooth
