#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "vleader/common/input_error.hpp"
#include "vleader/render/result_data.hpp"

namespace vr = vleader::render;
namespace fs = std::filesystem;

namespace {

class ResultDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("vleader_result_data_" +
           std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    write("trajectory.csv",
          "t,robot,x,y,z,yaw,vt,vn,omega\n"
          "0,leader,0,0,1,0,1,0,0\n"
          "0,f10,0,1,1,0,1,0,0\n"
          "0,f2,0,-1,1,0,1,0,0\n"
          "0.5,leader,0.5,0,1,0,1,0,0\n"
          "0,initial,0,0,1,0,1,0,0\n");
    write(
        "scene.json",
        R"({"obstacles":[{"name":"a","type":"convex","vertices":[[0,0,0],[1,0,0],[0,1,0],[0,0,1]],"discovered_at":null},
              {"name":"b","type":"sphere","center":[3,3,1],"radius":0.5,"discovered_at":4.5}],
              "robot_radius":0.2,"safety_distance":0.5,"min_separation":0.6,"goal":[5,5,1]})");
  }
  void TearDown() override { fs::remove_all(dir); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir / name) << text; }
  fs::path dir;
};

}  // namespace

TEST_F(ResultDir, ReadsTracksInRobotOrder) {
  const auto d = vr::readResultDirectory(dir.string());
  ASSERT_EQ(d.tracks.size(), 4u);
  EXPECT_EQ(d.tracks[0].robot, "leader");
  EXPECT_EQ(d.tracks[1].robot, "f2");
  EXPECT_EQ(d.tracks[2].robot, "f10");
  EXPECT_EQ(d.tracks[3].robot, "initial");
  EXPECT_EQ(d.tracks[0].samples.size(), 2u);
  EXPECT_DOUBLE_EQ(d.tracks[0].samples[1].position.x(), 0.5);
  ASSERT_EQ(d.scene.obstacles.size(), 2u);
  EXPECT_EQ(d.scene.obstacles[1].shape, vleader::ObstacleShape::Sphere);
  ASSERT_TRUE(d.scene.obstacles[1].discovered_at);
  EXPECT_DOUBLE_EQ(*d.scene.obstacles[1].discovered_at, 4.5);
  EXPECT_FALSE(d.scene.obstacles[0].discovered_at);
  ASSERT_TRUE(d.scene.goal);
  EXPECT_FALSE(d.events);
  EXPECT_FALSE(d.objectives);
  EXPECT_EQ(d.followers().size(), 2u);
}

TEST_F(ResultDir, CsvErrorNamesFileAndLine) {
  write("trajectory.csv",
        "t,robot,x,y,z,yaw,vt,vn,omega\n0,leader,0,0,1,0,1,0,0\n0.5,leader,abc,0,1,0,1,0,0\n");
  try {
    vr::readResultDirectory(dir.string());
    FAIL() << "no error";
  } catch (const vleader::InputError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(std::string(e.what()).find("trajectory.csv:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'x'"), std::string::npos) << e.what();
  }
}

TEST_F(ResultDir, CsvWrongFieldCountAndMissingColumn) {
  write("trajectory.csv", "t,robot,x,y,z,yaw,vt,vn,omega\n0,leader,0,0\n");
  EXPECT_THROW(vr::readResultDirectory(dir.string()), vleader::InputError);
  write("trajectory.csv", "t,robot,x,y,yaw,vt,vn,omega\n0,leader,0,0,0,0,0,0\n");
  try {
    vr::readResultDirectory(dir.string());
    FAIL();
  } catch (const vleader::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'z'"), std::string::npos) << e.what();
  }
  write("trajectory.csv", "t,robot,x,y,z,yaw,vt,vn,omega\n0,leader,nan,0,1,0,0,0,0\n");
  EXPECT_THROW(vr::readResultDirectory(dir.string()), vleader::InputError);
}

TEST_F(ResultDir, MissingRequiredFileIsNamed) {
  fs::remove(dir / "scene.json");
  try {
    vr::readResultDirectory(dir.string());
    FAIL();
  } catch (const vleader::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.json"), std::string::npos) << e.what();
  }
  EXPECT_THROW(vr::readResultDirectory((dir / "nope").string()), vleader::InputError);
}

TEST_F(ResultDir, CorruptJsonGivesLine) {
  write("events.json", "{\"events\": [\n  {\"type\": \"discovery\", \"t\": 1,\n  oops]}\n");
  try {
    vr::readResultDirectory(dir.string());
    FAIL();
  } catch (const vleader::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("events.json:3"), std::string::npos) << e.what();
  }
}

TEST_F(ResultDir, EventsAndObjectives) {
  write("events.json",
        R"({"events":[{"type":"rotation_maneuver","t":3,"alpha":1.57,"center":[1,1,1],"radius":0.6,
            "leader_before":[1.6,1,1],"leader_after":[1,1.6,1]},{"type":"discovery","t":4.5,"obstacle":"b"},
            {"type":"fallback","t":5,"robot":"f2","message":"hover"}]})");
  write("objectives.csv",
        "t,robot,total,obstacle,formation,curvature,control,extra\n0,f2,1,0.5,0.2,0.1,0.2,7\n");
  const auto d = vr::readResultDirectory(dir.string());
  ASSERT_TRUE(d.events);
  ASSERT_EQ(d.events->size(), 3u);
  EXPECT_EQ((*d.events)[0].type, vleader::EventType::RotationManeuver);
  EXPECT_DOUBLE_EQ((*d.events)[0].radius, 0.6);
  EXPECT_EQ((*d.events)[1].obstacle, "b");
  EXPECT_EQ((*d.events)[2].type, vleader::EventType::Fallback);
  ASSERT_TRUE(d.objectives);
  // An older file without `deviation`, and a column vleader does not know: both read.
  EXPECT_DOUBLE_EQ((*d.objectives)[0].samples[0].formation, 0.2);
  EXPECT_DOUBLE_EQ((*d.objectives)[0].samples[0].deviation, 0.0);
  write("events.json", R"({"events":[{"type":"rotation_maneuver","t":3}]})");
  try {
    vr::readResultDirectory(dir.string());
    FAIL();
  } catch (const vleader::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("events[0]"), std::string::npos) << e.what();
  }
}
