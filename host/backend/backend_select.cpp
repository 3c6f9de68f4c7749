#include <cstdlib>

#include "backend/backend.hpp"
#include "backend/opencl/devices.hpp"

extern "C" {
#include "common/node_ops.h"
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

std::unique_ptr<SmoothBackend> make_backend(const BackendChoice& choice, const HexMesh& mesh,
                                            const MeshAdjacency& adj,
                                            const std::vector<std::vector<int32_t>>& sets,
                                            const NodeOpSettings& settings, std::string* notice) {
  BackendKind kind = choice.kind;
  if (kind == BackendKind::kAuto) {
    const bool device_asked = choice.device >= 0 || std::getenv("HEXSMOOTH_DEVICE");
    kind = device_asked || have_fp64_device() ? BackendKind::kOpenCl : BackendKind::kReference;
    if (kind == BackendKind::kReference && notice)
      *notice = "no OpenCL device with double precision found; using the reference backend";
  }
  if (kind == BackendKind::kReference) return make_reference_backend(mesh, adj, sets, settings);
  return make_opencl_backend(choice.device, choice.work_group_size, mesh, adj, sets, settings);
}

}  // namespace hexsmooth
