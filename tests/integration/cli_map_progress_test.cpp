// `vleader map --slice` on a map of our own with a known door and on the shipped small house, and
// the messages of `run`: -q and -v after the subcommand, -v's line per step, no progress line when
// stderr is not a terminal. The real binary, its exit code and what it printed.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "scratch.hpp"
#include "vleader/render/image.hpp"

namespace vleader {
namespace {

namespace fs = std::filesystem;

// A 6 m wall along y = 0 (x -3..3, 2.4 m high) with a 1 m door at x 0.5..1.5 under a lintel
// (z 2.0..2.4), on a floor slab and under a ceiling that both span the room: the section at 1.2 m
// must show the door as a gap; the floor and the ceiling must not cover the view.
const char* kDoorMap = R"(name: door_wall
obstacles:
  - {name: wall_west, type: box, center: [-1.25, 0, 1.2], size: [3.5, 0.2, 2.4]}
  - {name: wall_east, type: box, center: [2.25, 0, 1.2], size: [1.5, 0.2, 2.4]}
  - {name: lintel, type: box, center: [1.0, 0, 2.2], size: [1.0, 0.2, 0.4]}
  - {name: floor, type: box, center: [0, 0, -0.05], size: [8, 8, 0.1]}
  - {name: ceiling, type: box, center: [0, 0, 2.45], size: [8, 8, 0.1]}
)";

bool pink(const render::Image& im, int x, int y) {
  const auto* p = im.pixel(x, y);
  return p[0] > 150 && p[0] - p[1] > 50 && p[0] - p[2] > 50;  // the obstacle fill: red over white
}

// The image row crossing the most obstacle fill (the wall's), and the pink runs along it.
std::vector<std::pair<int, int>> wallRuns(const render::Image& im) {
  int best_row = 0, best = -1;
  for (int y = 0; y < im.height; ++y) {
    int n = 0;
    for (int x = 0; x < im.width; ++x) n += pink(im, x, y);
    if (n > best) best = n, best_row = y;
  }
  std::vector<std::pair<int, int>> runs;
  for (int x = 0; x < im.width; ++x) {
    if (!pink(im, x, best_row)) continue;
    if (!runs.empty() && x - runs.back().second <= 3) {  // a grid line across the fill is no gap
      runs.back().second = x;
    } else {
      runs.push_back({x, x});
    }
  }
  return runs;
}

class CliMap : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratchDir("map_slice");
    test::writeText(dir_ / "door.yaml", kDoorMap);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CliMap, TheSliceAtFlightHeightShowsTheDoorAsAGap) {
  const fs::path png = dir_ / "slice.png";
  std::string out;
  ASSERT_EQ(
      test::runVleader("map " + (dir_ / "door.yaml").string() + " --slice 1.2 -o " + png.string(), &out), 0)
      << out;
  EXPECT_NE(out.find("cuts 2 of 5 obstacles"), std::string::npos) << out;  // the two wall pieces only
  const render::Image im = render::readPng(png.string());
  const auto runs = wallRuns(im);
  ASSERT_EQ(runs.size(), 2u) << "the wall should be cut in two by the door";
  // The wall is 6 m with a 1 m door 3.5 m from its west end: the gap is 1/6 of the wall's length
  // and starts at 3.5/6 of it. 2 % of the length: the outline's width and anti-aliasing.
  const double len = runs[1].second - runs[0].first;
  EXPECT_NEAR((runs[1].first - runs[0].second) / len, 1.0 / 6, 0.02);
  EXPECT_NEAR((runs[0].second - runs[0].first) / len, 3.5 / 6, 0.02);
  // The floor and the ceiling are not cut: a point of the room beside the wall stays white.
  const int mid = (runs[0].first + runs[0].second) / 2;
  int white_rows = 0;
  for (int y = 0; y < im.height; ++y) white_rows += !pink(im, mid, y);
  EXPECT_GT(white_rows, im.height * 3 / 4);
}

TEST_F(CliMap, TheSliceThroughTheLintelClosesTheDoor) {
  const fs::path png = dir_ / "lintel.png";
  ASSERT_EQ(test::runVleader("-q map " + (dir_ / "door.yaml").string() + " --slice 2.2 -o " + png.string()),
            0);
  EXPECT_EQ(wallRuns(render::readPng(png.string())).size(), 1u);
}

TEST_F(CliMap, ARangeAndASizeAreHonoured) {
  const fs::path png = dir_ / "range.png";
  ASSERT_EQ(test::runVleader("map " + (dir_ / "door.yaml").string() +
                             " --slice 1.2 --range 0 -1 2 1 --width 400 --height 300 -o " + png.string()),
            0);
  const render::Image im = render::readPng(png.string());
  EXPECT_EQ(im.width, 400);
  EXPECT_EQ(im.height, 300);
  // 2 m shown around the door: the gap is about half the image's plot, so wider than a tenth.
  const auto runs = wallRuns(im);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_GT(runs[1].first - runs[0].second, im.width / 10);
  std::string out;
  EXPECT_EQ(test::runVleader("map " + (dir_ / "door.yaml").string() + " --slice 1 --range 2 0 1 1 -o " +
                                 (dir_ / "bad.png").string(),
                             &out),
            2)
      << out;
  EXPECT_FALSE(fs::exists(dir_ / "bad.png"));
}

TEST_F(CliMap, TheSmallHouseSlices) {
  const fs::path png = dir_ / "house.png";
  std::string out;
  ASSERT_EQ(test::runVleader("map " + std::string(VLEADER_SCENARIOS_DIR) +
                                 "/../maps/aws_small_house.yaml --slice 1.5 -o " + png.string(),
                             &out),
            0)
      << out;
  const render::Image im = render::readPng(png.string());
  int n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) n += pink(im, x, y);
  // Walls and furniture at 1.5 m: some fill, but far from a view washed pink by floor or ceiling.
  EXPECT_GT(n, im.width * im.height / 200);
  EXPECT_LT(n, im.width * im.height / 3);
}

// One follower, 3 m straight, no obstacles: a few seconds of flight.
const char* kShortFlight = R"(name: short_flight
map:
  obstacles:
    - {name: post, type: box, center: [1.5, 2.0, 1.5], size: [0.4, 0.4, 3.0]}
start: {position: [0, 0, 1.5], yaw: 0}
goal: {position: [3, 0, 1.5], tolerance: 0.3}
formation:
  followers:
    - {p: 0.6, q: 0, r: 0}
simulation: {max_time: 30}
)";

class CliRunMessages : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratchDir("run_messages");
    test::writeText(dir_ / "short.yaml", kShortFlight);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CliRunMessages, QuietAfterTheSubcommandPrintsNothing) {
  std::string out;
  ASSERT_EQ(
      test::runVleader(
          "run -q " + (dir_ / "short.yaml").string() + " --no-figures -o " + (dir_ / "q").string(), &out),
      0)
      << out;
  EXPECT_EQ(out, "");
  EXPECT_TRUE(fs::exists(dir_ / "q" / "metrics.json"));
}

TEST_F(CliRunMessages, VerboseAfterTheSubcommandPrintsALinePerStepAndNoProgressLine) {
  std::string out;
  ASSERT_EQ(
      test::runVleader(
          "run " + (dir_ / "short.yaml").string() + " -v --no-figures -o " + (dir_ / "v").string(), &out),
      0)
      << out;
  const auto at = out.find("run: success after ");
  ASSERT_NE(at, std::string::npos) << out;
  const int steps = std::stoi(out.substr(out.find('(', at) + 1));
  int lines = 0;
  for (std::size_t p = out.find("step "); p != std::string::npos; p = out.find("\nstep ", p + 1)) ++lines;
  EXPECT_EQ(lines, steps) << out;  // one line per step: every step, none twice
  EXPECT_NE(out.find("step 1: t "), std::string::npos) << out;
  EXPECT_NE(out.find(" ms, followers "), std::string::npos);
  EXPECT_NE(out.find(", min clearance "), std::string::npos);
  // stderr is a file here, not a terminal: no progress line redrawn in place.
  EXPECT_EQ(out.find('\r'), std::string::npos);
  std::string plain;
  ASSERT_EQ(
      test::runVleader("run " + (dir_ / "short.yaml").string() + " --no-figures -o " + (dir_ / "n").string(),
                       &plain),
      0);
  EXPECT_EQ(plain.find("step 1:"), std::string::npos) << plain;
  EXPECT_EQ(plain.find('\r'), std::string::npos) << plain;
}

}  // namespace
}  // namespace vleader
