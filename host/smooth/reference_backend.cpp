// The reference backend: plain C++ loops over the shared per-node operations of
// kernels/common/node_ops.h, the same code the OpenCL kernels run.
#include <algorithm>
#include <cmath>

#include "smooth/backend.hpp"

extern "C" {
#include "common/node_ops.h"
}

namespace hexsmooth {
namespace {

// The shared node operations take the mesh arrays one by one (OpenCL 1.2 has no struct of
// pointers).
#define ARGS                                                                       \
  x_.data(), y_.data(), z_.data(), mesh_.hex_nodes.data(), adj_.nh_offsets.data(), \
      adj_.nh_hexes.data(), adj_.nh_corner.data()

class ReferenceBackend final : public SmoothBackend {
 public:
  ReferenceBackend(const HexMesh& mesh, const MeshAdjacency& adj,
                   std::vector<std::vector<int32_t>> sets, const NodeOpSettings& s)
      : mesh_(mesh), adj_(adj), sets_(std::move(sets)), s_(s), x_(mesh.x), y_(mesh.y), z_(mesh.z) {
    alpha_.assign(mesh.num_nodes(), 0.0);
    target_.assign(mesh.num_nodes(), 0.0);
    marked_.assign(mesh.num_nodes(), 0);
  }

  const char* name() const override { return "reference"; }

  PassResult laplace(int set, bool smart) override {
    PassResult r;
    moves_.clear();
    for (int32_t n : sets_[set]) {
      double p[3];
      hs_laplace_target(x_.data(), y_.data(), z_.data(), adj_.nn_offsets.data(),
                        adj_.nn_nodes.data(), n, p);
      if (smart && !hs_laplace_accept(ARGS, n, p, 0.0, s_.objective_mode)) continue;
      record(n, p, r);
    }
    commit();
    return r;
  }

  void begin_optimization() override {
    for (int32_t n = 0; n < mesh_.num_nodes(); ++n) {
      alpha_[n] = hs_node_mean_edge(x_.data(), y_.data(), z_.data(), adj_.nn_offsets.data(),
                                    adj_.nn_nodes.data(), n);
      target_[n] = !s_.size_factor ? 0.0 : s_.target_size > 0 ? s_.target_size : alpha_[n];
    }
  }

  int64_t mark_targets(double threshold) override {
    const std::vector<double> js = hex_quality();
    std::vector<uint8_t> near_bad(mesh_.num_nodes(), 0);  // nodes of the bad hexes
    for (int32_t h = 0; h < mesh_.num_hexes(); ++h)
      if (js[h] <= threshold)
        for (int a = 0; a < 8; ++a) near_bad[mesh_.hex_nodes[8 * size_t(h) + a]] = 1;
    int64_t count = 0;
    for (int32_t n = 0; n < mesh_.num_nodes(); ++n) {
      // One layer more: a node is targeted when any hex around it has a node of a bad hex.
      uint8_t mark = 0;
      for (int32_t i = adj_.nh_offsets[n]; i < adj_.nh_offsets[n + 1] && !mark; ++i)
        for (int a = 0; a < 8; ++a)
          if (near_bad[mesh_.hex_nodes[8 * size_t(adj_.nh_hexes[i]) + a]]) mark = 1;
      marked_[n] = mark && !mesh_.fixed[n];
      count += marked_[n];
    }
    return count;
  }

  PassResult optimize(int set) override {
    PassResult r;
    moves_.clear();
    for (int32_t n : sets_[set]) {
      if (!marked_[n]) continue;
      double p[3] = {0, 0, 0};
      if (hs_optimize_node(ARGS, n, target_[n], alpha_[n], s_.eps_rel, s_.line_search_steps,
                           s_.objective_mode, p))
        record(n, p, r);
    }
    commit();
    return r;
  }

  std::vector<double> hex_quality() override {
    std::vector<double> js(mesh_.num_hexes());
    for (int32_t h = 0; h < mesh_.num_hexes(); ++h) {
      double c[24];
      for (int a = 0; a < 8; ++a) {
        const int32_t n = mesh_.hex_nodes[8 * size_t(h) + a];
        c[3 * a] = x_[n], c[3 * a + 1] = y_[n], c[3 * a + 2] = z_[n];
      }
      js[h] = hs_hex_scaled_jacobian(c);
    }
    return js;
  }

  QualityStats quality_stats() override {
    QualityStats q;
    for (double v : hex_quality()) {
      q.min_js = std::min(q.min_js, v);
      q.inverted += v <= 0.0;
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
  void record(int32_t n, const double p[3], PassResult& r) {
    const double rel = hs_relative_move(x_.data(), y_.data(), z_.data(), adj_.nn_offsets.data(),
                                        adj_.nn_nodes.data(), n, p);
    r.max_rel_move = std::max(r.max_rel_move, rel);
    ++r.moved;
    moves_.push_back({n, {p[0], p[1], p[2]}});
  }
  void commit() {
    for (const Move& m : moves_) x_[m.node] = m.p[0], y_[m.node] = m.p[1], z_[m.node] = m.p[2];
  }

  const HexMesh& mesh_;
  const MeshAdjacency& adj_;
  std::vector<std::vector<int32_t>> sets_;
  NodeOpSettings s_;
  std::vector<double> x_, y_, z_;
  std::vector<double> saved_x_, saved_y_, saved_z_;
  std::vector<double> alpha_, target_;
  std::vector<uint8_t> marked_;
  std::vector<Move> moves_;
};

#undef ARGS

}  // namespace

std::unique_ptr<SmoothBackend> make_reference_backend(const HexMesh& mesh, const MeshAdjacency& adj,
                                                      std::vector<std::vector<int32_t>> sets,
                                                      const NodeOpSettings& settings) {
  return std::make_unique<ReferenceBackend>(mesh, adj, std::move(sets), settings);
}

}  // namespace hexsmooth
