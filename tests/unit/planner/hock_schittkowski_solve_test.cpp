// Hock & Schittkowski (1981), problems 1–60, as an outside test set for the solver backends:
// every backend on all 60 from the published starting points, with default options — how many
// it solves to 1e-4, and that it never calls a non-stationary point a success. Each Solve test
// prints its table and writes it as markdown (hs_table_<backend>.md in the working directory)
// for the docs.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "hock_schittkowski.hpp"
#include "kkt_check.hpp"
#include "vleader/planner/nlp.hpp"

namespace {

using namespace vleader;
using vleader::test::checkKkt;
using vleader::test::HockSchittkowskiProblem;
using vleader::test::hockSchittkowskiProblems;

constexpr double kSolvedTolerance = 1e-4;
// "Non-stationary": a KKT residual above 1e-3 relative to max(1, |∇f|). Ten times the loosest
// stopping level any backend is given (acceptable_tolerance 1e-4) and far above what stopping at
// 1e-6 feasibility with activity decided within 1e-4 can leave in the multiplier fit, so a point
// over it is not a rounding matter: the solver stopped where the objective still descends.
constexpr double kStationarityTolerance = 1e-3;

struct RunRow {
  int number = 0;
  SolveStatus status = SolveStatus::Other;
  int iterations = 0;
  double ms = 0, f = 0, error = 0, violation = 0, stationarity = 0;
  bool solved = false;
  bool lower = false;  ///< feasible with f below f* by more than the tolerance
};

RunRow runOne(NlpSolver& solver, const HockSchittkowskiProblem& p) {
  const SolveSummary s = solver.solve(p, p.x0);
  RunRow r;
  r.number = p.number;
  r.status = s.status;
  r.iterations = s.iterations;
  r.ms = s.solve_ms;
  r.f = s.cost;
  r.violation = s.max_violation;
  r.error = std::abs(s.cost - p.f_star) / std::max(1.0, std::abs(p.f_star));
  r.stationarity = s.x.size() == p.numVariables() ? checkKkt(p, s.x).stationarity : INFINITY;
  r.solved = usable(s.status) && r.error <= kSolvedTolerance && r.violation <= kSolvedTolerance;
  // Feasible to the backends' constraint tolerance (1e-6) and below f* by more than "solved" allows.
  r.lower = r.violation <= 1e-6 && s.cost < p.f_star - kSolvedTolerance * std::max(1.0, std::abs(p.f_star));
  return r;
}

struct BackendRun {
  std::string backend;
  std::vector<RunRow> rows;
  int solved = 0, iterations = 0;
  double ms = 0;
};

// Every problem `include` accepts, with the backend's default options (its Ipopt retry off).
template <class Include>
BackendRun solveAll(NlpAlgorithm algorithm, const std::string& name, Include include) {
  NlpSolverOptions o;
  o.algorithm = algorithm;
  o.sqp_retry = false;
  NlpSolver solver(o);
  BackendRun run;
  run.backend = name;
  for (const HockSchittkowskiProblem& p : hockSchittkowskiProblems()) {
    if (!include(p)) continue;
    RunRow r;
    r.number = p.number;  // kept if the solve throws
    EXPECT_NO_THROW(r = runOne(solver, p)) << name << " HS" << p.number;
    run.rows.push_back(r);
    run.solved += r.solved;
    run.iterations += r.iterations;
    run.ms += r.ms;
  }
  return run;
}

std::string markdown(const BackendRun& run) {
  std::ostringstream s;
  char line[256];
  std::snprintf(line, sizeof line, "### %s: %d of %zu solved to 1e-4, %d iterations, %.1f ms\n\n",
                run.backend.c_str(), run.solved, run.rows.size(), run.iterations, run.ms);
  s << line << "| HS | status | iter | f | f* | rel. error | violation | KKT | solved |\n"
    << "|---:|---|---:|---:|---:|---:|---:|---:|---|\n";
  for (const RunRow& r : run.rows) {
    const double f_star = hockSchittkowskiProblems()[r.number - 1].f_star;
    std::snprintf(line, sizeof line, "| %d | %s | %d | %.10g | %.10g | %.1e | %.1e | %.1e | %s |\n", r.number,
                  toString(r.status), r.iterations, r.f, f_star, r.error, r.violation, r.stationarity,
                  r.solved ? "yes" : (r.lower ? "no (lower f)" : "no"));
    s << line;
  }
  return s.str();
}

// Prints the table, records the totals and writes hs_table_<backend>.md.
void report(const BackendRun& run) {
  const std::string table = markdown(run);
  std::cout << table << std::flush;
  ::testing::Test::RecordProperty("solved", run.solved);
  ::testing::Test::RecordProperty("problems", static_cast<int>(run.rows.size()));
  ::testing::Test::RecordProperty("iterations", run.iterations);
  ::testing::Test::RecordProperty("milliseconds", static_cast<int>(std::lround(run.ms)));
  std::ofstream("hs_table_" + run.backend + ".md") << table;
}

// The assertions for every backend: a usable status only at a stationary point (HS13 excepted:
// its optimum has no multipliers, so a solver that finds it cannot pass the KKT test), and no
// feasible point below the published optimum (that would mean the port differs from the book)
// unless the problem allows one (lower_values_possible: 13 and 47).
void expectHonest(const BackendRun& run) {
  for (const RunRow& r : run.rows) {
    const HockSchittkowskiProblem& p = hockSchittkowskiProblems()[r.number - 1];
    if (usable(r.status) && p.kkt_at_star) {
      EXPECT_LE(r.stationarity, kStationarityTolerance)
          << run.backend << " HS" << r.number << ": " << toString(r.status)
          << " at a non-stationary point, f " << r.f;
    }
    if (!p.lower_values_possible) {
      EXPECT_FALSE(r.lower) << run.backend << " HS" << r.number << ": f " << r.f << " below f* " << p.f_star;
    }
  }
}

// At least `share` of the problems solved (90 %: 54 of 60).
void expectMostSolved(const BackendRun& run, double share = 0.9) {
  const int needed = static_cast<int>(std::ceil(share * static_cast<double>(run.rows.size())));
  std::ostringstream unsolved;
  for (const RunRow& r : run.rows)
    if (!r.solved) unsolved << " HS" << r.number << " (" << toString(r.status) << ", f " << r.f << ")";
  EXPECT_GE(run.solved, needed) << run.backend << " solves " << run.solved << " of " << run.rows.size()
                                << "; not solved:" << unsolved.str();
}

bool anyProblem(const HockSchittkowskiProblem&) { return true; }

TEST(HockSchittkowski, SolveIpopt) {
  const BackendRun run = solveAll(NlpAlgorithm::InteriorPoint, "ipopt", anyProblem);
  report(run);
  expectHonest(run);
  expectMostSolved(run);
}

// vleader's SQP solves 55 of 60 (92 %; Ipopt 54): of the five it misses, four end at another
// local minimum from the published start (HS2, 16, 20, where SLSQP ends too, and HS55 at the vertex
// x1 = 1, x4 = 0), and HS25 starts where f is flat to machine precision (every backend stops
// there). 90 % is asserted (docs/performance.md keeps the table).
TEST(HockSchittkowski, SolveSqp) {
  const BackendRun run = solveAll(NlpAlgorithm::Sqp, "sqp", anyProblem);
  report(run);
  expectHonest(run);
  expectMostSolved(run, 0.9);
}

// SLSQP's count is reported; 90 % is not asserted for it (it solved 49 of 60 when this was
// written), only that it never calls a non-stationary point a success.
TEST(HockSchittkowski, SolveSlsqp) {
  const BackendRun run = solveAll(NlpAlgorithm::Slsqp, "slsqp", anyProblem);
  report(run);
  expectHonest(run);
}

}  // namespace
