#pragma once
// The per-run files of a statistics batch (docs/statistics.md): runs.csv (the deterministic
// columns), timing.csv (the solve times, which differ from call to call) and runs.partial.csv (both,
// appended as runs finish, for resume). Fixed precision and the C locale's decimal point, so equal
// results are equal bytes whatever the thread count or sharding.

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace vleader {

/// One optimisation of a batch: a row of runs.csv (and timing.csv, runs.partial.csv).
struct StatsRunResult {
  int run = 0;
  double weight = 0.0;
  std::uint64_t seed = 0;              ///< statsRunSeed(batch seed, run)
  std::string status;                  ///< solver status ("success", ...), or "no_placement"
  bool feasible = false;               ///< LeaderPlan::feasible and the goal reached
  double time_of_flight = 0.0;         ///< [s], hover times included
  int rotation_maneuvers = 0;          ///< |α| > 0.05 rad
  double min_obstacle_distance = 0.0;  ///< robot surface to the nearest obstacle [m]
  double curvature = 0.0;              ///< Σ |ω_j| Δt_j [rad]
  double solve_ms = 0.0;
};

/// A weight as written: shortest of up to 6 decimals ("0", "25", "12.5"). Weights are compared
/// in this form, so a weight read back is the weight written.
std::string formatWeight(double w);

/// runs.csv: run,weight,seed,status,feasible,time_of_flight,rotation_maneuvers,
/// min_obstacle_distance,curvature (no timing: that differs from run to run).
std::string runsCsvHeader();
std::string runsCsvLine(const StatsRunResult& r);
/// timing.csv: run,weight,solve_ms.
std::string timingCsvHeader();
std::string timingCsvLine(const StatsRunResult& r);
/// runs.partial.csv (resume): the runs.csv columns then solve_ms.
std::string partialCsvHeader();
std::string partialCsvLine(const StatsRunResult& r);

/// Parses runs.csv or runs.partial.csv text. A last line without its newline (an interrupted write)
/// is ignored; any other malformed line throws InputError naming `file` and the line.
std::vector<StatsRunResult> parseRunsCsv(const std::string& text, const std::string& file);
/// Parses timing.csv and sets solve_ms of the matching results.
void applyTimingCsv(const std::string& text, const std::string& file, std::vector<StatsRunResult>& results);

// The files themselves, written atomically.
/// Returns the results as the file holds them (fixed precision, no solve_ms): what a resume or a
/// merge reads back, so a table computed from them is the same bytes either way.
std::vector<StatsRunResult> writeRunsCsv(const std::string& path, const std::vector<StatsRunResult>& results);
std::vector<StatsRunResult> readRunsCsv(const std::string& path);  ///< runs.csv or runs.partial.csv
void writeTimingCsv(const std::string& path, const std::vector<StatsRunResult>& results);
void readTimingCsv(const std::string& path, std::vector<StatsRunResult>& results);  ///< sets solve_ms

/// runs.partial.csv while a batch runs: rewritten with the runs kept (which drops a line cut by
/// an interruption), then each finished run appended and flushed, so an interrupted batch loses
/// at most the runs being solved.
class PartialRunsFile {
 public:
  PartialRunsFile(const std::string& path, const std::vector<StatsRunResult>& kept);
  /// Throws InputError naming the file when the line cannot be written (a full disk): a batch
  /// must not solve on for hours with nothing recorded.
  void append(const StatsRunResult& r);
  void close() { out_.close(); }

 private:
  std::string path_;
  std::ofstream out_;
};

}  // namespace vleader
