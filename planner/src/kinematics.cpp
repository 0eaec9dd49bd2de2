#include "vleader/planner/kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace vleader {

Eigen::VectorXd packElements(const std::vector<ControlElement>& elements) {
  Eigen::VectorXd x(kElementVars * static_cast<int>(elements.size()));
  for (size_t j = 0; j < elements.size(); ++j) {
    const auto& e = elements[j];
    x.segment<5>(5 * j) << e.alpha, e.vt, e.vn, e.omega, e.dt;
  }
  return x;
}

std::vector<ControlElement> unpackElements(const Eigen::VectorXd& x) {
  std::vector<ControlElement> out(x.size() / kElementVars);
  for (size_t j = 0; j < out.size(); ++j)
    out[j] = {x[5 * j + kAlpha], x[5 * j + kVt], x[5 * j + kVn], x[5 * j + kOmega], x[5 * j + kDt]};
  return out;
}

double totalDuration(const std::vector<ControlElement>& elements) {
  double t = 0.0;
  for (const auto& e : elements) t += e.dt;
  return t;
}

void sincTerms(double phi, double& S, double& C, double& dS, double& dC) {
  // Below 1e-3 the series' truncation error (~φ^6/5040) is far under double precision,
  // while the closed forms lose digits to cancellation.
  if (std::abs(phi) < 1e-3) {
    const double p2 = phi * phi;
    S = 1.0 - p2 / 6.0 + p2 * p2 / 120.0;
    dS = -phi / 3.0 + phi * p2 / 30.0;
    C = phi / 2.0 - phi * p2 / 24.0 + phi * p2 * p2 / 720.0;
    dC = 0.5 - p2 / 8.0 + p2 * p2 / 144.0;
    return;
  }
  const double s = std::sin(phi), c = std::cos(phi);
  S = s / phi;
  C = (1.0 - c) / phi;
  dS = (phi * c - s) / (phi * phi);
  dC = (phi * s - (1.0 - c)) / (phi * phi);
}

Pose propagate(const Pose& start, double vt, double vn, double omega, double tau) {
  double S, C, dS, dC;
  sincTerms(omega * tau, S, C, dS, dC);
  const double c0 = std::cos(start.yaw), s0 = std::sin(start.yaw);
  const double L = vt * tau;
  Pose p;
  p.position.x() = start.position.x() + L * (c0 * S - s0 * C);
  p.position.y() = start.position.y() + L * (s0 * S + c0 * C);
  p.position.z() = start.position.z() + vn * tau;
  p.yaw = start.yaw + omega * tau;
  return p;
}

Pose propagate(const Pose& start, double vt, double vn, double omega, double tau,
               Eigen::Matrix<double, 4, 8>& J) {
  double S, C, dS, dC;
  const double phi = omega * tau;
  sincTerms(phi, S, C, dS, dC);
  const double c0 = std::cos(start.yaw), s0 = std::sin(start.yaw);
  const double L = vt * tau;
  const double ux = c0 * S - s0 * C, uy = s0 * S + c0 * C;        // chord direction / |L|
  const double dux = c0 * dS - s0 * dC, duy = s0 * dS + c0 * dC;  // d u / d φ
  Pose p;
  p.position.x() = start.position.x() + L * ux;
  p.position.y() = start.position.y() + L * uy;
  p.position.z() = start.position.z() + vn * tau;
  p.yaw = start.yaw + omega * tau;

  J.setZero();
  J(0, 0) = 1.0;
  J(1, 1) = 1.0;
  J(2, 2) = 1.0;
  J(3, 3) = 1.0;
  // d u / d θ0 rotates u by 90°: (−uy, ux).
  J(0, 3) = -L * uy;
  J(1, 3) = L * ux;
  J(0, 4) = tau * ux;
  J(1, 4) = tau * uy;
  J(2, 5) = tau;
  J(0, 6) = L * dux * tau;
  J(1, 6) = L * duy * tau;
  J(3, 6) = tau;
  J(0, 7) = vt * ux + L * dux * omega;
  J(1, 7) = vt * uy + L * duy * omega;
  J(2, 7) = vn;
  J(3, 7) = omega;
  return p;
}

namespace {

Eigen::Matrix2d rot(double a) {
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r;
}
Eigen::Matrix2d drot(double a) {
  Eigen::Matrix2d r;
  r << -std::sin(a), -std::cos(a), std::cos(a), -std::sin(a);
  return r;
}

}  // namespace

Pose migrate(const Pose& pose, double alpha, const MigrationModel& model) {
  const Eigen::Vector2d w = rot(pose.yaw) * model.center_offset;
  Pose out = pose;
  out.position.head<2>() += w - rot(alpha) * w;
  out.yaw = pose.yaw + alpha;
  return out;
}

namespace {

// Migration at element j's start (thesis 5.2.2), with the state Jacobian's chain: the position
// rows gain dP/dθ · (yaw row); α_j enters position and yaw.
void migrateWithJacobian(Pose& state, double alpha, int j, const MigrationModel& migration,
                         Eigen::MatrixXd* Jstate) {
  if (Jstate) {
    const Eigen::Vector2d c = migration.center_offset;
    const Eigen::Vector2d dP_dtheta = (Eigen::Matrix2d::Identity() - rot(alpha)) * drot(state.yaw) * c;
    const Eigen::Vector2d dP_dalpha = -drot(alpha) * rot(state.yaw) * c;
    Jstate->row(0) += dP_dtheta.x() * Jstate->row(3);
    Jstate->row(1) += dP_dtheta.y() * Jstate->row(3);
    (*Jstate)(0, kElementVars * j + kAlpha) += dP_dalpha.x();
    (*Jstate)(1, kElementVars * j + kAlpha) += dP_dalpha.y();
    (*Jstate)(3, kElementVars * j + kAlpha) += 1.0;
  }
  state = migrate(state, alpha, migration);
}

// d pose / d x of a pose propagated by τ = frac · Δt_j within element j: propagate's Jacobian Jp
// chained with the element start's state Jacobian, plus element j's own columns.
template <typename Block>
void chainPropagation(const Eigen::Matrix<double, 4, 8>& Jp, const Eigen::MatrixXd& Jstate, int j, double frac,
                      Block&& block) {
  block = Jp.leftCols<4>() * Jstate;
  block.col(kElementVars * j + kVt) += Jp.col(4);
  block.col(kElementVars * j + kVn) += Jp.col(5);
  block.col(kElementVars * j + kOmega) += Jp.col(6);
  block.col(kElementVars * j + kDt) += Jp.col(7) * frac;
}

}  // namespace

SampledTrajectory sampleTrajectory(const Pose& start, const std::vector<ControlElement>& elements,
                                   const MigrationModel& migration, const SamplingOptions& opt) {
  const int E = static_cast<int>(elements.size());
  const int K = opt.samples_per_element;
  const int S = E * K + (opt.include_start ? 1 : 0);
  SampledTrajectory out;
  out.poses.reserve(S);
  out.element.reserve(S);
  out.time.reserve(S);
  out.alpha_sum.reserve(S);
  out.has_jacobian = opt.jacobian;
  if (opt.jacobian) out.jacobian.setZero(4 * S, kElementVars * E);

  // State and its Jacobian (4 × 5E) with respect to all variables.
  Pose state = start;
  Eigen::MatrixXd Jstate;
  if (opt.jacobian) Jstate.setZero(4, kElementVars * E);
  double t0 = 0.0, alpha_sum = 0.0;
  int row = 0;
  Eigen::Matrix<double, 4, 8> Jp;
  auto push = [&](const Pose& p, int j, double t) {
    out.poses.push_back(p);
    out.element.push_back(j);
    out.time.push_back(t);
    out.alpha_sum.push_back(alpha_sum);
    row += 4;
  };

  for (int j = 0; j < E; ++j) {
    const ControlElement& e = elements[j];
    if (opt.migrations) {
      migrateWithJacobian(state, e.alpha, j, migration, opt.jacobian ? &Jstate : nullptr);
      alpha_sum += e.alpha;
    }
    if (j == 0 && opt.include_start) {
      if (opt.jacobian) out.jacobian.middleRows(row, 4) = Jstate;
      push(state, 0, 0.0);
    }
    for (int k = 1; k <= K; ++k) {
      const double frac = static_cast<double>(k) / K;
      const double tau = e.dt * frac;
      Pose p;
      if (opt.jacobian) {
        p = propagate(state, e.vt, e.vn, e.omega, tau, Jp);
        chainPropagation(Jp, Jstate, j, frac, out.jacobian.middleRows(row, 4));
      } else {
        p = propagate(state, e.vt, e.vn, e.omega, tau);
      }
      push(p, j, t0 + tau);
    }
    // The element's end is its last sample (k = K, frac = 1).
    if (K > 0) {
      state = out.poses.back();
      if (opt.jacobian) Jstate = out.jacobian.middleRows(row - 4, 4);
    } else if (opt.jacobian) {
      const Pose p = propagate(state, e.vt, e.vn, e.omega, e.dt, Jp);
      Eigen::MatrixXd Jn(4, kElementVars * E);
      chainPropagation(Jp, Jstate, j, 1.0, Jn);
      Jstate = Jn;
      state = p;
    } else {
      state = propagate(state, e.vt, e.vn, e.omega, e.dt);
    }
    t0 += e.dt;
  }
  return out;
}

Pose poseAt(const Pose& start, const std::vector<ControlElement>& elements, const MigrationModel& migration,
            double t, bool migrations) {
  Pose state = start;
  double t0 = 0.0;
  for (size_t j = 0; j < elements.size(); ++j) {
    const auto& e = elements[j];
    if (migrations) state = migrate(state, e.alpha, migration);
    if (t <= t0 + e.dt || j + 1 == elements.size()) {
      const double tau = std::clamp(t - t0, 0.0, e.dt);
      return propagate(state, e.vt, e.vn, e.omega, tau);
    }
    state = propagate(state, e.vt, e.vn, e.omega, e.dt);
    t0 += e.dt;
  }
  return state;
}

Pose endPose(const Pose& start, const std::vector<ControlElement>& elements, const MigrationModel& migration,
             bool migrations) {
  Pose state = start;
  for (const auto& e : elements) {
    if (migrations) state = migrate(state, e.alpha, migration);
    state = propagate(state, e.vt, e.vn, e.omega, e.dt);
  }
  return state;
}

}  // namespace vleader
