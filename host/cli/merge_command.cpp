// `hexsmooth merge BASE -o OUT`: the per-rank pieces of a distributed run back into one mesh.
// `hexsmooth tessellate SPEC -o OUT.stl`: a spec's boundary as a closed triangle surface.
#include <cstdio>

#include "cli/commands.hpp"
#include "geometry/tessellate.hpp"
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

int run_tessellate(const TessellateArgs& a) {
  if (a.output.size() < 4 || a.output.substr(a.output.size() - 4) != ".stl")
    throw InputError("tessellate -o " + a.output + ": the output is an STL file (.stl)");
  if (a.geometry.size() >= 4 && a.geometry.substr(a.geometry.size() - 4) == ".stl")
    throw InputError("tessellate " + a.geometry + ": a spec (.json) is tessellated, not an STL");
  const Geometry g = load_geometry(a.geometry);
  const Tessellation t = tessellate(g, a.cells);
  write_binary_stl(a.output, t, g.name);
  std::printf("%s: %zu triangles, %zu vertices (dual contouring, %d cells) -> %s\n",
              a.geometry.c_str(), t.triangles.size(), t.xyz.size() / 3, a.cells, a.output.c_str());
  return 0;
}

}  // namespace hexsmooth
