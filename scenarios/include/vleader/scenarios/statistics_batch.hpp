#pragma once
// The rules of a statistics batch's directories (docs/statistics.md): which finished runs a
// directory already holds (resume) and how sharded directories join (stats-merge). The files
// themselves are results' (stats_batch_file.hpp, stats_runs_file.hpp).

#include <string>
#include <vector>

#include "vleader/results/stats_batch_file.hpp"
#include "vleader/results/stats_runs_file.hpp"

namespace vleader {

/// Resume: the finished runs of batch `b` in `dir` — from runs.partial.csv of an interrupted
/// call, else runs.csv (with timing.csv's times) of a finished one; none when `dir` holds neither.
/// InputError when `dir` holds results without batch.json or results of another batch (scenario,
/// runs, weights, seed or shard differ).
std::vector<StatsRunResult> resumedStatsRuns(const std::string& dir, const StatsBatch& b);

struct MergedStats {
  StatsBatch batch;                  ///< the common batch, unsharded
  std::vector<StatsRunResult> runs;  ///< every run of every directory, in the order read
};

/// stats-merge: the runs of finished shard directories of one batch. InputError when a
/// directory is not a finished stats directory (no batch.json or runs.csv), belongs to another
/// batch, a (run, weight) is in two directories, or any (run, weight) of the batch is missing
/// (the first ten listed): an incomplete merge writes nothing.
MergedStats mergeStatsDirectories(const std::vector<std::string>& dirs);

}  // namespace vleader
