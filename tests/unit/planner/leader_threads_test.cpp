// Two threads evaluate one LeaderProblem at once (its evaluation is stateless: leader_problem.hpp);
// every result must equal, bit for bit, the serial evaluation at the same point.

#include <gtest/gtest.h>

#include <cstring>
#include <thread>
#include <vector>

#include "leader_fixture.hpp"

namespace vleader {
namespace {

using test::LeaderFixture;
using test::someX;

bool sameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0);
}

bool sameBits(const NlpEvaluation& a, const NlpEvaluation& b) {
  return std::memcmp(&a.f, &b.f, sizeof(double)) == 0 && sameBits(a.grad, b.grad) && sameBits(a.g, b.g) &&
         sameBits(a.jac_values, b.jac_values);
}

// Points around the fixture's: each thread gets its own, so a shared buffer would mix them.
std::vector<Eigen::VectorXd> points(int count, double shift) {
  std::vector<Eigen::VectorXd> xs;
  for (int i = 0; i < count; ++i) {
    Eigen::VectorXd x = someX();
    for (int j = 0; j < x.size(); ++j) x[j] += shift * std::sin(0.7 * j + 1.3 * i);
    xs.push_back(x);
  }
  return xs;
}

// Every evaluation of `xs` (alternating with and without derivatives) against `expected`;
// `own_data`: through a data object of this thread's (createData), else the NlpProblem override.
int mismatches(const LeaderProblem& p, const std::vector<Eigen::VectorXd>& xs,
               const std::vector<NlpEvaluation>& expected, int rounds, bool own_data) {
  LeaderDataPtr data = p.createData();
  int bad = 0;
  for (int r = 0; r < rounds; ++r)
    for (size_t i = 0; i < xs.size(); ++i) {
      NlpEvaluation e;
      if (own_data)
        p.evaluate(xs[i], true, e, *data);
      else
        p.evaluate(xs[i], true, e);
      if (!sameBits(e, expected[i])) ++bad;
      NlpEvaluation v;
      p.evaluate(xs[i], false, v);
      if (std::memcmp(&v.f, &expected[i].f, sizeof(double)) != 0 || !sameBits(v.g, expected[i].g)) ++bad;
    }
  return bad;
}

void runTwoThreads(bool own_data) {
  LeaderFixture fx;
  const LeaderProblem p(fx.setup());
  const auto xa = points(6, 0.02), xb = points(6, -0.03);
  std::vector<NlpEvaluation> ea(xa.size()), eb(xb.size());
  for (size_t i = 0; i < xa.size(); ++i) p.evaluate(xa[i], true, ea[i]);
  for (size_t i = 0; i < xb.size(); ++i) p.evaluate(xb[i], true, eb[i]);
  ASSERT_FALSE(sameBits(ea[0], eb[0])) << "the two threads must evaluate different points";
  ASSERT_GT(p.terms(xa[0]).obstacle, 0.0) << "the points must exercise the obstacle queries";
  int bad_a = -1, bad_b = -1;
  std::thread ta([&] { bad_a = mismatches(p, xa, ea, 40, own_data); });
  std::thread tb([&] { bad_b = mismatches(p, xb, eb, 40, own_data); });
  ta.join();
  tb.join();
  EXPECT_EQ(bad_a, 0);
  EXPECT_EQ(bad_b, 0);
}

TEST(LeaderProblemThreads, TwoThreadsEvaluatingOneProblemGetTheSerialResults) { runTwoThreads(false); }

TEST(LeaderProblemThreads, TwoThreadsWithTheirOwnDataGetTheSerialResults) { runTwoThreads(true); }

// One data object serves problems of different sizes in turn: nothing carries from one
// evaluation to the next.
TEST(LeaderProblemThreads, ADataObjectCarriesNothingBetweenProblems) {
  LeaderFixture fx;
  const LeaderProblem small(fx.setup());
  LeaderProblemSetup big_setup = fx.setup();
  big_setup.variable_elements = 6;
  big_setup.settings.samples_per_element = 5;
  const LeaderProblem big(big_setup);
  const Eigen::VectorXd x = someX();
  Eigen::VectorXd xb(big.numVariables());
  xb << x, x.tail(15);
  NlpEvaluation fresh, reused, big_e;
  small.evaluate(x, true, fresh, *small.createData());
  LeaderDataPtr data = small.createData();
  big.evaluate(xb, true, big_e, *data);
  small.evaluate(x, true, reused, *data);
  EXPECT_TRUE(sameBits(fresh, reused));
  EXPECT_EQ(small.terms(x, *data).total, fresh.f);
}

}  // namespace
}  // namespace vleader
