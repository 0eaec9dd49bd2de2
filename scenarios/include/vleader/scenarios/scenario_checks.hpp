#pragma once
// The checks a scenario must pass before anything is planned: the formation's geometry, the
// clearance of every robot's place at the start and at the goal, the initial trajectory (built as
// `run` builds it, so `initial: auto` runs its path search) and its clearance. `vleader validate`
// reports every finding; `run`, `plan` and `stats` refuse the scenario on the same findings
// (requirePlannable), so the two can never disagree (docs/scenario-format.md, "Checking a
// scenario").

#include <string>
#include <vector>

#include "vleader/common/input_error.hpp"
#include "vleader/planner/control_element.hpp"
#include "vleader/planner/formation_geometry.hpp"
#include "vleader/scenarios/scenario.hpp"
#include "vleader/scenarios/scenario_setup.hpp"

namespace vleader {

/// One violated rule: where in the scenario file, what (with the distance found and the one
/// needed where the rule is a distance) and a one-line hint at the fix.
struct ScenarioFinding {
  InputLocation where;
  std::string problem;
  std::string hint;
  double found = -1.0;   ///< [m] the distance found; < 0 when the rule is no distance
  double needed = -1.0;  ///< [m] the distance the rule needs
  /// A weaker initial trajectory, not a scenario that cannot be planned: `validate` says so and
  /// succeeds, `run` and `plan` plan from it (the optimiser starts from an infeasible guess).
  bool warning = false;
  /// "file:line:column: key: problem" (a warning's problem begins "warning: ") and, on a second
  /// line, "  hint: ...".
  std::string message() const;
};

/// The planner's inputs the checks built on the way (valid when the checks found nothing).
struct PlanningStart {
  FormationGeometry formation;
  std::vector<ControlElement> initial;  ///< the extended vector (N fixed + M variable)
  int variable_elements = 0;
  AutoPathReport path;  ///< what `initial: auto` planned for (zero otherwise)
};

/// Every finding, in file order of the rules (formation, start, initial trajectory, goal), the
/// warnings among them. Fills `start` when the formation and the initial trajectory could be built.
std::vector<ScenarioFinding> checkScenario(const Scenario& s, PlanningStart* start = nullptr);

/// The inputs of `run` and `plan`; InputError at the first finding that is no warning when there
/// is any (the message lists the other such findings on lines of their own).
PlanningStart requirePlannable(const Scenario& s);

/// The formation's rules only: followers distinct and min_separation apart in the nominal
/// formation, the leader in front of it (thesis 5.1).
std::vector<ScenarioFinding> formationFindings(const Scenario& s);

}  // namespace vleader
