// Outputs are written to a temporary file beside the target and renamed into place, so a reader
// never sees half a file. TempOutput owns one such file; while it lives its path is registered,
// so SIGINT, SIGTERM or SIGHUP (Open MPI's abort sends SIGTERM to the other ranks) removes it
// before the process dies, and an older output at the target stays intact.
#pragma once

#include <cstdio>
#include <string>

namespace hexsmooth {

class TempOutput {
 public:
  // Creates TARGET.tmp-XXXXXX with the usual permissions; InputError naming target if it cannot.
  explicit TempOutput(const std::string& target);
  ~TempOutput();  // removes the temporary file unless commit() renamed it
  TempOutput(const TempOutput&) = delete;
  TempOutput& operator=(const TempOutput&) = delete;

  FILE* file() { return file_; }  // open for writing ("wb")
  const std::string& path() const { return path_; }
  void close();    // closes file(); throws InputError naming the target on failure
  void commit();   // closes and renames onto the target; InputError on failure
  void discard();  // closes and removes now

 private:
  std::string target_, path_;
  FILE* file_ = nullptr;
  int slot_ = -1;
};

// Installs the signal handlers once (idempotent); TempOutput calls it.
void install_temp_cleanup();
// Removes every registered temporary file now (before MPI_Abort, which gives no chance later).
void remove_temp_outputs();

}  // namespace hexsmooth
