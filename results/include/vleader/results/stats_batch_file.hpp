#pragma once
// batch.json of a statistics directory: what the batch is (docs/statistics.md). Resume refuses a
// directory of another batch and stats-merge refuses shards of different batches by it.

#include <cstdint>
#include <string>
#include <vector>

#include "vleader/results/provenance.hpp"

namespace vleader {

/// A slice of a batch: the runs with index % count == index - 1 (index is 1-based, as Slurm's
/// SLURM_ARRAY_TASK_ID with --array=1-N).
struct StatsShard {
  int index = 1;
  int count = 1;
  bool contains(int run) const { return run % count == index - 1; }
};

/// Parses "K/N" with 1 <= K <= N; throws InputError at key `--shard` otherwise.
StatsShard parseShard(const std::string& text);

struct StatsBatch {
  std::string scenario;  ///< absolute path
  int runs = 0;
  std::vector<double> weights;  ///< written as formatWeight strings
  std::uint64_t seed = 1;
  StatsShard shard;
  Provenance provenance;  ///< written with batch.json; not part of sameBatch

  /// The same batch apart from the shard (weights compared as written).
  bool sameBatch(const StatsBatch& o) const;
};

void writeBatchJson(const std::string& path, const StatsBatch& b);
/// Throws InputError naming the file (and the key) when it is not a batch file.
StatsBatch readBatchJson(const std::string& path);

}  // namespace vleader
