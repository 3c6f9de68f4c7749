// OpenCL errors name the call and the status: the status names of OpenCL 1.2, the error helper,
// real failing calls on the test device (a bad argument index, a work-group the device refuses),
// and a kernel bound with the wrong number of arguments.
#include "backend/opencl/cl_errors.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "backend/opencl/devices.hpp"
#include "test_support.hpp"

namespace hexsmooth {
namespace {

TEST(OpenClErrors, EveryOpenCl12StatusHasItsName) {
  std::set<std::string> names;
  for (cl_int s = 0; s >= -19; --s) names.insert(cl_status_name(s));
  for (cl_int s = -30; s >= -68; --s) names.insert(cl_status_name(s));
  EXPECT_EQ(names.size(), 20u + 39u);  // all different
  for (const std::string& n : names) EXPECT_EQ(n.rfind("CL_", 0), 0u) << n;
  EXPECT_STREQ(cl_status_name(CL_SUCCESS), "CL_SUCCESS");
  EXPECT_STREQ(cl_status_name(-5), "CL_OUT_OF_RESOURCES");
  EXPECT_STREQ(cl_status_name(-54), "CL_INVALID_WORK_GROUP_SIZE");
  EXPECT_STREQ(cl_status_name(-68), "CL_INVALID_DEVICE_PARTITION_COUNT");
  EXPECT_STREQ(cl_status_name(-1001), "CL_PLATFORM_NOT_FOUND_KHR");
  for (cl_int unknown : {-20, -29, -69, 1, -9999})
    EXPECT_STREQ(cl_status_name(unknown), "unknown OpenCL status");
}

TEST(OpenClErrors, CheckNamesTheCallAndTheStatus) {
  EXPECT_NO_THROW(cl_check(CL_SUCCESS, "clFinish"));
  EXPECT_THROW_MSG(cl_check(CL_OUT_OF_RESOURCES, "clFinish"), OpenClError,
                   "OpenCL clFinish failed: CL_OUT_OF_RESOURCES (-5)");
  try {
    cl_check(CL_INVALID_VALUE, "clGetDeviceInfo");
  } catch (const OpenClError& e) {
    EXPECT_EQ(e.status, CL_INVALID_VALUE);
  }
  // An error of the C++ bindings (the call only) gets its status added.
  EXPECT_THROW_MSG(
      with_cl_status([]() -> int { throw cl::Error(CL_INVALID_KERNEL, "clSetKernelArg"); }),
      OpenClError, "OpenCL clSetKernelArg failed: CL_INVALID_KERNEL (-48)");
}

TEST(OpenClErrors, FailingCallsOnTheDeviceNameCallKernelAndStatus) {
  ASSERT_TRUE(have_fp64_device()) << "the tests need an OpenCL fp64 device (PoCL)";
  const auto rt = open_device(-1);
  const ClKernel& k = rt->kernels.commit;
  EXPECT_EQ(k.name, "hs_commit");
  // x, y, z, nx, ny, nz, set_nodes, set_begin, set_count, changed, tick, copy
  EXPECT_EQ(k.num_args, 12u);
  // A deliberately bad argument: an index past the kernel's last.
  EXPECT_THROW_MSG(set_kernel_arg(k, 99, 1), OpenClError,
                   "clSetKernelArg(hs_commit, argument 99) failed: CL_INVALID_ARG_INDEX");
  // A work-group larger than the device allows.
  const std::vector<double> xs(16, 0.0);
  const std::vector<int> nodes(16, 0);
  const cl::Buffer b = make_buffer(rt->context, 8 * xs.size(), xs.data());
  const cl::Buffer n = make_buffer(rt->context, 4 * nodes.size(), nodes.data());
  bind(k, b, b, b, b, b, b, n, 0, 16, n, 1, 1);
  const size_t too_big = 4 * std::max(rt->info.max_work_group, k.max_work_group);
  EXPECT_THROW_MSG(launch(rt->queue, k, too_big, too_big), OpenClError,
                   "clEnqueueNDRangeKernel(hs_commit) failed: CL_INVALID_WORK_");
  // The wrong number of arguments never reaches the device.
  EXPECT_THROW_MSG(bind(k, b, b, b), std::logic_error,
                   "hs_commit: 3 arguments bound, the kernel takes 12");
}

}  // namespace
}  // namespace hexsmooth
