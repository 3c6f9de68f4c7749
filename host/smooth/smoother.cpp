#include "smooth/smoother.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "backend/backend.hpp"
#include "smooth/colouring.hpp"
#include "util/timing.hpp"

extern "C" {
#include "common/boundary_ops.h"
}

namespace hexsmooth {
namespace {

// Plain Laplacian passes between two checks of the mesh-wide quality (guarded method).
constexpr int kGuardBlock = 4;

void report(const ProgressFn& progress, const char* phase, int pass, int of, int64_t moved,
            const char* extra_name, double extra) {
  if (!progress) return;
  char line[160];
  std::snprintf(line, sizeof line, "%s pass %d/%d: %lld nodes moved, %s %.3g", phase, pass, of,
                (long long)moved, extra_name, extra);
  progress(line);
}

}  // namespace

SmoothReport smooth_mesh(HexMesh& mesh, const SmoothOptions& options, const ProgressFn& progress,
                         const BackendChoice& choice, const BoundaryModel* model,
                         const ParallelSetup* par) {
  const SmoothOptions o = options.resolved();
  const bool paper = o.method == Method::kPaper;
  SmoothReport rep;

  auto t0 = std::chrono::steady_clock::now();
  const MeshAdjacency adj = MeshAdjacency::build(mesh);
  SmoothProblem problem{mesh, adj, {},      {}, {}, model ? *model : BoundaryModel{},
                        {},   {},  nullptr, {}, {}};
  prepare_problem(problem);
  // Sub-passes: with a geometry, curve nodes, then surface nodes, then volume nodes (paper Fig. 2);
  // the guarded method splits each of those by colour for its smart and optimization passes.
  auto colours = par ? par->colours : paper ? single_free_set(mesh) : colour_free_nodes(mesh, adj);
  if (par) {
    problem.parallel = par->hooks;
    problem.owned_node = par->owned_node;
    problem.owned_hex = par->owned_hex;
  }
  rep.colours = static_cast<int>(colours.size());
  for (int kind : {HS_KIND_CURVE, HS_KIND_SURFACE, HS_KIND_VOLUME}) {
    std::vector<int32_t> all;
    for (const auto& colour : colours) {
      std::vector<int32_t> part;
      for (int32_t n : colour)
        if (problem.model.kind[n] == kind) part.push_back(n);
      all.insert(all.end(), part.begin(), part.end());
      // Distributed: every rank runs the same sub-passes (each ends in an exchange), empty or not.
      if (!part.empty() || par) problem.coloured_sets.push_back(std::move(part));
    }
    std::sort(all.begin(), all.end());
    if (!all.empty() || par) problem.plain_sets.push_back(std::move(all));
  }
  if (par) {  // set ids: coloured sets, then plain ones (what the backends pass to the exchange)
    std::vector<std::vector<int32_t>> sets = problem.coloured_sets;
    sets.insert(sets.end(), problem.plain_sets.begin(), problem.plain_sets.end());
    par->hooks->define_sets(sets);
  }
  NodeOpSettings& s = problem.settings;
  s.objective_mode = paper ? HS_OBJECTIVE_NODE_CORNERS : HS_OBJECTIVE_AFFECTED_CORNERS;
  s.size_factor = o.size_factor == 1;
  s.target_size = o.target_size;
  s.eps_rel = o.eps_rel;
  s.line_search_steps = o.line_search_steps;
  auto backend = make_backend(choice, problem, &rep.notice);
  // Global figures in a distributed run, the local ones otherwise.
  ParallelHooks* hooks = par ? par->hooks : nullptr;
  auto global_pass = [&](PassResult r) {
    if (hooks) r.moved = hooks->sum(r.moved), r.max_rel_move2 = hooks->max(r.max_rel_move2);
    return r;
  };
  auto global_quality = [&](QualityStats q) {
    if (hooks) q.min_js = hooks->min(q.min_js), q.inverted = hooks->sum(q.inverted);
    return q;
  };
  auto global_count = [&](int64_t c) { return hooks ? hooks->sum(c) : c; };
  rep.backend = backend->name();
  rep.phases.push_back({"setup", 0, 0, seconds_since(t0)});

  // Laplacian phase. Paper: plain Jacobi passes. Guarded: plain Jacobi passes while each keeps the
  // mesh-wide (inverted, min Js) from getting worse; the first that does is undone and the rest
  // are smart passes that keep only the moves that help locally. Both stop early once converged.
  PhaseReport lap{"laplace"}, smart{"smart-laplace"};
  const double tol2 = o.laplace_tol * o.laplace_tol;
  auto converged = [&](const PassResult& p) {
    return !paper && (p.moved == 0 || p.max_rel_move2 < tol2);
  };
  bool plain = true;
  QualityStats best = paper ? QualityStats{} : global_quality(backend->quality_stats());
  int it = 0;
  bool done = false;
  while (it < o.laplace_iters && !done) {
    t0 = std::chrono::steady_clock::now();
    if (plain && !paper) {
      // A block of plain passes, kept only if the mesh-wide quality did not get worse; checking
      // per block rather than per pass keeps the check's cost (a quality sweep) a fraction.
      backend->save_positions();
      std::vector<PassResult> block;
      while (int(block.size()) < kGuardBlock && it + int(block.size()) < o.laplace_iters) {
        block.push_back(global_pass(backend->laplace_pass(false)));
        if (converged(block.back())) break;
      }
      const QualityStats now = global_quality(backend->quality_stats());
      lap.seconds += seconds_since(t0);
      if (worse_than(now, best)) {
        backend->restore_positions();
        plain = false;  // the same passes again, as smart ones
        continue;
      }
      best = now;
      for (const PassResult& p : block) {
        ++lap.passes, lap.moves += p.moved, ++it;
        report(progress, "laplace", it, o.laplace_iters, p.moved, "largest relative move",
               std::sqrt(p.max_rel_move2));
      }
      done = converged(block.back());
      continue;
    }
    const PassResult pass = global_pass(backend->laplace_pass(!plain && !paper));
    PhaseReport& phase = paper ? lap : smart;
    ++phase.passes, phase.moves += pass.moved, ++it;
    phase.seconds += seconds_since(t0);
    report(progress, paper ? "laplace" : "smart-laplace", it, o.laplace_iters, pass.moved,
           "largest relative move", std::sqrt(pass.max_rel_move2));
    done = converged(pass);
  }
  rep.phases.push_back(lap);
  if (!paper) rep.phases.push_back(smart);

  // Targeted optimization of the nodes near hexes at or below the threshold: volume nodes first,
  // until they stop moving; then, with a geometry and --surface-opt on, surface and curve nodes
  // too. Starting the boundary moves from the volume optimum matters: optimizing both from the
  // start left 5-10 hexes slightly inverted on bracket and rimmed-hole, and no accepted move
  // ever turns a corner negative, so from an untangled state the mesh stays untangled.
  t0 = std::chrono::steady_clock::now();
  PhaseReport opt{"optimize"};
  backend->begin_optimization();
  bool has_boundary = false;
  for (uint8_t k : problem.model.kind) has_boundary |= k == HS_KIND_SURFACE || k == HS_KIND_CURVE;
  if (hooks) has_boundary = hooks->max(has_boundary ? 1.0 : 0.0) > 0;  // every rank, same stages
  const int stages = has_boundary && o.surface_opt ? 2 : 1;
  // With a geometry: first the hexes up to 0.3 only, then up to the threshold. Going straight to
  // 0.6 moved so many nodes at once that the bracket at 64 cells stopped with 4 hexes at -0.004
  // along its concave edge; worst-first ends at 0.52 there (docs/geometry-smoothing.md).
  std::vector<double> ladder = {o.threshold};
  if (has_boundary && !paper && o.threshold > 0.3) ladder = {0.3, o.threshold};
  for (double threshold : ladder)
    for (int stage = 0; stage < stages; ++stage) {
      for (int it = 0; it < o.opt_iters; ++it) {
        const int64_t targets = global_count(backend->mark_targets(threshold, stage == 1));
        if (targets == 0) break;
        const int64_t moved = global_pass(backend->optimize_pass()).moved;
        ++opt.passes;
        opt.moves += moved;
        report(progress, stage ? "optimize(surface)" : "optimize", it + 1, o.opt_iters, moved,
               "targeted nodes", double(targets));
        if (moved == 0) break;
      }
    }
  opt.seconds = seconds_since(t0);
  rep.phases.push_back(opt);

  backend->download(mesh);
  rep.guards_intact = backend->guards_intact();
  return rep;
}

}  // namespace hexsmooth
