#include "vleader/scenarios/scenario_provenance.hpp"

namespace vleader {

std::string solverWord(NlpAlgorithm a) {
  switch (a) {
    case NlpAlgorithm::Sqp:
      return "sqp";
    case NlpAlgorithm::Slsqp:
      return "slsqp";
    case NlpAlgorithm::InteriorPoint:
      return "ipopt";
  }
  return "unknown";
}

Provenance scenarioProvenance(const Scenario& s) {
  Provenance p;
  p.scenario_sha256 = s.sha256;
  p.seed = s.simulation.seed;
  p.leader_solver = solverWord(s.planner.algorithm);
  p.follower_solver = solverWord(s.follower.algorithm);
  return p;
}

}  // namespace vleader
