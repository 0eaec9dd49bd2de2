// The directory rules of a statistics batch (statistics_batch.hpp): resume takes only the same
// batch's runs, a merge joins shards of one batch and refuses duplicates, gaps and strangers —
// on real batch files written by the results writers.

#include "vleader/scenarios/statistics_batch.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "scratch.hpp"
#include "vleader/common/input_error.hpp"

namespace vleader {
namespace {

namespace fs = std::filesystem;

StatsBatch batchOf(int runs, std::vector<double> weights, int shard_index = 1, int shard_count = 1) {
  StatsBatch b;
  b.scenario = "/somewhere/statistics.yaml";
  b.runs = runs;
  b.weights = std::move(weights);
  b.seed = 7;
  b.shard.index = shard_index;
  b.shard.count = shard_count;
  return b;
}

StatsRunResult runOf(int run, double weight) {
  StatsRunResult r;
  r.run = run;
  r.weight = weight;
  r.seed = 100 + run;
  r.status = "success";
  r.feasible = true;
  r.time_of_flight = 20.0 + run;
  r.rotation_maneuvers = run % 3;
  r.min_obstacle_distance = 0.5;
  r.curvature = 1.25;
  return r;
}

// A finished directory of `b` holding the given runs.
std::string finished(const std::string& dir, const StatsBatch& b, const std::vector<StatsRunResult>& runs) {
  fs::create_directories(dir);
  writeBatchJson(dir + "/batch.json", b);
  writeRunsCsv(dir + "/runs.csv", runs);
  return dir;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class StatsBatchDirs : public ::testing::Test {
 protected:
  std::string dir(const std::string& name) const { return (root / name).string(); }
  const fs::path root = test::scratchDir("stats_batch_dirs");
};

TEST_F(StatsBatchDirs, ResumeTakesTheSameBatchsRunsAndRefusesAnother) {
  const StatsBatch b = batchOf(2, {0, 75});
  EXPECT_TRUE(resumedStatsRuns(dir("empty"), b).empty());
  finished(dir("done"), b, {runOf(0, 0), runOf(0, 75)});
  EXPECT_EQ(resumedStatsRuns(dir("done"), b).size(), 2u);
  const std::string other = messageOf([&] { resumedStatsRuns(dir("done"), batchOf(2, {0, 80})); });
  EXPECT_NE(other.find("different batch"), std::string::npos) << other;
  fs::create_directories(dir("orphan"));
  writeRunsCsv(dir("orphan") + "/runs.csv", {runOf(0, 0)});
  EXPECT_NE(messageOf([&] { resumedStatsRuns(dir("orphan"), b); }).find("without batch.json"), std::string::npos);
}

TEST_F(StatsBatchDirs, MergeJoinsShardsOfOneBatch) {
  const std::string a = finished(dir("a"), batchOf(2, {0, 75}, 1, 2), {runOf(0, 0), runOf(0, 75)});
  const std::string b = finished(dir("b"), batchOf(2, {0, 75}, 2, 2), {runOf(1, 0), runOf(1, 75)});
  const MergedStats m = mergeStatsDirectories({a, b});
  EXPECT_EQ(m.runs.size(), 4u);
  EXPECT_EQ(m.batch.shard.count, StatsShard{}.count);  // the merged batch is unsharded
  EXPECT_EQ(m.runs[2].run, 1);
}

TEST_F(StatsBatchDirs, MergeRefusesDuplicatesGapsAndOtherBatches) {
  const std::string a = finished(dir("a"), batchOf(2, {0, 75}, 1, 2), {runOf(0, 0), runOf(0, 75)});
  const std::string twice = finished(dir("twice"), batchOf(2, {0, 75}, 2, 2), {runOf(0, 75), runOf(1, 0)});
  EXPECT_NE(messageOf([&] { mergeStatsDirectories({a, twice}); }).find("is in both"), std::string::npos);
  const std::string gap = messageOf([&] { mergeStatsDirectories({a}); });
  EXPECT_NE(gap.find("2 of 4 results"), std::string::npos) << gap;
  EXPECT_NE(gap.find("1@0"), std::string::npos) << gap;
  const std::string stranger = finished(dir("stranger"), batchOf(2, {0, 75, 150}), {runOf(1, 0)});
  EXPECT_NE(messageOf([&] { mergeStatsDirectories({a, stranger}); }).find("different batch"), std::string::npos);
  fs::create_directories(dir("unfinished"));
  EXPECT_NE(messageOf([&] { mergeStatsDirectories({a, dir("unfinished")}); }).find("not a finished"),
            std::string::npos);
}

}  // namespace
}  // namespace vleader
