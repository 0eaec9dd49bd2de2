// `vleader compare EXPECTED_DIR ACTUAL_DIR`: two result directories side by side (docs/outputs.md,
// "vleader compare"); results compares the logs, render the figures. Exit 0 equal, 1 different
// (one line per differing file on stdout), 2 bad input.

#include <iostream>
#include <memory>

#include "command.hpp"
#include "vleader/common/atomic_file.hpp"
#include "vleader/render/result_compare.hpp"

namespace vleader::cli {
namespace {

struct CompareArgs {
  std::string expected, actual, diff_dir;
  CompareTolerances tolerances;
  std::vector<double> metric_tolerance{1e-6, 1e-9};
  // The golden figure tests' thresholds: anti-aliased edges may move by a pixel between Mesa
  // builds while the mean stays tiny; a changed colour or a moved element exceeds both.
  render::CompareThresholds thresholds{64.0, 0.25};
  bool no_figures = false;
};

std::function<int()> setupCompare(CLI::App& sub, const GlobalOptions& g) {
  auto a = std::make_shared<CompareArgs>();
  sub.add_option("expected", a->expected, "Result directory holding the expected results")->required();
  sub.add_option("actual", a->actual, "Result directory to check against it")->required();
  sub.add_option("--distance", a->tolerances.distance, "[m] trajectory points and scene.json coordinates")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub.add_option("--metric-tolerance", a->metric_tolerance,
                 "REL [ABS]: metrics.json and events.json numbers within ABS + REL * max(|a|, |b|) (ABS = REL if one)")
      ->expected(1, 2)
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub.add_option("--max-pixel", a->thresholds.max_pixel, "Figures: largest per-pixel delta (0-255)")
      ->check(CLI::Range(0.0, 255.0))
      ->capture_default_str();
  sub.add_option("--mean", a->thresholds.mean, "Figures: largest mean per-pixel delta (0-255)")
      ->check(CLI::Range(0.0, 255.0))
      ->capture_default_str();
  sub.add_option("--diff-dir", a->diff_dir, "Write each differing figure's diff image here (NAME.diff.png)");
  sub.add_flag("--no-figures", a->no_figures, "Compare the logs only");
  return [a, &g]() {
    a->tolerances.metric_relative = a->metric_tolerance.at(0);
    a->tolerances.metric_absolute = a->metric_tolerance.size() > 1 ? a->metric_tolerance[1] : a->metric_tolerance[0];
    if (!a->diff_dir.empty()) checkOutputDirectory(a->diff_dir);
    std::vector<FileDifference> diffs = compareResultLogs(a->expected, a->actual, a->tolerances);
    if (!a->no_figures) {
      const auto figures = render::compareResultFigures(a->expected, a->actual, a->thresholds, a->diff_dir);
      diffs.insert(diffs.end(), figures.begin(), figures.end());
    }
    for (const auto& d : diffs) std::cout << d.file << ": " << d.reason << "\n";
    if (diffs.empty()) info(g, a->actual + " matches " + a->expected);
    return int(diffs.empty() ? kSuccess : kFlightFailed);
  };
}
VLEADER_COMMAND("compare", "Compare two result directories (figures, metrics, trajectory, events, scene)", 35,
                setupCompare);

}  // namespace
}  // namespace vleader::cli
