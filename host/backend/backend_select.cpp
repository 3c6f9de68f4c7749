#include <cstdlib>

#include "backend/backend.hpp"
#include "backend/opencl/devices.hpp"

extern "C" {
#include "common/boundary_ops.h"
}

namespace hexsmooth {

std::vector<double> mean_edge2(const HexMesh& mesh, const MeshAdjacency& adj) {
  std::vector<double> e(mesh.num_nodes());
  for (int32_t n = 0; n < mesh.num_nodes(); ++n)
    e[n] = hs_node_mean_edge2(mesh.x.data(), mesh.y.data(), mesh.z.data(), adj.nn_offsets.data(),
                              adj.nn_nodes.data(), n);
  return e;
}

bool parse_backend(const std::string& name, BackendKind& out) {
  if (name == "auto")
    out = BackendKind::kAuto;
  else if (name == "reference")
    out = BackendKind::kReference;
  else if (name == "opencl")
    out = BackendKind::kOpenCl;
  else
    return false;
  return true;
}

void prepare_problem(SmoothProblem& p) {
  const int32_t nn = p.mesh.num_nodes();
  BoundaryModel& m = p.model;
  if (m.kind.empty()) {
    m.kind.assign(nn, HS_KIND_VOLUME);
    m.sa.assign(nn, -1), m.sb.assign(nn, -1);
  }
  if (m.program.empty()) m.program.assign(HS_GEOM_STRIDE, 0.0);  // never read: no boundary kinds
  p.gn_offsets.assign(nn + 1, 0);
  p.gn_nodes.clear();
  for (int32_t n = 0; n < nn; ++n) {
    if (m.kind[n] == HS_KIND_SURFACE || m.kind[n] == HS_KIND_CURVE) {
      for (int32_t i = p.adj.nn_offsets[n]; i < p.adj.nn_offsets[n + 1]; ++i) {
        const int32_t o = p.adj.nn_nodes[i];  // canonical order kept
        const bool on =
            m.kind[n] == HS_KIND_SURFACE
                ? m.kind[o] != HS_KIND_VOLUME
                : m.kind[o] == HS_KIND_VERTEX ||
                      (m.kind[o] == HS_KIND_CURVE && m.sa[o] == m.sa[n] && m.sb[o] == m.sb[n]);
        if (on) p.gn_nodes.push_back(o);
      }
      // A curve node smooths along its curve only between exactly two curve neighbours; at a
      // break in the curve the mean of one neighbour would pull it onto that neighbour.
      if (m.kind[n] == HS_KIND_CURVE && p.gn_nodes.size() - p.gn_offsets[n] != 2)
        p.gn_nodes.resize(p.gn_offsets[n]);
    }
    p.gn_offsets[n + 1] = static_cast<int32_t>(p.gn_nodes.size());
  }
}

std::unique_ptr<SmoothBackend> make_backend(const BackendChoice& choice,
                                            const SmoothProblem& problem, std::string* notice) {
  BackendKind kind = choice.kind;
  if (kind == BackendKind::kAuto) {
    const bool device_asked = choice.device >= 0 || std::getenv("HEXSMOOTH_DEVICE");
    kind = device_asked || have_fp64_device() ? BackendKind::kOpenCl : BackendKind::kReference;
    if (kind == BackendKind::kReference && notice)
      *notice = "no OpenCL device with double precision found; using the reference backend";
  }
  if (kind == BackendKind::kReference) return make_reference_backend(problem);
  return make_opencl_backend(choice.device, choice.work_group_size, problem);
}

}  // namespace hexsmooth
