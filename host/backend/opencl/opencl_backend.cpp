// The OpenCL backend: the schedule's passes as kernel launches (kernels/*.cl) over device buffers
// allocated once. Positions are double-buffered: a pass reads x/y/z and writes nx/ny/nz, and a
// commit launch ends it. Only per-work-group counts, minima and maxima come back between passes.
#include <algorithm>
#include <cstring>
#include <map>
#include <memory>

#include "backend/backend.hpp"
#include "backend/opencl/devices.hpp"
#include "util/errors.hpp"

extern "C" {
#include "common/node_ops.h"
}

namespace hexsmooth {
namespace {

constexpr size_t kGuardBytes = 64;  // after each written buffer, checked at the end
constexpr unsigned char kGuardByte = 0xA5;

class OpenClBackend final : public SmoothBackend {
 public:
  OpenClBackend(std::shared_ptr<ClRuntime> rt, const BackendInput& p, int work_group_size)
      : parallel_(p.parallel),
        owned_node_(p.owned_node),
        owned_hex_(p.owned_hex),
        rt_(std::move(rt)),
        q_(rt_->queue),
        s_(p.plan),
        nn_(p.mesh.num_nodes()),
        nh_(p.mesh.num_hexes()) {
    const HexMesh& mesh = p.mesh;
    const MeshAdjacency& adj = p.adj;
    const int64_t free_nodes = std::count(mesh.fixed.begin(), mesh.fixed.end(), 0);
    const std::vector<std::vector<int32_t>>& all = p.sub_passes.sets();
    colours_ = p.sub_passes.ids(SubPassPlan::Pass::kColoured).size();
    for (const auto& set : all) {
      covers_all_free_.push_back(static_cast<int64_t>(set.size()) == free_nodes);
      set_begin_.push_back(static_cast<int>(set_nodes_host_.size()));
      set_nodes_host_.insert(set_nodes_host_.end(), set.begin(), set.end());
      set_count_.push_back(static_cast<int>(set.size()));
      max_set_ = std::max(max_set_, set.size());
    }
    x_ = input(mesh.x), y_ = input(mesh.y), z_ = input(mesh.z);
    nx_ = input(mesh.x), ny_ = input(mesh.y), nz_ = input(mesh.z);
    for (const cl::Buffer& b : {x_, y_, z_, nx_, ny_, nz_})
      guarded_.emplace_back(b, 8 * size_t(nn_));
    hex_nodes_ = input(mesh.hex_nodes);
    nh_offsets_ = input(adj.nh_offsets), nh_hexes_ = input(adj.nh_hexes);
    nh_corner_ = input(adj.nh_corner);
    nn_offsets_ = input(adj.nn_offsets), nn_nodes_ = input(adj.nn_nodes);
    set_nodes_ = input(set_nodes_host_);
    fixed_ = input(mesh.fixed);
    edge2_ = input(mean_edge2(mesh, adj));
    gn_offsets_ = input(p.entity.offsets), gn_nodes_ = input(p.entity.nodes);
    prog_ = input(p.model.program), kind_ = input(p.model.kind);
    sa_ = input(p.model.sa), sb_ = input(p.model.sb);
    geom_count_ = p.model.count;
    marked_ = output(nn_), touches_ = output(nn_);
    alpha_ = output(8 * size_t(nn_)), target_ = output(8 * size_t(nn_));
    hex_js_ = output(8 * size_t(nh_));
    const size_t slots = std::max<size_t>(max_set_, 1);
    f0_ = output(8 * slots), neg0_ = output(4 * slots), dir_ = output(24 * slots);
    has_dir_ = output(slots);

    if (parallel_) {  // per set id (coloured, then plain; -1 last): its nodes to send / receive
      std::vector<int32_t> send, recv;
      size_t most_send = 0, most_recv = 0;
      for (int id = 0; id <= int(all.size()); ++id) {
        const int set = id < int(all.size()) ? id : SubPassPlan::kAllNodes;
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
    for (const char* name :
         {"hs_laplace_plain", "hs_laplace_smart", "hs_commit", "hs_gradient", "hs_line_search",
          "hs_begin_optimization", "hs_hex_quality", "hs_mark_touching", "hs_mark_targets",
          "hs_pack_nodes", "hs_unpack_nodes"})
      kernels_[name] = cl::Kernel(rt_->program, name);
    size_t kernel_max = rt_->info.max_work_group;  // what every kernel accepts on this device
    for (auto& [name, k] : kernels_)
      kernel_max =
          std::min(kernel_max, k.getWorkGroupInfo<CL_KERNEL_WORK_GROUP_SIZE>(rt_->info.device));
    wg_ = work_group_size > 0 ? size_t(work_group_size) : std::min<size_t>(64, kernel_max);
    if (wg_ > kernel_max)
      throw InputError("--work-group-size " + std::to_string(wg_) + ": the device allows at most " +
                       std::to_string(kernel_max));
    // Room for the groups of every sub-pass of a pass (each set rounds up once) or of one sweep.
    const size_t groups =
        (std::max<size_t>({size_t(nn_), size_t(nh_), 1}) + wg_ - 1) / wg_ + set_count_.size() + 1;
    group_int_ = output(4 * groups), group_double_ = output(8 * groups);
  }

  const char* name() const override { return "opencl"; }

  PassResult laplace_pass(bool smart) override {
    cl::Kernel& k = kernels_[smart ? "hs_laplace_smart" : "hs_laplace_plain"];
    size_t base = 0;
    const size_t first = smart ? 0 : colours_, end = smart ? colours_ : set_count_.size();
    for (size_t set = first; set < end; ++set) {
      const int count = set_count_[set];
      if (count == 0) {
        exchange(int(set));  // every rank runs every sub-pass's exchange
        continue;
      }
      set_args(k, x_, y_, z_, nx_, ny_, nz_, nn_offsets_, nn_nodes_, edge2_, set_nodes_,
               set_begin_[set], count, group_int_, group_double_, cl::Local(4 * wg_),
               cl::Local(8 * wg_), int(base));
      cl_uint i = 17;
      if (smart) {
        for (const cl::Buffer* b : {&hex_nodes_, &nh_offsets_, &nh_hexes_, &nh_corner_})
          k.setArg(i++, *b);
        k.setArg(i++, s_.objective_mode);
      }
      set_geometry_args(k, i, true);
      base += launch(k, count);
      commit(set);
    }
    PassResult r;  // one read for the whole pass: the sub-passes wrote their own group ranges
    for (int v : read<int>(group_int_, base)) r.moved += v;
    for (double v : read<double>(group_double_, base))
      r.max_rel_move2 = std::max(r.max_rel_move2, v);
    return r;
  }

  void begin_optimization() override {
    cl::Kernel& k = kernels_["hs_begin_optimization"];
    set_args(k, x_, y_, z_, nn_offsets_, nn_nodes_, nn_, int(s_.size_factor), s_.target_size,
             alpha_, target_);
    launch(k, nn_);
  }

  int64_t mark_targets(double threshold, bool boundary_nodes) override {
    run_quality();
    cl::Kernel& touch = kernels_["hs_mark_touching"];
    set_args(touch, nh_offsets_, nh_hexes_, hex_js_, threshold, nn_, touches_);
    launch(touch, nn_);
    cl::Kernel& mark = kernels_["hs_mark_targets"];
    set_args(mark, hex_nodes_, nh_offsets_, nh_hexes_, touches_, fixed_, nn_, marked_, group_int_,
             cl::Local(4 * wg_), kind_, int(boundary_nodes));
    int64_t total = 0;
    const size_t groups = launch(mark, nn_);
    if (!owned_node_.empty()) {  // distributed: count the owned nodes only
      const std::vector<uint8_t> marked = read<uint8_t>(marked_, nn_);
      for (int32_t n = 0; n < nn_; ++n) total += marked[n] && owned_node_[n];
      return total;
    }
    for (int v : read<int>(group_int_, groups)) total += v;
    return total;
  }

  PassResult optimize_pass() override {
    cl::Kernel& g = kernels_["hs_gradient"];
    cl::Kernel& ls = kernels_["hs_line_search"];
    size_t base = 0;
    for (size_t set = 0; set < colours_; ++set) {
      const int count = set_count_[set];
      if (count == 0) {
        exchange(int(set));
        continue;
      }
      set_args(g, x_, y_, z_, hex_nodes_, nh_offsets_, nh_hexes_, nh_corner_, set_nodes_,
               set_begin_[set], count, marked_, alpha_, target_, s_.eps_rel, s_.objective_mode, f0_,
               neg0_, dir_, has_dir_);
      set_geometry_args(g, 19, false);
      launch(g, count);
      set_args(ls, x_, y_, z_, hex_nodes_, nh_offsets_, nh_hexes_, nh_corner_, set_nodes_,
               set_begin_[set], count, alpha_, target_, s_.line_search_steps, s_.objective_mode,
               f0_, neg0_, dir_, has_dir_, nx_, ny_, nz_, group_int_, cl::Local(4 * wg_),
               int(base));
      set_geometry_args(ls, 24, false);
      base += launch(ls, count);
      commit(set);
    }
    PassResult r;
    for (int v : read<int>(group_int_, base)) r.moved += v;
    return r;
  }

  std::vector<double> hex_quality() override {
    run_quality();
    return read<double>(hex_js_, nh_);
  }

  QualityStats quality_stats() override {
    if (!owned_hex_.empty()) {  // distributed: only the hexes this rank owns count
      QualityStats q;
      const std::vector<double> js = hex_quality();
      for (size_t h = 0; h < js.size(); ++h)
        if (owned_hex_[h]) q.min_js = std::min(q.min_js, js[h]), q.inverted += js[h] <= 0.0;
      return q;
    }
    const size_t groups = run_quality();
    QualityStats q;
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
  }

  void download(HexMesh& mesh) override {
    mesh.x = read<double>(x_, nn_), mesh.y = read<double>(y_, nn_), mesh.z = read<double>(z_, nn_);
  }

  bool guards_intact() override {
    for (const auto& [buffer, size] : guarded_) {
      std::vector<unsigned char> tail(kGuardBytes);
      q_.enqueueReadBuffer(buffer, CL_TRUE, size, kGuardBytes, tail.data());
      for (unsigned char b : tail)
        if (b != kGuardByte) return false;
    }
    return true;
  }

 private:
  // A read-only device copy of a host array, with a guard region behind it.
  template <typename T>
  cl::Buffer input(const std::vector<T>& host) {
    const size_t bytes = std::max<size_t>(host.size() * sizeof(T), sizeof(T));
    std::vector<unsigned char> staging(bytes + kGuardBytes, kGuardByte);
    if (!host.empty()) std::memcpy(staging.data(), host.data(), host.size() * sizeof(T));
    return cl::Buffer(rt_->context, CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, staging.size(),
                      staging.data());
  }
  // A device buffer the kernels write, guard region included and registered for the check.
  cl::Buffer output(size_t bytes) {
    bytes = std::max<size_t>(bytes, 8);
    std::vector<unsigned char> staging(bytes + kGuardBytes, kGuardByte);
    cl::Buffer b(rt_->context, CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, staging.size(),
                 staging.data());
    guarded_.emplace_back(b, bytes);
    return b;
  }
  template <typename T>
  std::vector<T> read(const cl::Buffer& b, size_t count) {
    std::vector<T> out(count);
    if (count) q_.enqueueReadBuffer(b, CL_TRUE, 0, count * sizeof(T), out.data());
    return out;
  }
  void copy(const cl::Buffer& from, const cl::Buffer& to) {
    if (nn_ > 0) q_.enqueueCopyBuffer(from, to, 0, 0, 8 * size_t(nn_));
  }
  template <typename... Args>
  static void set_args(cl::Kernel& k, const Args&... args) {
    cl_uint i = 0;
    (k.setArg(i++, args), ...);
  }
  // Launches k over `count` work-items rounded up to whole work-groups; returns the group count.
  size_t launch(cl::Kernel& k, size_t count) {
    const size_t groups = (count + wg_ - 1) / wg_;
    if (groups == 0) return 0;  // a rank's part can be empty (a grid block outside the part)
    q_.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(groups * wg_), cl::NDRange(wg_));
    return groups;
  }
  // The geometry arguments at the end of a kernel's list, from index i: (gn CSR,) program, its
  // instruction count, kind, sa, sb.
  void set_geometry_args(cl::Kernel& k, cl_uint i, bool with_neighbours) {
    if (with_neighbours) k.setArg(i++, gn_offsets_), k.setArg(i++, gn_nodes_);
    k.setArg(i++, prog_), k.setArg(i++, geom_count_), k.setArg(i++, kind_), k.setArg(i++, sa_);
    k.setArg(i, sb_);
  }

  // Ends a pass. x/y/z always hold the positions; nx/ny/nz hold the fixed nodes too (they never
  // move), so a pass that wrote every free node can swap the buffers instead of copying back.
  void commit(int set) {
    if (covers_all_free_[set]) {
      std::swap(x_, nx_), std::swap(y_, ny_), std::swap(z_, nz_);
    } else {
      cl::Kernel& k = kernels_["hs_commit"];
      set_args(k, x_, y_, z_, nx_, ny_, nz_, set_nodes_, set_begin_[set], set_count_[set]);
      launch(k, set_count_[set]);
    }
    exchange(set);
  }
  // Distributed run: after a sub-pass of `set` (-1: any), ghosts of its nodes take their owners'
  // new positions, in both buffers so that they agree outside a pass. Only the nodes sent and
  // received cross to the host.
  void exchange(int set) {
    if (!parallel_) return;
    const size_t id = set < 0 ? send_count_.size() - 1 : size_t(set);
    const int sends = send_count_[id], recvs = recv_count_[id];
    cl::Kernel& pack = kernels_["hs_pack_nodes"];
    set_args(pack, x_, y_, z_, send_list_, send_begin_[id], sends, send_buf_);
    if (sends > 0) launch(pack, size_t(sends));
    const std::vector<double> send = read<double>(send_buf_, 3 * size_t(sends));
    std::vector<double> recv;
    parallel_->exchange_packed(set, send, recv);
    if (recvs == 0) return;
    q_.enqueueWriteBuffer(recv_buf_, CL_TRUE, 0, recv.size() * sizeof(double), recv.data());
    cl::Kernel& unpack = kernels_["hs_unpack_nodes"];
    set_args(unpack, recv_buf_, recv_list_, recv_begin_[id], recvs, x_, y_, z_, nx_, ny_, nz_);
    launch(unpack, size_t(recvs));
  }
  size_t run_quality() {
    cl::Kernel& k = kernels_["hs_hex_quality"];
    set_args(k, x_, y_, z_, hex_nodes_, nh_, hex_js_, group_double_, group_int_, cl::Local(8 * wg_),
             cl::Local(4 * wg_));
    return launch(k, nh_);
  }

  ParallelHooks* parallel_;
  std::vector<uint8_t> owned_node_, owned_hex_;
  std::shared_ptr<ClRuntime> rt_;
  cl::CommandQueue q_;
  SmoothPlan s_;
  int nn_, nh_;
  size_t wg_ = 64, max_set_ = 0;
  std::vector<int32_t> set_nodes_host_;
  size_t colours_ = 0;  // sets [0, colours_) colour the free nodes; the last has all
  std::vector<int> set_begin_, set_count_;
  std::vector<bool> covers_all_free_;  // the set holds every free node (the paper's Jacobi pass)
  cl::Buffer x_, y_, z_, nx_, ny_, nz_, sx_, sy_, sz_;
  cl::Buffer gn_offsets_, gn_nodes_, prog_, kind_, sa_, sb_;
  int geom_count_ = 0;
  cl::Buffer edge2_, hex_nodes_, nh_offsets_, nh_hexes_, nh_corner_, nn_offsets_, nn_nodes_,
      set_nodes_, fixed_;
  cl::Buffer marked_, touches_, alpha_, target_, hex_js_, f0_, neg0_, dir_, has_dir_;
  cl::Buffer group_int_, group_double_;
  cl::Buffer send_list_, recv_list_, send_buf_, recv_buf_;              // ghost exchange
  std::vector<int> send_begin_, send_count_, recv_begin_, recv_count_;  // per set id, -1 last
  bool saved_ = false;
  std::vector<std::pair<cl::Buffer, size_t>> guarded_;  // buffer, bytes before its guard
  std::map<std::string, cl::Kernel> kernels_;
};

}  // namespace

std::unique_ptr<SmoothBackend> make_opencl_backend(int device, int work_group_size,
                                                   const BackendInput& problem) {
  return std::make_unique<OpenClBackend>(open_device(device), problem, work_group_size);
}

}  // namespace hexsmooth
