// host/cli: the hexsmooth command line: option parsing (CLI11), the commands, progress and exit
// codes (0 success, 2 bad input, 1 failure).
#pragma once

#include <chrono>
#include <string>

namespace hexsmooth {

// Progress of long work on stderr: one updating line on a terminal, plain lines (at most one a
// second, plus each phase's last) when stderr is a file or pipe.
class Progress {
 public:
  explicit Progress(bool enabled);
  void update(const std::string& line);
  // Ends the current line of work: its last update stays on screen (or is printed if it was not).
  void finish();

 private:
  bool enabled_, tty_;
  std::string last_;
  bool last_printed_ = true;
  std::chrono::steady_clock::time_point last_print_;
};

}  // namespace hexsmooth
