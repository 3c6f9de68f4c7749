#pragma once

#include <string>

#include "backend/backend.hpp"
#include "smooth/smooth_options.hpp"

namespace hexsmooth {

struct QualityArgs {
  std::string mesh;
  bool json = false;
  double threshold = 0.2;
  std::string histogram_svg;
};

struct DevicesArgs {
  bool json = false;
};

struct SmoothArgs {
  std::string input, output;
  SmoothOptions options;
  std::string method = "guarded";
  std::string backend = "auto";
  BackendChoice choice;
  bool checksum = false;
  bool quiet = false;
  std::string histogram_svg;
};

// Each returns the process exit code; bad input surfaces as InputError.
int run_quality(const QualityArgs& args);
int run_smooth(SmoothArgs args);
int run_devices(const DevicesArgs& args);

}  // namespace hexsmooth
