#include "vleader/planner/rotation_penalty.hpp"

#include <algorithm>
#include <cmath>

namespace vleader {

double rotationPenalty(double alpha, const RotationPenaltyParams& p) {
  const double a = std::abs(alpha);
  if (a < p.alpha_min) return std::log(std::abs(p.b * alpha) + 1.0);
  return a / p.c + std::log(std::abs(p.b * p.alpha_min) + 1.0);
}

double rotationPenaltySmooth(double alpha, const RotationPenaltyParams& p, double* derivative) {
  const double a = std::abs(alpha), sgn = alpha < 0 ? -1.0 : 1.0;
  const double b2 = p.b * p.b;
  if (a < p.alpha_min) {
    if (derivative) *derivative = b2 * alpha / (1.0 + b2 * alpha * alpha);
    return 0.5 * std::log1p(b2 * alpha * alpha);
  }
  constexpr double kDecay = 0.05;  // [rad]
  const double s0 = b2 * p.alpha_min / (1.0 + b2 * p.alpha_min * p.alpha_min);
  const double u = a - p.alpha_min;
  const double e = std::exp(-u / kDecay);
  if (derivative) *derivative = sgn * (1.0 / p.c + (s0 - 1.0 / p.c) * e);
  return 0.5 * std::log1p(b2 * p.alpha_min * p.alpha_min) + u / p.c + (s0 - 1.0 / p.c) * kDecay * (1.0 - e);
}

// Inside: b²(1 − b²α²)/(1 + b²α²)²; outside, the slope's decay: −(s0 − 1/c) e^{−u/0.05}/0.05.
double rotationPenaltySmoothSecond(double alpha, const RotationPenaltyParams& p) {
  const double a = std::abs(alpha), b2 = p.b * p.b;
  if (a < p.alpha_min) {
    const double u = b2 * alpha * alpha;
    return b2 * (1.0 - u) / ((1.0 + u) * (1.0 + u));
  }
  constexpr double kDecay = 0.05;  // [rad], rotationPenaltySmooth's
  const double s0 = b2 * p.alpha_min / (1.0 + b2 * p.alpha_min * p.alpha_min);
  return -(s0 - 1.0 / p.c) * std::exp(-(a - p.alpha_min) / kDecay) / kDecay;
}

double rotationPenaltyConvexCurvature(double alpha, const RotationPenaltyParams& p) {
  if (std::abs(alpha) >= p.alpha_min) return 0.0;
  const double b2 = p.b * p.b, u = b2 * alpha * alpha;
  return std::max(0.0, b2 * (1.0 - u) / ((1.0 + u) * (1.0 + u)));
}

}  // namespace vleader
