// `hexsmooth mesh`: implicit geometry -> grid-based hex mesh -> (by default) smoothing -> file, on
// the ranks of the communicator (one in a serial run).
#include <chrono>
#include <cstdio>

#include "cli/smooth_on_ranks.hpp"
#include "generate/hex_generator.hpp"
#include "io/mesh_io.hpp"
#include "mesh/checksum.hpp"
#include "parallel/rank_generation.hpp"
#include "util/errors.hpp"
#include "util/input_file.hpp"
#include "util/timing.hpp"

namespace hexsmooth {
namespace {

std::string stem(const std::string& path) {
  std::string s = path.substr(path.find_last_of('/') + 1);
  return s.substr(0, s.find_last_of('.'));
}

// -o, or by default NAME.exo (the built-in part: hexsmooth-demo.exo and .vtu); under mpirun -o.
std::vector<std::string> mesh_outputs(const MeshArgs& a, const Communicator& comm) {
  if (!a.output.empty()) return {a.output};
  if (comm.distributed())
    throw InputError("mesh under mpirun needs -o OUT (.exo, .e, .vtu or .vtk)");
  if (a.geometry.empty()) return {"hexsmooth-demo.exo", "hexsmooth-demo.vtu"};
  return {stem(a.geometry) + ".exo"};
}

// The serial summary's first lines: the grid and what generation made of it.
void print_generation(const Geometry& g, const GridSize& size, const GeneratedMesh& gen) {
  int64_t counts[4] = {0, 0, 0, 0};
  for (NodeKind k : gen.kind) ++counts[int(k)];
  const HexMesh& mesh = gen.mesh;
  std::printf("%s: grid %dx%dx%d, cell %.4g, %lld cells kept (+%d for a manifold boundary)\n",
              g.name.c_str(), size.nx, size.ny, size.nz, size.h, (long long)gen.kept_cells,
              gen.manifold_fixes);
  std::printf(
      "%d hexes (%zu in the pillow layer), %d nodes: %lld volume, %lld surface, %lld curve, "
      "%lld vertex; %zu curves, %zu vertices, %d surfaces\n",
      mesh.num_hexes(), gen.boundary_hex.size(), mesh.num_nodes(), (long long)counts[0],
      (long long)counts[1], (long long)counts[2], (long long)counts[3], gen.curves.size(),
      gen.vertices.size(), g.surfaces());
}

void print_serial_run(const RankRun& run, const Geometry& g, const OutputChoice& output,
                      const Phases& before, const Phases& after) {
  std::printf("%s", format_before_after(run.before, run.after).c_str());
  print_phases(before, run.report, after);
  for (const std::string& out : output.paths) std::printf("wrote %s\n", out.c_str());
  if (!output.histogram_svg.empty())
    write_text_atomically(output.histogram_svg, histogram_svg(g.name, run.before, &run.after));
  if (output.checksum)
    std::printf("checksum %s\n", checksum_hex(coordinate_checksum(run.merged)).c_str());
}

}  // namespace

void resolve_mesh_args(MeshArgs& a, const Communicator& comm) {
  resolve_smooth_args(a.smooth, comm);
  if (a.surface_opt != "on" && a.surface_opt != "off")
    throw InputError("--surface-opt " + a.surface_opt + ": use on or off");
  a.smooth.options.surface_opt = a.surface_opt == "on";
  if (a.cell_size > 0 && a.cells > 0) throw InputError("give --cell-size or --cells, not both");
  if (a.cell_size <= 0 && a.cells <= 0) a.cells = 32;
  if (!a.geometry.empty()) check_input_file(a.geometry);
}

int run_mesh(MeshArgs a, Communicator& comm) {
  resolve_mesh_args(a, comm);
  const OutputChoice output = output_choice(a.smooth, mesh_outputs(a, comm));

  auto t0 = std::chrono::steady_clock::now();
  const Geometry g = a.geometry.empty()
                         ? parse_geometry(default_geometry_json(), "built-in geometry")
                         : load_geometry(a.geometry);
  const GridSize size = size_grid(g, a.cell_size, a.cells);
  const double parse_s = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  RankGeneration mine = generate_on_ranks(g, size, a.decomp, a.procs, comm);
  const double generate_s = comm.max(seconds_since(t0));
  const int64_t most_hexes = comm.max(int64_t(mine.gen.mesh.num_hexes()));
  if (!comm.distributed()) print_generation(g, size, mine.gen);

  const SmoothPlan plan = SmoothPlan::from(a.smooth.options);  // the options, resolved once
  // --no-smooth: the mesh as generated (its fixed flags too) through the same path, no passes.
  const BoundaryModel model =
      a.no_smooth ? BoundaryModel{} : boundary_model(g, mine.gen, a.fix_boundary);
  RankRun run = smooth_on_ranks(mine.gen.mesh, mine.hex_part, plan, a.smooth,
                                a.no_smooth ? nullptr : &model, !a.no_smooth, output, comm);
  t0 = std::chrono::steady_clock::now();
  write_merged(run, output, comm);
  const double write_s = seconds_since(t0);
  if (comm.rank() != 0) return 0;
  if (!comm.distributed()) {
    print_serial_run(run, g, output, {{"geometry", parse_s}, {"generate", generate_s}},
                     {{"write", write_s}});
    return 0;
  }
  run.phases_before.insert(run.phases_before.begin(), {"generate", generate_s});
  if (!output.per_rank) run.phases_after.push_back({"write", write_s});
  print_distributed_run(run, g.name, g.name, plan, output, mine.decomposition, "", comm.ranks());
  std::printf("generation: the largest rank's part had %lld of the mesh's %lld hexes (%.0f%%)\n",
              (long long)most_hexes, (long long)run.after.hexes,
              100.0 * double(most_hexes) / double(run.after.hexes));
  return 0;
}

}  // namespace hexsmooth
