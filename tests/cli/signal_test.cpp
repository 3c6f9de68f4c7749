// A run killed while it writes its output (SIGTERM, SIGINT) leaves no temporary file behind and
// the older output at the target intact: the kill is sent once the temporary file has data in it.
#include <dirent.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "test_support.hpp"

namespace hexsmooth {
namespace {

// Size of the first OUT.tmp-XXXXXX in dir, -1 when there is none.
long long temp_size(const std::string& dir) {
  for (const std::string& n : test::names_in(dir))
    if (n.find(".tmp-") != std::string::npos) {
      struct stat st;
      if (stat((dir + "/" + n).c_str(), &st) == 0) return st.st_size;
    }
  return -1;
}

pid_t start(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    static std::string exe = HEXSMOOTH_EXE;
    argv.push_back(exe.data());
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    freopen("/dev/null", "w", stdout);
    freopen("/dev/null", "w", stderr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

// Kills the run once its temporary output holds data; returns whether the kill came in time.
bool kill_during_write(pid_t pid, const std::string& dir, int sig) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    if (temp_size(dir) > 0) {
      kill(pid, sig);
      return true;
    }
    int status;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;  // finished first
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  kill(pid, SIGKILL);
  return false;
}

class KilledWhileWriting : public ::testing::TestWithParam<int> {};

TEST_P(KilledWhileWriting, LeavesNoTemporaryAndTheOldOutputIntact) {
  const int sig = GetParam();
  const std::string dir = test::fresh_dir("signal_" + std::to_string(sig));
  const std::string out = dir + "/part.vtk";
  const std::string old_text = "# an older output that must survive\n";
  test::write_file(out, old_text);
  bool killed_in_write = false;
  // Bigger meshes take longer to write; the kill must land while the temporary file fills.
  for (const char* cells : {"48", "80", "112"}) {
    const pid_t pid = start({"mesh", "--cells", cells, "--no-smooth", "-q", "-o", out});
    killed_in_write = kill_during_write(pid, dir, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    if (!killed_in_write) {
      test::write_file(out, old_text);  // the run finished: put the older output back
      continue;
    }
    ASSERT_TRUE(WIFSIGNALED(status)) << "the run should die of the signal";
    EXPECT_EQ(WTERMSIG(status), sig);
    break;
  }
  ASSERT_TRUE(killed_in_write) << "every run finished before its temporary file had data";
  EXPECT_EQ(test::names_in(dir), std::vector<std::string>{"part.vtk"});
  EXPECT_EQ(test::slurp(out), old_text);
}

INSTANTIATE_TEST_SUITE_P(Signals, KilledWhileWriting, ::testing::Values(SIGTERM, SIGINT),
                         [](const auto& info) {
                           return std::string(info.param == SIGTERM ? "SIGTERM" : "SIGINT");
                         });

}  // namespace
}  // namespace hexsmooth
