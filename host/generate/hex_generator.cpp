#include "generate/hex_generator.hpp"

#include <algorithm>

#include "generate/stages.hpp"
#include "geometry/image_geometry.hpp"
#include "util/errors.hpp"

extern "C" {
#include "common/boundary_ops.h"
}

namespace hexsmooth {
namespace {

void refuse_empty(const Geometry& g, const GridSize& s) {
  throw InputError((g.origin.empty() ? g.name : g.origin) +
                   ": no cell is inside the geometry at cell size " + std::to_string(s.h) +
                   " (the volume is empty or thinner than a cell)");
}

// One element block per material (id = its label, named material_L); a pillow hex belongs to its
// face's material.
void name_material_blocks(const LabelImage& im, const std::vector<int32_t>& grid_hex_material,
                          const BoundaryFaces& faces, HexMesh& m) {
  m.sets.blocks.clear();
  for (int32_t label : im.labels) m.sets.blocks.push_back({label, "material_" + std::to_string(label)});
  m.hex_block = grid_hex_material;
  m.hex_block.insert(m.hex_block.end(), faces.material.begin(), faces.material.end());
}

}  // namespace

GenerationScope GenerationScope::of(const GridSize& size, const GenerationPart* part) {
  GenerationScope scope;
  scope.size = size;
  scope.region = part ? part->region : CellBox::whole(size);
  scope.owned = part ? part->owned : CellBox::whole(size);
  if (part) scope.comm = part->comm;
  return scope;
}

std::vector<char> GenerationScope::gather(BytePacker& mine) const {
  return comm->allgather(mine.bytes());
}

GeneratedMesh generate_hex_mesh(const Geometry& g, const GridSize& size,
                                const GenerationPart* part) {
  const GenerationScope scope = GenerationScope::of(size, part);
  const OverlayGrid grid = build_overlay_grid(g, size, *scope.comm);
  GeneratedMesh out;
  out.grid = size;
  out.manifold_fixes = grid.manifold_fixes;
  out.non_manifold = grid.non_manifold;
  out.kept_cells = std::count(grid.keep.begin(), grid.keep.end(), uint8_t(1));
  if (out.kept_cells == 0) refuse_empty(g, size);

  const int slots = g.image ? g.image->materials() : 1;
  GridHexes hexes = build_grid_hexes(grid, scope.region, scope.owned, slots);
  out.mesh = std::move(hexes.mesh);
  const BoundaryFaces& faces = hexes.faces;
  const PillowLayer pillow = add_pillow_layer(size, scope.owned, slots, hexes.ijk, faces, out.mesh);
  out.boundary_hex = pillow.boundary_hex;

  Classification c = classify_boundary(g, size.h, out.mesh, faces, pillow);
  const BoundaryView view{g, size.h, out.mesh, faces, pillow};
  const auto vertices = keep_one_node_per_vertex(scope, view, c);
  out.projection_fallbacks += keep_one_node_per_curve_point(scope, view, vertices, c);
  out.projection_fallbacks += unwrap_quads_around_curves(scope, view, c);
  ProjectedNodes projected = project_outer_nodes(view, c);
  out.projection_fallbacks += projected.fallbacks;
  out.projection_fallbacks += spread_stacked_surface_nodes(scope, view, c, projected);

  name_entities(number_curves_and_vertices(scope, pillow, projected), pillow, projected, out);
  place_outer_nodes(pillow, projected, out.mesh);
  set_pillow_thickness(size, g.image != nullptr, faces, pillow, out.mesh);
  out.boundary_surface = std::move(c.face_surface);
  out.mesh.sets = boundary_sets(g, *scope.comm, faces, pillow, out);
  if (g.image) name_material_blocks(*g.image, hexes.hex_material, faces, out.mesh);
  return out;
}

BoundaryModel boundary_model(const Geometry& g, GeneratedMesh& gen, bool fix_boundary) {
  BoundaryModel model;
  model.geometry = g.buffers;
  model.releasable = !fix_boundary;
  model.cell_size = gen.grid.h;
  const int32_t nn = gen.mesh.num_nodes();
  model.kind.assign(nn, HS_KIND_VOLUME);
  model.sa.assign(nn, -1), model.sb.assign(nn, -1);
  for (int32_t n = 0; n < nn; ++n) {
    switch (gen.kind[n]) {
      case NodeKind::kVolume:
        break;
      case NodeKind::kSurface:
        model.kind[n] = HS_KIND_SURFACE, model.sa[n] = gen.entity[n];
        if (!gen.near_surface.empty()) model.sb[n] = gen.near_surface[n];
        break;
      case NodeKind::kCurve:
        model.kind[n] = HS_KIND_CURVE;
        model.sa[n] = gen.curves[gen.entity[n]][0], model.sb[n] = gen.curves[gen.entity[n]][1];
        break;
      case NodeKind::kVertex:
        model.kind[n] = HS_KIND_VERTEX;
        break;
    }
    gen.mesh.fixed[n] =
        fix_boundary ? gen.kind[n] != NodeKind::kVolume : gen.kind[n] == NodeKind::kVertex;
  }
  return model;
}

}  // namespace hexsmooth
