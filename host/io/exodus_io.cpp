// Exodus II (libexodusii, Debian's Exodus 6.02): element blocks of HEX8 with their ids and names
// (the hexes grouped by block), named node sets and side sets, global ids as the node and element
// id maps (id = global id + 1), double coordinates. A node set named "fixed" carries the fixed
// flags. The reader takes any number of blocks of 8-node hexahedra (HEX8, hex8, HEXAHEDRON, ...)
// and checks every count, id and index the file gives before using it; anything wrong is an
// InputError naming the file and the entry.
#include <exodusII.h>
#include <netcdf.h>
#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <stdexcept>

#include "io/mesh_io.hpp"
#include "io/netcdf_header.hpp"
#include "util/errors.hpp"
#include "util/input_file.hpp"

namespace hexsmooth {
namespace {

constexpr int kNameLength = 80;

void check(int status, const std::string& path, const char* what) {
  if (status >= 0) return;
  // exerrval holds the netCDF (negative) or Exodus (positive) error the call ended with.
  const std::string why =
      exerrval < 0 ? nc_strerror(exerrval) : "error " + std::to_string(exerrval);
  throw InputError(path + ": Exodus " + what + " failed (" + why + ")");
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

// The name of one block or set, "" when the file gives none.
std::string entity_name(int exo, ex_entity_type type, int64_t id) {
  char name[kNameLength + 1] = {0};
  if (ex_get_name(exo, type, id, name) < 0) return "";
  return name;
}

// How the hexes go into the file: grouped by block (Exodus numbers elements block after block),
// in storage order within each block. order[i] is the hex written i-th, first[b] the position of
// block b's first hex (first.back(): the hex count). A mesh read from a file is grouped already,
// so its order is its storage order.
struct FileOrder {
  std::vector<int32_t> order, position;  // position[h]: where hex h is written
  std::vector<int64_t> first;
};

FileOrder file_order(const HexMesh& m) {
  check_blocks(m);
  const size_t blocks = element_blocks(m).size();
  FileOrder f;
  f.order.resize(size_t(m.num_hexes()));
  std::iota(f.order.begin(), f.order.end(), 0);
  std::stable_sort(f.order.begin(), f.order.end(),
                   [&](int32_t a, int32_t b) { return block_of(m, a) < block_of(m, b); });
  f.position.resize(f.order.size());
  for (size_t i = 0; i < f.order.size(); ++i) f.position[f.order[i]] = int32_t(i);
  f.first.assign(blocks + 1, 0);
  for (int32_t h = 0; h < m.num_hexes(); ++h) ++f.first[size_t(block_of(m, h)) + 1];
  std::partial_sum(f.first.begin(), f.first.end(), f.first.begin());
  return f;
}

}  // namespace

namespace {

// The Nemesis part of a piece: sizes of the whole mesh, internal and border nodes and hexes, and
// one node communication map per neighbouring rank (map id = that rank).
void put_nemesis(int exo, const std::string& path, const HexMesh& m, const FileOrder& f,
                 const NemesisMaps& nem) {
  const std::vector<ElementBlock> blocks = element_blocks(m);
  if (blocks.size() > 1 && nem.block_sizes.size() != blocks.size())
    throw std::invalid_argument("Nemesis maps give " + std::to_string(nem.block_sizes.size()) +
                                " global block sizes for " + std::to_string(blocks.size()) +
                                " blocks");
  char ftype[2] = {'p', 0};
  check(ex_put_init_info(exo, nem.ranks, 1, ftype), path, "ex_put_init_info");
  check(ex_put_init_global(exo, nem.global_nodes, nem.global_hexes, int64_t(blocks.size()),
                           int64_t(m.sets.node_sets.size()) + 1, int64_t(m.sets.side_sets.size())),
        path, "ex_put_init_global");
  std::vector<int> block_ids, block_counts;
  for (size_t b = 0; b < blocks.size(); ++b) {
    block_ids.push_back(int(blocks[b].id));
    block_counts.push_back(int(blocks.size() > 1 ? nem.block_sizes[b] : nem.global_hexes));
  }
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
  for (int32_t i = 0; i < m.num_hexes(); ++i) {  // in file order: element i + 1
    bool on_border = false;
    for (int a = 0; a < 8; ++a) on_border |= border[m.hex_nodes[8 * size_t(f.order[i]) + a]] != 0;
    (on_border ? elem_bor : elem_int).push_back(i + 1);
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

// Room after the netCDF header for the definitions of `entities` blocks and sets to come, made
// once the first variables exist. Exodus defines each block, set and map in a define mode of its
// own, and a header that outgrows its room moves every variable after it, written or not: the
// default part at 840k hexes wrote its 56 MB some 20 times over (1.2 s). A set's definitions take
// some 250 bytes: 1 KB each, for 8 more (maps, Nemesis) too. Where netCDF refuses, the file
// holds the same, only written more slowly.
void reserve_header_room(int exo, size_t entities) {
  if (nc_redef(exo) == NC_NOERR) nc__enddef(exo, 1024 * (entities + 8), 4, 0, 4);
}

}  // namespace

void write_exodus(const std::string& path, const HexMesh& m, const NemesisMaps* nem) {
  // This writer uses Exodus's 32-bit integer API: refuse what would wrap rather than write it.
  int64_t largest = std::max<int64_t>(m.num_nodes(), m.num_hexes());
  for (const auto* ids : {&m.node_gid, &m.hex_gid})
    for (int64_t id : *ids) largest = std::max(largest, id + 1);
  for (const ElementBlock& b : m.sets.blocks) largest = std::max(largest, b.id);
  const FileOrder f = file_order(m);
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
    for (const NodeField& field : m.node_fields) {
      NodeSet set{field.name, {}};
      for (int32_t n = 0; n < m.num_nodes(); ++n)
        if (field.values[n]) set.nodes.push_back(n);
      node_sets.push_back(std::move(set));
    }
    const std::vector<ElementBlock> blocks = element_blocks(m);
    check(ex_put_init(exo, "hexsmooth", 3, m.num_nodes(), m.num_hexes(), int(blocks.size()),
                      int(node_sets.size()), int(m.sets.side_sets.size())),
          path, "ex_put_init");
    reserve_header_room(exo, blocks.size() + node_sets.size() + m.sets.side_sets.size());
    check(ex_put_coord(exo, m.x.data(), m.y.data(), m.z.data()), path, "ex_put_coord");
    const char* coord_names[3] = {"x", "y", "z"};
    check(ex_put_coord_names(exo, const_cast<char**>(coord_names)), path, "ex_put_coord_names");
    std::vector<std::string> names;
    for (size_t b = 0; b < blocks.size(); ++b) {
      const int64_t count = f.first[b + 1] - f.first[b];
      check(ex_put_block(exo, EX_ELEM_BLOCK, blocks[b].id, "HEX8", count, 8, 0, 0, 0), path,
            "ex_put_block");
      std::vector<int> conn;
      conn.reserve(8 * size_t(count));
      for (int64_t i = f.first[b]; i < f.first[b + 1]; ++i)
        for (int a = 0; a < 8; ++a) conn.push_back(m.hex_nodes[8 * size_t(f.order[i]) + a] + 1);
      check(ex_put_conn(exo, EX_ELEM_BLOCK, blocks[b].id, conn.data(), nullptr, nullptr), path,
            "ex_put_conn");
      names.push_back(blocks[b].name);
    }
    put_names(exo, EX_ELEM_BLOCK, names, path);
    std::vector<int> ids(m.node_gid.size());
    for (size_t i = 0; i < ids.size(); ++i) ids[i] = int(m.node_gid[i] + 1);
    check(ex_put_id_map(exo, EX_NODE_MAP, ids.data()), path, "node id map");
    ids.resize(m.hex_gid.size());
    for (size_t i = 0; i < ids.size(); ++i) ids[i] = int(m.hex_gid[f.order[i]] + 1);
    check(ex_put_id_map(exo, EX_ELEM_MAP, ids.data()), path, "element id map");
    names.clear();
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
      std::vector<int> elems, sides(ss.sides.begin(), ss.sides.end());
      for (int32_t h : ss.hexes) elems.push_back(f.position[h] + 1);
      check(ex_put_set_param(exo, EX_SIDE_SET, int(s + 1), int(elems.size()), 0), path, "side set");
      if (!elems.empty())
        check(ex_put_set(exo, EX_SIDE_SET, int(s + 1), elems.data(), sides.data()), path,
              "side set");
      names.push_back(ss.name);
    }
    put_names(exo, EX_SIDE_SET, names, path);
    if (nem) put_nemesis(exo, path, m, f, *nem);
  } catch (...) {
    ex_close(exo);
    throw;
  }
  check(ex_close(exo), path, "ex_close");
}

namespace {

// ---- Reading. Every count, id and index the file gives is checked before it is used: counts
// against what the file's size can hold (nothing is allocated beyond it), indices against the
// entities they name. Counts are read through Exodus's 64-bit API so none wraps on the way. ----

// Exodus's own messages would be extra lines on stderr (and EX_ABORT would exit with its own
// code); the InputErrors below say what is wrong in one line instead.
void quiet_exodus_library() { ex_opts(0); }

// The file as read: its path and size in messages, and the largest count it can hold.
struct Source {
  int exo;
  std::string path;
  uint64_t bytes;
  int64_t max_count;  // see count_limit

  // n, a count the file gives for `unit`s of `what`, checked against what the file can hold.
  size_t count(int64_t n, const std::string& what, const char* unit) const {
    if (n < 0)
      throw InputError(path + ": " + what + " has a negative number of " + unit + " (" +
                       std::to_string(n) + ")");
    if (n > max_count)
      throw InputError(path + ": " + what + " holds " + std::to_string(n) + " " + unit +
                       ", more than a file of " + std::to_string(bytes) + " bytes can hold");
    return size_t(n);
  }
  [[noreturn]] void fail(const std::string& what) const { throw InputError(path + ": " + what); }
};

// No node, element, block or set entry takes less than a byte of the file (a 4-byte int at least,
// unless a netCDF-4 file compresses it; one that holds more than an entry per byte is refused
// too, as the project's inputs rule says). Local indices are int32.
int64_t count_limit(uint64_t bytes) { return int64_t(std::min<uint64_t>(bytes, INT32_MAX)); }

// netCDF reads the bytes missing from a cut classic file as zeros, without an error: a truncated
// file would pass as a mesh of zeros (and a "fixed" set of node 0). netCDF-c writes a file out to
// its full length even without fill, so a file shorter than its header implies
// (check_netcdf_header) was cut.
void refuse_truncated(const Source& in, uint64_t need) {
  if (need > in.bytes)
    in.fail("truncated: its data runs past the end of the file (the netCDF header and data need " +
            (need == UINT64_MAX ? std::string("more bytes than a file can have")
                                : "at least " + std::to_string(need) + " bytes") +
            "; the file has " + std::to_string(in.bytes) + ")");
}

// Exodus 6.02 reads some variables whole (nc_get_var) into a buffer sized by the count it got
// from a dimension: a variable with other dimensions would write past the buffer (coordinates
// twice too long) or leave part of it unread (zeros). So a variable about to be read must hold
// exactly the values the counts say. An absent one is left to Exodus (an error, or a default map).
void refuse_other_length(const Source& in, const std::string& var, uint64_t expected) {
  int id = -1, rank = 0, dims[NC_MAX_VAR_DIMS] = {0};
  if (nc_inq_varid(in.exo, var.c_str(), &id) != NC_NOERR) return;
  nc_inq_varndims(in.exo, id, &rank);
  nc_inq_vardimid(in.exo, id, dims);
  uint64_t values = 1;
  bool overflow = false;
  for (int r = 0; r < rank; ++r) {
    size_t len = 0;
    nc_inq_dimlen(in.exo, dims[r], &len);
    overflow |= __builtin_mul_overflow(values, uint64_t(len), &values);
  }
  if (overflow || values != expected)
    in.fail("netCDF variable " + var + " holds " +
            (overflow ? "too many" : std::to_string(values)) + " values where the counts say " +
            std::to_string(expected));
}

// Whether a value appears more than once in ids; if so, repeated is one such value.
bool has_repeats(std::vector<int64_t> ids, int64_t& repeated) {
  std::sort(ids.begin(), ids.end());
  const auto dup = std::adjacent_find(ids.begin(), ids.end());
  if (dup != ids.end()) repeated = *dup;
  return dup != ids.end();
}

// Exodus finds blocks, sets and maps by id: each id must appear once.
void refuse_duplicate_ids(const Source& in, const std::vector<int64_t>& ids, const char* what) {
  int64_t id = 0;
  if (has_repeats(ids, id))
    in.fail(std::string(what) + " id " + std::to_string(id) + " appears more than once");
}

// The ids of the n blocks or sets of one kind.
std::vector<int64_t> entity_ids(const Source& in, ex_entity_type type, int64_t n,
                                const char* what) {
  std::vector<int64_t> ids(static_cast<size_t>(n), 0);
  refuse_other_length(in,
                      type == EX_ELEM_BLOCK ? "eb_prop1"
                      : type == EX_NODE_SET ? "ns_prop1"
                                            : "ss_prop1",
                      ids.size());
  if (n > 0) check(ex_get_ids(in.exo, type, ids.data()), in.path, what);
  refuse_duplicate_ids(in, ids, what);
  return ids;
}

std::string upper(std::string s) {
  for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  while (!s.empty() && s.back() == ' ') s.pop_back();  // Fortran writers pad with blanks
  return s;
}

// The names Exodus writers give an 8-node hexahedron (Cubit, SEACAS/IOSS, meshio, automesh).
bool is_hex8(const std::string& type, int64_t nodes_per_element) {
  const std::string t = upper(type);
  return nodes_per_element == 8 &&
         (t == "HEX" || t == "HEX8" || t == "HEXAHEDRON" || t == "HEXAHEDRON8");
}

void read_coordinates(const Source& in, int64_t nn, HexMesh& m) {
  m.x.resize(size_t(nn)), m.y.resize(size_t(nn)), m.z.resize(size_t(nn));
  for (const char* var : {"coordx", "coordy", "coordz"}) refuse_other_length(in, var, m.x.size());
  refuse_other_length(in, "coord", 3 * m.x.size());  // the older layout, all three in one
  check(ex_get_coord(in.exo, m.x.data(), m.y.data(), m.z.data()), in.path, "ex_get_coord");
  for (int64_t i = 0; i < nn; ++i)
    for (const auto& [axis, value] : {std::pair{"x", m.x[i]}, {"y", m.y[i]}, {"z", m.z[i]}})
      if (!std::isfinite(value))
        in.fail("node " + std::to_string(i + 1) + " has a non-finite " + axis + " coordinate (" +
                std::to_string(value) + ")");
}

// One element block's size, checked: 8-node hexahedra, no more than the file can hold.
struct Block {
  int64_t id;
  size_t count, index;  // index: the block's position, from 0 (its variables are connect<index+1>)
};

// Exodus 6.02's ex_get_block copies the element type attribute whole into a buffer of
// MAX_STR_LENGTH + 1 chars, so a longer one (the attribute of connectivity variable connect<i>,
// i counting blocks from 1) is refused before the call.
void refuse_long_element_type(const Source& in, size_t index, const std::string& block) {
  const std::string var = "connect" + std::to_string(index + 1);
  int varid = -1;
  size_t len = 0;
  if (nc_inq_varid(in.exo, var.c_str(), &varid) == NC_NOERR &&
      nc_inq_attlen(in.exo, varid, "elem_type", &len) == NC_NOERR && len > MAX_STR_LENGTH)
    in.fail(block + " has an element type name of " + std::to_string(len) +
            " characters; Exodus allows " + std::to_string(MAX_STR_LENGTH));
}

Block block_size(const Source& in, int64_t id, size_t index) {
  const std::string block = "element block " + std::to_string(id);
  refuse_long_element_type(in, index, block);
  char type[MAX_STR_LENGTH + 1] = {0};
  int64_t count = 0, per = 0, edges = 0, faces = 0, attrs = 0;
  check(ex_get_block(in.exo, EX_ELEM_BLOCK, id, type, &count, &per, &edges, &faces, &attrs),
        in.path, "ex_get_block");
  const size_t n = in.count(count, block, "elements");
  if (n > 0 && !is_hex8(type, per))  // an empty block (a rank's piece can hold none) has no type
    in.fail(block + " is " + type + " with " + std::to_string(per) +
            " nodes; only 8-node hexahedra (HEX8) are supported");
  return {id, n, index};
}

// The element blocks' hexes, in block order (Exodus numbers elements across blocks that way),
// with each block's id and name and, for several blocks, each hex's block; the sizes are all
// checked before any connectivity is read.
void read_blocks(const Source& in, int64_t nblocks, int64_t nn, int64_t ne, HexMesh& m) {
  const std::vector<int64_t> ids = entity_ids(in, EX_ELEM_BLOCK, nblocks, "element block");
  for (int64_t id : ids) m.sets.blocks.push_back({id, entity_name(in.exo, EX_ELEM_BLOCK, id)});
  if (nblocks > 0) m.sets.block_name = m.sets.blocks[0].name;
  std::vector<Block> blocks;
  int64_t hexes = 0;  // at most nblocks * INT32_MAX: no overflow
  for (size_t b = 0; b < ids.size(); ++b)
    hexes += int64_t(blocks.emplace_back(block_size(in, ids[b], b)).count);
  if (hexes != ne)
    in.fail("the element blocks hold " + std::to_string(hexes) + " elements; the file says " +
            std::to_string(ne));
  m.hex_nodes.reserve(size_t(ne) * 8);
  for (const Block& b : blocks) {
    if (b.count == 0) continue;
    std::vector<int64_t> conn(b.count * 8);
    refuse_other_length(in, "connect" + std::to_string(b.index + 1), conn.size());
    check(ex_get_conn(in.exo, EX_ELEM_BLOCK, b.id, conn.data(), nullptr, nullptr), in.path,
          "ex_get_conn");
    for (size_t i = 0; i < conn.size(); ++i) {
      if (conn[i] < 1 || conn[i] > nn)
        in.fail("element block " + std::to_string(b.id) + ", element " + std::to_string(i / 8 + 1) +
                " refers to node " + std::to_string(conn[i]) + "; the mesh has nodes 1.." +
                std::to_string(nn));
      m.hex_nodes.push_back(int32_t(conn[i] - 1));
    }
    if (ids.size() > 1) m.hex_block.insert(m.hex_block.end(), b.count, int32_t(b.index));
  }
}

// Exodus ids (from 1, each once) as global ids (from 0). A file without a map gets 1..n from
// the library.
std::vector<int64_t> read_id_map(const Source& in, ex_entity_type type, int64_t n,
                                 const char* what) {
  std::vector<int64_t> ids(static_cast<size_t>(n));
  refuse_other_length(in, type == EX_NODE_MAP ? "node_num_map" : "elem_num_map", ids.size());
  if (n > 0) check(ex_get_id_map(in.exo, type, ids.data()), in.path, what);
  for (size_t i = 0; i < ids.size(); ++i)
    if (ids[i] < 1)
      in.fail(std::string(what) + " entry " + std::to_string(i + 1) + " is id " +
              std::to_string(ids[i]) + "; ids start at 1");
  int64_t repeated = 0;
  if (has_repeats(ids, repeated))
    in.fail(std::string(what) + ": id " + std::to_string(repeated) + " appears more than once");
  for (int64_t& id : ids) --id;
  return ids;
}

// One set's entries (node or element numbers from 1) and, for a side set, its sides.
struct SetEntries {
  std::string label;  // "node set 'fixed' (id 3)" in messages
  std::vector<int64_t> entries, sides;
};

// The set of id, the index-th of its kind from 0 (its variables are node_ns<index+1> and
// elem_ss / side_ss<index+1>).
SetEntries read_set(const Source& in, ex_entity_type type, int64_t id, size_t index,
                    const std::string& name) {
  const bool side = type == EX_SIDE_SET;
  SetEntries s{
      std::string(side ? "side set '" : "node set '") + name + "' (id " + std::to_string(id) + ")",
      {},
      {}};
  int64_t count = 0, df = 0;
  check(ex_get_set_param(in.exo, type, id, &count, &df), in.path, "set sizes");
  in.count(count, s.label, "entries");
  s.entries.resize(size_t(count));
  s.sides.resize(side ? size_t(count) : 0);
  const std::string suffix = std::to_string(index + 1);
  refuse_other_length(in, (side ? "elem_ss" : "node_ns") + suffix, s.entries.size());
  if (side) refuse_other_length(in, "side_ss" + suffix, s.sides.size());
  if (count > 0)
    check(ex_get_set(in.exo, type, id, s.entries.data(), side ? s.sides.data() : nullptr), in.path,
          side ? "side set" : "node set");
  return s;
}

// Entry i of s must name one of 1..n `unit`s.
int32_t set_index(const Source& in, const SetEntries& s, size_t i, int64_t n, const char* unit) {
  if (s.entries[i] < 1 || s.entries[i] > n)
    in.fail(s.label + " entry " + std::to_string(i + 1) + " is " + unit + " " +
            std::to_string(s.entries[i]) + "; the mesh has " + unit + "s 1.." + std::to_string(n));
  return int32_t(s.entries[i] - 1);
}

void read_node_sets(const Source& in, int64_t nns, int64_t nn, HexMesh& m) {
  const std::vector<int64_t> ids = entity_ids(in, EX_NODE_SET, nns, "node set");
  for (size_t s = 0; s < ids.size(); ++s) {
    const std::string name = entity_name(in.exo, EX_NODE_SET, ids[s]);
    const SetEntries set = read_set(in, EX_NODE_SET, ids[s], s, name);
    NodeSet out{name, {}};
    for (size_t i = 0; i < set.entries.size(); ++i)
      out.nodes.push_back(set_index(in, set, i, nn, "node"));
    if (out.name == "fixed") {  // the fixed flags, not a set of its own
      m.has_fixed_array = true;
      for (int32_t n : out.nodes) m.fixed[n] = 1;
    } else {
      m.sets.node_sets.push_back(std::move(out));
    }
  }
}

void read_side_sets(const Source& in, int64_t nss, int64_t ne, HexMesh& m) {
  const std::vector<int64_t> ids = entity_ids(in, EX_SIDE_SET, nss, "side set");
  for (size_t s = 0; s < ids.size(); ++s) {
    const std::string name = entity_name(in.exo, EX_SIDE_SET, ids[s]);
    const SetEntries set = read_set(in, EX_SIDE_SET, ids[s], s, name);
    SideSet out{name, {}, {}};
    for (size_t i = 0; i < set.entries.size(); ++i) {
      out.hexes.push_back(set_index(in, set, i, ne, "element"));
      if (set.sides[i] < 1 || set.sides[i] > 6)
        in.fail(set.label + " entry " + std::to_string(i + 1) + " has side " +
                std::to_string(set.sides[i]) + "; hex sides are 1..6");
      out.sides.push_back(uint8_t(set.sides[i]));
    }
    m.sets.side_sets.push_back(std::move(out));
  }
}

void get_nemesis(const Source& in, int64_t nn, NemesisMaps& nem) {
  char ftype[4] = {0};
  int in_file = 0;
  if (ex_get_init_info(in.exo, &nem.ranks, &in_file, ftype) < 0 || ftype[0] != 'p' || nem.ranks < 1)
    in.fail("not a Nemesis piece of a distributed mesh (no parallel info)");
  int64_t gn = 0, ge = 0, nb = 0, nns = 0, nss = 0;
  check(ex_get_init_global(in.exo, &gn, &ge, &nb, &nns, &nss), in.path, "ex_get_init_global");
  if (gn < 0 || ge < 0) in.fail("negative global sizes in its Nemesis info");
  nem.global_nodes = gn, nem.global_hexes = ge;
  int64_t ni = 0, nbor = 0, next = 0, ei = 0, eb = 0, ncmaps = 0, ecmaps = 0;
  check(ex_get_loadbal_param(in.exo, &ni, &nbor, &next, &ei, &eb, &ncmaps, &ecmaps, 0), in.path,
        "ex_get_loadbal_param");
  const size_t nc = in.count(ncmaps, "the Nemesis info", "node communication maps");
  const size_t ec = in.count(ecmaps, "the Nemesis info", "element communication maps");
  std::vector<int64_t> ids(nc), counts(nc), eids(ec), ecounts(ec);
  for (const char* var : {"n_comm_ids", "n_comm_stat", "n_comm_data_idx"})
    refuse_other_length(in, var, nc);
  for (const char* var : {"e_comm_ids", "e_comm_stat", "e_comm_data_idx"})
    refuse_other_length(in, var, ec);
  if (ncmaps > 0)
    check(ex_get_cmap_params(in.exo, ids.data(), counts.data(), eids.data(), ecounts.data(), 0),
          in.path, "ex_get_cmap_params");
  // ex_get_node_cmap finds a map by id: a repeated id would read one map's nodes into another's
  // buffer. The id is the neighbouring rank.
  refuse_duplicate_ids(in, ids, "communication map");
  for (size_t i = 0; i < ids.size(); ++i) {
    const std::string map = "communication map " + std::to_string(ids[i]);
    if (ids[i] < 0 || ids[i] >= nem.ranks)
      in.fail(map + " does not name a rank (0.." + std::to_string(nem.ranks - 1) + ")");
    const size_t count = in.count(counts[i], map, "nodes");
    std::vector<int64_t> nodes(count), procs(count);
    if (count > 0)
      check(ex_get_node_cmap(in.exo, ids[i], nodes.data(), procs.data(), 0), in.path,
            "ex_get_node_cmap");
    nem.neighbours.push_back(int(ids[i]));
    nem.shared.emplace_back();
    for (size_t k = 0; k < nodes.size(); ++k) {
      if (nodes[k] < 1 || nodes[k] > nn)
        in.fail(map + " entry " + std::to_string(k + 1) + " is node " + std::to_string(nodes[k]) +
                "; the piece has nodes 1.." + std::to_string(nn));
      nem.shared.back().push_back(int32_t(nodes[k] - 1));
    }
  }
}

void read_mesh_parts(const Source& in, NemesisMaps* nem, HexMesh& m) {
  char title[MAX_LINE_LENGTH + 1] = {0};
  int64_t dim = 0, nn = 0, ne = 0, nblocks = 0, nns = 0, nss = 0;
  check(ex_get_init(in.exo, title, &dim, &nn, &ne, &nblocks, &nns, &nss), in.path, "ex_get_init");
  if (dim != 3) in.fail("the mesh is " + std::to_string(dim) + "-dimensional; hexsmooth needs 3");
  in.count(nn, "the mesh", "nodes");
  in.count(ne, "the mesh", "elements");
  in.count(nblocks, "the mesh", "element blocks");
  in.count(nns, "the mesh", "node sets");
  in.count(nss, "the mesh", "side sets");
  if (!nem && nn == 0) in.fail("the file has no nodes");
  if (!nem && ne == 0) in.fail("the file has no elements");
  read_coordinates(in, nn, m);
  read_blocks(in, nblocks, nn, ne, m);
  m.node_gid = read_id_map(in, EX_NODE_MAP, nn, "node id map");
  m.hex_gid = read_id_map(in, EX_ELEM_MAP, ne, "element id map");
  m.fixed.assign(size_t(nn), 0);
  read_node_sets(in, nns, nn, m);
  read_side_sets(in, nss, ne, m);
  if (nem) get_nemesis(in, nn, *nem);
}

// netCDF is asked first whether it can open the file: when it cannot open a netCDF-4 (HDF5) file
// (a truncated one, say), ex_open prints three lines of its own to stderr.
void refuse_what_netcdf_cannot_open(const std::string& path) {
  int nc = -1;
  const int status = nc_open(path.c_str(), NC_NOWRITE, &nc);
  if (status != NC_NOERR)
    throw InputError(path + ": cannot open as an Exodus II file (" + nc_strerror(status) + ")");
  nc_close(nc);
}

HexMesh read_exodus_file(const std::string& path, NemesisMaps* nem) {
  quiet_exodus_library();
  const uint64_t bytes = check_input_file(path);
  // Before the library allocates what the header declares; 0 for netCDF-4 (HDF5), which checks
  // its own end of file when it opens one.
  const uint64_t least_length = check_netcdf_header(path, bytes);
  refuse_what_netcdf_cannot_open(path);
  int cpu_ws = sizeof(double), io_ws = 0;
  float version = 0;
  const int exo = ex_open(path.c_str(), EX_READ | EX_ALL_INT64_API, &cpu_ws, &io_ws, &version);
  if (exo < 0)
    throw InputError(path + ": cannot open as an Exodus II file (netCDF, but not Exodus)");
  HexMesh m;
  try {
    ex_set_max_name_length(exo, kNameLength);
    // Exodus 6 returns the netCDF id as its own, so the netCDF inquiries work on it.
    const Source in{exo, path, bytes, count_limit(bytes)};
    refuse_truncated(in, least_length);
    read_mesh_parts(in, nem, m);
  } catch (...) {
    ex_close(exo);
    throw;
  }
  ex_close(exo);
  return m;
}

}  // namespace

HexMesh read_exodus(const std::string& path) { return read_exodus_file(path, nullptr); }

HexMesh read_exodus_piece(const std::string& path, NemesisMaps& maps) {
  return read_exodus_file(path, &maps);
}

}  // namespace hexsmooth
