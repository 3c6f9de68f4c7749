// host/geometry: a labelled image (an .npy array of material labels) as a Geometry of the labels
// kind (kernels/common/label_geometry.h). Each material is a region, so is the void inside the
// image, so is each half-space beyond the image's box; every interface between two regions is a
// surface. Generation asks the image itself which material a cell holds (LabelImage); the
// interfaces it projects onto and smooths along are the smoothed indicators' zero sets.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/geometry.hpp"
#include "io/npy_reader.hpp"

namespace hexsmooth {

// What generation reads of an image beside the kernels' buffers.
struct LabelImage {
  static constexpr int kVoid = -1, kOutside = -2;  // region_at's answers beside a material slot

  int n[3] = {0, 0, 0};
  double voxel = 1;
  std::array<double, 3> lo{}, hi{};
  std::vector<int32_t> slot;    // per voxel (x fastest): its material slot, or kVoid
  std::vector<int32_t> labels;  // material slot -> its label, increasing
  int void_slot = -1;           // the void's lattice slot (after the materials), -1 without void
  int slots = 0;                // lattices: the materials, and the void where there is one
  std::vector<int32_t> surface_table;  // (region a) x (slots + 6) -> surface id, -1 for none

  int materials() const { return static_cast<int>(labels.size()); }
  // The material slot of the voxel holding p, kVoid, or kOutside beyond the box.
  int region_at(const double p[3]) const;
  // A face region: a slot, or beyond the box's side s (0..5: -x, +x, -y, +y, -z, +z).
  int side_region(int side) const { return slots + side; }
  // The surface between a material slot and a face region (a slot or a side), -1 for none.
  int surface(int material, int region) const;
};

// An image geometry's surface: its two regions (label_geometry.h's table in the buffers), and
// whether both are materials (an interface inside the part, not against the void or the box).
std::array<int, 2> interface_regions(const Geometry& g, int surface);
bool between_materials(const Geometry& g, int surface);

// Refused with one InputError line naming the file: no material voxel (all void, or everything
// removed), a voxel size or origin that is not finite and positive, more lattice memory than a
// run may use.
Geometry image_geometry(const LabelVolume& volume, const ImageOptions& options);

// One voxel's new label, with its old one so that the change can be undone.
struct VoxelChange {
  int64_t voxel;  // i + nx * (j + ny * k)
  int32_t from, to;
};

// Where a mesh of the image misses the quality bar: the voxels within `radius` voxels of each of
// the points (the hexes' centres there, in the image's coordinates under `options`) whose label
// is not the most common one of their neighbourhood (the voxels within `reach` of them along each
// axis, themselves included, inside the image: 3x3x3 for a reach of 1; a tie keeps their own label
// where it is among the most common, else takes the smallest), each with that label. All are
// taken from the labels as they are, in voxel order; points outside the image add none. A label
// none of whose voxels would stay changes none.
std::vector<VoxelChange> majority_changes(const LabelVolume& volume, const ImageOptions& options,
                                          const std::vector<std::array<double, 3>>& points,
                                          int radius, int reach = 1);
// Makes the changes in `volume`, or undoes them.
void apply_changes(const std::vector<VoxelChange>& changes, bool undo, LabelVolume& volume);

}  // namespace hexsmooth
