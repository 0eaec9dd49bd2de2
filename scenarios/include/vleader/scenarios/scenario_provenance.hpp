#pragma once
// A scenario's part of every JSON output's provenance (docs/outputs.md, "Provenance"): its
// file's SHA-256, its seed and its solvers, as the scenario file names them.

#include <string>

#include "vleader/planner/nlp.hpp"
#include "vleader/results/provenance.hpp"
#include "vleader/scenarios/scenario.hpp"

namespace vleader {

/// "sqp", "slsqp" or "ipopt": the scenario file's word for a solver (planner.solver).
std::string solverWord(NlpAlgorithm a);

/// The provenance of an output of `s` (after --solver applied to it); the vleader version is the
/// running program's.
Provenance scenarioProvenance(const Scenario& s);

}  // namespace vleader
