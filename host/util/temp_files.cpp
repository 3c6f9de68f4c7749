#include "util/temp_files.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <mutex>

#include "util/errors.hpp"

namespace hexsmooth {
namespace {

// A fixed table, so the signal handler only reads memory and calls unlink (async-signal-safe).
constexpr int kSlots = 64;
constexpr size_t kPathMax = 4096;
char g_paths[kSlots][kPathMax];
std::atomic<bool> g_used[kSlots];
std::mutex g_table;

int register_path(const std::string& path) {
  if (path.size() >= kPathMax) return -1;  // not cleaned on a signal; still removed normally
  std::lock_guard<std::mutex> lock(g_table);
  for (int s = 0; s < kSlots; ++s)
    if (!g_used[s].load()) {
      std::memcpy(g_paths[s], path.c_str(), path.size() + 1);
      g_used[s].store(true);
      return s;
    }
  return -1;
}

void unregister(int slot) {
  if (slot >= 0) g_used[slot].store(false);
}

extern "C" void remove_and_reraise(int sig) {
  remove_temp_outputs();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

std::string folder_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash + 1);
}

}  // namespace

void remove_temp_outputs() {
  for (int s = 0; s < kSlots; ++s)
    if (g_used[s].load()) unlink(g_paths[s]);
}

void install_temp_cleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old;
      sigaction(sig, nullptr, &old);
      if (old.sa_handler == SIG_IGN) continue;  // e.g. nohup: keep ignoring
      struct sigaction sa;
      std::memset(&sa, 0, sizeof sa);
      sa.sa_handler = remove_and_reraise;
      sigemptyset(&sa.sa_mask);
      sigaction(sig, &sa, nullptr);
    }
  });
}

TempOutput::TempOutput(const std::string& target) : target_(target) {
  install_temp_cleanup();
  path_ = target + ".tmp-XXXXXX";
  const int fd = mkstemp(path_.data());
  if (fd < 0)
    throw InputError(target + ": cannot write here (" + std::strerror(errno) + " in " +
                     folder_of(target) + ")");
  slot_ = register_path(path_);
  const mode_t mask = umask(0);  // mkstemp makes 0600; give the result the usual permissions
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  file_ = fdopen(fd, "wb");
  if (!file_) {
    ::close(fd);
    discard();
    throw InputError(target + ": cannot write here (" + std::strerror(errno) + ")");
  }
}

TempOutput::~TempOutput() {
  if (!path_.empty()) discard();
}

void TempOutput::close() {
  if (!file_) return;
  const bool ok = std::fflush(file_) == 0 && !std::ferror(file_);
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok || !closed) throw InputError(target_ + ": write failed (" + std::strerror(errno) + ")");
}

void TempOutput::commit() {
  close();
  if (std::rename(path_.c_str(), target_.c_str()) != 0)
    throw InputError(target_ + ": write failed (" + std::strerror(errno) + ")");
  unregister(slot_);
  slot_ = -1;
  path_.clear();
}

void TempOutput::discard() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
  if (!path_.empty()) std::remove(path_.c_str());
  unregister(slot_);
  slot_ = -1;
  path_.clear();
}

}  // namespace hexsmooth
