// Fuzz target for the STL reader: the input written to a .stl file, read by read_stl, and what
// it reads turned into a TriangleSurface (cleaning, features, hierarchy), as meshing would.
#include "fuzz_support.hpp"
#include "geometry/triangle_surface.hpp"
#include "io/stl_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hexsmooth;
  const std::string& path = fuzz::write_input(data, size, ".stl");
  fuzz::expect_success_or_input_error([&] { TriangleSurface surface(read_stl(path)); });
  return 0;
}
