// Classification (docs/mesh-generation.md, step 6): the surface of each boundary face, and how
// many surfaces meet at each outer node (1 surface, 2 curve, 3 or more vertex).
#include <algorithm>

#include "generate/stages.hpp"

namespace hexsmooth {
namespace {

// The surface active at each face's centre, projected onto the geometry.
std::vector<int32_t> face_surfaces(const Geometry& g, double h, const HexMesh& m,
                                   const BoundaryFaces& faces) {
  std::vector<int32_t> surface(faces.size());
  for (size_t b = 0; b < faces.size(); ++b) {
    double c[3] = {0, 0, 0};
    for (int32_t n : faces.nodes[b]) c[0] += m.x[n] / 4, c[1] += m.y[n] / 4, c[2] += m.z[n] / 4;
    project_onto_boundary(g, h, c);
    double grad[3];
    g.phi(c, grad, &surface[b]);
  }
  return surface;
}

}  // namespace

Classification classify_boundary(const Geometry& g, double h, const HexMesh& mesh,
                                 const BoundaryFaces& faces, const PillowLayer& pillow) {
  Classification c;
  c.face_surface = face_surfaces(g, h, mesh, faces);
  c.around.resize(mesh.num_nodes());
  for (size_t b = 0; b < faces.size(); ++b)
    for (int32_t n : faces.nodes[b]) ++c.around[pillow.outer[n]][c.face_surface[b]];
  c.level.assign(mesh.num_nodes(), 0);
  for (int32_t n = pillow.grid_nodes; n < mesh.num_nodes(); ++n)
    c.level[n] = std::min<int>(3, int(c.around[n].size()));
  return c;
}

std::vector<std::pair<int, int>> ranked_surfaces(const SurfaceCounts& around) {
  std::vector<std::pair<int, int>> by_count;
  for (const auto& [surface, count] : around) by_count.push_back({-count, surface});
  std::sort(by_count.begin(), by_count.end());
  return by_count;
}

}  // namespace hexsmooth
