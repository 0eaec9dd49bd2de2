// OMPL behind findFormationPath (the only file that includes OMPL, docs/dependencies.md).
//
// Determinism: OMPL's global seed only helps for the first planner of a process, and its GNAT
// nearest-neighbour structure draws its own random numbers. So states are drawn by our own
// sampler seeded from `seed`, the nearest-neighbour search is linear (exact, no randomness) and
// path shortening is our own greedy shortcutting.

#include "vleader/planner/auto_path.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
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
#include <limits>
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

namespace {

/// One RRT-Connect search for a sphere of radius r: the raw path (empty when none was found in
/// the time limit) and the start tree's vertex nearest to the goal.
struct Search {
  std::vector<Eigen::Vector3d> raw;
  Eigen::Vector3d nearest = Eigen::Vector3d::Zero();
};

Search rrtSearch(const DistanceField& field, const Eigen::Vector3d& start, const Eigen::Vector3d& goal, double r,
                 const Aabb& bounds, double time_limit_s, unsigned seed) {
  static std::once_flag quiet;
  std::call_once(quiet, [] {
    ompl::msg::noOutputHandler();  // the library does not print
  });
  Search out;
  out.nearest = start;
  if (bounds.empty() || !insideBounds(start, bounds) || !insideBounds(goal, bounds)) return out;
  if (!pointIsFree(field, start, r) || !pointIsFree(field, goal, r)) return out;
  if (segmentIsFree(field, start, goal, r)) {
    out.raw = {start, goal};
    out.nearest = goal;
    return out;
  }
  if (!(time_limit_s > 0.0)) return out;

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
  si->setStateValidityChecker([&field, r, &space](const ob::State* s) {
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
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    // RRT-Connect tags its start tree's vertices 1 (its goal tree's 2).
    ob::PlannerData data(si);
    planner->getPlannerData(data);
    for (unsigned i = 0; i < data.numVertices(); ++i) {
      const ob::PlannerDataVertex& v = data.getVertex(i);
      if (v.getTag() != 1 || !v.getState()) continue;
      const Eigen::Vector3d p = toEigen(v.getState());
      if ((p - goal).norm() < (out.nearest - goal).norm()) out.nearest = p;
    }
    return out;
  }
  const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  for (std::size_t i = 0; i < path->getStateCount(); ++i) out.raw.push_back(toEigen(path->getState(i)));
  out.raw.front() = start;
  out.raw.back() = goal;
  out.nearest = goal;
  return out;
}

double freeDistance(const DistanceField& field, const Eigen::Vector3d& p) {
  return field.empty() ? std::numeric_limits<double>::infinity() : field.query(p, 0.0).distance;
}

/// The path's narrowest point: its centre line sampled every 2 cm.
void findNarrowest(const DistanceField& field, const std::vector<Eigen::Vector3d>& path, double* narrowest,
                   Eigen::Vector3d* at) {
  *narrowest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const int n = std::max(1, static_cast<int>(std::ceil((path[i + 1] - path[i]).norm() / 0.02)));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector3d p = path[i] + (path[i + 1] - path[i]) * (double(k) / n);
      const double d = freeDistance(field, p);
      if (d < *narrowest) {
        *narrowest = d;
        *at = p;
      }
    }
  }
}

/// Pushes a path found for `required` away from the obstacles where it is nearer than
/// `preferred` (an elastic band: each interior point moves along the distance gradient, across
/// the path, while its segments stay free for `required`), so that in a door it runs down the
/// middle and in a hall it keeps the nominal formation's room where there is any.
std::vector<Eigen::Vector3d> widen(std::vector<Eigen::Vector3d> path, const DistanceField& field,
                                   double required, double preferred, const Aabb& bounds) {
  if (field.empty() || path.size() < 2) return path;
  constexpr double kSpacing = 0.2;  // [m] the band's points: finer than a door's jamb
  std::vector<Eigen::Vector3d> dense{path.front()};
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const int n = std::max(1, static_cast<int>(std::ceil((path[i + 1] - path[i]).norm() / kSpacing)));
    for (int k = 1; k <= n; ++k) dense.push_back(path[i] + (path[i + 1] - path[i]) * (double(k) / n));
  }
  constexpr int kRounds = 40;
  for (int round = 0; round < kRounds; ++round) {
    const double step = 0.05 * (1.0 - double(round) / kRounds);  // shrinking: settles mid-gap
    for (std::size_t i = 1; i + 1 < dense.size(); ++i) {
      const DistanceResult d = field.query(dense[i], 0.0);
      if (d.obstacle < 0 || d.distance >= preferred) continue;
      // Across the path in the horizontal plane: the followers fly beside the leader (their
      // heights r are the formation's, thesis 4.5), so a passage is widened sideways, not by climbing.
      Eigen::Vector3d t = dense[i + 1] - dense[i - 1];
      t.z() = 0.0;
      if (t.norm() < 1e-9) continue;
      t.normalize();
      Eigen::Vector3d g = d.gradient;
      g.z() = 0.0;
      g -= g.dot(t) * t;
      if (g.norm() < 1e-9) continue;
      const Eigen::Vector3d q = (dense[i] + g.normalized() * std::min(step, preferred - d.distance))
                                    .cwiseMax(bounds.min)
                                    .cwiseMin(bounds.max);
      if (pointIsFree(field, q, required) && segmentIsFree(field, dense[i - 1], q, required) &&
          segmentIsFree(field, q, dense[i + 1], required))
        dense[i] = q;
    }
  }
  return dense;
}

/// Shortcutting that never narrows the path: a jump from point i to point j must keep the
/// clearance the path had between them (at most `preferred`, at least `required`).
std::vector<Eigen::Vector3d> shortcutKeepingWidth(const std::vector<Eigen::Vector3d>& path, const DistanceField& field,
                                                  double required, double preferred) {
  std::vector<double> room(path.size());
  for (std::size_t k = 0; k < path.size(); ++k)
    room[k] = std::clamp(freeDistance(field, path[k]) - 1e-3, required, preferred);
  std::vector<Eigen::Vector3d> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i + 1) {
      const double r = *std::min_element(room.begin() + i, room.begin() + j + 1);
      if (segmentIsFree(field, path[i], path[j], r)) break;
      --j;
    }
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

/// Moves each interior corner with less than `room` free around it: along one of its legs, or back
/// along the line of its outgoing leg (the leg then starts earlier, in line with a door it leads
/// through), to the nearest point that has the room and keeps the legs free for `required`; a
/// corner with no such point within its legs' lengths stays (the caller's trajectory check reports it).
void roomAtCorners(std::vector<Eigen::Vector3d>& path, const DistanceField& field, double required, double room) {
  if (field.empty() || room <= 0.0) return;
  constexpr double kStep = 0.05;  // [m]
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    if (freeDistance(field, path[i]) >= room) continue;
    const double back = (path[i - 1] - path[i]).norm(), ahead = (path[i + 1] - path[i]).norm();
    for (double t = kStep; t < std::max(back, ahead); t += kStep) {
      if (t < back) {
        const Eigen::Vector3d q = path[i] + (path[i - 1] - path[i]) * (t / back);
        if (freeDistance(field, q) >= room && segmentIsFree(field, q, path[i + 1], required)) {
          path[i] = q;
          break;
        }
      }
      if (t < ahead) {
        const Eigen::Vector3d q = path[i] + (path[i + 1] - path[i]) * (t / ahead);
        if (freeDistance(field, q) >= room && segmentIsFree(field, path[i - 1], q, required)) {
          path[i] = q;
          break;
        }
      }
      if (t < back && ahead > 0.0) {
        const Eigen::Vector3d q = path[i] - (path[i + 1] - path[i]) * (t / ahead);
        if (freeDistance(field, q) >= room && segmentIsFree(field, path[i - 1], q, required) &&
            segmentIsFree(field, q, path[i], required)) {
          path[i] = q;
          break;
        }
      }
    }
  }
}

}  // namespace

std::optional<std::vector<Eigen::Vector3d>> findFormationPath(const DistanceField& field,
                                                              const Eigen::Vector3d& start,
                                                              const Eigen::Vector3d& goal,
                                                              double clearance_radius, const Aabb& bounds,
                                                              double time_limit_s, unsigned seed) {
  const double r = std::max(0.0, clearance_radius);
  const Search s = rrtSearch(field, start, goal, r, bounds, time_limit_s, seed);
  if (s.raw.empty()) return std::nullopt;
  return shortcut(s.raw, field, r);
}

double squeezedFormationClearance(const std::vector<CurvilinearOffset>& offsets, double robot_radius,
                                  double safety_distance, double min_separation, double max_deviation) {
  double half = 0.0;
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    int row = 0;  // the followers of i's row (i included)
    double widest = 0.0;
    for (const auto& o : offsets)
      if (std::abs(o.p - offsets[i].p) < min_separation) {
        ++row;
        widest = std::max(widest, std::abs(o.q));
      }
    half = std::max(half, std::max(0.5 * (row - 1) * min_separation, widest - max_deviation));
    half = std::max(half, std::abs(offsets[i].r) - max_deviation);
  }
  return half + robot_radius + safety_distance;
}

FormationPathPlan planFormationPath(const DistanceField& field, const Eigen::Vector3d& start,
                                    const Eigen::Vector3d& goal, const PathClearance& clearance,
                                    double single_robot, const Aabb& bounds, double time_limit_s,
                                    unsigned seed) {
  FormationPathPlan plan;
  const double preferred = std::max(0.0, clearance.preferred);
  const double required = std::clamp(clearance.required, 0.0, preferred);
  Search s = rrtSearch(field, start, goal, preferred, bounds, time_limit_s, seed);
  if (!s.raw.empty()) {
    plan.path = shortcut(s.raw, field, preferred);  // the nominal formation passes: as before
    plan.clearance = preferred;
  } else if (required < preferred) {
    s = rrtSearch(field, start, goal, required, bounds, time_limit_s, seed);
    if (!s.raw.empty()) {
      plan.path = shortcutKeepingWidth(widen(s.raw, field, required, preferred, bounds), field, required, preferred);
      roomAtCorners(plan.path, field, required, clearance.corner);
      plan.clearance = required;
    }
  }
  if (plan.found()) {
    findNarrowest(field, plan.path, &plan.narrowest, &plan.narrowest_at);
    return plan;
  }
  plan.nearest_approach = s.nearest;
  plan.nearest_goal_distance = (s.nearest - goal).norm();
  plan.nearest_free = freeDistance(field, s.nearest);
  const double single = std::clamp(single_robot, 0.0, required);
  const Search one = rrtSearch(field, start, goal, single, bounds, time_limit_s, seed);
  if (!one.raw.empty()) {
    const auto path = widen(one.raw, field, single, preferred, bounds);
    findNarrowest(field, path, &plan.widest_available, &plan.widest_narrowest_at);
  }
  return plan;
}

}  // namespace vleader
