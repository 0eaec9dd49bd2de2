// The figure format reaches the files (docs/outputs.md "Figure formats"): `vleader render
// --format`, the scenario key render.format for `plan`, and a later run in another format leaves
// no figure of the earlier one.

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "cli_run.hpp"
#include "scratch.hpp"

namespace fs = std::filesystem;
using vleader::test::readText;
using vleader::test::runVleader;
using vleader::test::scratchDir;
using vleader::test::writeText;

namespace {

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

std::set<std::string> figureNames(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir / "figures")) out.insert(e.path().filename().string());
  return out;
}

// The character data of an SVG: its tags dropped (a text's words are <tspan>s).
std::string characterData(const std::string& svg) {
  std::string out;
  bool in_tag = false;
  for (const char c : svg) {
    if (c == '<') in_tag = true;
    if (!in_tag) out += c;
    if (c == '>') in_tag = false;
  }
  return out;
}

const char* kSmall =
    "name: small\nstart: {position: [0, 0, 1.5], yaw: 0}\ngoal: {position: [4, 0, 1.5], tolerance: 0.3}\n"
    "map:\n  obstacles:\n    - {name: block, type: box, center: [2, 0.9, 1.5], size: [0.6, 0.6, 3]}\n"
    "simulation: {max_time: 30}\nformation:\n  followers:\n    - {p: 0.5, q: 0.4, r: 0}\n";

}  // namespace

TEST(CliFigureFormat, RenderWritesTheChosenFormatOnly) {
  const fs::path dir = scratchDir("render_format");
  fs::copy(fs::path(VLEADER_GOLDEN_DIR) / "fixtures" / "flight", dir / "result");
  std::string out;
  ASSERT_EQ(runVleader("render " + quoted(dir / "result") + " --format pdf --width 800 --height 500", &out),
            0)
      << out;
  EXPECT_EQ(figureNames(dir / "result"),
            (std::set<std::string>{"flight_3d.pdf", "flight_top.pdf", "objectives.pdf", "leader_state.pdf"}));
  EXPECT_EQ(readText(dir / "result" / "figures" / "flight_top.pdf").rfind("%PDF-", 0), 0u);
  ASSERT_EQ(runVleader("render " + quoted(dir / "result") + " --format svg", &out), 0) << out;
  EXPECT_EQ(readText(dir / "result" / "figures" / "objectives.svg").find("<svg"), 39u)
      << "after the XML declaration";
  // A format vleader does not write is bad input: exit code 2, naming the option.
  EXPECT_EQ(runVleader("render " + quoted(dir / "result") + " --format eps", &out), 2) << out;
  EXPECT_NE(out.find("--format"), std::string::npos) << out;
}

TEST(CliFigureFormat, ScenarioRenderFormatAndStaleFigures) {
  const fs::path dir = scratchDir("plan_format");
  writeText(dir / "svg.yaml", std::string(kSmall) + "render: {width: 640, height: 400, format: svg}\n");
  writeText(dir / "png.yaml", std::string(kSmall) + "render: {width: 640, height: 400}\n");
  std::string out;
  int rc = runVleader("plan " + quoted(dir / "svg.yaml") + " -o " + quoted(dir / "out"), &out);
  ASSERT_TRUE(rc == 0 || rc == 1) << out;
  EXPECT_EQ(figureNames(dir / "out"),
            (std::set<std::string>{"flight_3d.svg", "flight_top.svg", "plan.svg", "leader_state.svg"}));
  EXPECT_NE(characterData(readText(dir / "out" / "figures" / "plan.svg"))
                .find("Initial and optimised leader trajectory"),
            std::string::npos);
  rc = runVleader("plan " + quoted(dir / "png.yaml") + " -o " + quoted(dir / "out"), &out);
  ASSERT_TRUE(rc == 0 || rc == 1) << out;
  EXPECT_EQ(figureNames(dir / "out"),
            (std::set<std::string>{"flight_3d.png", "flight_top.png", "plan.png", "leader_state.png"}));
}

// `vleader stats` writes its box plots and examples figure in the scenario's render.format.
TEST(CliFigureFormat, StatsFiguresInTheScenarioFormat) {
  const fs::path dir = scratchDir("stats_format");
  writeText(dir / "stats.yaml",
            readText(fs::path(VLEADER_SCENARIOS_DIR) / "statistics.yaml") + "\nrender: {format: svg}\n");
  std::string out;
  const int rc = runVleader("stats " + quoted(dir / "stats.yaml") + " -o " + quoted(dir / "out") +
                                " --runs 2 --weights 0,1000 --jobs 2",
                            &out);
  ASSERT_TRUE(rc == 0 || rc == 1) << out;
  for (const char* name :
       {"box_min_obstacle_distance.svg", "box_time_of_flight.svg", "box_curvature.svg", "examples.svg"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / "out" / name)) << name << "\n" << out;
    EXPECT_NE(readText(dir / "out" / name).find("</svg>"), std::string::npos) << name;
  }
  EXPECT_FALSE(fs::exists(dir / "out" / "box_curvature.png"));
  EXPECT_NE(characterData(readText(dir / "out" / "examples.svg")).find("Generated scenarios"),
            std::string::npos);
}
