// `vleader stats SCENARIO -o DIR` (thesis 6.6, Table 6, figures 24-27) and `vleader stats-merge`.
// Output files and the resume rule: docs/statistics.md.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

#include "command.hpp"
#include "vleader/common/atomic_file.hpp"
#include "vleader/common/input_error.hpp"
#include "vleader/planner/leader_planner.hpp"
#include "vleader/scenarios/scenario_loader.hpp"
#include "vleader/scenarios/scenario_provenance.hpp"
#include "vleader/scenarios/statistics.hpp"
#include "vleader/render/stats_figures.hpp"
#include "vleader/scenarios/statistics_batch.hpp"

namespace vleader::cli {
namespace {

namespace fs = std::filesystem;

InputError usage(const std::string& what) { return InputError(InputLocation{}, what); }

// --- figures (thesis figures 24-27) ---------------------------------------------------------

/// Four runs (0-3, or the first four of a shard) at the middle weight, solved again: a run is a
/// pure function of (seed, run, weight), so this is the run of runs.csv.
void writeExamples(const std::string& path, const Scenario& s, const StatsBatch& b, const std::vector<int>& runs) {
  const StatsProblem problem = prepareStatistics(s);
  const double weight = b.weights[b.weights.size() / 2];
  LeaderPlanner planner;
  std::vector<render::StatsExample> examples;
  for (int run : runs) {
    const StatsRunDetail d = solveStatsRun(s, problem, planner, b.seed, run, weight);
    render::StatsExample e;
    e.run = run;
    e.rotation_maneuvers = d.result.rotation_maneuvers;
    e.obstacles = d.obstacles;
    e.initial_path = statsLeaderPath(s, problem, problem.initial);
    if (!d.optimised.empty()) e.optimised_path = statsLeaderPath(s, problem, d.optimised);
    e.start = s.start.position;
    e.goal = s.goal;
    examples.push_back(std::move(e));
  }
  render::writeStatsExamples(path, weight, examples);
}

// --- outputs ------------------------------------------------------------------------------------

/// runs.csv, timing.csv, table.md, table.csv and the figures; returns the count of infeasible runs.
int writeOutputs(const std::string& dir, const StatsBatch& b, std::vector<StatsRunResult> results, bool figures,
                 const GlobalOptions& g) {
  sortStatsResults(results);
  // The table is computed from the values as written, so a resumed or merged batch (which reads
  // them back) gives the same bytes as one computed in one go.
  const auto timing = results;
  results = writeRunsCsv(dir + "/runs.csv", results);
  writeTimingCsv(dir + "/timing.csv", timing);
  const auto table = statsTable(results, b.weights);
  writeStatsTableCsv(dir + "/table.csv", table);
  writeStatsTableMarkdown(dir + "/table.md", table);
  writeBatchJson(dir + "/batch.json", b);
  if (figures) {
    // The scenario's render.format (PNG when the scenario cannot be read again: no examples then).
    std::optional<Scenario> s;
    try {
      s = loadScenario(b.scenario);
    } catch (const InputError& e) {
      info(g, std::string("stats: no examples figure: ") + e.what());
    }
    const render::FigureFormat format =
        render::parseFigureFormat(s ? s->render.format : "png").value_or(render::FigureFormat::Png);
    render::writeStatsBoxPlots(dir, results, b.weights, format);
    std::vector<int> example_runs;
    for (const auto& r : results)
      if (example_runs.size() < 4 && (example_runs.empty() || example_runs.back() != r.run))
        example_runs.push_back(r.run);
    try {
      if (s) writeExamples(dir + "/examples." + render::extension(format), *s, b, example_runs);
    } catch (const InputError& e) {
      info(g, std::string("stats: no examples figure: ") + e.what());
    }
  }
  int infeasible = 0;
  for (const auto& r : results) infeasible += r.feasible ? 0 : 1;
  return infeasible;
}

class ProgressBar {
 public:
  ProgressBar(bool enabled, int already) : enabled_(enabled), already_(already) {}
  void update(int finished, int total) {
    if (!enabled_ || total == 0) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta = finished > 0 ? elapsed / finished * (total - finished) : 0.0;
    const int width = 30;
    const int filled = static_cast<int>(width * static_cast<double>(finished) / total);
    char buf[160];
    std::snprintf(buf, sizeof buf, "\rstats [%s%s] %d/%d%s  %5.1f%%  ETA %dm%02ds ",
                  std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), finished, total,
                  already_ ? (" (+" + std::to_string(already_) + " resumed)").c_str() : "",
                  100.0 * finished / total, static_cast<int>(eta) / 60, static_cast<int>(eta) % 60);
    std::cerr << buf << std::flush;
    if (finished == total) std::cerr << "\n";
  }

 private:
  bool enabled_;
  int already_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// --- vleader stats --------------------------------------------------------------------------

struct StatsArgs {
  std::string scenario, out;
  std::optional<int> runs, jobs;
  std::optional<std::string> weights, shard;
  std::optional<std::uint64_t> seed;
  bool no_figures = false;
};

// The batch's options: the arguments over the scenario's statistics block. Arguments are checked
// before the scenario is loaded, so a bad argument never loads or writes anything.
StatsOptions statsOptions(const StatsArgs& a, Scenario& s) {
  StatsOptions o;
  if (a.runs && *a.runs < 1) throw usage("--runs must be at least 1, got " + std::to_string(*a.runs));
  if (a.jobs && *a.jobs < 1) throw usage("--jobs must be at least 1, got " + std::to_string(*a.jobs));
  if (a.weights) o.weights = parseWeights(*a.weights);
  if (a.shard) o.shard = parseShard(*a.shard);

  s = loadScenario(a.scenario);
  if (!s.statistics)
    throw InputError(InputLocation{a.scenario, "statistics", 0, 0},
                     "the scenario has no 'statistics' block (random obstacles, weights, runs)");
  o.runs = a.runs.value_or(s.statistics->runs);
  if (!a.weights) o.weights = s.statistics->weights;
  o.jobs = a.jobs.value_or(std::max(1u, std::thread::hardware_concurrency()));
  o.seed = a.seed.value_or(s.simulation.seed);
  if (const std::string e = o.validate(); !e.empty()) throw usage(e);
  return o;
}

int runStats(const StatsArgs& a, const GlobalOptions& g) {
  Scenario s;
  StatsOptions o = statsOptions(a, s);
  StatsBatch b;
  b.scenario = fs::absolute(a.scenario).lexically_normal().string();
  b.runs = o.runs;
  b.weights = o.weights;
  b.seed = o.seed;
  b.shard = o.shard;
  b.provenance = scenarioProvenance(s);
  b.provenance.seed = o.seed;

  const std::string dir = a.out;
  checkOutputDirectory(dir);
  fs::create_directories(dir);
  const std::string partial_file = dir + "/runs.partial.csv";
  const std::vector<StatsRunResult> done = resumedStatsRuns(dir, b);
  writeBatchJson(dir + "/batch.json", b);
  for (const auto& r : done) o.skip.emplace_back(r.run, r.weight);
  PartialRunsFile partial(partial_file, done);

  if (!done.empty())
    info(g, "stats: resuming, " + std::to_string(done.size()) + " runs already done in " + dir);
  ProgressBar bar(g.progress(), static_cast<int>(done.size()));
  const auto t0 = std::chrono::steady_clock::now();
  auto fresh = runStatistics(s, o, [&](const StatsRunResult& r, int finished, int total) {
    partial.append(r);
    bar.update(finished, total);
  });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  partial.close();

  // Only the runs of this batch (a resumed partial file could hold nothing else, but be strict).
  std::vector<StatsRunResult> all;
  for (const auto& r : done)
    if (r.run < o.runs && o.shard.contains(r.run)) all.push_back(r);
  all.insert(all.end(), fresh.begin(), fresh.end());
  const int infeasible = writeOutputs(dir, b, all, !a.no_figures, g);
  fs::remove(partial_file);

  std::ostringstream msg;
  msg.precision(1);
  msg << std::fixed << "stats: " << fresh.size() << " runs solved in " << wall << " s on " << o.jobs << " jobs";
  if (!done.empty()) msg << " (" << done.size() << " resumed)";
  msg << ", " << infeasible << " infeasible of " << all.size() << "; results in " << dir;
  info(g, msg.str());
  return infeasible == 0 ? kSuccess : kFlightFailed;
}

std::function<int()> setupStats(CLI::App& sub, const GlobalOptions& g) {
  auto a = std::make_shared<StatsArgs>();
  sub.add_option("scenario", a->scenario, "Scenario file with a 'statistics' block")->required();
  sub.add_option("-o,--output", a->out, "Output directory (an interrupted batch resumes in it)")->required();
  sub.add_option("--runs", a->runs, "Runs per weight (default: the scenario's statistics.runs)");
  sub.add_option("--weights", a->weights,
                 "Comma-separated rotation penalty weights (default: the scenario's)");
  sub.add_option("--jobs", a->jobs, "Threads (default: all cores)");
  sub.add_option("--shard", a->shard, "K/N: only the runs with index % N == K-1 (1 <= K <= N)");
  sub.add_option("--seed", a->seed, "Batch seed (default: the scenario's simulation.seed)");
  sub.add_flag("--no-figures", a->no_figures, "Skip the box plots and the examples figure");
  return [a, &g]() { return runStats(*a, g); };
}
VLEADER_COMMAND("stats", "Statistical analysis of thesis 6.6: random obstacles, one optimisation per weight",
                40, setupStats);

// --- vleader stats-merge --------------------------------------------------------------------

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
  bool no_figures = false;
};

int runMerge(const MergeArgs& a, const GlobalOptions& g) {
  const MergedStats merged = mergeStatsDirectories(a.dirs);
  const StatsBatch& b = merged.batch;
  const std::vector<StatsRunResult>& all = merged.runs;
  checkOutputDirectory(a.out);
  fs::create_directories(a.out);
  const int infeasible = writeOutputs(a.out, b, all, !a.no_figures, g);
  info(g, "stats-merge: " + std::to_string(all.size()) + " runs from " + std::to_string(a.dirs.size()) +
              " directories, " + std::to_string(infeasible) + " infeasible; results in " + a.out);
  return infeasible == 0 ? kSuccess : kFlightFailed;
}

std::function<int()> setupMerge(CLI::App& sub, const GlobalOptions& g) {
  auto a = std::make_shared<MergeArgs>();
  sub.add_option("dirs", a->dirs, "Output directories of `vleader stats --shard`")->required();
  sub.add_option("-o,--output", a->out, "Output directory of the merged batch")->required();
  sub.add_flag("--no-figures", a->no_figures, "Skip the box plots and the examples figure");
  return [a, &g]() { return runMerge(*a, g); };
}
VLEADER_COMMAND("stats-merge", "Join the output directories of sharded `vleader stats` runs", 41, setupMerge);

}  // namespace
}  // namespace vleader::cli
