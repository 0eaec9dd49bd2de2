// The statistical analysis of thesis 6.6: random obstacles per run, one optimisation per weight,
// worker processes, Table 6. Text formats are in statistics_io.cpp.

#include "vleader/scenarios/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <random>
#include <sstream>

#include "vleader/common/input_error.hpp"
#include "vleader/planner/initial_trajectory.hpp"
#include "vleader/planner/kinematics.hpp"
#include "vleader/planner/leader_planner.hpp"
#include "vleader/scenarios/scenario_setup.hpp"
#include "vleader/scene/box.hpp"
#include "vleader/scene/distance_field.hpp"
#include "vleader/common/constants.hpp"

namespace vleader {

namespace detail {
// statistics_workers.cpp: `workers` forked processes, each with its own LeaderPlanner, take task
// indices one at a time; `solve` runs in the worker and returns one line of text, `result` runs
// here in the calling process, serialised, as lines arrive. Throws std::runtime_error when a
// worker fails or dies (the other workers are stopped).
void runInWorkers(int workers, std::size_t tasks,
                  const std::function<std::string(std::size_t, LeaderPlanner&)>& solve,
                  const std::function<void(std::size_t, const std::string&)>& result);
// `workers` threads, each with its own LeaderPlanner, take task indices one at a time; `result`
// is called serialised (under a lock), in the order runs finish. The first exception a solve
// throws stops the others from taking new tasks and is rethrown here.
void runInThreads(int workers, std::size_t tasks,
                  const std::function<StatsRunResult(std::size_t, LeaderPlanner&)>& solve,
                  const std::function<void(std::size_t, const StatsRunResult&)>& result);
}  // namespace detail

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// [0, 1) from the top 53 bits of a raw draw: the same on every standard library.
double uniform01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

double uniform(std::mt19937_64& g, double lo, double hi) { return lo + (hi - lo) * uniform01(g); }

/// Horizontal distance from a point to a box's footprint (0 above or below it).
double footprintDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& center, const Eigen::Vector3d& half) {
  return ((p - center).head<2>().cwiseAbs() - half.head<2>()).cwiseMax(0.0).norm();
}

/// Points every ~4 cm from a to b, both included.
std::vector<Eigen::Vector3d> segmentPoints(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.04)));
  std::vector<Eigen::Vector3d> pts;
  for (int k = 0; k <= n; ++k) pts.push_back(a + (b - a) * (static_cast<double>(k) / n));
  return pts;
}

/// The formation centre where each maneuver of `elements` starts (the corner the formation turns
/// about, 5.2.2).
std::vector<Eigen::Vector3d> maneuverCentres(const Pose& start, const std::vector<ControlElement>& elements,
                                             const MigrationModel& m) {
  std::vector<Eigen::Vector3d> out;
  for (std::size_t j = 0; j < elements.size(); ++j) {
    if (std::abs(elements[j].alpha) <= kManeuverThreshold) continue;
    const std::vector<ControlElement> before(elements.begin(), elements.begin() + static_cast<long>(j));
    const Pose p = endPose(start, before, m);
    const double c = std::cos(p.yaw), sn = std::sin(p.yaw);
    const Eigen::Vector2d& o = m.center_offset;
    Eigen::Vector3d centre = p.position;
    centre.head<2>() += Eigen::Vector2d(c * o.x() - sn * o.y(), sn * o.x() + c * o.y());
    out.push_back(centre);
  }
  return out;
}

bool boxesOverlap(const Eigen::Vector3d& ca, const Eigen::Vector3d& ha, const Eigen::Vector3d& cb,
                  const Eigen::Vector3d& hb) {
  return ((ca - cb).cwiseAbs() - ha - hb).maxCoeff() < 0.0;
}

bool sameWeight(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a)); }

InputError optionError(const std::string& key, const std::string& what) {
  return InputError(InputLocation{"", key, 0, 0}, what);
}

StatsRunResult parseLine(const std::string& line) {
  const auto r = parseRunsCsv(partialCsvHeader() + "\n" + line + "\n", "worker result");
  if (r.size() != 1) throw std::runtime_error("stats: malformed worker result '" + line + "'");
  return r.front();
}

StatsRunResult roundTripped(const StatsRunResult& r) { return parseLine(partialCsvLine(r)); }

}  // namespace

std::vector<double> parseWeights(const std::string& text) {
  std::vector<double> w;
  std::string item;
  std::istringstream in(text);
  auto bad = [&](const std::string& why) { return optionError("--weights", why + " (got '" + text + "')"); };
  while (std::getline(in, item, ',')) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    if (b == std::string::npos) throw bad("empty weight in the list");
    item = item.substr(b, e - b + 1);
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (end != item.c_str() + item.size()) throw bad("'" + item + "' is not a number");
    if (!std::isfinite(v) || v < 0)
      throw bad("weights must be finite and non-negative, '" + item + "' is not");
    for (double x : w)
      if (sameWeight(x, v)) throw bad("weight " + item + " is given twice");
    w.push_back(v);
  }
  if (w.empty() || (!text.empty() && text.back() == ',')) throw bad("the weight list must not be empty");
  return w;
}

std::uint64_t statsRunSeed(std::uint64_t seed, int run) {
  return splitmix64(splitmix64(seed) ^ splitmix64(0x5374617473ULL + static_cast<std::uint64_t>(run)));
}

StatsProblem prepareStatistics(const Scenario& s) {
  if (!s.statistics)
    throw InputError(s.where("statistics"),
                     "the scenario has no 'statistics' block (region and sizes of the random obstacles)");
  const StatisticsSpec& spec = *s.statistics;
  const InputLocation at = s.where("statistics");
  if (spec.obstacles_per_run < 0) throw InputError(at, "obstacles_per_run must not be negative");
  if ((spec.region_max - spec.region_min).minCoeff() < 0)
    throw InputError(at, "region.min must not exceed region.max");
  if ((spec.size_max - spec.size_min).minCoeff() < 0 || spec.size_min.minCoeff() <= 0)
    throw InputError(at, "sizes must be positive with size.min <= size.max");

  const DistanceField field(s.obstacles);
  checkStartAndGoal(s, field);
  StatsProblem p;
  p.formation = scenarioFormation(s);
  p.initial = scenarioInitialTrajectory(s, p.formation, field, &p.variable_elements);
  checkInitialTrajectory(s, p.formation, field, p.initial);
  const Pose start{s.start.position, s.start.yaw};
  for (const auto& t : timedSamples(start, p.initial, p.formation.migration, 0.05, 0.0, s.limits.accel_max,
                                    s.planner.migration_time))
    p.initial_path.push_back(t.pose.position);
  p.initial_path.push_back(s.start.position);
  p.initial_path.push_back(s.goal);
  p.straight_line = segmentPoints(s.start.position, s.goal);
  p.maneuvers = maneuverCentres(start, p.initial, p.formation.migration);
  if (p.maneuvers.empty() && std::count(spec.near.begin(), spec.near.end(), StatsNear::Maneuvers) > 0)
    throw InputError(s.where("statistics.near"), "near: maneuvers, but the initial trajectory has no maneuver");
  for (const auto& o : s.obstacles) {
    const Aabb b = bounds(o);
    p.fixed_bounds.emplace_back(b.min, b.max);
  }
  return p;
}

const std::vector<Eigen::Vector3d>& StatsProblem::nearPoints(StatsNear n) const {
  switch (n) {
    case StatsNear::InitialPath:
      return initial_path;
    case StatsNear::StraightLine:
      return straight_line;
    case StatsNear::Maneuvers:
      break;
  }
  return maneuvers;
}

namespace {

/// Whether a candidate box (centre, half size) is acceptable as box i (randomObstacles' rules).
bool acceptable(const StatisticsSpec& spec, const StatsProblem& problem, double need, std::size_t i,
                const Eigen::Vector3d& center, const Eigen::Vector3d& half,
                const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& placed) {
  const auto& clear = problem.initial_path;
  const OrientedBox box(center, 2.0 * half, 0.0);
  if (!std::all_of(clear.begin(), clear.end(),
                   [&](const Eigen::Vector3d& p) { return box.signedDistance(p).distance >= need; }))
    return false;
  if (std::any_of(placed.begin(), placed.end(),
                  [&](const auto& b) { return boxesOverlap(center, half, b.first, b.second); }))
    return false;
  for (const auto& [lo, hi] : problem.fixed_bounds)
    if (boxesOverlap(center, half, 0.5 * (lo + hi), 0.5 * (hi - lo))) return false;
  if (spec.near.empty()) return true;
  double d = std::numeric_limits<double>::infinity();
  for (const auto& p : problem.nearPoints(spec.near[i % spec.near.size()]))
    d = std::min(d, footprintDistance(p, center, half));
  return d >= spec.near_min && d <= spec.near_max;
}

}  // namespace

RandomObstacles randomObstacles(const StatisticsSpec& spec, const StatsProblem& problem, double robot_radius,
                                std::uint64_t run_seed, int max_tries) {
  RandomObstacles out;
  std::mt19937_64 g(run_seed);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> placed;  // centre, half size
  const double need = robot_radius + spec.min_clearance;
  for (int i = 0; i < spec.obstacles_per_run; ++i) {
    bool ok = false;
    for (int k = 0; k < max_tries && !ok; ++k) {
      ++out.tries;
      Eigen::Vector3d size, center;
      for (int a = 0; a < 3; ++a) size[a] = uniform(g, spec.size_min[a], spec.size_max[a]);
      for (int a = 0; a < 3; ++a) center[a] = uniform(g, spec.region_min[a], spec.region_max[a]);
      const Eigen::Vector3d half = 0.5 * size;
      ok = acceptable(spec, problem, need, static_cast<std::size_t>(i), center, half, placed);
      if (ok) placed.emplace_back(center, half);
    }
    if (!ok) return out;
  }
  for (std::size_t i = 0; i < placed.size(); ++i)
    out.boxes.push_back(makeBox("random_" + std::to_string(i), placed[i].first, 2.0 * placed[i].second));
  out.complete = true;
  return out;
}

std::vector<Eigen::Vector3d> statsLeaderPath(const Scenario& s, const StatsProblem& problem,
                                             const std::vector<ControlElement>& elements) {
  std::vector<Eigen::Vector3d> pts;
  const Pose start{s.start.position, s.start.yaw};
  for (const auto& t : timedSamples(start, elements, problem.formation.migration, 0.05, 0.0, s.limits.accel_max,
                                    s.planner.migration_time))
    pts.push_back(t.pose.position);
  return pts;
}

StatsRunDetail solveStatsRun(const Scenario& s, const StatsProblem& problem, LeaderPlanner& planner,
                             std::uint64_t seed, int run, double weight) {
  StatsRunDetail d;
  StatsRunResult& r = d.result;
  r.run = run;
  r.weight = weight;
  r.seed = statsRunSeed(seed, run);
  const RandomObstacles boxes = randomObstacles(*s.statistics, problem, s.robot_radius, r.seed);
  d.obstacles = s.obstacles;
  d.obstacles.insert(d.obstacles.end(), boxes.boxes.begin(), boxes.boxes.end());
  if (!boxes.complete) {
    r.status = "no_placement";
    return d;
  }
  const DistanceField field(d.obstacles);
  LeaderProblemSetup setup = scenarioLeaderSetup(s, problem.formation, field, problem.variable_elements);
  setup.settings.weights.rotation = weight;
  const LeaderPlan plan = planner.solve(setup, problem.initial, false);
  d.optimised = plan.elements;
  r.status = toString(plan.summary.status);
  r.feasible = plan.feasible && plan.reached_goal;
  r.time_of_flight = timeOfFlight(plan.elements, 0.0, s.limits.accel_max, s.planner.migration_time);
  r.rotation_maneuvers = countManeuvers(plan.elements);
  r.min_obstacle_distance =
      plan.clearance.obstacle >= 0 ? plan.clearance.min_clearance : std::numeric_limits<double>::infinity();
  r.curvature = trajectoryCurvature(plan.elements);
  r.solve_ms = plan.summary.solve_ms;
  return d;
}

std::string StatsOptions::validate() const {
  if (runs < 1) return "--runs must be at least 1, got " + std::to_string(runs);
  if (weights.empty()) return "--weights: the weight list must not be empty";
  if (static_cast<long long>(runs) * static_cast<long long>(weights.size()) > kMaxBatchRuns)
    return "--runs " + std::to_string(runs) + " of " + std::to_string(weights.size()) + " weights are " +
           std::to_string(static_cast<long long>(runs) * static_cast<long long>(weights.size())) +
           " runs, more than the " + std::to_string(kMaxBatchRuns) + " a batch may have";
  for (double w : weights)
    if (!std::isfinite(w) || w < 0) return "--weights: weights must be finite and non-negative";
  if (jobs < 1) return "--jobs must be at least 1, got " + std::to_string(jobs);
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count)
    return "--shard: expected K/N with 1 <= K <= N, got " + std::to_string(shard.index) + "/" +
           std::to_string(shard.count);
  return {};
}

void sortStatsResults(std::vector<StatsRunResult>& results) {
  std::stable_sort(results.begin(), results.end(), [](const StatsRunResult& a, const StatsRunResult& b) {
    return a.run != b.run ? a.run < b.run : a.weight < b.weight;
  });
}

std::vector<StatsRunResult> runStatistics(const Scenario& s, const StatsOptions& options,
                                          const StatsRunCallback& on_run) {
  if (const std::string e = options.validate(); !e.empty()) throw optionError("", e);
  const StatsProblem problem = prepareStatistics(s);

  struct Task {
    int run;
    double weight;
  };
  std::vector<Task> tasks;
  for (int run = 0; run < options.runs; ++run) {
    if (!options.shard.contains(run)) continue;
    for (double w : options.weights) {
      const bool done = std::any_of(options.skip.begin(), options.skip.end(),
                                    [&](const auto& p) { return p.first == run && sameWeight(p.second, w); });
      if (!done) tasks.push_back({run, w});
    }
  }

  std::vector<StatsRunResult> results(tasks.size());
  int finished = 0;
  const int total = static_cast<int>(tasks.size());
  // Every result goes through its text form, so a result is the same bytes whether it was solved
  // here or in a worker process.
  auto record = [&](std::size_t i, const StatsRunResult& r) {
    results[i] = r;
    ++finished;
    if (on_run) on_run(results[i], finished, total);
  };
  const int workers = std::max(1, std::min<int>(options.jobs, total));
  const auto solve = [&](std::size_t i, LeaderPlanner& planner) {
    return solveStatsRun(s, problem, planner, options.seed, tasks[i].run, tasks[i].weight).result;
  };
  if (workers == 1) {
    LeaderPlanner planner;
    for (std::size_t i = 0; i < tasks.size(); ++i) record(i, roundTripped(solve(i, planner)));
  } else if (s.planner.algorithm != NlpAlgorithm::InteriorPoint) {
    // vleader's SQP and SLSQP are thread-safe with a LeaderPlanner each (an Ipopt retry takes the
    // process' Ipopt lock, nlp_solver_ipopt.cpp): threads.
    detail::runInThreads(workers, tasks.size(), solve, [&](std::size_t i, const StatsRunResult& r) {
      record(i, roundTripped(r));
    });
  } else {
    // Ipopt as the leader's solver would take turns on that lock: worker processes instead,
    // each with its own LeaderPlanner.
    detail::runInWorkers(
        workers, tasks.size(),
        [&](std::size_t i, LeaderPlanner& planner) { return partialCsvLine(solve(i, planner)); },
        [&](std::size_t i, const std::string& line) { record(i, parseLine(line)); });
  }
  sortStatsResults(results);
  return results;
}

std::vector<StatsTableColumn> statsTable(const std::vector<StatsRunResult>& results,
                                         const std::vector<double>& weights) {
  std::vector<StatsTableColumn> table;
  for (double w : weights) {
    StatsTableColumn c;
    c.weight = w;
    double tof = 0, dist = 0, curv = 0;
    for (const auto& r : results) {
      if (!sameWeight(r.weight, w)) continue;
      ++c.runs;
      if (r.status == "no_placement") continue;  // never solved: neither counted nor averaged
      if (r.rotation_maneuvers >= 2) ++c.maneuvers_2;
      if (r.rotation_maneuvers > 2) ++c.maneuvers_more;
      if (r.rotation_maneuvers == 1) ++c.maneuvers_1;
      if (r.rotation_maneuvers == 0) ++c.maneuvers_0;
      if (!r.feasible) continue;
      ++c.feasible;
      tof += r.time_of_flight;
      dist += r.min_obstacle_distance;
      curv += r.curvature;
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    c.avg_time_of_flight = c.feasible ? tof / c.feasible : nan;
    c.avg_min_obstacle_distance = c.feasible ? dist / c.feasible : nan;
    c.avg_curvature = c.feasible ? curv / c.feasible : nan;
    table.push_back(c);
  }
  return table;
}

}  // namespace vleader
