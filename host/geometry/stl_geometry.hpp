// host/geometry: an STL part as a Geometry of the triangles kind (kernels/common/triangle_geometry.h):
// the surface read, cleaned and oriented, its features found (patches are the surfaces, feature
// curves and vertices the curves and vertices), inside/outside by winding numbers on the host.
#pragma once

#include <string>

#include "geometry/geometry.hpp"
#include "geometry/triangle_surface.hpp"

namespace hexsmooth {

// `origin` names the file in messages. Throws InputError where no volume can be defined (no
// triangles left, or an enclosed volume that is not positive).
Geometry stl_geometry(const IndexedTriangles& triangles, const TriangleSurfaceOptions& options);

}  // namespace hexsmooth
