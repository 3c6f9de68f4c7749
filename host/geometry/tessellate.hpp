// host/geometry: a closed triangle surface of a geometry's boundary (phi = 0), to write a spec as
// STL and mesh the same part from both (docs/stl-geometry.md, "STL from the CSG examples").
//
// Dual contouring (Ju et al. 2002) on a grid of `cells` along the longest side, shifted off round
// coordinates: each grid edge whose ends phi puts on opposite sides gets its crossing (bisection)
// and the normal there (grad phi); each cell with a crossing one vertex, the minimiser of the
// crossings' tangent-plane distances (the QEF, small eigenvalues dropped), then projected onto
// the surfaces its crossings name (a face, the curve of two, the corner of three) where that lands
// within the cell's neighbourhood; each crossing edge one quad of the four cells around it,
// facing out, split along the diagonal whose two triangles follow the surface's normals best.
// Sharp edges and corners of the spec are therefore edges and vertices of the triangles.
// The quads around an edge close up, so the surface is closed wherever the grid resolves the part.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "geometry/geometry.hpp"

namespace hexsmooth {

struct Tessellation {
  std::vector<double> xyz;  // 3 per vertex
  std::vector<std::array<int, 3>> triangles;
};

// InputError for cells < 4.
Tessellation tessellate(const Geometry& g, int cells);

// Binary STL (float coordinates, the facet normals from the vertices), written through a
// temporary file renamed onto `path`.
void write_binary_stl(const std::string& path, const Tessellation& t, const std::string& name);

}  // namespace hexsmooth
