// Hock & Schittkowski (1981), problems 1–60, as an outside test set for the solver backends:
// every backend on all 60 from the published starting points, with default options — how many
// it solves to 1e-4, and that it never calls a non-stationary point a success. Ipopt runs twice:
// with the problems' exact second derivatives (its default when a problem has them) and, on the
// same problems with their Hessian hidden, limited-memory. Each Solve test prints its table and
// writes it as markdown (hs_table_<backend>.md in the working directory) for the docs.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hock_schittkowski.hpp"
#include "kkt_check.hpp"
#include "kkt_estimate.hpp"
#include "vleader/planner/nlp.hpp"

namespace {

using namespace vleader;
using vleader::test::checkKkt;
using vleader::test::HockSchittkowskiProblem;
using vleader::test::hockSchittkowskiProblems;
using vleader::test::hockSchittkowskiProblems61To119;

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

// A problem of the collection without its second derivatives: everything but lagrangianHessian
// (NlpProblem's default, "none") forwarded.
class WithoutHessian : public NlpProblem {
 public:
  explicit WithoutHessian(const NlpProblem& p) : p_(p) {}
  int numVariables() const override { return p_.numVariables(); }
  int numConstraints() const override { return p_.numConstraints(); }
  void bounds(Eigen::VectorXd& xl, Eigen::VectorXd& xu, Eigen::VectorXd& gl,
              Eigen::VectorXd& gu) const override {
    p_.bounds(xl, xu, gl, gu);
  }
  const std::vector<std::pair<int, int>>& jacobianStructure() const override {
    return p_.jacobianStructure();
  }
  void evaluate(const Eigen::VectorXd& x, bool derivatives, NlpEvaluation& out) const override {
    p_.evaluate(x, derivatives, out);
  }

 private:
  const NlpProblem& p_;
};

bool saysExact(const SolveSummary& s) { return s.message.find("ipopt (exact Hessian)") != std::string::npos; }

// `as`: the problem the solver sees (p itself, or p without its Hessian).
RunRow runOne(NlpSolver& solver, const HockSchittkowskiProblem& p, const NlpProblem& as, SolveSummary& s) {
  s = solver.solve(as, p.x0);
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

// The problem of that number, from either set.
const HockSchittkowskiProblem& problemNumbered(int number) {
  if (number <= 60) return hockSchittkowskiProblems()[static_cast<size_t>(number - 1)];
  for (const HockSchittkowskiProblem& p : hockSchittkowskiProblems61To119())
    if (p.number == number) return p;
  throw std::out_of_range("no ported problem HS" + std::to_string(number));
}

struct BackendRun {
  std::string backend;
  std::vector<RunRow> rows;
  int solved = 0, iterations = 0;
  double ms = 0;
};

// Every problem of `set` that `include` accepts, with the backend's default options (its Ipopt
// retry off); `hide_hessian`: each problem without its second derivatives. `check` sees every
// summary.
template <class Include>
BackendRun solveAll(
    const std::vector<HockSchittkowskiProblem>& set, NlpAlgorithm algorithm, const std::string& name,
    Include include, bool hide_hessian = false,
    const std::function<void(const HockSchittkowskiProblem&, const SolveSummary&)>& check = {}) {
  NlpSolverOptions o;
  o.algorithm = algorithm;
  o.sqp_retry = false;
  NlpSolver solver(o);
  BackendRun run;
  run.backend = name;
  for (const HockSchittkowskiProblem& p : set) {
    if (!include(p)) continue;
    RunRow r;
    r.number = p.number;  // kept if the solve throws
    const WithoutHessian hidden(p);
    SolveSummary s;
    EXPECT_NO_THROW(r = runOne(solver, p, hide_hessian ? static_cast<const NlpProblem&>(hidden) : p, s))
        << name << " HS" << p.number;
    if (check) check(p, s);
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
    const double f_star = problemNumbered(r.number).f_star;
    std::snprintf(line, sizeof line, "| %d | %s | %d | %.10g | %.10g | %.1e | %.1e | %.1e | %s |\n", r.number,
                  toString(r.status), r.iterations, r.f, f_star, r.error, r.violation, r.stationarity,
                  r.solved ? "yes" : (r.lower ? "no (lower f)" : "no"));
    s << line;
  }
  return s.str();
}

// Prints the table, records the totals and writes <prefix>_<backend>.md.
void report(const BackendRun& run, const std::string& prefix = "hs_table") {
  const std::string table = markdown(run);
  std::cout << table << std::flush;
  ::testing::Test::RecordProperty("solved", run.solved);
  ::testing::Test::RecordProperty("problems", static_cast<int>(run.rows.size()));
  ::testing::Test::RecordProperty("iterations", run.iterations);
  ::testing::Test::RecordProperty("milliseconds", static_cast<int>(std::lround(run.ms)));
  std::ofstream(prefix + "_" + run.backend + ".md") << table;
}

// The assertions for every backend: a usable status only at a stationary point (HS13 excepted:
// its optimum has no multipliers, so a solver that finds it cannot pass the KKT test), and no
// feasible point below the published optimum (that would mean the port differs from the book)
// unless the problem allows one (lower_values_possible: 13 and 47, and 88 of 61–119).
void expectHonest(const BackendRun& run) {
  for (const RunRow& r : run.rows) {
    const HockSchittkowskiProblem& p = problemNumbered(r.number);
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

// Ipopt with the exact Hessian of the Lagrangian (every problem has one; the default mode then):
// never a usable status at a non-stationary point, and 54 of 60 solved (90 %, asserted). Its six
// misses: HS2, 16 and 20 end at another local minimum (as the SQP's), HS57 at a stationary point
// on the plateau x2 → ∞ (f 0.0306, the gradient exponentially small there); HS13's optimum is no
// KKT point (Ipopt goes below f* within the violation tolerance); HS55 has six equality rows in
// six variables, so Ipopt takes it for a square system and solves only the feasibility problem
// (the rows are linearly dependent: one degree of freedom is left, and f is ignored), which the
// backend's own KKT check reports `stalled`. HS17 and HS58 count since that check judges
// complementarity by |λ| · slack instead of calling rows within 1e-5 active (an interior point
// leaves a weakly active row 2–4e-5 away); HS59 since a result the check overrules is resumed once
// (Ipopt had returned its best feasible iterate, f −7.0003, from a worse stationary point).
TEST(HockSchittkowski, SolveIpoptExact) {
  const BackendRun run =
      solveAll(hockSchittkowskiProblems(), NlpAlgorithm::InteriorPoint, "ipopt_exact", anyProblem, false,
               [](const HockSchittkowskiProblem& p, const SolveSummary& s) {
                 EXPECT_TRUE(saysExact(s)) << "HS" << p.number << ": " << s.message;
               });
  report(run);
  expectHonest(run);
  expectMostSolved(run, 0.9);
}

// A problem without second derivatives still solves with Ipopt, limited-memory (with default
// options, which would take an exact Hessian if there were one): all 60 with the Hessian hidden.
TEST(HockSchittkowski, SolveIpoptLimitedMemory) {
  const BackendRun run =
      solveAll(hockSchittkowskiProblems(), NlpAlgorithm::InteriorPoint, "ipopt_limited_memory", anyProblem,
               true, [](const HockSchittkowskiProblem& p, const SolveSummary& s) {
                 EXPECT_FALSE(saysExact(s)) << "HS" << p.number << ": " << s.message;
               });
  report(run);
  expectHonest(run);
  expectMostSolved(run);
}

// NlpSolverOptions::exact_hessian false forces limited-memory on a problem that has second
// derivatives: the same solve, iterate for iterate, as with the Hessian hidden. And one solver
// (one Ipopt application, as a planner keeps it) switches modes from solve to solve: exact and
// limited-memory solves alternating give what solvers of one mode give (HS1–HS15).
TEST(HockSchittkowski, IpoptExactHessianOffIsLimitedMemory) {
  NlpSolverOptions o;
  o.algorithm = NlpAlgorithm::InteriorPoint;
  o.sqp_retry = false;
  o.exact_hessian = false;
  NlpSolver forced(o);
  o.exact_hessian = true;
  NlpSolver hidden_only(o), exact_only(o), alternating(o);
  for (int k = 0; k < 15; ++k) {
    const HockSchittkowskiProblem& p = hockSchittkowskiProblems()[k];
    const WithoutHessian hidden(p);
    const SolveSummary off = forced.solve(p, p.x0);
    const SolveSummary lm = hidden_only.solve(hidden, p.x0);
    const SolveSummary exact = exact_only.solve(p, p.x0);
    const SolveSummary exact_then = alternating.solve(p, p.x0);
    const SolveSummary lm_then = alternating.solve(hidden, p.x0);
    EXPECT_FALSE(saysExact(off)) << "HS" << p.number << ": " << off.message;
    EXPECT_TRUE(saysExact(exact_then)) << "HS" << p.number << ": " << exact_then.message;
    EXPECT_FALSE(saysExact(lm_then)) << "HS" << p.number << ": " << lm_then.message;
    // Deterministic: bit for bit.
    EXPECT_EQ(off.iterations, lm.iterations) << "HS" << p.number;
    EXPECT_EQ(off.x, lm.x) << "HS" << p.number;
    EXPECT_EQ(exact_then.iterations, exact.iterations) << "HS" << p.number;
    EXPECT_EQ(exact_then.x, exact.x) << "HS" << p.number;
    EXPECT_EQ(lm_then.iterations, lm.iterations) << "HS" << p.number;
    EXPECT_EQ(lm_then.x, lm.x) << "HS" << p.number;
  }
}

// A problem whose second derivatives fail after the probe (lagrangianHessian false away from
// x0, as a problem that cannot evaluate a point would): Ipopt's solve ends, without an exception
// and without a usable status (Ipopt 3.11 stops with a numerical failure), on a point no worse
// than a feasible start.
class HessianOnlyAtStart : public WithoutHessian {
 public:
  explicit HessianOnlyAtStart(const HockSchittkowskiProblem& p) : WithoutHessian(p), p_(p) {}
  bool lagrangianHessian(const Eigen::VectorXd& x, double sigma, const Eigen::VectorXd& lambda,
                         Eigen::MatrixXd& h) const override {
    return x == p_.x0 && p_.lagrangianHessian(x, sigma, lambda, h);
  }

 private:
  const HockSchittkowskiProblem& p_;
};

TEST(HockSchittkowski, IpoptSurvivesSecondDerivativesThatFail) {
  NlpSolverOptions o;
  o.algorithm = NlpAlgorithm::InteriorPoint;
  o.sqp_retry = false;
  NlpSolver solver(o);
  for (int number : {1, 6, 38}) {  // no rows, an equality row, bounds only
    const HockSchittkowskiProblem& p = hockSchittkowskiProblems()[number - 1];
    SolveSummary s;
    ASSERT_NO_THROW(s = solver.solve(HessianOnlyAtStart(p), p.x0)) << "HS" << number;
    EXPECT_TRUE(saysExact(s)) << "HS" << number << ": " << s.message;
    EXPECT_FALSE(usable(s.status)) << "HS" << number << ": " << s.message;
    NlpEvaluation start;
    p.evaluate(p.x0, false, start);
    if (maxViolation(p, p.x0) == 0.0) {
      EXPECT_LE(s.cost, start.f) << "HS" << number;
    }
  }
}

// min x1 + x2²  s.t.  x1 ≥ 0 (one row): the optimum is (0, 0) with multiplier 1. An interior
// point's result sits a little inside the row, slack ≈ μ / multiplier.
class LinearOnARow : public NlpProblem {
 public:
  int numVariables() const override { return 2; }
  int numConstraints() const override { return 1; }
  void bounds(Eigen::VectorXd& xl, Eigen::VectorXd& xu, Eigen::VectorXd& gl,
              Eigen::VectorXd& gu) const override {
    xl = Eigen::Vector2d::Constant(-1e20);
    xu = Eigen::Vector2d::Constant(1e20);
    gl = Eigen::VectorXd::Zero(1);
    gu = Eigen::VectorXd::Constant(1, 1e20);
  }
  const std::vector<std::pair<int, int>>& jacobianStructure() const override { return structure_; }
  void evaluate(const Eigen::VectorXd& x, bool, NlpEvaluation& out) const override {
    out.f = x[0] + x[1] * x[1];
    out.grad = Eigen::Vector2d(1.0, 2.0 * x[1]);
    out.g = Eigen::VectorXd::Constant(1, x[0]);
    out.jac_values = Eigen::Vector2d(1.0, 0.0);
  }

 private:
  std::vector<std::pair<int, int>> structure_{{0, 0}, {0, 1}};
};

// The backends' own KKT check (planner/src/kkt_estimate.hpp) judges a row a little inside its
// bound by complementarity, not by a fixed activity distance: 4e-5 inside (as Ipopt leaves HS17's
// and HS58's weak rows; the old check took rows within 1e-5 as active and called these
// non-stationary) with multiplier 1 is a KKT point to |λ| · slack = 4e-5 (within the 1e-4 limit);
// 1e-2 inside is not one, whichever multiplier the row is given (the fit settles at λ ≈ 0.99:
// stationarity and complementarity both ≈ 1e-2, each ten times its limit or more).
TEST(OwnKktCheck, JudgesARowInsideItsBoundByComplementarity) {
  const LinearOnARow p;
  const KktResidual near = estimateKkt(p, Eigen::Vector2d(4e-5, 0.0), 1e-5);
  // The fit shrinks λ by the complementarity it costs: 1 − λ ≈ (slack · S / (0.1 C))² = 1.6e-7.
  EXPECT_LE(near.stationarity, 1e-6);
  EXPECT_NEAR(near.complementarity, 4e-5, 1e-6);
  EXPECT_LE(near.complementarity, kComplementarityLimit);
  const KktResidual far = estimateKkt(p, Eigen::Vector2d(1e-2, 0.0), 1e-5);
  EXPECT_GT(far.stationarity, 5 * kStationarityLimit);
  EXPECT_GT(far.complementarity, 50 * kComplementarityLimit);
  // On the row exactly: stationary, nothing to pay.
  const KktResidual on = estimateKkt(p, Eigen::Vector2d(0.0, 0.0), 1e-5);
  EXPECT_LE(on.stationarity, 1e-9);
  EXPECT_EQ(on.complementarity, 0.0);
}

// The check is on each row's own scale: HS72's rows 0.0401 − Σ a_i / x_i ≥ 0 have gradients ~1e-4
// at x* (x ~ 200), so their multipliers are ~1e4; the published optimum is a KKT point to the
// digits it is given. (The multiplier fit's regularisation was absolute, 1e-12, and shrank those
// multipliers by ~1e-4 relative: stationarity ~1e-4 at x*, and Ipopt's optimal points there became
// `stalled`.)
TEST(OwnKktCheck, JudgesRowsWithTinyGradientsOnTheirOwnScale) {
  const auto& set = hockSchittkowskiProblems61To119();
  const auto it = std::find_if(set.begin(), set.end(), [](const auto& p) { return p.number == 72; });
  ASSERT_NE(it, set.end());
  const KktResidual k = estimateKkt(*it, it->x_star, 1e-5);
  // x* has 7 digits, which leaves a stationarity residual of ~1e-5 (6.5e-6); the absolute
  // regularisation gave 1.1e-3, above the check's limit kStationarityLimit (1e-3).
  EXPECT_LE(k.stationarity, 0.1 * kStationarityLimit);
  EXPECT_LE(k.complementarity, kComplementarityLimit);
}

// HS109 from its published start: the linearised rows cannot all be met (the QP is infeasible),
// and meeting rows 4e4 off their bounds costs the elastic QP more than its base price for σ. With
// a fixed price every step was σ = 1 − 1e-13 and the iterates never left x0 in 200 iterations; the
// price now rises tenfold after each such step (as SNOPT's elastic weight does) and the solve
// reaches the published optimum.
TEST(HockSchittkowski61To119, SqpElasticModeLeavesAnInfeasibleStart) {
  const HockSchittkowskiProblem& p = problemNumbered(109);
  NlpSolverOptions o;
  o.algorithm = NlpAlgorithm::Sqp;
  o.sqp_retry = false;
  NlpSolver solver(o);
  const SolveSummary s = solver.solve(p, p.x0);
  ASSERT_TRUE(usable(s.status)) << s.message;
  EXPECT_LE(s.max_violation, 1e-6) << s.message;
  EXPECT_NEAR(s.cost, p.f_star, kSolvedTolerance * std::abs(p.f_star)) << s.message;
}

// vleader's SQP solves 55 of 60 (92 %; Ipopt 54 with exact Hessians, 55 limited-memory): of the five it
// misses, four end at another local minimum from the published start (HS2, 16, 20, where SLSQP ends too, and
// HS55 at the vertex x1 = 1, x4 = 0), and HS25 starts where f is flat to machine precision (every backend
// stops there). 90 % is asserted (docs/performance.md keeps the table).
TEST(HockSchittkowski, SolveSqp) {
  const BackendRun run = solveAll(hockSchittkowskiProblems(), NlpAlgorithm::Sqp, "sqp", anyProblem);
  report(run);
  expectHonest(run);
  expectMostSolved(run, 0.9);
}

// SLSQP's count is reported; 90 % is not asserted for it (it solves 48 of 60), only that it never calls a
// non-stationary point a success.
TEST(HockSchittkowski, SolveSlsqp) {
  const BackendRun run = solveAll(hockSchittkowskiProblems(), NlpAlgorithm::Slsqp, "slsqp", anyProblem);
  report(run);
  expectHonest(run);
}

}  // namespace

// Problems 61–119 (those ported, hockSchittkowskiSkipped61To119() lists the rest), every backend
// with default options: no exception, and never a usable status at a non-stationary point (the
// assertions of 1–60). The solved counts are recorded and printed (hs61_table_<backend>.md), not
// asserted: docs/performance.md keeps them and the reasons of the misses.
namespace {

void solveSixtyOneOn(NlpAlgorithm algorithm, const std::string& name, bool hide_hessian = false) {
  const bool ipopt = algorithm == NlpAlgorithm::InteriorPoint;
  const BackendRun run = solveAll(hockSchittkowskiProblems61To119(), algorithm, name, anyProblem,
                                  hide_hessian, [&](const HockSchittkowskiProblem& p, const SolveSummary& s) {
                                    if (ipopt) {
                                      EXPECT_EQ(saysExact(s), !hide_hessian) << "HS" << p.number;
                                    }
                                  });
  report(run, "hs61_table");
  expectHonest(run);
}

}  // namespace

TEST(HockSchittkowski61To119, SolveSqp) { solveSixtyOneOn(NlpAlgorithm::Sqp, "sqp"); }
TEST(HockSchittkowski61To119, SolveIpoptExact) {
  solveSixtyOneOn(NlpAlgorithm::InteriorPoint, "ipopt_exact");
}
TEST(HockSchittkowski61To119, SolveIpoptLimitedMemory) {
  solveSixtyOneOn(NlpAlgorithm::InteriorPoint, "ipopt_limited_memory", true);
}
TEST(HockSchittkowski61To119, SolveSlsqp) { solveSixtyOneOn(NlpAlgorithm::Slsqp, "slsqp"); }
