// The OpenCL backend: the schedule's passes as kernel launches (kernels/*.cl) over device buffers
// allocated once. Positions are double-buffered: a pass reads x/y/z and writes nx/ny/nz, and a
// commit launch ends it. Only the nodes whose inputs changed are evaluated (active sets: the
// kernels check the stamps, ActiveClock keeps the ticks). Only per-work-group counts, minima and
// maxima come back between passes. Each kernel has one descriptor below (run_*) that sets its whole
// argument list, in the order of its signature, and launches it; the kernels themselves are the
// runtime's, created once.
#include <algorithm>
#include <cstring>
#include <memory>

#include "backend/active_clock.hpp"
#include "backend/backend.hpp"
#include "backend/opencl/devices.hpp"
#include "util/errors.hpp"

namespace hexsmooth {
namespace {

constexpr size_t kGuardBytes = 64;  // after each written buffer, checked at the end
constexpr unsigned char kGuardByte = 0xA5;

class OpenClBackend final : public SmoothBackend {
  // Nodes [begin, begin + count) of a list buffer: a kernel's work-items.
  struct NodeList {
    const cl::Buffer& nodes;
    int begin, count;
  };

 public:
  OpenClBackend(std::shared_ptr<ClRuntime> rt, const BackendInput& in, int work_group_size)
      : rt_(std::move(rt)),
        k_(rt_->kernels),
        q_(rt_->queue),
        plan_(in.plan),
        parallel_(in.parallel),
        owned_node_(in.owned_node),
        owned_hex_(in.owned_hex),
        nn_(in.mesh.num_nodes()),
        nh_(in.mesh.num_hexes()),
        clock_(in.plan.active_sets) {
    upload_mesh(in);
    upload_sets(in);
    if (parallel_) upload_exchange_lists(in.sub_passes.count());
    choose_work_group(work_group_size);
    allocate_results();
  }

  const char* name() const override { return "opencl"; }

  PassResult laplace_pass(LaplaceStep step) override {
    const bool smart = step != LaplaceStep::kPlain, guarded = step == LaplaceStep::kGuarded;
    clock_.enter(step);
    using Sets = SubPassPlan::Pass;
    int base = 0;  // the sub-passes write their own ranges of per-group results
    for (int set : ids_.ids(smart ? Sets::kColoured : Sets::kPlain)) {
      clock_.next_sub_pass();
      if (set_count_[set] > 0) {
        base += int(run_laplace(set, smart, guarded, base));
        commit(set);
      } else {
        exchange(set);  // every rank runs every sub-pass's exchange
      }
    }
    PassResult r;  // one read for the whole pass
    for (int v : read<int>(group_int_, base)) r.moved += v;
    for (double v : read<double>(group_double_, base))
      r.max_rel_move2 = std::max(r.max_rel_move2, v);
    for (int v : read<int>(group_visited_, base)) r.visited += v;
    return r;
  }

  void begin_optimization() override {
    clock_.enter(Pass::kOptimize);
    clock_.invalidate();  // new scales: every target is evaluated once more
    run_begin_optimization();
  }

  int64_t mark_targets(double threshold, bool boundary_nodes) override {
    clock_.marks_changed();
    run_hex_quality();
    run_mark_touching(threshold);
    run_mark_targets(boundary_nodes);
    const std::vector<uint8_t> marked = read<uint8_t>(marked_, nn_);
    list_targets(marked);
    int64_t total = 0;  // a distributed run counts the owned nodes only
    for (int32_t n = 0; n < nn_; ++n) total += marked[n] && (owned_node_.empty() || owned_node_[n]);
    return total;
  }

  // Over the targets listed at the last marking: the launches cover the marked nodes of each set
  // only (on a CPU device a launch costs by its work-groups, marked nodes or not).
  PassResult optimize_pass() override {
    clock_.enter(Pass::kOptimize);
    int base = 0;
    for (int set : ids_.ids(SubPassPlan::Pass::kColoured)) {
      clock_.next_sub_pass();
      const NodeList targets{targets_, target_begin_[set], target_count_[set]};
      if (targets.count > 0) {
        run_gradient(targets);
        base += int(run_line_search(targets, base));
        run_commit(targets, true);  // nx holds only the targets' new positions: no swap
      }
      exchange(set);
    }
    PassResult r;
    for (int v : read<int>(group_int_, base)) r.moved += v;
    for (int v : read<int>(group_visited_, base)) r.visited += v;
    return r;
  }

  std::vector<double> hex_quality() override {
    run_hex_quality();
    return read<double>(hex_js_, nh_);
  }

  QualityStats quality_stats() override {
    QualityStats q;
    if (!owned_hex_.empty()) {  // distributed: only the hexes this rank owns count
      const std::vector<double> js = hex_quality();
      for (size_t h = 0; h < js.size(); ++h)
        if (owned_hex_[h]) q.min_js = std::min(q.min_js, js[h]), q.inverted += js[h] <= 0.0;
      return q;
    }
    const size_t groups = run_hex_quality();
    for (double v : read<double>(group_double_, groups)) q.min_js = std::min(q.min_js, v);
    for (int v : read<int>(group_int_, groups)) q.inverted += v;
    return q;
  }

  void save_positions() override {
    if (!saved_) {
      sx_ = output(8 * size_t(nn_)), sy_ = output(8 * size_t(nn_)), sz_ = output(8 * size_t(nn_));
      saved_ = true;
    }
    copy(x_, sx_), copy(y_, sy_), copy(z_, sz_);
  }
  void restore_positions() override {
    copy(sx_, x_), copy(sy_, y_), copy(sz_, z_);
    copy(sx_, nx_), copy(sy_, ny_), copy(sz_, nz_);  // both buffers agree outside a pass
    clock_.invalidate();  // positions went back: no earlier evaluation stands
    js_cached_ = false;
  }

  void download(HexMesh& mesh) override {
    mesh.x = read<double>(x_, nn_), mesh.y = read<double>(y_, nn_), mesh.z = read<double>(z_, nn_);
  }

  bool guards_intact() override {
    for (const auto& [buffer, size] : guarded_) {
      std::vector<unsigned char> tail(kGuardBytes);
      read_buffer(q_, buffer, size, kGuardBytes, tail.data());
      for (unsigned char b : tail)
        if (b != kGuardByte) return false;
    }
    return true;
  }

 private:
  using Pass = ActiveClock::Pass;

  // ---- Construction, in steps ----

  // Positions (twice: the Jacobi double buffer), connectivity, CSR adjacency, fixed flags, the
  // convergence scale, and the geometry model with its entity neighbours.
  void upload_mesh(const BackendInput& in) {
    const HexMesh& mesh = in.mesh;
    const MeshAdjacency& adj = in.adj;
    x_ = input(mesh.x), y_ = input(mesh.y), z_ = input(mesh.z);
    nx_ = input(mesh.x), ny_ = input(mesh.y), nz_ = input(mesh.z);
    for (const cl::Buffer& b : {x_, y_, z_, nx_, ny_, nz_})
      guarded_.emplace_back(b, 8 * size_t(nn_));
    hex_nodes_ = input(mesh.hex_nodes);
    nh_offsets_ = input(adj.nh_offsets), nh_hexes_ = input(adj.nh_hexes);
    nh_corner_ = input(adj.nh_corner);
    nn_offsets_ = input(adj.nn_offsets), nn_nodes_ = input(adj.nn_nodes);
    fixed_ = input(mesh.fixed);
    edge2_ = input(mean_edge2(mesh, adj));
    gn_offsets_ = input(in.entity.offsets), gn_nodes_ = input(in.entity.nodes);
    const GeometryBuffers& g = in.model.geometry;
    geom_kind_ = g.kind, geom_count_ = g.count;
    geom_reals_ = input(g.reals), geom_ints_ = input(g.ints);
    kind_ = input(in.model.kind), sa_ = input(in.model.sa), sb_ = input(in.model.sb);
  }

  // Every set of the sub-pass plan in one buffer, at set_begin_[id], set_count_[id] nodes.
  void upload_sets(const BackendInput& in) {
    ids_ = in.sub_passes;
    const int64_t free_nodes = std::count(in.mesh.fixed.begin(), in.mesh.fixed.end(), 0);
    std::vector<int32_t> nodes;
    for (const auto& set : ids_.sets()) {
      covers_all_free_.push_back(static_cast<int64_t>(set.size()) == free_nodes);
      set_begin_.push_back(static_cast<int>(nodes.size()));
      set_count_.push_back(static_cast<int>(set.size()));
      nodes.insert(nodes.end(), set.begin(), set.end());
    }
    set_nodes_ = input(nodes);
    targets_ = input(std::vector<int32_t>(nodes.size()));  // room for every node of every set
    target_begin_.assign(set_count_.size(), 0), target_count_.assign(set_count_.size(), 0);
  }

  // The marked nodes of each coloured set, in set order, into targets_ (optimize_pass's items).
  void list_targets(const std::vector<uint8_t>& marked) {
    std::vector<int32_t> list;
    for (int set : ids_.ids(SubPassPlan::Pass::kColoured)) {
      target_begin_[set] = int(list.size());
      for (int32_t n : ids_.nodes(set))
        if (marked[n]) list.push_back(n);
      target_count_[set] = int(list.size()) - target_begin_[set];
    }
    if (!list.empty()) write_buffer(q_, targets_, list.size() * sizeof(int32_t), list.data());
  }

  // Distributed run: per set id, then SubPassPlan::kAllNodes last, the nodes to send / receive.
  void upload_exchange_lists(int sets) {
    std::vector<int32_t> send, recv;
    size_t most_send = 0, most_recv = 0;
    for (int slot = 0; slot <= sets; ++slot) {
      const int set = slot < sets ? slot : SubPassPlan::kAllNodes;
      const auto& out = parallel_->send_nodes(set);
      const auto& in = parallel_->recv_nodes(set);
      send_begin_.push_back(int(send.size())), send_count_.push_back(int(out.size()));
      recv_begin_.push_back(int(recv.size())), recv_count_.push_back(int(in.size()));
      send.insert(send.end(), out.begin(), out.end());
      recv.insert(recv.end(), in.begin(), in.end());
      most_send = std::max(most_send, out.size()), most_recv = std::max(most_recv, in.size());
    }
    send_list_ = input(send), recv_list_ = input(recv);
    send_buf_ = output(24 * most_send);
    recv_buf_ = input(std::vector<double>(3 * most_recv));
  }

  void choose_work_group(int requested) {
    const size_t most = std::min(rt_->info.max_work_group, k_.max_work_group());
    wg_ = requested > 0 ? size_t(requested) : std::min<size_t>(64, most);
    if (wg_ > most)
      throw InputError("--work-group-size " + std::to_string(wg_) + ": the device allows at most " +
                       std::to_string(most));
  }

  // What the kernels write besides positions: per-node optimization data, per-hex Js, per-slot
  // gradient data, room for the per-group results of every sub-pass of a pass (each set rounds
  // up once) or of one sweep, and the active-set stamps (zero: nothing evaluated yet).
  void allocate_results() {
    marked_ = output(nn_), touches_ = output(nn_);
    alpha_ = output(8 * size_t(nn_)), target_ = output(8 * size_t(nn_));
    hex_js_ = output(8 * size_t(nh_));
    const size_t slots = std::max<size_t>(ids_.largest(), 1);
    f0_ = output(8 * slots), neg0_ = output(4 * slots), dir_ = output(24 * slots);
    has_dir_ = output(slots);
    const size_t groups =
        (std::max<size_t>({size_t(nn_), size_t(nh_), 1}) + wg_ - 1) / wg_ + set_count_.size() + 1;
    group_int_ = output(4 * groups), group_double_ = output(8 * groups);
    group_visited_ = output(4 * groups);
    changed_ = output(4 * size_t(nn_), 0), seen_ = output(4 * size_t(nn_), 0);
    last_moved_ = output(nn_, 0);
    js_seen_ = output(4 * size_t(nh_), 0);
  }

  // ---- One descriptor per kernel: its whole argument list in signature order, then the launch.
  // Each returns the work-groups it launched where the caller reads per-group results. ----

  size_t run_laplace(int set, bool smart, bool guarded, int group_base) {  // laplace.cl
    const ClKernel& k = smart ? k_.laplace_smart : k_.laplace_plain;
    const LocalBytes ints{4 * wg_}, doubles{8 * wg_};
    if (smart)
      bind(k, x_, y_, z_, nx_, ny_, nz_, nn_offsets_, nn_nodes_, edge2_, set_nodes_,
           set_begin_[set], set_count_[set], group_int_, group_double_, ints, doubles, group_base,
           hex_nodes_, nh_offsets_, nh_hexes_, nh_corner_, plan_.objective_mode, gn_offsets_,
           gn_nodes_, geom_kind_, geom_count_, geom_reals_, geom_ints_, kind_, sa_, sb_, marked_,
           int(guarded), changed_, seen_, last_moved_, clock_.tick(), clock_.epoch(),
           group_visited_, ints);
    else
      bind(k, x_, y_, z_, nx_, ny_, nz_, nn_offsets_, nn_nodes_, edge2_, set_nodes_,
           set_begin_[set], set_count_[set], group_int_, group_double_, ints, doubles, group_base,
           gn_offsets_, gn_nodes_, geom_kind_, geom_count_, geom_reals_, geom_ints_, kind_, sa_,
           sb_, changed_, seen_, last_moved_, clock_.tick(), clock_.epoch(), group_visited_, ints);
    return launch(q_, k, set_count_[set], wg_);
  }

  void run_commit(int set, bool copy) {
    run_commit(NodeList{set_nodes_, set_begin_[set], set_count_[set]}, copy);
  }
  void run_commit(const NodeList& l, bool copy) {  // laplace.cl
    bind(k_.commit, x_, y_, z_, nx_, ny_, nz_, l.nodes, l.begin, l.count, changed_, clock_.tick(),
         int(copy));
    launch(q_, k_.commit, size_t(l.count), wg_);
  }

  void run_pack(size_t slot) {  // laplace.cl
    bind(k_.pack_nodes, x_, y_, z_, send_list_, send_begin_[slot], send_count_[slot], send_buf_);
    launch(q_, k_.pack_nodes, send_count_[slot], wg_);
  }

  void run_unpack(size_t slot) {  // laplace.cl
    bind(k_.unpack_nodes, recv_buf_, recv_list_, recv_begin_[slot], recv_count_[slot], x_, y_, z_,
         nx_, ny_, nz_, changed_, clock_.tick());
    launch(q_, k_.unpack_nodes, recv_count_[slot], wg_);
  }

  void run_gradient(const NodeList& l) {  // optimize.cl
    bind(k_.gradient, x_, y_, z_, hex_nodes_, nh_offsets_, nh_hexes_, nh_corner_, l.nodes, l.begin,
         l.count, marked_, alpha_, target_, plan_.eps_rel, plan_.objective_mode, f0_, neg0_, dir_,
         has_dir_, geom_kind_, geom_count_, geom_reals_, geom_ints_, kind_, sa_, sb_, changed_,
         seen_, last_moved_, clock_.tick(), clock_.epoch());
    launch(q_, k_.gradient, size_t(l.count), wg_);
  }

  size_t run_line_search(const NodeList& l, int group_base) {  // optimize.cl
    bind(k_.line_search, x_, y_, z_, hex_nodes_, nh_offsets_, nh_hexes_, nh_corner_, l.nodes,
         l.begin, l.count, alpha_, target_, plan_.line_search_steps, plan_.objective_mode, f0_,
         neg0_, dir_, has_dir_, nx_, ny_, nz_, group_int_, LocalBytes{4 * wg_}, group_base,
         geom_kind_, geom_count_, geom_reals_, geom_ints_, kind_, sa_, sb_, last_moved_,
         group_visited_, LocalBytes{4 * wg_});
    return launch(q_, k_.line_search, size_t(l.count), wg_);
  }

  void run_begin_optimization() {  // optimize.cl
    bind(k_.begin_optimization, x_, y_, z_, nn_offsets_, nn_nodes_, nn_, int(plan_.size_factor),
         plan_.target_size, alpha_, target_);
    launch(q_, k_.begin_optimization, nn_, wg_);
  }

  size_t run_hex_quality() {  // quality.cl
    const bool all = !js_cached_ || !clock_.active();
    bind(k_.hex_quality, x_, y_, z_, hex_nodes_, nh_, hex_js_, group_double_, group_int_,
         LocalBytes{8 * wg_}, LocalBytes{4 * wg_}, changed_, js_seen_, clock_.tick(), int(all));
    js_cached_ = true;
    return launch(q_, k_.hex_quality, nh_, wg_);
  }

  void run_mark_touching(double threshold) {  // quality.cl
    bind(k_.mark_touching, nh_offsets_, nh_hexes_, hex_js_, threshold, nn_, touches_);
    launch(q_, k_.mark_touching, nn_, wg_);
  }

  void run_mark_targets(bool boundary_nodes) {  // quality.cl
    bind(k_.mark_targets, hex_nodes_, nh_offsets_, nh_hexes_, touches_, fixed_, nn_, marked_,
         kind_, int(boundary_nodes));
    launch(q_, k_.mark_targets, nn_, wg_);
  }

  // ---- Passes ----

  // Ends a sub-pass, stamping the nodes whose bits changed. x/y/z always hold the positions;
  // nx/ny/nz hold the fixed nodes too (they never move), so a pass that wrote every free node
  // can swap the buffers instead of copying back.
  void commit(int set) {
    const bool swap = covers_all_free_[set];
    if (swap) std::swap(x_, nx_), std::swap(y_, ny_), std::swap(z_, nz_);
    run_commit(set, !swap);
    exchange(set);
  }
  // Distributed run: after a sub-pass of `set` (SubPassPlan::kAllNodes: any), ghosts of its nodes
  // take their owners' new positions, in both buffers so that they agree outside a pass. Only
  // the nodes sent and received cross to the host.
  void exchange(int set) {
    if (!parallel_) return;
    const size_t slot = set == SubPassPlan::kAllNodes ? send_count_.size() - 1 : size_t(set);
    if (send_count_[slot] > 0) run_pack(slot);
    const std::vector<double> send = read<double>(send_buf_, 3 * size_t(send_count_[slot]));
    std::vector<double> recv;
    parallel_->exchange_packed(set, send, recv);
    if (recv_count_[slot] == 0) return;
    write_buffer(q_, recv_buf_, recv.size() * sizeof(double), recv.data());
    run_unpack(slot);
  }

  // ---- Buffers ----

  // A device copy of a host array, with a guard region behind it.
  template <typename T>
  cl::Buffer input(const std::vector<T>& host) {
    const size_t bytes = std::max<size_t>(host.size() * sizeof(T), sizeof(T));
    std::vector<unsigned char> staging(bytes + kGuardBytes, kGuardByte);
    if (!host.empty()) std::memcpy(staging.data(), host.data(), host.size() * sizeof(T));
    return make_buffer(rt_->context, staging.size(), staging.data());
  }
  // A device buffer the kernels write, guard region included and registered for the check.
  // fill: the bytes it starts with (the guard byte unless the kernels need a start).
  cl::Buffer output(size_t bytes, int fill = kGuardByte) {
    bytes = std::max<size_t>(bytes, 8);
    std::vector<unsigned char> staging(bytes + kGuardBytes, kGuardByte);
    std::fill(staging.begin(), staging.begin() + std::ptrdiff_t(bytes), (unsigned char)fill);
    cl::Buffer b = make_buffer(rt_->context, staging.size(), staging.data());
    guarded_.emplace_back(b, bytes);
    return b;
  }
  template <typename T>
  std::vector<T> read(const cl::Buffer& b, size_t count) {
    std::vector<T> out(count);
    if (count) read_buffer(q_, b, 0, count * sizeof(T), out.data());
    return out;
  }
  void copy(const cl::Buffer& from, const cl::Buffer& to) {
    if (nn_ > 0) copy_buffer(q_, from, to, 8 * size_t(nn_));
  }

  std::shared_ptr<ClRuntime> rt_;
  const KernelSet& k_;
  cl::CommandQueue q_;
  SmoothPlan plan_;
  GhostExchange* parallel_;
  std::vector<uint8_t> owned_node_, owned_hex_;
  int nn_, nh_;
  size_t wg_ = 64;
  SubPassPlan ids_;                         // the sets, kept for their ids and sizes
  std::vector<int> set_begin_, set_count_;  // per set id, into set_nodes_
  std::vector<bool> covers_all_free_;  // the set holds every free node (the paper's Jacobi pass)
  cl::Buffer targets_;                 // the marked nodes of each coloured set (list_targets)
  std::vector<int> target_begin_, target_count_;  // per set id, into targets_
  cl::Buffer x_, y_, z_, nx_, ny_, nz_, sx_, sy_, sz_;
  cl::Buffer gn_offsets_, gn_nodes_, geom_reals_, geom_ints_, kind_, sa_, sb_;
  int geom_kind_ = 0, geom_count_ = 0;
  cl::Buffer edge2_, hex_nodes_, nh_offsets_, nh_hexes_, nh_corner_, nn_offsets_, nn_nodes_,
      set_nodes_, fixed_;
  cl::Buffer marked_, touches_, alpha_, target_, hex_js_, f0_, neg0_, dir_, has_dir_;
  cl::Buffer group_int_, group_double_, group_visited_;
  // Active sets (kernels/common/active_set.h): per-node stamps and the sub-pass clock.
  cl::Buffer changed_, seen_, last_moved_;
  ActiveClock clock_;
  cl::Buffer js_seen_;      // per hex: the tick its cached hex_js_ was computed at
  bool js_cached_ = false;  // hex_js_ holds every hex's Js at js_seen_ (not after a restore)
  cl::Buffer send_list_, recv_list_, send_buf_, recv_buf_;              // ghost exchange
  std::vector<int> send_begin_, send_count_, recv_begin_, recv_count_;  // per set id, all last
  bool saved_ = false;
  std::vector<std::pair<cl::Buffer, size_t>> guarded_;  // buffer, bytes before its guard
};

}  // namespace

std::unique_ptr<SmoothBackend> make_opencl_backend(int device, int work_group_size,
                                                   const BackendInput& input) {
  return std::make_unique<OpenClBackend>(open_device(device), input, work_group_size);
}

}  // namespace hexsmooth
