// `vleader export mrs` on real flights (the corridor, the rotation maneuver): the real binary,
// its files read back through results' readers and checked against the flight's trajectory.csv.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "cli_run.hpp"
#include "scratch.hpp"
#include "vleader/results/mrs_bundle.hpp"
#include "vleader/results/robot_name.hpp"
#include "vleader/results/scene_file.hpp"
#include "vleader/results/trajectory_file.hpp"

namespace vleader {
namespace {

namespace fs = std::filesystem;

// Positions and headings are written with 4 decimals: a value read back is within half the last
// digit, 5e-5, of the one computed, plus the binary error of the two decimals (1e-9 covers it).
constexpr double kRounding = 5e-5 + 1e-9;

struct Flight {
  fs::path dir;
  std::vector<TrajectoryRow> rows;
  std::vector<std::string> followers;
};

Flight fly(const std::string& scenario, const fs::path& root) {
  Flight f{root / scenario, {}, {}};
  EXPECT_EQ(test::runVleader("-q run " + std::string(VLEADER_SCENARIOS_DIR) + "/" + scenario + ".yaml -o " +
                             f.dir.string() + " --no-figures"),
            0);
  f.rows = readTrajectoryCsv((f.dir / "trajectory.csv").string());
  for (const auto& r : f.rows)
    if (isFollowerName(r.robot) && std::find(f.followers.begin(), f.followers.end(), r.robot) == f.followers.end())
      f.followers.push_back(r.robot);
  std::sort(f.followers.begin(), f.followers.end(), robotOrderLess);
  return f;
}

// The follower's rows at the times the bundle samples, where a row falls on one: every point must
// be that row's position (the row times are multiples of the flight's step).
void expectSampledAt(const Flight& f, const std::string& robot, const std::vector<MrsTrajectoryPoint>& pts,
                     double dt) {
  std::vector<const TrajectoryRow*> rows;
  for (const auto& r : f.rows)
    if (r.robot == robot) rows.push_back(&r);
  ASSERT_FALSE(rows.empty());
  const double t0 = rows.front()->t, t1 = rows.back()->t;
  EXPECT_EQ(pts.size(), std::size_t(std::floor((t1 - t0) / dt + 1e-9)) + 1) << robot;
  int matched = 0;
  for (const auto* r : rows) {
    const double k = (r->t - t0) / dt;
    if (std::abs(k - std::round(k)) > 1e-9 || std::size_t(std::round(k)) >= pts.size()) continue;
    EXPECT_LE((pts[std::size_t(std::round(k))].position - r->position).cwiseAbs().maxCoeff(), kRounding)
        << robot << " t=" << r->t;
    ++matched;
  }
  EXPECT_GE(matched, 10) << robot;  // the check above has points to bite on
}

// The largest heading step of a file [rad per sample].
double maxHeadingStep(const std::vector<MrsTrajectoryPoint>& pts) {
  double worst = 0.0;
  for (std::size_t k = 1; k < pts.size(); ++k)
    worst = std::max(worst, std::abs(std::remainder(pts[k].heading - pts[k - 1].heading, 2 * M_PI)));
  return worst;
}

// The loader configs: ROS1's one file naming every UAV, ROS2's one file per UAV, each with the
// bundle's dt (the ROS2 loader's default 0.1 s would play the flight at twice its speed) and the
// one shared frame.
void checkLoaderConfigs(const fs::path& bundle, std::size_t uavs, double dt) {
  const YAML::Node ros1 = YAML::LoadFile((bundle / "trajectories.yaml").string())["trajectory"];
  EXPECT_DOUBLE_EQ(ros1["dt"].as<double>(), dt);
  EXPECT_EQ(ros1["frame_id"].as<std::string>(), kMrsFrame);
  EXPECT_TRUE(ros1["use_heading"].as<bool>());
  EXPECT_EQ(ros1["uavs"].size(), uavs);
  for (std::size_t i = 1; i <= uavs; ++i) {
    const std::string uav = "uav" + std::to_string(i);
    EXPECT_EQ(ros1["uavs"][uav]["filename"].as<std::string>(), uav + ".txt");
    const YAML::Node ros2 =
        YAML::LoadFile((bundle / "ros2" / (uav + ".yaml")).string())["/" + uav + "/trajectory_loader"]["ros__parameters"]
                                                                          ["trajectory"];
    ASSERT_TRUE(ros2) << uav;
    EXPECT_DOUBLE_EQ(ros2["dt"].as<double>(), dt) << uav;
    EXPECT_EQ(ros2["frame_id"].as<std::string>(), kMrsFrame) << uav;
    EXPECT_EQ(ros2["filename"].as<std::string>(), uav + ".txt") << uav;
    EXPECT_TRUE(fs::is_regular_file(bundle / ros2["filename"].as<std::string>())) << uav;
  }
  EXPECT_FALSE(fs::exists(bundle / "ros2" / ("uav" + std::to_string(uavs + 1) + ".yaml")));
}

// world_config.yaml: its safety area holds every point flown, every spawn point and every
// obstacle (the MPC tracker refuses a reference outside it), in the shared frame; the tracker's
// collision avoidance is off in custom_config.yaml.
void checkWorldAndTracker(const Flight& f, const fs::path& bundle) {
  const YAML::Node area = YAML::LoadFile((bundle / "world_config.yaml").string())["safety_area"];
  ASSERT_TRUE(area["enabled"].as<bool>());
  EXPECT_EQ(area["horizontal"]["frame_name"].as<std::string>(), kMrsFrame);
  EXPECT_EQ(area["vertical"]["frame_name"].as<std::string>(), kMrsFrame);
  const auto xy = area["horizontal"]["points"].as<std::vector<double>>();
  ASSERT_EQ(xy.size(), 8u);  // a rectangle, counter-clockwise
  const double x0 = xy[0], y0 = xy[1], x1 = xy[4], y1 = xy[5];
  EXPECT_GT(x1, x0);
  EXPECT_GT(y1, y0);
  const double z0 = area["vertical"]["min_z"].as<double>(), z1 = area["vertical"]["max_z"].as<double>();
  const auto inside = [&](const Eigen::Vector3d& p) {
    return p.x() > x0 && p.x() < x1 && p.y() > y0 && p.y() < y1 && p.z() >= z0 && p.z() < z1;
  };
  for (const auto& r : f.rows)
    if (isFollowerName(r.robot)) {
      EXPECT_TRUE(inside(r.position)) << r.robot << " t=" << r.t;
      EXPECT_TRUE(inside(Eigen::Vector3d(r.position.x(), r.position.y(), 0.0))) << r.robot << " spawn column";
    }
  for (const auto& o : readSceneJson((f.dir / "scene.json").string()).obstacles) {
    const Aabb b = bounds(o);
    EXPECT_TRUE(b.min.x() > x0 && b.max.x() < x1 && b.min.y() > y0 && b.max.y() < y1) << o.name;
  }
  const YAML::Node custom = YAML::LoadFile((bundle / "custom_config.yaml").string());
  EXPECT_FALSE(custom["mrs_uav_trackers"]["mpc_tracker"]["collision_avoidance"]["enabled"].as<bool>());
}

void checkBundle(const Flight& f, const fs::path& bundle, const std::string& profile, double dt) {
  const double rate = mrsProfile(profile).heading_rate;
  std::ostringstream mapping, spawn;
  mapping << "uavs:\n";
  spawn << "id,x,y,z,heading\n";
  for (std::size_t i = 0; i < f.followers.size(); ++i) {
    const std::string uav = "uav" + std::to_string(i + 1);
    mapping << "  " << uav << ": " << f.followers[i] << "\n";
    const auto pts = readMrsTrajectory((bundle / (uav + ".txt")).string());  // 4 columns, no header
    expectSampledAt(f, f.followers[i], pts, dt);
    // The written headings themselves keep the rate (the limit allows for their rounding).
    EXPECT_LE(maxHeadingStep(pts), rate * dt + 1e-9) << uav;
    char line[128];
    std::snprintf(line, sizeof line, "%zu,%.4f,%.4f,0,%.4f\n", i + 1, pts[0].position.x(), pts[0].position.y(),
                  pts[0].heading);
    spawn << line;
  }
  EXPECT_FALSE(fs::exists(bundle / ("uav" + std::to_string(f.followers.size() + 1) + ".txt")));  // no leader
  EXPECT_NE(test::readText(bundle / "mapping.yaml").find(mapping.str()), std::string::npos);
  EXPECT_EQ(test::readText(bundle / "spawn.csv"), spawn.str());
  EXPECT_TRUE(fs::is_regular_file(bundle / "README.md"));
  // No "-0.0000": a heading or coordinate that rounds to zero is written as 0.
  for (const auto& e : fs::recursive_directory_iterator(bundle))
    if (e.is_regular_file()) {
      EXPECT_EQ(test::readText(e.path()).find("-0.0000"), std::string::npos) << e.path();
    }
  checkLoaderConfigs(bundle, f.followers.size(), dt);
  checkWorldAndTracker(f, bundle);
}

TEST(CliExportMrs, CorridorAndRotationManeuverBundles) {
  const fs::path root = test::scratchDir("export_mrs");
  for (const char* scenario : {"corridor", "rotation_maneuver"}) {
    const Flight f = fly(scenario, root);
    ASSERT_GE(f.followers.size(), 3u) << scenario;
    // The flight turns faster than the slow profile allows: unlimited (the run's own mrs/ files,
    // the same resampling) it breaks 0.5 rad/s, so the limit is what keeps the bundle within it.
    EXPECT_GT(maxHeadingStep(readMrsTrajectory((f.dir / "mrs" / "f1.txt").string())), 0.5 * 0.2) << scenario;
    for (const auto& [profile, dt] : {std::pair<std::string, double>{"slow", 0.2}, {"medium", 0.2}, {"medium", 0.5}}) {
      const fs::path bundle = root / (std::string(scenario) + "_" + profile + "_" + std::to_string(dt));
      std::string out;
      ASSERT_EQ(test::runVleader("export mrs " + f.dir.string() + " -o " + bundle.string() + " --profile " + profile +
                                     " --dt " + std::to_string(dt),
                                 &out),
                0)
          << out;
      EXPECT_NE(out.find("worst sample uav"), std::string::npos) << out;
      // The shipped scenarios' robots (0.15 m) are smaller than an X500 (0.377 m): said on
      // stderr and in the README.
      EXPECT_NE(out.find("robot radius 0.15 m is below the MRS X500's 0.377 m"), std::string::npos) << out;
      EXPECT_NE(test::readText(bundle / "README.md").find("WARNING: the robots are smaller than the UAV"),
                std::string::npos);
      checkBundle(f, bundle, profile, dt);
    }
  }
  fs::remove_all(root);
}

// A plan has no followers; --strict turns a flight beyond the profile into exit code 1.
TEST(CliExportMrs, APlanIsBadInputAndStrictFailsBeyondTheProfile) {
  const fs::path root = test::scratchDir("export_mrs_bad");
  const std::string corridor = std::string(VLEADER_SCENARIOS_DIR) + "/corridor.yaml";
  ASSERT_EQ(test::runVleader("-q plan " + corridor + " -o " + (root / "plan").string() + " --no-figures"), 0);
  std::string out;
  EXPECT_EQ(test::runVleader("export mrs " + (root / "plan").string() + " -o " + (root / "b").string(), &out), 2);
  EXPECT_NE(out.find("trajectory.csv"), std::string::npos) << out;
  const Flight f = fly("corridor", root);
  const MrsBundle slow = readMrsBundle(f.dir.string(), mrsProfile("slow"));
  ASSERT_FALSE(slow.withinProfile());  // the corridor's followers brake harder than 1 m/s² at the turns
  EXPECT_EQ(test::runVleader("export mrs " + f.dir.string() + " -o " + (root / "s").string() + " --profile slow --strict",
                             &out),
            1)
      << out;
  EXPECT_NE(out.find("exceeds the slow profile: " + slow.worst.uav), std::string::npos) << out;
  fs::remove_all(root);
}

}  // namespace
}  // namespace vleader
