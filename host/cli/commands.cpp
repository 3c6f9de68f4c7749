#include "cli/commands.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "backend/opencl/devices.hpp"
#include "cli/progress.hpp"
#include "io/mesh_io.hpp"
#include "quality/metrics_file.hpp"
#include "quality/quality.hpp"
#include "smooth/smoother.hpp"
#include "util/errors.hpp"
#include "util/temp_files.hpp"

namespace hexsmooth {

void write_text_atomically(const std::string& path, const std::string& text) {
  TempOutput temp(path);
  if (std::fwrite(text.data(), 1, text.size(), temp.file()) != text.size())
    throw InputError(path + ": cannot write the histogram picture");
  temp.commit();
}

std::string base_name(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

void print_phases(const std::vector<std::pair<std::string, double>>& before,
                  const SmoothReport& rep,
                  const std::vector<std::pair<std::string, double>>& after) {
  std::printf("phase            passes     moves   seconds     visited\n");
  for (const auto& [name, s] : before)
    std::printf("%-15s %7s %9s %9.4f\n", name.c_str(), "", "", s);
  for (const PhaseReport& p : rep.phases)
    std::printf("%-15s %7d %9lld %9.4f %11lld\n", p.name.c_str(), p.passes, (long long)p.moves,
                p.seconds, (long long)p.visited);
  for (const auto& [name, s] : after) std::printf("%-15s %7s %9s %9.4f\n", name.c_str(), "", "", s);
}

std::string backend_words(const SmoothReport& rep) {
  return rep.backend_reason.empty() ? rep.backend : rep.backend + " (" + rep.backend_reason + ")";
}

SmoothReport smooth_with_progress(HexMesh& mesh, const SmoothPlan& plan, const SmoothArgs& a,
                                  const BoundaryModel* model, const ParallelSetup* parallel,
                                  bool speaker) {
  Progress progress(!a.quiet && speaker);
  std::string phase;
  const auto on_pass = [&](const std::string& line) {
    const std::string p = line.substr(0, line.find(' '));
    if (p != phase) progress.finish();
    phase = p;
    progress.update(line);
  };
  const SmoothReport rep = smooth_mesh(mesh, plan, on_pass, a.choice, model, parallel);
  progress.finish();
  if (!rep.guards_intact)
    throw std::runtime_error("a kernel wrote past the end of a device buffer");
  return rep;
}

std::string fix_block_interfaces(HexMesh& mesh, const SmoothArgs& a) {
  if (mesh.sets.blocks.size() < 2) return "";
  const std::vector<uint8_t> interface = block_interface_nodes(mesh);
  const long long count = std::count(interface.begin(), interface.end(), 1);
  if (a.move_interfaces)
    return ", " + std::to_string(count) + " block interface nodes free to move";
  for (size_t n = 0; n < interface.size(); ++n) mesh.fixed[n] |= interface[n];
  return ", " + std::to_string(count) + " block interface nodes fixed";
}

void resolve_smooth_args(SmoothArgs& a, const Communicator& comm) {
#ifndef HEXSMOOTH_HAVE_MPI
  if (a.per_rank) throw InputError("--per-rank: this build has no MPI");
#endif
  if (a.per_rank && !comm.distributed())
    throw InputError("--per-rank writes one piece per MPI rank: run under mpirun -np P");
  if (!parse_method(a.method, a.options.method))
    throw InputError("--method " + a.method + ": unknown method (use guarded or paper)");
  if (!parse_backend(a.backend, a.choice.kind))
    throw InputError("--backend " + a.backend +
                     ": unknown backend (use opencl, reference or auto)");
  // The picture comes last: a folder it cannot go to must stop the run before the mesh is written.
  if (!a.histogram_svg.empty()) TempOutput(a.histogram_svg).discard();
  if (!a.metrics.empty()) check_metrics_path(a.metrics);
}

int run_quality(const QualityArgs& a) {
  if (!a.histogram_svg.empty()) TempOutput(a.histogram_svg).discard();
  if (!a.metrics.empty()) check_metrics_path(a.metrics);
  const HexMesh mesh = read_mesh(a.mesh);
  const std::vector<double> js = hex_scaled_jacobians(mesh);
  const QualitySummary q = summarize(mesh, js, a.threshold);
  const std::vector<BlockSummary> blocks = block_summaries(mesh, js);
  if (a.json) {
    std::string out = quality_json(q);
    if (!blocks.empty()) out.insert(out.size() - 1, ", \"blocks\": " + blocks_json(blocks));
    std::printf("%s\n", out.c_str());
  } else {
    std::printf("%s: %s%s", a.mesh.c_str(), format_quality_table(q).c_str(),
                format_blocks(blocks).c_str());
  }
  if (!a.histogram_svg.empty())
    write_text_atomically(a.histogram_svg, histogram_svg(base_name(a.mesh), q, nullptr));
  if (!a.metrics.empty()) write_metrics(a.metrics, mesh);
  return 0;
}

int run_devices(const DevicesArgs& a) {
  const std::vector<DeviceInfo> devices = list_devices();
  if (a.json) {
    std::printf("[");
    for (const DeviceInfo& d : devices)
      std::printf(
          "%s{\"index\": %d, \"platform\": \"%s\", \"name\": \"%s\", \"type\": \"%s\", "
          "\"fp64\": %s, \"compute_units\": %u, \"global_mem_bytes\": %llu}",
          d.index ? ", " : "", d.index, d.platform.c_str(), d.name.c_str(), d.type.c_str(),
          d.fp64 ? "true" : "false", d.compute_units, d.global_mem);
    std::printf("]\n");
    return 0;
  }
  if (devices.empty()) {
    std::printf("no OpenCL platform found: smoothing uses the reference backend\n");
    return 0;
  }
  std::printf("index  type  fp64  units  memory     platform / device\n");
  for (const DeviceInfo& d : devices)
    std::printf("%5d  %-4s  %-4s  %5u  %6.1f GiB  %s / %s\n", d.index, d.type.c_str(),
                d.fp64 ? "yes" : "no", d.compute_units, double(d.global_mem) / (1 << 30),
                d.platform.c_str(), d.name.c_str());
  return 0;
}

}  // namespace hexsmooth
