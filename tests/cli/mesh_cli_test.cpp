// `hexsmooth mesh` end to end: the built-in default, an example, and bad input (exit 2, one line).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_support.hpp"

namespace hexsmooth {
namespace {

using test::example;
using test::json_line;
using test::run_cli;

bool exists(const std::string& path) { return test::path_exists(path); }
std::string dir_for(const std::string& name) { return test::fresh_dir("mesh_" + name); }

TEST(MeshCli, DefaultPartWritesExodusAndVtu) {
  const std::string d = dir_for("default");
  const auto r = run_cli("mesh -q --cells 16 --backend reference", "cd " + d + " &&");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(exists(d + "/hexsmooth-demo.exo"));
  EXPECT_TRUE(exists(d + "/hexsmooth-demo.vtu"));
  EXPECT_NE(r.output.find("block with a rimmed hole"), std::string::npos) << r.output;
  const auto q = run_cli("quality " + d + "/hexsmooth-demo.exo --json");
  EXPECT_EQ(q.exit_code, 0) << q.output;
  const auto s =
      run_cli("smooth -q " + d + "/hexsmooth-demo.exo -o " + d + "/again.exo --backend reference");
  EXPECT_EQ(s.exit_code, 0) << s.output;
}

TEST(MeshCli, NoSmoothWritesTheGeneratedMesh) {
  const std::string d = dir_for("nosmooth");
  const std::string sphere = std::string(HEXSMOOTH_SOURCE_DIR) + "/examples/sphere.json";
  const auto r = run_cli("mesh " + sphere + " --cells 12 --no-smooth -o " + d + "/raw.vtk");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("laplace"), std::string::npos) << "smoothed although --no-smooth";
  const auto smoothed = run_cli("mesh -q " + sphere + " --cells 12 -o " + d + "/smooth.vtk");
  ASSERT_EQ(smoothed.exit_code, 0) << smoothed.output;
  // The generated mesh has inverted hexes at the projected boundary; smoothing removes them.
  const auto raw_q = run_cli("quality --json " + d + "/raw.vtk");
  const auto smooth_q = run_cli("quality --json " + d + "/smooth.vtk");
  ASSERT_EQ(raw_q.exit_code, 0) << raw_q.output;
  ASSERT_EQ(smooth_q.exit_code, 0) << smooth_q.output;
  EXPECT_EQ(raw_q.output.find("\"inverted\": 0,"), std::string::npos) << raw_q.output;
  EXPECT_NE(smooth_q.output.find("\"inverted\": 0,"), std::string::npos) << smooth_q.output;
}

TEST(MeshCli, TheQualityBarDecidesTheExitStatus) {
  const std::string d = dir_for("bar");
  const auto pass =
      run_cli("mesh " + example("sphere") + " --cells 16 --json --min-quality 0.5 -o " + d +
              "/pass.vtu --backend reference");
  ASSERT_EQ(pass.exit_code, 0) << pass.output;
  const auto p = json_line(pass.output);
  EXPECT_TRUE(p["passed"].get<bool>());
  EXPECT_GE(p["min_js"].get<double>(), 0.5);
  EXPECT_EQ(p["released_nodes"].get<int64_t>(), 0);
  // The same mesh against a bar it misses: still written, exit 3, one line saying where.
  const auto miss = run_cli("mesh -q " + example("sphere") +
                            " --cells 16 --min-quality 0.99 --grid-tries 1 --refine-tries 0 -o " +
                            d + "/miss.vtu --backend reference");
  EXPECT_EQ(miss.exit_code, 3) << miss.output;
  EXPECT_TRUE(exists(d + "/miss.vtu"));
  EXPECT_NE(miss.output.find("misses the quality bar"), std::string::npos) << miss.output;
  EXPECT_NE(miss.output.find(" at ("), std::string::npos) << miss.output;
}

TEST(MeshCli, InvertedHexesReleaseConstraintsAndAreReported) {
  // Hexes stay inverted along the cone's reflex edge with every node on its entity: constraints
  // are released, reported in --json and as a point field, and the bar is missed (exit 3).
  const std::string d = dir_for("release");
  const std::string part = std::string(HEXSMOOTH_SOURCE_DIR) + "/tests/data/parts/cone-plate.json";
  const auto r = run_cli("mesh " + part + " --cells 24 --json --grid-tries 1 --refine-tries 0 -o " +
                         d + "/out.vtu --backend reference");
  const auto j = json_line(r.output);
  EXPECT_GT(j["released_nodes"].get<int64_t>(), 0) << r.output;
  EXPECT_GT(j["release_distance_cells"].get<double>(), 0) << r.output;
  // The nodes that kept their curve or surface are on it.
  EXPECT_LT(j["boundary_distance_cells"].get<double>(), 1e-6) << r.output;
  EXPECT_EQ(r.exit_code, j["passed"].get<bool>() ? 0 : 3) << r.output;
  std::ifstream in(d + "/out.vtu");
  const std::string vtu((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(vtu.find("Name=\"released_constraint\""), std::string::npos);
}

TEST(MeshCli, ShiftedGridPlacementsAreTriedUntilTheBarIsMet) {
  // A random L-bracket (bench/sweep part-2-0) whose centred grid at 12 cells leaves an inverted
  // hex in the through hole of its upright; the second placement meets the bar.
  const std::string d = dir_for("placements");
  const std::string part = std::string(HEXSMOOTH_SOURCE_DIR) + "/tests/sweep/parts/part-2-0.json";
  const std::string run = "mesh " + part + " --cells 12 -q --backend reference -o " + d;
  const auto centred = run_cli(run + "/centred.vtu --grid-tries 1 --refine-tries 0 --json");
  EXPECT_EQ(centred.exit_code, 3) << centred.output;
  const auto c = json_line(centred.output);
  EXPECT_GT(c["inverted"].get<int64_t>(), 0);
  EXPECT_EQ(c["grid_placement"].get<int>(), 1);
  const auto placed = run_cli(run + "/placed.vtu --checksum");
  ASSERT_EQ(placed.exit_code, 0) << placed.output;
  EXPECT_NE(placed.output.find("grid placement 2 of 8: shifted by (0.43, 0.07, -0.29) cells"),
            std::string::npos)
      << placed.output;
  // The placement a summary names is made again by --grid-shift, to the bit.
  const auto again = run_cli(run + "/again.vtu --checksum --grid-shift 0.43 0.07 -0.29");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const auto sum = [](const std::string& out) { return out.substr(out.find("checksum ")); };
  EXPECT_EQ(sum(placed.output).substr(0, 25), sum(again.output).substr(0, 25));
  EXPECT_TRUE(test::slurp(d + "/placed.vtu") == test::slurp(d + "/again.vtu")) << "files differ";
}

TEST(MeshCli, AFinerGridIsTriedWhereNoPlacementMeetsTheBar) {
  // A random pipe tee (bench/sweep part-115-0) whose wall is thinner than a cell at 12 cells:
  // no placement of that grid meets the bar, the centred one 1.25x finer does.
  const std::string d = dir_for("refine");
  const std::string part = std::string(HEXSMOOTH_SOURCE_DIR) + "/tests/data/parts/thin-tee.json";
  const std::string run = "mesh " + part + " --cells 12 -q --backend reference -o " + d;
  const auto asked = run_cli(run + "/asked.vtu --refine-tries 0 --json");
  EXPECT_EQ(asked.exit_code, 3) << asked.output;
  const auto a = json_line(asked.output);
  EXPECT_EQ(a["refinement"].get<int>(), 0);
  EXPECT_EQ(a["cell_size"].get<double>(), a["asked_cell_size"].get<double>());
  const auto refined = run_cli(run + "/refined.vtu --json");
  ASSERT_EQ(refined.exit_code, 0) << refined.output;
  const auto r = json_line(refined.output);
  EXPECT_EQ(r["refinement"].get<int>(), 1);
  EXPECT_EQ(r["inverted"].get<int>(), 0);
  EXPECT_GE(r["min_js"].get<double>(), 0.2);
  EXPECT_EQ(r["asked_cell_size"].get<double>(), a["cell_size"].get<double>());
  EXPECT_EQ(r["cell_size"].get<double>(), a["cell_size"].get<double>() / 1.25);
  // --cell-size with the cell it gives makes the refined grid again, to the bit.
  char cell[32];
  std::snprintf(cell, sizeof cell, "%.17g", r["cell_size"].get<double>());
  const auto again =
      run_cli("mesh " + part + " --cell-size " + std::string(cell) +
              " -q --backend reference --checksum --grid-shift 0 0 0 -o " + d + "/again.vtu");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_TRUE(test::slurp(d + "/refined.vtu") == test::slurp(d + "/again.vtu")) << "files differ";
}

struct BadMesh {
  const char* name;
  const char* json;  // written to geo.json
  const char* args;
  const char* must_say;
};

void PrintTo(const BadMesh& b, std::ostream* os) { *os << b.name; }

class BadMeshInput : public ::testing::TestWithParam<BadMesh> {};

TEST_P(BadMeshInput, ExitTwoWithOneLine) {
  const BadMesh& c = GetParam();
  const std::string d = dir_for(c.name);
  std::ofstream(d + "/geo.json") << c.json;
  const auto r = run_cli("mesh -q " + d + "/geo.json -o " + d + "/out.exo " + c.args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find(c.must_say), std::string::npos) << r.output;
  EXPECT_FALSE(exists(d + "/out.exo"));
}

INSTANTIATE_TEST_SUITE_P(
    Cli, BadMeshInput,
    ::testing::Values(
        BadMesh{"malformed", "{\"geometry\": {\"sphere\": {\"radius\": 1}}", "",
                "geo.json:1:39: malformed JSON"},
        BadMesh{"unknown_primitive", R"({"geometry": {"pyramid": {"size": 1}}})", "",
                "unknown key 'pyramid'"},
        BadMesh{
            "empty",
            R"({"geometry": {"difference": [{"sphere": {"radius": 1}}, {"sphere": {"radius": 2}}]}})",
            "--cells 8", "no cell is inside the geometry"},
        BadMesh{"cell_too_big", R"({"geometry": {"sphere": {"radius": 1}}})", "--cell-size 3",
                "--cell-size 3.000000 is larger than the geometry"},
        BadMesh{"too_many_cells", R"({"geometry": {"sphere": {"radius": 1}}})", "--cells 50000",
                "would need about"},
        BadMesh{"both_sizes", R"({"geometry": {"sphere": {"radius": 1}}})",
                "--cells 8 --cell-size 0.1", "give --cell-size or --cells, not both"},
        BadMesh{"shift_nan", R"({"geometry": {"sphere": {"radius": 1}}})", "--grid-shift nan 0 0",
                "--grid-shift nan"},
        BadMesh{"shift_beyond_half_a_cell", R"({"geometry": {"sphere": {"radius": 1}}})",
                "--grid-shift 0 0.6 0", "0.6 not in range"},
        BadMesh{"shift_of_two", R"({"geometry": {"sphere": {"radius": 1}}})",
                "--grid-shift 0.1 0.2", "--grid-shift"},
        BadMesh{"no_tries", R"({"geometry": {"sphere": {"radius": 1}}})", "--grid-tries 0",
                "--grid-tries"},
        BadMesh{"refinements_beyond_four", R"({"geometry": {"sphere": {"radius": 1}}})",
                "--refine-tries 5", "--refine-tries: Value 5 not in range 0 to 4"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace hexsmooth
