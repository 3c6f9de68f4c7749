// The reference backend: plain C++ loops over the per-node steps of kernels/common/node_steps.h,
// the same code the OpenCL kernels run, one sub-pass of the SubPassPlan after another. Each loop
// is cut into fixed chunks over the worker threads (util/worker_pool.hpp); a sub-pass evaluates
// only the nodes whose inputs changed (kernels/common/active_set.h) and commits only the moves
// that change bits.
#include <algorithm>
#include <cmath>

#include "backend/active_clock.hpp"
#include "backend/backend.hpp"
#include "backend/js_bounds.hpp"
#include "util/worker_pool.hpp"

extern "C" {
#include "common/active_set.h"
#include "common/node_steps.h"
}

namespace hexsmooth {
namespace {

// The shared node steps take the mesh arrays one by one (OpenCL 1.2 has no struct of pointers).
#define ARGS                                                                       \
  x_.data(), y_.data(), z_.data(), mesh_.hex_nodes.data(), adj_.nh_offsets.data(), \
      adj_.nh_hexes.data(), adj_.nh_corner.data()
#define KIND_ARGS &geom_, in_.model.kind.data(), in_.model.sa.data(), in_.model.sb.data()
#define ARGS_XYZ_HEX x_.data(), y_.data(), z_.data(), mesh_.hex_nodes.data()

// The ids (nodes or hexes) that changed since the last clear(), each once; past an eighth of
// them, just "all" (a Laplacian pass moves nearly every node: a list would cost more than it
// saves).
class ChangeList {
 public:
  explicit ChangeList(int32_t ids) : listed_(size_t(ids), 0), limit_(size_t(ids) / 8) {}
  void add(int32_t id) {
    if (all || listed_[id]) return;
    if (items.size() >= limit_) return set_all();
    listed_[id] = 1, items.push_back(id);
  }
  // Whether `more` ids could still be listed.
  bool fits(size_t more) const { return !all && items.size() + more <= limit_; }
  void set_all() {
    for (int32_t id : items) listed_[id] = 0;
    items.clear(), all = true;
  }
  void clear() {
    for (int32_t id : items) listed_[id] = 0;
    items.clear(), all = false;
  }
  std::vector<int32_t> items;
  bool all = false;

 private:
  std::vector<uint8_t> listed_;
  size_t limit_;
};

// Steps a worker must get before a loop is split (WorkerPool::run): a plain Laplacian step costs
// tens of nanoseconds, a smart or optimization step (objectives over the node's hexes) 1-5 us,
// against some 10-30 us to hand work to a thread.
constexpr size_t kCheapStepsPerWorker = 2048;
constexpr size_t kCostlyStepsPerWorker = 16;

class ReferenceBackend final : public SmoothBackend {
 public:
  explicit ReferenceBackend(BackendInput in)
      : in_(std::move(in)),
        mesh_(in_.mesh),
        adj_(in_.adj),
        plan_(in_.plan),
        x_(mesh_.x),
        y_(mesh_.y),
        z_(mesh_.z),
        alpha_(mesh_.num_nodes(), 0.0),
        target_(mesh_.num_nodes(), 0.0),
        edge2_(mean_edge2(mesh_, adj_)),
        marked_(mesh_.num_nodes(), 0),
        changed_(mesh_.num_nodes(), 0),
        seen_(mesh_.num_nodes(), 0),
        last_moved_(mesh_.num_nodes(), 0),
        clock_(plan_.active_sets),
        js_(mesh_.num_hexes(), 0.0),
        bounds_(mesh_.num_nodes(), mesh_.num_hexes()),
        node_changes_(mesh_.num_nodes()),
        js_changed_(mesh_.num_hexes()),
        hex_listed_(mesh_.num_hexes(), 0),
        touches_bad_(mesh_.num_nodes(), 0),
        geom_(in_.model.geometry.view()),
        pool_(WorkerPool::default_workers()),
        parts_(size_t(pool_.workers())),
        next_(mesh_.num_nodes()),
        commit_at_(mesh_.num_nodes(), 0) {}

  const char* name() const override { return "reference"; }

  PassResult laplace_pass(LaplaceStep step) override {
    const bool plain = step == LaplaceStep::kPlain;
    clock_.enter(step);
    PassResult r;
    using Sets = SubPassPlan::Pass;
    for (int id : in_.sub_passes.ids(plain ? Sets::kPlain : Sets::kColoured)) {
      const std::vector<int32_t>& set = in_.sub_passes.nodes(id);
      if (plain)
        laplace_sub_pass<false>(set, nullptr);
      else
        laplace_sub_pass<true>(set, step == LaplaceStep::kGuarded ? marked_.data() : nullptr);
      end_sub_pass(id, set, r);
    }
    return r;
  }

  void begin_optimization() override {
    clock_.enter(Pass::kOptimize);
    clock_.invalidate();  // new scales: every target is evaluated once more
    for_each(size_t(mesh_.num_nodes()), [&](int, size_t n) {
      hs_optimization_scales(x_.data(), y_.data(), z_.data(), adj_.nn_offsets.data(),
                             adj_.nn_nodes.data(), int(n), plan_.size_factor, plan_.target_size,
                             &alpha_[n], &target_[n]);
    });
  }

  // The targets for (threshold, boundary_nodes): computed again only around the hexes whose Js
  // changed since the last marking, where the marks were for the same settings; every node
  // otherwise. Either way the same marks: touches_bad and marked are functions of the Js.
  int64_t mark_targets(double threshold, bool boundary_nodes) override {
    const std::vector<double>& js = current_js();
    const bool same = marks_.valid && marks_.threshold == threshold &&
                      marks_.boundary_nodes == boundary_nodes && !js_changed_.all;
    if (same)
      mark_around_changed_hexes(js, threshold, boundary_nodes);
    else
      mark_every_node(js, threshold, boundary_nodes);
    marks_.valid = true, marks_.threshold = threshold, marks_.boundary_nodes = boundary_nodes;
    clock_.marks_changed();
    js_changed_.clear();
    return marks_.count;
  }

  PassResult optimize_pass() override {
    clock_.enter(Pass::kOptimize);
    PassResult r;
    for (int id : in_.sub_passes.ids(SubPassPlan::Pass::kColoured))
      end_sub_pass(id, optimize_sub_pass(in_.sub_passes.nodes(id)), r);
    return r;
  }

  std::vector<double> hex_quality() override { return current_js(); }

  // The owned hexes' (min Js, inverted). After moves too many to list (Laplacian passes), only
  // the hexes that could be the minimum or inverted are computed (js_bounds.hpp), in one sweep
  // that also takes every hex's drift: those whose lower bound reaches max(0, U), U the Js now
  // of the hex that was the lowest last time (an upper bound on the minimum, usually near it).
  QualityStats quality_stats() override {
    std::vector<WorkerSlot<Lowest>> per_worker(parts_.size());
    if (js_cached_ && node_changes_.all) {
      js_stale_ = true;  // the hexes skipped keep older values
      const double cut = std::max(0.0, js_of_last_lowest());
      const int32_t* hex_nodes = mesh_.hex_nodes.data();
      for_each(js_.size(), [&](int w, size_t h) {
        bounds_.take_drift(int32_t(h), hex_nodes);
        if (!owned_hex(h) || bounds_.low(int32_t(h), js_[h]) > cut) return;
        if (!bounds_.exact(int32_t(h))) compute_js(h);
        per_worker[w].value.count(js_[h], int64_t(h));
      });
      bounds_.forget_all_drift();
    } else {
      const std::vector<double>& js = current_js();
      for_each(js.size(), [&](int w, size_t h) {
        if (owned_hex(h)) per_worker[w].value.count(js[h], int64_t(h));
      });
    }
    Lowest all;
    for (const WorkerSlot<Lowest>& l : per_worker) all.add(l.value);
    last_lowest_ = all.hex;
    return all.q;
  }

  void save_positions() override { copy_positions(x_, y_, z_, saved_x_, saved_y_, saved_z_); }
  void restore_positions() override {
    copy_positions(saved_x_, saved_y_, saved_z_, x_, y_, z_);
    clock_.invalidate();  // positions went back: no earlier evaluation stands
    js_cached_ = false, marks_.valid = false;
  }

  void download(HexMesh& mesh) override { mesh.x = x_, mesh.y = y_, mesh.z = z_; }

 private:
  using Pass = ActiveClock::Pass;

  // What one worker's chunks of a sub-pass did: its share of the result and how many of its
  // moves change bits.
  struct Part {
    PassResult r;
    size_t commits = 0;
  };
  struct Position {
    double p[3];
  };
  // A worker's share of quality_stats, and its lowest hex, whose Js is q.min_js (the first
  // one, on a tie; none before a hex is counted).
  struct Lowest {
    QualityStats q;
    int64_t hex = -1;
    void count(double v, int64_t h) {
      if (lower(v, h)) hex = h;
      q.min_js = std::min(q.min_js, v), q.inverted += v <= 0.0;
    }
    void add(const Lowest& o) {
      if (o.hex >= 0 && lower(o.q.min_js, o.hex)) hex = o.hex;
      q.min_js = std::min(q.min_js, o.q.min_js), q.inverted += o.q.inverted;
    }
    bool lower(double v, int64_t h) const {
      return hex < 0 || v < q.min_js || (v == q.min_js && h < hex);
    }
  };
  // What a sub-pass's loop writes and reads besides its steps' own arrays.
  struct Arrays {
    const double *x, *y, *z;
    int32_t* seen;
    uint8_t *last_moved, *commit_at;
    Position* next;
    const int32_t* items;
    int tick;
  };

  // fn(worker, item) for every item of [0, count), chunked over the workers.
  template <typename Fn>
  void for_each(size_t count, Fn fn) {
    pool_.run(count, [&](int w, size_t begin, size_t end) {
      for (size_t i = begin; i < end; ++i) fn(w, i);
    });
  }

  // Every hex's Js at the current positions: computed again only for the hexes of the nodes
  // whose bits changed since the last call (or every hex without a valid cache, or after passes
  // that moved most nodes). The hexes whose Js changed are noted for mark_targets.
  const std::vector<double>& current_js() {
    const bool all = !js_cached_ || !clock_.active() || node_changes_.all || js_stale_;
    if (all) {
      for_each(js_.size(), [&](int, size_t h) { compute_js(h); });
      bounds_.forget_all_drift();
      js_changed_.set_all();
    } else {
      recompute_js(hexes_of(node_changes_.items));
      for (int32_t n : node_changes_.items) bounds_.forget_drift(n);
    }
    node_changes_.clear();
    js_cached_ = true, js_stale_ = false;
    return js_;
  }

  // The Js now of the owned hex that was the lowest at the last quality_stats (+inf without
  // one): the mesh's minimum is at most that.
  double js_of_last_lowest() {
    if (last_lowest_ < 0 || !owned_hex(size_t(last_lowest_))) return HUGE_VAL;
    return js_now(int(last_lowest_));
  }

  // to = from, in chunks on the workers: a copy before every block of Laplacian passes took a
  // tenth of a second at 160 cells on one thread.
  void copy_positions(const std::vector<double>& fx, const std::vector<double>& fy,
                      const std::vector<double>& fz, std::vector<double>& tx,
                      std::vector<double>& ty, std::vector<double>& tz) {
    tx.resize(fx.size()), ty.resize(fy.size()), tz.resize(fz.size());
    pool_.run(fx.size(), [&](int, size_t begin, size_t end) {
      std::copy(fx.begin() + begin, fx.begin() + end, tx.begin() + begin);
      std::copy(fy.begin() + begin, fy.begin() + end, ty.begin() + begin);
      std::copy(fz.begin() + begin, fz.begin() + end, tz.begin() + begin);
    });
  }

  void compute_js(size_t h) { js_[h] = js_now(int(h)), bounds_.computed(int32_t(h), ARGS_XYZ_HEX); }

  double js_now(int h) const {
    return hs_hex_js_at(x_.data(), y_.data(), z_.data(), mesh_.hex_nodes.data(), h);
  }

  // The hexes around `nodes`, each once.
  std::vector<int32_t> hexes_of(const std::vector<int32_t>& nodes) {
    ++listing_;
    std::vector<int32_t> hexes;
    for (int32_t n : nodes)
      for (int32_t i = adj_.nh_offsets[n]; i < adj_.nh_offsets[n + 1]; ++i) {
        const int32_t h = adj_.nh_hexes[i];
        if (hex_listed_[h] != listing_) hex_listed_[h] = listing_, hexes.push_back(h);
      }
    return hexes;
  }

  void recompute_js(const std::vector<int32_t>& hexes) {
    std::vector<double> now(hexes.size());
    for_each(hexes.size(), [&](int, size_t i) {
      now[i] = js_now(hexes[i]), bounds_.computed(hexes[i], ARGS_XYZ_HEX);
    });
    for (size_t i = 0; i < hexes.size(); ++i) {
      const int32_t h = hexes[i];
      if (hs_bits_differ(js_[h], now[i])) js_[h] = now[i], js_changed_.add(h);
    }
  }

  void mark_every_node(const std::vector<double>& js, double threshold, bool boundary_nodes) {
    for_each(size_t(mesh_.num_nodes()), [&](int, size_t n) {
      touches_bad_[n] = static_cast<uint8_t>(hs_node_touches_bad_hex(
          adj_.nh_offsets.data(), adj_.nh_hexes.data(), js.data(), threshold, int(n)));
    });
    std::vector<WorkerSlot<int64_t>> counts(parts_.size());
    for_each(size_t(mesh_.num_nodes()), [&](int w, size_t n) {
      marked_[n] = uint8_t(is_target(boundary_nodes, int32_t(n)));
      counts[w].value += marked_[n] && owned(int32_t(n));
    });
    marks_.count = 0;
    for (const WorkerSlot<int64_t>& c : counts) marks_.count += c.value;
  }

  // A node's mark can change only where touches_bad changed at a corner of one of its hexes, and
  // touches_bad only at the corners of a hex whose Js changed.
  void mark_around_changed_hexes(const std::vector<double>& js, double threshold,
                                 bool boundary_nodes) {
    std::vector<int32_t> flipped;
    for (int32_t h : js_changed_.items)
      for (int a = 0; a < HS_HEX_CORNERS; ++a) {
        const int32_t n = mesh_.hex_nodes[size_t(HS_HEX_CORNERS) * h + a];
        const uint8_t t = uint8_t(hs_node_touches_bad_hex(
            adj_.nh_offsets.data(), adj_.nh_hexes.data(), js.data(), threshold, n));
        if (t != touches_bad_[n]) touches_bad_[n] = t, flipped.push_back(n);
      }
    for (int32_t h : hexes_of(flipped))
      for (int a = 0; a < HS_HEX_CORNERS; ++a) {
        const int32_t n = mesh_.hex_nodes[size_t(HS_HEX_CORNERS) * h + a];
        const uint8_t m = uint8_t(is_target(boundary_nodes, n));
        if (m == marked_[n]) continue;
        marked_[n] = m;
        if (owned(n)) marks_.count += m ? 1 : -1;
      }
  }

  bool is_target(bool boundary_nodes, int32_t n) const {
    return hs_node_is_target(mesh_.fixed.data(), in_.model.kind.data(), boundary_nodes,
                             mesh_.hex_nodes.data(), adj_.nh_offsets.data(), adj_.nh_hexes.data(),
                             touches_bad_.data(), n);
  }
  bool owned(int32_t n) const { return in_.owned_node.empty() || in_.owned_node[n]; }
  bool owned_hex(size_t h) const { return in_.owned_hex.empty() || in_.owned_hex[h]; }

  void begin_sub_pass() {
    clock_.next_sub_pass();
    for (WorkerSlot<Part>& part : parts_) part.value = Part{};
  }

  // The items of a sub-pass on the workers (chunks of at least per_worker): each evaluated by
  // step(n, p, &rel2) where due(n) (active_set.h), else as its last evaluation left it; its move
  // then waits for the commit where it changes bits. A chunk works on copies (of the arrays, of
  // due and step, and of its counts): the byte stores below may alias any memory, so a value
  // read through a reference would be loaded again after each of them. A cheap step should hold
  // its arrays by value for the same reason.
  template <typename Due, typename Step>
  void evaluate_items(const std::vector<int32_t>& items, size_t per_worker, Due due, Step step) {
    const Arrays arrays{x_.data(),    y_.data(),          z_.data(),
                        seen_.data(), last_moved_.data(), commit_at_.data(),
                        next_.data(), items.data(),       clock_.tick()};
    pool_.run(
        items.size(),
        [this, arrays, &due, &step](int w, size_t begin, size_t end) {
          const Arrays a = arrays;
          const Due due_here = due;
          const Step step_here = step;
          Part counts;
          for (size_t i = begin; i < end; ++i) {
            const int32_t n = a.items[i];
            double p[3] = {0, 0, 0}, rel2 = 0.0;
            int moved;
            if (due_here(n)) {
              moved = step_here(n, p, &rel2);
              hs_note_evaluation(a.seen, a.last_moved, n, a.tick, moved);
              ++counts.r.visited;
            } else {
              moved = hs_step_not_due(a.x, a.y, a.z, a.last_moved, n, p, &rel2);
            }
            a.commit_at[i] = moved && record(a, counts, i, n, p, rel2);
          }
          add_to(parts_[size_t(w)].value, counts);
        },
        per_worker);
  }

  // One Laplacian sub-pass over `set`, smart or plain as the two kernels are (laplace.cl). The
  // arrays are taken once, before the loop, and held by value (evaluate_items), so that the
  // steps read registers, not members.
  // kSmart with `smart_at` (a guarded pass): the acceptance only where hs_guarded_smart says.
  template <bool kSmart>
  void laplace_sub_pass(const std::vector<int32_t>& set, const uint8_t* smart_at) {
    begin_sub_pass();
    const double *x = x_.data(), *y = y_.data(), *z = z_.data(), *edge2 = edge2_.data();
    const int32_t *hex_nodes = mesh_.hex_nodes.data(), *nh_offsets = adj_.nh_offsets.data(),
                  *nh_hexes = adj_.nh_hexes.data(), *nn_offsets = adj_.nn_offsets.data(),
                  *nn_nodes = adj_.nn_nodes.data(), *gn_offsets = in_.entity.offsets.data(),
                  *gn_nodes = in_.entity.nodes.data(), *sa = in_.model.sa.data(),
                  *sb = in_.model.sb.data(), *changed = changed_.data(), *seen = seen_.data();
    const uint8_t *nh_corner = adj_.nh_corner.data(), *kind = in_.model.kind.data();
    const int mode = plan_.objective_mode, epoch = clock_.epoch();
    const hs_geometry* geom = &geom_;
    const size_t per_worker = kSmart && !smart_at ? kCostlyStepsPerWorker : kCheapStepsPerWorker;
    evaluate_items(
        set, per_worker,
        [=](int32_t n) {
          return hs_laplace_due(changed, seen, epoch, nn_offsets, nn_nodes, gn_offsets, gn_nodes,
                                hex_nodes, nh_offsets, nh_hexes, kSmart, n);
        },
        [=](int32_t n, double p[3], double* rel2) {
          const int smart = kSmart && (!smart_at || hs_guarded_smart(smart_at, kind, n));
          return hs_laplace_step(x, y, z, hex_nodes, nh_offsets, nh_hexes, nh_corner, nn_offsets,
                                 nn_nodes, gn_offsets, gn_nodes, edge2, geom, kind, sa, sb, smart,
                                 mode, n, p, rel2);
        });
  }

  // One optimization sub-pass over the marked nodes of `set`, gathered first (and returned: the
  // sub-pass's items): they cluster around the bad hexes, and chunks of the whole set would give
  // one worker nearly all of them.
  std::vector<int32_t> optimize_sub_pass(const std::vector<int32_t>& set) {
    begin_sub_pass();
    std::vector<int32_t> targets;
    for (int32_t n : set)
      if (marked_[n]) targets.push_back(n);
    const int epoch = clock_.epoch();
    evaluate_items(
        targets, kCostlyStepsPerWorker,
        [&](int32_t n) {
          return hs_optimize_due(changed_.data(), seen_.data(), epoch, mesh_.hex_nodes.data(),
                                 adj_.nh_offsets.data(), adj_.nh_hexes.data(), n);
        },
        [&](int32_t n, double p[3], double*) {
          return hs_optimize_step(ARGS, KIND_ARGS, n, target_[n], alpha_[n], plan_.eps_rel,
                                  plan_.line_search_steps, plan_.objective_mode, p);
        });
    return targets;
  }

  // A move counts whatever it does; only one that changes bits needs committing: it waits as
  // item i of the sub-pass (Jacobi). Returns whether it does.
  static bool record(const Arrays& a, Part& counts, size_t i, int32_t n, const double p[3],
                     double rel_move2) {
    counts.r.max_rel_move2 = std::max(counts.r.max_rel_move2, rel_move2);
    ++counts.r.moved;
    if (!hs_position_changes(a.x[n], a.y[n], a.z[n], p[0], p[1], p[2])) return false;
    a.next[i] = {{p[0], p[1], p[2]}};
    ++counts.commits;
    return true;
  }

  static void add_to(Part& part, const Part& counts) {
    part.r.moved += counts.r.moved, part.r.visited += counts.r.visited;
    part.r.max_rel_move2 = std::max(part.r.max_rel_move2, counts.r.max_rel_move2);
    part.commits += counts.commits;
  }

  // Ends the sub-pass of set `id` over `nodes` (Jacobi: every move at once), adding its parts to
  // r; ghosts of its nodes then take their owners' new positions (and count as changed).
  void end_sub_pass(int id, const std::vector<int32_t>& nodes, PassResult& r) {
    Part all{r, 0};
    for (const WorkerSlot<Part>& slot : parts_) add_to(all, slot.value);
    r = all.r;
    if (all.commits > 0) commit_moves(nodes, all.commits);
    if (!in_.parallel) return;
    in_.parallel->exchange(x_, y_, z_, id);
    for (int32_t n : in_.parallel->recv_nodes(id))
      changed_[n] = clock_.tick(), node_changes_.add(n), bounds_.lost(n);
  }

  // The `commits` moves waiting among the items of `nodes`: listed as changes where they fit,
  // on every worker otherwise.
  void commit_moves(const std::vector<int32_t>& nodes, size_t commits) {
    if (node_changes_.fits(commits)) {
      for (size_t i = 0; i < nodes.size(); ++i)
        if (commit_at_[i]) commit(i, nodes[i]), node_changes_.add(nodes[i]);
      return;
    }
    node_changes_.set_all();
    pool_.run(nodes.size(), [&](int, size_t begin, size_t end) {
      for (size_t i = begin; i < end; ++i)
        if (commit_at_[i]) commit(i, nodes[i]);
    });
  }

  void commit(size_t i, int32_t n) {
    const double* p = next_[i].p;
    bounds_.moved(n, p[0] - x_[n], p[1] - y_[n], p[2] - z_[n]);
    x_[n] = p[0], y_[n] = p[1], z_[n] = p[2];
    changed_[n] = clock_.tick();
  }

  const BackendInput in_;
  const HexMesh& mesh_;
  const MeshAdjacency& adj_;
  const SmoothPlan& plan_;
  std::vector<double> x_, y_, z_;
  std::vector<double> saved_x_, saved_y_, saved_z_;
  std::vector<double> alpha_, target_, edge2_;
  std::vector<uint8_t> marked_;
  // Active-set stamps per node (active_set.h), the current sub-pass and the first valid stamp.
  std::vector<int32_t> changed_, seen_;
  std::vector<uint8_t> last_moved_;
  ActiveClock clock_;
  std::vector<double> js_;           // per hex: its Js (current_js)
  bool js_cached_ = false;           // not before the first call, nor after a restore
  bool js_stale_ = false;            // quality_stats left hexes within their bounds only
  JsBounds bounds_;                  // on how far each hex's Js moved since computed
  ChangeList node_changes_;          // nodes whose bits changed since the last current_js
  ChangeList js_changed_;            // hexes whose Js changed since the last mark_targets
  std::vector<int32_t> hex_listed_;  // hexes_of: the listing that took the hex
  int64_t last_lowest_ = -1;         // the lowest owned hex at the last quality_stats
  int32_t listing_ = 0;
  std::vector<uint8_t> touches_bad_;  // per node, for marks_'s settings
  struct Marks {
    bool valid = false, boundary_nodes = false;
    double threshold = 0;
    int64_t count = 0;  // owned marked nodes
  } marks_;
  const hs_geometry geom_;  // a view of in_.model.geometry
  WorkerPool pool_;
  std::vector<WorkerSlot<Part>> parts_;  // one per worker
  // The current sub-pass's moves that change bits, by item (commit_at_[i]: item i has one).
  std::vector<Position> next_;
  std::vector<uint8_t> commit_at_;
};

#undef ARGS
#undef KIND_ARGS
#undef ARGS_XYZ_HEX

}  // namespace

std::unique_ptr<SmoothBackend> make_reference_backend(BackendInput input) {
  return std::make_unique<ReferenceBackend>(std::move(input));
}

}  // namespace hexsmooth
