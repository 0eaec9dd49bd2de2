#include "vleader/planner/kinematics.hpp"

#include "trajectory_chain.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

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

Pose migrate(const Pose& pose, double alpha, const MigrationModel& model) {
  const Eigen::Vector2d w = rot2(pose.yaw) * model.center_offset;
  Pose out = pose;
  out.position.head<2>() += w - rot2(alpha) * w;
  out.yaw = pose.yaw + alpha;
  return out;
}

namespace {

// Migration at element j's start (thesis 5.2.2) in the state Jacobian Js (4 × n, column-major):
// the position rows gain dP/dθ · (yaw row) over the columns the state depends on (elements
// 0..j−1), α_j enters position and yaw. Then Jpost(j) is Js's first 5j + 1 columns.
void migrateJacobian(const Pose& state, double alpha, int j, const MigrationModel& migration, double* Js) {
  const int before = kElementVars * j;  // columns the state depends on before element j
  const Eigen::Vector2d c = migration.center_offset;
  const Eigen::Vector2d dP_dtheta = (Eigen::Matrix2d::Identity() - rot2(alpha)) * drot2(state.yaw) * c;
  const Eigen::Vector2d dP_dalpha = -drot2(alpha) * rot2(state.yaw) * c;
  for (int k = 0; k < before; ++k) {
    Js[4 * k] += dP_dtheta.x() * Js[4 * k + 3];
    Js[4 * k + 1] += dP_dtheta.y() * Js[4 * k + 3];
  }
  Js[4 * (before + kAlpha)] += dP_dalpha.x();
  Js[4 * (before + kAlpha) + 1] += dP_dalpha.y();
  Js[4 * (before + kAlpha) + 3] += 1.0;
}

// The state Jacobian at element j's end from propagate's Jacobian there (jp, 4 × 8 column-major:
// J(r, i) = jp[4i + r]): Js = J4 · Jpost(j) on Jpost's columns, propagate's own columns in element
// j's (v_t, v_n, ω, Δt) columns (thesis 4.3; the end is fraction 1 of the element).
void endJacobian(const double* jp, const double* P, int j, double* Js) {
  const int before = kElementVars * j;
  for (int q = 0; q <= before; ++q)
    for (int r = 0; r < 4; ++r)
      Js[4 * q + r] =
          jp[r] * P[4 * q] + jp[4 + r] * P[4 * q + 1] + jp[8 + r] * P[4 * q + 2] + jp[12 + r] * P[4 * q + 3];
  for (int r = 0; r < 4; ++r) {
    Js[4 * (before + kVt) + r] = jp[16 + r];
    Js[4 * (before + kVn) + r] = jp[20 + r];
    Js[4 * (before + kOmega) + r] = jp[24 + r];
    Js[4 * (before + kDt) + r] = jp[28 + r];
  }
}

// Sizes the chain's buffers for E elements (resize, so a reused chain allocates once).
void prepareChain(int E, const ChainOptions& opt, TrajectoryChain& chain) {
  const int K = opt.samples_per_element;
  const int S = E * K + (opt.include_start ? 1 : 0);
  chain.samples_per_element = K;
  chain.include_start = opt.include_start;
  chain.poses.resize(S);
  chain.alpha_sum.resize(S);
  chain.post_poses.resize(E);
  chain.migrates.resize(E);
  if (!opt.jacobian) return;
  chain.jp.resize(32 * static_cast<size_t>(S));
  chain.jac_post.resize(postOffset(E));
  chain.jac_state.assign(4 * static_cast<size_t>(kElementVars) * E, 0.0);
}

}  // namespace

// Forward mode along the elements: migration at each element's start (thesis 5.2.2), then the
// samples of the closed-form motion (thesis 4.3), the element's end starting the next element.
void sampleChain(const Pose& start, const std::vector<ControlElement>& elements, const MigrationModel& migration,
                 const ChainOptions& opt, TrajectoryChain& chain) {
  const int E = static_cast<int>(elements.size()), K = opt.samples_per_element;
  prepareChain(E, opt, chain);
  double* Js = chain.jac_state.data();  // 4 × n column-major; columns past the current element stay 0
  Pose state = start;
  double alpha_sum = 0.0;
  Eigen::Matrix<double, 4, 8> Jp;
  int s = 0;
  for (int j = 0; j < E; ++j) {
    const ControlElement& e = elements[j];
    if (opt.migrations) {
      if (opt.jacobian) migrateJacobian(state, e.alpha, j, migration, Js);
      state = migrate(state, e.alpha, migration);
      alpha_sum += e.alpha;
    }
    if (opt.jacobian) std::copy(Js, Js + 4 * (kElementVars * j + 1), chain.jac_post.data() + postOffset(j));
    chain.post_poses[j] = state;
    chain.migrates[j] = opt.migrations && e.alpha != 0.0;
    if (j == 0 && opt.include_start) {  // the start pose (after a first-element migration): J4 = I
      chain.poses[0] = state;
      chain.alpha_sum[0] = alpha_sum;
      if (opt.jacobian) {
        Jp.setZero();
        Jp.leftCols<4>().setIdentity();
        std::copy(Jp.data(), Jp.data() + 32, chain.jp.data());
      }
      ++s;
    }
    for (int k = 1; k <= K; ++k, ++s) {
      const double tau = e.dt * (static_cast<double>(k) / K);
      if (opt.jacobian) {
        chain.poses[s] = propagate(state, e.vt, e.vn, e.omega, tau, Jp);
        std::copy(Jp.data(), Jp.data() + 32, chain.jp.data() + 32 * s);
      } else {
        chain.poses[s] = propagate(state, e.vt, e.vn, e.omega, tau);
      }
      chain.alpha_sum[s] = alpha_sum;
    }
    // The element's end is its last sample (fraction 1); its Jacobian starts the next element.
    if (K > 0) {
      state = chain.poses[s - 1];
      if (opt.jacobian) endJacobian(chain.jpOf(s - 1), chain.postOf(j), j, Js);
    } else if (opt.jacobian) {
      state = propagate(state, e.vt, e.vn, e.omega, e.dt, Jp);
      endJacobian(Jp.data(), chain.postOf(j), j, Js);
    } else {
      state = propagate(state, e.vt, e.vn, e.omega, e.dt);
    }
  }
}

// The chain's factors multiplied out per sample: J4(s) · Jpost(j) on Jpost's columns (the same
// sums as the chain's own step), plus the sample's own columns.
SampledTrajectory sampleTrajectory(const Pose& start, const std::vector<ControlElement>& elements,
                                   const MigrationModel& migration, const SamplingOptions& opt) {
  TrajectoryChain chain;
  sampleChain(start, elements, migration,
              {opt.samples_per_element, opt.include_start, opt.migrations, opt.jacobian}, chain);
  const int E = static_cast<int>(elements.size()), S = static_cast<int>(chain.poses.size());
  SampledTrajectory out;
  out.poses = std::move(chain.poses);  // the expansion below needs only jp and jac_post
  out.alpha_sum = std::move(chain.alpha_sum);
  out.element.resize(S);
  out.time.resize(S);
  out.has_jacobian = opt.jacobian;
  if (opt.jacobian) out.jacobian.setZero(4 * S, kElementVars * E);
  std::vector<double> t0(E, 0.0);  // each element's start time
  for (int j = 1; j < E; ++j) t0[j] = t0[j - 1] + elements[j - 1].dt;
  for (int s = 0; s < S; ++s) {
    const int j = chain.elementOf(s);
    const bool start_sample = opt.include_start && s == 0;
    const double frac = start_sample ? 0.0 : chain.fractionOf(s);
    out.element[s] = j;
    out.time[s] = start_sample ? 0.0 : t0[j] + elements[j].dt * frac;
    if (!opt.jacobian) continue;
    auto block = out.jacobian.middleRows(4 * s, 4);
    const double* P = chain.postOf(j);
    if (start_sample) {
      for (int r = 0; r < 4; ++r) block(r, kAlpha) = P[r];
      continue;
    }
    const double* jp = chain.jpOf(s);
    for (int q = 0; q <= kElementVars * j; ++q)
      for (int r = 0; r < 4; ++r)
        block(r, q) = jp[r] * P[4 * q] + jp[4 + r] * P[4 * q + 1] + jp[8 + r] * P[4 * q + 2] + jp[12 + r] * P[4 * q + 3];
    for (int r = 0; r < 4; ++r) {
      block(r, kElementVars * j + kVt) += jp[16 + r];
      block(r, kElementVars * j + kVn) += jp[20 + r];
      block(r, kElementVars * j + kOmega) += jp[24 + r];
      block(r, kElementVars * j + kDt) += jp[28 + r] * frac;
    }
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
