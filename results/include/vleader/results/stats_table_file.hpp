#pragma once
// table.csv and table.md of a statistics batch: thesis Table 6's layout (rows: maneuver counts,
// averages; columns: weights). table.md is for reading; table.csv is the one read back.

#include <string>
#include <vector>

namespace vleader {

/// Table 6 at one weight. Runs with more than two maneuvers are counted in maneuvers_2 ("two or more").
struct StatsTableColumn {
  double weight = 0.0;
  int runs = 0;
  int feasible = 0;
  int maneuvers_2 = 0, maneuvers_1 = 0, maneuvers_0 = 0;
  int maneuvers_more = 0;  ///< of maneuvers_2, those with more than two
  /// Averages over the feasible runs (NaN when there are none).
  double avg_time_of_flight = 0.0, avg_min_obstacle_distance = 0.0, avg_curvature = 0.0;
};

std::string statsTableCsv(const std::vector<StatsTableColumn>& table);
std::string statsTableMarkdown(const std::vector<StatsTableColumn>& table);

void writeStatsTableCsv(const std::string& path, const std::vector<StatsTableColumn>& table);
void writeStatsTableMarkdown(const std::string& path, const std::vector<StatsTableColumn>& table);

/// Averages as written (6 decimals; "nan" for a weight without feasible runs). Throws InputError
/// naming the file, the line and the row of a missing or bad value.
std::vector<StatsTableColumn> readStatsTableCsv(const std::string& path);

}  // namespace vleader
