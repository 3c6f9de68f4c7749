#pragma once

#include <chrono>

namespace hexsmooth {

// Seconds of wall time since t0 (phase timings in reports).
inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace hexsmooth
