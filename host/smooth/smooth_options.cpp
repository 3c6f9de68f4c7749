#include "smooth/smooth_options.hpp"

extern "C" {
#include "common/node_ops.h"
}

namespace hexsmooth {

static_assert(HS_OBJECTIVE_AFFECTED_CORNERS == SmoothPlan{}.objective_mode,
              "a default plan is the guarded method's");

SmoothPlan SmoothPlan::from(const SmoothOptions& o) {
  const bool paper = o.method == Method::kPaper;
  SmoothPlan p;
  p.method = o.method;
  p.laplace_passes = o.laplace_iters < 0 ? (paper ? 2 : 200) : o.laplace_iters;
  p.guarded_laplace = !paper;
  p.laplace_tol = o.laplace_tol;
  p.laplace_retry = o.laplace_retry;
  p.opt_passes = o.opt_iters < 0 ? (paper ? 3 : 100) : o.opt_iters;
  p.threshold = o.threshold < 0 ? (paper ? 0.2 : 0.6) : o.threshold;  // NaN stays NaN, as before
  p.worst_first = !paper;
  p.surface_opt = o.surface_opt;
  p.colour_sub_passes = !paper;
  p.objective_mode = paper ? HS_OBJECTIVE_NODE_CORNERS : HS_OBJECTIVE_AFFECTED_CORNERS;
  // The guarded method optimizes the scaled Jacobian itself: with S_f, a move can raise S_f*det
  // while lowering det, and the mesh's minimum Js drops (pave2: 0.395 -> 0.17).
  p.size_factor = o.size_factor < 0 ? paper : o.size_factor == 1;
  p.target_size = o.target_size;
  p.eps_rel = o.eps_rel;
  p.line_search_steps = o.line_search_steps;
  return p;
}

SmoothOptions SmoothOptions::resolved() const {
  const SmoothPlan p = plan();
  SmoothOptions o = *this;
  o.laplace_iters = p.laplace_passes;
  o.opt_iters = p.opt_passes;
  o.threshold = p.threshold;
  if (o.size_factor < 0) o.size_factor = p.size_factor ? 1 : 0;
  return o;
}

const char* method_name(Method m) { return m == Method::kPaper ? "paper" : "guarded"; }

bool parse_method(const std::string& name, Method& out) {
  if (name == "paper")
    out = Method::kPaper;
  else if (name == "guarded")
    out = Method::kGuarded;
  else
    return false;
  return true;
}

}  // namespace hexsmooth
