#include "io/isolated_read.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>

#if defined(__SANITIZE_ADDRESS__)
#define HEXSMOOTH_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HEXSMOOTH_ASAN 1
#endif
#endif
#ifdef HEXSMOOTH_ASAN
#include <sanitizer/common_interface_defs.h>
#endif

#include "io/mesh_io.hpp"
#include "util/errors.hpp"
#include "util/input_file.hpp"
#include "util/temp_files.hpp"

namespace hexsmooth {
namespace {

// Exit codes of the child: read, with or without a fixed set of the file's own; refused.
constexpr int kReadNoFixed = 10, kReadWithFixed = 11, kRefused = 2;

#ifdef HEXSMOOTH_ASAN
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

// The child may use what a mesh of the file's size needs and a margin, not the machine.
void limit_child_memory(uint64_t file_bytes) {
  if (kSanitized) return;  // ASan reserves terabytes of address space for its shadow
  const rlim_t limit = (rlim_t(1) << 30) + rlim_t(64) * file_bytes;
  const struct rlimit r = {limit, limit};
  setrlimit(RLIMIT_AS, &r);
}

// The child's crash is the parent's answer, not a crash of the program: default signal actions
// and no sanitizer death callback (a fuzzer's would record the input as its own crash).
void crash_quietly() {
  for (int sig : {SIGSEGV, SIGBUS, SIGABRT, SIGILL, SIGFPE}) std::signal(sig, SIG_DFL);
#ifdef HEXSMOOTH_ASAN
  __sanitizer_set_death_callback(nullptr);
#endif
}

[[noreturn]] void run_child(const std::string& path, const std::string& classic, int message_fd,
                            uint64_t file_bytes) {
  crash_quietly();
  const int null = ::open("/dev/null", O_WRONLY);
  if (null >= 0) dup2(null, STDERR_FILENO);  // libhdf5's diagnostics are not the one line
  limit_child_memory(file_bytes);
  int code = 1;
  std::string message;
  try {
    const HexMesh mesh = read_exodus(path);
    write_exodus(classic, mesh);
    code = mesh.has_fixed_array ? kReadWithFixed : kReadNoFixed;
  } catch (const InputError& e) {
    message = e.what(), code = kRefused;
  } catch (const std::exception& e) {
    message = e.what();
  }
  if (!message.empty() && ::write(message_fd, message.data(), message.size()) < 0) code = 1;
  _exit(code);
}

std::string read_all(int fd) {
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    out.append(buf, size_t(n));
  }
  return out;
}

std::string how_it_ended(int status) {
  if (WIFSIGNALED(status)) return std::string("signal ") + strsignal(WTERMSIG(status));
  return "exit " + std::to_string(WEXITSTATUS(status));
}

}  // namespace

bool is_hdf5_file(const std::string& path) {
  static const char kMagic[8] = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  char head[8];
  const bool hdf5 = std::fread(head, 1, 8, f) == 8 && std::memcmp(head, kMagic, 8) == 0;
  std::fclose(f);
  return hdf5;
}

HexMesh read_exodus_isolated(const std::string& path) {
  const uint64_t bytes = check_input_file(path);
  TempOutput classic(std::string(P_tmpdir) + "/hexsmooth-hdf5-" + std::to_string(getpid()) +
                     ".exo");
  classic.close();
  int pipe_fd[2];
  if (pipe(pipe_fd) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::close(pipe_fd[0]);
    run_child(path, classic.path(), pipe_fd[1], bytes);
  }
  ::close(pipe_fd[1]);
  const std::string message = read_all(pipe_fd[0]);
  ::close(pipe_fd[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == kRefused) throw InputError(message);
  if (code != kReadNoFixed && code != kReadWithFixed)
    throw InputError(path + ": the HDF5 library failed on this netCDF-4 file (" +
                     how_it_ended(status) + "); it is corrupt or not Exodus");
  HexMesh mesh = read_exodus(classic.path());
  if (code == kReadNoFixed) {  // the classic copy always has a fixed set; the file had none
    mesh.has_fixed_array = false;
    mesh.fixed.assign(mesh.fixed.size(), 0);
  }
  return mesh;
}

}  // namespace hexsmooth
