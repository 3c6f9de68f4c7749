// Classification (docs/mesh-generation.md, step 6): the surface of each boundary face, and how
// many surfaces meet at each outer node (1 surface, 2 curve, 3 or more vertex).
#include <algorithm>

#include "generate/stages.hpp"
#include "geometry/image_geometry.hpp"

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

// An image's faces: the interface between the face's material and what lies beyond it (another
// material, the void, or the box's side the face looks through).
std::vector<int32_t> interface_surfaces(const LabelImage& im, const BoundaryFaces& faces) {
  std::vector<int32_t> surface(faces.size());
  for (size_t b = 0; b < faces.size(); ++b) {
    const int f = int(faces.gid[b] % 6), beyond = faces.beyond[b];
    int region = beyond;
    if (beyond == LabelImage::kVoid) region = im.void_slot;
    if (beyond < 0 && (beyond != LabelImage::kVoid || im.void_slot < 0)) {
      int axis = 0;
      while (kFaceDir[f][axis] == 0) ++axis;
      region = im.side_region(2 * axis + (kFaceDir[f][axis] > 0));
    }
    surface[b] = im.surface(faces.material[b], region);
  }
  return surface;
}

// An image's surfaces around a node are interfaces between the regions there, and three regions
// meeting on a triple line bring three interfaces of which any two define the line. So that every
// node of one curve or vertex names it alike, the node's surfaces become those between its lowest
// region and each other one (the regions less one of them: the level), each with the faces of the
// interfaces that other region has around the node.
constexpr int kSideFirst = 1 << 20;  // more faces than any node has

void canonical_interfaces(const Geometry& g, SurfaceCounts& around) {
  std::map<int, int> faces_of_region;  // region -> faces around the node that it has
  for (const auto& [surface, count] : around)
    for (int region : interface_regions(g, surface)) faces_of_region[region] += count;
  if (faces_of_region.size() <= 2) return;
  const int lowest = faces_of_region.begin()->first;
  SurfaceCounts canonical;
  for (const auto& [region, count] : faces_of_region) {
    if (region == lowest) continue;
    const int surface = g.image->surface(lowest, region);
    // The box's sides rank first: a node on one stays on it whatever it is demoted to.
    if (surface >= 0) canonical[surface] += count + (region >= g.image->slots ? kSideFirst : 0);
  }
  around = std::move(canonical);
}

}  // namespace

Classification classify_boundary(const Geometry& g, double h, const HexMesh& mesh,
                                 const BoundaryFaces& faces, const PillowLayer& pillow) {
  Classification c;
  c.face_surface = g.image ? interface_surfaces(*g.image, faces) : face_surfaces(g, h, mesh, faces);
  c.around.resize(mesh.num_nodes());
  for (size_t b = 0; b < faces.size(); ++b)
    for (int32_t n : faces.nodes[b]) ++c.around[pillow.outer[n]][c.face_surface[b]];
  c.level.assign(mesh.num_nodes(), 0);
  c.near_surface.assign(mesh.num_nodes(), -1);
  for (int32_t n = pillow.grid_nodes; n < mesh.num_nodes(); ++n) {
    if (g.image) canonical_interfaces(g, c.around[n]);
    c.level[n] = std::min<int>(3, int(c.around[n].size()));
  }
  return c;
}

std::vector<std::pair<int, int>> ranked_surfaces(const SurfaceCounts& around) {
  std::vector<std::pair<int, int>> by_count;
  for (const auto& [surface, count] : around) by_count.push_back({-count, surface});
  std::sort(by_count.begin(), by_count.end());
  return by_count;
}

}  // namespace hexsmooth
