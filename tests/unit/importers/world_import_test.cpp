// Gazebo world import (world_import.hpp) on a real world — AWS RoboMaker's small house, 87
// models with their collision meshes (MIT-0) — and on hand-written worlds whose every obstacle
// position is worked out by hand in the comments below.

#include "vleader/importers/world_import.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "vleader/common/input_error.hpp"

namespace vleader {
namespace {

const std::string kWorlds = std::string(VLEADER_TEST_DATA) + "/worlds/";
const std::string kHouse = kWorlds + "aws_small_house/";

WorldImportOptions houseOptions() {
  WorldImportOptions o;
  o.model_paths = {kHouse + "models"};
  return o;
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The world file's top-level models as the file states them, read without libsdformat: name ->
// (the included model's URI name, x y z roll pitch yaw). XML comments are dropped first.
struct PlacedModel {
  std::string uri_name;
  double pose[6];
};
std::map<std::string, PlacedModel> modelsOfWorldText(const std::string& text) {
  const std::string plain = std::regex_replace(text, std::regex("<!--[\\s\\S]*?-->"), "");
  const std::regex model("<model name='([^']+)'>([\\s\\S]*?)</model>");
  const std::regex uri("model://([A-Za-z0-9_]+)");
  const std::regex pose("<pose[^>]*>([^<]+)</pose>");
  std::map<std::string, PlacedModel> out;
  for (auto it = std::sregex_iterator(plain.begin(), plain.end(), model); it != std::sregex_iterator(); ++it) {
    const std::string body = (*it)[2];
    std::smatch u, p;
    PlacedModel m{};
    if (std::regex_search(body, u, uri)) m.uri_name = u[1];
    if (std::regex_search(body, p, pose)) {
      std::istringstream v(p[1].str());
      for (double& x : m.pose) v >> x;
    }
    out[(*it)[1]] = m;
  }
  return out;
}

Aabb boundsOf(const std::vector<Obstacle>& obstacles) {
  Aabb b;
  for (const auto& o : obstacles) b.extend(bounds(o));
  return b;
}

TEST(WorldImport, SmallHouseHasEveryModelOfTheWorldFile) {
  const WorldImportResult r = importWorld(kHouse + "worlds/small_house.world", houseOptions());
  const auto stated = modelsOfWorldText(readText(kHouse + "worlds/small_house.world"));
  EXPECT_EQ(stated.size(), 87u);  // 89 <model> elements, one commented out with its neighbour
  const std::set<std::string> imported(r.obstacle_models.begin(), r.obstacle_models.end());
  for (const auto& [name, m] : stated) EXPECT_TRUE(imported.count(name)) << name << " has no obstacle";
  EXPECT_EQ(imported.size(), stated.size());
  EXPECT_EQ(r.models, 2 * stated.size());  // each placed model wraps its included model
  EXPECT_EQ(r.collisions, 87u);
  EXPECT_TRUE(r.skipped.empty());
  EXPECT_EQ(r.obstacles.size(), r.obstacle_models.size());
  // The house: 19 m × 11.5 m inside its outer walls, a 3 m storey (walls 3.06 m with the roof).
  const Eigen::Vector3d extent = r.map_bounds.max - r.map_bounds.min;
  EXPECT_NEAR(extent.x(), 19.0, 0.05);
  EXPECT_NEAR(extent.y(), 11.5, 0.05);
  EXPECT_NEAR(extent.z(), 3.06, 0.05);
}

// Each model's obstacles are its own mesh, imported on its own in the model's frame, moved by the
// pose the world file states (an independent composition: Eigen from the text's roll-pitch-yaw).
TEST(WorldImport, SmallHouseModelsArePlacedWhereTheWorldSays) {
  const WorldImportResult r = importWorld(kHouse + "worlds/small_house.world", houseOptions());
  const auto stated = modelsOfWorldText(readText(kHouse + "worlds/small_house.world"));
  std::map<std::string, std::vector<Obstacle>> by_model;
  for (size_t i = 0; i < r.obstacles.size(); ++i) by_model[r.obstacle_models[i]].push_back(r.obstacles[i]);
  int checked = 0;
  for (const auto& [name, m] : stated) {
    const std::string sdf = std::regex_replace(readText(kHouse + "models/" + m.uri_name + "/model.sdf"),
                                               std::regex("<!--[\\s\\S]*?-->"), "");
    std::smatch collision, mesh, offset;
    if (!std::regex_search(sdf, collision, std::regex("<collision[\\s\\S]*?</collision>"))) continue;
    const std::string c = collision[0];
    if (!std::regex_search(c, mesh, std::regex("<uri>model://([^<]+)</uri>"))) continue;
    Eigen::Vector3d scale(1, 1, 1);  // the floor's and the carpet's meshes are scaled
    std::smatch sc;
    if (std::regex_search(c, sc, std::regex("<scale>([^<]+)</scale>"))) {
      std::istringstream v(sc[1].str());
      v >> scale.x() >> scale.y() >> scale.z();
    }
    double z_offset = 0.0;  // the one collision pose of these models is a shift along z (the carpet's)
    if (std::regex_search(c, offset, std::regex("<pose>\\s*0 0 (\\S+) 0 0 0\\s*</pose>"))) z_offset = std::stod(offset[1]);
    ImportOptions mo;
    mo.fail_on_uncovered = false;
    const ImportResult local = importMesh(kHouse + "models/" + mesh[1].str(), mo);
    const double* p = m.pose;
    const Eigen::Isometry3d t = Eigen::Translation3d(p[0], p[1], p[2]) *
                                Eigen::AngleAxisd(p[5], Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(p[4], Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(p[3], Eigen::Vector3d::UnitX());
    Aabb want;
    for (const auto& o : local.obstacles)
      for (const auto& v : o.vertices()) want.extend(t * (v.cwiseProduct(scale) + Eigen::Vector3d(0, 0, z_offset)));
    const Aabb got = boundsOf(by_model[name]);
    // The file's poses have 6 decimals; the map's vertices are exact doubles.
    EXPECT_LE((got.min - want.min).cwiseAbs().maxCoeff(), 1e-9) << name;
    EXPECT_LE((got.max - want.max).cwiseAbs().maxCoeff(), 1e-9) << name;
    ++checked;
  }
  EXPECT_GE(checked, 80);  // the balls are spheres; every mesh model is checked
}

const Obstacle& named(const WorldImportResult& r, const std::string& name) {
  for (const auto& o : r.obstacles)
    if (o.name == name) return o;
  throw std::runtime_error("no obstacle " + name);
}

TEST(WorldImport, PrimitivesPosesNestingAndScales) {
  WorldImportOptions o;
  o.model_paths = {kWorlds + "models"};
  const WorldImportResult r = importWorld(kWorlds + "primitives.world", o);
  EXPECT_EQ(r.world_name, "primitives");
  EXPECT_EQ(r.obstacles.size(), 8u);
  ASSERT_EQ(r.skipped.size(), 1u);  // the ground plane
  EXPECT_NE(r.skipped[0].find("ground_plane"), std::string::npos);
  // A box yawed about +Z stays a box.
  const Obstacle& yawed = named(r, "yawed_box/link/c");
  EXPECT_EQ(yawed.shape, ObstacleShape::Box);
  EXPECT_NEAR(yawed.yaw, 0.5235987755982988, 1e-12);
  EXPECT_TRUE(yawed.center.isApprox(Eigen::Vector3d(1, 2, 0.5)));
  // A rolled box is its 8 corners: the corner (+½, +½, +½) rolled by 0.3 rad about x.
  const Obstacle& tilted = named(r, "tilted_box/link/c");
  EXPECT_EQ(tilted.shape, ObstacleShape::Convex);
  const Eigen::Vector3d corner = Eigen::Vector3d(-3, 0, 1) + Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) *
                                                                  Eigen::Vector3d(0.5, 0.5, 0.5);
  bool found = false;
  for (const auto& v : tilted.points) found |= (v - corner).norm() < 1e-12;
  EXPECT_TRUE(found);
  // An upright cylinder is exact; one lying along y is a circumscribed prism 4 m long.
  const Obstacle& pillar = named(r, "pillar/link/c");
  EXPECT_EQ(pillar.shape, ObstacleShape::Cylinder);
  EXPECT_DOUBLE_EQ(pillar.radius, 0.3);
  EXPECT_DOUBLE_EQ(pillar.length, 3.0);
  const Aabb pipe = bounds(named(r, "pipe/link/c"));
  EXPECT_NEAR(pipe.max.y() - pipe.min.y(), 4.0, 1e-9);
  EXPECT_GE(pipe.max.z(), 1.2);
  // Link poses add: the sphere's link sits 0.5 m above its model.
  EXPECT_TRUE(named(r, "ball/link/c").center.isApprox(Eigen::Vector3d(2, 3, 1.5)));
  // Nested: outer at (10, 0, 0) yawed 90°, inner 1 m along outer's x -> (10, 1, 0).
  const Obstacle& inner = named(r, "outer/inner/link/c");
  EXPECT_LE((inner.center - Eigen::Vector3d(10, 1, 0)).norm(), 1e-12);
  // model:// include: model at (0, 8, 0), link +1 m up, collision +0.5 m along x.
  EXPECT_LE((named(r, "block_1/test_block/body/block").center - Eigen::Vector3d(0.5, 8, 1)).norm(), 1e-12);
  // A mesh with <scale>2 1 0.5</scale>: the 1 × 2 × 3 m box becomes 2 × 2 × 1.5 m at (−6, 4, 0).
  const Aabb scaled = bounds(named(r, "scaled/link/mesh_0"));
  EXPECT_LE((scaled.min - Eigen::Vector3d(-6, 4, 0)).norm(), 1e-9);
  EXPECT_LE((scaled.max - Eigen::Vector3d(-4, 6, 1.5)).norm(), 1e-9);
}

TEST(WorldImport, MissingModelsAreListedAllAtOnce) {
  WorldImportOptions o;
  o.model_paths = {kWorlds + "models"};
  try {
    importWorld(kWorlds + "missing.world", o);
    FAIL() << "a world with missing models was imported";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("missing.world"), std::string::npos) << what;
    EXPECT_NE(what.find("no_such_model"), std::string::npos) << what;
    EXPECT_NE(what.find("neither_this_one"), std::string::npos) << what;
    EXPECT_NE(what.find("--skip-missing"), std::string::npos) << what;
  }
  o.skip_missing = true;
  const WorldImportResult r = importWorld(kWorlds + "missing.world", o);
  EXPECT_EQ(r.obstacles.size(), 1u);  // test_block
  EXPECT_EQ(r.skipped.size(), 2u);
  const std::string map = worldMapYaml(r, "missing");
  EXPECT_NE(map.find("no_such_model"), std::string::npos);
  EXPECT_NE(map.find("neither_this_one"), std::string::npos);
}

TEST(WorldImport, NotAWorldIsAnInputErrorNamingTheFile) {
  EXPECT_THROW(importWorld(kWorlds + "no_such.world"), InputError);
  const std::string bad = ::testing::TempDir() + "/bad.world";
  std::ofstream(bad) << "<sdf version='1.6'><world name='w'><model name='m'>";
  try {
    importWorld(bad);
    FAIL() << "a truncated world was imported";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.world"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vleader
