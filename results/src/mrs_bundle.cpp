#include "vleader/results/mrs_bundle.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>

#include "number_text.hpp"
#include "vleader/common/atomic_file.hpp"
#include "vleader/common/input_error.hpp"
#include "vleader/results/robot_name.hpp"

namespace vleader {

using namespace results_detail;

namespace {

namespace fs = std::filesystem;

// The files round each heading to 4 decimals, which may add up to 1e-4 rad to a step between two
// samples: the limit keeps that much in hand, so the written file itself never turns too fast.
constexpr double kHeadingRounding = 1e-4;

// Each heading moves from the previous (limited) one toward its target by at most `max_step` the
// shorter way round: the UAV turns at the profile's rate and catches up when the flight lets it.
void limitHeadings(std::vector<MrsTrajectoryPoint>& points, double max_step, MrsBundle& b) {
  if (points.empty()) return;
  double h = points[0].heading;
  for (std::size_t k = 1; k < points.size(); ++k) {
    const double want = std::remainder(points[k].heading - h, 2 * M_PI);
    const double step = std::clamp(want, -max_step, max_step);
    if (std::abs(want - step) > 1e-12) {
      ++b.limited_headings;
      b.max_heading_lag = std::max(b.max_heading_lag, std::abs(want - step));
    }
    h = std::remainder(h + step, 2 * M_PI);
    points[k].heading = h;
  }
}

// Speeds and accelerations of the sampled points (what the UAV is asked to fly), by finite
// differences over dt, each against its limit; the worst ratio over all UAVs is kept.
void checkProfile(const MrsUav& u, double dt, const MrsProfile& p, MrsWorstSample& worst) {
  const auto consider = [&](std::size_t k, const char* quantity, double value, double limit) {
    if (worst.uav.empty() || value / limit > worst.value / worst.limit)
      worst = {u.name, double(k) * dt, quantity, value, limit};
  };
  Eigen::Vector3d v_prev = Eigen::Vector3d::Zero();
  for (std::size_t k = 1; k < u.points.size(); ++k) {
    const Eigen::Vector3d v = (u.points[k].position - u.points[k - 1].position) / dt;
    consider(k, "horizontal speed", v.head<2>().norm(), p.horizontal_speed);
    consider(k, "vertical speed", std::abs(v.z()), p.vertical_speed);
    if (k >= 2) {
      const Eigen::Vector3d a = (v - v_prev) / dt;
      consider(k, "horizontal acceleration", a.head<2>().norm(), p.horizontal_acceleration);
      consider(k, "vertical acceleration", std::abs(a.z()), p.vertical_acceleration);
    }
    v_prev = v;
  }
}

std::string num(double v, const char* format = "%.4f") {
  std::ostringstream s;
  putFixed(s, v, format);
  return s.str();
}

std::string spawnCsv(const MrsBundle& b) {
  std::ostringstream s;
  s << "id,x,y,z,heading\n";
  for (std::size_t i = 0; i < b.uavs.size(); ++i) {
    const MrsTrajectoryPoint& first = b.uavs[i].points.front();
    s << i + 1 << ',' << num(first.position.x()) << ',' << num(first.position.y()) << ",0," << num(first.heading)
      << '\n';
  }
  return s.str();
}

std::string quoted(const std::string& text) {
  std::string q = "\"";
  for (char c : text) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

std::string mappingYaml(const MrsBundle& b, const std::string& source) {
  std::ostringstream s;
  s << "# Which follower of the formation each UAV flies; the virtual leader has no UAV.\n";
  s << "source: " << quoted(source) << "\nprofile: " << b.profile.name << "\ndt: " << num(b.dt, "%g") << "\nuavs:\n";
  for (const auto& u : b.uavs) s << "  " << u.name << ": " << u.robot << "\n";
  return s.str();
}

std::string loaderYaml(const MrsBundle& b) {
  std::ostringstream s;
  s << "# For the MRS trajectory loader (mrs_uav_trajectory_loader): load.launch config:=<this file>.\n";
  s << "# frame_id: the frame every UAV shares (README.md); filenames relative to this directory.\n";
  s << "trajectory:\n  frame_id: \"\"\n  dt: " << num(b.dt, "%g") << "\n  delay: 0.0\n  loop: false\n";
  s << "  use_heading: true\n  fly_now: false\n  offset: [0.0, 0.0, 0.0, 0.0]\n  dynamic_uav_name: false\n  uavs:\n";
  for (const auto& u : b.uavs) s << "    " << u.name << ":\n      filename: \"" << u.name << ".txt\"\n";
  return s.str();
}

std::string mrsBundleReadme(const MrsBundle& b, const std::string& source) {
  std::ostringstream s;
  const MrsProfile& p = b.profile;
  s << "# MRS UAV system bundle of a vleader flight\n\n";
  s << "Written by `vleader export mrs` from `" << source << "`: " << b.uavs.size()
    << " UAVs, one point every " << num(b.dt, "%g") << " s, constraint profile `" << p.name << "`.\n\n";
  s << "| file | content |\n|---|---|\n";
  s << "| `uavN.txt` | `x,y,z,heading` per line, no header: the trajectory loader's format |\n";
  s << "| `spawn.csv` | `id,x,y,z,heading`: UAV N on the ground (z = 0) under its first point |\n";
  s << "| `mapping.yaml` | which follower of the formation (`fK`) each UAV (`uavN`) flies |\n";
  s << "| `trajectories.yaml` | a config for mrs_uav_trajectory_loader naming the files above |\n\n";
  s << "**Frame.** All files share one world frame, vleader's map frame: x east, y north, z up (ENU),\n"
       "metres and radians, heading about +z from +x. Every UAV must fly in a frame with that one origin\n"
       "(in simulation the Gazebo world; on real UAVs a common origin such as MRS's world origin, the same\n"
       "for all) — not each UAV's own take-off origin. Set `frame_id` in trajectories.yaml accordingly.\n\n";
  s << "**The virtual leader is left out**: it is no vehicle, and at a rotation maneuver it jumps to the\n"
       "other side of the formation, which no UAV could follow.\n\n";
  s << "**Profile `" << p.name << "`** (mrs_uav_managers' constraint profile): horizontal " << num(p.horizontal_speed, "%g")
    << " m/s and " << num(p.horizontal_acceleration, "%g") << " m/s², vertical " << num(p.vertical_speed, "%g")
    << " m/s and " << num(p.vertical_acceleration, "%g") << " m/s², heading " << num(p.heading_rate, "%g")
    << " rad/s. The headings are rate-limited to it (" << b.limited_headings << " samples, by at most "
    << num(b.max_heading_lag) << " rad). Speeds and accelerations of the points are only checked: the worst sample is "
    << b.worst.uav << " at t = " << num(b.worst.t, "%.1f") << " s, " << b.worst.quantity << " " << num(b.worst.value, "%.3f")
    << " of " << num(b.worst.limit, "%g") << (b.withinProfile() ? " (within the profile)" : " (BEYOND the profile)")
    << ".\n\n";
  s << "## How to fly it\n\n";
  s << "1. Spawn UAV N at row N of `spawn.csv` (simulation: the MRS Gazebo spawner's position file).\n";
  s << "2. Take off all UAVs and select the profile on each: `rosservice call /uavN/constraint_manager/set_constraints "
    << p.name << "`.\n";
  s << "3. Load the trajectories: `roslaunch trajectory_loader load.launch config:=$PWD/trajectories.yaml`.\n";
  s << "4. Fly to the first points: `roslaunch trajectory_loader goto_start.launch config:=$PWD/trajectories.yaml`\n"
       "   (the spawn points lie right under them, so no UAV crosses another's way there).\n";
  s << "5. Start all at once: `roslaunch trajectory_loader start_tracking.launch config:=$PWD/trajectories.yaml`;\n"
       "   the files share their time base, so the formation flies as in vleader.\n";
  return s.str();
}

}  // namespace

MrsProfile mrsProfile(const std::string& name) {
  // mrs_uav_managers' public constraint profiles (horizontal, vertical, heading).
  if (name == "slow") return {"slow", 1.0, 1.0, 1.0, 1.0, 0.5};
  if (name == "medium") return {"medium", 4.0, 2.0, 2.0, 1.0, 1.0};
  throw std::invalid_argument("unknown MRS constraint profile '" + name + "' (slow, medium)");
}

MrsBundle readMrsBundle(const std::string& result_dir, const MrsProfile& profile, double dt) {
  const std::string file = (fs::path(result_dir) / "trajectory.csv").string();
  const std::vector<TrajectoryRow> rows = readTrajectoryCsv(file);
  std::vector<std::string> followers;
  for (const auto& r : rows)
    if (isFollowerName(r.robot) && std::find(followers.begin(), followers.end(), r.robot) == followers.end())
      followers.push_back(r.robot);
  if (followers.empty()) {
    InputLocation where;
    where.file = file;
    throw InputError(where, "no follower rows: an MRS bundle needs a `vleader run` result (a plan has the leader only)");
  }
  std::sort(followers.begin(), followers.end(), robotOrderLess);
  MrsBundle b;
  b.dt = dt;
  b.profile = profile;
  for (std::size_t i = 0; i < followers.size(); ++i) {
    MrsUav u{"uav" + std::to_string(i + 1), followers[i], resampleMrsTrajectory(rows, followers[i], dt)};
    limitHeadings(u.points, profile.heading_rate * dt - kHeadingRounding, b);
    checkProfile(u, dt, profile, b.worst);
    b.uavs.push_back(std::move(u));
  }
  return b;
}

void writeMrsBundle(const std::string& dir, const MrsBundle& b, const std::string& source) {
  const fs::path d(dir);
  for (const auto& u : b.uavs) writeMrsTrajectory((d / (u.name + ".txt")).string(), u.points);
  writeFileAtomically((d / "spawn.csv").string(), spawnCsv(b));
  writeFileAtomically((d / "mapping.yaml").string(), mappingYaml(b, source));
  writeFileAtomically((d / "trajectories.yaml").string(), loaderYaml(b));
  writeFileAtomically((d / "README.md").string(), mrsBundleReadme(b, source));
}

}  // namespace vleader
