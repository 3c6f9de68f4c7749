// What a device holds of a geometry (kernels/common/geometry.h): its kind and two flat buffers,
// uploaded as they are. Generation, the smoother and both backends pass this, never a kind's own
// representation, so a new kind of geometry changes none of them.
#pragma once

#include <cstdint>
#include <vector>

extern "C" {
#include "common/geometry.h"
}

namespace hexsmooth {

struct GeometryBuffers {
  int kind = HS_GEOMETRY_CSG;
  int count = 0;  // the kind's own count (CSG: instructions)
  std::vector<double> reals;
  std::vector<int32_t> ints;

  // The plain-C view the shared code evaluates; valid while the buffers are not resized.
  hs_geometry view() const { return hs_geometry_of(kind, count, reals.data(), ints.data()); }
  bool empty() const { return reals.empty() && ints.empty(); }
};

}  // namespace hexsmooth
