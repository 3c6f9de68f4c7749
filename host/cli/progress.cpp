#include "cli/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace hexsmooth {

Progress::Progress(bool enabled)
    : enabled_(enabled), tty_(isatty(fileno(stderr)) != 0), last_print_() {}

void Progress::update(const std::string& line) {
  if (!enabled_) return;
  last_ = line;
  last_printed_ = false;
  const auto now = std::chrono::steady_clock::now();
  if (tty_) {
    std::fprintf(stderr, "\r\033[K%s", line.c_str());
    last_printed_ = true;
  } else if (now - last_print_ >= std::chrono::seconds(1)) {
    std::fprintf(stderr, "%s\n", line.c_str());
    last_print_ = now;
    last_printed_ = true;
  } else {
    return;
  }
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_ || last_.empty()) return;
  if (tty_)
    std::fprintf(stderr, "\n");
  else if (!last_printed_)
    std::fprintf(stderr, "%s\n", last_.c_str());
  last_.clear();
  last_printed_ = true;
}

}  // namespace hexsmooth
