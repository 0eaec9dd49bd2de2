// docs/outputs.md documents every key and column the program writes: a flight, a plan, a small
// statistics batch and an MRS bundle are made with the real binary and each metrics.json key,
// events.json type and field, scene.json and batch.json key, provenance key, CSV header and bundle
// file must appear in the document (as `name`, or the header verbatim). Every JSON output carries
// the provenance of the scenario that made it.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json readJson(const fs::path& path) { return nlohmann::json::parse(readText(path)); }

std::string firstLine(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

class OutputsDoc : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("vleader_docs_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    const std::string bin = VLEADER_BINARY, scenarios = VLEADER_SCENARIOS_DIR;
    // 6.2: a maneuver, a discovery, a re-plan and a fallback, so most event types occur.
    run_rc_ = std::system((bin + " -q run " + scenarios + "/obstacle_avoidance.yaml -o " + (dir_ / "run").string() +
                           " --no-figures")
                              .c_str());
    plan_rc_ = std::system(
        (bin + " -q plan " + scenarios + "/corridor.yaml -o " + (dir_ / "plan").string() + " --no-figures").c_str());
    stats_rc_ = std::system((bin + " -q stats " + scenarios + "/statistics.yaml -o " + (dir_ / "stats").string() +
                             " --runs 1 --weights 0 --seed 7 --no-figures")
                                .c_str());
    mrs_rc_ = std::system(
        (bin + " -q export mrs " + (dir_ / "run").string() + " -o " + (dir_ / "bundle").string() + " 2>/dev/null")
            .c_str());
    doc_ = readText(fs::path(scenarios).parent_path() / "docs" / "outputs.md");
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static bool documented(const std::string& name) { return doc_.find("`" + name + "`") != std::string::npos; }

  static inline fs::path dir_;
  static inline std::string doc_;
  static inline int run_rc_ = -1, plan_rc_ = -1, stats_rc_ = -1, mrs_rc_ = -1;
};

TEST_F(OutputsDoc, EveryMetricsKeyOfRunAndPlanIsDocumented) {
  ASSERT_EQ(run_rc_, 0);
  ASSERT_EQ(plan_rc_, 0);
  ASSERT_FALSE(doc_.empty());
  for (const char* which : {"run", "plan"}) {
    const auto m = readJson(dir_ / which / "metrics.json");
    for (const auto& item : m.items()) EXPECT_TRUE(documented(item.key())) << which << " metrics.json: " << item.key();
  }
}

TEST_F(OutputsDoc, EveryEventTypeAndFieldIsDocumented) {
  ASSERT_EQ(run_rc_, 0);
  const auto events = readJson(dir_ / "run" / "events.json");
  std::set<std::string> types;
  for (const auto& e : events["events"]) {
    types.insert(e["type"].get<std::string>());
    for (const auto& item : e.items()) EXPECT_TRUE(documented(item.key())) << "event field " << item.key();
  }
  for (const auto& t : types) EXPECT_TRUE(documented(t)) << "event type " << t;
  EXPECT_GE(types.size(), 3u);  // the flight above has a maneuver, a discovery and a re-plan
}

TEST_F(OutputsDoc, EverySceneKeyAndCsvHeaderIsDocumented) {
  ASSERT_EQ(run_rc_, 0);
  const auto scene = readJson(dir_ / "run" / "scene.json");  // alive while its items are read
  for (const auto& item : scene.items()) EXPECT_TRUE(documented(item.key())) << "scene.json: " << item.key();
  for (const char* csv : {"trajectory.csv", "objectives.csv"}) {
    const std::string header = firstLine(dir_ / "run" / csv);
    EXPECT_NE(doc_.find("`" + header + "`"), std::string::npos) << csv << " header " << header;
  }
  EXPECT_EQ(firstLine(dir_ / "plan" / "trajectory.csv"), firstLine(dir_ / "run" / "trajectory.csv"));
}

// The statistics batch's files: its CSV headers and batch.json's keys.
TEST_F(OutputsDoc, EveryStatsColumnAndBatchKeyIsDocumented) {
  ASSERT_EQ(stats_rc_, 0);
  for (const char* csv : {"runs.csv", "timing.csv"}) {
    const std::string header = firstLine(dir_ / "stats" / csv);
    EXPECT_NE(doc_.find("`" + header + "`"), std::string::npos) << csv << " header " << header;
  }
  // table.csv: one column per weight after `quantity`, one row per documented quantity.
  EXPECT_EQ(firstLine(dir_ / "stats" / "table.csv"), "quantity,0");
  EXPECT_NE(doc_.find("`quantity,<weight>,…`"), std::string::npos);
  std::ifstream table(dir_ / "stats" / "table.csv");
  std::string line;
  std::getline(table, line);
  int rows = 0;
  while (std::getline(table, line)) {
    EXPECT_TRUE(documented(line.substr(0, line.find(',')))) << "table.csv row " << line;
    ++rows;
  }
  EXPECT_GE(rows, 9);
  const auto batch = readJson(dir_ / "stats" / "batch.json");
  for (const auto& item : batch.items()) EXPECT_TRUE(documented(item.key())) << "batch.json: " << item.key();
}

// Every file of an MRS bundle (uavN.txt, ros2/uavN.yaml by their pattern) is in the bundle's table.
TEST_F(OutputsDoc, EveryMrsBundleFileIsDocumented) {
  ASSERT_EQ(mrs_rc_, 0);
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir_ / "bundle")) {
    if (!e.is_regular_file()) continue;
    const std::string rel = std::regex_replace(fs::relative(e.path(), dir_ / "bundle").string(), std::regex("uav[0-9]+"), "uavN");
    EXPECT_TRUE(documented(rel)) << "bundle file " << rel;
    ++files;
  }
  EXPECT_GE(files, 8);
}

// Every JSON output of run, plan and stats has format_version and the provenance: the version of
// the program that wrote it, the scenario file's SHA-256 (computed here independently with
// sha256sum), the seed and both solvers; and each of those keys is documented.
TEST_F(OutputsDoc, EveryJsonOutputCarriesItsProvenance) {
  ASSERT_EQ(run_rc_, 0);
  ASSERT_EQ(plan_rc_, 0);
  ASSERT_EQ(stats_rc_, 0);
  const std::string scenarios = VLEADER_SCENARIOS_DIR;
  const auto sha = [&](const std::string& scenario) {
    const fs::path out = dir_ / (scenario + ".sha");
    EXPECT_EQ(std::system(("sha256sum < " + scenarios + "/" + scenario + ".yaml > " + out.string()).c_str()), 0);
    return readText(out).substr(0, 64);
  };
  std::string version = readText(fs::path(scenarios).parent_path() / "CMakeLists.txt");
  const std::string marker = "project(vleader VERSION ";
  ASSERT_NE(version.find(marker), std::string::npos);
  version = version.substr(version.find(marker) + marker.size());
  version = version.substr(0, version.find_first_not_of("0123456789."));
  struct Expected {
    fs::path file;
    std::string scenario;
    unsigned long long seed;
  };
  int checked = 0;
  for (const Expected& e : std::vector<Expected>{{dir_ / "run" / "metrics.json", "obstacle_avoidance", 1},
                                                 {dir_ / "run" / "events.json", "obstacle_avoidance", 1},
                                                 {dir_ / "run" / "scene.json", "obstacle_avoidance", 1},
                                                 {dir_ / "plan" / "metrics.json", "corridor", 1},
                                                 {dir_ / "plan" / "scene.json", "corridor", 1},
                                                 {dir_ / "stats" / "batch.json", "statistics", 7}}) {
    const auto j = readJson(e.file);
    EXPECT_EQ(j.value("format_version", 0), 1) << e.file;
    ASSERT_TRUE(j.contains("provenance")) << e.file;
    const auto& p = j["provenance"];
    EXPECT_EQ(p.value("vleader_version", ""), version) << e.file;
    EXPECT_EQ(p.value("scenario_sha256", ""), sha(e.scenario)) << e.file;
    EXPECT_EQ(p.value("seed", 0ull), e.seed) << e.file;
    EXPECT_EQ(p["solvers"].value("leader", ""), "sqp") << e.file;  // the shipped scenarios' defaults
    EXPECT_EQ(p["solvers"].value("follower", ""), "slsqp") << e.file;
    for (const auto& item : p.items()) EXPECT_TRUE(documented(item.key())) << "provenance." << item.key();
    ++checked;
  }
  EXPECT_TRUE(documented("format_version") && documented("provenance"));
  // No other JSON file is written by these commands (a new one must be added above).
  int json_files = 0;
  for (const char* d : {"run", "plan", "stats"})
    for (const auto& f : fs::recursive_directory_iterator(dir_ / d)) json_files += f.path().extension() == ".json";
  EXPECT_EQ(json_files, checked);
}

// The options of the export and compare commands are in their docs (docs/import.md, docs/outputs.md),
// read off `--help` so that an option added later is caught too; -o/--output is documented as -o.
TEST(CommandsDoc, EveryOptionOfExportAndCompareIsDocumented) {
  const fs::path docs = fs::path(VLEADER_SCENARIOS_DIR).parent_path() / "docs";
  const std::string doc = readText(docs / "outputs.md") + readText(docs / "import.md");
  const fs::path help = fs::temp_directory_path() / ("vleader_help_" + std::to_string(::getpid()));
  for (const char* cmd : {"compare", "export sdf", "export mrs"}) {
    ASSERT_EQ(std::system((std::string(VLEADER_BINARY) + " " + cmd + " --help > " + help.string()).c_str()), 0);
    const std::string text = readText(help);
    const std::regex option("--[a-z][a-z-]+");
    std::set<std::string> options;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), option); it != std::sregex_iterator(); ++it)
      options.insert(it->str());
    EXPECT_GE(options.size(), 3u) << cmd;
    for (const auto& o : options) {
      if (o == "--help" || o == "--output") continue;
      EXPECT_NE(doc.find(o), std::string::npos) << cmd << " " << o;
    }
  }
  fs::remove(help);
}

}  // namespace
