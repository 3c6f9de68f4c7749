// Numbering (docs/mesh-generation.md, step 9): curves and vertices get ids in the order of their
// surface ids, from the curve and vertex nodes of every rank; the nodes get their entities and
// their projected positions.
#include "generate/stages.hpp"

namespace hexsmooth {

EntityNumbering number_entities(const std::vector<EntityKey>& all) {
  EntityNumbering ids;
  for (const EntityKey& e : all) {
    const auto& k = e.surfaces;
    if (k[2] >= 0)
      ids.vertex_ids.emplace(k, 0);
    else
      ids.curve_ids.emplace(std::array<int, 2>{k[0], k[1]}, 0);
  }
  int next = 0;
  for (auto& [k, id] : ids.curve_ids) id = next++;
  next = 0;
  for (auto& [k, id] : ids.vertex_ids) id = next++;
  return ids;
}

EntityNumbering number_curves_and_vertices(const GenerationScope& scope, const PillowLayer& pillow,
                                           const ProjectedNodes& p) {
  std::vector<EntityKey> mine;
  for (int32_t n = pillow.grid_nodes; n < int32_t(p.kind.size()); ++n)
    if (p.kind[n] != NodeKind::kSurface && pillow.speaks_for(n)) mine.push_back({p.entity_key[n]});
  return number_entities(gather_records(scope, mine));
}

void name_entities(const EntityNumbering& ids, const PillowLayer& pillow, const ProjectedNodes& p,
                   GeneratedMesh& gen) {
  gen.kind = p.kind;
  gen.entity.assign(p.kind.size(), -1);
  gen.near_surface.assign(p.kind.size(), -1);
  for (int32_t n = pillow.grid_nodes; n < int32_t(p.kind.size()); ++n) {
    const auto& k = p.entity_key[n];
    const auto curve = ids.curve_ids.find({k[0], k[1]});
    const auto vertex = ids.vertex_ids.find(k);
    if (gen.kind[n] == NodeKind::kCurve && curve != ids.curve_ids.end())
      gen.entity[n] = curve->second;
    else if (gen.kind[n] == NodeKind::kVertex && vertex != ids.vertex_ids.end())
      gen.entity[n] = vertex->second;
    else
      gen.kind[n] = NodeKind::kSurface, gen.entity[n] = k[0], gen.near_surface[n] = p.near_surface[n];
  }
  gen.curves.resize(ids.curve_ids.size());
  for (const auto& [key, id] : ids.curve_ids) gen.curves[id] = key;
  gen.vertices.resize(ids.vertex_ids.size());
  for (const auto& [key, id] : ids.vertex_ids) gen.vertices[id] = key;
}

void place_outer_nodes(const PillowLayer& pillow, const ProjectedNodes& p, HexMesh& m) {
  for (int32_t n = pillow.grid_nodes; n < m.num_nodes(); ++n)
    m.x[n] = p.placed[n][0], m.y[n] = p.placed[n][1], m.z[n] = p.placed[n][2];
}

}  // namespace hexsmooth
