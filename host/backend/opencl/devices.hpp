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

// True when some device has fp64 (what the OpenCL tests and the kernel benchmark ask).
bool have_fp64_device();

// The indices of the GPUs (CL_DEVICE_TYPE_GPU) with cl_khr_fp64 among `devices`, in list order:
// the devices --backend auto would run OpenCL on.
std::vector<int> fp64_gpus(const std::vector<DeviceInfo>& devices);

// The device the user named: `index` (--device) when >= 0, else HEXSMOOTH_DEVICE, else -1.
// InputError for a HEXSMOOTH_DEVICE that is not an index, or an index beyond `devices`.
int named_device(int index, const std::vector<DeviceInfo>& devices);

}  // namespace hexsmooth
