// `vleader compare` on real result directories: one `plan` of the corridor (its logs and
// figures), copied and changed one file at a time; the real binary, its exit code and its lines.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_run.hpp"
#include "scratch.hpp"
#include "vleader/render/image.hpp"

namespace vleader {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class CliCompare : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = test::scratchDir("compare");
    plan_rc_ = test::runVleader("-q plan " + std::string(VLEADER_SCENARIOS_DIR) + "/corridor.yaml -o " +
                                (root_ / "expected").string());
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  void SetUp() override {
    ASSERT_EQ(plan_rc_, 0);
    actual_ = root_ / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(actual_);
    fs::copy(root_ / "expected", actual_, fs::copy_options::recursive);
  }

  int compare(const std::string& options = "") {
    return test::runVleader("compare " + (root_ / "expected").string() + " " + actual_.string() + " " + options,
                            &output_);
  }

  json readJson(const std::string& name) { return json::parse(test::readText(actual_ / name)); }
  void writeJson(const std::string& name, const json& j) { test::writeText(actual_ / name, j.dump(2)); }

  static inline fs::path root_;
  static inline int plan_rc_ = -1;
  fs::path actual_;
  std::string output_;
};

TEST_F(CliCompare, IdenticalDirectoriesAreEqual) {
  ASSERT_TRUE(fs::is_regular_file(actual_ / "figures" / "plan.png"));  // the figures are compared too
  EXPECT_EQ(compare(), 0) << output_;
  EXPECT_EQ(output_.find("figures/"), std::string::npos) << output_;
}

TEST_F(CliCompare, ARenamedObstacleInTheSceneDiffers) {
  json scene = readJson("scene.json");
  scene["obstacles"][3]["name"] = "s2_right_renamed";
  writeJson("scene.json", scene);
  EXPECT_EQ(compare("--no-figures"), 1) << output_;
  EXPECT_NE(output_.find("scene.json: obstacles[3] (s2_right): name 's2_right' expected, 's2_right_renamed' actual"),
            std::string::npos)
      << output_;
}

TEST_F(CliCompare, AMovedObstacleVertexDiffersBeyondTheDistanceOnly) {
  json scene = readJson("scene.json");
  scene["obstacles"][0]["vertices"][2][1] = scene["obstacles"][0]["vertices"][2][1].get<double>() + 0.004;
  writeJson("scene.json", scene);
  EXPECT_EQ(compare("--no-figures"), 1) << output_;
  EXPECT_NE(output_.find("scene.json: obstacles[0] (s1_left): vertex 2"), std::string::npos) << output_;
  EXPECT_EQ(compare("--no-figures --distance 0.005"), 0) << output_;
}

// A point 2 cm off: a difference at the default 1 mm, none at 5 cm.
TEST_F(CliCompare, AMovedTrajectoryPointDiffers) {
  std::istringstream in(test::readText(actual_ / "trajectory.csv"));
  std::ostringstream out;
  int n = 0;
  for (std::string line; std::getline(in, line); ++n) {
    if (n == 10) {  // t,robot,x,...: the x column is the third
      const auto a = line.find(','), b = line.find(',', a + 1), c = line.find(',', b + 1);
      line = line.substr(0, b + 1) + std::to_string(std::stod(line.substr(b + 1, c - b - 1)) + 0.02) + line.substr(c);
    }
    out << line << "\n";
  }
  test::writeText(actual_ / "trajectory.csv", out.str());
  EXPECT_EQ(compare("--no-figures"), 1) << output_;
  EXPECT_NE(output_.find("trajectory.csv: row 11: "), std::string::npos) << output_;
  EXPECT_NE(output_.find(" is 0.02"), std::string::npos) << output_;
  EXPECT_EQ(compare("--no-figures --distance 0.05"), 0) << output_;
}

TEST_F(CliCompare, AChangedMetricDiffersButSolveTimesDoNot) {
  json m = readJson("metrics.json");
  m["leader_solve_ms"]["max"] = m["leader_solve_ms"]["max"].get<double>() + 1000.0;  // wall clock: ignored
  writeJson("metrics.json", m);
  EXPECT_EQ(compare("--no-figures"), 0) << output_;
  const double t = m["time_of_flight"].get<double>();
  m["time_of_flight"] = t * (1 + 1e-3);
  writeJson("metrics.json", m);
  EXPECT_EQ(compare("--no-figures"), 1) << output_;
  EXPECT_NE(output_.find("metrics.json: time_of_flight: "), std::string::npos) << output_;
  EXPECT_EQ(compare("--no-figures --metric-tolerance 1e-2"), 0) << output_;
}

TEST_F(CliCompare, AChangedFigureDiffersAndItsDiffImageIsWritten) {
  const fs::path png = actual_ / "figures" / "plan.png";
  render::Image img = render::readPng(png.string());
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 60; ++x) img.pixel(x, y)[1] = 0;  // a 60 px block turned magenta-ish
  render::writePng(img, png.string());
  const fs::path diffs = actual_ / "diffs";
  EXPECT_EQ(compare("--diff-dir " + diffs.string()), 1) << output_;
  EXPECT_NE(output_.find("figures/plan.png: max delta 255"), std::string::npos) << output_;
  EXPECT_TRUE(fs::is_regular_file(diffs / "plan.diff.png"));
  EXPECT_EQ(compare("--max-pixel 255 --mean 255"), 0) << output_;
}

// A file on one side only is bad input naming it (exit 2), as is a missing directory.
TEST_F(CliCompare, AMissingFileOrDirectoryIsBadInput) {
  fs::remove(actual_ / "scene.json");
  EXPECT_EQ(compare(), 2) << output_;
  EXPECT_NE(output_.find((actual_ / "scene.json").string() + ": missing"), std::string::npos) << output_;
  EXPECT_EQ(test::runVleader("compare " + (root_ / "expected").string() + " " + (root_ / "nowhere").string(),
                             &output_),
            2);
  EXPECT_NE(output_.find("nowhere"), std::string::npos) << output_;
}

// A flight's events.json: a changed maneuver angle differs; events.json on one side only is bad input.
TEST(CliCompareRun, AChangedEventDiffersAndAMissingEventsFileIsBadInput) {
  const fs::path root = test::scratchDir("compare_run"), e = root / "expected", a = root / "actual";
  ASSERT_EQ(test::runVleader("-q run " + std::string(VLEADER_SCENARIOS_DIR) + "/rotation_maneuver.yaml -o " +
                             e.string() + " --no-figures"),
            0);
  fs::copy(e, a, fs::copy_options::recursive);
  std::string out;
  const std::string cmd = "compare " + e.string() + " " + a.string();
  EXPECT_EQ(test::runVleader(cmd, &out), 0) << out;
  json events = json::parse(test::readText(a / "events.json"));
  ASSERT_EQ(events["events"][0]["type"], "rotation_maneuver");
  events["events"][0]["alpha"] = events["events"][0]["alpha"].get<double>() + 1e-3;
  test::writeText(a / "events.json", events.dump(2));
  EXPECT_EQ(test::runVleader(cmd, &out), 1) << out;
  EXPECT_NE(out.find("events.json: events[0].alpha: "), std::string::npos) << out;
  fs::remove(a / "events.json");
  EXPECT_EQ(test::runVleader(cmd, &out), 2) << out;
  EXPECT_NE(out.find((a / "events.json").string() + ": missing"), std::string::npos) << out;
  fs::remove_all(root);
}

}  // namespace
}  // namespace vleader
