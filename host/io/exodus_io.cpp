// Exodus II (libexodusii, Debian's Exodus 6.02): one element block of HEX8, named node sets and
// side sets, global ids as the node and element id maps (id = global id + 1), double coordinates. A
// node set named "fixed" carries the fixed flags.
#include <exodusII.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "io/mesh_io.hpp"
#include "util/errors.hpp"

namespace hexsmooth {
namespace {

constexpr int kNameLength = 80;

void check(int status, const std::string& path, const char* what) {
  if (status < 0)
    throw InputError(path + ": Exodus " + what + " failed (error " + std::to_string(status) + ")");
}

void put_names(int exo, ex_entity_type type, const std::vector<std::string>& names,
               const std::string& path) {
  if (names.empty()) return;
  std::vector<std::vector<char>> storage;
  std::vector<char*> ptrs;
  for (const std::string& n : names) {
    storage.emplace_back(kNameLength + 1, '\0');
    std::strncpy(storage.back().data(), n.c_str(), kNameLength);
    ptrs.push_back(storage.back().data());
  }
  check(ex_put_names(exo, type, ptrs.data()), path, "ex_put_names");
}

std::vector<std::string> get_names(int exo, ex_entity_type type, int count) {
  std::vector<std::vector<char>> storage(count, std::vector<char>(kNameLength + 1, '\0'));
  std::vector<char*> ptrs;
  for (auto& s : storage) ptrs.push_back(s.data());
  std::vector<std::string> out;
  if (count > 0 && ex_get_names(exo, type, ptrs.data()) >= 0)
    for (auto& s : storage) out.emplace_back(s.data());
  out.resize(count);
  return out;
}

}  // namespace

namespace {

// The Nemesis part of a piece: sizes of the whole mesh, internal and border nodes and hexes, and
// one node communication map per neighbouring rank (map id = that rank).
void put_nemesis(int exo, const std::string& path, const HexMesh& m, const NemesisMaps& nem) {
  char ftype[2] = {'p', 0};
  check(ex_put_init_info(exo, nem.ranks, 1, ftype), path, "ex_put_init_info");
  check(ex_put_init_global(exo, nem.global_nodes, nem.global_hexes, 1,
                           int64_t(m.sets.node_sets.size()) + 1, int64_t(m.sets.side_sets.size())),
        path, "ex_put_init_global");
  std::vector<int> block_ids{1}, block_counts{int(nem.global_hexes)};
  check(ex_put_eb_info_global(exo, block_ids.data(), block_counts.data()), path,
        "ex_put_eb_info_global");
  auto put_set_sizes = [&](const std::vector<int64_t>& sizes, bool node_sets) {
    if (sizes.empty()) return;
    std::vector<int> ids(sizes.size()), counts(sizes.begin(), sizes.end()), df(sizes.size(), 0);
    for (size_t i = 0; i < ids.size(); ++i) ids[i] = int(i + 1);
    check(node_sets ? ex_put_ns_param_global(exo, ids.data(), counts.data(), df.data())
                    : ex_put_ss_param_global(exo, ids.data(), counts.data(), df.data()),
          path, "global set sizes");
  };
  put_set_sizes(nem.node_set_sizes, true);
  put_set_sizes(nem.side_set_sizes, false);
  std::vector<uint8_t> border(m.num_nodes(), 0);
  for (const auto& list : nem.shared)
    for (int32_t n : list) border[n] = 1;
  std::vector<int> node_int, node_bor, node_ext, elem_int, elem_bor;
  for (int32_t n = 0; n < m.num_nodes(); ++n) (border[n] ? node_bor : node_int).push_back(n + 1);
  for (int32_t h = 0; h < m.num_hexes(); ++h) {
    bool on_border = false;
    for (int a = 0; a < 8; ++a) on_border |= border[m.hex_nodes[8 * size_t(h) + a]] != 0;
    (on_border ? elem_bor : elem_int).push_back(h + 1);
  }
  const int k = int(nem.neighbours.size());
  check(ex_put_loadbal_param(exo, int64_t(node_int.size()), int64_t(node_bor.size()), 0,
                             int64_t(elem_int.size()), int64_t(elem_bor.size()), k, 0, nem.rank),
        path, "ex_put_loadbal_param");
  std::vector<int> ids(nem.neighbours.begin(), nem.neighbours.end()), counts;
  for (const auto& list : nem.shared) counts.push_back(int(list.size()));
  check(ex_put_cmap_params(exo, ids.data(), counts.data(), nullptr, nullptr, nem.rank), path,
        "ex_put_cmap_params");
  for (int i = 0; i < k; ++i) {
    std::vector<int> nodes, procs(nem.shared[i].size(), nem.neighbours[i]);
    for (int32_t n : nem.shared[i]) nodes.push_back(n + 1);
    check(ex_put_node_cmap(exo, ids[i], nodes.data(), procs.data(), nem.rank), path,
          "ex_put_node_cmap");
  }
  check(
      ex_put_processor_node_maps(exo, node_int.data(), node_bor.data(), node_ext.data(), nem.rank),
      path, "ex_put_processor_node_maps");
  check(ex_put_processor_elem_maps(exo, elem_int.data(), elem_bor.data(), nem.rank), path,
        "ex_put_processor_elem_maps");
}

}  // namespace

void write_exodus(const std::string& path, const HexMesh& m, const NemesisMaps* nem) {
  // This writer uses Exodus's 32-bit integer API: refuse what would wrap rather than write it.
  int64_t largest = std::max<int64_t>(m.num_nodes(), m.num_hexes());
  for (const auto* ids : {&m.node_gid, &m.hex_gid})
    for (int64_t id : *ids) largest = std::max(largest, id + 1);
  if (nem) largest = std::max({largest, nem->global_nodes, nem->global_hexes});
  if (largest > INT32_MAX)
    throw InputError(path + ": ids or sizes up to " + std::to_string(largest) +
                     " do not fit Exodus's 32-bit integers as written here; write .vtu instead");
  int cpu_ws = sizeof(double), io_ws = sizeof(double);
  const int exo = ex_create(path.c_str(), EX_CLOBBER, &cpu_ws, &io_ws);
  if (exo < 0) throw InputError(path + ": cannot create the Exodus file");
  try {
    ex_set_max_name_length(exo, kNameLength);
    std::vector<NodeSet> node_sets = m.sets.node_sets;
    NodeSet fixed{"fixed", {}};
    for (int32_t n = 0; n < m.num_nodes(); ++n)
      if (m.fixed[n]) fixed.nodes.push_back(n);
    node_sets.push_back(fixed);
    check(ex_put_init(exo, "hexsmooth", 3, m.num_nodes(), m.num_hexes(), 1, int(node_sets.size()),
                      int(m.sets.side_sets.size())),
          path, "ex_put_init");
    check(ex_put_coord(exo, m.x.data(), m.y.data(), m.z.data()), path, "ex_put_coord");
    const char* coord_names[3] = {"x", "y", "z"};
    check(ex_put_coord_names(exo, const_cast<char**>(coord_names)), path, "ex_put_coord_names");
    check(ex_put_block(exo, EX_ELEM_BLOCK, 1, "HEX8", m.num_hexes(), 8, 0, 0, 0), path,
          "ex_put_block");
    std::vector<int> conn(m.hex_nodes.begin(), m.hex_nodes.end());
    for (int& c : conn) ++c;
    check(ex_put_conn(exo, EX_ELEM_BLOCK, 1, conn.data(), nullptr, nullptr), path, "ex_put_conn");
    put_names(exo, EX_ELEM_BLOCK, std::vector<std::string>{m.sets.block_name}, path);
    std::vector<int> ids(m.node_gid.size());
    for (size_t i = 0; i < ids.size(); ++i) ids[i] = int(m.node_gid[i] + 1);
    check(ex_put_id_map(exo, EX_NODE_MAP, ids.data()), path, "node id map");
    ids.resize(m.hex_gid.size());
    for (size_t i = 0; i < ids.size(); ++i) ids[i] = int(m.hex_gid[i] + 1);
    check(ex_put_id_map(exo, EX_ELEM_MAP, ids.data()), path, "element id map");
    std::vector<std::string> names;
    for (size_t s = 0; s < node_sets.size(); ++s) {
      std::vector<int> nodes(node_sets[s].nodes.begin(), node_sets[s].nodes.end());
      for (int& n : nodes) ++n;
      check(ex_put_set_param(exo, EX_NODE_SET, int(s + 1), int(nodes.size()), 0), path, "node set");
      if (!nodes.empty())
        check(ex_put_set(exo, EX_NODE_SET, int(s + 1), nodes.data(), nullptr), path, "node set");
      names.push_back(node_sets[s].name);
    }
    put_names(exo, EX_NODE_SET, names, path);
    names.clear();
    for (size_t s = 0; s < m.sets.side_sets.size(); ++s) {
      const SideSet& ss = m.sets.side_sets[s];
      std::vector<int> elems(ss.hexes.begin(), ss.hexes.end()),
          sides(ss.sides.begin(), ss.sides.end());
      for (int& e : elems) ++e;
      check(ex_put_set_param(exo, EX_SIDE_SET, int(s + 1), int(elems.size()), 0), path, "side set");
      if (!elems.empty())
        check(ex_put_set(exo, EX_SIDE_SET, int(s + 1), elems.data(), sides.data()), path,
              "side set");
      names.push_back(ss.name);
    }
    put_names(exo, EX_SIDE_SET, names, path);
    if (nem) put_nemesis(exo, path, m, *nem);
  } catch (...) {
    ex_close(exo);
    throw;
  }
  check(ex_close(exo), path, "ex_close");
}

namespace {

void get_nemesis(int exo, const std::string& path, NemesisMaps& nem) {
  char ftype[4] = {0};
  int in_file = 0;
  if (ex_get_init_info(exo, &nem.ranks, &in_file, ftype) < 0 || ftype[0] != 'p' || nem.ranks < 1)
    throw InputError(path + ": not a Nemesis piece of a distributed mesh (no parallel info)");
  int nn = 0, ne = 0, nb = 0, nns = 0, nss = 0;
  check(ex_get_init_global(exo, &nn, &ne, &nb, &nns, &nss), path, "ex_get_init_global");
  nem.global_nodes = nn, nem.global_hexes = ne;
  int ni = 0, nbor = 0, next = 0, ei = 0, eb = 0, ncmaps = 0, ecmaps = 0;
  check(ex_get_loadbal_param(exo, &ni, &nbor, &next, &ei, &eb, &ncmaps, &ecmaps, 0), path,
        "ex_get_loadbal_param");
  std::vector<int> ids(ncmaps), counts(ncmaps), eids(ecmaps), ecounts(ecmaps);
  if (ncmaps > 0)
    check(ex_get_cmap_params(exo, ids.data(), counts.data(), eids.data(), ecounts.data(), 0), path,
          "ex_get_cmap_params");
  for (int i = 0; i < ncmaps; ++i) {
    std::vector<int> nodes(counts[i]), procs(counts[i]);
    if (counts[i] > 0)
      check(ex_get_node_cmap(exo, ids[i], nodes.data(), procs.data(), 0), path, "ex_get_node_cmap");
    nem.neighbours.push_back(ids[i]);
    nem.shared.emplace_back();
    for (int n : nodes) nem.shared.back().push_back(n - 1);
  }
}

HexMesh read_exodus_file(const std::string& path, NemesisMaps* nem);

}  // namespace

HexMesh read_exodus(const std::string& path) { return read_exodus_file(path, nullptr); }

HexMesh read_exodus_piece(const std::string& path, NemesisMaps& maps) {
  return read_exodus_file(path, &maps);
}

namespace {

HexMesh read_exodus_file(const std::string& path, NemesisMaps* nem) {
  int cpu_ws = sizeof(double), io_ws = 0;
  float version = 0;
  const int exo = ex_open(path.c_str(), EX_READ, &cpu_ws, &io_ws, &version);
  if (exo < 0)
    throw InputError(path +
                     ": cannot open as an Exodus II file (missing, truncated or not Exodus)");
  HexMesh m;
  try {
    ex_set_max_name_length(exo, kNameLength);
    char title[MAX_LINE_LENGTH + 1] = {0};
    int dim, nn, ne, nblocks, nns, nss;
    check(ex_get_init(exo, title, &dim, &nn, &ne, &nblocks, &nns, &nss), path, "ex_get_init");
    if (dim != 3)
      throw InputError(path + ": the mesh is " + std::to_string(dim) +
                       "-dimensional; hexsmooth needs 3");
    if (!nem && (nn <= 0 || ne <= 0))
      throw InputError(path + ": the file has no nodes or no elements");
    m.x.resize(nn), m.y.resize(nn), m.z.resize(nn);
    check(ex_get_coord(exo, m.x.data(), m.y.data(), m.z.data()), path, "ex_get_coord");
    for (int i = 0; i < nn; ++i)
      if (!std::isfinite(m.x[i]) || !std::isfinite(m.y[i]) || !std::isfinite(m.z[i]))
        throw InputError(path + ": node " + std::to_string(i) + " has a non-finite coordinate");
    std::vector<int> block_ids(nblocks);
    check(ex_get_ids(exo, EX_ELEM_BLOCK, block_ids.data()), path, "block ids");
    for (int b = 0; b < nblocks; ++b) {
      char type[MAX_STR_LENGTH + 1] = {0};
      int count, per, edges, faces, attrs;
      check(ex_get_block(exo, EX_ELEM_BLOCK, block_ids[b], type, &count, &per, &edges, &faces,
                         &attrs),
            path, "ex_get_block");
      if (b == 0) m.sets.block_name = get_names(exo, EX_ELEM_BLOCK, nblocks)[0];
      if (count == 0) continue;  // an empty block (a rank's piece can hold no hexes)
      if (per != 8 || std::strncmp(type, "HEX", 3) != 0)
        throw InputError(path + ": element block " + std::to_string(block_ids[b]) + " is " + type +
                         " with " + std::to_string(per) +
                         " nodes; only 8-node hexahedra are supported");
      std::vector<int> conn(size_t(count) * 8);
      if (count)
        check(ex_get_conn(exo, EX_ELEM_BLOCK, block_ids[b], conn.data(), nullptr, nullptr), path,
              "ex_get_conn");
      for (int c : conn) {
        if (c < 1 || c > nn)
          throw InputError(path + ": an element refers to node " + std::to_string(c) + " of " +
                           std::to_string(nn));
        m.hex_nodes.push_back(c - 1);
      }
    }
    std::vector<int> ids(nn);
    if (ex_get_id_map(exo, EX_NODE_MAP, ids.data()) >= 0)
      for (int i = 0; i < nn; ++i) m.node_gid.push_back(ids[i] - 1);
    ids.assign(ne, 0);
    if (ex_get_id_map(exo, EX_ELEM_MAP, ids.data()) >= 0)
      for (int i = 0; i < ne; ++i) m.hex_gid.push_back(ids[i] - 1);
    m.fixed.assign(nn, 0);
    if (nns > 0) {
      std::vector<int> set_ids(nns);
      check(ex_get_ids(exo, EX_NODE_SET, set_ids.data()), path, "node set ids");
      const std::vector<std::string> names = get_names(exo, EX_NODE_SET, nns);
      for (int s = 0; s < nns; ++s) {
        int count, df;
        check(ex_get_set_param(exo, EX_NODE_SET, set_ids[s], &count, &df), path, "node set");
        std::vector<int> nodes(count);
        if (count)
          check(ex_get_set(exo, EX_NODE_SET, set_ids[s], nodes.data(), nullptr), path, "node set");
        NodeSet set{names[s], {}};
        for (int n : nodes) set.nodes.push_back(n - 1);
        if (set.name == "fixed") {
          m.has_fixed_array = true;
          for (int32_t n : set.nodes) m.fixed[n] = 1;
        } else {
          m.sets.node_sets.push_back(std::move(set));
        }
      }
    }
    if (nss > 0) {
      std::vector<int> set_ids(nss);
      check(ex_get_ids(exo, EX_SIDE_SET, set_ids.data()), path, "side set ids");
      const std::vector<std::string> names = get_names(exo, EX_SIDE_SET, nss);
      for (int s = 0; s < nss; ++s) {
        int count, df;
        check(ex_get_set_param(exo, EX_SIDE_SET, set_ids[s], &count, &df), path, "side set");
        std::vector<int> elems(count), sides(count);
        if (count)
          check(ex_get_set(exo, EX_SIDE_SET, set_ids[s], elems.data(), sides.data()), path,
                "side set");
        SideSet set{names[s], {}, {}};
        for (int i = 0; i < count; ++i)
          set.hexes.push_back(elems[i] - 1), set.sides.push_back(uint8_t(sides[i]));
        m.sets.side_sets.push_back(std::move(set));
      }
    }
    if (nem) get_nemesis(exo, path, *nem);
  } catch (...) {
    ex_close(exo);
    throw;
  }
  ex_close(exo);
  try {
    ensure_global_ids(m);
  } catch (const std::runtime_error& e) {
    throw InputError(path + ": " + e.what());
  }
  return m;
}

}  // namespace

}  // namespace hexsmooth
