// Meshes of several element blocks: the Exodus reader keeps each block's id, name and hexes, the
// writers give them back (Exodus: one block each, the hexes grouped by block; VTK: a block_id cell
// array), `smooth` keeps blocks and sets and fixes the nodes two blocks share unless
// --move-interfaces, and per-rank pieces carry the blocks through a merge.
#include <gtest/gtest.h>
#include <netcdf.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <tuple>

#include "io/mesh_io.hpp"
#include "io/mesh_pieces.hpp"
#include "mesh/structured_grid.hpp"
#include "parallel/local_part.hpp"
#include "parallel/rank_piece.hpp"
#include "test_support.hpp"
#include "util/errors.hpp"

namespace hexsmooth {
namespace {

constexpr int kNx = 6, kNy = 5, kNz = 4;

// A tangled 6x5x4 grid split along x into three blocks (ids 10, 20, 30; two cell layers each)
// whose hexes are interleaved in storage (x varies fastest), with node sets and side sets that
// cross the blocks. The file's fixed flags are the boundary: they know nothing of the interfaces.
HexMesh three_block_grid() {
  HexMesh m = make_perturbed_grid(kNx, kNy, kNz, 0.3, 11);
  m.sets.blocks = {{10, "left"}, {20, "middle"}, {30, "right"}};
  m.sets.block_name = "left";
  const auto node = [](int i, int j, int k) {
    return int32_t((k * (kNy + 1) + j) * (kNx + 1) + i);
  };
  NodeSet x0{"x0", {}}, top{"top", {}};
  for (int k = 0; k <= kNz; ++k)
    for (int j = 0; j <= kNy; ++j) {
      x0.nodes.push_back(node(0, j, k));
      for (int i = 0; i <= kNx && k == kNz; ++i) top.nodes.push_back(node(i, j, k));
    }
  std::sort(x0.nodes.begin(), x0.nodes.end());
  SideSet bottom{"bottom", {}, {}}, x_max{"x_max", {}, {}};
  for (int32_t h = 0; h < m.num_hexes(); ++h) {
    const int i = h % kNx, k = h / (kNx * kNy);
    m.hex_block.push_back(i < 2 ? 0 : i < 4 ? 1 : 2);
    if (k == 0) bottom.hexes.push_back(h), bottom.sides.push_back(5);
    if (i == kNx - 1) x_max.hexes.push_back(h), x_max.sides.push_back(2);
  }
  m.sets.node_sets = {x0, top};
  m.sets.side_sets = {bottom, x_max};
  return m;
}

std::string three_block_file() {
  return std::string(HEXSMOOTH_DATA_DIR) + "/three-blocks-sets.exo";
}

// What a mesh says about each element and set, by global id, whatever the storage order.
struct ByGid {
  std::vector<std::pair<int64_t, std::string>> blocks;
  std::map<int64_t, std::pair<std::vector<int64_t>, int64_t>> hexes;  // gid: node gids, block id
  std::vector<std::pair<std::string, std::vector<int64_t>>> node_sets;
  std::vector<std::pair<std::string, std::set<std::pair<int64_t, int>>>> side_sets;
};

ByGid by_gid(const HexMesh& m) {
  ByGid b;
  const std::vector<ElementBlock> blocks = element_blocks(m);
  for (const ElementBlock& e : blocks) b.blocks.push_back({e.id, e.name});
  for (int32_t h = 0; h < m.num_hexes(); ++h) {
    auto& [nodes, block] = b.hexes[m.hex_gid[h]];
    for (int a = 0; a < 8; ++a) nodes.push_back(m.node_gid[m.hex_nodes[8 * size_t(h) + a]]);
    block = blocks[block_of(m, h)].id;
  }
  for (const NodeSet& s : m.sets.node_sets) {
    std::vector<int64_t> gids;
    for (int32_t n : s.nodes) gids.push_back(m.node_gid[n]);
    std::sort(gids.begin(), gids.end());
    b.node_sets.push_back({s.name, gids});
  }
  for (const SideSet& s : m.sets.side_sets) {
    std::set<std::pair<int64_t, int>> sides;
    for (size_t i = 0; i < s.hexes.size(); ++i) sides.insert({m.hex_gid[s.hexes[i]], s.sides[i]});
    b.side_sets.push_back({s.name, sides});
  }
  return b;
}

void expect_same_blocks_elements_and_sets(const HexMesh& a, const HexMesh& b) {
  const ByGid x = by_gid(a), y = by_gid(b);
  EXPECT_EQ(x.blocks, y.blocks);
  EXPECT_EQ(x.hexes, y.hexes);
  EXPECT_EQ(x.node_sets, y.node_sets);
  EXPECT_EQ(x.side_sets, y.side_sets);
}

// The coordinates of each node, by global id.
std::map<int64_t, std::array<double, 3>> coordinates(const HexMesh& m) {
  std::map<int64_t, std::array<double, 3>> c;
  for (int32_t n = 0; n < m.num_nodes(); ++n) c[m.node_gid[n]] = {m.x[n], m.y[n], m.z[n]};
  return c;
}

std::string python(const std::string& script) {
  FILE* p = popen(("/usr/bin/python3 -c \"" + script + "\" 2>&1").c_str(), "r");
  if (!p) return "popen failed";
  std::string out;
  char buf[512];
  while (fgets(buf, sizeof buf, p)) out += buf;
  pclose(p);
  return out;
}

// hexsmooth smooth IN -o OUT with the reference backend; the run's output.
test::CommandResult smooth(const std::string& in, const std::string& out,
                           const std::string& extra = "") {
  return test::run_cli("smooth -q --backend reference " + in + " -o " + out + " " + extra);
}

TEST(Blocks, ReadsAutomeshThreeBlocks) {
  const HexMesh m = read_mesh(std::string(HEXSMOOTH_DATA_DIR) + "/hex8-three-blocks.exo");
  ASSERT_EQ(m.num_hexes(), 12);
  ASSERT_EQ(m.sets.blocks.size(), 3u);
  for (int b = 0; b < 3; ++b) {
    EXPECT_EQ(m.sets.blocks[b].id, b + 1);
    EXPECT_EQ(m.sets.blocks[b].name, "block" + std::to_string(b + 1));
  }
  const std::vector<int32_t> expected{0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2};
  EXPECT_EQ(m.hex_block, expected);
  // Interface nodes, counted the slow way: nodes whose hexes are in more than one block.
  std::vector<std::set<int32_t>> blocks_at(m.num_nodes());
  for (int32_t h = 0; h < m.num_hexes(); ++h)
    for (int a = 0; a < 8; ++a) blocks_at[m.hex_nodes[8 * h + a]].insert(m.hex_block[h]);
  const std::vector<uint8_t> interface = block_interface_nodes(m);
  int count = 0;
  for (int32_t n = 0; n < m.num_nodes(); ++n) {
    EXPECT_EQ(interface[n], blocks_at[n].size() > 1 ? 1 : 0) << "node " << n;
    count += interface[n];
  }
  EXPECT_EQ(count, 20);
}

// The file the MPI test smooths is the split grid above (HEXSMOOTH_WRITE_TEST_DATA=1 writes it).
TEST(Blocks, DataFileIsTheSplitGrid) {
  const HexMesh m = three_block_grid();
  if (std::getenv("HEXSMOOTH_WRITE_TEST_DATA")) write_mesh(three_block_file(), m, {});
  const HexMesh r = read_mesh(three_block_file());
  expect_same_blocks_elements_and_sets(m, r);
  EXPECT_TRUE(test::same_bits(m.x, r.x) && test::same_bits(m.y, r.y) && test::same_bits(m.z, r.z));
  EXPECT_EQ(m.fixed, r.fixed);
}

TEST(Blocks, ExodusGroupsHexesByBlockAndKeepsIdsNamesAndSets) {
  const HexMesh m = three_block_grid();
  const std::string path = ::testing::TempDir() + "three_blocks_round_trip.exo";
  write_mesh(path, m, {});
  const HexMesh r = read_mesh(path);
  EXPECT_TRUE(std::is_sorted(r.hex_block.begin(), r.hex_block.end()));
  EXPECT_NE(r.hex_gid, m.hex_gid);  // regrouped: the element id map followed the hexes
  expect_same_blocks_elements_and_sets(m, r);
  EXPECT_TRUE(test::same_bits(m.x, r.x) && test::same_bits(m.y, r.y) && test::same_bits(m.z, r.z));
  // Written again as read, it is the same file.
  const std::string again = ::testing::TempDir() + "three_blocks_again.exo";
  write_mesh(again, r, {});
  EXPECT_EQ(test::slurp(path), test::slurp(again));
}

TEST(Blocks, SmoothWritesThreeBlocksWithTheSameElementsAndSets) {
  const std::string dir = test::fresh_dir("blocks_smooth");
  for (const std::string& in :
       {three_block_file(), std::string(HEXSMOOTH_DATA_DIR) + "/hex8-three-blocks.exo"}) {
    const std::string out = dir + "/out.exo";
    const test::CommandResult r = smooth(in, out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const HexMesh a = read_mesh(in), b = read_mesh(out);
    ASSERT_EQ(b.sets.blocks.size(), 3u);
    expect_same_blocks_elements_and_sets(a, b);
    // As an independent reader sees it: three element blocks connect1..3, their ids and names.
    std::string ids, names, counts;
    for (const ElementBlock& e : a.sets.blocks)
      ids += std::to_string(e.id) + " ", names += e.name + " ";
    for (int b_ = 0; b_ < 3; ++b_)
      counts += std::to_string(std::count(a.hex_block.begin(), a.hex_block.end(), b_)) + " ";
    EXPECT_EQ(python("import netCDF4; d = netCDF4.Dataset('" + out +
                     "'); print(d.dimensions['num_el_blk'].size, *[d['connect%d' % i].shape[0] "
                     "for i in (1, 2, 3)]); print(*d['eb_prop1'][:]); "
                     "print(*netCDF4.chartostring(d['eb_names'][:]))"),
              "3 " + counts.substr(0, counts.size() - 1) + "\n" + ids.substr(0, ids.size() - 1) +
                  "\n" + names.substr(0, names.size() - 1) + "\n");
    EXPECT_EQ(python("import meshio; m = meshio.read('" + out +
                     "'); print(*[(c.type, len(c.data)) for c in m.cells])"),
              "('hexahedron', " +
                  std::to_string(std::count(a.hex_block.begin(), a.hex_block.end(), 0)) +
                  ") ('hexahedron', " +
                  std::to_string(std::count(a.hex_block.begin(), a.hex_block.end(), 1)) +
                  ") ('hexahedron', " +
                  std::to_string(std::count(a.hex_block.begin(), a.hex_block.end(), 2)) + ")\n");
  }
}

TEST(Blocks, InterfaceNodesStayFixedUnlessAsked) {
  const std::string dir = test::fresh_dir("blocks_interfaces");
  const HexMesh in = read_mesh(three_block_file());
  const std::vector<uint8_t> interface = block_interface_nodes(in);
  int64_t interior_interface = 0, count = 0;
  for (int32_t n = 0; n < in.num_nodes(); ++n)
    count += interface[n], interior_interface += interface[n] && !in.fixed[n];
  EXPECT_EQ(count, 2 * (kNy + 1) * (kNz + 1));  // the planes x = 2 and x = 4
  ASSERT_GT(interior_interface, 0);
  const auto before = coordinates(in);
  // Interface nodes and other nodes that moved, by global id.
  const auto moved = [&](const HexMesh& out) {
    const auto after = coordinates(out);
    std::pair<int64_t, int64_t> m{0, 0};
    for (int32_t n = 0; n < in.num_nodes(); ++n) {
      const auto& p = before.at(in.node_gid[n]);
      const bool same = std::memcmp(p.data(), after.at(in.node_gid[n]).data(), sizeof p) == 0;
      (interface[n] ? m.first : m.second) += !same;
    }
    return m;
  };
  const test::CommandResult fixed = smooth(three_block_file(), dir + "/fixed.exo");
  ASSERT_EQ(fixed.exit_code, 0) << fixed.output;
  EXPECT_NE(fixed.output.find(", " + std::to_string(count) + " block interface nodes fixed)"),
            std::string::npos)
      << fixed.output;
  const HexMesh a = read_mesh(dir + "/fixed.exo");
  EXPECT_EQ(moved(a).first, 0);
  EXPECT_GT(moved(a).second, 0);
  const std::vector<uint8_t> written = block_interface_nodes(a);
  for (int32_t n = 0; n < a.num_nodes(); ++n)  // the written fixed set holds them
    if (written[n]) {
      EXPECT_EQ(a.fixed[n], 1) << "node " << n;
    }

  const test::CommandResult free =
      smooth(three_block_file(), dir + "/free.exo", "--move-interfaces");
  ASSERT_EQ(free.exit_code, 0) << free.output;
  EXPECT_NE(free.output.find(std::to_string(count) + " block interface nodes free to move"),
            std::string::npos)
      << free.output;
  EXPECT_GT(moved(read_mesh(dir + "/free.exo")).first, 0);
  // A second smooth of the fixed run's output keeps them where they are, as it does every node.
  const test::CommandResult again = smooth(dir + "/fixed.exo", dir + "/again.exo");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const HexMesh b = read_mesh(dir + "/again.exo");
  for (int32_t n = 0; n < b.num_nodes(); ++n)
    if (interface[n]) {
      EXPECT_EQ(std::memcmp(&a.x[n], &b.x[n], sizeof(double)), 0);
    }
}

TEST(Blocks, VtkBlockIdArrayOnlyForSeveralBlocks) {
  const std::string dir = test::fresh_dir("blocks_vtk");
  const HexMesh one = make_perturbed_grid(3, 2, 2, 0.2, 5), three = three_block_grid();
  for (const std::string ext : {".vtu", ".vtk"}) {
    write_mesh(dir + "/one" + ext, one, {});
    EXPECT_EQ(test::slurp(dir + "/one" + ext).find("block_id"), std::string::npos) << ext;
    write_mesh(dir + "/three" + ext, three, {});
    const std::string text = test::slurp(dir + "/three" + ext);
    EXPECT_NE(text.find(ext == ".vtu" ? "Name=\"block_id\"" : "SCALARS block_id long 1"),
              std::string::npos);
    EXPECT_NE(text.find(ext == ".vtu" ? "10 10 20 20 30 30 10 10" : "10\n10\n20\n20\n30\n30\n10\n"),
              std::string::npos);                       // x varies fastest
    const HexMesh r = read_mesh(dir + "/three" + ext);  // still a mesh we read
    EXPECT_EQ(r.num_hexes(), three.num_hexes());
  }
  // A single-block smooth's .vtu has no block array either.
  const test::CommandResult r = smooth(test::mesquite("hex_5_tangled.vtk"), dir + "/s.vtu");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(test::slurp(dir + "/s.vtu").find("block_id"), std::string::npos);
  EXPECT_EQ(r.output.find("interface"), std::string::npos) << r.output;
}

// Pieces cut across the blocks (grid slabs along y), written as --per-rank writes them, carry the
// blocks; merged, they give the whole mesh's file byte for byte.
TEST(Blocks, PiecesCarryTheBlocksThroughAMerge) {
  constexpr int kRanks = 3;
  const HexMesh whole = three_block_grid();
  const MeshAdjacency adj = MeshAdjacency::build(whole);
  const auto part = partition_hexes_grid(whole, kNx, kNy, kNz, 1, kRanks, 1);
  std::vector<HexMesh> pieces;
  std::vector<NemesisMaps> maps(kRanks);
  for (int r = 0; r < kRanks; ++r) {
    const LocalPart lp = build_local_part(whole, adj, part, r, kRanks);
    maps[r].rank = r, maps[r].ranks = kRanks;
    maps[r].global_nodes = whole.num_nodes(), maps[r].global_hexes = whole.num_hexes();
    pieces.push_back(rank_piece(whole, lp, lp.mesh, maps[r]));
    EXPECT_EQ(pieces.back().sets.blocks.size(), 3u);
  }
  std::vector<int64_t> sizes(3, 0);  // summed over the ranks, as MPI does
  for (const NemesisMaps& m : maps)
    for (size_t b = 0; b < 3; ++b) sizes[b] += m.block_sizes[b];
  EXPECT_EQ(sizes, (std::vector<int64_t>{40, 40, 40}));
  const std::string base = test::fresh_dir("blocks_pieces") + "/p.exo";
  for (int r = 0; r < kRanks; ++r) {
    maps[r].block_sizes = sizes;
    write_exodus_piece(piece_path(base, kRanks, r), pieces[r], maps[r]);
  }
  // Every piece names all three blocks and their global sizes (Nemesis global block info).
  int nc = -1, var = -1;
  ASSERT_EQ(nc_open(piece_path(base, kRanks, 1).c_str(), NC_NOWRITE, &nc), NC_NOERR);
  int ids[3] = {0}, counts[3] = {0};
  EXPECT_EQ(nc_inq_varid(nc, "el_blk_ids_global", &var), NC_NOERR);
  EXPECT_EQ(nc_get_var_int(nc, var, ids), NC_NOERR);
  EXPECT_EQ(nc_inq_varid(nc, "el_blk_cnt_global", &var), NC_NOERR);
  EXPECT_EQ(nc_get_var_int(nc, var, counts), NC_NOERR);
  nc_close(nc);
  EXPECT_EQ(std::vector<int>(ids, ids + 3), (std::vector<int>{10, 20, 30}));
  EXPECT_EQ(std::vector<int>(counts, counts + 3), (std::vector<int>{40, 40, 40}));

  const HexMesh merged = merge_pieces(find_pieces(base));
  expect_same_blocks_elements_and_sets(whole, merged);
  const HexMesh in_memory = merge_pieces(pieces, maps, {"rank 0", "rank 1", "rank 2"});
  expect_same_blocks_elements_and_sets(whole, in_memory);
  const std::string dir = test::fresh_dir("blocks_merged");
  write_mesh(dir + "/whole.exo", whole, {});
  write_mesh(dir + "/merged.exo", merged, {});
  EXPECT_EQ(test::slurp(dir + "/whole.exo"), test::slurp(dir + "/merged.exo"));

  // Pieces that disagree on a block's name are refused, naming the piece.
  pieces[2].sets.blocks[1].name = "other";
  try {
    merge_pieces(pieces, maps, {"rank 0", "rank 1", "rank 2"});
    ADD_FAILURE() << "merged pieces that name block 20 differently";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rank 2: element block 20 is named 'other'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hexsmooth
