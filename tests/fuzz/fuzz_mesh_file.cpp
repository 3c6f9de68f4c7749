// Fuzz target for a mesh reader (fuzz_vtk, fuzz_vtu, fuzz_exodus): the input written to a file
// with the extension HEXSMOOTH_FUZZ_EXT and read through read_mesh, as the CLI reads it.
#include "fuzz_support.hpp"
#include "io/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hexsmooth;
  const std::string& path = fuzz::write_input(data, size, HEXSMOOTH_FUZZ_EXT);
  fuzz::expect_success_or_input_error([&] { read_mesh(path); });
  return 0;
}
