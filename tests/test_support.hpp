// Helpers shared by the tests: paths of the shared meshes and of the CLI, running a command.
#pragma once

#include <dirent.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"

namespace hexsmooth::test {

// Passes when calling f throws an E whose message contains `part` (fmt's EXPECT_THROW_MSG, by
// substring): EXPECT_THROW alone would pass for the right exception with the wrong message.
template <class E, class F>
::testing::AssertionResult throws_with(F&& f, const std::string& part) {
  try {
    f();
  } catch (const E& e) {
    if (std::string(e.what()).find(part) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "message '" << e.what() << "' lacks '" << part << "'";
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw another exception: " << e.what();
  }
  return ::testing::AssertionFailure() << "did not throw (expected '" << part << "')";
}
#define EXPECT_THROW_MSG(statement, E, part) \
  EXPECT_TRUE(::hexsmooth::test::throws_with<E>([&] { statement; }, part))

// An example spec of examples/ by name.
inline std::string example(const std::string& name) {
  return std::string(HEXSMOOTH_SOURCE_DIR) + "/examples/" + name + ".json";
}

// The JSON object a command printed (its one line that starts with '{').
inline nlohmann::json json_line(const std::string& output) {
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] == '{') return nlohmann::json::parse(line);
  ADD_FAILURE() << "no JSON line in: " << output;
  return {};
}

inline std::string mesquite(const std::string& name) {
  return std::string(HEXSMOOTH_DATA_DIR) + "/mesquite/" + name;
}

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs the hexsmooth CLI with the given argument string (and environment assignments before it),
// capturing its output.
inline CommandResult run_cli(const std::string& args, const std::string& env = "") {
  CommandResult r;
  const std::string cmd = env + " " + std::string(HEXSMOOTH_EXE) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// A gtest parameter name from a file name: "pave2.e.vtk" -> "pave2_e".
inline std::string test_name(std::string file) {
  file = file.substr(0, file.find(".vtk"));
  for (char& ch : file)
    if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return file;
}

inline std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

inline bool path_exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

// The names in a folder, sorted, hidden ones (".keep") left out; none when it cannot be read.
inline std::vector<std::string> names_in(const std::string& dir) {
  std::vector<std::string> names;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d))
      if (e->d_name[0] != '.') names.emplace_back(e->d_name);
    closedir(d);
  }
  std::sort(names.begin(), names.end());
  return names;
}

// A fresh, empty folder under the test temp dir.
inline std::string fresh_dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + name;
  std::system(("rm -rf '" + d + "' && mkdir -p '" + d + "'").c_str());
  return d;
}

// The worker pools (util/worker_pool.hpp) read HEXSMOOTH_THREADS when they are built; this sets
// it for one scope.
class ThreadsFor {
 public:
  explicit ThreadsFor(int n) { setenv("HEXSMOOTH_THREADS", std::to_string(n).c_str(), 1); }
  ~ThreadsFor() { unsetenv("HEXSMOOTH_THREADS"); }
};

inline bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Two meshes equal bit for bit: coordinates (memcmp), hexes, global ids and fixed flags.
inline void expect_same_mesh(const HexMesh& a, const HexMesh& b) {
  EXPECT_TRUE(same_bits(a.x, b.x));
  EXPECT_TRUE(same_bits(a.y, b.y));
  EXPECT_TRUE(same_bits(a.z, b.z));
  EXPECT_EQ(a.hex_nodes, b.hex_nodes);
  EXPECT_EQ(a.node_gid, b.node_gid);
  EXPECT_EQ(a.hex_gid, b.hex_gid);
  EXPECT_EQ(a.fixed, b.fixed);
}

// A gtest parameter name from a string parameter: "binary-zlib" -> "binary_zlib".
inline std::string param_name(const ::testing::TestParamInfo<const char*>& info) {
  std::string s = info.param;
  for (char& c : s)
    if (!isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

// Named node and side sets equal: names, members and sides, in order.
inline void expect_same_sets(const MeshSets& a, const MeshSets& b) {
  ASSERT_EQ(a.side_sets.size(), b.side_sets.size());
  for (size_t s = 0; s < a.side_sets.size(); ++s) {
    EXPECT_EQ(a.side_sets[s].name, b.side_sets[s].name);
    EXPECT_EQ(a.side_sets[s].hexes, b.side_sets[s].hexes);
    EXPECT_EQ(a.side_sets[s].sides, b.side_sets[s].sides);
  }
  ASSERT_EQ(a.node_sets.size(), b.node_sets.size());
  for (size_t s = 0; s < a.node_sets.size(); ++s) {
    EXPECT_EQ(a.node_sets[s].name, b.node_sets[s].name);
    EXPECT_EQ(a.node_sets[s].nodes, b.node_sets[s].nodes);
  }
}

}  // namespace hexsmooth::test
