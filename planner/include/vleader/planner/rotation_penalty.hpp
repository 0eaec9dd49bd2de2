#pragma once
// The rotation maneuver penalty of thesis 5.3 (figure 11).

#include "vleader/planner/planner_settings.hpp"

namespace vleader {

/// Exactly the thesis' formula: ln(|bα|+1) for |α| < α_min, else |α|/c + ln(|b α_min|+1).
/// Used for reporting; it has a kink at 0 and a jump of α_min/c at ±α_min.
double rotationPenalty(double alpha, const RotationPenaltyParams& params);

/// The optimiser's C¹ version: ½ ln(1 + (bα)²) inside (the thesis' ln(|bα|+1) without the kink at
/// 0; they differ by < 0.0015 for |bα| > 20), and beyond α_min a slope that decays from the inner
/// one to the thesis' 1/c within 0.05 rad, so α stays a smooth decision variable. Returns the
/// value, `derivative` gets dpen/dα.
double rotationPenaltySmooth(double alpha, const RotationPenaltyParams& params, double* derivative = nullptr);

/// d²pen/dα² of rotationPenaltySmooth (the leader's exact Hessian). At |α| = α_min the
/// penalty is C¹, not C²: there the outer branch's value (the one rotationPenaltySmooth takes).
double rotationPenaltySmoothSecond(double alpha, const RotationPenaltyParams& params);

/// The convex part of rotationPenaltySmooth's curvature: max(0, d²pen/dα²) — b² at α = 0, falling
/// to 0 at |bα| = 1 (the logarithm is concave beyond), 0 outside (−α_min, α_min).
double rotationPenaltyConvexCurvature(double alpha, const RotationPenaltyParams& params);

}  // namespace vleader
