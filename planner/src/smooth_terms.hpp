#pragma once
// The smooth mathematics the leader's problem (thesis 4.4, 5.3) and the followers' (thesis 4.5)
// share, one implementation each with its derivative (internal to planner/;
// tests/unit/planner/smooth_terms_test.cpp checks them against finite differences). Each keeps
// the arithmetic, operation for operation, of the code it replaced: results stay bit for bit.

#include <algorithm>
#include <cmath>
#include <limits>

namespace vleader {

/// The smoothing of |ω| in both curvature terms [rad/s]: quadratic below ~0.1 rad/s, so ω = 0
/// is no stiff kink.
constexpr double kOmegaSmoothing = 0.1;

/// |v| smoothed, √(v² + ε²) − ε: quadratic below ~ε, so v = 0 is no stiff kink for a gradient
/// method (the curvature term Σ|ω_j|Δt_j, thesis 4.4 and 4.5). *d = d/dv.
inline double smoothAbs(double v, double eps, double* d) {
  const double r = std::sqrt(v * v + eps * eps);
  if (d) *d = v / r;
  return r - eps;
}

/// The smooth maximum of penalties p_i (thesis 4.4; the followers count the other robots too,
/// thesis 4.5): M = (1/k) ln(1 + Σ (e^{k p_i} − 1)), 0 when every penalty is 0, → max p_i as k
/// grows. dM/dx = Σ e^{k p_i} dp_i/dx / (1 + Σ): add() returns each point's e^{k p_i} dp_i/dc,
/// the caller chains it with dc/dx, sums, and scales the sum by gradientScale() once the Σ of
/// every point is known.
class SmoothMax {
 public:
  explicit SmoothMax(double k) : k_(k) {}
  /// One point's penalty p and dp/dc: returns e^{k p} dp/dc (0 when p ≤ 0: it adds nothing).
  double add(double penalty, double derivative) {
    if (penalty <= 0.0) return 0.0;
    const double ek = std::exp(k_ * penalty);
    sum_ += ek - 1.0;
    return ek * derivative;
  }
  double value() const { return std::log1p(sum_) / k_; }
  /// w / (1 + Σ): the weight w of the term times the factor of every point's add().
  double gradientScale(double w) const { return w / (1.0 + sum_); }

 private:
  double k_;
  double sum_ = 0.0;
};

/// The soft minimum of distances d_i and a cap (thesis 4.4's clearance rows, one smooth row for
/// several samples or obstacles): S = m − (1/k) ln(e^{−k(cap − m)} + Σ e^{−k(d_i − m)}),
/// m = min(cap, d_i), shifted by m so no exponential overflows. S ≤ min(cap, d_i): conservative
/// by at most ln(n + 1)/k. dS/dd_i = e^{−k(d_i − m)} / Σ (weight / sum). cap = +∞: no cap (its
/// exponential is 0).
struct SoftMin {
  double k, dmin, sum;
  double value() const { return dmin - std::log(sum) / k; }
};

/// `distance(i)` of the n entries; `store(i, w)` receives e^{−k(d_i − m)} (S's derivative in d_i
/// times sum).
template <typename Distance, typename Store>
SoftMin softMin(double k, double cap, int n, Distance&& distance, Store&& store) {
  double dmin = cap;
  for (int i = 0; i < n; ++i) dmin = std::min(dmin, distance(i));
  // No cap (+∞) adds e^{−∞} = 0: one exponential less per obstacle row.
  const double capped = -k * (cap - dmin);
  double sum = capped == -std::numeric_limits<double>::infinity() ? 0.0 : std::exp(capped);
  for (int i = 0; i < n; ++i) {
    const double w = std::exp(-k * (distance(i) - dmin));
    store(i, w);
    sum += w;
  }
  return {k, dmin, sum};
}

/// Sign of an acceleration row's side: side 0 bounds the decrease, side 1 the increase.
inline double accelerationSign(int side) { return side == 0 ? -1.0 : 1.0; }

/// One acceleration row between consecutive elements (thesis 4.4; the followers', thesis 4.5,
/// have no relaxation): a control's change Δ within what its limit a allows over τ, relaxed by
/// V·s(α) across a maneuver's hover: g = a τ + V s ∓ Δ ≥ 0. Its derivatives: ∓1 in the control,
/// a in τ, V in s.
inline double accelerationRow(double accel, double tau, double relax, double indicator, int side, double delta) {
  return accel * tau + relax * indicator + accelerationSign(side) * delta;
}

}  // namespace vleader
