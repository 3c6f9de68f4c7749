// host/backend/opencl: the smoother's kernels, created once per program and kept with the
// runtime, and the two things done with them: setting a kernel's whole argument list in one call,
// in the order of its signature, and launching it. Every OpenCL status is checked (cl_errors.hpp).
#pragma once

#include <string>
#include <vector>

#include "backend/opencl/cl_errors.hpp"

namespace hexsmooth {

// One kernel of the program with what is looked up once: its name, its argument count and the
// largest work-group it accepts on the runtime's device.
struct ClKernel {
  cl::Kernel kernel;
  std::string name;
  cl_uint num_args = 0;
  size_t max_work_group = 0;  // CL_KERNEL_WORK_GROUP_SIZE
};

// The kernels of kernels/*.cl that the backend launches.
struct KernelSet {
  ClKernel laplace_plain, laplace_smart, commit;       // laplace.cl
  ClKernel pack_nodes, unpack_nodes;                   // laplace.cl (ghost exchange)
  ClKernel gradient, line_search, begin_optimization;  // optimize.cl
  ClKernel hex_quality, mark_touching, mark_targets;   // quality.cl
  size_t max_work_group() const;                       // what every kernel accepts

  static KernelSet create(const cl::Program& program, const cl::Device& device);
};

ClKernel make_kernel(const cl::Program& program, const cl::Device& device, const char* name);

// Local memory of this many bytes, as a kernel argument.
struct LocalBytes {
  size_t bytes;
};

// Throws the OpenClError of a failed clSetKernelArg (the kernel, the argument, the status).
[[noreturn]] void throw_arg_error(const ClKernel& k, cl_uint index, cl_int status);

// One argument (inline: a launch sets up to 29 of them).
inline void set_kernel_arg(const ClKernel& k, cl_uint index, size_t size, const void* value) {
  const cl_int status = clSetKernelArg(k.kernel(), index, size, value);
  if (status != CL_SUCCESS) throw_arg_error(k, index, status);
}
inline void set_kernel_arg(const ClKernel& k, cl_uint index, const cl::Buffer& b) {
  const cl_mem mem = b();
  set_kernel_arg(k, index, sizeof mem, &mem);
}
inline void set_kernel_arg(const ClKernel& k, cl_uint index, int v) {
  const cl_int value = v;
  set_kernel_arg(k, index, sizeof value, &value);
}
inline void set_kernel_arg(const ClKernel& k, cl_uint index, double v) {
  const cl_double value = v;
  set_kernel_arg(k, index, sizeof value, &value);
}
inline void set_kernel_arg(const ClKernel& k, cl_uint index, LocalBytes local) {
  set_kernel_arg(k, index, local.bytes, nullptr);
}
// Throws std::logic_error naming the kernel when a bind gives the wrong number of arguments.
void check_arg_count(const ClKernel& k, size_t given);

// Sets the whole argument list of k, in the order of its signature; the count must be the
// signature's.
template <typename... Args>
void bind(const ClKernel& k, const Args&... args) {
  check_arg_count(k, sizeof...(args));
  cl_uint i = 0;
  (set_kernel_arg(k, i++, args), ...);
}

// Launches k over `count` work-items rounded up to whole work-groups of wg; returns the group
// count (0 launches nothing).
size_t launch(const cl::CommandQueue& queue, const ClKernel& k, size_t count, size_t wg);

// Blocking transfers between the host and a buffer, and a copy between buffers, checked.
void read_buffer(const cl::CommandQueue& queue, const cl::Buffer& b, size_t offset, size_t bytes,
                 void* out);
void write_buffer(const cl::CommandQueue& queue, const cl::Buffer& b, size_t bytes, const void* in);
void copy_buffer(const cl::CommandQueue& queue, const cl::Buffer& from, const cl::Buffer& to,
                 size_t bytes);
// A read-write buffer of `bytes` initialised from host.
cl::Buffer make_buffer(const cl::Context& context, size_t bytes, const void* host);

}  // namespace hexsmooth
