#include "vleader/results/mrs_bundle.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "number_text.hpp"
#include "vleader/common/atomic_file.hpp"
#include "vleader/common/input_error.hpp"
#include "vleader/results/robot_name.hpp"
#include "vleader/results/scene_file.hpp"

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

// ROS1: mrs_uav_trajectory_loader's multi-UAV config, every UAV's file in one list.
std::string loaderYaml(const MrsBundle& b) {
  std::ostringstream s;
  s << "# For the ROS1 MRS trajectory loader (mrs_uav_trajectory_loader): load.launch config:=<this file>.\n";
  s << "# One frame for all UAVs (" << kMrsFrame << ", README.md); uavN flies follower fK as mapping.yaml says;\n";
  s << "# filenames relative to the bundle directory (start the loader there, or make them absolute).\n";
  s << "trajectory:\n  frame_id: \"" << kMrsFrame << "\"\n  dt: " << num(b.dt, "%g") << "\n  delay: 0.0\n  loop: false\n";
  s << "  use_heading: true\n  fly_now: false\n  offset: [0.0, 0.0, 0.0, 0.0]\n  dynamic_uav_name: false\n  uavs:\n";
  for (const auto& u : b.uavs)
    s << "    " << u.name << ":  # " << u.robot << "\n      filename: \"" << u.name << ".txt\"\n";
  return s.str();
}

// ROS2: one parameter file per UAV for the loader node in that UAV's namespace (its dt must be
// given: the ROS2 loader's default of 0.1 s would play the flight twice as fast).
std::string ros2LoaderYaml(const MrsBundle& b, const MrsUav& u) {
  std::ostringstream s;
  s << "# ROS2 MRS trajectory loader parameters of " << u.name << " (flies follower " << u.robot
    << "): --ros-args --params-file <this file>,\n# started in the bundle directory (the filename is relative to it).\n";
  s << "/" << u.name << "/trajectory_loader:\n  ros__parameters:\n    trajectory:\n";
  s << "      filename: \"" << u.name << ".txt\"\n      frame_id: \"" << kMrsFrame << "\"\n      dt: "
    << num(b.dt, "%g") << "\n      delay: 0.0\n      loop: false\n      use_heading: true\n      fly_now: false\n"
    << "      offset: [0.0, 0.0, 0.0, 0.0]\n";
  return s.str();
}

// world_config.yaml: the world origin (the Gazebo world's <spherical_coordinates>) and a safety
// area around the flight and the map; the MPC tracker refuses any reference outside it.
std::string worldConfigYaml(const MrsBundle& b) {
  const MrsSafetyArea& a = b.safety_area;
  std::ostringstream s;
  s << "# MRS UAV system world config of this bundle: world_config:=<this file>.\n";
  s << "world_origin:\n  units: \"LATLON\"\n  origin_x: " << num(b.origin_latitude, "%.7f")
    << "\n  origin_y: " << num(b.origin_longitude, "%.7f") << "\n\n";
  s << "safety_area:\n  enabled: true\n  horizontal:\n    frame_name: \"" << kMrsFrame << "\"\n";
  s << "    # x, y [m], counter-clockwise: the flight and the map's obstacles and " << num(kMrsSafetyMargin, "%g")
    << " m more\n    points: [\n";
  for (const auto& [x, y] : {std::pair{a.min_x, a.min_y}, {a.max_x, a.min_y}, {a.max_x, a.max_y}, {a.min_x, a.max_y}})
    s << "      " << num(x, "%.2f") << ", " << num(y, "%.2f") << ",\n";
  s << "    ]\n  vertical:\n    frame_name: \"" << kMrsFrame << "\"\n    min_z: " << num(a.min_z, "%.2f")
    << "\n    max_z: " << num(a.max_z, "%.2f") << "\n";
  return s.str();
}

// custom_config.yaml: the MPC tracker's collision avoidance (a 5 m radius by default) would push
// the followers apart, as they fly closer than that by design; the constraint profile as default.
std::string customConfigYaml(const MrsBundle& b) {
  std::ostringstream s;
  s << "# MRS UAV system custom config of this bundle: custom_config:=<this file>.\n";
  s << "# The UAVs fly " << num(b.min_separation, "%.2f")
    << " m apart at the closest (vleader kept them apart): the MPC tracker's\n"
       "# collision avoidance would push them out of formation, so it is off.\n";
  s << "mrs_uav_trackers:\n  mpc_tracker:\n    collision_avoidance:\n      enabled: false\n"
       "      enabled_passively: false\n";
  s << "mrs_uav_managers:\n  constraint_manager:\n    default_constraints:\n      gps_baro: \"" << b.profile.name
    << "\"\n      gps_garmin: \"" << b.profile.name << "\"\n      rtk: \"" << b.profile.name << "\"\n";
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
  s << "| `trajectories.yaml` | ROS1: the multi-UAV config of mrs_uav_trajectory_loader (dt, frame, every uavN) |\n";
  s << "| `ros2/uavN.yaml` | ROS2: the per-UAV trajectory loader's parameters (dt, frame, file) |\n";
  s << "| `world_config.yaml` | world origin and a safety area covering the flight and the map |\n";
  s << "| `custom_config.yaml` | MPC tracker collision avoidance off, the profile as default constraints |\n\n";
  s << "**Frame.** All files share one world frame, vleader's map frame: x east, y north, z up (ENU),\n"
       "metres and radians, heading about +z from +x. Every UAV must fly in a frame with that one origin\n"
       "(in simulation the Gazebo world; on real UAVs a common origin such as MRS's world origin, the same\n"
       "for all) — not each UAV's own take-off origin. The loader configs say `frame_id: " << kMrsFrame << "`, the\n"
       "MRS UAV system's frame of `world_config.yaml`'s origin, which all UAVs of one world share.\n\n";
  s << "**Collision avoidance off.** The UAVs come " << num(b.min_separation, "%.2f")
    << " m close (centre to centre) in these files; the MPC tracker's\n"
       "collision avoidance (5 m radius by default) would push them out of formation, so `custom_config.yaml`\n"
       "turns it off. vleader kept them apart; nothing else will.\n\n";
  if (b.radiusBelowPlatform())
    s << "**WARNING: the robots are smaller than the UAV.** The scenario's robot radius is " << num(b.robot_radius, "%g")
      << " m; an " << b.platform.name << " reaches " << num(b.platform.radius, "%g")
      << " m from its centre to its propeller tips. The clearances vleader kept do not hold for it: plan again\n"
         "with `robot_radius: " << num(b.platform.radius, "%g") << "` (and a matching formation) before flying.\n\n";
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
  s << "1. Start the system with `world_config:=$PWD/world_config.yaml custom_config:=$PWD/custom_config.yaml`\n"
       "   and spawn UAV N at row N of `spawn.csv` (simulation: the MRS Gazebo spawner's position file;\n"
       "   `vleader export sdf` writes the matching Gazebo world).\n";
  s << "2. Take off all UAVs and select the profile on each: `rosservice call /uavN/constraint_manager/set_constraints "
    << p.name << "`.\n";
  s << "3. Load the trajectories: ROS1 `roslaunch trajectory_loader load.launch config:=$PWD/trajectories.yaml`;\n"
       "   ROS2 one loader per UAV with `--params-file ros2/uavN.yaml`.\n";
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

namespace {

// The safety area: the UAVs' points (spawn points on the ground included) and the obstacles'
// footprints, kMrsSafetyMargin beyond; in height from the ground (or the lowest point) to the
// highest point and the margin.
MrsSafetyArea safetyArea(const MrsBundle& b, const std::vector<Obstacle>& obstacles) {
  Aabb box;
  for (const auto& u : b.uavs)
    for (const auto& p : u.points) {
      box.extend(p.position);
      box.extend(Eigen::Vector3d(p.position.x(), p.position.y(), 0.0));
    }
  Aabb flight = box;
  for (const auto& o : obstacles) box.extend(bounds(o));
  const double m = kMrsSafetyMargin;
  return {box.min.x() - m, box.min.y() - m, box.max.x() + m, box.max.y() + m, std::min(0.0, flight.min.z()),
          flight.max.z() + m};
}

// The closest two UAVs come at one sample (the samples share their times).
double minSeparation(const std::vector<MrsUav>& uavs) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < uavs.size(); ++i)
    for (std::size_t j = i + 1; j < uavs.size(); ++j)
      for (std::size_t k = 0; k < std::min(uavs[i].points.size(), uavs[j].points.size()); ++k)
        d = std::min(d, (uavs[i].points[k].position - uavs[j].points[k].position).norm());
  return d;
}

}  // namespace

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
  const SceneFile scene = readSceneJson((fs::path(result_dir) / "scene.json").string());
  b.robot_radius = scene.robot_radius;
  b.safety_area = safetyArea(b, scene.obstacles);
  b.min_separation = minSeparation(b.uavs);
  return b;
}

void writeMrsBundle(const std::string& dir, const MrsBundle& b, const std::string& source) {
  const fs::path d(dir);
  for (const auto& u : b.uavs) writeMrsTrajectory((d / (u.name + ".txt")).string(), u.points);
  writeFileAtomically((d / "spawn.csv").string(), spawnCsv(b));
  writeFileAtomically((d / "mapping.yaml").string(), mappingYaml(b, source));
  writeFileAtomically((d / "trajectories.yaml").string(), loaderYaml(b));
  fs::create_directories(d / "ros2");
  for (const auto& u : b.uavs) writeFileAtomically((d / "ros2" / (u.name + ".yaml")).string(), ros2LoaderYaml(b, u));
  writeFileAtomically((d / "world_config.yaml").string(), worldConfigYaml(b));
  writeFileAtomically((d / "custom_config.yaml").string(), customConfigYaml(b));
  writeFileAtomically((d / "README.md").string(), mrsBundleReadme(b, source));
}

}  // namespace vleader
