// The schedule of paper Fig. 2 in named steps: the sub-pass sets and the backend's input, the
// Laplacian phase (the paper's plain passes, or the guarded blocks and smart passes), the targeted
// optimization. Every setting comes from the SmoothPlan; the backend runs the passes.
#include "smooth/smoother.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "backend/backend.hpp"
#include "smooth/colouring.hpp"
#include "smooth/constraint_release.hpp"
#include "util/timing.hpp"

extern "C" {
#include "common/boundary_ops.h"
}

namespace hexsmooth {
namespace {

// Laplacian passes between two checks of the mesh-wide quality (guarded method).
constexpr int kGuardBlock = 4;
// Guarded passes take the smart acceptance at the nodes of hexes at or below this Js, plus one
// layer of hexes (mark_targets).
constexpr double kGuardJs = 0.2;
// With a geometry and worst_first: the optimization first targets the hexes up to this Js.
constexpr double kWorstFirstThreshold = 0.3;

using Clock = std::chrono::steady_clock;

void report(const ProgressFn& progress, const char* phase, int pass, int of, int64_t moved,
            const char* extra_name, double extra) {
  if (!progress) return;
  char line[160];
  std::snprintf(line, sizeof line, "%s pass %d/%d: %lld nodes moved, %s %.3g", phase, pass, of,
                (long long)moved, extra_name, extra);
  progress(line);
}

void report_laplace(const ProgressFn& progress, const char* phase, int pass, int of,
                    const PassResult& r) {
  report(progress, phase, pass, of, r.moved, "largest relative move", std::sqrt(r.max_rel_move2));
}

// The figures of the whole mesh: over every rank in a distributed run (counts summed, extremes
// combined, exact in any order), the local ones otherwise.
class Global {
 public:
  explicit Global(Communicator& comm) : comm_(comm) {}
  PassResult pass(PassResult r) const {
    r.moved = comm_.sum(r.moved), r.max_rel_move2 = comm_.max(r.max_rel_move2);
    r.visited = comm_.sum(r.visited);
    return r;
  }
  QualityStats quality(QualityStats q) const {
    q.min_js = comm_.min(q.min_js), q.inverted = comm_.sum(q.inverted);
    return q;
  }
  int64_t count(int64_t c) const { return comm_.sum(c); }
  double max(double v) const { return comm_.max(v); }
  bool any(bool b) const { return comm_.any(b); }

 private:
  Communicator& comm_;
};

// The free nodes' colours (of those this rank owns, in a distributed run), or one set of every
// free node without colour sub-passes (the paper).
std::vector<std::vector<int32_t>> free_node_colours(const HexMesh& mesh, const MeshAdjacency& adj,
                                                    const SmoothPlan& plan,
                                                    const ParallelSetup* par) {
  if (!plan.colour_sub_passes) return single_free_set(mesh, par ? &par->owned_node : nullptr);
  if (par) return colour_free_nodes(mesh, adj, par->owned_node, *par->exchange);
  return colour_free_nodes(mesh, adj);
}

// Spread over several ranks: on one rank there is nothing to exchange and every hex is owned, so
// the backend runs as in a serial run (no empty sub-passes, no exchange after each).
bool spread_over_ranks(const ParallelSetup* par) {
  return par && par->exchange->comm().ranks() > 1;
}

// Everything the backend needs, by name. A run on several ranks tells its exchange the sets here.
BackendInput backend_input(const HexMesh& mesh, const MeshAdjacency& adj, const SmoothPlan& plan,
                           const BoundaryModel* model, const ParallelSetup* par,
                           const std::vector<std::vector<int32_t>>& colours) {
  BackendInput in(mesh, adj);
  in.plan = plan;
  in.model = complete_model(model, mesh.num_nodes());
  in.entity = entity_neighbours(in.model, adj);
  in.sub_passes = SubPassPlan::by_kind(colours, in.model.kind, spread_over_ranks(par));
  if (spread_over_ranks(par)) {
    in.parallel = par->exchange;
    in.owned_node = par->owned_node;
    in.owned_hex = par->owned_hex;
    par->exchange->define_sets(in.sub_passes.sets());
  }
  return in;
}

int64_t owned_count(const std::vector<uint8_t>& owned) {
  return std::count(owned.begin(), owned.end(), 1);
}

bool has_boundary_nodes(const BoundaryModel& model) {
  for (uint8_t k : model.kind)
    if (k == HS_KIND_SURFACE || k == HS_KIND_CURVE) return true;
  return false;
}

struct LaplacePhases {
  PhaseReport plain{"laplace"}, guarded{"guarded-laplace"}, smart{"smart-laplace"};
  PhaseReport& of(LaplaceStep step) {
    return step == LaplaceStep::kPlain ? plain : step == LaplaceStep::kGuarded ? guarded : smart;
  }
};

// The paper: laplace_passes plain Jacobi passes.
void paper_laplace(SmoothBackend& backend, const SmoothPlan& plan, const Global& global,
                   const ProgressFn& progress, PhaseReport& lap) {
  for (int it = 0; it < plan.laplace_passes; ++it) {
    const auto t0 = Clock::now();
    const PassResult pass = global.pass(backend.laplace_pass(LaplaceStep::kPlain));
    ++lap.passes, lap.moves += pass.moved, lap.visited += pass.visited;
    lap.seconds += seconds_since(t0);
    report_laplace(progress, "laplace", it + 1, plan.laplace_passes, pass);
  }
}

bool converged(const PassResult& p, double tol2) { return p.moved == 0 || p.max_rel_move2 < tol2; }

// Up to kGuardBlock passes of one kind, fewer where the passes run out or converge.
std::vector<PassResult> laplace_block(SmoothBackend& backend, const Global& global,
                                      LaplaceStep step, int passes_left, double tol2) {
  if (step == LaplaceStep::kGuarded) backend.mark_targets(kGuardJs, true);
  std::vector<PassResult> block;
  while (int(block.size()) < std::min(kGuardBlock, passes_left)) {
    block.push_back(global.pass(backend.laplace_pass(step)));
    if (converged(block.back(), tol2)) break;
  }
  return block;
}

// With laplace_retry, when a kind of block is tried again after it was refused: it waits one
// block, then two, four... while it keeps being refused, and is tried at once again after it was
// kept. A mesh whose plain blocks stay refused (the tube) pays for a few tries, not one per block;
// one whose refusal was passing (the default part at 170 cells) gets its plain passes back soon.
class RetryAfter {
 public:
  // Whether this block may try the kind (call once per block, tried or not).
  bool due() {
    if (wait_ == 0) return true;
    --wait_;
    return false;
  }
  void refused() { wait_ = next_, next_ *= 2; }
  void kept() { next_ = 1; }

 private:
  int wait_ = 0;  // blocks still to skip
  int next_ = 1;  // blocks to skip after the next refusal
};

// Guarded: blocks of passes, each kept only if the mesh-wide (inverted, min Js) does not get worse
// (a quality sweep per block, not per pass, keeps the check's cost a fraction). A block is tried
// as plain passes first; once one is refused the rest are smart passes, kept whatever they give
// (they keep only the moves that help locally). With laplace_retry a block is tried as plain
// passes, then as guarded ones (smart only near the hexes at or below kGuardJs and at boundary
// nodes), then as smart ones, a kind refused before waiting (RetryAfter): a plain pass costs about
// a tenth of a smart one, and where a few hexes refuse plain passes the rest of the mesh still
// needs them (the default part at 84 cells spent 32 of its 38 s in 196 smart passes after one
// refused block). Stops once converged.
void guarded_laplace(SmoothBackend& backend, const SmoothPlan& plan, const Global& global,
                     const ProgressFn& progress, LaplacePhases& phases) {
  const int passes = plan.laplace_passes;
  const double tol2 = plan.laplace_tol * plan.laplace_tol;
  QualityStats best = global.quality(backend.quality_stats());
  bool refused = false;  // a plain block was
  RetryAfter retry[2];   // plain, guarded
  int it = 0;
  while (it < passes) {
    std::vector<PassResult> block;
    LaplaceStep kept = LaplaceStep::kSmart;
    const bool due[2] = {retry[0].due(), retry[1].due()};  // every block counts for both
    for (LaplaceStep step : {LaplaceStep::kPlain, LaplaceStep::kGuarded, LaplaceStep::kSmart}) {
      const bool last = step == LaplaceStep::kSmart;
      const int kind = step == LaplaceStep::kGuarded;
      RetryAfter* after = last ? nullptr : &retry[kind];
      const bool tried = plan.laplace_retry ? last || due[kind]
                                            : (step == LaplaceStep::kPlain && !refused) || last;
      if (!tried) continue;
      const auto t0 = Clock::now();
      if (!last) backend.save_positions();
      block = laplace_block(backend, global, step, passes - it, tol2);
      const bool check = !last || plan.laplace_retry;  // a later block tries plain again
      const QualityStats now = check ? global.quality(backend.quality_stats()) : best;
      phases.of(step).seconds += seconds_since(t0);
      if (last || !worse_than(now, best)) {
        best = now, kept = step;
        if (after) after->kept();
        break;
      }
      backend.restore_positions();  // the same passes again, of the next kind
      refused = true;
      if (after) after->refused();
    }
    PhaseReport& phase = phases.of(kept);
    for (const PassResult& p : block) {
      ++phase.passes, phase.moves += p.moved, phase.visited += p.visited, ++it;
      report_laplace(progress, phase.name.c_str(), it, passes, p);
    }
    if (converged(block.back(), tol2)) return;
  }
}

// Targeted optimization of the nodes near hexes at or below the threshold: volume nodes first,
// until they stop moving; then, with a geometry and surface_opt, surface and curve nodes too.
// Starting the boundary moves from the volume optimum matters: optimizing both from the start
// left 5-10 hexes slightly inverted on bracket and rimmed-hole, and no accepted move ever turns a
// corner negative, so from an untangled state the mesh stays untangled.
PhaseReport optimize_phase(SmoothBackend& backend, const SmoothPlan& plan, bool boundary_nodes,
                           const Global& global, const ProgressFn& progress) {
  const auto t0 = Clock::now();
  PhaseReport opt{"optimize"};
  backend.begin_optimization();
  const bool has_boundary = global.any(boundary_nodes);  // every rank, same stages
  const int stages = has_boundary && plan.surface_opt ? 2 : 1;
  // With a geometry: first the hexes up to 0.3 only, then up to the threshold. Going straight to
  // 0.6 moved so many nodes at once that the bracket at 64 cells stopped with 4 hexes at -0.004
  // along its concave edge; worst-first ends at 0.52 there (docs/geometry-smoothing.md).
  std::vector<double> ladder = {plan.threshold};
  if (has_boundary && plan.worst_first && plan.threshold > kWorstFirstThreshold)
    ladder = {kWorstFirstThreshold, plan.threshold};
  for (double threshold : ladder)
    for (int stage = 0; stage < stages; ++stage)
      for (int it = 0; it < plan.opt_passes; ++it) {
        const int64_t targets = global.count(backend.mark_targets(threshold, stage == 1));
        if (targets == 0) break;
        const PassResult pass = global.pass(backend.optimize_pass());
        const int64_t moved = pass.moved;
        ++opt.passes;
        opt.moves += moved, opt.visited += pass.visited;
        report(progress, stage ? "optimize(surface)" : "optimize", it + 1, plan.opt_passes, moved,
               "targeted nodes", double(targets));
        if (moved == 0) break;
      }
  opt.seconds = seconds_since(t0);
  return opt;
}

// The rebuilding of a backend on the mesh as it is now (for other node kinds or another plan).
struct Rebuild {
  HexMesh& mesh;
  const MeshAdjacency& adj;
  const ParallelSetup* par;
  const std::vector<std::vector<int32_t>>& colours;
  const BackendChoice& choice;
  std::unique_ptr<SmoothBackend>& backend;
  void operator()(const SmoothPlan& plan, const BoundaryModel& model) {
    backend->download(mesh);
    backend = make_backend(choice, backend_input(mesh, adj, plan, &model, par, colours));
  }
};

// Where hexes stay inverted: the untangling objective (HS_OBJECTIVE_UNTANGLE) on the nodes
// around them, then the usual optimization from there.
void untangle_then_optimize(Rebuild& rebuild, const SmoothPlan& plan, const BoundaryModel& model,
                            const Global& global, const ProgressFn& progress, PhaseReport& phase) {
  SmoothPlan untangle = plan;
  untangle.objective_mode = HS_OBJECTIVE_UNTANGLE;
  untangle.threshold = HS_UNTANGLE_MARGIN;  // the hexes short of it and one layer
  const bool boundary = has_boundary_nodes(model);
  const SmoothPlan* stages[] = {&untangle, &plan};
  for (const SmoothPlan* p : stages) {
    rebuild(*p, model);
    const PhaseReport opt = optimize_phase(*rebuild.backend, *p, boundary, global, progress);
    phase.passes += opt.passes, phase.moves += opt.moves, phase.seconds += opt.seconds;
    phase.visited += opt.visited;
  }
}

// Passes of return_released_nodes after the untangling, until one moves nothing.
constexpr int kReturnPasses = 8;
// Returning nodes may lower a hex's Js down to the mesh's minimum before it or to this, whichever
// is higher, never further, and never a hex already below that.
constexpr double kReturnFloor = 0.3;

// The released nodes step back towards their entities where the mesh allows (on the host, on
// the mesh downloaded from the backend: a few hundred nodes). Colour by colour as the smart
// passes go, with true colours even where the plan has none (the paper's method), so that each
// node's check sees its hexes' other nodes where they are.
void return_released(Rebuild& rebuild, const SmoothPlan& plan, double min_js,
                     const BoundaryModel& original, std::vector<uint8_t>& level,
                     const Global& global, const ProgressFn& progress, SmoothReport& rep) {
  const auto t0 = Clock::now();
  const ParallelSetup* par = rebuild.par;
  SmoothPlan coloured = plan;
  coloured.colour_sub_passes = true;
  const std::vector<std::vector<int32_t>> own_colours =
      plan.colour_sub_passes ? std::vector<std::vector<int32_t>>{}
                             : free_node_colours(rebuild.mesh, rebuild.adj, coloured, par);
  const auto& colours = plan.colour_sub_passes ? rebuild.colours : own_colours;
  ShareCoordinates share;
  if (spread_over_ranks(par)) share = [par](HexMesh& m) { par->exchange->exchange(m.x, m.y, m.z); };
  const std::vector<uint8_t> every;  // a serial run's nodes are all its own
  const std::vector<uint8_t>& owned = par ? par->owned_node : every;
  PhaseReport phase{"return"};
  for (int pass = 1; pass <= kReturnPasses; ++pass) {
    const int64_t moved =
        global.count(return_released_nodes(rebuild.mesh, rebuild.adj, colours, original, level,
                                           std::max(min_js, kReturnFloor), owned, share));
    phase.passes = pass, phase.moves += moved;
    if (progress)
      progress("return pass " + std::to_string(pass) + ": " + std::to_string(moved) +
               " released nodes stepped back towards their entity");
    if (moved == 0) break;
  }
  phase.seconds = seconds_since(t0);
  rep.phases.push_back(phase);
}

// After the optimization, while hexes stay inverted (a generated mesh: or below the untangling
// margin): untangle, and where the model lets go
// (releasable), release the constraints of their nodes one level more each round
// (constraint_release.hpp) before untangling again, on a backend built for the new node kinds.
void untangle_and_release(Rebuild& rebuild, const SmoothPlan& plan, const ParallelSetup* par,
                          const Global& global, const ProgressFn& progress, BoundaryModel& model,
                          SmoothReport& rep) {
  HexMesh& mesh = rebuild.mesh;
  std::unique_ptr<SmoothBackend>& backend = rebuild.backend;
  const BoundaryModel original = model;
  const std::vector<uint8_t> every;  // a serial run's nodes are all its own
  const std::vector<uint8_t>& owned = par ? par->owned_node : every;
  std::vector<uint8_t> level(size_t(mesh.num_nodes()), kNotReleased);
  PhaseReport phase{"untangle"};
  const int rounds = model.releasable ? kReleaseRounds + 1 : 1;
  for (int round = 0; round < rounds; ++round) {
    const QualityStats q = global.quality(backend->quality_stats());
    // A generated mesh is untangled also where a hex is merely crushed (two outer nodes almost
    // on one point at a convex corner).
    const bool crushed = model.releasable && q.min_js < HS_UNTANGLE_MARGIN;
    if (q.inverted == 0 && !crushed) break;
    if (round > 0) {
      // Ghosts take their owners' decision: an owned node sees every hex around it.
      ShareFlags share;
      if (par) share = [par](std::vector<uint8_t>& f) { par->exchange->exchange(f); };
      const std::vector<uint8_t> flags =
          nodes_to_release(mesh, rebuild.adj, backend->hex_quality(), round - 1, share);
      const int64_t changed =
          global.count(apply_release(flags, round - 1, mesh, model, level, owned));
      if (progress)
        progress("release round " + std::to_string(round) + ": " + std::to_string(changed) +
                 " nodes leave their entity");
      if (changed == 0) continue;  // the next round releases more
    }
    untangle_then_optimize(rebuild, plan, model, global, progress, phase);
  }
  if (phase.passes > 0) rep.phases.push_back(phase);
  backend->download(mesh);
  const auto released_now = [&] {
    int64_t released = 0;
    for (size_t n = 0; n < level.size(); ++n) released += level[n] && (owned.empty() || owned[n]);
    return global.count(released);
  };
  rep.released_nodes = released_now();
  const bool scaled = original.cell_size > 0;  // distances have a scale to be measured in
  if (scaled && rep.released_nodes > 0) {
    return_released(rebuild, plan, global.quality(backend->quality_stats()).min_js, original, level,
                    global, progress, rep);
    rep.released_nodes = released_now();
  }
  int64_t unmeasured = 0;
  if (scaled)
    rep.held_distance =
        global.max(largest_entity_distance(mesh, original, level, false, owned, &unmeasured));
  if (rep.released_nodes > 0)
    rep.release_distance =
        global.max(largest_entity_distance(mesh, original, level, true, owned, &unmeasured));
  rep.unmeasured_nodes = global.count(unmeasured);
  if (rep.released_nodes > 0) rep.released = std::move(level);
}

}  // namespace

SmoothReport smooth_mesh(HexMesh& mesh, const SmoothPlan& plan, const ProgressFn& progress,
                         const BackendChoice& asked, const BoundaryModel* model,
                         const ParallelSetup* par) {
  SmoothReport rep;
  const auto t0 = Clock::now();
  Communicator& comm = par ? par->exchange->comm() : one_rank();
  const Global global(comm);
  // --backend auto decided once for the run, from the whole mesh's size, alike on every rank.
  const bool owned = par && !par->owned_hex.empty();
  const int64_t hexes = global.count(owned ? owned_count(par->owned_hex) : mesh.num_hexes());
  const ResolvedBackend resolved = resolve_backend(asked, hexes, comm);
  const BackendChoice& choice = resolved.choice;
  rep.backend_reason = resolved.reason;
  const MeshAdjacency adj = MeshAdjacency::build(mesh);
  const std::vector<std::vector<int32_t>> colours = free_node_colours(mesh, adj, plan, par);
  rep.colours = static_cast<int>(colours.size());
  BackendInput input = backend_input(mesh, adj, plan, model, par, colours);
  const bool boundary_nodes = has_boundary_nodes(input.model);
  BoundaryModel working = input.model;  // what constraint release changes
  std::unique_ptr<SmoothBackend> backend = make_backend(choice, std::move(input));
  rep.backend = backend->name();
  rep.phases.push_back({"setup", 0, 0, seconds_since(t0)});

  LaplacePhases lap;
  if (plan.guarded_laplace)
    guarded_laplace(*backend, plan, global, progress, lap);
  else
    paper_laplace(*backend, plan, global, progress, lap.plain);
  rep.phases.push_back(lap.plain);
  if (plan.guarded_laplace) {
    if (plan.laplace_retry) rep.phases.push_back(lap.guarded);
    rep.phases.push_back(lap.smart);
  }
  rep.phases.push_back(optimize_phase(*backend, plan, boundary_nodes, global, progress));
  Rebuild rebuild{mesh, adj, par, colours, choice, backend};
  untangle_and_release(rebuild, plan, par, global, progress, working, rep);  // downloads mesh
  rep.guards_intact = backend->guards_intact();
  return rep;
}

SmoothReport smooth_mesh(HexMesh& mesh, const SmoothOptions& options, const ProgressFn& progress,
                         const BackendChoice& choice, const BoundaryModel* model,
                         const ParallelSetup* par) {
  return smooth_mesh(mesh, options.plan(), progress, choice, model, par);
}

}  // namespace hexsmooth
