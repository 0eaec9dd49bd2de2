#pragma once
// The constants more than one module means the same by: one definition each.

namespace vleader {

inline constexpr double kPi = 3.14159265358979323846;

/// A bound at or beyond this magnitude is no bound (Ipopt's nlp_lower/upper_bound_inf convention,
/// which every NLP backend follows); kNoBound is the value written for an absent bound.
inline constexpr double kBoundInfinity = 1e19;
inline constexpr double kNoBound = 2e19;

/// [rad] an element with |α| above this is a rotation maneuver (counted, drawn, migrated); at or
/// below it the migration is negligible (docs/outputs.md).
inline constexpr double kManeuverThreshold = 0.05;

}  // namespace vleader
