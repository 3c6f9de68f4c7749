// Per-rank Exodus pieces with Nemesis maps, written as the ranks of a distributed run write them
// (here all in one process), read back and merged into the mesh they came from.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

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
  try {
    merge_pieces(find_pieces(base));
    FAIL() << "merged pieces that disagree";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("other coordinates than in an earlier piece"),
              std::string::npos)
        << e.what();
  }
}

TEST(Pieces, MissingOrMixedPiecesAreNamed) {
  const Pieces p = cut_bracket();
  const std::string base = write_all(p, "missing_pieces.exo");
  std::remove((base + ".3.2").c_str());
  try {
    find_pieces(base);
    FAIL() << "found pieces with one missing";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(base + ".3.2: missing"), std::string::npos) << e.what();
  }
  std::ofstream(base + ".4.0") << "stale";
  EXPECT_THROW(find_pieces(base), InputError);  // two rank counts
  EXPECT_THROW(find_pieces(test::fresh_dir("no_pieces") + "/none.exo"), InputError);
  // Not a piece at all: a plain (serial) Exodus file.
  const std::string plain = ::testing::TempDir() + "plain.exo";
  write_mesh(plain, p.whole, {});
  NemesisMaps maps;
  EXPECT_THROW(read_exodus_piece(plain, maps), InputError);
}

}  // namespace
}  // namespace hexsmooth
