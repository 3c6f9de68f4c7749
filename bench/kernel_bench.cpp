// hexsmooth-bench: the kernel benchmark runner (Google Benchmark). Per kernel pass (Laplacian,
// gradient + line search, quality), per mesh (perturbed structured grids and shared meshes) and per
// backend: time per pass after a warm-up, nodes per second, effective GB/s against the fewest bytes
// the pass must move, and that as a fraction of a STREAM triad on the same machine. Also the full
// smoothing schedule per backend.
//
//   hexsmooth-bench [--sizes 32,64,128] [--smooth-sizes 32,64,128] [Google Benchmark flags]
//   e.g. hexsmooth-bench --benchmark_out=bench.json --benchmark_out_format=json
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "backend/backend.hpp"
#include "backend/opencl/devices.hpp"
#include "io/mesh_io.hpp"
#include "kernel_descriptors.hpp"
#include "mesh/structured_grid.hpp"
#include "smooth/colouring.hpp"
#include "smooth/smoother.hpp"

using namespace hexsmooth;
using Clock = std::chrono::steady_clock;

namespace {

struct BenchMesh {
  std::string name;
  HexMesh mesh;
  MeshAdjacency adj;
  std::vector<std::vector<int32_t>> all_free;
};

std::map<std::string, std::unique_ptr<BenchMesh>> g_meshes;
double g_triad_gbs[2] = {0, 0};  // reference (one host thread), opencl (device)

BenchMesh& mesh_named(const std::string& name) {
  auto& slot = g_meshes[name];
  if (!slot) {
    slot = std::make_unique<BenchMesh>();
    slot->name = name;
    if (name.rfind("grid", 0) == 0) {
      const int n = std::stoi(name.substr(4));
      slot->mesh = make_perturbed_grid(n, n, n, 0.3, 2026);
    } else {
      slot->mesh = read_mesh(std::string(HEXSMOOTH_DATA_DIR) + "/mesquite/" + name + ".vtk");
    }
    slot->adj = MeshAdjacency::build(slot->mesh);
    slot->all_free = single_free_set(slot->mesh);
  }
  return *slot;
}

// All free nodes in one set, every node a volume node, the paper's per-node settings (the size
// factor on, the objective over the node's own corners' affected set as before).
std::unique_ptr<SmoothBackend> backend_for(BenchMesh& m, BackendKind kind) {
  BackendInput in(m.mesh, m.adj);
  in.plan.objective_mode = 1;
  in.plan.size_factor = true;
  in.sub_passes = SubPassPlan(m.all_free, m.all_free);
  const BoundaryModel none;
  in.model = complete_model(&none, m.mesh.num_nodes());
  in.entity = entity_neighbours(in.model, m.adj);
  return make_backend({kind}, std::move(in));
}

void report(benchmark::State& state, const bench::PassSize& size, double seconds, int passes,
            BackendKind kind) {
  const double per_pass = seconds / passes;
  const double gbs = size.bytes / per_pass / 1e9;
  state.counters["nodes_per_s"] = size.items / per_pass;
  state.counters["GB_per_s"] = gbs;
  state.counters["of_triad"] = gbs / g_triad_gbs[kind == BackendKind::kOpenCl];
}

enum class Pass { kLaplace, kOptimize, kQuality };

void bench_pass(benchmark::State& state, const std::string& mesh_name, BackendKind kind,
                Pass pass) {
  BenchMesh& m = mesh_named(mesh_name);
  auto backend = backend_for(m, kind);
  const int64_t free_nodes = static_cast<int64_t>(m.all_free[0].size());
  backend->begin_optimization();
  backend->mark_targets(1.0, false);  // every free node targeted
  auto run = [&] {
    switch (pass) {
      case Pass::kLaplace:
        benchmark::DoNotOptimize(backend->laplace_pass(LaplaceStep::kPlain));
        break;
      case Pass::kOptimize:
        benchmark::DoNotOptimize(backend->optimize_pass());
        break;
      case Pass::kQuality:
        benchmark::DoNotOptimize(backend->quality_stats());
        break;
    }
  };
  run();  // warm-up: first launches, page faults
  double seconds = 0;
  int passes = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    run();  // each pass ends with a blocking read of its counts: the work is done
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    ++passes;
  }
  const bench::PassSize size = pass == Pass::kLaplace ? bench::laplace_pass(m.adj, free_nodes)
                               : pass == Pass::kOptimize
                                   ? bench::optimize_pass(m.mesh, m.adj, free_nodes)
                                   : bench::quality_pass(m.mesh);
  report(state, size, seconds, passes, kind);
}

void bench_smooth(benchmark::State& state, const std::string& mesh_name, BackendKind kind) {
  BenchMesh& m = mesh_named(mesh_name);
  SmoothOptions o;
  if (kind == BackendKind::kOpenCl) open_device(-1);  // compile the kernels outside the timing
  SmoothReport last;
  for (auto _ : state) {
    HexMesh copy = m.mesh;
    last = smooth_mesh(copy, o, {}, {kind});
  }
  for (const PhaseReport& p : last.phases) {  // the last run's phases (runs are identical)
    state.counters[p.name + "_s"] = p.seconds;
    state.counters[p.name + "_passes"] = p.passes;
  }
}

// STREAM triad, best of several runs: a = b + s*c over three 128 MiB arrays.
void measure_triads() {
  const int n = 1 << 24;
  std::vector<double> a(n), b(n, 1.0), c(n, 2.0);
  double best = 1e300;
  for (int r = 0; r < 5; ++r) {
    const auto t0 = Clock::now();
    for (int i = 0; i < n; ++i) a[i] = b[i] + 3.0 * c[i];
    benchmark::DoNotOptimize(a.data());
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  g_triad_gbs[0] = 24.0 * n / best / 1e9;
  if (!have_fp64_device()) return;
  auto rt = open_device(-1);
  cl::Buffer da(rt->context, CL_MEM_READ_WRITE, 8 * size_t(n));
  cl::Buffer db(rt->context, CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, 8 * size_t(n), b.data());
  cl::Buffer dc(rt->context, CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, 8 * size_t(n), c.data());
  cl::Kernel k(rt->program, "hs_triad");
  k.setArg(0, da), k.setArg(1, db), k.setArg(2, dc), k.setArg(3, 3.0), k.setArg(4, n);
  best = 1e300;
  for (int r = 0; r < 6; ++r) {  // the first launch is a warm-up
    const auto t0 = Clock::now();
    rt->queue.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(n), cl::NDRange(64));
    rt->queue.finish();
    if (r) best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  g_triad_gbs[1] = 24.0 * n / best / 1e9;
}

std::vector<int> parse_sizes(const char* text) {
  std::vector<int> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) out.push_back(std::stoi(item));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes = {32, 64, 128}, smooth_sizes = {32, 64, 128};
  std::vector<char*> rest = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--sizes") && i + 1 < argc)
      sizes = parse_sizes(argv[++i]);
    else if (!std::strcmp(argv[i], "--smooth-sizes") && i + 1 < argc)
      smooth_sizes = parse_sizes(argv[++i]);
    else
      rest.push_back(argv[i]);
  }
  int rest_argc = static_cast<int>(rest.size());
  benchmark::Initialize(&rest_argc, rest.data());
  if (benchmark::ReportUnrecognizedArguments(rest_argc, rest.data())) return 2;

  measure_triads();
  std::printf("triad: host (1 thread) %.2f GB/s, opencl device %.2f GB/s\n", g_triad_gbs[0],
              g_triad_gbs[1]);
  benchmark::AddCustomContext("triad_host_GB_per_s", std::to_string(g_triad_gbs[0]));
  benchmark::AddCustomContext("triad_opencl_GB_per_s", std::to_string(g_triad_gbs[1]));

  std::vector<std::string> meshes;
  for (int n : sizes) meshes.push_back("grid" + std::to_string(n));
  meshes.push_back("pave2.e");
  meshes.push_back("1000hex-block-internal-bias");
  const std::pair<BackendKind, const char*> backends[] = {{BackendKind::kReference, "reference"},
                                                          {BackendKind::kOpenCl, "opencl"}};
  const std::pair<Pass, const char*> passes[] = {{Pass::kLaplace, "laplace"},
                                                 {Pass::kOptimize, "gradient+line_search"},
                                                 {Pass::kQuality, "quality"}};
  for (const auto& [pass, pass_name] : passes)
    for (const std::string& mesh : meshes)
      for (const auto& [kind, backend_name] : backends) {
        if (kind == BackendKind::kOpenCl && g_triad_gbs[1] == 0) continue;
        auto* b = benchmark::RegisterBenchmark(
            (std::string(pass_name) + "/" + mesh + "/" + backend_name).c_str(),
            [=](benchmark::State& s) { bench_pass(s, mesh, kind, pass); });
        b->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(0.2);
      }
  for (int n : smooth_sizes)
    for (const auto& [kind, backend_name] : backends) {
      if (kind == BackendKind::kOpenCl && g_triad_gbs[1] == 0) continue;
      const std::string mesh = "grid" + std::to_string(n);
      benchmark::RegisterBenchmark(("smooth/" + mesh + "/" + backend_name).c_str(),
                                   [=](benchmark::State& s) { bench_smooth(s, mesh, kind); })
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1);
    }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
