// The CLI end to end: bad input exits 2 with one line naming the file (and line) and leaves no
// output behind; the --help sample runs work.
#include <dirent.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "test_support.hpp"

namespace hexsmooth {
namespace {

using test::run_cli;

using test::slurp;

bool exists(const std::string& path) { return test::path_exists(path); }
std::string fresh_dir(const std::string& name) { return test::fresh_dir("cli_" + name); }

std::string tangled() { return slurp(test::mesquite("hex_5_tangled.vtk")); }

struct BadInput {
  const char* name;
  std::string (*content)();  // what IN.vtk holds ("" = the file does not exist)
  std::string must_say;      // expected part of the one-line message
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class BadInputs : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputs, ExitTwoWithOneLineAndNoOutput) {
  const BadInput& c = GetParam();
  const std::string dir = fresh_dir(c.name);
  const std::string in = dir + "/in.vtk";
  const std::string content = c.content();
  if (!content.empty()) std::ofstream(in) << content;
  const auto r = run_cli("smooth -q " + in + " -o " + dir + "/out.vtu");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find(in), std::string::npos) << "message does not name the file: " << r.output;
  EXPECT_NE(r.output.find(c.must_say), std::string::npos) << r.output;
  EXPECT_FALSE(exists(dir + "/out.vtu"));
  EXPECT_EQ(test::names_in(dir).size(), content.empty() ? 0u : 1u)
      << "something was left in " << dir;
  const auto q = run_cli("quality " + in);
  EXPECT_EQ(q.exit_code, 2) << q.output;
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

INSTANTIATE_TEST_SUITE_P(
    Cli, BadInputs,
    ::testing::Values(
        BadInput{"missing", [] { return std::string(); }, "cannot open file"},
        BadInput{"truncated", [] { return tangled().substr(0, tangled().size() / 2); },
                 "in.vtk:254: unexpected end of file in CELLS (read 287 of 1125 values)"},
        BadInput{"wrong_counts", [] { return replaced(tangled(), "POINTS 216", "POINTS 300"); },
                 "expected a number in POINTS (value 649 of 900), found 'CELLS'"},
        BadInput{"cell_types_count",
                 [] { return replaced(tangled(), "CELL_TYPES 125", "CELL_TYPES 124"); },
                 "CELL_TYPES 124 does not match the 125 cells"},
        BadInput{"non_hex",
                 [] {
                   return std::string(
                       "# vtk DataFile Version 2.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 "
                       "float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n");
                 },
                 "cell 0 is VTK type 10 (tetra, 4 nodes); only hexahedra (type 12) are supported"},
        BadInput{
            "nan",
            [] { return replaced(tangled(), "POINTS 216 float\n5 ", "POINTS 216 float\nnan "); },
            "point 0 has a non-finite coordinate"},
        BadInput{"not_vtk", [] { return std::string("hello\n"); },
                 "in.vtk:1: not a legacy VTK file"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Cli, UnknownOptionExitsTwo) {
  const auto r =
      run_cli("smooth " + test::mesquite("hex_5_tangled.vtk") + " -o /tmp/x.vtk --bogus 3");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--bogus"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

TEST(Cli, BadValuesExitTwo) {
  const std::string in = test::mesquite("hex_5_tangled.vtk");
  for (const char* opt : {"--method fancy", "--threshold 7", "--line-search-steps 0",
                          "--target-size -1", "--laplace-iters x"}) {
    const auto r = run_cli("smooth " + in + " -o /tmp/x.vtk " + opt);
    EXPECT_EQ(r.exit_code, 2) << opt << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
}

TEST(Cli, UnwritableOutputExitsTwoBeforeWork) {
  const auto r =
      run_cli("smooth " + test::mesquite("hex_5_tangled.vtk") + " -o /nonexistent/out.vtk");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/out.vtk: cannot write here"), std::string::npos)
      << r.output;
  const auto f = run_cli("smooth " + test::mesquite("hex_5_tangled.vtk") + " -o /tmp/out.stl");
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_NE(f.output.find("unknown output format '.stl'"), std::string::npos) << f.output;
}

TEST(Cli, HelpSampleRuns) {
  const std::string dir = fresh_dir("samples");
  const auto demo = run_cli("smooth -q -o " + dir + "/demo.vtu --checksum");
  EXPECT_EQ(demo.exit_code, 0) << demo.output;
  EXPECT_TRUE(exists(dir + "/demo.vtu"));
  EXPECT_NE(demo.output.find("checksum "), std::string::npos);
  const std::string in = test::mesquite("pave2.e.vtk");
  const auto a = run_cli("smooth -q " + in + " -o " + dir + "/a.vtu --checksum");
  const auto b = run_cli("smooth -q " + in + " -o " + dir + "/b.vtk --checksum");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const std::string sum_a = a.output.substr(a.output.find("checksum "), 26);
  EXPECT_EQ(sum_a, b.output.substr(b.output.find("checksum "), 26));
  const auto q = run_cli("quality " + dir + "/b.vtk --json");
  EXPECT_EQ(q.exit_code, 0);
  EXPECT_NE(q.output.find("\"inverted\": 0,"), std::string::npos) << q.output;
  const auto paper = run_cli("smooth -q " + in + " -o " + dir + "/p.vtk --method paper");
  EXPECT_EQ(paper.exit_code, 0) << paper.output;
  const auto table = run_cli("quality " + in + " --histogram-svg " + dir + "/h.svg");
  EXPECT_NE(table.output.find("inverted (Js <= 0): 4"), std::string::npos) << table.output;
  EXPECT_NE(slurp(dir + "/h.svg").find("</svg>"), std::string::npos);
  EXPECT_EQ(run_cli("--help").exit_code, 0);
}

}  // namespace
}  // namespace hexsmooth

namespace hexsmooth {
namespace {

TEST(Cli, PerRankAndMergeRefuseWhatTheyCannotDo) {
  const std::string dir = test::fresh_dir("cli_pieces");
  // --per-rank writes one piece per MPI rank: without mpirun there are none.
  const auto r = test::run_cli("smooth -q " + test::mesquite("hex_5_tangled.vtk") + " -o " + dir +
                               "/out.exo --per-rank");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--per-rank"), std::string::npos) << r.output;
  // merge names the base when there are no pieces, and writes nothing.
  const auto m = test::run_cli("merge " + dir + "/none.exo -o " + dir + "/merged.exo");
  EXPECT_EQ(m.exit_code, 2) << m.output;
  EXPECT_NE(m.output.find(dir + "/none.exo: no per-rank pieces"), std::string::npos) << m.output;
  EXPECT_FALSE(test::path_exists(dir + "/merged.exo"));
}

}  // namespace
}  // namespace hexsmooth

namespace hexsmooth {
namespace {

// --metrics on quality, smooth and mesh: one row per hex in global-id order (CSV with a header,
// NPY with named fields); a format it does not know is refused before any work.
TEST(Cli, MetricsFilesHaveOneRowPerHex) {
  const std::string dir = test::fresh_dir("cli_metrics");
  const std::string pave = test::mesquite("pave2.e.vtk");
  const auto q = test::run_cli("quality " + pave + " --metrics " + dir + "/q.csv");
  ASSERT_EQ(q.exit_code, 0) << q.output;
  const std::string csv = test::slurp(dir + "/q.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "hex_id,scaled_jacobian,edge_ratio,skew,volume");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2704 + 1);
  EXPECT_EQ(csv.substr(csv.find('\n') + 1, 2), "1,");  // global id 1 first

  const auto s = test::run_cli("smooth -q " + pave + " -o " + dir + "/p.vtu --backend reference" +
                               " --metrics " + dir + "/s.npy");
  ASSERT_EQ(s.exit_code, 0) << s.output;
  const std::string npy = test::slurp(dir + "/s.npy");
  ASSERT_GT(npy.size(), 128u);
  EXPECT_EQ(npy.substr(0, 6), "\x93NUMPY");
  EXPECT_NE(npy.find("'shape': (2704,)"), std::string::npos);
  const size_t header = 10 + (uint8_t(npy[8]) | uint8_t(npy[9]) << 8);
  EXPECT_EQ(npy.size(), header + 2704 * 40);

  const auto m = test::run_cli("mesh -q --cells 8 --backend reference -o " + dir +
                               "/m.exo --metrics " + dir + "/m.csv");
  ASSERT_EQ(m.exit_code, 0) << m.output;
  EXPECT_TRUE(test::path_exists(dir + "/m.csv"));

  const auto bad =
      test::run_cli("smooth -q " + pave + " -o " + dir + "/x.vtu --metrics " + dir + "/x.txt");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("unknown format '.txt' (use .csv or .npy)"), std::string::npos)
      << bad.output;
  EXPECT_FALSE(test::path_exists(dir + "/x.vtu"));
}

}  // namespace
}  // namespace hexsmooth

namespace hexsmooth {
namespace {

// Every output path is checked before the work: a histogram or metrics file that cannot be
// written ends the run with exit 2 before the mesh is written (it used to exit 2 after).
TEST(Cli, EveryOutputPathIsCheckedBeforeTheMeshIsWritten) {
  const std::string dir = test::fresh_dir("cli_outputs_first");
  const std::string pave = test::mesquite("pave2.e.vtk");
  for (const char* extra : {"--histogram-svg /nonexistent/h.svg", "--metrics /nonexistent/m.csv"}) {
    const auto r = test::run_cli("smooth -q " + pave + " -o " + dir + "/out.vtu " + extra);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("/nonexistent/"), std::string::npos) << r.output;
    EXPECT_FALSE(test::path_exists(dir + "/out.vtu")) << extra;
    const auto m = test::run_cli("mesh -q --cells 8 -o " + dir + "/m.exo " + extra);
    EXPECT_EQ(m.exit_code, 2) << m.output;
    EXPECT_FALSE(test::path_exists(dir + "/m.exo")) << extra;
  }
}

}  // namespace
}  // namespace hexsmooth
