#include "solver_option.hpp"

#include "vleader/scenarios/scenario.hpp"

namespace vleader::cli {

std::shared_ptr<std::string> addSolverOption(CLI::App& sub) {
  auto solver = std::make_shared<std::string>();
  sub.add_option("--solver", *solver, "The leader's solver (default: the scenario's planner.solver)")
      ->check(CLI::IsMember({"sqp", "slsqp", "ipopt"}));
  return solver;
}

void applySolverOption(const std::string& solver, Scenario& s) {
  if (solver == "sqp") s.planner.algorithm = NlpAlgorithm::Sqp;
  if (solver == "slsqp") s.planner.algorithm = NlpAlgorithm::Slsqp;
  if (solver == "ipopt") s.planner.algorithm = NlpAlgorithm::InteriorPoint;
}

}  // namespace vleader::cli
