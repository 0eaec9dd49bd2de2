#pragma once
// The leader problem's test setup: six elements (three fixed, three variable), a wall and a ball
// near the path, four followers with formation rows, and a point where every term is active
// (maneuvers in elements 3 and 5, the wall within the detection distance).

#include "vleader/planner/leader_problem.hpp"
#include "vleader/scene/distance_field.hpp"

namespace vleader::test {

/// The obstacles live in the fixture: a problem must not outlive it.
struct LeaderFixture {
  DistanceField field{
      {makeBox("wall", {2.0, 1.2, 1.0}, {1.0, 0.4, 2.0}, 0.2), makeSphere("ball", {4.0, -0.9, 1.0}, 0.3)}};
  LeaderProblemSetup setup() const {
    LeaderProblemSetup s;
    s.start = Pose{{0.0, 0.0, 1.0}, 0.1};
    s.current = {0.0, 0.5, 0.0, 0.0, 0.25};
    s.goal = {6.0, 0.5, 1.2};
    s.fixed_elements = 3;
    s.variable_elements = 3;
    s.field = &field;
    s.formation = prepareFormation({{{0.3, 0.3, 0}, {0.3, -0.3, 0}, {0.8, 0.3, 0.1}, {0.8, -0.3, 0}}, 0.2});
    s.settings.dt = 0.25;
    s.settings.samples_per_element = 3;
    s.settings.detection_distance = 1.5;
    s.settings.weights.curvature = 0.7;
    s.settings.weights.length = 0.3;
    s.settings.formation_rows = true;  // exercised by the derivative tests
    return s;
  }
};

inline Eigen::VectorXd someX() {
  const std::vector<ControlElement> e = {{0.0, 0.6, 0.0, 0.1, 0.25},   {0.0, 0.7, 0.05, -0.2, 0.25},
                                         {0.02, 0.8, 0.0, 0.05, 0.25}, {0.9, 0.7, 0.0, 0.3, 1.5},
                                         {0.0, 0.8, 0.1, -0.4, 2.0},   {-0.3, 0.6, 0.0, 1e-6, 1.2}};
  return packElements(e);
}

}  // namespace vleader::test
