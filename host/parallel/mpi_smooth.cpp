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
#include "io/mesh_pieces.hpp"
#include "mesh/checksum.hpp"
#include "parallel/local_part.hpp"
#include "parallel/mpi_comm.hpp"
#include "parallel/rank_piece.hpp"
#include "quality/metrics_file.hpp"
#include "quality/quality.hpp"
#include "smooth/colouring.hpp"
#include "util/byte_pack.hpp"
#include "util/errors.hpp"
#include "util/timing.hpp"

namespace hexsmooth {

bool launched_by_mpirun() { return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr; }

namespace {

struct DistributedRun {
  SmoothReport report;
  std::string decomposition = "METIS";
  int rank = 0, ranks = 1;
  int64_t exchanges = 0, messages = 0, bytes = 0;
  QualitySummary before, after;  // of the whole mesh, on rank 0
  std::vector<std::pair<std::string, double>> phases_before, phases_after;  // slowest rank
  HexMesh merged;          // rank 0, unless the output is per rank (or when a checksum is asked)
  std::string interfaces;  // the block interface nodes, in the summary's words
};

// The quality of the hexes this rank owns, combined over all ranks on rank 0.
QualitySummary global_summary(const HexMesh& local, const LocalPart& lp, double threshold, int rank,
                              int ranks) {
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

struct OutputChoice {
  std::string path;
  bool per_rank = false;
  bool checksum = false;
  std::string histogram_svg;  // rank 0 draws the before/after histogram
  std::string metrics;        // rank 0 writes the merged mesh's per-hex metrics
};

// Smooths the local part of `mesh` (the whole mesh, or the part of it this rank generated: every
// hex of this rank's part with enough layers around it) given each hex's rank; then writes the
// output (one piece per rank, or merged on rank 0). `model` is indexed like `mesh`.
DistributedRun distributed_smooth(const HexMesh& mesh, const std::vector<int32_t>& part,
                                  const SmoothPlan& plan, SmoothArgs args,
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
  if (!plan.colour_sub_passes) {  // all free nodes in one set
    std::vector<int32_t> mine;
    for (int32_t n = 0; n < lp.mesh.num_nodes(); ++n)
      if (lp.owned_node[n] && !lp.mesh.fixed[n]) mine.push_back(n);
    setup.colours.push_back(std::move(mine));
  } else {
    setup.colours = colour_free_nodes(lp.mesh, lp.owned_node, hooks);
  }
  run.phases_before.push_back({"local part", hooks.max(seconds_since(t0))});
  BoundaryModel local_model;  // the geometry model on this rank's nodes
  if (model) {
    local_model.geometry = model->geometry;
    local_model.releasable = model->releasable, local_model.cell_size = model->cell_size;
    for (int32_t n : lp.global_node) {
      local_model.kind.push_back(model->kind[n]);
      local_model.sa.push_back(model->sa[n]), local_model.sb.push_back(model->sb[n]);
    }
  }
  run.before = global_summary(lp.mesh, lp, plan.threshold, rank, ranks);

  // Fault injection for the tests: this rank fails in the middle of the run.
  if (const char* fail = std::getenv("HEXSMOOTH_FAIL_RANK"))
    if (std::atoi(fail) == rank) throw std::runtime_error("injected failure (HEXSMOOTH_FAIL_RANK)");
  // One OpenCL device per rank where a machine has several: the rank's index among the ranks on
  // its machine, modulo the device count.
  if (choice.device < 0 && !std::getenv("HEXSMOOTH_DEVICE")) {
    MPI_Comm machine;
    mpi_check(
        MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank, MPI_INFO_NULL, &machine),
        "MPI_Comm_split_type");
    int local_rank = 0;
    mpi_check(MPI_Comm_rank(machine, &local_rank), "MPI_Comm_rank");
    MPI_Comm_free(&machine);
    const size_t devices = list_devices().size();
    if (devices > 1) choice.device = int(size_t(local_rank) % devices);
  }
  HexMesh local = lp.mesh;
  run.report =
      smooth_with_progress(local, plan, args, model ? &local_model : nullptr, &setup, rank == 0);
  run.messages = hooks.sum(hooks.messages), run.bytes = hooks.sum(hooks.bytes);
  run.exchanges = hooks.exchanges;  // the same on every rank
  run.after = global_summary(local, lp, plan.threshold, rank, ranks);

  t0 = std::chrono::steady_clock::now();
  NemesisMaps maps;
  maps.rank = rank, maps.ranks = ranks;
  int64_t owned_nodes = 0, owned_hexes = 0;
  for (uint8_t v : lp.owned_node) owned_nodes += v;
  for (uint8_t v : lp.owned_hex) owned_hexes += v;
  maps.global_nodes = hooks.sum(owned_nodes), maps.global_hexes = hooks.sum(owned_hexes);
  const HexMesh piece = rank_piece(mesh, lp, local, maps);
  for (auto* sizes : {&maps.node_set_sizes, &maps.side_set_sizes, &maps.block_sizes})
    for (int64_t& v : *sizes) v = hooks.sum(v);
  if (output.per_rank)  // renamed into place only once every rank has written its piece
    write_exodus_piece(piece_path(output.path, ranks, rank), piece, maps,
                       [&](bool written) { return hooks.min(written ? 1.0 : 0.0) > 0; });
  if (!output.per_rank || output.checksum || !output.metrics.empty()) {  // rank 0 merges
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

// source: what was smoothed (a file or a geometry's name), title: the histogram's.
void print_run(const DistributedRun& run, const std::string& source, const std::string& title,
               const SmoothPlan& plan, const OutputChoice& output) {
  std::printf("%s -> %s  (method %s, %d ranks, %s decomposition, backend %s%s)\n", source.c_str(),
              output.path.c_str(), method_name(plan.method), run.ranks, run.decomposition.c_str(),
              run.report.backend.c_str(), run.interfaces.c_str());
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
    write_text_atomically(output.histogram_svg, histogram_svg(title, run.before, &run.after));
  if (!output.metrics.empty()) write_metrics(output.metrics, run.merged);
}

// Checks the output before any work: one merged file of a known format, or Exodus pieces.
OutputChoice output_choice(const SmoothArgs& a, const std::string& output) {
  OutputChoice out{output, a.per_rank, a.checksum, a.histogram_svg, a.metrics};
  const std::string ext = extension(output);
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
  const SmoothPlan plan = SmoothPlan::from(a.options);
  HexMesh mesh = read_mesh(a.input);  // every rank reads it: same partition on every rank
  const std::string interfaces = fix_block_interfaces(mesh, a);
  std::vector<uint8_t> in_a_hex(mesh.num_nodes(), 0);
  for (int32_t n : mesh.hex_nodes) in_a_hex[n] = 1;
  const auto lone = std::find(in_a_hex.begin(), in_a_hex.end(), 0);
  if (lone != in_a_hex.end())
    throw InputError(a.input + ": node " +
                     std::to_string(mesh.node_gid[lone - in_a_hex.begin()] + 1) +
                     " is in no hex; a distributed run needs every node in a hex (smooth this "
                     "mesh without mpirun, or drop the node)");
  const std::vector<int32_t> part = partition_hexes_metis(mesh, ranks);
  DistributedRun run = distributed_smooth(mesh, part, plan, a, nullptr, output);
  run.interfaces = interfaces;
  write_merged(run, output);
  if (run.rank == 0) print_run(run, a.input, base_name(a.input), plan, output);
  return 0;
}

int run_mesh_mpi(MeshArgs a) {
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  resolve_mesh_args(a);
  if (a.output.empty()) throw InputError("mesh under mpirun needs -o OUT (.exo, .e, .vtu or .vtk)");
  const OutputChoice output = output_choice(a.smooth, a.output);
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
  mpi_check(MPI_Allreduce(MPI_IN_PLACE, &generate_s, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD),
            "MPI_Allreduce");
  long long generated = gen.mesh.num_hexes(), most = 0;
  mpi_check(MPI_Allreduce(&generated, &most, 1, MPI_LONG_LONG, MPI_MAX, MPI_COMM_WORLD),
            "MPI_Allreduce");
  SmoothPlan plan = SmoothPlan::from(a.smooth.options);
  // --no-smooth: the mesh as generated (its fixed flags too) through the same path, no passes.
  if (a.no_smooth) plan.laplace_passes = 0, plan.opt_passes = 0;
  const BoundaryModel model =
      a.no_smooth ? BoundaryModel{} : boundary_model(g, gen, a.fix_boundary);
  DistributedRun run =
      distributed_smooth(gen.mesh, part, plan, a.smooth, a.no_smooth ? nullptr : &model, output);
  run.decomposition = decomposition;
  run.phases_before.insert(run.phases_before.begin(), {"generate", generate_s});
  write_merged(run, output);
  if (run.rank != 0) return 0;
  print_run(run, g.name, g.name, plan, output);
  std::printf("generation: the largest rank's part had %lld of the mesh's %lld hexes (%.0f%%)\n",
              most, (long long)run.after.hexes, 100.0 * double(most) / double(run.after.hexes));
  return 0;
}

}  // namespace hexsmooth
