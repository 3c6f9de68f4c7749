// --backend auto's rule (opencl_pays_off) as a table, and resolve_backend on this machine: where
// the only OpenCL device is PoCL's CPU, auto is the reference backend at every size.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "backend/backend.hpp"
#include "backend/opencl/devices.hpp"

namespace hexsmooth {
namespace {

struct RuleCase {
  bool fp64_gpu;
  int64_t hexes;
  bool opencl;
};

TEST(BackendRule, OpenClOnlyOnAGpuWithFp64FromTheThreshold) {
  const int64_t t = kAutoOpenClMinHexes;
  const RuleCase cases[] = {
      {false, 0, false},   {false, t, false},    {false, 100 * t, false}, {true, 0, false},
      {true, 1800, false}, {true, t - 1, false}, {true, t, true},         {true, 100 * t, true},
  };
  for (const RuleCase& c : cases)
    EXPECT_EQ(opencl_pays_off(c.fp64_gpu, c.hexes), c.opencl)
        << "gpu " << c.fp64_gpu << ", " << c.hexes << " hexes";
}

// Auto's choice among all devices, none named (scripts/gpu-check.sh names one for the others).
class UnnamedDevice {
 public:
  UnnamedDevice() {
    if (const char* v = std::getenv("HEXSMOOTH_DEVICE")) saved_ = v, had_ = true;
    unsetenv("HEXSMOOTH_DEVICE");
  }
  ~UnnamedDevice() {
    if (had_) setenv("HEXSMOOTH_DEVICE", saved_.c_str(), 1);
  }

 private:
  std::string saved_;
  bool had_ = false;
};

TEST(BackendRule, AutoIsReferenceWithoutAGpuAndSaysWhy) {
  const UnnamedDevice unnamed;
  const std::vector<int> gpus = fp64_gpus(list_devices());
  const ResolvedBackend small = resolve_backend({BackendKind::kAuto}, 1800, one_rank());
  EXPECT_EQ(small.choice.kind, BackendKind::kReference);
  EXPECT_EQ(small.reason, "auto: 1800 hexes, OpenCL only from " +
                              std::to_string(kAutoOpenClMinHexes) + " on a GPU");
  const ResolvedBackend big =
      resolve_backend({BackendKind::kAuto}, 10 * kAutoOpenClMinHexes, one_rank());
  if (!gpus.empty()) {  // a machine with a GPU (scripts/gpu-check.sh): OpenCL on the first
    EXPECT_EQ(big.choice.kind, BackendKind::kOpenCl);
    EXPECT_EQ(big.choice.device, gpus[0]);
    EXPECT_EQ(big.reason, "auto: " + std::to_string(10 * kAutoOpenClMinHexes) + " hexes on a GPU");
    return;
  }
  EXPECT_EQ(big.choice.kind, BackendKind::kReference);
  EXPECT_EQ(big.reason, "auto: no OpenCL GPU with fp64");
}

TEST(BackendRule, ExplicitKindsPassThrough) {
  for (BackendKind kind : {BackendKind::kReference, BackendKind::kOpenCl}) {
    const ResolvedBackend r = resolve_backend({kind, 3, 7}, 10 * kAutoOpenClMinHexes, one_rank());
    EXPECT_EQ(r.choice.kind, kind);
    EXPECT_EQ(r.choice.device, 3);
    EXPECT_EQ(r.choice.work_group_size, 7);
    EXPECT_EQ(r.reason, "");
  }
}

}  // namespace
}  // namespace hexsmooth
