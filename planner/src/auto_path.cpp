// OMPL behind findFormationPath (the only file that includes OMPL, docs/dependencies.md).
//
// Determinism: OMPL's global seed only helps for the first planner of a process, and its GNAT
// nearest-neighbour structure draws its own random numbers. So states are drawn by our own
// sampler seeded from `seed`, the nearest-neighbour search is linear (exact, no randomness) and
// path shortening is our own greedy shortcutting.

#include "vleader/planner/auto_path.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <random>

namespace vleader {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

constexpr double kMinStep = 1e-4;  // [m] sphere tracing counts closer than this as contact

Eigen::Vector3d toEigen(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return {r->values[0], r->values[1], r->values[2]};
}

bool insideBounds(const Eigen::Vector3d& p, const Aabb& b) {
  return (p.array() >= b.min.array()).all() && (p.array() <= b.max.array()).all();
}

bool pointIsFree(const DistanceField& field, const Eigen::Vector3d& p, double r) {
  return field.empty() || field.query(p, r).distance > kMinStep;
}

/// Furthest fraction of a->b reachable without contact (1 when the whole segment is free).
double freeFraction(const DistanceField& field, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    double r) {
  if (field.empty()) return 1.0;
  const double length = (b - a).norm();
  double t = 0.0;  // distance travelled along the segment
  while (true) {
    const Eigen::Vector3d p = length > 0 ? Eigen::Vector3d(a + (b - a) * (t / length)) : a;
    const double d = field.query(p, r).distance;
    if (d <= kMinStep) return length > 0 ? std::max(0.0, (t - kMinStep) / length) : 0.0;
    if (t >= length) return 1.0;
    // Everything within d of p is free for the sphere, so the next contact is at least d away.
    t = std::min(length, t + std::max(d, kMinStep));
  }
}

class SphereMotionValidator : public ob::MotionValidator {
 public:
  SphereMotionValidator(const ob::SpaceInformationPtr& si, const DistanceField& field, const Aabb& bounds,
                        double r)
      : ob::MotionValidator(si), field_(field), bounds_(bounds), r_(r) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const Eigen::Vector3d a = toEigen(s1), b = toEigen(s2);
    // The bounds are a box, so a segment between two inside points stays inside.
    if (!insideBounds(b, bounds_)) {
      ++invalid_;
      return false;
    }
    const bool ok = freeFraction(field_, a, b, r_) >= 1.0;
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last) const override {
    const Eigen::Vector3d a = toEigen(s1), b = toEigen(s2);
    double f = insideBounds(b, bounds_) ? freeFraction(field_, a, b, r_) : 0.0;
    if (f >= 1.0) {
      ++valid_;
      return true;
    }
    if (last.first) si_->getStateSpace()->interpolate(s1, s2, f, last.first);
    last.second = f;
    ++invalid_;
    return false;
  }

 private:
  const DistanceField& field_;
  Aabb bounds_;
  double r_;
};

/// Uniform samples in the bounds from a generator seeded by the caller's seed.
class SeededSampler : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, const Aabb& bounds, unsigned seed)
      : ob::StateSampler(space), bounds_(bounds), gen_(seed) {}

  void sampleUniform(ob::State* state) override {
    auto* r = state->as<ob::RealVectorStateSpace::StateType>();
    for (int i = 0; i < 3; ++i)
      r->values[i] = std::uniform_real_distribution<double>(bounds_.min[i], bounds_.max[i])(gen_);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    auto* r = state->as<ob::RealVectorStateSpace::StateType>();
    const auto* n = near->as<ob::RealVectorStateSpace::StateType>();
    for (int i = 0; i < 3; ++i) {
      const double lo = std::max(bounds_.min[i], n->values[i] - distance);
      const double hi = std::min(bounds_.max[i], n->values[i] + distance);
      r->values[i] = std::uniform_real_distribution<double>(lo, hi)(gen_);
    }
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
    auto* r = state->as<ob::RealVectorStateSpace::StateType>();
    const auto* m = mean->as<ob::RealVectorStateSpace::StateType>();
    for (int i = 0; i < 3; ++i)
      r->values[i] = std::clamp(std::normal_distribution<double>(m->values[i], stdDev)(gen_), bounds_.min[i],
                                bounds_.max[i]);
  }

 private:
  Aabb bounds_;
  std::mt19937 gen_;
};

/// Greedy shortcutting: from each kept point jump to the furthest later point in free sight.
std::vector<Eigen::Vector3d> shortcut(const std::vector<Eigen::Vector3d>& path, const DistanceField& field,
                                      double r) {
  std::vector<Eigen::Vector3d> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i + 1 && !segmentIsFree(field, path[i], path[j], r)) --j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

}  // namespace

bool segmentIsFree(const DistanceField& field, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   double clearance_radius) {
  return freeFraction(field, a, b, clearance_radius) >= 1.0;
}

std::optional<std::vector<Eigen::Vector3d>> findFormationPath(const DistanceField& field,
                                                              const Eigen::Vector3d& start,
                                                              const Eigen::Vector3d& goal,
                                                              double clearance_radius, const Aabb& bounds,
                                                              double time_limit_s, unsigned seed) {
  static std::once_flag quiet;
  std::call_once(quiet, [] {
    ompl::msg::noOutputHandler();  // the library does not print
  });
  const double r = std::max(0.0, clearance_radius);
  if (bounds.empty() || !insideBounds(start, bounds) || !insideBounds(goal, bounds)) return std::nullopt;
  if (!pointIsFree(field, start, r) || !pointIsFree(field, goal, r)) return std::nullopt;
  if (segmentIsFree(field, start, goal, r)) return std::vector<Eigen::Vector3d>{start, goal};
  if (!(time_limit_s > 0.0)) return std::nullopt;

  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds b(3);
  for (int i = 0; i < 3; ++i) {
    b.setLow(i, bounds.min[i]);
    b.setHigh(i, bounds.max[i]);
  }
  space->setBounds(b);
  space->setStateSamplerAllocator(
      [bounds, seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, bounds, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&field, &bounds, r, &space](const ob::State* s) {
    return space->satisfiesBounds(s) && pointIsFree(field, toEigen(s), r);
  });
  si->setMotionValidator(std::make_shared<SphereMotionValidator>(si, field, bounds, r));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> s(space), g(space);
  for (int i = 0; i < 3; ++i) {
    s[i] = start[i];
    g[i] = goal[i];
  }
  pdef->setStartAndGoalStates(s, g);

  ompl::RNG::setSeed(seed);  // anything of OMPL's that still draws from the global generator
  auto planner = std::make_shared<og::RRTConnect>(si);
  planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();
  // Steps of about a tenth of the map keep the trees moving through rooms and doors.
  planner->setRange(std::max(4.0 * r, 0.1 * (bounds.max - bounds.min).norm()));
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(time_limit_s));
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return std::nullopt;

  const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  std::vector<Eigen::Vector3d> raw;
  for (std::size_t i = 0; i < path->getStateCount(); ++i) raw.push_back(toEigen(path->getState(i)));
  raw.front() = start;
  raw.back() = goal;
  return shortcut(raw, field, r);
}

}  // namespace vleader
