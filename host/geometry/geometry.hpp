// host/geometry: implicit geometry from a JSON spec: constructive solid geometry over analytic
// primitives, flattened into the postfix program that kernels/common/geometry.h evaluates on the
// host and in the OpenCL kernels. Owns the surface names and the bounding box.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace hexsmooth {

struct Geometry {
  std::string name;
  std::string origin;                      // where the spec came from (a path), for messages
  std::vector<double> program;             // HS_GEOM_STRIDE doubles per instruction
  int count = 0;                           // instructions
  std::vector<std::string> surface_names;  // by surface id
  std::array<double, 3> lo{}, hi{};        // bounding box of the volume
  // Analytic volume where known (one primitive, or "volume" in the file): for checks only; the
  // memory guard never trusts it.
  double volume = -1;

  // phi (< 0 inside), gradient and active surface id.
  double eval(const double p[3], double grad[3], int* surface) const;
  // The smooth function of one surface (its primitive face), with gradient.
  double face(int surface, const double p[3], double grad[3]) const;
  int surfaces() const { return static_cast<int>(surface_names.size()); }
};

// Parses a geometry spec; `origin` names it in error messages (a path). Throws InputError with
// line and column for malformed JSON, and the JSON path for unknown keys, duplicate keys or bad
// values. Refused too (limits in geometry.cpp): nesting deeper than 100 levels, a CSG tree that
// needs more than HS_GEOM_MAX_STACK values on the evaluator's stack, more than 1000 primitives,
// lengths outside 1e-12 .. 1e12 (after the transforms too), a part smaller than 1e-9 of its
// distance from the origin, and files over 16 MiB.
Geometry parse_geometry(const std::string& text, const std::string& origin);
Geometry load_geometry(const std::string& path);

// The built-in default part (README's main job): a block with a cylindrical hole and a
// torus-shaped rim around it, a high-curvature feature like the paper's Fig. 3.
const char* default_geometry_json();

}  // namespace hexsmooth
