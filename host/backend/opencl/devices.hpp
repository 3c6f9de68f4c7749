#pragma once

#include <memory>
#include <string>
#include <vector>

#include "backend/opencl/cl.hpp"
#include "backend/opencl/kernels.hpp"

namespace hexsmooth {

struct DeviceInfo {
  int index = 0;  // position in the flat list over all platforms
  std::string platform, name, type;
  bool fp64 = false;
  unsigned compute_units = 0;
  unsigned long long global_mem = 0;
  size_t max_work_group = 0;
  cl::Device device;
};

// Every OpenCL device of every platform, in platform then device order. Empty when the machine
// has no OpenCL platform (the ICD loader finds no vendor).
std::vector<DeviceInfo> list_devices();

// A device with its context, queue, compiled program and the program's kernels, built once per
// process and device. The backends set a kernel's arguments before each launch of it.
struct ClRuntime {
  DeviceInfo info;
  cl::Context context;
  cl::CommandQueue queue;
  cl::Program program;
  KernelSet kernels;
};

// The runtime for a device index (-1: HEXSMOOTH_DEVICE, else the first fp64 device). Throws
// InputError for an index out of range or a device without cl_khr_fp64, OpenClError (the call
// and its status) where OpenCL fails.
std::shared_ptr<ClRuntime> open_device(int index);

// True when some device has fp64 (what the default backend choice asks).
bool have_fp64_device();

}  // namespace hexsmooth
