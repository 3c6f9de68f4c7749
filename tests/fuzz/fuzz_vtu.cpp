// Fuzz target: the VTK XML (.vtu) reader (ascii, base64, appended, zlib), through read_mesh as the CLI calls it.
#include "fuzz_support.hpp"
#include "io/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hexsmooth;
  const std::string& path = fuzz::write_input(data, size, ".vtu");
  fuzz::expect_success_or_input_error([&] { read_mesh(path); });
  return 0;
}
