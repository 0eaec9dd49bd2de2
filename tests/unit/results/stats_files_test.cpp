// The statistics batch files (docs/statistics.md): runs.csv, timing.csv, runs.partial.csv,
// table.csv, table.md, batch.json written and read back, and malformed ones refused.

#include <gtest/gtest.h>

#include <cmath>

#include "results_dir.hpp"
#include "vleader/common/input_error.hpp"
#include "vleader/results/stats_batch_file.hpp"
#include "vleader/results/stats_runs_file.hpp"
#include "vleader/results/stats_table_file.hpp"

using namespace vleader;

namespace {

using StatsFiles = ResultsDir;

StatsRunResult runResult(int run, double weight, int maneuvers, double tof) {
  const std::uint64_t seed = 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(run);
  return {run, weight, seed, "success", true, tof, maneuvers, 1.0 + run, 0.5 * maneuvers, 12.345};
}

}  // namespace

TEST_F(StatsFiles, StatsRunsAndTiming) {
  StatsRunResult a{0, 25, 123456789012345ULL, "success", true, 25.5, 2, 1.25, 0.75, 812.5};
  StatsRunResult b{1, 12.5, 7, "no_placement", false, 0, 0, 0, 0, 3.25};
  const auto written = writeRunsCsv(path("runs.csv"), {a, b});
  auto read = readRunsCsv(path("runs.csv"));
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(runsCsvLine(read[0]), runsCsvLine(a));
  EXPECT_EQ(read[0].seed, a.seed);
  EXPECT_EQ(read[1].weight, 12.5);
  EXPECT_EQ(read[1].status, "no_placement");
  EXPECT_EQ(read[0].solve_ms, 0.0);  // not in runs.csv
  EXPECT_EQ(runsCsvLine(written[1]), runsCsvLine(read[1]));
  writeTimingCsv(path("timing.csv"), {a, b});
  readTimingCsv(path("timing.csv"), read);
  EXPECT_EQ(read[0].solve_ms, 812.5);
  EXPECT_EQ(read[1].solve_ms, 3.25);
}

TEST_F(StatsFiles, StatsPartialFileResumes) {
  StatsRunResult a{0, 0, 1, "success", true, 20, 2, 1, 0.5, 100};
  StatsRunResult b = a;
  b.run = 1;
  {
    PartialRunsFile p(path("runs.partial.csv"), {a});
    p.append(b);
  }
  const auto read = readRunsCsv(path("runs.partial.csv"));
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(partialCsvLine(read[1]), partialCsvLine(b));
  // A line cut by an interruption is dropped.
  write("cut.csv", partialCsvHeader() + "\n" + partialCsvLine(a) + "\n" + partialCsvLine(b).substr(0, 7));
  EXPECT_EQ(readRunsCsv(path("cut.csv")).size(), 1u);
}

TEST_F(StatsFiles, StatsTable) {
  StatsTableColumn c0{0, 3, 3, 2, 1, 0, 1, 25.5, 1.25, 0.75};
  StatsTableColumn c1{1000, 3, 0, 0, 0, 0, 0, NAN, NAN, NAN};
  writeStatsTableCsv(path("table.csv"), {c0, c1});
  const auto t = readStatsTableCsv(path("table.csv"));
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(statsTableCsv(t), statsTableCsv({c0, c1}));
  EXPECT_EQ(t[0].maneuvers_more, 1);
  EXPECT_EQ(t[0].avg_time_of_flight, 25.5);
  EXPECT_TRUE(std::isnan(t[1].avg_curvature));
  writeStatsTableMarkdown(path("table.md"), {c0, c1});
  EXPECT_NE(readText("table.md").find("| 2 rotation maneuvers | 2 | 0 |"), std::string::npos);
}

TEST_F(StatsFiles, StatsBatch) {
  StatsBatch b;
  b.scenario = "/abs/statistics.yaml";
  b.runs = 300;
  b.weights = {0, 12.5, 1000};
  b.seed = 18446744073709551615ULL;
  b.shard = {2, 3};
  writeBatchJson(path("batch.json"), b);
  const StatsBatch r = readBatchJson(path("batch.json"));
  EXPECT_TRUE(r.sameBatch(b));
  EXPECT_EQ(r.seed, b.seed);
  EXPECT_EQ(r.shard.index, 2);
  EXPECT_EQ(r.shard.count, 3);
  StatsBatch other = b;
  other.weights[1] = 12.6;
  EXPECT_FALSE(r.sameBatch(other));
}

TEST_F(Malformed, StatsFiles) {
  expectError("runs.csv", runsCsvHeader() + "\n1,2,3\n", [](const std::string& p) { readRunsCsv(p); }, 2,
              "expected 9 columns");
  expectError("runs.csv", "bad,header\n", [](const std::string& p) { readRunsCsv(p); }, 1, "unexpected header");
  expectError("runs.csv", runsCsvHeader() + "\n0,0,1,success,yes,1,2,1,1\n", [](const std::string& p) { readRunsCsv(p); },
              2, "feasible");
  expectError("timing.csv", "run,weight,solve_ms\n0,0,fast\n", [](const std::string& p) {
    std::vector<StatsRunResult> r;
    readTimingCsv(p, r);
  }, 2, "solve_ms");
  expectError("table.csv", "quantity,0\nmaneuvers_2,x\n", [](const std::string& p) { readStatsTableCsv(p); }, 2,
              "maneuvers_2");
  expectError("batch.json", R"({"scenario":"s","runs":3,"weights":["0"],"seed":1,"shard":"4/3"})",
              [](const std::string& p) { readBatchJson(p); }, 0, "shard");
  expectError("batch.json", R"({"scenario":"s","runs":3,"weights":[0],"seed":1,"shard":"1/1"})",
              [](const std::string& p) { readBatchJson(p); }, 0, "weights[0]");
}

TEST(StatsShardArg, ParsesKOverN) {
  const StatsShard s = parseShard("2/3");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 3);
  EXPECT_FALSE(s.contains(0));
  EXPECT_TRUE(s.contains(1));
  EXPECT_TRUE(s.contains(4));
  EXPECT_NO_THROW(parseShard("3/3"));
  EXPECT_NO_THROW(parseShard("1/1"));
  for (const char* bad : {"4/3", "0/3", "1/0", "-1/3", "a/b", "1/", "/3", "3", "", "1/3/4", " 1/3"})
    EXPECT_THROW(parseShard(bad), InputError) << bad;
  try {
    parseShard("4/3");
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key_path, "--shard");
    EXPECT_NE(std::string(e.what()).find("4/3"), std::string::npos);
  }
}

TEST(StatsShardArg, ShardsPartitionTheRuns) {
  for (int run = 0; run < 20; ++run) {
    int owners = 0;
    for (int k = 1; k <= 3; ++k) owners += StatsShard{k, 3}.contains(run) ? 1 : 0;
    EXPECT_EQ(owners, 1);
  }
}

TEST(StatsFormats, LinesRoundTripAndTimingIsSeparate) {
  const StatsRunResult r = runResult(3, 12.5, 2, 28.123456789);
  const std::string line = runsCsvLine(r);
  EXPECT_EQ(line.find("12.345"), std::string::npos) << "runs.csv must not carry timing";
  const auto parsed = parseRunsCsv(runsCsvHeader() + "\n" + line + "\n", "runs.csv");
  ASSERT_EQ(parsed.size(), 1u);
  EXPECT_EQ(runsCsvLine(parsed[0]), line);
  EXPECT_EQ(parsed[0].seed, r.seed);
  EXPECT_EQ(formatWeight(12.5), "12.5");
  EXPECT_EQ(formatWeight(1000), "1000");
  EXPECT_EQ(formatWeight(0), "0");
  const auto partial = parseRunsCsv(partialCsvHeader() + "\n" + partialCsvLine(r) + "\n", "runs.partial.csv");
  ASSERT_EQ(partial.size(), 1u);
  EXPECT_DOUBLE_EQ(partial[0].solve_ms, 12.345);
}

TEST(StatsFormats, InterruptedLastLineIsDropped) {
  const std::string text = partialCsvHeader() + "\n" + partialCsvLine(runResult(0, 0, 2, 28)) + "\n" +
                           partialCsvLine(runResult(1, 0, 2, 28)).substr(0, 10);
  EXPECT_EQ(parseRunsCsv(text, "runs.partial.csv").size(), 1u);
  EXPECT_THROW(parseRunsCsv("bad,header\n", "x.csv"), InputError);
  EXPECT_THROW(parseRunsCsv(runsCsvHeader() + "\n1,2,3\n", "x.csv"), InputError);
}
