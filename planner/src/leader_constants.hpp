#pragma once
// The leader problem's fixed constants (thesis 4.4, 5.3), shared by its evaluation
// (leader_problem.cpp) and its exact Hessian (leader_hessian.cpp). Internal to planner/.

#include "vleader/common/constants.hpp"

namespace vleader {

constexpr double kManeuverEps = kManeuverThreshold;  // the indicator's width: the counting threshold
constexpr double kSmoothMaxK = 3.0;     // sharpness of the smooth maximum of obstacle penalties
constexpr double kSampleMargin = 0.03;  // [m] between samples a path may pass closer than at them
constexpr double kSoftMinK = 40.0;      // soft-min of distances: conservative by at most ln(K+1)/40 m
constexpr double kPenaltyCap = 4.0;     // u = (D−c)/(D−s) capped: deep inside, the constraint rules
constexpr double kSpeedEps = 1e-3;  // smoothing of the speed norm [m/s]
// Formation rows: entries farther than this beyond the safety distance leave the soft-min, which
// always holds this value too (so a row without near obstacles is a constant, inactive row).
constexpr double kFormationReach = 1.0;  // [m]

}  // namespace vleader
