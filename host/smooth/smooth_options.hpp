// host/smooth: the smoothing schedule (paper Fig. 2) and the backends that run its passes. The
// schedule decides which passes run on which node sets; a backend runs one pass over old positions
// and commits the moves afterwards, so the result never depends on node, thread or rank order.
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
  double laplace_tol = 1e-4;  // smart Laplacian stops when no node moves further (relative)

  // Fills every -1 with the method's value.
  SmoothOptions resolved() const;
};

const char* method_name(Method m);
bool parse_method(const std::string& name, Method& out);

}  // namespace hexsmooth
