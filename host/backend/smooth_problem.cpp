#include "backend/smooth_problem.hpp"

namespace hexsmooth {

void prepare_problem(SmoothProblem& p) {
  p.model = complete_model(&p.model, p.mesh.num_nodes());
  EntityNeighbours gn = entity_neighbours(p.model, p.adj);
  p.gn_offsets = std::move(gn.offsets), p.gn_nodes = std::move(gn.nodes);
}

std::unique_ptr<SmoothBackend> make_backend(const BackendChoice& choice, const SmoothProblem& p,
                                            std::string* notice) {
  BackendInput in(p.mesh, p.adj);
  in.plan.objective_mode = p.settings.objective_mode;
  in.plan.size_factor = p.settings.size_factor;
  in.plan.target_size = p.settings.target_size;
  in.plan.eps_rel = p.settings.eps_rel;
  in.plan.line_search_steps = p.settings.line_search_steps;
  in.sub_passes = SubPassPlan(p.coloured_sets, p.plain_sets);
  in.model = p.model;
  in.entity = {p.gn_offsets, p.gn_nodes};
  in.parallel = p.parallel;
  in.owned_node = p.owned_node, in.owned_hex = p.owned_hex;
  return make_backend(choice, std::move(in), notice);
}

}  // namespace hexsmooth
