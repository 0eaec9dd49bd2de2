#pragma once
// The statistical analysis of thesis 6.6 (docs/statistics.md, Table 6): a fixed start, goal and initial
// trajectory; per run two random boxes placed so the initial trajectory stays clear; the initial
// trajectory optimised once per rotation-penalty weight. Every run is seeded from (seed, run index)
// only, so results do not depend on the number of threads or on sharding.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "vleader/planner/control_element.hpp"
#include "vleader/planner/formation_geometry.hpp"
#include "vleader/results/stats_batch_file.hpp"
#include "vleader/results/stats_runs_file.hpp"
#include "vleader/results/stats_table_file.hpp"
#include "vleader/scenarios/scenario.hpp"
#include "vleader/scene/obstacle.hpp"

namespace vleader {

class LeaderPlanner;

/// Parses "0,25,50" (finite, non-negative, no duplicates, at least one); InputError at `--weights`.
std::vector<double> parseWeights(const std::string& text);

/// The seed of run `run` in a batch seeded `seed`: splitmix64 of both.
std::uint64_t statsRunSeed(std::uint64_t seed, int run);

/// The part of a batch every run shares: formation, initial trajectory and the points of the
/// leader's initial path that the random boxes must keep clear of.
struct StatsProblem {
  FormationGeometry formation;
  std::vector<ControlElement> initial;
  int variable_elements = 0;
  std::vector<Eigen::Vector3d> initial_path;  ///< leader positions every ~4 cm, start and end included
  /// The references of `statistics.near`, as points: the initial path; the segment start -> goal
  /// every ~4 cm; the formation centre at each maneuver of the initial trajectory.
  std::vector<Eigen::Vector3d> straight_line, maneuvers;
  /// Bounds of the scenario's own obstacles: random boxes go in free space only.
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> fixed_bounds;  ///< min, max
  const std::vector<Eigen::Vector3d>& nearPoints(StatsNear n) const;
};

/// Checks the scenario has a `statistics` block, builds and checks the initial trajectory against
/// the scenario's own obstacles. Throws InputError naming the scenario and key.
StatsProblem prepareStatistics(const Scenario& s);

/// The random boxes of one run (axis-aligned, named "random_<run>_<i>").
struct RandomObstacles {
  std::vector<Obstacle> boxes;
  bool complete = false;  ///< false: not every box could be placed within the try budget
  int tries = 0;          ///< candidates drawn
};

/// Places spec.obstacles_per_run boxes uniformly in the region (centres inside it, sizes uniform in
/// [size_min, size_max]) by rejection sampling with at most `max_tries` candidates per box: a box is
/// rejected when any point of problem.initial_path is closer than robot_radius + min_clearance to it
/// (the distance of the robot's surface, as the planner measures clearance, so the initial
/// trajectory stays feasible: thesis 6.6), when it overlaps a box already placed or one of the
/// scenario's obstacles, or when spec.near is given and box i's footprint is not within
/// [near_min, near_max] of reference near[i % near.size()]. Pure function of its arguments: draws
/// come from std::mt19937_64 seeded with `run_seed`, mapped to [0, 1) by this file (not
/// std::uniform_real_distribution, whose output differs between standard libraries).
RandomObstacles randomObstacles(const StatisticsSpec& spec, const StatsProblem& problem, double robot_radius,
                                std::uint64_t run_seed, int max_tries = 10000);

/// A run in full, for the examples figure: its boxes, the initial and the optimised elements.
struct StatsRunDetail {
  StatsRunResult result;
  std::vector<Obstacle> obstacles;  ///< the scenario's own, then the run's boxes
  std::vector<ControlElement> optimised;
};

/// Solves run `run` at `weight` (the scenario's rotation weight replaced by it). `planner` is not
/// thread-safe: each thread needs its own.
StatsRunDetail solveStatsRun(const Scenario& s, const StatsProblem& problem, LeaderPlanner& planner,
                             std::uint64_t seed, int run, double weight);

/// The leader's path along `elements` from the scenario's start, sampled every 0.05 s with the
/// migrations of its maneuvers (for figures).
std::vector<Eigen::Vector3d> statsLeaderPath(const Scenario& s, const StatsProblem& problem,
                                             const std::vector<ControlElement>& elements);

/// At most this many (run, weight) pairs in one batch: its tasks and results are held in memory
/// (10⁶ of them: about 0.2 GB, a day of one core's plans), and 10⁷ runs of seven weights took
/// more than 2 GB before the first plan.
constexpr long long kMaxBatchRuns = 1000000;

struct StatsOptions {
  int runs = 300;
  std::vector<double> weights = {0, 25, 50, 75, 150, 300, 1000};
  int jobs = 1;
  StatsShard shard;
  std::uint64_t seed = 1;
  /// (run, weight) pairs already done (resume): not solved again.
  std::vector<std::pair<int, double>> skip;
  /// Empty when valid, else what is wrong (runs < 1, no weights, jobs < 1, bad shard).
  std::string validate() const;
};

/// Called once per finished run, serialised (never concurrently), with the count of runs finished
/// so far in this call and the count this call will solve.
using StatsRunCallback = std::function<void(const StatsRunResult& result, int finished, int total)>;

/// Solves every (run in shard, weight) pair not in options.skip: in this process with jobs = 1,
/// else in options.jobs threads (vleader's SQP or SLSQP as the leader's solver) or forked worker
/// processes (Ipopt, whose linear solver MUMPS runs one solve per process at a time); one
/// LeaderPlanner each. Results pass through their runs.partial.csv text form either way, so they
/// are identical for any jobs and shard. Returns the new results sorted by run, then by
/// weight's position in options.weights. Throws InputError when the options or the scenario are invalid.
std::vector<StatsRunResult> runStatistics(const Scenario& s, const StatsOptions& options,
                                          const StatsRunCallback& on_run = {});

/// Sorts by run, then weight.
void sortStatsResults(std::vector<StatsRunResult>& results);

/// Table 6 (stats_table_file.hpp): one column per weight in the order of `weights` (weights with
/// no results get an empty column).
std::vector<StatsTableColumn> statsTable(const std::vector<StatsRunResult>& results,
                                         const std::vector<double>& weights);

}  // namespace vleader
