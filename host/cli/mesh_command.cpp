// `hexsmooth mesh`: implicit geometry -> grid-based hex mesh -> (by default) smoothing -> file.
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "cli/commands.hpp"
#include "generate/hex_generator.hpp"
#include "io/mesh_io.hpp"
#include "mesh/checksum.hpp"
#include "quality/metrics_file.hpp"
#include "quality/quality.hpp"
#include "util/errors.hpp"
#include "util/input_file.hpp"
#include "util/timing.hpp"

namespace hexsmooth {
namespace {

std::string stem(const std::string& path) {
  std::string s = path.substr(path.find_last_of('/') + 1);
  return s.substr(0, s.find_last_of('.'));
}

}  // namespace

void resolve_mesh_args(MeshArgs& a) {
  resolve_smooth_args(a.smooth);
  if (a.surface_opt != "on" && a.surface_opt != "off")
    throw InputError("--surface-opt " + a.surface_opt + ": use on or off");
  a.smooth.options.surface_opt = a.surface_opt == "on";
  if (a.cell_size > 0 && a.cells > 0) throw InputError("give --cell-size or --cells, not both");
  if (a.cell_size <= 0 && a.cells <= 0) a.cells = 32;
  if (!a.geometry.empty()) check_input_file(a.geometry);
}

int run_mesh(MeshArgs a) {
  resolve_mesh_args(a);
  const bool builtin = a.geometry.empty();
  std::vector<std::string> outputs;
  if (!a.output.empty())
    outputs.push_back(a.output);
  else if (builtin)
    outputs = {"hexsmooth-demo.exo", "hexsmooth-demo.vtu"};
  else
    outputs.push_back(stem(a.geometry) + ".exo");
  for (const std::string& out : outputs) check_output_path(out);

  auto t0 = std::chrono::steady_clock::now();
  const Geometry g = builtin ? parse_geometry(default_geometry_json(), "built-in geometry")
                             : load_geometry(a.geometry);
  const GridSize size = size_grid(g, a.cell_size, a.cells);
  const double parse_s = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  GeneratedMesh gen = generate_hex_mesh(g, size);
  const double generate_s = seconds_since(t0);
  HexMesh& mesh = gen.mesh;

  int64_t counts[4] = {0, 0, 0, 0};
  for (NodeKind k : gen.kind) ++counts[int(k)];
  const SmoothPlan plan = SmoothPlan::from(a.smooth.options);  // the options, resolved once
  const QualitySummary before = summarize(mesh, hex_scaled_jacobians(mesh), plan.threshold);
  std::printf("%s: grid %dx%dx%d, cell %.4g, %lld cells kept (+%d for a manifold boundary)\n",
              g.name.c_str(), size.nx, size.ny, size.nz, size.h, (long long)gen.kept_cells,
              gen.manifold_fixes);
  std::printf(
      "%d hexes (%zu in the pillow layer), %d nodes: %lld volume, %lld surface, %lld curve, "
      "%lld vertex; %zu curves, %zu vertices, %d surfaces\n",
      mesh.num_hexes(), gen.boundary_hex.size(), mesh.num_nodes(), (long long)counts[0],
      (long long)counts[1], (long long)counts[2], (long long)counts[3], gen.curves.size(),
      gen.vertices.size(), g.surfaces());
  SmoothReport rep;
  if (!a.no_smooth) {
    const BoundaryModel model = boundary_model(g, gen, a.fix_boundary);
    rep = smooth_with_progress(mesh, plan, a.smooth, &model);
  }
  const std::vector<double> js = hex_scaled_jacobians(mesh);
  const QualitySummary after = summarize(mesh, js, plan.threshold);
  t0 = std::chrono::steady_clock::now();
  for (const std::string& out : outputs) write_mesh(out, mesh, js);
  if (!a.smooth.metrics.empty()) write_metrics(a.smooth.metrics, mesh);
  const double write_s = seconds_since(t0);
  std::printf("%s", format_before_after(before, after).c_str());
  print_phases({{"geometry", parse_s}, {"generate", generate_s}}, rep, {{"write", write_s}});
  for (const std::string& out : outputs) std::printf("wrote %s\n", out.c_str());
  if (!a.smooth.histogram_svg.empty())
    write_text_atomically(a.smooth.histogram_svg, histogram_svg(g.name, before, &after));
  if (a.smooth.checksum)
    std::printf("checksum %s\n", checksum_hex(coordinate_checksum(mesh)).c_str());
  return 0;
}

}  // namespace hexsmooth
