// `vleader stats` / `stats-merge` through the real binary on a reduced batch (6 runs x weights
// {0, 1000}): merged shards equal the unsharded batch byte for byte, --jobs does not change the
// result, an interrupted batch resumes, bad arguments exit 2; and on 24 runs x the seven weights,
// the shape of the thesis' Table 6 (6.6).

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "vleader/scenarios/statistics.hpp"

namespace vleader {
namespace {

namespace fs = std::filesystem;

const std::string kBinary = VLEADER_BINARY;
const std::string kScenario = std::string(VLEADER_SCENARIOS_DIR) + "/statistics.yaml";
const std::string kBatch = " --runs 6 --weights 0,1000 --no-figures";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs vleader with `args`; returns its exit code, stderr in *err.
int vleader(const std::string& args, std::string* err = nullptr) {
  const fs::path err_file = fs::temp_directory_path() / ("vleader_stats_err_" + std::to_string(::getpid()));
  const int status = std::system((kBinary + " " + args + " 2>" + err_file.string() + " >/dev/null").c_str());
  if (err) *err = slurp(err_file.string());
  fs::remove(err_file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class StatsBatch : public ::testing::Test {
 protected:
  static fs::path root;
  static void SetUpTestSuite() {
    root = fs::temp_directory_path() / ("vleader_stats_test_" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root);
    // Exit 0, or 1 when some run is infeasible (reported; outputs written either way).
    auto ok = [](int code) { return code == 0 || code == 1; };
    ASSERT_TRUE(ok(vleader("stats " + kScenario + " -o " + dir("all") + kBatch + " --jobs 2")));
    for (int k = 1; k <= 3; ++k)
      ASSERT_TRUE(ok(vleader("stats " + kScenario + " -o " + dir("shard" + std::to_string(k)) + kBatch +
                             " --jobs 1 --shard " + std::to_string(k) + "/3")));
  }
  static void TearDownTestSuite() { fs::remove_all(root); }
  static std::string dir(const std::string& name) { return (root / name).string(); }
};
fs::path StatsBatch::root;

TEST_F(StatsBatch, WritesTheOutputs) {
  for (const char* f : {"runs.csv", "timing.csv", "table.md", "table.csv", "batch.json"})
    EXPECT_TRUE(fs::exists(dir("all") + "/" + f)) << f;
  EXPECT_FALSE(fs::exists(dir("all") + "/runs.partial.csv"));
  const auto runs = parseRunsCsv(slurp(dir("all") + "/runs.csv"), "runs.csv");
  ASSERT_EQ(runs.size(), 12u);
  EXPECT_EQ(runs[0].run, 0);
  EXPECT_EQ(runs[0].weight, 0.0);
  EXPECT_EQ(runs[1].weight, 1000.0);
  EXPECT_EQ(runs[11].run, 5);
}

TEST_F(StatsBatch, MergedShardsEqualTheUnshardedBatchByteForByte) {
  // The shards ran with --jobs 1, the whole batch with --jobs 2: this also shows --jobs does not
  // change the result.
  const int code = vleader("stats-merge " + dir("shard1") + " " + dir("shard2") + " " + dir("shard3") +
                           " -o " + dir("merged") + " --no-figures");
  ASSERT_TRUE(code == 0 || code == 1) << code;
  EXPECT_EQ(slurp(dir("merged") + "/runs.csv"), slurp(dir("all") + "/runs.csv"));
  EXPECT_EQ(slurp(dir("merged") + "/table.csv"), slurp(dir("all") + "/table.csv"));
  EXPECT_EQ(slurp(dir("merged") + "/table.md"), slurp(dir("all") + "/table.md"));
}

TEST_F(StatsBatch, JobsOneAndTwoGiveIdenticalResults) {
  const int code =
      vleader("stats " + kScenario + " -o " + dir("shard1_jobs2") + kBatch + " --jobs 2 --shard 1/3");
  ASSERT_TRUE(code == 0 || code == 1);
  EXPECT_EQ(slurp(dir("shard1_jobs2") + "/runs.csv"), slurp(dir("shard1") + "/runs.csv"));
}

TEST_F(StatsBatch, InterruptedBatchResumesWithoutRecomputing) {
  // An interrupted shard 3/3: two runs finished, a third cut mid-line.
  const auto done = parseRunsCsv(slurp(dir("shard3") + "/runs.csv"), "runs.csv");
  ASSERT_EQ(done.size(), 4u);
  fs::create_directories(dir("resumed"));
  fs::copy_file(dir("shard3") + "/batch.json", dir("resumed") + "/batch.json");
  {
    std::ofstream p(dir("resumed") + "/runs.partial.csv", std::ios::binary);
    p << partialCsvHeader() << "\n"
      << partialCsvLine(done[0]) << "\n"
      << partialCsvLine(done[1]) << "\n"
      << partialCsvLine(done[2]).substr(0, 12);
  }
  std::string err;
  const int code = vleader("stats " + kScenario + " -o " + dir("resumed") +
                               " --runs 6 --weights 0,1000 --no-figures --jobs 1 "
                               "--shard 3/3",
                           &err);
  ASSERT_TRUE(code == 0 || code == 1) << err;
  EXPECT_NE(err.find("2 runs already done"), std::string::npos) << err;
  EXPECT_NE(err.find("stats: 2 runs solved"), std::string::npos) << err;
  EXPECT_EQ(slurp(dir("resumed") + "/runs.csv"), slurp(dir("shard3") + "/runs.csv"));
  EXPECT_FALSE(fs::exists(dir("resumed") + "/runs.partial.csv"));
}

// A batch ended by a signal at some moment (SIGKILL, SIGTERM, SIGINT, SIGHUP after 2 s, or
// before it starts solving when the machine is slow) resumes to runs.csv byte for byte as the
// batch that was never interrupted.
TEST_F(StatsBatch, KilledBatchResumesToTheSameRunsCsv) {
  for (const std::string sig : {"KILL", "TERM", "INT", "HUP"}) {
    const std::string out = dir("killed_" + sig);
    const std::string args = "stats " + kScenario + " -o " + out + kBatch + " --jobs 2";
    const int status = std::system(("timeout -s " + sig + " 2 " + kBinary + " " + args + " >/dev/null 2>&1").c_str());
    (void)status;  // ended by the signal, or finished within the 2 s
    std::string err;
    const int code = vleader(args, &err);
    ASSERT_TRUE(code == 0 || code == 1) << sig << ": " << err;
    EXPECT_EQ(slurp(out + "/runs.csv"), slurp(dir("all") + "/runs.csv")) << sig;
    EXPECT_FALSE(fs::exists(out + "/runs.partial.csv")) << sig;
  }
}

TEST_F(StatsBatch, EveryRunIsFeasible) {
  for (const auto& r : parseRunsCsv(slurp(dir("all") + "/runs.csv"), "runs.csv"))
    EXPECT_TRUE(r.feasible) << "run " << r.run << " weight " << r.weight << ": " << r.status;
}

// Thesis 6.6, Table 6, on a reduced batch of the shipped course (24 runs, all seven weights): the
// higher the rotation weight, the fewer maneuvers, replaced by curves that come closer to the
// obstacles. Not an exact table (runs are local optima), so the checks allow noise where said.
TEST(StatsTrend, FollowsTheShapeOfTable6) {
  constexpr int kRuns = 24;
  const std::vector<double> weights = {0, 25, 50, 75, 150, 300, 1000};
  const fs::path out = fs::temp_directory_path() / ("vleader_stats_trend_" + std::to_string(::getpid()));
  fs::remove_all(out);
  ASSERT_EQ(vleader("stats " + kScenario + " -o " + out.string() + " --runs " + std::to_string(kRuns) +
                    " --jobs 2 --no-figures"),
            0)
      << "exit 0: every run feasible";
  const auto runs = parseRunsCsv(slurp((out / "runs.csv").string()), "runs.csv");
  ASSERT_EQ(runs.size(), kRuns * weights.size());
  const auto t = statsTable(runs, weights);
  const std::string table = slurp((out / "table.md").string());
  std::set<int> distinct;
  bool one_maneuver = false;
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(t[k].feasible, kRuns) << table;
    distinct.insert(t[k].maneuvers_2);
    one_maneuver = one_maneuver || t[k].maneuvers_1 > 0;
    // Monotone within noise: a run may keep at a higher weight a maneuver it gave up at a lower
    // one (each weight is its own local optimum), one run in 24 of slack.
    if (k > 0) {
      EXPECT_LE(t[k].maneuvers_2, t[k - 1].maneuvers_2 + 1) << table;
      EXPECT_GE(t[k].avg_curvature, t[k - 1].avg_curvature - 0.05) << table;
    }
  }
  // Thesis: 299 of 300 keep both at weight 0, 38 at 1000; here ≥ 95 % and ≤ 40 %.
  EXPECT_GE(t.front().maneuvers_2, kRuns * 95 / 100) << table;
  EXPECT_LE(t.back().maneuvers_2, kRuns * 40 / 100) << table;
  EXPECT_GE(distinct.size(), 4u) << "a gradual fall, not a step\n" << table;
  EXPECT_TRUE(one_maneuver) << "some runs give up one maneuver only\n" << table;
  // Curves replace maneuvers and cut the corners closer to the obstacles. A replaced maneuver
  // adds about π/2 rad of curvature to its run and at weight 1000 most runs replaced at least one
  // (+1.7 rad measured on these runs): at least +0.75 rad on average.
  EXPECT_GT(t.back().avg_curvature, t.front().avg_curvature + 0.75) << table;
  EXPECT_LT(t.back().avg_min_obstacle_distance, t.front().avg_min_obstacle_distance) << table;
  fs::remove_all(out);
}

TEST_F(StatsBatch, MergeRejectsDuplicatesAndMissingShards) {
  std::string err;
  EXPECT_EQ(vleader("stats-merge " + dir("shard1") + " " + dir("shard1") + " -o " + dir("dup"), &err), 2);
  EXPECT_NE(err.find("is in both"), std::string::npos) << err;
  EXPECT_EQ(vleader("stats-merge " + dir("shard1") + " " + dir("shard2") + " -o " + dir("missing"), &err), 2);
  EXPECT_NE(err.find("missing"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir("missing") + "/runs.csv"));
}

TEST(StatsArgs, BadArgumentsExitTwoWithAClearMessage) {
  const fs::path out = fs::temp_directory_path() / ("vleader_stats_bad_" + std::to_string(::getpid()));
  const std::string base = "stats " + kScenario + " -o " + out.string() + " ";
  const std::pair<const char*, const char*> cases[] = {
      {"--shard 4/3", "--shard"},    {"--shard 0/3", "--shard"},   {"--shard x", "--shard"},
      {"--weights ''", "--weights"}, {"--weights ,", "--weights"}, {"--runs -3", "--runs"},
      {"--runs 0", "--runs"},        {"--jobs 0", "--jobs"}};
  for (const auto& [args, key] : cases) {
    std::string err;
    EXPECT_EQ(vleader(base + args, &err), 2) << args;
    EXPECT_NE(err.find(key), std::string::npos) << args << ": " << err;
  }
  EXPECT_FALSE(fs::exists(out)) << "a bad argument must not create the output directory";
  fs::remove_all(out);
}

}  // namespace
}  // namespace vleader
