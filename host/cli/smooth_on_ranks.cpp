#include "cli/smooth_on_ranks.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>

#include "io/mesh_io.hpp"
#include "mesh/checksum.hpp"
#include "parallel/ghost_exchange.hpp"
#include "parallel/rank_steps.hpp"
#include "quality/metrics_file.hpp"
#include "util/errors.hpp"
#include "util/timing.hpp"

namespace hexsmooth {

OutputChoice output_choice(const SmoothArgs& a, std::vector<std::string> paths) {
  OutputChoice out{std::move(paths), a.per_rank, a.checksum, a.histogram_svg, a.metrics};
  const std::string ext = extension(out.paths.at(0));
  if (a.per_rank && ext != ".exo" && ext != ".e")
    throw InputError(out.paths[0] + ": --per-rank writes Exodus pieces; give an .exo or .e name");
  for (const std::string& path : out.paths) check_output_path(path);  // every rank: pieces too
  return out;
}

namespace {

// The global id and release level (smooth/constraint_release.hpp) of each owned released node.
std::vector<int64_t> released_nodes(const LocalPart& lp, const std::vector<uint8_t>& level) {
  std::vector<int64_t> out;  // global id, level, ...
  for (int32_t n = 0; n < lp.mesh.num_nodes(); ++n)
    if (level[n] && lp.owned_node[n]) out.insert(out.end(), {lp.mesh.node_gid[n], level[n]});
  return out;
}

// Every rank's released nodes as the merged mesh's point field "released_constraint".
void add_released_field(const std::vector<int64_t>& mine, Communicator& comm, HexMesh& merged) {
  std::vector<char> bytes(mine.size() * sizeof(int64_t));
  if (!bytes.empty()) std::memcpy(bytes.data(), mine.data(), bytes.size());
  const std::vector<std::vector<char>> all = comm.gather(bytes);
  if (comm.rank() != 0) return;
  std::vector<std::pair<int64_t, int32_t>> by_gid;  // merged node of each global id
  for (int32_t n = 0; n < merged.num_nodes(); ++n) by_gid.push_back({merged.node_gid[n], n});
  std::sort(by_gid.begin(), by_gid.end());
  NodeField field{"released_constraint", std::vector<int32_t>(size_t(merged.num_nodes()), 0)};
  for (const std::vector<char>& from : all) {
    std::vector<int64_t> pairs(from.size() / sizeof(int64_t));
    if (!pairs.empty()) std::memcpy(pairs.data(), from.data(), from.size());
    for (size_t i = 0; i + 1 < pairs.size(); i += 2) {
      const auto at = std::lower_bound(by_gid.begin(), by_gid.end(), std::make_pair(pairs[i], 0));
      if (at != by_gid.end() && at->first == pairs[i])
        field.values[at->second] = int32_t(pairs[i + 1]);
    }
  }
  merged.node_fields.push_back(std::move(field));
}

}  // namespace

RankRun smooth_on_ranks(const HexMesh& mesh, const std::vector<int32_t>& hex_part,
                        const SmoothPlan& plan, SmoothArgs args, const BoundaryModel* model,
                        bool smooth, const OutputChoice& output, Communicator& comm) {
  RankRun run;
  auto t0 = std::chrono::steady_clock::now();
  LocalPart lp = local_part(mesh, hex_part, comm);
  GhostExchange exchange(comm, lp.mesh.num_nodes(), lp.neighbours, lp.send, lp.recv);
  const ParallelSetup setup{&exchange, lp.owned_node, lp.owned_hex};
  const BoundaryModel lp_model = model ? local_model(*model, lp) : BoundaryModel{};
  run.phases_before.push_back({"local part", comm.max(seconds_since(t0))});
  run.before = global_summary(lp.mesh, lp, plan.threshold, comm);

  if (smooth) {
    fail_if_asked(comm);
    one_device_per_rank(args.choice, comm);
    run.report = smooth_with_progress(lp.mesh, plan, args, model ? &lp_model : nullptr, &setup,
                                      comm.rank() == 0);
  }
  run.messages = comm.sum(exchange.messages), run.bytes = comm.sum(exchange.bytes);
  run.exchanges = exchange.exchanges;  // the same on every rank
  run.after = global_summary(lp.mesh, lp, plan.threshold, comm);

  t0 = std::chrono::steady_clock::now();
  const std::vector<int64_t> released = run.report.released.empty()
                                            ? std::vector<int64_t>{}
                                            : released_nodes(lp, run.report.released);
  run.merged =
      finish_pieces(mesh, lp, comm, output.per_rank ? output.paths[0] : "", output.needs_merged());
  if (run.report.released_nodes > 0 && output.needs_merged())
    add_released_field(released, comm, run.merged);
  run.merged_js = hex_scaled_jacobians(run.merged);  // for the output and the bar check
  run.phases_after.push_back(
      {output.per_rank ? "write pieces" : "gather", comm.max(seconds_since(t0))});
  return run;
}

void write_merged(const RankRun& run, const OutputChoice& output, const Communicator& comm) {
  if (comm.rank() != 0) return;
  if (!output.per_rank) {
    for (const std::string& path : output.paths) write_mesh(path, run.merged, run.merged_js);
  }
  if (!output.metrics.empty()) write_metrics(output.metrics, run.merged);
}

void print_distributed_run(const RankRun& run, const std::string& source, const std::string& title,
                           const SmoothPlan& plan, const OutputChoice& output,
                           const std::string& decomposition, const std::string& interfaces,
                           int ranks) {
  const std::string backend =
      run.report.backend.empty() ? "not smoothed" : "backend " + backend_words(run.report);
  std::printf("%s -> %s  (method %s, %d ranks, %s decomposition, %s%s)\n", source.c_str(),
              output.paths[0].c_str(), method_name(plan.method), ranks, decomposition.c_str(),
              backend.c_str(), interfaces.c_str());
  std::printf("%s", format_before_after(run.before, run.after).c_str());
  print_phases(run.phases_before, run.report, run.phases_after);
  if (run.exchanges > 0)
    std::printf(
        "ghost exchange: %lld exchanges (one per sub-pass), %.1f messages and %.1f KiB each\n",
        (long long)run.exchanges, double(run.messages) / run.exchanges,
        double(run.bytes) / run.exchanges / 1024);
  if (output.per_rank)
    std::printf("wrote %d pieces %s (hexsmooth merge %s -o MERGED.exo puts them together)\n", ranks,
                piece_path(output.paths[0], ranks, 0).c_str(), output.paths[0].c_str());
  if (output.checksum)
    std::printf("checksum %s\n", checksum_hex(coordinate_checksum(run.merged)).c_str());
  if (!output.histogram_svg.empty())
    write_text_atomically(output.histogram_svg, histogram_svg(title, run.before, &run.after));
}

}  // namespace hexsmooth
