// `hexsmooth mesh`: implicit geometry -> grid-based hex mesh -> (by default) smoothing -> file, on
// the ranks of the communicator (one in a serial run).
#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdio>
#include <cstdlib>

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
  std::printf("%s: grid %dx%dx%d, cell %.4g, %lld cells kept ", g.name.c_str(), size.nx, size.ny,
              size.nz, size.h, (long long)gen.kept_cells);
  if (!g.image)
    std::printf("(+%d for a manifold boundary)\n", gen.manifold_fixes);
  else if (gen.non_manifold == 0)
    std::printf("(%d changed material to make each material manifold)\n", gen.manifold_fixes);
  else
    std::printf("(%d changed material; %lld places stay non-manifold: labels too thin or "
                "fragmented for this cell size)\n",
                gen.manifold_fixes, (long long)gen.non_manifold);
  std::printf(
      "%d hexes (%zu in the pillow layer), %d nodes: %lld volume, %lld surface, %lld curve, "
      "%lld vertex; %zu curves, %zu vertices, %d surfaces\n",
      mesh.num_hexes(), gen.boundary_hex.size(), mesh.num_nodes(), (long long)counts[0],
      (long long)counts[1], (long long)counts[2], (long long)counts[3], gen.curves.size(),
      gen.vertices.size(), g.surfaces());
}

void print_serial_run(const RankRun& run, const Geometry& g, const OutputChoice& output,
                      const Phases& before, const Phases& after) {
  if (!run.report.backend.empty())
    std::printf("smoothing: backend %s, %d colours\n", backend_words(run.report).c_str(),
                run.report.colours);
  std::printf("%s", format_before_after(run.before, run.after).c_str());
  print_phases(before, run.report, after);
  for (const std::string& out : output.paths) std::printf("wrote %s\n", out.c_str());
  if (!output.histogram_svg.empty())
    write_text_atomically(output.histogram_svg, histogram_svg(g.name, run.before, &run.after));
  if (output.checksum)
    std::printf("checksum %s\n", checksum_hex(coordinate_checksum(run.merged)).c_str());
}

// The bar (--min-quality): no inverted hex and every hex's Js at least min_quality.
struct QualityBar {
  double min_quality = 0.2;
  int64_t below = 0;  // hexes with Js below it (inverted ones too)
  bool met() const { return below == 0; }
};

QualityBar check_bar(const RankRun& run, double min_quality) {
  QualityBar bar{min_quality, 0};
  if (run.merged.num_hexes() == 0) {  // per-rank pieces only: the summary's minimum decides
    bar.below = run.after.min_js < min_quality || run.after.inverted > 0;
    return bar;
  }
  for (double js : hex_scaled_jacobians(run.merged)) bar.below += js < min_quality || js <= 0;
  return bar;
}

// The worst hexes of the summary, as "Js at (x, y, z)" by their centres in the merged mesh.
std::vector<std::string> worst_places(const RankRun& run, size_t count) {
  std::vector<std::string> out;
  const HexMesh& m = run.merged;
  for (const auto& [gid, js] : run.after.worst) {
    if (out.size() == count) break;
    const auto at = std::find(m.hex_gid.begin(), m.hex_gid.end(), gid);
    if (at == m.hex_gid.end()) continue;
    double c[24], centre[3] = {0, 0, 0};
    m.hex_coords(int32_t(at - m.hex_gid.begin()), c);
    for (int k = 0; k < 8; ++k)
      for (int a = 0; a < 3; ++a) centre[a] += c[3 * k + a] / 8;
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.3f at (%.4g, %.4g, %.4g)", js, centre[0], centre[1],
                  centre[2]);
    out.push_back(buf);
  }
  return out;
}

// One line on stderr when the mesh misses the bar: how many hexes and where the worst are.
void report_missed_bar(const RankRun& run, const QualityBar& bar, const std::string& output) {
  std::string places;
  for (const std::string& p : worst_places(run, 3)) places += (places.empty() ? "" : "; ") + p;
  std::fprintf(stderr,
               "hexsmooth: %s misses the quality bar: %lld hexes below Js %.3g (%lld inverted, "
               "min %.4f)%s%s; the mesh is written for inspection\n",
               output.c_str(), (long long)bar.below, bar.min_quality, (long long)run.after.inverted,
               run.after.min_js, places.empty() ? "" : ", worst ", places.c_str());
}

void print_json(const Geometry& g, const GridSize& size, const RankRun& run, const QualityBar& bar,
                double seconds) {
  std::string worst;
  for (const std::string& p : worst_places(run, 10))
    worst += std::string(worst.empty() ? "" : ", ") + "\"" + p + "\"";
  std::printf(
      "{\"geometry\": \"%s\", \"cells\": [%d, %d, %d], \"cell_size\": %.17g, \"hexes\": %lld, "
      "\"min_js\": %.17g, \"mean_js\": %.17g, \"inverted\": %lld, \"min_quality\": %.17g, "
      "\"below_min_quality\": %lld, \"passed\": %s, \"released_nodes\": %lld, "
      "\"release_distance_cells\": %.6g, \"backend\": \"%s\", \"backend_reason\": \"%s\", "
      "\"seconds\": %.4f, \"worst\": [%s]}\n",
      g.name.c_str(), size.nx, size.ny, size.nz, size.h, (long long)run.after.hexes,
      run.after.min_js, run.after.mean_js, (long long)run.after.inverted, bar.min_quality,
      (long long)bar.below, bar.met() ? "true" : "false", (long long)run.report.released_nodes,
      run.report.release_distance, run.report.backend.empty() ? "none" : run.report.backend.c_str(),
      run.report.backend_reason.c_str(), seconds, worst.c_str());
}

void print_releases(const SmoothReport& rep) {
  if (rep.released_nodes == 0) return;
  std::printf(
      "constraint release: %lld nodes left their curve or surface (largest distance %.3g cells; "
      "point field released_constraint)\n",
      (long long)rep.released_nodes, rep.release_distance);
}

}  // namespace

void resolve_mesh_args(MeshArgs& a, const Communicator& comm) {
  resolve_smooth_args(a.smooth, comm);
  if (a.surface_opt != "on" && a.surface_opt != "off")
    throw InputError("--surface-opt " + a.surface_opt + ": use on or off");
  a.smooth.options.surface_opt = a.surface_opt == "on";
  if (a.cell_size > 0 && a.cells > 0) throw InputError("give --cell-size or --cells, not both");
  if (a.void_label == "none") {
    a.image.has_void = false;
  } else {
    char* end = nullptr;
    const long v = std::strtol(a.void_label.c_str(), &end, 10);
    if (a.void_label.empty() || *end != '\0' || v < INT32_MIN || v > INT32_MAX)
      throw InputError("--void " + a.void_label + ": give a label (an integer) or none");
    a.image.void_label = int32_t(v);
  }
  if (a.cell_size <= 0 && a.cells <= 0) {
    if (is_image_path(a.geometry))
      a.cell_size = a.image.voxel_size;
    else
      a.cells = 32;
  }
  if (!a.geometry.empty()) check_input_file(a.geometry);
}

int run_mesh(MeshArgs a, Communicator& comm) {
  const auto start = std::chrono::steady_clock::now();
  resolve_mesh_args(a, comm);
  const OutputChoice output = output_choice(a.smooth, mesh_outputs(a, comm));

  auto t0 = std::chrono::steady_clock::now();
  const Geometry g = a.geometry.empty()
                         ? parse_geometry(default_geometry_json(), "built-in geometry")
                         : load_geometry(a.geometry, {a.feature_angle, a.image});
  const GridSize size = size_grid(g, a.cell_size, a.cells);
  const double parse_s = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  RankGeneration mine = generate_on_ranks(g, size, a.decomp, a.procs, comm);
  const double generate_s = comm.max(seconds_since(t0));
  const int64_t most_hexes = comm.max(int64_t(mine.gen.mesh.num_hexes()));
  if (!comm.distributed() && !a.json) {
    if (!g.report.empty()) std::printf("%s: %s\n", g.name.c_str(), g.report.c_str());
    print_generation(g, size, mine.gen);
  }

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
  const QualityBar bar = a.no_smooth ? QualityBar{} : check_bar(run, a.min_quality);
  const int status = bar.met() ? 0 : kExitBelowQualityBar;
  if (a.json) {
    print_json(g, size, run, bar, seconds_since(start));
  } else if (!comm.distributed()) {
    print_serial_run(run, g, output, {{"geometry", parse_s}, {"generate", generate_s}},
                     {{"write", write_s}});
    print_releases(run.report);
  }
  if (!bar.met()) report_missed_bar(run, bar, output.paths[0]);
  if (a.json || !comm.distributed()) return status;
  run.phases_before.insert(run.phases_before.begin(), {"generate", generate_s});
  if (!output.per_rank) run.phases_after.push_back({"write", write_s});
  print_distributed_run(run, g.name, g.name, plan, output, mine.decomposition, "", comm.ranks());
  std::printf("generation: the largest rank's part had %lld of the mesh's %lld hexes (%.0f%%)\n",
              (long long)most_hexes, (long long)run.after.hexes,
              100.0 * double(most_hexes) / double(run.after.hexes));
  print_releases(run.report);
  return status;
}

}  // namespace hexsmooth
