#pragma once
// Generated scenarios of any size (bench_scaling and the long-flight test): a formation on a grid
// behind the leader, a hall of pillars around a clear straight route, a flight of any length.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

namespace vleader::test {

constexpr double kSpacing = 0.8;       // [m] between neighbouring followers (p and q)
constexpr double kPillarPitch = 2.5;   // [m] between pillar centres
constexpr double kCorridorMargin = 3;  // [m] from the formation's side to the nearest pillar centre

// Followers on a grid behind the leader: ceil(√n) abreast, rows kSpacing apart.
inline std::string formationYaml(int followers, double* half_width) {
  const int abreast = static_cast<int>(std::ceil(std::sqrt(followers)));
  std::ostringstream y;
  y << "formation:\n  safety_radius: 0.3\n  followers:\n";
  for (int i = 0; i < followers; ++i) {
    const int row = i / abreast, col = i % abreast;
    const double q = (col - 0.5 * (abreast - 1)) * kSpacing;
    y << "    - {p: " << kSpacing * (row + 1) << ", q: " << q << ", r: 0}\n";
  }
  *half_width = 0.5 * (abreast - 1) * kSpacing;
  return y.str();
}

// `count` pillars (0.4 × 0.4 × 3 m) on a square grid centred on the path's middle, the cells
// nearest the path first, none within the corridor: a building of many small obstacles around a
// clear route, so the count tests the distance field and not the route.
inline std::string pillarsYaml(int count, double length, double corridor) {
  std::ostringstream y;
  y << "map:\n  obstacles:\n";
  int placed = 0;
  for (int ring = 0; placed < count; ++ring) {
    for (int i = -ring; i <= ring && placed < count; ++i)
      for (int j = -ring; j <= ring && placed < count; ++j) {
        if (std::max(std::abs(i), std::abs(j)) != ring) continue;  // this ring's cells only
        const double x = 0.5 * length + i * kPillarPitch, yy = (j + 0.5) * kPillarPitch;
        if (std::abs(yy) < corridor && x > -corridor && x < length + corridor) continue;
        y << "    - {type: box, center: [" << x << ", " << yy << ", 1.5], size: [0.4, 0.4, 3.0]}\n";
        ++placed;
      }
  }
  return y.str();
}

// A straight flight of `length` metres along +x at 1.5 m, with the shipped scenarios' robot,
// limits and planner settings; the leader's elements are at most 5 s long so its vector stays
// short on long flights.
inline std::string generatedScenario(int followers, int pillars, double length) {
  double half = 0.0;
  const std::string formation = formationYaml(followers, &half);
  std::ostringstream y;
  y << "name: scaling_" << followers << "_" << pillars << "_" << length << "\n";
  if (pillars > 0) y << pillarsYaml(pillars, length, half + kCorridorMargin);
  y << "start: {position: [0, 0, 1.5], yaw: 0}\n"
    << "goal: {position: [" << length << ", 0, 1.5], tolerance: 0.3}\n"
    << formation << "robot_radius: 0.15\nsafety_distance: 0.2\nmin_separation: 0.3\n"
    << "limits: {vt_min: 0.0, vt_max: 1.0, vn_max: 0.5, omega_max: 1.0, accel_max: 1.0, omega_accel_max: 2.0}\n"
    << "planner: {horizon_fixed: 6, horizon_variable: " << std::ceil(length / 0.8 / 5.0) + 1
    << ", dt: 0.25, dt_max: 5.0}\n"
    << "initial: {type: waypoints, waypoints: [[" << length << ", 0, 1.5]], speed: 0.8}\n"
    << "simulation: {max_time: " << 2 * length + 60 << ", seed: 1}\n";
  return y.str();
}

}  // namespace vleader::test
