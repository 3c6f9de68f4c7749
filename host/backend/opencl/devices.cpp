#include "backend/opencl/devices.hpp"

#include <cstdlib>
#include <map>
#include <mutex>

#include "util/errors.hpp"

namespace hexsmooth {

extern const char* const kKernelSource;

namespace {

std::string device_type(cl_device_type t) {
  if (t & CL_DEVICE_TYPE_GPU) return "GPU";
  if (t & CL_DEVICE_TYPE_CPU) return "CPU";
  if (t & CL_DEVICE_TYPE_ACCELERATOR) return "accelerator";
  return "other";
}

// Compiles the embedded kernels; a failure carries the build log.
cl::Program build_program(const cl::Context& context, const cl::Device& device) {
  cl::Program program(context, std::string(kKernelSource));
  try {
    program.build({device}, "");  // no fast-math or mad flags: IEEE results, same bits as the host
  } catch (const cl::Error& e) {
    throw std::runtime_error("OpenCL kernel build failed on " + device.getInfo<CL_DEVICE_NAME>() +
                             " (" + cl_status_name(e.err()) + "):\n" +
                             program.getBuildInfo<CL_PROGRAM_BUILD_LOG>(device));
  }
  return program;
}

}  // namespace

std::vector<DeviceInfo> list_devices() {
  std::vector<DeviceInfo> out;
  // PoCL's default work-group vectorizer makes these gather-heavy kernels about 2x slower on CPUs
  // than plain work-item loops (measured in bench/README.md); ask for loops unless the user chose.
  // Other platforms ignore the variable, and the results are the same bits either way.
  setenv("POCL_WORK_GROUP_METHOD", "loops", /*overwrite=*/0);
  std::vector<cl::Platform> platforms;
  try {
    cl::Platform::get(&platforms);
  } catch (const cl::Error&) {
    return out;  // CL_PLATFORM_NOT_FOUND_KHR: no OpenCL here
  }
  for (const cl::Platform& p : platforms) {
    std::vector<cl::Device> devices;
    try {
      p.getDevices(CL_DEVICE_TYPE_ALL, &devices);
    } catch (const cl::Error&) {
      continue;
    }
    for (const cl::Device& d : devices)
      with_cl_status([&] {
        DeviceInfo info;
        info.index = static_cast<int>(out.size());
        info.platform = p.getInfo<CL_PLATFORM_NAME>();
        info.name = d.getInfo<CL_DEVICE_NAME>();
        info.type = device_type(d.getInfo<CL_DEVICE_TYPE>());
        info.fp64 = d.getInfo<CL_DEVICE_EXTENSIONS>().find("cl_khr_fp64") != std::string::npos;
        info.compute_units = d.getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>();
        info.global_mem = d.getInfo<CL_DEVICE_GLOBAL_MEM_SIZE>();
        info.max_work_group = d.getInfo<CL_DEVICE_MAX_WORK_GROUP_SIZE>();
        info.device = d;
        out.push_back(info);
      });
  }
  return out;
}

bool have_fp64_device() {
  for (const DeviceInfo& d : list_devices())
    if (d.fp64) return true;
  return false;
}

std::vector<int> fp64_gpus(const std::vector<DeviceInfo>& devices) {
  std::vector<int> out;
  for (const DeviceInfo& d : devices)
    if (d.type == "GPU" && d.fp64) out.push_back(d.index);
  return out;
}

int named_device(int index, const std::vector<DeviceInfo>& devices) {
  if (index < 0) {
    const char* env = std::getenv("HEXSMOOTH_DEVICE");
    if (!env) return -1;
    char* end = nullptr;
    const long v = std::strtol(env, &end, 10);
    if (!*env || *end || v < 0)
      throw InputError(std::string("HEXSMOOTH_DEVICE=") + env + ": not a device index");
    index = static_cast<int>(v);
  }
  if (index >= static_cast<int>(devices.size()))
    throw InputError("device " + std::to_string(index) + " does not exist: there are " +
                     std::to_string(devices.size()) + " OpenCL device(s) (see hexsmooth devices)");
  return index;
}

std::shared_ptr<ClRuntime> open_device(int index) {
  static std::mutex mutex;
  static std::map<int, std::shared_ptr<ClRuntime>> cache;
  const std::vector<DeviceInfo> devices = list_devices();
  if (devices.empty())
    throw InputError("no OpenCL device found (no platform; see hexsmooth devices)");
  index = named_device(index, devices);
  if (index < 0) {
    for (const DeviceInfo& d : devices)
      if (d.fp64) {
        index = d.index;
        break;
      }
    if (index < 0) throw InputError("no OpenCL device supports double precision (cl_khr_fp64)");
  }
  const DeviceInfo& info = devices[index];
  if (!info.fp64)
    throw InputError("device " + std::to_string(index) + " (" + info.name +
                     ") has no double precision (cl_khr_fp64); hexsmooth needs it");
  std::lock_guard<std::mutex> lock(mutex);
  auto& rt = cache[index];
  if (!rt) {
    auto fresh = std::make_shared<ClRuntime>();
    fresh->info = info;
    with_cl_status([&] {
      fresh->context = cl::Context(info.device);
      fresh->queue = cl::CommandQueue(fresh->context, info.device);
      fresh->program = build_program(fresh->context, info.device);
    });
    fresh->kernels = KernelSet::create(fresh->program, info.device);
    rt = fresh;
  }
  return rt;
}

}  // namespace hexsmooth
