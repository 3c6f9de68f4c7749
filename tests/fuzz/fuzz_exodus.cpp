// Fuzz target: the Exodus II reader (netCDF underneath), through a temporary file and read_mesh.
#include "fuzz_support.hpp"
#include "io/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hexsmooth;
  const std::string& path = fuzz::write_input(data, size, ".exo");
  fuzz::expect_success_or_input_error([&] { read_mesh(path); });
  return 0;
}
