#include "parallel/mpi_smooth.hpp"

#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "backend/opencl/devices.hpp"
#include "generate/hex_generator.hpp"
#include "io/mesh_io.hpp"
#include "mesh/checksum.hpp"
#include "parallel/local_part.hpp"
#include "quality/quality.hpp"
#include "smooth/colouring.hpp"
#include "util/errors.hpp"

namespace hexsmooth {
namespace {

void check(int status, const char* call) {
  if (status != MPI_SUCCESS)
    throw std::runtime_error(std::string(call) + " failed (" + std::to_string(status) + ")");
}

class MpiHooks final : public ParallelHooks {
 public:
  explicit MpiHooks(const LocalPart& lp) : lp_(lp) {}

  void exchange(std::vector<double>& x, std::vector<double>& y, std::vector<double>& z) override {
    const size_t k = lp_.neighbours.size();
    std::vector<std::vector<double>> out(k), in(k);
    std::vector<MPI_Request> requests(2 * k);
    for (size_t i = 0; i < k; ++i) {
      in[i].resize(3 * lp_.recv[i].size());
      check(MPI_Irecv(in[i].data(), int(in[i].size()), MPI_DOUBLE, lp_.neighbours[i], 7,
                      MPI_COMM_WORLD, &requests[i]),
            "MPI_Irecv");
      for (int32_t n : lp_.send[i]) out[i].insert(out[i].end(), {x[n], y[n], z[n]});
      check(MPI_Isend(out[i].data(), int(out[i].size()), MPI_DOUBLE, lp_.neighbours[i], 7,
                      MPI_COMM_WORLD, &requests[k + i]),
            "MPI_Isend");
    }
    check(MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
    ++exchanges;
    for (size_t i = 0; i < k; ++i) messages += 1, bytes += 8 * int64_t(out[i].size());
    for (size_t i = 0; i < k; ++i)
      for (size_t j = 0; j < lp_.recv[i].size(); ++j) {
        const int32_t n = lp_.recv[i][j];
        x[n] = in[i][3 * j], y[n] = in[i][3 * j + 1], z[n] = in[i][3 * j + 2];
      }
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
  const LocalPart& lp_;
};

}  // namespace

bool launched_by_mpirun() { return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr; }

namespace {

struct DistributedRun {
  SmoothReport report;
  std::string decomposition = "METIS";
  int rank = 0, ranks = 1;
  int64_t exchanges = 0, messages = 0, bytes = 0;
};

// Smooths `mesh` (the whole mesh, on every rank) across MPI_COMM_WORLD; on rank 0 the mesh then
// holds the smoothed coordinates of every node.
// The hex partition: METIS, or grid blocks where a generated mesh's grid is given.
struct Decomposition {
  const GridSize* grid =
      nullptr;  // set: blocks of the grid, procs[] of them (0: from the rank count)
  int procs[3] = {0, 0, 0};
};

DistributedRun distributed_smooth(HexMesh& mesh, const SmoothOptions& o, BackendChoice choice,
                                  const BoundaryModel* model, const Decomposition& decomp = {}) {
  DistributedRun run;
  MPI_Comm_rank(MPI_COMM_WORLD, &run.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &run.ranks);
  const int rank = run.rank, ranks = run.ranks;
  const MeshAdjacency adj = MeshAdjacency::build(mesh);
  std::vector<int32_t> part;
  if (decomp.grid) {
    int p[3] = {decomp.procs[0], decomp.procs[1], decomp.procs[2]};
    if (p[0] <= 0) grid_factors(ranks, p[0], p[1], p[2]);
    if (p[0] * p[1] * p[2] != ranks)
      throw InputError("--procs-i/-j/-k " + std::to_string(p[0]) + "x" + std::to_string(p[1]) +
                       "x" + std::to_string(p[2]) + " does not make the " + std::to_string(ranks) +
                       " ranks");
    part = partition_hexes_grid(mesh, decomp.grid->nx, decomp.grid->ny, decomp.grid->nz, p[0], p[1],
                                p[2]);
    run.decomposition =
        "grid " + std::to_string(p[0]) + "x" + std::to_string(p[1]) + "x" + std::to_string(p[2]);
  } else {
    part = partition_hexes_metis(mesh, ranks);
  }
  const LocalPart lp = build_local_part(mesh, adj, part, rank, ranks);

  // The global colouring (or, for the paper's method, all free nodes) restricted to owned nodes.
  ParallelSetup setup;
  MpiHooks hooks(lp);
  setup.hooks = &hooks;
  setup.owned_node = lp.owned_node;
  setup.owned_hex = lp.owned_hex;
  const auto global_sets =
      o.method == Method::kPaper ? single_free_set(mesh) : colour_free_nodes(mesh, adj);
  std::vector<int32_t> local_of(mesh.num_nodes(), -1);
  for (size_t i = 0; i < lp.global_node.size(); ++i) local_of[lp.global_node[i]] = int32_t(i);
  for (const auto& set : global_sets) {
    std::vector<int32_t> mine;
    for (int32_t n : set)
      if (local_of[n] >= 0 && lp.owned_node[local_of[n]]) mine.push_back(local_of[n]);
    std::sort(mine.begin(), mine.end());
    setup.colours.push_back(std::move(mine));
  }
  BoundaryModel local_model;  // the geometry model on this rank's nodes
  if (model) {
    local_model.program = model->program, local_model.count = model->count;
    for (int32_t n : lp.global_node) {
      local_model.kind.push_back(model->kind[n]);
      local_model.sa.push_back(model->sa[n]), local_model.sb.push_back(model->sb[n]);
    }
  }

  // Fault injection for the tests: this rank fails in the middle of the run.
  if (const char* fail = std::getenv("HEXSMOOTH_FAIL_RANK"))
    if (std::atoi(fail) == rank) throw std::runtime_error("injected failure (HEXSMOOTH_FAIL_RANK)");
  // One OpenCL device per rank where there are several (rank modulo the device count).
  if (choice.device < 0 && !std::getenv("HEXSMOOTH_DEVICE")) {
    const size_t devices = list_devices().size();
    if (devices > 1) choice.device = int(rank % devices);
  }
  HexMesh local = lp.mesh;
  run.report = smooth_mesh(local, o, {}, choice, model ? &local_model : nullptr, &setup);
  run.messages = hooks.sum(hooks.messages), run.bytes = hooks.sum(hooks.bytes);
  run.exchanges = hooks.exchanges;  // the same on every rank

  // Rank 0 gathers every owned node (global index, x, y, z).
  std::vector<double> mine;
  for (size_t i = 0; i < lp.global_node.size(); ++i)
    if (lp.owned_node[i])
      mine.insert(mine.end(), {double(lp.global_node[i]), local.x[i], local.y[i], local.z[i]});
  int count = int(mine.size());
  std::vector<int> counts(ranks), offsets(ranks, 0);
  check(MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Gather");
  std::vector<double> all;
  if (rank == 0) {
    for (int r = 1; r < ranks; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
    all.resize(offsets[ranks - 1] + counts[ranks - 1]);
  }
  check(MPI_Gatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(),
                    MPI_DOUBLE, 0, MPI_COMM_WORLD),
        "MPI_Gatherv");
  for (size_t i = 0; i < all.size(); i += 4) {
    const size_t n = size_t(all[i]);
    mesh.x[n] = all[i + 1], mesh.y[n] = all[i + 2], mesh.z[n] = all[i + 3];
  }
  return run;
}

void print_run(const DistributedRun& run, const std::string& what, const SmoothOptions& o,
               const QualitySummary& before, const QualitySummary& after, bool checksum,
               const HexMesh& mesh) {
  std::printf("%s  (method %s, %d ranks, %s decomposition, backend %s)\n", what.c_str(),
              method_name(o.method), run.ranks, run.decomposition.c_str(),
              run.report.backend.c_str());
  if (!run.report.notice.empty())
    std::fprintf(stderr, "hexsmooth: %s\n", run.report.notice.c_str());
  std::printf("%s", format_before_after(before, after).c_str());
  print_phases({}, run.report, {});
  if (run.exchanges > 0)
    std::printf(
        "ghost exchange: %lld exchanges (one per sub-pass), %.1f messages and %.1f KiB each\n",
        (long long)run.exchanges, double(run.messages) / run.exchanges,
        double(run.bytes) / run.exchanges / 1024);
  if (checksum) std::printf("checksum %s\n", checksum_hex(coordinate_checksum(mesh)).c_str());
}

}  // namespace

int run_smooth_mpi(SmoothArgs a) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  resolve_smooth_args(a);
  if (a.input.empty()) throw InputError("smooth under mpirun needs an input mesh");
  if (a.output.empty())
    throw InputError("smooth " + a.input + ": no output given (-o OUT.vtk or OUT.vtu)");
  if (rank == 0) check_output_path(a.output);
  const SmoothOptions o = a.options.resolved();
  HexMesh mesh = read_mesh(a.input);  // every rank reads it: same partition, same colouring
  const QualitySummary before = summarize(mesh, hex_scaled_jacobians(mesh), o.threshold);
  const DistributedRun run = distributed_smooth(mesh, o, a.choice, nullptr);
  if (rank != 0) return 0;
  const std::vector<double> js = hex_scaled_jacobians(mesh);
  write_mesh(a.output, mesh, js);
  print_run(run, a.input + " -> " + a.output, o, before, summarize(mesh, js, o.threshold),
            a.checksum, mesh);
  return 0;
}

int run_mesh_mpi(MeshArgs a) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  resolve_smooth_args(a.smooth);
  a.smooth.options.surface_opt = a.surface_opt != "off";
  if (a.output.empty()) throw InputError("mesh under mpirun needs -o OUT (.exo, .e, .vtu or .vtk)");
  if (rank == 0) check_output_path(a.output);
  if (a.cell_size <= 0 && a.cells <= 0) a.cells = 32;
  // Every rank generates the whole mesh (the same bits everywhere): distributed generation of
  // each rank's own part of the grid is not implemented yet.
  const Geometry g = a.geometry.empty()
                         ? parse_geometry(default_geometry_json(), "built-in geometry")
                         : load_geometry(a.geometry);
  const GridSize size = size_grid(g, a.cell_size, a.cells);
  GeneratedMesh gen = generate_hex_mesh(g, size);
  if (a.decomp != "grid" && a.decomp != "metis")
    throw InputError("--decomp " + a.decomp + ": use grid or metis");
  Decomposition decomp;
  if (a.decomp == "grid") {
    decomp.grid = &size;
    decomp.procs[0] = a.procs[0], decomp.procs[1] = a.procs[1], decomp.procs[2] = a.procs[2];
  }
  const SmoothOptions o = a.smooth.options.resolved();
  const QualitySummary before = summarize(gen.mesh, hex_scaled_jacobians(gen.mesh), o.threshold);
  const BoundaryModel model = boundary_model(g, gen, a.fix_boundary);
  const DistributedRun run =
      distributed_smooth(gen.mesh, o, a.smooth.choice, a.no_smooth ? nullptr : &model, decomp);
  if (rank != 0) return 0;
  const std::vector<double> js = hex_scaled_jacobians(gen.mesh);
  write_mesh(a.output, gen.mesh, js);
  print_run(run, g.name + " -> " + a.output, o, before, summarize(gen.mesh, js, o.threshold),
            a.smooth.checksum, gen.mesh);
  return 0;
}

}  // namespace hexsmooth
