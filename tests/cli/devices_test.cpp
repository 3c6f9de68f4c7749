// `hexsmooth devices`, --backend and --device, with PoCL and with no OpenCL platform at all (the
// ICD loader pointed at an empty vendor folder).
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace hexsmooth {
namespace {

using test::run_cli;

const std::string kNoPlatform = "OCL_ICD_VENDORS=" + ::testing::TempDir() + "no_vendors";

class Devices : public ::testing::Test {
 protected:
  void SetUp() override {
    std::system(("mkdir -p " + ::testing::TempDir() + "no_vendors").c_str());
  }
  std::string in = test::mesquite("hex_5_tangled.vtk");
  std::string out = ::testing::TempDir() + "devices_out.vtk";
};

TEST_F(Devices, ListsPoclWithDoublePrecision) {
  const auto r = run_cli("devices");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Portable Computing Language"), std::string::npos) << r.output;
  const auto j = run_cli("devices --json");
  EXPECT_NE(j.output.find("\"fp64\": true"), std::string::npos) << j.output;
}

TEST_F(Devices, DefaultBackendIsOpenClWhereADeviceHasFp64) {
  const auto r = run_cli("smooth -q " + in + " -o " + out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("backend opencl"), std::string::npos) << r.output;
  const auto ref = run_cli("smooth -q " + in + " -o " + out + " --backend reference");
  EXPECT_NE(ref.output.find("backend reference"), std::string::npos) << ref.output;
}

TEST_F(Devices, OutOfRangeIndexExitsTwo) {
  const auto r = run_cli("smooth -q " + in + " -o " + out + " --device 99");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("device 99 does not exist"), std::string::npos) << r.output;
  const auto e = run_cli("smooth -q " + in + " -o " + out, "HEXSMOOTH_DEVICE=42");
  EXPECT_EQ(e.exit_code, 2) << e.output;
  EXPECT_NE(e.output.find("device 42 does not exist"), std::string::npos) << e.output;
  const auto bad = run_cli("smooth -q " + in + " -o " + out, "HEXSMOOTH_DEVICE=gpu");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("HEXSMOOTH_DEVICE=gpu: not a device index"), std::string::npos);
  const auto unknown = run_cli("smooth -q " + in + " -o " + out + " --backend cuda");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("--backend cuda: unknown backend"), std::string::npos);
}

TEST_F(Devices, NoPlatformFallsBackToReferenceWithANotice) {
  const auto list = run_cli("devices", kNoPlatform);
  EXPECT_EQ(list.exit_code, 0);
  EXPECT_NE(list.output.find("no OpenCL platform found"), std::string::npos) << list.output;
  const auto r = run_cli("smooth -q " + in + " -o " + out, kNoPlatform);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("hexsmooth: no OpenCL device with double precision found; using the "
                          "reference backend\n"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("backend reference"), std::string::npos);
  const auto forced = run_cli("smooth -q " + in + " -o " + out + " --backend opencl", kNoPlatform);
  EXPECT_EQ(forced.exit_code, 2) << forced.output;
  EXPECT_NE(forced.output.find("no OpenCL device found"), std::string::npos) << forced.output;
}

}  // namespace
}  // namespace hexsmooth
