#include "backend/opencl/kernels.hpp"

#include <algorithm>

namespace hexsmooth {

ClKernel make_kernel(const cl::Program& program, const cl::Device& device, const char* name) {
  cl_int status = CL_SUCCESS;
  ClKernel k;
  k.name = name;
  cl_kernel raw = clCreateKernel(program(), name, &status);
  cl_check(status, std::string("clCreateKernel(") + name + ")");
  k.kernel = cl::Kernel(raw);  // takes the reference clCreateKernel returned
  cl_check(clGetKernelInfo(raw, CL_KERNEL_NUM_ARGS, sizeof k.num_args, &k.num_args, nullptr),
           "clGetKernelInfo(" + k.name + ", CL_KERNEL_NUM_ARGS)");
  cl_check(clGetKernelWorkGroupInfo(raw, device(), CL_KERNEL_WORK_GROUP_SIZE,
                                    sizeof k.max_work_group, &k.max_work_group, nullptr),
           "clGetKernelWorkGroupInfo(" + k.name + ", CL_KERNEL_WORK_GROUP_SIZE)");
  return k;
}

KernelSet KernelSet::create(const cl::Program& p, const cl::Device& d) {
  KernelSet s;
  s.laplace_plain = make_kernel(p, d, "hs_laplace_plain");
  s.laplace_smart = make_kernel(p, d, "hs_laplace_smart");
  s.commit = make_kernel(p, d, "hs_commit");
  s.pack_nodes = make_kernel(p, d, "hs_pack_nodes");
  s.unpack_nodes = make_kernel(p, d, "hs_unpack_nodes");
  s.gradient = make_kernel(p, d, "hs_gradient");
  s.line_search = make_kernel(p, d, "hs_line_search");
  s.begin_optimization = make_kernel(p, d, "hs_begin_optimization");
  s.hex_quality = make_kernel(p, d, "hs_hex_quality");
  s.mark_touching = make_kernel(p, d, "hs_mark_touching");
  s.mark_targets = make_kernel(p, d, "hs_mark_targets");
  return s;
}

size_t KernelSet::max_work_group() const {
  size_t most = SIZE_MAX;
  for (const ClKernel* k :
       {&laplace_plain, &laplace_smart, &commit, &pack_nodes, &unpack_nodes, &gradient,
        &line_search, &begin_optimization, &hex_quality, &mark_touching, &mark_targets})
    most = std::min(most, k->max_work_group);
  return most;
}

void throw_arg_error(const ClKernel& k, cl_uint index, cl_int status) {
  throw OpenClError("clSetKernelArg(" + k.name + ", argument " + std::to_string(index) + ")",
                    status);
}

void check_arg_count(const ClKernel& k, size_t given) {
  if (given != k.num_args)
    throw std::logic_error(k.name + ": " + std::to_string(given) + " arguments bound, the kernel " +
                           "takes " + std::to_string(k.num_args));
}

size_t launch(const cl::CommandQueue& queue, const ClKernel& k, size_t count, size_t wg) {
  const size_t groups = (count + wg - 1) / wg;
  if (groups == 0) return 0;  // a rank's part can be empty (a grid block outside the part)
  const size_t global = groups * wg;
  const cl_int status =
      clEnqueueNDRangeKernel(queue(), k.kernel(), 1, nullptr, &global, &wg, 0, nullptr, nullptr);
  if (status != CL_SUCCESS) throw OpenClError("clEnqueueNDRangeKernel(" + k.name + ")", status);
  return groups;
}

void read_buffer(const cl::CommandQueue& queue, const cl::Buffer& b, size_t offset, size_t bytes,
                 void* out) {
  cl_check(clEnqueueReadBuffer(queue(), b(), CL_TRUE, offset, bytes, out, 0, nullptr, nullptr),
           "clEnqueueReadBuffer");
}

void write_buffer(const cl::CommandQueue& queue, const cl::Buffer& b, size_t bytes,
                  const void* in) {
  cl_check(clEnqueueWriteBuffer(queue(), b(), CL_TRUE, 0, bytes, in, 0, nullptr, nullptr),
           "clEnqueueWriteBuffer");
}

void copy_buffer(const cl::CommandQueue& queue, const cl::Buffer& from, const cl::Buffer& to,
                 size_t bytes) {
  cl_check(clEnqueueCopyBuffer(queue(), from(), to(), 0, 0, bytes, 0, nullptr, nullptr),
           "clEnqueueCopyBuffer");
}

cl::Buffer make_buffer(const cl::Context& context, size_t bytes, const void* host) {
  cl_int status = CL_SUCCESS;
  cl_mem mem = clCreateBuffer(context(), CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, bytes,
                              const_cast<void*>(host), &status);
  cl_check(status, "clCreateBuffer(" + std::to_string(bytes) + " bytes)");
  return cl::Buffer(mem);
}

}  // namespace hexsmooth
