// The reference backend: plain C++ loops over the per-node steps of kernels/common/node_steps.h,
// the same code the OpenCL kernels run, one sub-pass of the SubPassPlan after another.
#include <algorithm>
#include <cmath>

#include "backend/backend.hpp"

extern "C" {
#include "common/node_steps.h"
}

namespace hexsmooth {
namespace {

// The shared node steps take the mesh arrays one by one (OpenCL 1.2 has no struct of pointers).
#define ARGS                                                                       \
  x_.data(), y_.data(), z_.data(), mesh_.hex_nodes.data(), adj_.nh_offsets.data(), \
      adj_.nh_hexes.data(), adj_.nh_corner.data()
#define KIND_ARGS &geom_, in_.model.kind.data(), in_.model.sa.data(), in_.model.sb.data()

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
        geom_(in_.model.geometry.view()) {}

  const char* name() const override { return "reference"; }

  PassResult laplace_pass(bool smart) override {
    PassResult r;
    using Pass = SubPassPlan::Pass;
    for (int id : in_.sub_passes.ids(smart ? Pass::kColoured : Pass::kPlain)) {
      if (smart)
        laplace_sub_pass<true>(in_.sub_passes.nodes(id), r);
      else
        laplace_sub_pass<false>(in_.sub_passes.nodes(id), r);
      commit(id);
    }
    return r;
  }

  void begin_optimization() override {
    for (int32_t n = 0; n < mesh_.num_nodes(); ++n)
      hs_optimization_scales(x_.data(), y_.data(), z_.data(), adj_.nn_offsets.data(),
                             adj_.nn_nodes.data(), n, plan_.size_factor, plan_.target_size,
                             &alpha_[n], &target_[n]);
  }

  int64_t mark_targets(double threshold, bool boundary_nodes) override {
    const std::vector<double> js = hex_quality();
    std::vector<uint8_t> touches_bad(mesh_.num_nodes());
    for (int32_t n = 0; n < mesh_.num_nodes(); ++n)
      touches_bad[n] = static_cast<uint8_t>(hs_node_touches_bad_hex(
          adj_.nh_offsets.data(), adj_.nh_hexes.data(), js.data(), threshold, n));
    int64_t count = 0;
    for (int32_t n = 0; n < mesh_.num_nodes(); ++n) {
      marked_[n] = hs_node_is_target(mesh_.fixed.data(), in_.model.kind.data(), boundary_nodes,
                                     mesh_.hex_nodes.data(), adj_.nh_offsets.data(),
                                     adj_.nh_hexes.data(), touches_bad.data(), n);
      count += marked_[n] && (in_.owned_node.empty() || in_.owned_node[n]);
    }
    return count;
  }

  PassResult optimize_pass() override {
    PassResult r;
    for (int id : in_.sub_passes.ids(SubPassPlan::Pass::kColoured)) {
      moves_.clear();
      for (int32_t n : in_.sub_passes.nodes(id)) {
        if (!marked_[n]) continue;
        double p[3] = {0, 0, 0};
        if (hs_optimize_step(ARGS, KIND_ARGS, n, target_[n], alpha_[n], plan_.eps_rel,
                             plan_.line_search_steps, plan_.objective_mode, p))
          record(n, p, 0.0, r);
      }
      commit(id);
    }
    return r;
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
      if (!in_.owned_hex.empty() && !in_.owned_hex[h]) continue;  // another rank counts it
      q.min_js = std::min(q.min_js, js[h]);
      q.inverted += js[h] <= 0.0;
    }
    return q;
  }

  void save_positions() override { saved_x_ = x_, saved_y_ = y_, saved_z_ = z_; }
  void restore_positions() override { x_ = saved_x_, y_ = saved_y_, z_ = saved_z_; }

  void download(HexMesh& mesh) override { mesh.x = x_, mesh.y = y_, mesh.z = z_; }

 private:
  // One Laplacian sub-pass over `set`, smart or plain as the two kernels are (laplace.cl). The
  // arrays are taken once, before the loop: the moves' push_back would make the compiler load
  // them again from the members for every node.
  template <bool kSmart>
  void laplace_sub_pass(const std::vector<int32_t>& set, PassResult& r) {
    moves_.clear();
    const double *x = x_.data(), *y = y_.data(), *z = z_.data(), *edge2 = edge2_.data();
    const int32_t *hex_nodes = mesh_.hex_nodes.data(), *nh_offsets = adj_.nh_offsets.data(),
                  *nh_hexes = adj_.nh_hexes.data(), *nn_offsets = adj_.nn_offsets.data(),
                  *nn_nodes = adj_.nn_nodes.data(), *gn_offsets = in_.entity.offsets.data(),
                  *gn_nodes = in_.entity.nodes.data(), *sa = in_.model.sa.data(),
                  *sb = in_.model.sb.data();
    const uint8_t *nh_corner = adj_.nh_corner.data(), *kind = in_.model.kind.data();
    const int mode = plan_.objective_mode;
    for (int32_t n : set) {
      double p[3], rel2;
      if (hs_laplace_step(x, y, z, hex_nodes, nh_offsets, nh_hexes, nh_corner, nn_offsets, nn_nodes,
                          gn_offsets, gn_nodes, edge2, &geom_, kind, sa, sb, kSmart, mode, n, p,
                          &rel2))
        record(n, p, rel2, r);
    }
  }

  struct Move {
    int32_t node;
    double p[3];
  };
  void record(int32_t n, const double p[3], double rel_move2, PassResult& r) {
    r.max_rel_move2 = std::max(r.max_rel_move2, rel_move2);
    ++r.moved;
    moves_.push_back({n, {p[0], p[1], p[2]}});
  }
  // Ends the sub-pass of set `id` (Jacobi: every move at once); ghosts of its nodes then take
  // their owners' new positions.
  void commit(int id) {
    for (const Move& m : moves_) x_[m.node] = m.p[0], y_[m.node] = m.p[1], z_[m.node] = m.p[2];
    if (in_.parallel) in_.parallel->exchange(x_, y_, z_, id);
  }

  const BackendInput in_;
  const HexMesh& mesh_;
  const MeshAdjacency& adj_;
  const SmoothPlan& plan_;
  std::vector<double> x_, y_, z_;
  std::vector<double> saved_x_, saved_y_, saved_z_;
  std::vector<double> alpha_, target_, edge2_;
  std::vector<uint8_t> marked_;
  std::vector<Move> moves_;
  const hs_geometry geom_;  // a view of in_.model.geometry
};

#undef ARGS
#undef KIND_ARGS

}  // namespace

std::unique_ptr<SmoothBackend> make_reference_backend(BackendInput input) {
  return std::make_unique<ReferenceBackend>(std::move(input));
}

}  // namespace hexsmooth
