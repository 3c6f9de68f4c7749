#include "smooth/smooth_options.hpp"

namespace hexsmooth {

SmoothOptions SmoothOptions::resolved() const {
  SmoothOptions o = *this;
  const bool paper = method == Method::kPaper;
  if (o.laplace_iters < 0) o.laplace_iters = paper ? 2 : 200;
  if (o.opt_iters < 0) o.opt_iters = paper ? 3 : 100;
  // The guarded method optimizes the scaled Jacobian itself: with S_f, a move can raise S_f*det
  // while lowering det, and the mesh's minimum Js drops (pave2: 0.395 -> 0.17).
  if (o.size_factor < 0) o.size_factor = paper ? 1 : 0;
  if (o.threshold < 0) o.threshold = paper ? 0.2 : 0.6;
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
