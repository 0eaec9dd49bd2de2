#pragma once
// `--solver` of `run` and `plan`: the leader's solver chosen on the command line instead of the
// scenario's `planner.solver` (docs/scenario-format.md), for comparing backends on one scenario.

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

namespace vleader {
struct Scenario;
}

namespace vleader::cli {

/// Adds `--solver sqp|slsqp|ipopt` to `sub`; an empty string after parsing: not given.
std::shared_ptr<std::string> addSolverOption(CLI::App& sub);

/// The scenario's leader solver replaced by `solver` when it was given.
void applySolverOption(const std::string& solver, Scenario& s);

}  // namespace vleader::cli
