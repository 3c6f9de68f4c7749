// host/util: small pieces every folder uses: the error types that map to exit codes, and timing.
#pragma once

#include <stdexcept>
#include <string>

namespace hexsmooth {

// Bad input from the user (a file, a value, an option): the CLI prints the message on one line and
// exits with code 2. The message names the file (and line) or the value.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// `mesh` wrote its mesh, but the mesh misses the quality bar (--min-quality, or an inverted hex).
constexpr int kExitBelowQualityBar = 3;

}  // namespace hexsmooth
