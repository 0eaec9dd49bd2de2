// Loads a scenario with the installed library and prints what a user would check: its name, its
// followers, its SHA-256 and the provenance vleader writes for it.
#include <iostream>

#include "vleader/common/version.hpp"
#include "vleader/scenarios/scenario_loader.hpp"
#include "vleader/scenarios/scenario_provenance.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const vleader::Scenario s = vleader::loadScenario(argv[1]);
  const vleader::Provenance p = vleader::scenarioProvenance(s);
  std::cout << s.name << " " << s.formation.followers.size() << " " << p.scenario_sha256 << " " << p.leader_solver
            << " " << vleader::vleaderVersion() << "\n";
  return 0;
}
