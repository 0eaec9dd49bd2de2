// A cylinder obstacle is drawn round: in the top view a disc (the corners of its bounding square
// stay empty, where a box would fill them), in the 3D view a pillar taller than wide whose top
// is an ellipse; and scene.json's cylinder entry is read back.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "vleader/common/input_error.hpp"
#include "vleader/render/image.hpp"
#include "vleader/render/plot.hpp"
#include "vleader/render/result_data.hpp"

namespace vr = vleader::render;
namespace fs = std::filesystem;

namespace {

// The obstacle's fill and edges (translucent red, shaded, over the white or grey background; the
// axes, grid and panes are grey): red well above green and blue.
bool obstacleRed(const vr::Image& im, int x, int y) {
  const auto* p = im.pixel(x, y);
  return p[0] > p[1] + 25 && p[0] > p[2] + 25;
}

struct Extent {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};

Extent redExtent(const vr::Image& im) {
  Extent e;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (obstacleRed(im, x, y)) {
        e.x0 = std::min(e.x0, x), e.x1 = std::max(e.x1, x);
        e.y0 = std::min(e.y0, y), e.y1 = std::max(e.y1, y);
      }
  return e;
}

vr::Image drawPillar(bool perspective, const std::string& name) {
  vr::FigureSpec f;
  f.width = 800;
  f.height = 800;
  vr::MapView m;
  m.obstacles.push_back(vleader::makeCylinder("pillar", {0, 0, 1.5}, 1.0, 3.0));
  m.legend = false;
  m.perspective = perspective;
  f.panels.push_back(m);
  const fs::path out = fs::temp_directory_path() / ("vleader_cylinder_" + name + ".png");
  vr::writeFigure(f, out.string());
  vr::Image im = vr::readPng(out.string());
  fs::remove(out);
  return im;
}

}  // namespace

TEST(CylinderFigure, TopViewIsADisc) {
  const vr::Image im = drawPillar(false, "top");
  const Extent e = redExtent(im);
  ASSERT_GT(e.x1 - e.x0, 50);
  // Equal scale: the disc is as wide as high (within its outline's width).
  EXPECT_NEAR(e.x1 - e.x0, e.y1 - e.y0, 4);
  const int cx = (e.x0 + e.x1) / 2, cy = (e.y0 + e.y1) / 2;
  const int r = (e.x1 - e.x0) / 2;
  EXPECT_TRUE(obstacleRed(im, cx + r / 2, cy - r / 2));
  EXPECT_TRUE(obstacleRed(im, cx - r / 2, cy + r / 2));
  // 0.8 r along both axes is 1.13 r from the centre: outside a disc, inside a square.
  const int d = (8 * r) / 10;
  EXPECT_FALSE(obstacleRed(im, cx + d, cy + d));
  EXPECT_FALSE(obstacleRed(im, cx - d, cy + d));
  EXPECT_FALSE(obstacleRed(im, cx + d, cy - d));
  EXPECT_FALSE(obstacleRed(im, cx - d, cy - d));
}

TEST(CylinderFigure, PerspectiveViewIsAPillarWithARoundTop) {
  const vr::Image im = drawPillar(true, "3d");
  const Extent e = redExtent(im);
  ASSERT_GT(e.x1 - e.x0, 20);
  // 3 m tall, 2 m wide (heights are exaggerated, never shrunk).
  EXPECT_GT(e.y1 - e.y0, e.x1 - e.x0);
  // The top is an ellipse: the extreme top corners of the outline stay empty.
  EXPECT_FALSE(obstacleRed(im, e.x0 + 1, e.y0 + 1));
  EXPECT_FALSE(obstacleRed(im, e.x1 - 1, e.y0 + 1));
  EXPECT_TRUE(obstacleRed(im, (e.x0 + e.x1) / 2, (e.y0 + e.y1) / 2));
}

TEST(CylinderFigure, SceneJsonCylinderIsReadBack) {
  const fs::path dir = fs::temp_directory_path() / "vleader_cylinder_scene";
  fs::create_directories(dir);
  std::ofstream(dir / "trajectory.csv") << "t,robot,x,y,z,yaw,vt,vn,omega\n0,leader,0,0,1,0,1,0,0\n";
  std::ofstream(dir / "scene.json")
      << R"({"obstacles":[{"name":"c","type":"cylinder","center":[3,2,1],"radius":0.5,"length":2,)"
      << R"("discovered_at":null}],"robot_radius":0.2,"safety_distance":0.5,"min_separation":0.6,"goal":[5,5,1]})";
  const auto d = vr::readResultDirectory(dir.string());
  ASSERT_EQ(d.scene.obstacles.size(), 1u);
  const auto& o = d.scene.obstacles[0];
  EXPECT_EQ(o.shape, vleader::ObstacleShape::Cylinder);
  EXPECT_DOUBLE_EQ(o.radius, 0.5);
  EXPECT_DOUBLE_EQ(o.length, 2.0);
  EXPECT_DOUBLE_EQ(o.center.y(), 2.0);
  std::ofstream(dir / "scene.json")
      << R"({"obstacles":[{"name":"c","type":"cylinder","center":[3,2,1],"radius":0.5}]})";
  EXPECT_THROW(vr::readResultDirectory(dir.string()), vleader::InputError);
  fs::remove_all(dir);
}
