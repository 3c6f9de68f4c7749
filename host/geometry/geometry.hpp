// host/geometry: implicit geometry from a JSON spec: constructive solid geometry over analytic
// primitives, flattened into the postfix program that kernels/common/geometry.h evaluates on the
// host and (later) on the device. Owns the surface names and the bounding box.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace hexsmooth {

struct Geometry {
  std::string name;
  std::vector<double> program;             // HS_GEOM_STRIDE doubles per instruction
  int count = 0;                           // instructions
  std::vector<std::string> surface_names;  // by surface id
  std::array<double, 3> lo{}, hi{};        // bounding box of the volume
  double volume = -1;  // analytic volume where known (one primitive, or "volume" in the file)

  // phi (< 0 inside), gradient and active surface id.
  double eval(const double p[3], double grad[3], int* surface) const;
  // The smooth function of one surface (its primitive face), with gradient.
  double face(int surface, const double p[3], double grad[3]) const;
  int surfaces() const { return static_cast<int>(surface_names.size()); }
};

// Parses a geometry spec; `origin` names it in error messages (a path). Throws InputError with
// line and column for malformed JSON, and the JSON path for unknown keys or bad values.
Geometry parse_geometry(const std::string& text, const std::string& origin);
Geometry load_geometry(const std::string& path);

// The built-in default part (README's main job): a block with a cylindrical hole and a
// torus-shaped rim around it, a high-curvature feature like the paper's Fig. 3.
const char* default_geometry_json();

}  // namespace hexsmooth
