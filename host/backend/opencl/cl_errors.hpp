// host/backend/opencl: OpenCL statuses by name, and the error every failing OpenCL call of the
// backend throws: it names the call (with the kernel where there is one) and the status, e.g.
//   OpenCL clEnqueueNDRangeKernel(hs_laplace_plain) failed: CL_OUT_OF_RESOURCES (-5)
#pragma once

#include <stdexcept>
#include <string>

#include "backend/opencl/cl.hpp"

namespace hexsmooth {

// The name of an OpenCL status: every code of OpenCL 1.2 (CL_SUCCESS, CL_DEVICE_NOT_FOUND ..
// CL_KERNEL_ARG_INFO_NOT_AVAILABLE, CL_INVALID_VALUE .. CL_INVALID_DEVICE_PARTITION_COUNT) and
// CL_PLATFORM_NOT_FOUND_KHR; "unknown OpenCL status" for any other.
const char* cl_status_name(cl_int status);

struct OpenClError : std::runtime_error {
  OpenClError(const std::string& call, cl_int status);
  cl_int status;
};

// Throws OpenClError naming the call unless status is CL_SUCCESS.
inline void cl_check(cl_int status, const char* call) {
  if (status != CL_SUCCESS) throw OpenClError(call, status);
}
inline void cl_check(cl_int status, const std::string& call) {
  if (status != CL_SUCCESS) throw OpenClError(call, status);
}

// Runs f, whose calls into the OpenCL C++ bindings throw cl::Error naming only the call, and
// throws such an error again as an OpenClError with its status.
template <typename F>
auto with_cl_status(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const cl::Error& e) {
    throw OpenClError(e.what(), e.err());
  }
}

}  // namespace hexsmooth
