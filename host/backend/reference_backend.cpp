// The reference backend: plain C++ loops over the shared per-node operations of
// kernels/common/node_ops.h, the same code the OpenCL kernels run.
#include <algorithm>
#include <cmath>

#include "backend/backend.hpp"

extern "C" {
#include "common/node_steps.h"
}

namespace hexsmooth {
namespace {

// The shared node operations take the mesh arrays one by one (OpenCL 1.2 has no struct of
// pointers).
#define ARGS                                                                       \
  x_.data(), y_.data(), z_.data(), mesh_.hex_nodes.data(), adj_.nh_offsets.data(), \
      adj_.nh_hexes.data(), adj_.nh_corner.data()
#define KIND_ARGS                                                                    \
  p_.model.program.data(), p_.model.count, p_.model.kind.data(), p_.model.sa.data(), \
      p_.model.sb.data()

class ReferenceBackend final : public SmoothBackend {
 public:
  explicit ReferenceBackend(const SmoothProblem& p)
      : p_(p),
        mesh_(p.mesh),
        adj_(p.adj),
        s_(p.settings),
        x_(p.mesh.x),
        y_(p.mesh.y),
        z_(p.mesh.z) {
    const HexMesh& mesh = p.mesh;
    const MeshAdjacency& adj = p.adj;
    alpha_.assign(mesh.num_nodes(), 0.0);
    target_.assign(mesh.num_nodes(), 0.0);
    marked_.assign(mesh.num_nodes(), 0);
    edge2_ = mean_edge2(mesh, adj);
  }

  const char* name() const override { return "reference"; }

  PassResult laplace_pass(bool smart) override {
    PassResult r;
    const auto& sets = smart ? p_.coloured_sets : p_.plain_sets;
    const int first = smart ? 0 : int(p_.coloured_sets.size());  // set ids (ParallelHooks)
    for (size_t i = 0; i < sets.size(); ++i) laplace_sub_pass(sets[i], first + int(i), smart, r);
    return r;
  }

  PassResult optimize_pass() override {
    PassResult r;
    for (size_t i = 0; i < p_.coloured_sets.size(); ++i)
      optimize_sub_pass(p_.coloured_sets[i], int(i), r);
    return r;
  }

  void laplace_sub_pass(const std::vector<int32_t>& set, int set_id, bool smart, PassResult& r) {
    moves_.clear();
    for (int32_t n : set) {
      double p[3], rel2;
      if (hs_laplace_step(ARGS, adj_.nn_offsets.data(), adj_.nn_nodes.data(), p_.gn_offsets.data(),
                          p_.gn_nodes.data(), edge2_.data(), KIND_ARGS, smart, s_.objective_mode, n,
                          p, &rel2))
        record(n, p, rel2, r);
    }
    commit(set_id);
  }

  void begin_optimization() override {
    for (int32_t n = 0; n < mesh_.num_nodes(); ++n) {
      hs_optimization_scales(x_.data(), y_.data(), z_.data(), adj_.nn_offsets.data(),
                             adj_.nn_nodes.data(), n, s_.size_factor, s_.target_size, &alpha_[n],
                             &target_[n]);
    }
  }

  int64_t mark_targets(double threshold, bool boundary_nodes) override {
    const std::vector<double> js = hex_quality();
    std::vector<uint8_t> touches_bad(mesh_.num_nodes());
    for (int32_t n = 0; n < mesh_.num_nodes(); ++n)
      touches_bad[n] = static_cast<uint8_t>(hs_node_touches_bad_hex(
          adj_.nh_offsets.data(), adj_.nh_hexes.data(), js.data(), threshold, n));
    int64_t count = 0;
    for (int32_t n = 0; n < mesh_.num_nodes(); ++n) {
      marked_[n] = hs_node_is_target(mesh_.fixed.data(), p_.model.kind.data(), boundary_nodes,
                                     mesh_.hex_nodes.data(), adj_.nh_offsets.data(),
                                     adj_.nh_hexes.data(), touches_bad.data(), n);
      count += marked_[n] && (p_.owned_node.empty() || p_.owned_node[n]);
    }
    return count;
  }

  void optimize_sub_pass(const std::vector<int32_t>& set, int set_id, PassResult& r) {
    moves_.clear();
    for (int32_t n : set) {
      if (!marked_[n]) continue;
      double p[3] = {0, 0, 0};
      if (hs_optimize_step(ARGS, KIND_ARGS, n, target_[n], alpha_[n], s_.eps_rel,
                           s_.line_search_steps, s_.objective_mode, p))
        record(n, p, 0.0, r);
    }
    commit(set_id);
  }

  std::vector<double> hex_quality() override {
    std::vector<double> js(mesh_.num_hexes());
    for (int32_t h = 0; h < mesh_.num_hexes(); ++h)
      js[h] = hs_hex_js_at(x_.data(), y_.data(), z_.data(), mesh_.hex_nodes.data(), h);
    return js;
  }

  QualityStats quality_stats() override {
    QualityStats q;
    const std::vector<double> js = hex_quality();
    for (size_t h = 0; h < js.size(); ++h) {
      if (!p_.owned_hex.empty() && !p_.owned_hex[h]) continue;  // another rank counts it
      q.min_js = std::min(q.min_js, js[h]);
      q.inverted += js[h] <= 0.0;
    }
    return q;
  }

  void save_positions() override { saved_x_ = x_, saved_y_ = y_, saved_z_ = z_; }
  void restore_positions() override { x_ = saved_x_, y_ = saved_y_, z_ = saved_z_; }

  void download(HexMesh& mesh) override { mesh.x = x_, mesh.y = y_, mesh.z = z_; }

 private:
  struct Move {
    int32_t node;
    double p[3];
  };
  void record(int32_t n, const double p[3], double rel_move2, PassResult& r) {
    r.max_rel_move2 = std::max(r.max_rel_move2, rel_move2);
    ++r.moved;
    moves_.push_back({n, {p[0], p[1], p[2]}});
  }
  void commit(int set_id) {
    for (const Move& m : moves_) x_[m.node] = m.p[0], y_[m.node] = m.p[1], z_[m.node] = m.p[2];
    // Ghosts of the set's nodes take their owners' new positions.
    if (p_.parallel) p_.parallel->exchange(x_, y_, z_, set_id);
  }

  const SmoothProblem& p_;
  const HexMesh& mesh_;
  const MeshAdjacency& adj_;
  NodeOpSettings s_;
  std::vector<double> x_, y_, z_;
  std::vector<double> saved_x_, saved_y_, saved_z_;
  std::vector<double> alpha_, target_, edge2_;
  std::vector<uint8_t> marked_;
  std::vector<Move> moves_;
};

#undef ARGS
#undef KIND_ARGS

}  // namespace

std::unique_ptr<SmoothBackend> make_reference_backend(const SmoothProblem& problem) {
  return std::make_unique<ReferenceBackend>(problem);
}

}  // namespace hexsmooth
