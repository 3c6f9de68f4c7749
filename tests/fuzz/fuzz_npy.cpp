// Fuzz target for the NPY label reader: the input written to a .npy file and read by
// read_npy_labels, then every label visited as meshing would (the largest label, the voxel count).
#include <algorithm>

#include "fuzz_support.hpp"
#include "io/npy_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hexsmooth;
  const std::string& path = fuzz::write_input(data, size, ".npy");
  fuzz::expect_success_or_input_error([&] {
    const LabelVolume v = read_npy_labels(path);
    const size_t voxels = size_t(v.nx) * size_t(v.ny) * size_t(v.nz);
    if (v.labels.size() != voxels || voxels == 0) std::abort();
    if (*std::min_element(v.labels.begin(), v.labels.end()) < 0) std::abort();
  });
  return 0;
}
