// kernels/common/triangle_geometry.h compiled as OpenCL C 1.2 gives the host's bits: every query
// of triangle_queries.h at odd point counts on generated and real surfaces, compared with memcmp.
// Skipped where no OpenCL device has fp64.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>

#include "backend/opencl/devices.hpp"
#include "geometry/stl_shapes.hpp"
#include "geometry/triangle_surface.hpp"
#include "test_support.hpp"

extern "C" {
#include "geometry/triangle_queries.h"
}

namespace hexsmooth {
namespace {

// The headers as one OpenCL source, their own #include lines dropped (they come in order).
std::string kernel_source() {
  std::string src;
  for (const char* path : {"/kernels/common/hs_portable.h", "/kernels/common/triangle_geometry.h",
                           "/tests/geometry/triangle_queries.h"}) {
    std::istringstream in(test::slurp(std::string(HEXSMOOTH_SOURCE_DIR) + path));
    for (std::string line; std::getline(in, line);)
      if (line.rfind("#include \"", 0) != 0) src += line + "\n";
  }
  return src + R"CL(
__kernel void tri_queries(__global const double *reals, __global const int *ints,
                          __global const double *points, int n, __global double *out,
                          __global int *iout) {
  const int i = get_global_id(0);
  if (i >= n) return;
  const double p[3] = {points[3 * i], points[3 * i + 1], points[3 * i + 2]};
  double o[HS_TRI_TEST_REALS];
  int io[HS_TRI_TEST_INTS];
  hs_tri_test_queries(reals, ints, p, i, o, io);
  for (int k = 0; k < HS_TRI_TEST_REALS; ++k) out[HS_TRI_TEST_REALS * i + k] = o[k];
  for (int k = 0; k < HS_TRI_TEST_INTS; ++k) iout[HS_TRI_TEST_INTS * i + k] = io[k];
}
)CL";
}

template <class T>
cl::Buffer buffer_of(const cl::Context& ctx, const std::vector<T>& v) {
  return cl::Buffer(ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, v.size() * sizeof(T),
                    const_cast<T*>(v.data()));
}

std::vector<double> points_around(const TriangleSurface& s, int n) {
  std::vector<double> p(3 * n);
  const auto lo = s.lo(), hi = s.hi();
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a)
      p[3 * i + a] =
          lo[a] + (hi[a] - lo[a]) * (1.3 * std::fmod(0.618034 * (3 * i + a + 1), 1.0) - 0.15);
  return p;
}

TEST(TriangleGeometryOpenCl, DeviceGivesTheHostsBits) {
  const DeviceInfo* device = nullptr;
  const std::vector<DeviceInfo> devices = list_devices();
  for (const DeviceInfo& d : devices)
    if (d.fp64 && !device) device = &d;
  if (!device) GTEST_SKIP() << "no OpenCL device with fp64";
  const cl::Context ctx(device->device);
  cl::Program program(ctx, kernel_source());
  try {
    program.build({device->device}, "-cl-std=CL1.2");
  } catch (const cl::Error&) {
    FAIL() << program.getBuildInfo<CL_PROGRAM_BUILD_LOG>(device->device);
  }
  const cl::CommandQueue queue(ctx, device->device);
  cl::Kernel kernel(program, "tri_queries");

  const std::string dir = std::string(HEXSMOOTH_DATA_DIR) + "/stl/";
  const double lo[3] = {0, 0, 0}, hi[3] = {1, 2, 0.5};
  const TriangleSurface surfaces[] = {
      TriangleSurface(parse_stl(test::binary_stl(test::box_facets(lo, hi)), "box.stl")),
      TriangleSurface(parse_stl(test::binary_stl(test::cylinder_facets(1, 2, 31)), "cyl.stl")),
      TriangleSurface(read_stl(dir + "bunny_3K.stl")),
      TriangleSurface(read_stl(dir + "example016.stl")),
      TriangleSurface(read_stl(dir + "NO_PRINT_feeder_guide_arm.stl"))};
  for (const TriangleSurface& s : surfaces) {
    for (int n : {7, 93}) {
      const std::vector<double> points = points_around(s, n);
      std::vector<double> out(HS_TRI_TEST_REALS * n), host(out.size());
      std::vector<int> iout(HS_TRI_TEST_INTS * n), ihost(iout.size());
      for (int i = 0; i < n; ++i)
        hs_tri_test_queries(s.reals().data(), s.ints().data(), &points[3 * i], i,
                            &host[HS_TRI_TEST_REALS * i], &ihost[HS_TRI_TEST_INTS * i]);
      cl::Buffer reals = buffer_of(ctx, s.reals()), ints = buffer_of(ctx, s.ints());
      cl::Buffer pts = buffer_of(ctx, points);
      cl::Buffer dout(ctx, CL_MEM_WRITE_ONLY, out.size() * sizeof(double));
      cl::Buffer diout(ctx, CL_MEM_WRITE_ONLY, iout.size() * sizeof(int));
      kernel.setArg(0, reals), kernel.setArg(1, ints), kernel.setArg(2, pts);
      kernel.setArg(3, n), kernel.setArg(4, dout), kernel.setArg(5, diout);
      queue.enqueueNDRangeKernel(kernel, cl::NullRange, cl::NDRange(n), cl::NullRange);
      queue.enqueueReadBuffer(dout, CL_TRUE, 0, out.size() * sizeof(double), out.data());
      queue.enqueueReadBuffer(diout, CL_TRUE, 0, iout.size() * sizeof(int), iout.data());
      EXPECT_EQ(iout, ihost);
      EXPECT_GE(std::count(ihost.begin(), ihost.end(), 1), 3 * n);  // the queries found things
      EXPECT_TRUE(test::same_bits(out, host)) << s.report().summary() << ", " << n << " points";
    }
  }
}

}  // namespace
}  // namespace hexsmooth
