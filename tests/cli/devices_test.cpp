// `hexsmooth devices`, --backend (auto, the default, and the explicit ones) and --device, with PoCL
// and with no OpenCL platform at all (the ICD loader pointed at an empty vendor folder).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "backend/backend.hpp"
#include "test_support.hpp"

namespace hexsmooth {
namespace {

using test::run_cli;

// The tests of auto's own choice run without a named device (scripts/gpu-check.sh sets one).
const std::string kUnnamed = "env -u HEXSMOOTH_DEVICE";
const std::string kNoPlatform =
    kUnnamed + " OCL_ICD_VENDORS=" + ::testing::TempDir() + "no_vendors";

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

// --backend auto (the default) on this machine, whose only device is PoCL's CPU: the reference
// backend, and the summary says why. A mesh under the threshold never asks for a device; one
// over it finds no GPU with fp64. An explicit --backend opencl still runs OpenCL on PoCL.
TEST_F(Devices, AutoPicksReferenceWithoutAGpuAndSaysSo) {
  if (run_cli("devices --json").output.find("\"type\": \"GPU\", \"fp64\": true") !=
      std::string::npos)
    GTEST_SKIP() << "this machine has an OpenCL GPU with fp64 (auto may run OpenCL here)";
  const auto r = run_cli("smooth -q " + in + " -o " + out, kUnnamed);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("backend reference (auto: 125 hexes, OpenCL only from " +
                          std::to_string(kAutoOpenClMinHexes) + " on a GPU)"),
            std::string::npos)
      << r.output;
  const std::string dir = test::fresh_dir("devices_auto");
  const auto gen = run_cli("mesh -q --cells 48 --no-smooth -o " + dir + "/big.vtk");
  ASSERT_EQ(gen.exit_code, 0) << gen.output;
  ASSERT_NE(gen.output.find("27392 hexes"), std::string::npos) << gen.output;
  static_assert(kAutoOpenClMinHexes <= 27392, "the big mesh must be over the threshold");
  const std::string quick = " --method paper --laplace-iters 1 --opt-iters 1 -q -o " + out;
  const auto big = run_cli("smooth " + dir + "/big.vtk" + quick, kUnnamed);
  EXPECT_EQ(big.exit_code, 0) << big.output;
  EXPECT_NE(big.output.find("backend reference (auto: no OpenCL GPU with fp64)"), std::string::npos)
      << big.output;
  const auto json =
      test::json_line(run_cli("mesh --cells 8 --json -o " + dir + "/small.vtu", kUnnamed).output);
  EXPECT_EQ(json["backend"], "reference");
  EXPECT_EQ(json["backend_reason"], "auto: 284 hexes, OpenCL only from " +
                                        std::to_string(kAutoOpenClMinHexes) + " on a GPU");
  const auto cl = run_cli("smooth -q " + in + " -o " + out + " --backend opencl");
  EXPECT_NE(cl.output.find("backend opencl,"), std::string::npos) << cl.output;
  const auto ref = run_cli("smooth -q " + in + " -o " + out + " --backend reference");
  EXPECT_NE(ref.output.find("backend reference,"), std::string::npos) << ref.output;
}

// The choice changes the speed only: auto writes the bytes both explicit backends write.
TEST_F(Devices, AutoWritesTheBytesOfBothBackends) {
  const std::string dir = test::fresh_dir("devices_same_bytes");
  std::string bytes[3];
  const char* backends[] = {"auto", "reference", "opencl"};
  for (int i = 0; i < 3; ++i) {
    const std::string path = dir + "/" + backends[i] + ".vtu";
    const auto r = run_cli("mesh -q " + test::example("bracket") + " --cells 16 --backend " +
                           backends[i] + " -o " + path);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    bytes[i] = test::slurp(path);
  }
  ASSERT_GT(bytes[0].size(), 1000u);
  for (int i = 1; i < 3; ++i) {
    ASSERT_EQ(bytes[0].size(), bytes[i].size()) << backends[i];
    EXPECT_EQ(std::memcmp(bytes[0].data(), bytes[i].data(), bytes[0].size()), 0) << backends[i];
  }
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
  for (const char* backend : {"opencl", "auto"}) {  // auto checks a named device too
    const auto named =
        run_cli("smooth -q " + in + " -o " + out + " --backend " + backend + " --device 99");
    EXPECT_EQ(named.exit_code, 2) << backend << ": " << named.output;
    EXPECT_NE(named.output.find("device 99 does not exist"), std::string::npos) << named.output;
  }
}

TEST_F(Devices, UnknownBackendExitsTwoWithOneLine) {
  for (const std::string& command : {"smooth -q " + in, std::string("mesh -q --cells 8")}) {
    const auto unknown = run_cli(command + " -o " + out + " --backend cuda");
    EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
    EXPECT_EQ(std::count(unknown.output.begin(), unknown.output.end(), '\n'), 1) << unknown.output;
    EXPECT_NE(
        unknown.output.find("--backend cuda: unknown backend (use opencl, reference or auto)"),
        std::string::npos)
        << unknown.output;
  }
}

TEST_F(Devices, NoPlatformRunsReferenceUnlessOpenClIsAsked) {
  const auto list = run_cli("devices", kNoPlatform);
  EXPECT_EQ(list.exit_code, 0);
  EXPECT_NE(list.output.find("no OpenCL platform found"), std::string::npos) << list.output;
  const auto r = run_cli("smooth -q " + in + " -o " + out, kNoPlatform);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("backend reference (auto: "), std::string::npos) << r.output;
  const auto forced = run_cli("smooth -q " + in + " -o " + out + " --backend opencl", kNoPlatform);
  EXPECT_EQ(forced.exit_code, 2) << forced.output;
  EXPECT_NE(forced.output.find("no OpenCL device found"), std::string::npos) << forced.output;
}

}  // namespace
}  // namespace hexsmooth
