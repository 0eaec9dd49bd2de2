// Gazebo world export (world_export.hpp, `vleader export sdf`) round-trips through the world
// importer (importWorld, libsdformat + assimp): the shipped corridor's map, a map of every
// obstacle type and the AWS small house's 509 hulls come back as the same obstacles.
//
// Tolerance: 1e-6 m on every centre, size, radius, length, box corner and hull vertex. The SDF
// numbers are written with 17 significant digits (exact for a double), so boxes, spheres and
// cylinders come back to ~1e-15 m (the yaw goes through a quaternion). A hull goes through an STL
// mesh, which assimp reads in single precision: its vertices are written relative to the hull's
// centroid, so the error is half a float ulp of the local coordinate, 2^-24 × |local| — at most
// 6e-7 m for the 10 m half-extent of the house's longest wall. The hulls are compared as solids:
// every vertex of each within the tolerance of the other (their Hausdorff distance, attained at a
// vertex for convex solids), since float rounding may merge vertices that lie within 1e-6 m of a
// face.

#include "vleader/importers/world_export.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "scratch.hpp"
#include "vleader/importers/world_import.hpp"
#include "vleader/scenarios/scenario_loader.hpp"
#include "vleader/scene/convex_hull.hpp"
#include "vleader/scene/polytope.hpp"

namespace vleader {
namespace {

namespace fs = std::filesystem;
constexpr double kTolerance = 1e-6;  // [m], see the comment at the top

// The largest distance of a vertex of one hull from the other solid, both ways.
double hullDistance(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  const Polytope pa(computeConvexHull(a)), pb(computeConvexHull(b));
  double worst = 0.0;
  for (const auto& v : pa.vertices) worst = std::max(worst, pb.distance(v));
  for (const auto& v : pb.vertices) worst = std::max(worst, pa.distance(v));
  return worst;
}

// The largest difference of one obstacle and its re-import (the same shape required).
double obstacleDifference(const Obstacle& a, const Obstacle& b) {
  EXPECT_EQ(a.shape, b.shape) << a.name;
  if (a.shape != b.shape) return INFINITY;
  switch (a.shape) {
    case ObstacleShape::Convex:
      return hullDistance(a.points, b.points);
    case ObstacleShape::Box: {
      double d = (a.center - b.center).norm() + (a.size - b.size).cwiseAbs().maxCoeff();
      const auto ca = a.vertices(), cb = b.vertices();  // the corners: the yaw, modulo 2π
      for (std::size_t i = 0; i < ca.size(); ++i) d = std::max(d, (ca[i] - cb[i]).norm());
      return d;
    }
    case ObstacleShape::Sphere:
      return std::max((a.center - b.center).norm(), std::abs(a.radius - b.radius));
    case ObstacleShape::Cylinder:
      return std::max({(a.center - b.center).norm(), std::abs(a.radius - b.radius), std::abs(a.length - b.length)});
  }
  return INFINITY;
}

// Exports `obstacles`, re-imports the world and returns the worst difference; checks names and
// counts on the way.
double roundTrip(const std::vector<Obstacle>& obstacles, const std::string& name) {
  const fs::path dir = test::scratchDir("export_" + name);
  const std::string world = (dir / "world.sdf").string();
  const WorldExport out = exportWorld(obstacles, {});
  writeWorldExport(world, out);
  const WorldImportResult back = importWorld(world);
  EXPECT_EQ(back.obstacles.size(), obstacles.size()) << name;
  EXPECT_EQ(back.skipped.size(), 1u) << name;  // the ground plane, nothing else
  EXPECT_TRUE(back.warnings.empty()) << name << ": " << (back.warnings.empty() ? "" : back.warnings[0]);
  if (back.obstacles.size() != obstacles.size()) return INFINITY;
  double worst = 0.0;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    // The importer names an obstacle MODEL/LINK/COLLISION, a mesh's part ..._0.
    const bool mesh = obstacles[i].shape == ObstacleShape::Convex;
    EXPECT_EQ(back.obstacles[i].name, out.model_names[i] + "/link/collision" + (mesh ? "_0" : ""));
    worst = std::max(worst, obstacleDifference(obstacles[i], back.obstacles[i]));
  }
  std::cout << name << ": " << obstacles.size() << " obstacles, worst round-trip difference " << worst << " m\n";
  fs::remove_all(dir);
  return worst;
}

std::vector<Obstacle> everyType() {
  return {makeBox("yawed box", {1.25, -2.5, 0.75}, {2.0, 0.4, 1.5}, 0.7),
          makeBox("box_turned_back", {-3, 4, 1}, {1, 2, 2}, -2.9),
          makeSphere("ball", {0.1, 0.2, 2.3}, 0.45),
          makeCylinder("pillar", {-4.5, -1.5, 1.5}, 0.3, 3.0),
          makeConvex("wedge<&>", {{5, 5, 0}, {7, 5, 0}, {5, 8, 0}, {5, 5, 2.5}, {5.5, 5.5, 0.5}})};
}

TEST(WorldExport, TheCorridorMapRoundTrips) {
  const Scenario s = loadScenario(std::string(VLEADER_SCENARIOS_DIR) + "/corridor.yaml");
  ASSERT_EQ(s.obstacles.size(), 12u);
  EXPECT_LE(roundTrip(s.obstacles, "corridor"), kTolerance);
}

TEST(WorldExport, EveryObstacleTypeRoundTrips) { EXPECT_LE(roundTrip(everyType(), "types"), kTolerance); }

TEST(WorldExport, TheSmallHouseRoundTrips) {
  const auto house = loadMap(std::string(VLEADER_SCENARIOS_DIR) + "/../maps/aws_small_house.yaml");
  ASSERT_EQ(house.size(), 509u);
  EXPECT_LE(roundTrip(house, "house"), kTolerance);
}

TEST(WorldExport, NamesStayUniqueAndTheFrameIsDeclared) {
  const auto o = std::vector<Obstacle>{makeSphere("ground_plane", {0, 0, 1}, 1), makeSphere("a", {3, 0, 1}, 1),
                                       makeSphere("a", {6, 0, 1}, 1), makeSphere("", {9, 0, 1}, 1)};
  const WorldExport w = exportWorld(o, {});
  EXPECT_EQ(w.model_names, (std::vector<std::string>{"ground_plane_2", "a", "a_2", "obstacle"}));
  EXPECT_NE(w.sdf.find("<world_frame_orientation>ENU</world_frame_orientation>"), std::string::npos);
  EXPECT_TRUE(w.meshes.empty());
}

// The command on a map file, a scenario and a result directory; bad input is exit code 2 naming
// the file and the key.
TEST(WorldExport, TheCommandReadsMapsScenariosAndResults) {
  const fs::path dir = test::scratchDir("export_cli");
  const std::string corridor = std::string(VLEADER_SCENARIOS_DIR) + "/corridor.yaml";
  std::string out;
  ASSERT_EQ(test::runVleader("export sdf " + corridor + " -o " + (dir / "c.sdf").string(), &out), 0) << out;
  EXPECT_EQ(importWorld((dir / "c.sdf").string()).obstacles.size(), 12u);
  ASSERT_EQ(test::runVleader("-q plan " + corridor + " -o " + (dir / "plan").string() + " --no-figures", &out), 0)
      << out;
  ASSERT_EQ(test::runVleader("export sdf " + (dir / "plan").string() + " -o " + (dir / "p.world").string(), &out), 0)
      << out;
  const WorldImportResult p = importWorld((dir / "p.world").string());
  EXPECT_EQ(p.obstacles.size(), 12u);  // scene.json writes boxes as hulls: meshes now
  EXPECT_TRUE(fs::is_regular_file(dir / "p_meshes" / "obstacle_0.stl"));
  // A hull without volume in a scene.json (its reader takes any 4 points) is bad input too.
  nlohmann::json scene = nlohmann::json::parse(test::readText(dir / "plan" / "scene.json"));
  scene["obstacles"][0]["vertices"] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  test::writeText(dir / "plan" / "scene.json", scene.dump());
  EXPECT_EQ(test::runVleader("export sdf " + (dir / "plan").string() + " -o " + (dir / "f.sdf").string(), &out), 2);
  EXPECT_NE(out.find("scene.json: obstacles[0] (s1_left): "), std::string::npos) << out;
  test::writeText(dir / "bad.yaml", "obstacles:\n  - {name: b, type: sphere, center: [0, 0, 1], radius: -1}\n");
  EXPECT_EQ(test::runVleader("export sdf " + (dir / "bad.yaml").string() + " -o " + (dir / "b.sdf").string(), &out), 2);
  EXPECT_NE(out.find("bad.yaml"), std::string::npos) << out;
  EXPECT_NE(out.find("obstacles[0].radius"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "b.sdf"));
  EXPECT_EQ(test::runVleader("export sdf " + (dir / "nothing").string() + " -o " + (dir / "n.sdf").string(), &out), 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vleader
