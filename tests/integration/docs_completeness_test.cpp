// docs/outputs.md documents every key and column the program writes: a flight and a plan are run
// through the real binary and each metrics.json key, events.json type and field, scene.json key
// and CSV header must appear in the document (as `name`, or the header verbatim).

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
    doc_ = readText(fs::path(scenarios).parent_path() / "docs" / "outputs.md");
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static bool documented(const std::string& name) { return doc_.find("`" + name + "`") != std::string::npos; }

  static inline fs::path dir_;
  static inline std::string doc_;
  static inline int run_rc_ = -1, plan_rc_ = -1;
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
