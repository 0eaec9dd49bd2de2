#include "vleader/planner/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "compare.hpp"

namespace vleader {
namespace {

using test::compareMatrices;
using test::numericJacobian;
using test::Tol;

// Reference: the ODE ẋ = v_t cos θ, ẏ = v_t sin θ, ż = v_n, θ̇ = ω integrated with RK4.
Pose integrateRk4(const Pose& start, double vt, double vn, double omega, double tau, int steps) {
  Eigen::Vector4d s(start.position.x(), start.position.y(), start.position.z(), start.yaw);
  auto f = [&](const Eigen::Vector4d& q) {
    return Eigen::Vector4d(vt * std::cos(q[3]), vt * std::sin(q[3]), vn, omega);
  };
  const double h = tau / steps;
  for (int i = 0; i < steps; ++i) {
    const Eigen::Vector4d k1 = f(s), k2 = f(s + h / 2 * k1), k3 = f(s + h / 2 * k2), k4 = f(s + h * k3);
    s += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  Pose p;
  p.position = s.head<3>();
  p.yaw = s[3];
  return p;
}

Eigen::Vector4d asVec(const Pose& p) { return {p.position.x(), p.position.y(), p.position.z(), p.yaw}; }

TEST(Kinematics, MatchesRk4IntegrationIncludingStraightAndTinyOmega) {
  const Pose start{{1.0, -2.0, 1.5}, 0.7};
  // RK4 with 20000 steps over ≤ 4 s has a global error ~ h^4 ≈ 1e-15, so 1e-9 is a test of the closed form.
  for (double omega : {0.0, 1e-12, 1e-7, 1e-4, 2e-3, 0.3, -0.9, 2.5}) {
    for (double tau : {0.1, 1.0, 4.0}) {
      const Pose a = propagate(start, 0.8, -0.2, omega, tau);
      const Pose b = integrateRk4(start, 0.8, -0.2, omega, tau, 20000);
      EXPECT_TRUE(compareMatrices(asVec(a), asVec(b), 1e-9)) << "omega=" << omega << " tau=" << tau;
    }
  }
}

TEST(Kinematics, SincTermsAreContinuousAcrossSeriesSwitch) {
  double S1, C1, dS1, dC1, S2, C2, dS2, dC2;
  sincTerms(0.999999e-3, S1, C1, dS1, dC1);
  sincTerms(1.000001e-3, S2, C2, dS2, dC2);
  EXPECT_NEAR(S1, S2, 1e-9);
  EXPECT_NEAR(C1, C2, 1e-9);
  EXPECT_NEAR(dS1, dS2, 1e-9);
  EXPECT_NEAR(dC1, dC2, 1e-9);
}

TEST(Kinematics, PropagateJacobianMatchesFiniteDifferences) {
  for (double omega : {0.0, 1e-6, 5e-4, 0.02, 0.8, -1.7}) {
    Eigen::VectorXd x(8);
    x << 0.5, -1.0, 2.0, 0.4, 0.9, 0.3, omega, 1.7;
    auto f = [](const Eigen::VectorXd& v) -> Eigen::VectorXd {
      return asVec(propagate(Pose{v.head<3>(), v[3]}, v[4], v[5], v[6], v[7]));
    };
    Eigen::Matrix<double, 4, 8> J;
    propagate(Pose{x.head<3>(), x[3]}, x[4], x[5], x[6], x[7], J);
    // Central differences with h = 1e-6 have truncation ~h² and round-off ~1e-16/h ≈ 1e-10.
    EXPECT_TRUE(compareMatrices(J, numericJacobian(f, x), 1e-7, Tol::Relative)) << "omega=" << omega;
  }
}

TEST(Kinematics, MigrationRotatesAboutCircleCentreAndKeepsIt) {
  MigrationModel m;
  m.center_offset = {-0.55, 0.0};  // centre 0.55 m behind the leader (thesis table 1 offsets)
  const Pose p{{2.0, 1.0, 1.5}, 0.3};
  const Eigen::Vector2d F = p.position.head<2>() + Eigen::Vector2d(std::cos(0.3), std::sin(0.3)) * -0.55;
  const Pose q = migrate(p, M_PI / 2, m);
  EXPECT_NEAR((q.position.head<2>() - F).norm(), 0.55, 1e-12);
  EXPECT_NEAR(q.yaw, 0.3 + M_PI / 2, 1e-12);
  EXPECT_NEAR(q.position.z(), 1.5, 1e-15);
  // The centre seen from the migrated leader is the same offset: F = P' + R(θ')c.
  const Eigen::Vector2d F2 = q.position.head<2>() + Eigen::Vector2d(std::cos(q.yaw), std::sin(q.yaw)) * -0.55;
  EXPECT_TRUE(compareMatrices(F2, F, 1e-12));
  const Pose same = migrate(p, 0.0, m);
  EXPECT_TRUE(compareMatrices(asVec(same), asVec(p), 0.0));
}

std::vector<ControlElement> someElements(double omega_scale) {
  return {{0.0, 0.8, 0.0, 0.2 * omega_scale, 0.25},
          {0.4, 0.7, 0.1, -0.5 * omega_scale, 0.25},
          {0.0, 0.9, -0.1, 1e-7, 1.3},
          {-1.2, 0.6, 0.0, 0.7 * omega_scale, 2.1},
          {0.0, 0.5, 0.05, 0.0, 0.8}};
}

TEST(Kinematics, SampledJacobianMatchesFiniteDifferences) {
  MigrationModel m;
  m.center_offset = {-0.6, 0.1};
  const Pose start{{0.0, 0.0, 1.0}, 0.2};
  for (double scale : {1.0, 1e-6, 0.0}) {
    const auto elements = someElements(scale);
    SamplingOptions opt;
    opt.samples_per_element = 3;
    const SampledTrajectory s = sampleTrajectory(start, elements, m, opt);
    ASSERT_EQ(s.poses.size(), 1u + 3u * elements.size());
    auto f = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      SamplingOptions o = opt;
      o.jacobian = false;
      const auto t = sampleTrajectory(start, unpackElements(x), m, o);
      Eigen::VectorXd out(4 * t.poses.size());
      for (size_t i = 0; i < t.poses.size(); ++i) out.segment<4>(4 * i) = asVec(t.poses[i]);
      return out;
    };
    EXPECT_TRUE(compareMatrices(s.jacobian, numericJacobian(f, packElements(elements)), 1e-6, Tol::Relative))
        << "omega scale " << scale;
  }
}

TEST(Kinematics, SamplesAgreeWithPoseAtAndEndPose) {
  MigrationModel m;
  m.center_offset = {-0.6, 0.0};
  const Pose start{{0.0, 0.0, 1.0}, 0.0};
  const auto elements = someElements(1.0);
  SamplingOptions opt;
  opt.samples_per_element = 5;
  opt.jacobian = false;
  const auto s = sampleTrajectory(start, elements, m, opt);
  for (size_t i = 1; i < s.poses.size(); ++i) {
    const Pose p = poseAt(start, elements, m, s.time[i]);
    EXPECT_TRUE(compareMatrices(asVec(p), asVec(s.poses[i]), 1e-12)) << "sample " << i;
  }
  EXPECT_TRUE(compareMatrices(asVec(endPose(start, elements, m)), asVec(s.poses.back()), 1e-12));
  EXPECT_NEAR(s.time.back(), totalDuration(elements), 1e-12);
}

}  // namespace
}  // namespace vleader
