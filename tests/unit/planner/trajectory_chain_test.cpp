// The factored chain rule (planner/src/trajectory_chain.hpp) that sampleTrajectory and the leader
// problem share: its factors against finite differences, and the followers' options (no start
// sample, no migrations) through sampleTrajectory.

#include "trajectory_chain.hpp"

#include <gtest/gtest.h>


#include "compare.hpp"

namespace vleader {
namespace {

using test::Tol;
constexpr auto& kStep = test::kCentralStep;

std::vector<ControlElement> elements() {
  return {{0.3, 0.8, 0.0, 0.2, 0.25}, {0.0, 0.7, 0.1, -0.5, 0.4}, {-0.9, 0.9, -0.1, 1e-7, 1.3}, {0.2, 0.6, 0.0, 0.7, 2.1}};
}

Eigen::Vector4d asVec(const Pose& p) { return {p.position.x(), p.position.y(), p.position.z(), p.yaw}; }

// Jpost(j) is d(state after element j's migration)/dx in its 5j + 1 leading columns.
TEST(TrajectoryChain, PostMigrationFactorsMatchFiniteDifferences) {
  MigrationModel m;
  m.center_offset = {-0.6, 0.2};
  const Pose start{{0.0, 0.0, 1.0}, 0.3};
  const auto els = elements();
  const int E = static_cast<int>(els.size());
  TrajectoryChain chain;
  sampleChain(start, els, m, ChainOptions{3, true, true, true}, chain);
  for (int j = 0; j < E; ++j) {
    auto f = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      TrajectoryChain c;
      sampleChain(start, unpackElements(x), m, ChainOptions{3, true, true, false}, c);
      return asVec(c.post_poses[j]);
    };
    const Eigen::MatrixXd fd = test::numericJacobian(f, packElements(els), kStep);
    const Eigen::Map<const Eigen::MatrixXd> post(chain.postOf(j), 4, kElementVars * j + 1);
    EXPECT_TRUE(test::compareMatrices(post, fd.leftCols(kElementVars * j + 1), kStep, Tol::Relative)) << "element " << j;
    EXPECT_LT(fd.rightCols(fd.cols() - kElementVars * j - 1).cwiseAbs().maxCoeff(), kStep)
        << "the state after j's migration depends on elements 0..j−1 and α_j only";
    EXPECT_EQ(chain.migrates[j] != 0, els[j].alpha != 0.0);
  }
}

// The followers' sampling: no start sample, no migrations (α has no effect), K = 2.
TEST(TrajectoryChain, FollowerSamplingJacobianMatchesFiniteDifferences) {
  const Pose start{{1.0, -1.0, 1.2}, -0.4};
  SamplingOptions opt;
  opt.samples_per_element = 2;
  opt.include_start = false;
  opt.migrations = false;
  const auto els = elements();
  const SampledTrajectory s = sampleTrajectory(start, els, MigrationModel{{-0.6, 0.2}}, opt);
  ASSERT_EQ(s.poses.size(), 2 * els.size());
  auto f = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    SamplingOptions o = opt;
    o.jacobian = false;
    const auto t = sampleTrajectory(start, unpackElements(x), MigrationModel{{-0.6, 0.2}}, o);
    Eigen::VectorXd out(4 * t.poses.size());
    for (size_t i = 0; i < t.poses.size(); ++i) out.segment<4>(4 * i) = asVec(t.poses[i]);
    return out;
  };
  EXPECT_TRUE(test::compareMatrices(s.jacobian, test::numericJacobian(f, packElements(els), kStep), kStep, Tol::Relative));
  for (size_t j = 0; j < els.size(); ++j) EXPECT_EQ(s.jacobian.col(kElementVars * j + kAlpha).norm(), 0.0);
  EXPECT_EQ(s.element[3], 1);
  EXPECT_DOUBLE_EQ(s.time[3], 0.25 + 0.4);
}

// K = 0: no samples past the start, yet the element ends chain on (the end pose's Jacobian).
TEST(TrajectoryChain, WithoutSamplesTheElementEndsStillChain) {
  MigrationModel m;
  m.center_offset = {-0.5, 0.0};
  const Pose start{{0.0, 0.0, 1.0}, 0.0};
  const auto els = elements();
  TrajectoryChain chain;
  sampleChain(start, els, m, ChainOptions{0, true, true, true}, chain);
  ASSERT_EQ(chain.poses.size(), 1u);
  TrajectoryChain sampled;
  sampleChain(start, els, m, ChainOptions{1, true, true, true}, sampled);
  const int last = static_cast<int>(els.size()) - 1;
  const Eigen::Map<const Eigen::MatrixXd> a(chain.postOf(last), 4, kElementVars * last + 1),
      b(sampled.postOf(last), 4, kElementVars * last + 1);
  EXPECT_TRUE(test::compareMatrices(a, b, 1e-15));
}

}  // namespace
}  // namespace vleader
