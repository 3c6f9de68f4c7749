// Per-rank Exodus pieces with Nemesis maps, written as the ranks of a distributed run write them
// (here all in one process), read back and merged into the mesh they came from.
#include <dirent.h>
#include <gtest/gtest.h>
#include <netcdf.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <functional>

#include "generate/hex_generator.hpp"
#include "io/mesh_io.hpp"
#include "io/mesh_pieces.hpp"
#include "parallel/local_part.hpp"
#include "parallel/rank_piece.hpp"
#include "test_support.hpp"
#include "util/errors.hpp"

namespace hexsmooth {
namespace {

constexpr int kRanks = 3;

struct Pieces {
  HexMesh whole;
  std::vector<HexMesh> pieces;
  std::vector<NemesisMaps> maps;
};

// The bracket at 12 cells cut into 3 grid blocks along x, one piece per block.
Pieces cut_bracket() {
  const Geometry g = load_geometry(std::string(HEXSMOOTH_SOURCE_DIR) + "/examples/bracket.json");
  const GridSize size = size_grid(g, 0, 12);
  Pieces p;
  p.whole = generate_hex_mesh(g, size).mesh;
  const MeshAdjacency adj = MeshAdjacency::build(p.whole);
  const auto part = partition_hexes_grid(p.whole, size.nx, size.ny, size.nz, kRanks, 1, 1);
  for (int r = 0; r < kRanks; ++r) {
    const LocalPart lp = build_local_part(p.whole, adj, part, r, kRanks);
    NemesisMaps maps;
    maps.rank = r, maps.ranks = kRanks;
    maps.global_nodes = p.whole.num_nodes(), maps.global_hexes = p.whole.num_hexes();
    p.pieces.push_back(rank_piece(p.whole, lp, lp.mesh, maps));
    p.maps.push_back(maps);
  }
  for (int r = 1; r < kRanks; ++r)  // each rank's share of the set sizes, summed as MPI would
    for (size_t s = 0; s < p.maps[0].node_set_sizes.size(); ++s)
      p.maps[0].node_set_sizes[s] += p.maps[r].node_set_sizes[s];
  for (int r = 1; r < kRanks; ++r) p.maps[r].node_set_sizes = p.maps[0].node_set_sizes;
  return p;
}

std::string write_all(const Pieces& p, const std::string& name) {
  const std::string base = test::fresh_dir("pieces_" + name) + "/" + name;
  for (int r = 0; r < kRanks; ++r)
    write_exodus_piece(piece_path(base, kRanks, r), p.pieces[r], p.maps[r]);
  return base;
}

void expect_same_mesh(const HexMesh& a, const HexMesh& b) {
  EXPECT_TRUE(test::same_bits(a.x, b.x) && test::same_bits(a.y, b.y) && test::same_bits(a.z, b.z));
  EXPECT_EQ(a.hex_nodes, b.hex_nodes);
  EXPECT_EQ(a.node_gid, b.node_gid);
  EXPECT_EQ(a.hex_gid, b.hex_gid);
  EXPECT_EQ(a.fixed, b.fixed);
  test::expect_same_sets(a.sets, b.sets);
}

TEST(Pieces, ReadBackAndMergedGiveTheWholeMesh) {
  const Pieces p = cut_bracket();
  const std::string base = write_all(p, "bracket_pieces.exo");
  const std::vector<std::string> paths = find_pieces(base);
  ASSERT_EQ(paths.size(), size_t(kRanks));
  EXPECT_EQ(paths[1], base + ".3.1");
  for (int r = 0; r < kRanks; ++r) {
    NemesisMaps maps;
    const HexMesh piece = read_exodus_piece(paths[r], maps);
    EXPECT_EQ(maps.ranks, kRanks);
    EXPECT_EQ(maps.global_hexes, p.whole.num_hexes());
    EXPECT_EQ(maps.neighbours, p.maps[r].neighbours);
    EXPECT_EQ(maps.shared, p.maps[r].shared);
    EXPECT_EQ(piece.num_hexes(), p.pieces[r].num_hexes());
  }
  // The middle block shares nodes with both others; the outer ones only with the middle.
  EXPECT_EQ(p.maps[1].neighbours, (std::vector<int>{0, 2}));
  EXPECT_EQ(p.maps[0].neighbours, (std::vector<int>{1}));
  expect_same_mesh(merge_pieces(paths), p.whole);
}

TEST(Pieces, MergeRefusesPiecesThatDisagree) {
  Pieces p = cut_bracket();
  // A shared node moved in one piece only.
  const int32_t shared = p.maps[1].shared[0][0];
  p.pieces[1].x[shared] += 1e-12;
  const std::string base = write_all(p, "moved_pieces.exo");
  EXPECT_THROW_MSG(merge_pieces(find_pieces(base)), InputError,
                   "other coordinates than in an earlier piece");
}

TEST(Pieces, MissingOrMixedPiecesAreNamed) {
  const Pieces p = cut_bracket();
  const std::string base = write_all(p, "missing_pieces.exo");
  std::remove((base + ".3.2").c_str());
  EXPECT_THROW_MSG(find_pieces(base), InputError, base + ".3.2: missing");
  std::ofstream(base + ".4.0") << "stale";
  EXPECT_THROW(find_pieces(base), InputError);  // two rank counts
  EXPECT_THROW(find_pieces(test::fresh_dir("no_pieces") + "/none.exo"), InputError);
  // Not a piece at all: a plain (serial) Exodus file.
  const std::string plain = ::testing::TempDir() + "plain.exo";
  write_mesh(plain, p.whole, {});
  NemesisMaps maps;
  EXPECT_THROW(read_exodus_piece(plain, maps), InputError);
}

// f must throw InputError whose message holds every one of parts.
void expect_input_error(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    for (const std::string& part : parts)
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
          << "no '" << part << "' in: " << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
  }
}

const std::vector<std::string> kNames{"piece0", "piece1", "piece2"};

// Pieces made in memory are merged as they are: entries that index nothing in their piece must be
// refused with the piece's name, not followed.
TEST(Pieces, MergeRefusesSetEntriesOutsideThePiece) {
  const Pieces good = cut_bracket();
  ASSERT_FALSE(good.pieces[1].sets.node_sets.empty());
  ASSERT_FALSE(good.pieces[1].sets.side_sets.empty());
  const int32_t nn = good.pieces[1].num_nodes(), nh = good.pieces[1].num_hexes();
  const auto merge = [&](const Pieces& p) {
    return [p] { merge_pieces(p.pieces, p.maps, kNames); };
  };
  Pieces p = good;
  NodeSet& ns = p.pieces[1].sets.node_sets[0];
  ns.nodes.push_back(nn + 100000);
  expect_input_error(
      merge(p), {"piece1", "node set '" + ns.name + "'", "is node " + std::to_string(nn + 100000)});
  p = good;
  p.pieces[1].sets.node_sets[0].nodes.push_back(-1);
  expect_input_error(merge(p), {"piece1", "is node -1"});
  p = good;
  SideSet& ss = p.pieces[1].sets.side_sets[0];
  ss.hexes.push_back(nh + 100000), ss.sides.push_back(1);
  expect_input_error(
      merge(p), {"piece1", "side set '" + ss.name + "'", "is hex " + std::to_string(nh + 100000)});
  p = good;
  for (SideSet& s : p.pieces[1].sets.side_sets)
    if (!s.sides.empty()) s.sides.back() = 9;
  expect_input_error(merge(p), {"piece1", "has side 9"});
}

TEST(Pieces, MergeRefusesCommunicationMapsOutsideThePieceOrTheRanks) {
  const Pieces good = cut_bracket();
  Pieces p = good;
  p.maps[1].shared[0][0] = p.pieces[1].num_nodes() + 100000;
  expect_input_error([&] { merge_pieces(p.pieces, p.maps, kNames); },
                     {"piece1", "communication map with rank 0", "node"});
  for (int rank : {-1, 3, 1, 1000000}) {
    p = good;
    p.maps[1].neighbours[0] = rank;
    SCOPED_TRACE(rank);
    expect_input_error([&] { merge_pieces(p.pieces, p.maps, kNames); },
                       {"piece1", "rank " + std::to_string(rank)});
  }
}

TEST(Pieces, ZeroPiecesAreRefused) {
  expect_input_error([] { merge_pieces({}, {}, {}); }, {"no pieces to merge"});
  const std::string base = test::fresh_dir("zero_pieces") + "/zero.exo";
  std::ofstream(base + ".0.0") << "no mesh";
  expect_input_error([&] { find_pieces(base); }, {base, "0 ranks"});
  const test::CommandResult r = test::run_cli("merge " + base + " -o " + base + "-merged.exo");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

int open_descriptors() {
  int n = 0;
  if (DIR* d = opendir("/proc/self/fd")) {
    while (readdir(d)) ++n;
    closedir(d);
  }
  return n;
}

// A rank count too long for an int is refused with a line, and the folder is closed on every path.
TEST(Pieces, FindPiecesRefusesHugeRankCountsAndClosesTheFolder) {
  const std::string base = test::fresh_dir("huge_rank_count") + "/huge.exo";
  std::ofstream(base + ".99999999999.0") << "stale";
  const int before = open_descriptors();
  for (int i = 0; i < 5; ++i) expect_input_error([&] { find_pieces(base); }, {base, "99999999999"});
  EXPECT_EQ(open_descriptors(), before);
  expect_input_error([&] { find_pieces(test::fresh_dir("no_pieces_fd") + "/none.exo"); },
                     {"no per-rank pieces"});
  EXPECT_EQ(open_descriptors(), before);
}

// Overwrites one int of a netCDF variable in place (a piece broken on purpose).
void poke_int(const std::string& path, const char* name, size_t index, int value) {
  int nc = -1, var = -1;
  ASSERT_EQ(nc_open(path.c_str(), NC_WRITE, &nc), NC_NOERR);
  ASSERT_EQ(nc_inq_varid(nc, name, &var), NC_NOERR);
  ASSERT_EQ(nc_put_var1_int(nc, var, &index, &value), NC_NOERR);
  nc_close(nc);
}

// A piece file whose communication map names a node the piece does not have.
TEST(Pieces, ReadPieceRefusesCommunicationMapNodesOutOfRange) {
  const Pieces p = cut_bracket();
  const std::string base = write_all(p, "cmap_pieces.exo");
  const std::string path = piece_path(base, kRanks, 1);
  ASSERT_NO_FATAL_FAILURE(poke_int(path, "n_comm_nids", 0, 999999));
  NemesisMaps maps;
  expect_input_error([&] { read_exodus_piece(path, maps); },
                     {path, "communication map 0", "entry 1", "node 999999"});
  expect_input_error([&] { merge_pieces(find_pieces(base)); }, {path, "node 999999"});
}

// The middle piece's two maps (with ranks 0 and 2) given the same id: the library would read the
// first map's nodes into the second's buffer.
TEST(Pieces, ReadPieceRefusesRepeatedCommunicationMapIds) {
  const Pieces p = cut_bracket();
  ASSERT_EQ(p.maps[1].neighbours, (std::vector<int>{0, 2}));
  const std::string base = write_all(p, "cmap_ids_pieces.exo");
  const std::string path = piece_path(base, kRanks, 1);
  ASSERT_NO_FATAL_FAILURE(poke_int(path, "n_comm_ids", 1, 0));
  NemesisMaps maps;
  expect_input_error([&] { read_exodus_piece(path, maps); },
                     {path, "communication map id 0 appears more than once"});
}

}  // namespace
}  // namespace hexsmooth
