#pragma once
// Two result directories' logs side by side (`vleader compare`, docs/outputs.md "compare"):
// metrics.json and events.json value by value (numbers within a relative + absolute tolerance,
// the wall-clock `*_ms` keys ignored, everything else exact), trajectory.csv point by point
// within a distance, scene.json's obstacles and sizes within the same distance (names, shapes and
// the scenario exact). The figures are render's (render/result_compare.hpp).

#include <string>
#include <vector>

namespace vleader {

struct CompareTolerances {
  double distance = 1e-3;         ///< [m] trajectory points, scene.json's coordinates and sizes
  double metric_relative = 1e-6;  ///< metrics.json, events.json, scene.json's discovered_at
  double metric_absolute = 1e-9;
  /// |expected - actual| <= metric_absolute + metric_relative * max(|expected|, |actual|)
  bool metricsEqual(double expected, double actual) const;
};

/// One file that differs, and why (one line).
struct FileDifference {
  std::string file;    ///< relative to the result directory: "scene.json", "figures/plan.png"
  std::string reason;
};

/// The log files of two result directories (written by `run` or `plan`): trajectory.csv,
/// scene.json and metrics.json (each must be on both sides), events.json (on both or on neither:
/// `plan` writes none). Empty when they agree. Throws InputError naming the path of a missing
/// directory, of a file found on one side only, and of a malformed file (its reader's message).
std::vector<FileDifference> compareResultLogs(const std::string& expected_dir, const std::string& actual_dir,
                                              const CompareTolerances& tolerances);

}  // namespace vleader
