#include "vleader/scenarios/statistics_batch.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <utility>

#include "vleader/common/input_error.hpp"

namespace vleader {
namespace {

namespace fs = std::filesystem;

InputError dirError(const std::string& dir, const std::string& what) {
  InputLocation at;
  at.file = dir;
  return InputError(at, what);
}

std::vector<StatsRunResult> finishedRuns(const std::string& dir) {
  auto runs = readRunsCsv(dir + "/runs.csv");
  if (fs::exists(dir + "/timing.csv")) readTimingCsv(dir + "/timing.csv", runs);
  return runs;
}

}  // namespace

std::vector<StatsRunResult> resumedStatsRuns(const std::string& dir, const StatsBatch& b) {
  const std::string batch_file = dir + "/batch.json", partial_file = dir + "/runs.partial.csv";
  const bool has_partial = fs::exists(partial_file), has_runs = fs::exists(dir + "/runs.csv");
  if (!has_partial && !has_runs) return {};
  if (!fs::exists(batch_file)) throw dirError(dir, "holds results without batch.json; choose another output directory");
  const StatsBatch old = readBatchJson(batch_file);
  if (!old.sameBatch(b) || old.shard.index != b.shard.index || old.shard.count != b.shard.count)
    throw dirError(dir, "holds a different batch (scenario, runs, weights, seed or shard differ: see " + batch_file +
                            "); choose another output directory or delete it");
  return has_partial ? readRunsCsv(partial_file) : finishedRuns(dir);
}

MergedStats mergeStatsDirectories(const std::vector<std::string>& dirs) {
  std::optional<StatsBatch> batch;
  MergedStats m;
  std::map<std::pair<int, std::string>, std::string> seen;  // (run, weight) -> directory
  for (const auto& dir : dirs) {
    if (!fs::exists(dir + "/batch.json") || !fs::exists(dir + "/runs.csv"))
      throw dirError(dir, "is not a finished stats directory (no batch.json or runs.csv)");
    const StatsBatch b = readBatchJson(dir + "/batch.json");
    if (batch && !batch->sameBatch(b))
      throw dirError(dir, "belongs to a different batch than " + dirs.front() + " (scenario, runs, weights or seed differ)");
    if (!batch) batch = b;
    for (const auto& r : finishedRuns(dir)) {
      const auto key = std::make_pair(r.run, formatWeight(r.weight));
      const auto [it, fresh] = seen.emplace(key, dir);
      if (!fresh)
        throw dirError(dir, "run " + std::to_string(r.run) + " at weight " + key.second + " is in both " +
                                it->second + " and " + dir);
      m.runs.push_back(r);
    }
  }
  if (!batch) throw dirError("", "stats-merge needs at least one directory");
  m.batch = *batch;
  m.batch.shard = StatsShard{};
  std::vector<std::string> missing;
  for (int run = 0; run < m.batch.runs; ++run)
    for (double w : m.batch.weights)
      if (!seen.count({run, formatWeight(w)})) missing.push_back(std::to_string(run) + "@" + formatWeight(w));
  if (!missing.empty()) {
    std::string list;
    for (std::size_t i = 0; i < missing.size() && i < 10; ++i) list += (i ? ", " : "") + missing[i];
    if (missing.size() > 10) list += ", ...";
    throw dirError(dirs.front(), "stats-merge: " + std::to_string(missing.size()) + " of " +
                                     std::to_string(m.batch.runs * m.batch.weights.size()) +
                                     " results (run@weight) are missing; a shard not given or not finished? " + list);
  }
  return m;
}

}  // namespace vleader
