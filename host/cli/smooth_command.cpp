// `hexsmooth smooth`: a mesh file (or the built-in demo block) -> smoothing -> file, on the ranks
// of the communicator (one in a serial run).
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "cli/smooth_on_ranks.hpp"
#include "io/mesh_io.hpp"
#include "mesh/checksum.hpp"
#include "mesh/structured_grid.hpp"
#include "parallel/local_part.hpp"
#include "util/errors.hpp"
#include "util/timing.hpp"

namespace hexsmooth {
namespace {

// Fills in the demo's input name and output, or refuses a run without an output; under mpirun
// the input and the output must be given.
void choose_input_and_output(SmoothArgs& a, const Communicator& comm) {
  if (comm.distributed() && a.input.empty())
    throw InputError("smooth under mpirun needs an input mesh");
  const bool demo = a.input.empty();
  if (a.output.empty()) {
    if (!demo) throw InputError("smooth " + a.input + ": no output given (-o OUT.vtk or OUT.vtu)");
    a.output = "hexsmooth-demo.vtu";
  }
}

// Every rank places every node (a distributed run has no owner for a node in no hex).
void refuse_nodes_in_no_hex(const HexMesh& mesh, const std::string& input) {
  std::vector<uint8_t> in_a_hex(mesh.num_nodes(), 0);
  for (int32_t n : mesh.hex_nodes) in_a_hex[n] = 1;
  const auto lone = std::find(in_a_hex.begin(), in_a_hex.end(), 0);
  if (lone != in_a_hex.end())
    throw InputError(input + ": node " +
                     std::to_string(mesh.node_gid[lone - in_a_hex.begin()] + 1) +
                     " is in no hex; a distributed run needs every node in a hex (smooth this "
                     "mesh without mpirun, or drop the node)");
}

void print_serial_run(const RankRun& run, const SmoothArgs& a, const SmoothPlan& plan,
                      const std::string& interfaces, const Phases& before, const Phases& after,
                      bool demo) {
  const HexMesh& mesh = run.merged;
  const long long fixed = std::count(mesh.fixed.begin(), mesh.fixed.end(), 1);
  std::printf("%s -> %s  (method %s, backend %s, %d colours, %lld fixed of %lld nodes%s)\n",
              a.input.c_str(), a.output.c_str(), method_name(plan.method),
              backend_words(run.report).c_str(), run.report.colours, fixed,
              (long long)mesh.num_nodes(), interfaces.c_str());
  std::printf("%s", format_before_after(run.before, run.after).c_str());
  print_phases(before, run.report, after);
  if (a.checksum) std::printf("checksum %s\n", checksum_hex(coordinate_checksum(mesh)).c_str());
  if (!a.histogram_svg.empty())
    write_text_atomically(a.histogram_svg, histogram_svg(demo ? "demo block" : base_name(a.input),
                                                         run.before, &run.after));
}

}  // namespace

int run_smooth(SmoothArgs a, Communicator& comm) {
  resolve_smooth_args(a, comm);
  const bool demo = a.input.empty();
  choose_input_and_output(a, comm);
  const OutputChoice output = output_choice(a, {a.output});  // fail before the work, not after
  const SmoothPlan plan = SmoothPlan::from(a.options);       // the options, resolved once

  auto t0 = std::chrono::steady_clock::now();
  // Every rank reads the whole file, so every rank computes the same partition.
  HexMesh mesh = demo ? make_perturbed_grid(12, 10, 8, 0.6, 2026) : read_mesh(a.input);
  if (demo) a.input = "built-in demo block (12x10x8, interior tangled)";
  const std::string interfaces = fix_block_interfaces(mesh, a);
  if (comm.distributed()) refuse_nodes_in_no_hex(mesh, a.input);
  const double read_s = seconds_since(t0);

  const std::vector<int32_t> part = partition_hexes_metis(mesh, comm.ranks());
  RankRun run = smooth_on_ranks(mesh, part, plan, a, nullptr, true, output, comm);
  t0 = std::chrono::steady_clock::now();
  write_merged(run, output, comm);
  const double write_s = seconds_since(t0);
  if (comm.rank() != 0) return 0;
  if (!comm.distributed()) {
    print_serial_run(run, a, plan, interfaces, {{"read", read_s}}, {{"write", write_s}}, demo);
    return 0;
  }
  if (!output.per_rank) run.phases_after.push_back({"write", write_s});
  print_distributed_run(run, a.input, base_name(a.input), plan, output, "METIS", interfaces,
                        comm.ranks());
  return 0;
}

}  // namespace hexsmooth
