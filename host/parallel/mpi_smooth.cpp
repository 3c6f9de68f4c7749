#include "parallel/mpi_smooth.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "backend/opencl/devices.hpp"
#include "generate/hex_generator.hpp"
#include "io/mesh_io.hpp"
#include "mesh/checksum.hpp"
#include "io/mesh_pieces.hpp"
#include "util/byte_pack.hpp"
#include "parallel/local_part.hpp"
#include "parallel/rank_piece.hpp"
#include "quality/quality.hpp"
#include "smooth/colouring.hpp"
#include "util/errors.hpp"
#include "util/timing.hpp"

namespace hexsmooth {
namespace {

void check(int status, const char* call) {
  if (status != MPI_SUCCESS)
    throw std::runtime_error(std::string(call) + " failed (" + std::to_string(status) + ")");
}

class MpiHooks final : public ParallelHooks {
 public:
  explicit MpiHooks(const LocalPart& lp) : lp_(lp) {
    all_ = lists(lp.send, lp.recv);
  }

  // Which ghosts are in each set is the owner's knowledge: one exchange of membership flags per
  // set tells every rank, so both sides of each message filter their lists (in global-id order)
  // the same way.
  void define_sets(const std::vector<std::vector<int32_t>>& sets) override {
    const size_t nn = lp_.owned_node.size();
    sets_.clear();
    for (const auto& set : sets) {
      std::vector<double> in(nn, 0.0), unused_y(nn, 0.0), unused_z(nn, 0.0);
      for (int32_t n : set) in[n] = 1.0;
      exchange(in, unused_y, unused_z);
      std::vector<std::vector<int32_t>> send(lp_.send.size()), recv(lp_.recv.size());
      for (size_t i = 0; i < lp_.send.size(); ++i) {
        for (int32_t n : lp_.send[i])
          if (in[n] != 0.0) send[i].push_back(n);
        for (int32_t n : lp_.recv[i])
          if (in[n] != 0.0) recv[i].push_back(n);
      }
      sets_.push_back(lists(send, recv));
    }
    exchanges = messages = bytes = 0;
  }
  const std::vector<int32_t>& send_nodes(int set) const override { return of(set).send; }
  const std::vector<int32_t>& recv_nodes(int set) const override { return of(set).recv; }

  void exchange_packed(int set, const std::vector<double>& send,
                       std::vector<double>& recv) override {
    const Lists& l = of(set);
    const size_t k = lp_.neighbours.size();
    std::vector<std::vector<double>> out(k);
    recv.resize(3 * l.recv.size());
    std::vector<MPI_Request> requests(2 * k);
    size_t at = 0;
    for (size_t i = 0; i < k; ++i) {  // ghosts from neighbour i land in recv, in list order
      check(MPI_Irecv(recv.data() + at, int(3 * l.recv_count[i]), MPI_DOUBLE, lp_.neighbours[i], 7,
                      MPI_COMM_WORLD, &requests[i]),
            "MPI_Irecv");
      at += 3 * l.recv_count[i];
      for (int32_t j : l.send_at[i])
        out[i].insert(out[i].end(), &send[3 * size_t(j)], &send[3 * size_t(j)] + 3);
      check(MPI_Isend(out[i].data(), int(out[i].size()), MPI_DOUBLE, lp_.neighbours[i], 7,
                      MPI_COMM_WORLD, &requests[k + i]),
            "MPI_Isend");
    }
    check(MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
    ++exchanges;
    for (size_t i = 0; i < k; ++i) messages += 1, bytes += 8 * int64_t(out[i].size());
  }
  int64_t sum(int64_t v) override {
    long long in = v, out = 0;
    check(MPI_Allreduce(&in, &out, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD), "MPI_Allreduce");
    return out;
  }
  double max(double v) override { return reduce(v, MPI_MAX); }
  int64_t exchanges = 0, messages = 0, bytes = 0;  // sent by this rank
  double min(double v) override { return reduce(v, MPI_MIN); }

 private:
  double reduce(double v, MPI_Op op) {
    double out = 0;
    check(MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, op, MPI_COMM_WORLD), "MPI_Allreduce");
    return out;
  }
  // The nodes one exchange moves: per neighbour, what is sent (as places in `send`, the sorted
  // union) and how many are received (`recv`: the neighbours' ghosts one after the other).
  struct Lists {
    std::vector<int32_t> send, recv;
    std::vector<std::vector<int32_t>> send_at;
    std::vector<size_t> recv_count;
  };
  static Lists lists(const std::vector<std::vector<int32_t>>& send,
                     const std::vector<std::vector<int32_t>>& recv) {
    Lists l;
    for (const auto& list : send) l.send.insert(l.send.end(), list.begin(), list.end());
    std::sort(l.send.begin(), l.send.end());
    l.send.erase(std::unique(l.send.begin(), l.send.end()), l.send.end());
    for (const auto& list : send) {
      l.send_at.emplace_back();
      for (int32_t n : list)
        l.send_at.back().push_back(
            int32_t(std::lower_bound(l.send.begin(), l.send.end(), n) - l.send.begin()));
    }
    for (const auto& list : recv) {
      l.recv.insert(l.recv.end(), list.begin(), list.end());
      l.recv_count.push_back(list.size());
    }
    return l;
  }
  const Lists& of(int set) const { return set < 0 ? all_ : sets_.at(size_t(set)); }

  const LocalPart& lp_;
  Lists all_;
  std::vector<Lists> sets_;
};

class MpiGenerationComm final : public GenerationComm {
 public:
  MpiGenerationComm() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
  }
  int rank() const override { return rank_; }
  int ranks() const override { return ranks_; }
  void max_bytes(std::vector<uint8_t>& v) override {
    constexpr size_t kChunk = size_t(1) << 30;  // MPI counts are int
    for (size_t at = 0; at < v.size(); at += kChunk)
      check(MPI_Allreduce(MPI_IN_PLACE, v.data() + at, int(std::min(kChunk, v.size() - at)),
                          MPI_UNSIGNED_CHAR, MPI_MAX, MPI_COMM_WORLD),
            "MPI_Allreduce");
  }
  std::vector<char> allgather(std::vector<char>& mine) override {
    int count = int(mine.size());
    std::vector<int> counts(ranks_), offsets(ranks_, 0);
    check(MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD),
          "MPI_Allgather");
    for (int r = 1; r < ranks_; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
    std::vector<char> all(size_t(offsets[ranks_ - 1]) + counts[ranks_ - 1]);
    check(MPI_Allgatherv(mine.data(), count, MPI_BYTE, all.data(), counts.data(), offsets.data(),
                         MPI_BYTE, MPI_COMM_WORLD),
          "MPI_Allgatherv");
    return all;
  }

 private:
  int rank_ = 0, ranks_ = 1;
};

}  // namespace

bool launched_by_mpirun() { return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr; }

namespace {

struct DistributedRun {
  SmoothReport report;
  std::string decomposition = "METIS";
  int rank = 0, ranks = 1;
  int64_t exchanges = 0, messages = 0, bytes = 0;
  QualitySummary before, after;  // of the whole mesh, on rank 0
  std::vector<std::pair<std::string, double>> phases_before, phases_after;  // slowest rank
  HexMesh merged;                // rank 0, unless the output is per rank (or when a checksum is asked)
};

// Every rank's bytes, on rank 0 (elsewhere empty).
std::vector<std::vector<char>> gather_bytes(std::vector<char>& mine, int rank, int ranks) {
  int count = int(mine.size());
  std::vector<int> counts(ranks), offsets(ranks, 0);
  check(MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Gather");
  std::vector<char> all;
  if (rank == 0) {
    for (int r = 1; r < ranks; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
    all.resize(size_t(offsets[ranks - 1]) + counts[ranks - 1]);
  }
  check(MPI_Gatherv(mine.data(), count, MPI_BYTE, all.data(), counts.data(), offsets.data(),
                    MPI_BYTE, 0, MPI_COMM_WORLD),
        "MPI_Gatherv");
  std::vector<std::vector<char>> out;
  if (rank == 0)
    for (int r = 0; r < ranks; ++r)
      out.emplace_back(all.begin() + offsets[r], all.begin() + offsets[r] + counts[r]);
  return out;
}

// The quality of the hexes this rank owns, combined over all ranks on rank 0.
QualitySummary global_summary(const HexMesh& local, const LocalPart& lp, double threshold,
                              int rank, int ranks) {
  const std::vector<double> js = hex_scaled_jacobians(local);
  std::vector<int64_t> gids;
  std::vector<double> mine;
  for (int32_t h = 0; h < local.num_hexes(); ++h)
    if (lp.owned_hex[h]) gids.push_back(local.hex_gid[h]), mine.push_back(js[h]);
  int64_t owned_nodes = 0;
  for (uint8_t o : lp.owned_node) owned_nodes += o;
  const QualitySummary q = summarize(gids, owned_nodes, mine, threshold);
  BytePacker pack;
  pack.put(q.hexes), pack.put(q.nodes), pack.put(q.min_js), pack.put(q.inverted);
  pack.put(q.below_threshold), pack.put(q.js_sum), pack.put_vector(q.histogram);
  pack.put_vector(q.worst);
  std::vector<QualitySummary> parts;
  for (const auto& bytes : gather_bytes(pack.bytes(), rank, ranks)) {
    ByteUnpacker in(bytes);
    QualitySummary p;
    p.threshold = threshold;
    p.hexes = in.get<int64_t>(), p.nodes = in.get<int64_t>(), p.min_js = in.get<double>();
    p.inverted = in.get<int64_t>(), p.below_threshold = in.get<int64_t>();
    p.js_sum = in.get<int64_t>(), p.histogram = in.get_vector<int64_t>();
    p.worst = in.get_vector<std::pair<int64_t, double>>();
    parts.push_back(std::move(p));
  }
  return rank == 0 ? combine(parts) : QualitySummary{};
}

void pack_piece(BytePacker& out, const HexMesh& m, const NemesisMaps& maps) {
  out.put_vector(m.x), out.put_vector(m.y), out.put_vector(m.z);
  out.put_vector(m.hex_nodes), out.put_vector(m.node_gid), out.put_vector(m.hex_gid);
  out.put_vector(m.fixed), out.put_string(m.sets.block_name);
  out.put<uint64_t>(m.sets.node_sets.size());
  for (const NodeSet& s : m.sets.node_sets) out.put_string(s.name), out.put_vector(s.nodes);
  out.put<uint64_t>(m.sets.side_sets.size());
  for (const SideSet& s : m.sets.side_sets)
    out.put_string(s.name), out.put_vector(s.hexes), out.put_vector(s.sides);
  out.put(maps.rank), out.put(maps.ranks), out.put(maps.global_nodes), out.put(maps.global_hexes);
  out.put_vector(maps.neighbours);
  for (const auto& list : maps.shared) out.put_vector(list);
  out.put_vector(maps.node_set_sizes), out.put_vector(maps.side_set_sizes);
}

HexMesh unpack_piece(const std::vector<char>& bytes, NemesisMaps& maps) {
  ByteUnpacker in(bytes);
  HexMesh m;
  m.x = in.get_vector<double>(), m.y = in.get_vector<double>(), m.z = in.get_vector<double>();
  m.hex_nodes = in.get_vector<int32_t>(), m.node_gid = in.get_vector<int64_t>();
  m.hex_gid = in.get_vector<int64_t>(), m.fixed = in.get_vector<uint8_t>();
  m.has_fixed_array = true;
  m.sets.block_name = in.get_string();
  m.sets.node_sets.resize(in.get<uint64_t>());
  for (NodeSet& s : m.sets.node_sets) s.name = in.get_string(), s.nodes = in.get_vector<int32_t>();
  m.sets.side_sets.resize(in.get<uint64_t>());
  for (SideSet& s : m.sets.side_sets)
    s.name = in.get_string(), s.hexes = in.get_vector<int32_t>(), s.sides = in.get_vector<uint8_t>();
  maps.rank = in.get<int>(), maps.ranks = in.get<int>();
  maps.global_nodes = in.get<int64_t>(), maps.global_hexes = in.get<int64_t>();
  maps.neighbours = in.get_vector<int>();
  for (size_t i = 0; i < maps.neighbours.size(); ++i) maps.shared.push_back(in.get_vector<int32_t>());
  maps.node_set_sizes = in.get_vector<int64_t>(), maps.side_set_sizes = in.get_vector<int64_t>();
  return m;
}

// Jones-Plassmann: in each round every owned free node whose higher-priority free neighbours all
// have a colour takes the smallest colour they leave; then the ghosts' colours are exchanged. The
// result is the serial greedy colouring (smooth/colouring.hpp) on any decomposition.
std::vector<std::vector<int32_t>> distributed_colouring(const HexMesh& m, const LocalPart& lp,
                                                        MpiHooks& hooks) {
  const int32_t nn = m.num_nodes();
  const MeshAdjacency adj = MeshAdjacency::build(m);
  std::vector<uint64_t> priority(nn);
  for (int32_t n = 0; n < nn; ++n) priority[n] = hash_global_id(m.node_gid[n]);
  auto higher = [&](int32_t a, int32_t b) {
    return priority[a] != priority[b] ? priority[a] > priority[b] : m.node_gid[a] > m.node_gid[b];
  };
  // Colours travel through the coordinate exchange as small integers held exactly in doubles.
  std::vector<double> colour(nn, -1), unused_y(nn, 0), unused_z(nn, 0);
  std::vector<int32_t> pending;
  for (int32_t n = 0; n < nn; ++n)
    if (lp.owned_node[n] && !m.fixed[n]) pending.push_back(n);
  std::vector<uint8_t> used;
  while (hooks.sum(int64_t(pending.size())) > 0) {
    std::vector<std::pair<int32_t, int32_t>> ready;
    std::vector<int32_t> waiting;
    for (int32_t n : pending) {
      bool blocked = false;
      std::fill(used.begin(), used.end(), 0);
      for (int32_t i = adj.nh_offsets[n]; i < adj.nh_offsets[n + 1] && !blocked; ++i) {
        const int32_t* corners = &m.hex_nodes[8 * size_t(adj.nh_hexes[i])];
        for (int a = 0; a < 8 && !blocked; ++a) {
          const int32_t q = corners[a];
          if (q == n || m.fixed[q] || !higher(q, n)) continue;
          if (colour[q] < 0) {
            blocked = true;
            break;
          }
          const size_t c = size_t(colour[q]);
          if (c >= used.size()) used.resize(c + 1, 0);
          used[c] = 1;
        }
      }
      if (blocked)
        waiting.push_back(n);
      else
        ready.push_back({n, int32_t(std::find(used.begin(), used.end(), 0) - used.begin())});
    }
    for (const auto& [n, c] : ready) colour[n] = c;
    pending.swap(waiting);
    hooks.exchange(colour, unused_y, unused_z);
  }
  std::vector<std::vector<int32_t>> sets;
  for (int32_t n = 0; n < nn; ++n) {
    if (!lp.owned_node[n] || colour[n] < 0) continue;
    const size_t c = size_t(colour[n]);
    if (c >= sets.size()) sets.resize(c + 1);
    sets[c].push_back(n);
  }
  // Every rank runs every colour's sub-pass (and its exchange), even with no node of it.
  sets.resize(size_t(hooks.max(double(sets.size()))));
  return sets;
}

struct OutputChoice {
  std::string path;
  bool per_rank = false;
  bool checksum = false;
  std::string histogram_svg;  // rank 0 draws the before/after histogram
};

// Smooths the local part of `mesh` (the whole mesh, or the part of it this rank generated: every
// hex of this rank's part with enough layers around it) given each hex's rank; then writes the
// output (one piece per rank, or merged on rank 0). `model` is indexed like `mesh`.
DistributedRun distributed_smooth(const HexMesh& mesh, const std::vector<int32_t>& part,
                                  const SmoothOptions& o, SmoothArgs args,
                                  const BoundaryModel* model, const OutputChoice& output) {
  BackendChoice& choice = args.choice;
  DistributedRun run;
  MPI_Comm_rank(MPI_COMM_WORLD, &run.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &run.ranks);
  const int rank = run.rank, ranks = run.ranks;
  auto t0 = std::chrono::steady_clock::now();
  const MeshAdjacency adj = MeshAdjacency::build(mesh);
  const LocalPart lp = build_local_part(mesh, adj, part, rank, ranks);

  ParallelSetup setup;
  MpiHooks hooks(lp);
  setup.hooks = &hooks;
  setup.owned_node = lp.owned_node;
  setup.owned_hex = lp.owned_hex;
  if (o.method == Method::kPaper) {  // all free nodes in one set
    std::vector<int32_t> mine;
    for (int32_t n = 0; n < lp.mesh.num_nodes(); ++n)
      if (lp.owned_node[n] && !lp.mesh.fixed[n]) mine.push_back(n);
    setup.colours.push_back(std::move(mine));
  } else {
    setup.colours = distributed_colouring(lp.mesh, lp, hooks);
  }
  hooks.exchanges = 0;
  run.phases_before.push_back({"local part", hooks.max(seconds_since(t0))});
  BoundaryModel local_model;  // the geometry model on this rank's nodes
  if (model) {
    local_model.program = model->program, local_model.count = model->count;
    for (int32_t n : lp.global_node) {
      local_model.kind.push_back(model->kind[n]);
      local_model.sa.push_back(model->sa[n]), local_model.sb.push_back(model->sb[n]);
    }
  }
  run.before = global_summary(lp.mesh, lp, o.threshold, rank, ranks);

  // Fault injection for the tests: this rank fails in the middle of the run.
  if (const char* fail = std::getenv("HEXSMOOTH_FAIL_RANK"))
    if (std::atoi(fail) == rank) throw std::runtime_error("injected failure (HEXSMOOTH_FAIL_RANK)");
  // One OpenCL device per rank where a machine has several: the rank's index among the ranks on
  // its machine, modulo the device count.
  if (choice.device < 0 && !std::getenv("HEXSMOOTH_DEVICE")) {
    MPI_Comm machine;
    check(MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank, MPI_INFO_NULL, &machine),
          "MPI_Comm_split_type");
    int local_rank = 0;
    check(MPI_Comm_rank(machine, &local_rank), "MPI_Comm_rank");
    MPI_Comm_free(&machine);
    const size_t devices = list_devices().size();
    if (devices > 1) choice.device = int(size_t(local_rank) % devices);
  }
  HexMesh local = lp.mesh;
  run.report =
      smooth_with_progress(local, o, args, model ? &local_model : nullptr, &setup, rank == 0);
  run.messages = hooks.sum(hooks.messages), run.bytes = hooks.sum(hooks.bytes);
  run.exchanges = hooks.exchanges;  // the same on every rank
  run.after = global_summary(local, lp, o.threshold, rank, ranks);

  t0 = std::chrono::steady_clock::now();
  NemesisMaps maps;
  maps.rank = rank, maps.ranks = ranks;
  int64_t owned_nodes = 0, owned_hexes = 0;
  for (uint8_t v : lp.owned_node) owned_nodes += v;
  for (uint8_t v : lp.owned_hex) owned_hexes += v;
  maps.global_nodes = hooks.sum(owned_nodes), maps.global_hexes = hooks.sum(owned_hexes);
  const HexMesh piece = rank_piece(mesh, lp, local, maps);
  for (auto* sizes : {&maps.node_set_sizes, &maps.side_set_sizes})
    for (int64_t& v : *sizes) v = hooks.sum(v);
  if (output.per_rank) write_exodus_piece(piece_path(output.path, ranks, rank), piece, maps);
  if (!output.per_rank || output.checksum) {  // rank 0 puts the pieces together
    BytePacker pack;
    pack_piece(pack, piece, maps);
    const std::vector<std::vector<char>> all = gather_bytes(pack.bytes(), rank, ranks);
    if (rank == 0) {
      std::vector<HexMesh> pieces;
      std::vector<NemesisMaps> all_maps(ranks);
      std::vector<std::string> names;
      for (int r = 0; r < ranks; ++r) {
        pieces.push_back(unpack_piece(all[r], all_maps[r]));
        names.push_back("rank " + std::to_string(r));
      }
      run.merged = merge_pieces(pieces, all_maps, names);
    }
  }
  run.phases_after.push_back(
      {output.per_rank ? "write pieces" : "gather", hooks.max(seconds_since(t0))});
  return run;
}

void print_run(const DistributedRun& run, const std::string& what, const SmoothOptions& o,
               const OutputChoice& output) {
  std::printf("%s  (method %s, %d ranks, %s decomposition, backend %s)\n", what.c_str(),
              method_name(o.method), run.ranks, run.decomposition.c_str(),
              run.report.backend.c_str());
  std::printf("%s", format_before_after(run.before, run.after).c_str());
  print_phases(run.phases_before, run.report, run.phases_after);
  if (run.exchanges > 0)
    std::printf(
        "ghost exchange: %lld exchanges (one per sub-pass), %.1f messages and %.1f KiB each\n",
        (long long)run.exchanges, double(run.messages) / run.exchanges,
        double(run.bytes) / run.exchanges / 1024);
  if (output.per_rank)
    std::printf("wrote %d pieces %s (hexsmooth merge %s -o MERGED.exo puts them together)\n",
                run.ranks, piece_path(output.path, run.ranks, 0).c_str(), output.path.c_str());
  if (output.checksum)
    std::printf("checksum %s\n", checksum_hex(coordinate_checksum(run.merged)).c_str());
  if (!output.histogram_svg.empty())
    write_text_atomically(output.histogram_svg,
                          histogram_svg(what.substr(0, what.find(" -> ")), run.before, &run.after));
}

// Checks the output before any work: one merged file of a known format, or Exodus pieces.
OutputChoice output_choice(const SmoothArgs& a, const std::string& output) {
  OutputChoice out{output, a.per_rank, a.checksum, a.histogram_svg};
  const std::string ext = output.substr(std::min(output.size(), output.find_last_of('.')));
  if (a.per_rank && ext != ".exo" && ext != ".e")
    throw InputError(output + ": --per-rank writes Exodus pieces; give an .exo or .e name");
  check_output_path(output);  // every rank: the pieces go beside it
  return out;
}

void write_merged(DistributedRun& run, const OutputChoice& output) {
  if (run.rank != 0 || output.per_rank) return;
  const auto t0 = std::chrono::steady_clock::now();
  write_mesh(output.path, run.merged, hex_scaled_jacobians(run.merged));
  run.phases_after.push_back({"write", seconds_since(t0)});
}

}  // namespace

namespace {

// Grid blocks, pi x pj x pk of them (0: the most even factors of the rank count, the most
// blocks along the axis with the most cells, so that the interfaces stay small).
void grid_blocks(int ranks, const GridSize& s, const int procs[3], int p[3]) {
  p[0] = procs[0], p[1] = procs[1], p[2] = procs[2];
  if (p[0] <= 0 && p[1] <= 0 && p[2] <= 0) {
    int f[3];
    grid_factors(ranks, f[0], f[1], f[2]);
    std::sort(f, f + 3);
    const int n[3] = {s.nx, s.ny, s.nz};
    int axis[3] = {0, 1, 2};  // axes by cell count, fewest first (ties: lower axis first)
    std::stable_sort(axis, axis + 3, [&](int a, int b) { return n[a] < n[b]; });
    for (int i = 0; i < 3; ++i) p[axis[i]] = f[i];
  }
  if (p[0] <= 0 || p[1] <= 0 || p[2] <= 0 || p[0] * p[1] * p[2] != ranks)
    throw InputError("--procs-i/-j/-k " + std::to_string(p[0]) + "x" + std::to_string(p[1]) + "x" +
                     std::to_string(p[2]) + " does not make the " + std::to_string(ranks) +
                     " ranks");
}

std::string blocks_name(const int p[3]) {
  return "grid " + std::to_string(p[0]) + "x" + std::to_string(p[1]) + "x" + std::to_string(p[2]);
}

// Cells of generation halo around a rank's block: enough that every node and hex its local part
// holds (owned hexes, two ghost layers, and what the neighbours hold of its nodes) is at least a
// cell inside the generated region, where generation gives the whole mesh's bits
// (docs/parallel.md). HEXSMOOTH_GEN_HALO overrides it, for the test that shows why.
int generation_halo() {
  const char* env = std::getenv("HEXSMOOTH_GEN_HALO");
  return env ? std::max(0, std::atoi(env)) : 6;
}

// Rank r's block of cells (the blocks partition_hexes_grid assigns) and its region.
GenerationPart generation_part(const GridSize& s, const int p[3], int r, GenerationComm* comm) {
  const int b[3] = {r % p[0], r / p[0] % p[1], r / (p[0] * p[1])}, n[3] = {s.nx, s.ny, s.nz};
  const int halo = generation_halo();
  GenerationPart part;
  part.comm = comm;
  for (int a = 0; a < 3; ++a) {
    // Cell c is in block c * p / n: the first cell of block b is ceil(b * n / p).
    part.owned.lo[a] = int((int64_t(b[a]) * n[a] + p[a] - 1) / p[a]);
    part.owned.hi[a] = int((int64_t(b[a] + 1) * n[a] + p[a] - 1) / p[a]);
    part.region.lo[a] = std::max(0, part.owned.lo[a] - halo);
    part.region.hi[a] = std::min(n[a], part.owned.hi[a] + halo);
  }
  return part;
}

}  // namespace

int run_smooth_mpi(SmoothArgs a) {
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  resolve_smooth_args(a);
  if (a.input.empty()) throw InputError("smooth under mpirun needs an input mesh");
  if (a.output.empty())
    throw InputError("smooth " + a.input + ": no output given (-o OUT.vtk or OUT.vtu)");
  const OutputChoice output = output_choice(a, a.output);
  const SmoothOptions o = a.options.resolved();
  HexMesh mesh = read_mesh(a.input);  // every rank reads it: same partition on every rank
  const std::vector<int32_t> part = partition_hexes_metis(mesh, ranks);
  DistributedRun run = distributed_smooth(mesh, part, o, a, nullptr, output);
  write_merged(run, output);
  if (run.rank == 0) print_run(run, a.input + " -> " + a.output, o, output);
  return 0;
}

int run_mesh_mpi(MeshArgs a) {
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  resolve_smooth_args(a.smooth);
  a.smooth.options.surface_opt = a.surface_opt != "off";
  if (a.output.empty()) throw InputError("mesh under mpirun needs -o OUT (.exo, .e, .vtu or .vtk)");
  const OutputChoice output = output_choice(a.smooth, a.output);
  if (a.cell_size <= 0 && a.cells <= 0) a.cells = 32;
  if (a.decomp != "grid" && a.decomp != "metis")
    throw InputError("--decomp " + a.decomp + ": use grid or metis");
  const Geometry g = a.geometry.empty()
                         ? parse_geometry(default_geometry_json(), "built-in geometry")
                         : load_geometry(a.geometry);
  const GridSize size = size_grid(g, a.cell_size, a.cells);
  // Grid blocks: each rank generates its block and a halo around it. METIS needs the whole hex
  // graph, so there every rank generates the whole mesh.
  std::vector<int32_t> part;
  std::string decomposition = "METIS";
  MpiGenerationComm comm;
  GeneratedMesh gen;
  const auto t0 = std::chrono::steady_clock::now();
  if (a.decomp == "grid") {
    int p[3];
    grid_blocks(ranks, size, a.procs, p);
    const GenerationPart mine = generation_part(size, p, comm.rank(), &comm);
    gen = generate_hex_mesh(g, size, &mine);
    part = partition_hexes_grid(gen.mesh, size.nx, size.ny, size.nz, p[0], p[1], p[2]);
    decomposition = blocks_name(p) + " (generated per rank, " + std::to_string(generation_halo()) +
                    "-cell halo)";
  } else {
    gen = generate_hex_mesh(g, size);
    part = partition_hexes_metis(gen.mesh, ranks);
  }
  double generate_s = seconds_since(t0);
  check(MPI_Allreduce(MPI_IN_PLACE, &generate_s, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD),
        "MPI_Allreduce");
  long long generated = gen.mesh.num_hexes(), most = 0;
  check(MPI_Allreduce(&generated, &most, 1, MPI_LONG_LONG, MPI_MAX, MPI_COMM_WORLD),
        "MPI_Allreduce");
  const SmoothOptions o = a.smooth.options.resolved();
  const BoundaryModel model = boundary_model(g, gen, a.fix_boundary);
  DistributedRun run =
      distributed_smooth(gen.mesh, part, o, a.smooth, a.no_smooth ? nullptr : &model, output);
  run.decomposition = decomposition;
  run.phases_before.insert(run.phases_before.begin(), {"generate", generate_s});
  write_merged(run, output);
  if (run.rank != 0) return 0;
  print_run(run, g.name + " -> " + a.output, o, output);
  std::printf("generation: the largest rank's part had %lld of the mesh's %lld hexes (%.0f%%)\n",
              most, (long long)run.after.hexes, 100.0 * double(most) / double(run.after.hexes));
  return 0;
}

}  // namespace hexsmooth
