// Second derivatives of the closed-form motion and the migration (thesis 4.3, 5.2.2), written from
// propagate's form x = x0 + v_t τ (cos θ0 S(φ) − sin θ0 C(φ)), y = y0 + v_t τ (sin θ0 S + cos θ0 C),
// z = z0 + v_n τ, θ = θ0 + φ, φ = ωτ (kinematics.hpp).

#include "kinematics_hessian.hpp"

#include <cmath>

#include "trajectory_chain.hpp"

namespace vleader {

// Series: S = Σ (−1)^k φ^{2k}/(2k+1)!, C = Σ (−1)^k φ^{2k+1}/(2k+2)!, differentiated twice term by
// term; below |φ| = 0.5 twelve terms leave < 1e-25. Beyond, (φS)'' = −φS and (φC)'' = cos φ give
// S'' = −S − 2S'/φ and C'' = (cos φ − 2C')/φ, whose cancellation error ε/φ³ is < 1e-14 there.
void sincSecondTerms(double phi, double& S2, double& C2) {
  if (std::abs(phi) < 0.5) {
    S2 = 0.0;
    C2 = 0.0;
    const double p2 = phi * phi;
    double fact = 6.0, pw = 1.0;  // (2k+1)! and φ^{2k−2} at k = 1
    for (int k = 1; k <= 12; ++k) {
      const double sign = (k % 2 == 0) ? 1.0 : -1.0;
      S2 += sign * (2.0 * k) * (2.0 * k - 1.0) * pw / fact;
      const double fact_c = fact * (2.0 * k + 2.0);  // (2k+2)!
      C2 += sign * (2.0 * k + 1.0) * (2.0 * k) * pw * phi / fact_c;
      pw *= p2;
      fact = fact_c * (2.0 * k + 3.0);
    }
    return;
  }
  double S, C, dS, dC;
  sincTerms(phi, S, C, dS, dC);
  S2 = -S - 2.0 * dS / phi;
  C2 = (std::cos(phi) - 2.0 * dC) / phi;
}

// F = μx x + μy y is x0, y0-linear plus L·U(θ0, φ), L = v_t τ, U = μx ux + μy uy (the chord
// direction of propagate); U_θθ = −U. With φ = ωτ the chain rule gives the entries below; z adds
// μz in (v_n, τ), yaw μθ in (ω, τ).
Eigen::Matrix<double, 8, 8> propagateHessian(const Pose& start, double vt, double vn, double omega, double tau,
                                             const double* mu) {
  (void)vn;
  double S, C, dS, dC, S2, C2;
  const double phi = omega * tau;
  sincTerms(phi, S, C, dS, dC);
  sincSecondTerms(phi, S2, C2);
  const double c0 = std::cos(start.yaw), s0 = std::sin(start.yaw);
  const double ux = c0 * S - s0 * C, uy = s0 * S + c0 * C;
  const double dux = c0 * dS - s0 * dC, duy = s0 * dS + c0 * dC;
  const double ddux = c0 * S2 - s0 * C2, dduy = s0 * S2 + c0 * C2;
  const double mx = mu[0], my = mu[1];
  const double U = mx * ux + my * uy, Ut = -mx * uy + my * ux;
  const double Up = mx * dux + my * duy, Utp = -mx * duy + my * dux, Upp = mx * ddux + my * dduy;
  enum { T0 = 3, VT = 4, VN = 5, OM = 6, TAU = 7 };
  Eigen::Matrix<double, 8, 8> H = Eigen::Matrix<double, 8, 8>::Zero();
  auto set = [&H](int a, int b, double v) {
    H(a, b) += v;
    if (a != b) H(b, a) += v;
  };
  const double L = vt * tau;
  set(T0, T0, -L * U);
  set(T0, VT, tau * Ut);
  set(T0, OM, L * tau * Utp);
  set(T0, TAU, vt * Ut + L * omega * Utp);
  set(VT, OM, tau * tau * Up);
  set(VT, TAU, U + phi * Up);
  set(OM, OM, L * tau * tau * Upp);
  set(OM, TAU, 2.0 * L * Up + L * phi * Upp);
  set(TAU, TAU, 2.0 * vt * omega * Up + L * omega * omega * Upp);
  set(VN, TAU, mu[2]);
  set(OM, TAU, mu[3]);
  return H;
}

// P'.xy = P.xy + (I − R(α)) R(θ) c: R'' = −R gives ∂θθ = −(I − R(α)) R(θ) c, ∂θα = −R'(α) R'(θ) c,
// ∂αα = R(α) R(θ) c.
Eigen::Matrix2d migrateHessian(double yaw, double alpha, const MigrationModel& model, const Eigen::Vector2d& c_xy) {
  const Eigen::Vector2d& c = model.center_offset;
  const Eigen::Matrix2d Ra = rot2(alpha), Rt = rot2(yaw);
  const Eigen::Vector2d tt = -(Eigen::Matrix2d::Identity() - Ra) * Rt * c;
  const Eigen::Vector2d ta = -drot2(alpha) * drot2(yaw) * c;
  const Eigen::Vector2d aa = Ra * Rt * c;
  Eigen::Matrix2d H;
  H << c_xy.dot(tt), c_xy.dot(ta), c_xy.dot(ta), c_xy.dot(aa);
  return H;
}

}  // namespace vleader
