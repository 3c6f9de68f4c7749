// The geometry the boundary nodes of a mesh live on: what generation (host/generate) gives the
// smoother (host/backend, kernels/common/boundary_ops.h). Here, beside the mesh, so that neither
// depends on the other.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/geometry_buffers.hpp"

namespace hexsmooth {

// Per node: its kind and surfaces (kernels/common/boundary_ops.h), with the geometry they refer
// to. Without one every free node is a volume node.
struct BoundaryModel {
  GeometryBuffers geometry;
  std::vector<uint8_t> kind;    // HS_KIND_* per node
  std::vector<int32_t> sa, sb;  // the surface(s) of surface / curve nodes, -1 otherwise
  // Whether the smoother may release a boundary node's constraint where the mesh stays inverted
  // otherwise (smooth/constraint_release.hpp): not when the user fixed the boundary.
  bool releasable = false;
  double cell_size = 0;  // the scale release distances are reported in
};

}  // namespace hexsmooth
