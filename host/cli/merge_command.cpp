// `hexsmooth merge BASE -o OUT`: the per-rank pieces of a distributed run back into one mesh.
#include <cstdio>

#include "cli/commands.hpp"
#include "io/mesh_io.hpp"
#include "io/mesh_pieces.hpp"
#include "mesh/checksum.hpp"
#include "quality/quality.hpp"
#include "util/errors.hpp"

namespace hexsmooth {

int run_merge(const MergeArgs& a) {
  if (a.output.empty()) throw InputError("merge " + a.base + ": no output given (-o OUT.exo)");
  check_output_path(a.output);
  const std::vector<std::string> pieces = find_pieces(a.base);
  const HexMesh mesh = merge_pieces(pieces);
  const std::vector<double> js = hex_scaled_jacobians(mesh);
  write_mesh(a.output, mesh, js);
  std::printf("%s: %zu pieces, %d nodes, %d hexes -> %s\n", a.base.c_str(), pieces.size(),
              mesh.num_nodes(), mesh.num_hexes(), a.output.c_str());
  if (a.checksum) std::printf("checksum %s\n", checksum_hex(coordinate_checksum(mesh)).c_str());
  return 0;
}

}  // namespace hexsmooth
