// What every fuzz target shares: the input as a file (the readers take paths), and the rule that
// a reader may only succeed or throw InputError (exit 0 or 2). Anything else -- another exception,
// a crash, a sanitizer report, a hang -- is a finding: abort() makes libFuzzer keep the input.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "util/errors.hpp"

namespace hexsmooth::fuzz {

// One temporary file per process, rewritten for each input (in /dev/shm where there is one).
inline const std::string& input_path(const char* ext) {
  static const std::string path = [ext] {
    const char* dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    return std::string(dir) + "/hexsmooth-fuzz-" + std::to_string(getpid()) + ext;
  }();
  return path;
}

inline const std::string& write_input(const uint8_t* data, size_t size, const char* ext) {
  const std::string& path = input_path(ext);
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || (size > 0 && std::fwrite(data, 1, size, f) != size)) std::abort();  // data may be null
  std::fclose(f);
  return path;
}

// Runs the reader; InputError is the accepted way to say no.
template <typename F>
void expect_success_or_input_error(F&& read) {
  try {
    read();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: not an InputError: %s\n", e.what());
    std::abort();
  }
}

}  // namespace hexsmooth::fuzz
