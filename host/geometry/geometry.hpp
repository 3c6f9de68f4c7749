// host/geometry: the geometry interface generation and smoothing use without knowing the kind
// (kernels/common/geometry.h), and its kinds. A CSG spec (JSON: analytic primitives, unions,
// intersections, differences) is the first kind, flattened into the postfix program that
// kernels/common/csg_geometry.h evaluates on the host and in the OpenCL kernels.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "geometry/geometry_buffers.hpp"

namespace hexsmooth {

// The points (x[i], y[j], z[k]) of a lattice, each axis's coordinates increasing; i fastest.
using GridAxes = std::array<std::vector<double>, 3>;

// Inside/outside where a kind's device buffers cannot tell it (say, winding numbers over a
// triangle surface that only the host builds): the kind's phi replaces the buffers' one.
struct HostPhi {
  virtual ~HostPhi() = default;
  virtual double phi(const double p[3], double grad[3], int* surface) const = 0;
  // phi at every point of a lattice (i fastest): the sign phi's, |phi| phi's own where it is at
  // most `band`, else a lower bound above band. A kind whose phi is costly (a winding number per
  // point) answers a whole lattice at once; by default, point by point.
  virtual std::vector<double> phi_on_grid(const GridAxes& axes, double band) const;
};

struct LabelImage;  // geometry/image_geometry.hpp

// A part: what it is on a device (buffers), what its surfaces are called, where it lies. Every
// question generation asks goes through the methods below; a kind only fills the fields.
struct Geometry {
  std::string name;
  std::string origin;                      // where it came from (a path), for messages
  GeometryBuffers buffers;                 // what the kernels evaluate (kernels/common/geometry.h)
  std::shared_ptr<const HostPhi> host_phi;  // null: phi from the buffers
  // A labelled image's materials (several blocks, interfaces between regions); null for a part of
  // one material, whose cells phi classifies.
  std::shared_ptr<const LabelImage> image;
  std::vector<std::string> surface_names;  // by surface id
  std::array<double, 3> lo{}, hi{};        // bounding box of the volume
  // Analytic volume where known (one primitive, or "volume" in the file): for checks only; the
  // memory guard never trusts it.
  double volume = -1;
  std::string report;  // what loading found worth saying (an STL surface's defects), one line

  // phi (< 0 inside; near the boundary |phi| bounds the distance to it), its gradient and the
  // surface active at p.
  double phi(const double p[3], double grad[3], int* surface) const;
  // phi on a lattice as HostPhi::phi_on_grid says: generation's cell-centre and sub-sample
  // lattices, the memory guard's block centres. Point by point (the same bits as phi) where the
  // kind has no faster way.
  std::vector<double> phi_on_grid(const GridAxes& axes, double band) const;
  // The signed distance-like function of one surface alone, with its gradient.
  double surface_distance(int surface, const double p[3], double grad[3]) const;
  // Onto phi = 0, or onto the entity of m = 1..3 surfaces (a surface, the curve where two meet,
  // the vertex where three meet), under the caller's rule; false where it did not converge.
  bool project_boundary(const hs_projection_rule& rule, double p[3]) const;
  bool project(const int* ids, int m, const hs_projection_rule& rule, double p[3]) const;
  int surfaces() const { return static_cast<int>(surface_names.size()); }
};

// Parses a geometry spec; `origin` names it in error messages (a path). Throws InputError with
// line and column for malformed JSON, and the JSON path for unknown keys, duplicate keys or bad
// values. Refused too (limits in geometry.cpp): nesting deeper than 100 levels, a CSG tree that
// needs more than HS_GEOM_MAX_STACK values on the evaluator's stack, more than 1000 primitives,
// lengths outside 1e-12 .. 1e12 (after the transforms too), a part smaller than 1e-9 of its
// distance from the origin, and files over 16 MiB.
Geometry parse_geometry(const std::string& text, const std::string& origin);

// A labelled image's options (geometry/image_geometry.hpp).
struct ImageOptions {
  double voxel_size = 1;
  std::array<double, 3> origin{0, 0, 0};  // where voxel (0, 0, 0)'s low corner lies
  bool has_void = true;                   // --void none: every label is a material
  int32_t void_label = 0;
  std::vector<int32_t> remove;  // labels that become void
  int64_t min_island = 8;       // smaller face-connected pieces of one label join their surroundings
};

struct GeometryOptions {
  double feature_angle = 35;  // STL: an edge is sharp (a curve) beyond this dihedral angle
  ImageOptions image;         // .npy
};
// A part from a file, by extension: .stl a triangle surface (geometry/stl_geometry.hpp), .npy a
// labelled image (geometry/image_geometry.hpp), anything else a JSON spec.
Geometry load_geometry(const std::string& path, const GeometryOptions& options = {});
// Whether load_geometry reads `path` as a labelled image (.npy).
bool is_image_path(const std::string& path);

// The built-in default part (README's main job): a block with a cylindrical hole and a
// torus-shaped rim around it, a high-curvature feature like the paper's Fig. 3.
const char* default_geometry_json();

}  // namespace hexsmooth
