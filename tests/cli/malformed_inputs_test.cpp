// Every hand-made malformed input under tests/malformed/KIND/ through the CLI: exit 2, exactly one
// line on stderr that names the file, the substring of NAME.expect when there is one, no output
// left behind, within a time limit. One test case per file, so a failure names the file.
//
// KIND picks the command: mesh files (vtk, vtu, exodus) go to `quality`, spec files to `mesh` (with
// `--cells 8` unless NAME.args gives the size, plus NAME.args), stl and npy to `mesh` as specs do.
#include <dirent.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace hexsmooth {
namespace {

struct Malformed {
  std::string kind;  // folder under tests/malformed
  std::string file;  // file name in it
};

void PrintTo(const Malformed& m, std::ostream* os) { *os << m.kind << "/" << m.file; }

std::string malformed_dir() { return std::string(HEXSMOOTH_SOURCE_DIR) + "/tests/malformed"; }

bool is_sidecar(const std::string& name) {
  for (const char* ext : {".expect", ".args", ".py", ".md", ".sh"}) {
    const std::string e(ext);
    if (name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0)
      return true;
  }
  return false;
}

std::vector<Malformed> all_malformed() {
  std::vector<Malformed> out;
  for (const std::string& kind : test::names_in(malformed_dir()))
    for (const std::string& file : test::names_in(malformed_dir() + "/" + kind))
      if (!is_sidecar(file)) out.push_back({kind, file});
  return out;
}

std::string first_line(const std::string& path) {
  std::string s = test::slurp(path);
  s = s.substr(0, s.find('\n'));
  if (!s.empty() && s.back() == '\r') s.pop_back();
  return s;
}

// The command line for one file; outputs go to out_dir.
std::string command_for(const Malformed& m, const std::string& path, const std::string& out_dir) {
  const std::string args = test::path_exists(path + ".args") ? first_line(path + ".args") : "";
  if (m.kind != "spec" && m.kind != "stl" && m.kind != "npy") return "quality " + path + " " + args;
  const bool sized =
      args.find("--cells") != std::string::npos || args.find("--cell-size") != std::string::npos;
  return "mesh " + path + " --no-smooth -q --backend reference -o " + out_dir + "/out.vtk " +
         (sized ? "" : "--cells 8 ") + args;
}

class MalformedInput : public ::testing::TestWithParam<Malformed> {};

TEST_P(MalformedInput, ExitTwoWithOneLineNamingTheFile) {
  const Malformed& m = GetParam();
  const std::string path = malformed_dir() + "/" + m.kind + "/" + m.file;
  const std::string out_dir = test::fresh_dir("malformed_" + m.kind + "_" + m.file);
  // stderr alone is captured (stdout to /dev/null): the one-line promise is about the error.
  const std::string cmd = "timeout 20 " + std::string(HEXSMOOTH_EXE) + " " +
                          command_for(m, path, out_dir) + " 2>&1 >/dev/null";
  test::CommandResult r;
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) r.output.append(buf, n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;

  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find(path), std::string::npos) << "the message must name the file\n"
                                                    << r.output;
  if (test::path_exists(path + ".expect")) {
    const std::string expect = first_line(path + ".expect");
    EXPECT_NE(r.output.find(expect), std::string::npos) << "expected '" << expect << "' in\n"
                                                        << r.output;
  }
  EXPECT_TRUE(test::names_in(out_dir).empty()) << "a failed run left a file behind";
}

std::string case_name(const ::testing::TestParamInfo<Malformed>& info) {
  std::string s = info.param.kind + "_" + info.param.file;
  for (char& c : s)
    if (!isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Files, MalformedInput, ::testing::ValuesIn(all_malformed()), case_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(MalformedInput);

}  // namespace
}  // namespace hexsmooth
