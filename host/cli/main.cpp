// hexsmooth: all-hex mesh quality and parallel-consistent smoothing.
//
// Sample runs (each also a smoke test in tests/):
//   hexsmooth smooth                               the built-in demo block -> hexsmooth-demo.vtu
//   hexsmooth quality mesh.vtk                     table of scaled-Jacobian quality
//   hexsmooth quality mesh.vtk --json              the same for scripts
//   hexsmooth smooth in.vtk -o out.vtu --checksum  smooth, write ParaView XML, print the hash
//   hexsmooth smooth in.vtk -o out.vtk --method paper   the paper's schedule as written
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "cli/commands.hpp"
#ifdef HEXSMOOTH_HAVE_MPI
#include "parallel/mpi_comm.hpp"
#endif
#include "util/errors.hpp"
#include "util/temp_files.hpp"

using namespace hexsmooth;

namespace {

const char* kExamples =
    "\nExamples:\n"
    "  hexsmooth mesh              (built-in default part -> hexsmooth-demo.exo and .vtu)\n"
    "  hexsmooth mesh examples/sphere.json --cells 32 -o sphere.exo\n"
    "  hexsmooth smooth            (built-in demo input, writes hexsmooth-demo.vtu)\n"
    "  hexsmooth quality mesh.vtk --json\n"
    "  hexsmooth smooth in.vtk -o out.vtu --checksum\n"
    "  hexsmooth smooth in.vtk -o out.vtk --method paper --opt-iters 5\n"
    "  hexsmooth smooth in.vtk -o out.vtk --backend reference --checksum\n"
    "  hexsmooth devices\n"
    "  mpirun -np 4 hexsmooth mesh examples/torus.json -o torus.exo --per-rank\n"
    "  hexsmooth merge torus.exo -o torus-merged.exo\n"
    "  hexsmooth tessellate examples/bracket.json -o bracket.stl --cells 96\n"
    "Exit codes: 0 success, 2 bad input (file, value or option), 3 mesh written but below the\n"
    "quality bar (mesh --min-quality, default 0.2, or an inverted hex), 1 failure.\n";

void add_quality(CLI::App& app, QualityArgs& a) {
  auto* cmd = app.add_subcommand("quality", "Report the scaled Jacobian quality of a hex mesh");
  cmd->add_option("mesh", a.mesh, "Mesh file (.vtk)")->required();
  cmd->add_flag("--json", a.json, "Print JSON instead of a table");
  cmd->add_option("--threshold", a.threshold, "Count hexes with Js below this")
      ->capture_default_str()
      ->check(CLI::Range(-1.0, 1.0));
  cmd->add_option("--histogram-svg", a.histogram_svg, "Also draw the histogram to this SVG file");
  cmd->add_option("--metrics", a.metrics,
                  "Write per-hex metrics (id, scaled Jacobian, edge ratio, skew, volume) to this "
                  ".csv or .npy file");
}

void add_smooth_options(CLI::App* cmd, SmoothArgs& a);

void add_mesh(CLI::App& app, MeshArgs& a) {
  auto* cmd = app.add_subcommand(
      "mesh",
      "Generate a hex mesh from a geometry (a JSON spec or an STL surface), then smooth it");
  cmd->add_option(
      "geometry", a.geometry,
      "Geometry: a spec (.json, see examples/), a triangle surface (.stl, binary or ASCII) or a "
      "labelled image (.npy, one block per label); none: the built-in default part, written to "
      "hexsmooth-demo.exo and .vtu");
  cmd->add_option("-o,--output", a.output,
                  "Output mesh (.exo, .e, .vtu or .vtk; default NAME.exo)");
  cmd->add_option("--cell-size", a.cell_size, "Overlay grid cell size")->check(CLI::PositiveNumber);
  cmd->add_option("--feature-angle", a.feature_angle,
                  "STL: edges whose faces meet at more than this many degrees are curves")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 179.0));
  cmd->add_option("--voxel-size", a.image.voxel_size, "Image (.npy): the voxels' edge length")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--origin", a.image.origin, "Image: where voxel (0, 0, 0)'s low corner lies");
  cmd->add_option("--void", a.void_label,
                  "Image: the label that is not meshed, or none (every label is a material)")
      ->capture_default_str();
  cmd->add_option("--remove", a.image.remove, "Image: labels not meshed (they become void)")
      ->expected(1, 1 << 20);
  cmd->add_option("--min-island", a.image.min_island,
                  "Image: face-connected pieces of one label smaller than this many voxels join "
                  "the label around them")
      ->capture_default_str()
      ->check(CLI::Range(int64_t(0), int64_t(1) << 40));
  cmd->add_option("--cells", a.cells,
                  "Cells along the longest axis (default 32; an image: one cell per voxel)")
      ->check(CLI::Range(1, 100000));
  cmd->add_flag("--no-smooth", a.no_smooth, "Write the mesh as generated (it has inverted hexes)");
  cmd->add_flag(
      "--fix-boundary", a.fix_boundary,
      "Keep boundary nodes where generation put them (default: they slide on the geometry)");
  cmd->add_option("--surface-opt", a.surface_opt,
                  "on: optimize surface and curve nodes in their tangent space too (default); off: "
                  "volume nodes only")
      ->capture_default_str();
  cmd->add_option(
         "--decomp", a.decomp,
         "Under mpirun: grid (blocks of the overlay grid's cells) or metis (graph partition)")
      ->capture_default_str();
  cmd->add_option("--procs-i", a.procs[0],
                  "Grid blocks along x (with -j and -k; default from the rank count)");
  cmd->add_option("--procs-j", a.procs[1], "Grid blocks along y");
  cmd->add_option("--procs-k", a.procs[2], "Grid blocks along z");
  cmd->add_option("--min-quality", a.min_quality,
                  "The bar: exit 3 (mesh still written) when a hex has Js below it or is inverted")
      ->capture_default_str()
      ->check(CLI::Range(-1.0, 1.0));
  cmd->add_option("--grid-tries", a.grid_tries,
                  "Grid placements tried in turn until the mesh meets the bar: centred on the "
                  "part, then shifted by fractions of a cell (1: centred only); an image: meshed "
                  "again with the voxels near the hexes below the bar relabelled to the most "
                  "common label around them")
      ->capture_default_str()
      ->check(CLI::Range(1, kGridPlacements));
  cmd->add_option("--refine-tries", a.refine_tries,
                  "Where no placement meets the bar, finer grids in turn, each with its "
                  "placements: the cell asked divided by 1.25, 1.5, 1.75, 2 (0: the cell asked "
                  "only; not for images, nor with --grid-shift)")
      ->capture_default_str()
      ->check(CLI::Range(0, kMaxRefinements));
  const CLI::Option* shift =
      cmd->add_option(
             "--grid-shift", a.grid_shift,
             "Mesh on this placement only: the centred grid shifted by these fractions of a "
             "cell (each in [-0.5, 0.5]; as a summary reports it)")
          ->check(CLI::Range(-0.5, 0.5));
  cmd->callback([&a, shift] { a.grid_shift_given = shift->count() > 0; });
  cmd->add_flag("--json", a.json, "Print one JSON object (quality, releases, time) instead");
  add_smooth_options(cmd, a.smooth);
}

void add_merge(CLI::App& app, MergeArgs& a) {
  auto* cmd = app.add_subcommand(
      "merge", "Merge the per-rank pieces BASE.P.R of a distributed run into one mesh");
  cmd->add_option("base", a.base, "The output name the run was given (pieces BASE.P.0 ...)")
      ->required();
  cmd->add_option("-o,--output", a.output, "Merged mesh (.exo, .e, .vtu or .vtk)")->required();
  cmd->add_flag("--checksum", a.checksum, "Print a hash of the coordinates (global-id order)");
}

void add_tessellate(CLI::App& app, TessellateArgs& a) {
  auto* cmd = app.add_subcommand(
      "tessellate", "Write a closed triangle surface (binary STL) of a spec's boundary");
  cmd->add_option("geometry", a.geometry, "Geometry spec (.json)")->required();
  cmd->add_option("-o,--output", a.output, "STL file to write")->required();
  cmd->add_option("--cells", a.cells, "Grid cells along the longest side (dual contouring)")
      ->capture_default_str()
      ->check(CLI::Range(4, 2000));
}

void add_devices(CLI::App& app, DevicesArgs& a) {
  auto* cmd = app.add_subcommand("devices", "List the OpenCL platforms and devices");
  cmd->add_flag("--json", a.json, "Print JSON instead of a table");
}

void add_smooth(CLI::App& app, SmoothArgs& a) {
  auto* cmd = app.add_subcommand("smooth", "Smooth a hex mesh (fixed nodes stay where they are)");
  cmd->add_option("input", a.input,
                  "Input mesh (.vtk, .exo, .e); none: a built-in tangled 12x10x8 demo block");
  cmd->add_option(
      "-o,--output", a.output,
      "Output mesh (.vtk legacy or .vtu XML; default with no input: hexsmooth-demo.vtu)");
  cmd->add_flag("--move-interfaces", a.move_interfaces,
                "Let nodes shared by two element blocks move (default: they stay fixed)");
  add_smooth_options(cmd, a);
}

void add_smooth_options(CLI::App* cmd, SmoothArgs& a) {
  SmoothOptions& o = a.options;
  cmd->add_option("--method", a.method,
                  "guarded (default: colour sub-passes, smart Laplacian, all moved corners) or "
                  "paper (the paper's schedule as written)")
      ->capture_default_str();
  cmd->add_option("--laplace-iters", o.laplace_iters,
                  "Laplacian passes (paper: 2; guarded: up to 200, until converged)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--laplace-retry", o.laplace_retry,
                "Guarded: after a refused block of plain passes keep trying plain ones, then "
                "passes smart only near bad hexes, before smart ones (faster on fine meshes; "
                "docs/smoothing-methods.md)");
  cmd->add_option("--opt-iters", o.opt_iters, "Optimization passes (paper: 3; guarded: up to 100)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--threshold", o.threshold,
                  "Optimize around hexes with Js at or below this (paper: 0.2; guarded: 0.6)")
      ->check(CLI::Range(-1.0, 1.0));
  cmd->add_option("--line-search-steps", o.line_search_steps, "Binary-chop trials per node")
      ->capture_default_str()
      ->check(CLI::Range(1, 60));
  cmd->add_option("--target-size", o.target_size,
                  "Target edge size S_t of the size factor (default: each node's mean edge)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--size-factor", o.size_factor,
                  "1: size factor S_f in the objective, 0: not (paper: 1; guarded: 0)")
      ->check(CLI::Range(0, 1));
  cmd->add_option("--backend", a.backend,
                  "auto (opencl on a GPU with fp64 for meshes of " +
                      std::to_string(kAutoOpenClMinHexes) +
                      " hexes or more, else reference; the summary says which ran), opencl or "
                      "reference (same bits)")
      ->capture_default_str();
  cmd->add_option("--device", a.choice.device,
                  "OpenCL device index from `hexsmooth devices` (default: $HEXSMOOTH_DEVICE, else "
                  "the first with fp64; auto: the first GPU with fp64)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--work-group-size", a.choice.work_group_size,
                  "OpenCL work-group size (default: from the device limits)")
      ->check(CLI::Range(1, 4096));
  cmd->add_flag("--checksum", a.checksum,
                "Print a hash of the output coordinates (global-id order)");
  cmd->add_flag("-q,--quiet", a.quiet, "No progress lines");
  cmd->add_flag("--per-rank", a.per_rank,
                "Under mpirun: each rank writes its own piece OUT.P.R (Exodus with Nemesis "
                "communication maps) instead of rank 0 writing one merged file");
  cmd->add_option("--histogram-svg", a.histogram_svg,
                  "Draw the before/after histogram to this SVG");
  cmd->add_option("--metrics", a.metrics,
                  "Write the result's per-hex metrics (id, scaled Jacobian, edge ratio, skew, "
                  "volume) to this .csv or .npy file");
}

#ifdef HEXSMOOTH_HAVE_MPI
// The same commands on every rank of mpirun. Any rank's failure ends every rank at once
// (MPI_Abort), with that rank's message.
int run_under_mpirun(const CLI::App& app, const SmoothArgs& sa, const MeshArgs& ma, int argc,
                     char** argv) {
  MpiCommunicator comm(&argc, &argv);
  try {
    if (app.got_subcommand("smooth")) return run_smooth(sa, comm);
    if (app.got_subcommand("mesh")) return run_mesh(ma, comm);
    throw InputError("under mpirun only `smooth` and `mesh` run distributed");
  } catch (const InputError& e) {
    std::fprintf(stderr, "hexsmooth: rank %d: %s\n", comm.rank(), e.what());
    remove_temp_outputs();  // the other ranks get SIGTERM, which removes theirs
    comm.abort(2);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hexsmooth: rank %d: failed: %s\n", comm.rank(), e.what());
    remove_temp_outputs();
    comm.abort(1);
  }
}
#endif

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hexsmooth: all-hex mesh quality and parallel-consistent Jacobi smoothing"};
  app.footer(kExamples);
  app.require_subcommand(1);
  app.set_version_flag("--version", "hexsmooth 0.1.0");
  QualityArgs qa;
  SmoothArgs sa;
  DevicesArgs da;
  MeshArgs ma;
  MergeArgs ga;
  TessellateArgs ta;
  add_quality(app, qa);
  add_merge(app, ga);
  add_tessellate(app, ta);
  add_mesh(app, ma);
  add_smooth(app, sa);
  add_devices(app, da);
  install_temp_cleanup();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "hexsmooth: %s (see hexsmooth --help)\n", e.what());
    return 2;
  }
#ifdef HEXSMOOTH_HAVE_MPI
  if (launched_by_mpirun()) return run_under_mpirun(app, sa, ma, argc, argv);
#endif
  SerialCommunicator one;
  try {
    if (app.got_subcommand("quality")) return run_quality(qa);
    if (app.got_subcommand("devices")) return run_devices(da);
    if (app.got_subcommand("mesh")) return run_mesh(ma, one);
    if (app.got_subcommand("merge")) return run_merge(ga);
    if (app.got_subcommand("tessellate")) return run_tessellate(ta);
    return run_smooth(sa, one);
  } catch (const InputError& e) {
    std::fprintf(stderr, "hexsmooth: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hexsmooth: failed: %s\n", e.what());
    return 1;
  }
}
