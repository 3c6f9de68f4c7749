#include <algorithm>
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

BoundaryModel complete_model(const BoundaryModel* model, int32_t num_nodes) {
  BoundaryModel m = model ? *model : BoundaryModel{};
  if (m.kind.empty()) {
    m.kind.assign(num_nodes, HS_KIND_VOLUME);
    m.sa.assign(num_nodes, -1), m.sb.assign(num_nodes, -1);
  }
  // Never read without boundary kinds, but a device buffer cannot be empty.
  if (m.geometry.reals.empty()) m.geometry.reals.assign(1, 0.0);
  if (m.geometry.ints.empty()) m.geometry.ints.assign(1, 0);
  return m;
}

EntityNeighbours entity_neighbours(const BoundaryModel& m, const MeshAdjacency& adj) {
  const int32_t nn = int32_t(m.kind.size());
  EntityNeighbours gn;
  gn.offsets.assign(nn + 1, 0);
  for (int32_t n = 0; n < nn; ++n) {
    if (m.kind[n] == HS_KIND_SURFACE || m.kind[n] == HS_KIND_CURVE) {
      for (int32_t i = adj.nn_offsets[n]; i < adj.nn_offsets[n + 1]; ++i) {
        const int32_t o = adj.nn_nodes[i];  // canonical order kept
        const bool on =
            m.kind[n] == HS_KIND_SURFACE
                ? m.kind[o] != HS_KIND_VOLUME
                : m.kind[o] == HS_KIND_VERTEX ||
                      (m.kind[o] == HS_KIND_CURVE && m.sa[o] == m.sa[n] && m.sb[o] == m.sb[n]);
        if (on) gn.nodes.push_back(o);
      }
      // A curve node smooths along its curve only between exactly two curve neighbours; at a
      // break in the curve the mean of one neighbour would pull it onto that neighbour.
      if (m.kind[n] == HS_KIND_CURVE && gn.nodes.size() - gn.offsets[n] != 2)
        gn.nodes.resize(gn.offsets[n]);
    }
    gn.offsets[n + 1] = static_cast<int32_t>(gn.nodes.size());
  }
  return gn;
}

bool opencl_pays_off(bool fp64_gpu, int64_t hexes) {
  return fp64_gpu && hexes >= kAutoOpenClMinHexes;
}

ResolvedBackend resolve_backend(const BackendChoice& asked, int64_t hexes, Communicator& comm) {
  ResolvedBackend r{asked, ""};
  if (asked.kind != BackendKind::kAuto) return r;
  r.choice.kind = BackendKind::kReference;
  // A named device is checked whatever the size (a wrong index is bad input); otherwise the size
  // comes first, the same on every rank, so that a small run never loads an OpenCL platform.
  const bool named = asked.device >= 0 || std::getenv("HEXSMOOTH_DEVICE");
  std::vector<DeviceInfo> devices;
  int index = -1;
  if (named) devices = list_devices(), index = named_device(asked.device, devices);
  if (!opencl_pays_off(true, hexes)) {
    r.reason = "auto: " + std::to_string(hexes) + " hexes, OpenCL only from " +
               std::to_string(kAutoOpenClMinHexes) + " on a GPU";
    return r;
  }
  if (!named) devices = list_devices();
  std::vector<int> gpus = fp64_gpus(devices);
  if (named)
    gpus =
        std::count(gpus.begin(), gpus.end(), index) ? std::vector<int>{index} : std::vector<int>{};
  const bool here = !gpus.empty();
  if (!opencl_pays_off(comm.all(here), hexes)) {
    r.reason = here    ? "auto: a rank has no OpenCL GPU with fp64"
               : named ? "auto: device " + std::to_string(index) + " is not a GPU with fp64"
                       : "auto: no OpenCL GPU with fp64";
    return r;
  }
  // The ranks of one machine spread over its GPUs (rank_on_machine is collective: every rank).
  const size_t pick = comm.distributed() ? size_t(comm.rank_on_machine()) % gpus.size() : 0;
  r.choice.kind = BackendKind::kOpenCl;
  r.choice.device = gpus[pick];
  r.reason = "auto: " + std::to_string(hexes) + " hexes on a GPU";
  return r;
}

std::unique_ptr<SmoothBackend> make_backend(const BackendChoice& choice, BackendInput input) {
  const BackendChoice c =
      resolve_backend(choice, int64_t(input.mesh.num_hexes()), one_rank()).choice;
  if (c.kind == BackendKind::kReference) return make_reference_backend(std::move(input));
  return make_opencl_backend(c.device, c.work_group_size, input);
}

}  // namespace hexsmooth
