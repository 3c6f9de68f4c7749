#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "io/mesh_io.hpp"
#include "mesh/structured_grid.hpp"
#include "quality/quality.hpp"
#include "test_support.hpp"
#include "util/errors.hpp"

namespace hexsmooth {
namespace {

using test::slurp;

TEST(Writers, LegacyRoundTripIsBitwise) {
  HexMesh m = make_perturbed_grid(7, 3, 5, 0.7, 42);
  for (double& v : m.x) v = v * 0.1 + 1e-7;  // values without short decimal forms
  const std::string path = ::testing::TempDir() + "round.vtk";
  write_mesh(path, m, hex_scaled_jacobians(m));
  test::expect_same_mesh(read_mesh(path), m);
}

TEST(Writers, VtuHasPointsCellsAndScaledJacobian) {
  const HexMesh m = make_perturbed_grid(2, 3, 4, 0.2, 1);
  const std::string path = ::testing::TempDir() + "mesh.vtu";
  write_mesh(path, m, hex_scaled_jacobians(m));
  const std::string s = slurp(path);
  EXPECT_NE(s.find("NumberOfPoints=\"60\" NumberOfCells=\"24\""), std::string::npos);
  EXPECT_NE(s.find("Name=\"scaled_jacobian\""), std::string::npos);
  EXPECT_NE(s.find("Name=\"connectivity\""), std::string::npos);
  EXPECT_NE(s.find("</VTKFile>"), std::string::npos);
}

TEST(Writers, UnknownExtensionAndUnwritableFolderAreInputErrors) {
  const HexMesh m = make_perturbed_grid(1, 1, 1, 0, 1);
  EXPECT_THROW_MSG(write_mesh("/tmp/out.stl", m, {}), InputError,
                   "/tmp/out.stl: unknown output format '.stl' (use .vtk, .vtu, .exo or .e)");
  EXPECT_THROW_MSG(write_mesh("/nonexistent-dir/out.vtk", m, {}), InputError,
                   "/nonexistent-dir/out.vtk: cannot write here");
}

}  // namespace
}  // namespace hexsmooth
