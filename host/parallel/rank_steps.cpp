#include "parallel/rank_steps.hpp"

#include <cstdlib>
#include <numeric>
#include <stdexcept>

#include "backend/opencl/devices.hpp"
#include "io/mesh_io.hpp"
#include "io/mesh_pieces.hpp"
#include "parallel/rank_piece.hpp"
#include "util/byte_pack.hpp"

namespace hexsmooth {

namespace {

LocalPart whole_mesh(const HexMesh& mesh) {
  LocalPart lp;
  lp.mesh = mesh;
  lp.global_node.resize(size_t(mesh.num_nodes()));
  std::iota(lp.global_node.begin(), lp.global_node.end(), 0);
  lp.global_hex.resize(size_t(mesh.num_hexes()));
  std::iota(lp.global_hex.begin(), lp.global_hex.end(), 0);
  lp.hex_part.assign(size_t(mesh.num_hexes()), 0);
  lp.owned_node.assign(size_t(mesh.num_nodes()), 1);
  lp.owned_hex.assign(size_t(mesh.num_hexes()), 1);
  return lp;
}

void pack_summary(BytePacker& pack, const QualitySummary& q) {
  pack.put(q.hexes), pack.put(q.nodes), pack.put(q.min_js), pack.put(q.inverted);
  pack.put(q.below_threshold), pack.put(q.js_sum), pack.put_vector(q.histogram);
  pack.put_vector(q.worst);
}

QualitySummary unpack_summary(const std::vector<char>& bytes, double threshold) {
  ByteUnpacker in(bytes);
  QualitySummary p;
  p.threshold = threshold;
  p.hexes = in.get<int64_t>(), p.nodes = in.get<int64_t>(), p.min_js = in.get<double>();
  p.inverted = in.get<int64_t>(), p.below_threshold = in.get<int64_t>();
  p.js_sum = in.get<int64_t>(), p.histogram = in.get_vector<int64_t>();
  p.worst = in.get_vector<std::pair<int64_t, double>>();
  return p;
}

int64_t count_of(const std::vector<uint8_t>& flags) {
  return std::accumulate(flags.begin(), flags.end(), int64_t(0));
}

// This rank's piece and its Nemesis maps (sizes summed over the ranks).
HexMesh piece_of(const HexMesh& mesh, const LocalPart& lp, Communicator& comm, NemesisMaps& maps) {
  maps.rank = comm.rank(), maps.ranks = comm.ranks();
  maps.global_nodes = comm.sum(count_of(lp.owned_node));
  maps.global_hexes = comm.sum(count_of(lp.owned_hex));
  HexMesh piece = rank_piece(mesh, lp, lp.mesh, maps);
  for (auto* sizes : {&maps.node_set_sizes, &maps.side_set_sizes, &maps.block_sizes})
    for (int64_t& v : *sizes) v = comm.sum(v);
  return piece;
}

HexMesh merged_on_rank0(const HexMesh& piece, const NemesisMaps& maps, Communicator& comm) {
  BytePacker pack;
  pack_piece(pack, piece, maps);
  const std::vector<std::vector<char>> all = comm.gather(pack.bytes());
  if (comm.rank() != 0) return HexMesh{};
  std::vector<HexMesh> pieces;
  std::vector<NemesisMaps> all_maps(size_t(comm.ranks()));
  std::vector<std::string> names;
  for (int r = 0; r < comm.ranks(); ++r) {
    pieces.push_back(unpack_piece(all[r], all_maps[r]));
    names.push_back("rank " + std::to_string(r));
  }
  return merge_pieces(pieces, all_maps, names);
}

}  // namespace

LocalPart local_part(const HexMesh& mesh, const std::vector<int32_t>& hex_part,
                     Communicator& comm) {
  if (comm.ranks() == 1) return whole_mesh(mesh);
  return build_local_part(mesh, MeshAdjacency::build(mesh), hex_part, comm.rank(), comm.ranks());
}

BoundaryModel local_model(const BoundaryModel& model, const LocalPart& lp) {
  BoundaryModel local = model;  // the geometry and settings as they are; the per-node arrays below
  local.kind.clear(), local.sa.clear(), local.sb.clear();
  for (int32_t n : lp.global_node) {
    local.kind.push_back(model.kind[n]);
    local.sa.push_back(model.sa[n]), local.sb.push_back(model.sb[n]);
  }
  return local;
}

QualitySummary global_summary(const HexMesh& local, const LocalPart& lp, double threshold,
                              Communicator& comm) {
  const std::vector<double> js = hex_scaled_jacobians(local);
  if (comm.ranks() == 1) return summarize(local, js, threshold);
  std::vector<int64_t> gids;
  std::vector<double> mine;
  for (int32_t h = 0; h < local.num_hexes(); ++h)
    if (lp.owned_hex[h]) gids.push_back(local.hex_gid[h]), mine.push_back(js[h]);
  BytePacker pack;
  pack_summary(pack, summarize(gids, count_of(lp.owned_node), mine, threshold));
  std::vector<QualitySummary> parts;
  for (const std::vector<char>& bytes : comm.gather(pack.bytes()))
    parts.push_back(unpack_summary(bytes, threshold));
  return comm.rank() == 0 ? combine(parts) : QualitySummary{};
}

void one_device_per_rank(BackendChoice& choice, Communicator& comm) {
  if (choice.kind != BackendKind::kOpenCl || !comm.distributed() || choice.device >= 0 ||
      std::getenv("HEXSMOOTH_DEVICE"))
    return;
  const int local_rank = comm.rank_on_machine();
  const size_t devices = list_devices().size();
  if (devices > 1) choice.device = int(size_t(local_rank) % devices);
}

void fail_if_asked(const Communicator& comm) {
  if (const char* fail = std::getenv("HEXSMOOTH_FAIL_RANK"))
    if (std::atoi(fail) == comm.rank())
      throw std::runtime_error("injected failure (HEXSMOOTH_FAIL_RANK)");
}

HexMesh finish_pieces(const HexMesh& mesh, LocalPart& lp, Communicator& comm,
                      const std::string& per_rank_base, bool merge) {
  if (per_rank_base.empty() && comm.ranks() == 1) return merge ? std::move(lp.mesh) : HexMesh{};
  NemesisMaps maps;
  const HexMesh piece = piece_of(mesh, lp, comm, maps);
  if (!per_rank_base.empty())  // renamed into place only once every rank has written its piece
    write_exodus_piece(piece_path(per_rank_base, comm.ranks(), comm.rank()), piece, maps,
                       [&](bool written) { return comm.all(written); });
  return merge ? merged_on_rank0(piece, maps, comm) : HexMesh{};
}

}  // namespace hexsmooth
