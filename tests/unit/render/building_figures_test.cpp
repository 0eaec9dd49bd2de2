// Figures of a flight in a building: a room under a ceiling, on a floor, with a wall and a door
// under a lintel, in a much larger storey. The top view is a section at the flight's height (the
// door open, floor and ceiling not washing the view), both views frame the flight rather than the
// storey, and the 3D view cuts away the ceiling and the walls' upper parts so the path is seen.

#include <gtest/gtest.h>

#include <filesystem>

#include "vleader/render/figures.hpp"
#include "vleader/render/image.hpp"
#include "vleader/render/result_data.hpp"

namespace vr = vleader::render;
namespace fs = std::filesystem;
using Eigen::Vector3d;

namespace {

// The translucent obstacle fill over white: red well above green and blue.
bool pink(const vr::Image& im, int x, int y) {
  const auto* p = im.pixel(x, y);
  return p[0] > p[1] + 25 && p[0] > p[2] + 25;
}

// The leader's blue (0.12, 0.34, 0.80) drawn over white or the panes, not behind pink layers.
bool leaderBlue(const vr::Image& im, int x, int y) {
  const auto* p = im.pixel(x, y);
  return std::abs(p[0] - 31) < 30 && std::abs(p[1] - 87) < 30 && std::abs(p[2] - 204) < 30;
}

template <class F>
double share(const vr::Image& im, F f) {
  int n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) n += f(im, x, y);
  return double(n) / (double(im.width) * im.height);
}

// A storey 40 × 30 m (floor, ceiling, outer walls 2.6 m high); the flight crosses a wall at x = 0
// through a door (y -0.5..0.5) under a lintel, at z = 1.2, from x = -4 to x = 4.
vr::ResultData building(bool with_building) {
  vr::ResultData d;
  d.scene.scenario = "building";
  d.scene.robot_radius = 0.15;
  d.scene.start = Vector3d(-4, 0, 1.2);
  d.scene.goal = Vector3d(4, 0, 1.2);
  if (with_building) {
    auto& o = d.scene.obstacles;
    o.push_back(vleader::makeBox("floor", {0, 0, -0.05}, {40, 30, 0.1}));
    o.push_back(vleader::makeBox("ceiling", {0, 0, 2.65}, {40, 30, 0.1}));
    o.push_back(vleader::makeBox("wall_south", {0, -4.75, 1.3}, {0.2, 8.5, 2.6}));
    o.push_back(vleader::makeBox("wall_north", {0, 4.75, 1.3}, {0.2, 8.5, 2.6}));
    o.push_back(vleader::makeBox("lintel", {0, 0, 2.3}, {0.2, 1.0, 0.6}));
    for (int s : {-1, 1}) {
      o.push_back(vleader::makeBox("outer_x", {20.0 * s, 0, 1.3}, {0.2, 30, 2.6}));
      o.push_back(vleader::makeBox("outer_y", {0, 15.0 * s, 1.3}, {40, 0.2, 2.6}));
      o.push_back(vleader::makeBox("room_wall", {0, 2.0 * s - 0.0, 1.3}, {9, 0.2, 2.6}));
    }
  }
  vr::RobotTrack leader{"leader", {}};
  for (int i = 0; i <= 80; ++i)
    leader.samples.push_back({0.1 * i, "leader", Vector3d(-4 + 0.1 * i, 0, 1.2), 0, 1, 0, 0});
  d.tracks.push_back(leader);
  return d;
}

vr::Image render(const vr::ResultData& d, bool perspective, const std::string& name) {
  vr::FigureOptions o;
  o.flight_3d = perspective;
  o.flight_top = !perspective;
  o.plan = o.objectives = o.leader_state = false;
  o.snapshots = 0;
  const fs::path dir = fs::temp_directory_path() / ("vleader_building_" + name);
  const auto files = vr::renderResultFigures(d, o, dir.string());
  EXPECT_EQ(files.size(), 1u);
  vr::Image im = vr::readPng(files.at(0));
  fs::remove_all(dir);
  return im;
}

}  // namespace

TEST(BuildingFigures, TheTopViewIsASectionAtFlightHeight) {
  const vr::Image im = render(building(true), false, "top");
  // Floor and ceiling span the view: drawn whole, they would fill it pink. Cut at the flight's
  // height only the walls remain: a few per cent of the image.
  EXPECT_LT(share(im, pink), 0.15);
  // The door is open: the leader's path is drawn in its own blue all the way through the wall.
  EXPECT_GT(share(im, leaderBlue), 0.0);
  // Framed on the flight (8 m of a 40 m storey): the path spans over half of the image's width.
  int x0 = im.width, x1 = -1;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (leaderBlue(im, x, y)) x0 = std::min(x0, x), x1 = std::max(x1, x);
  EXPECT_GT(x1 - x0, im.width / 2);
}

TEST(BuildingFigures, The3dViewCutsAwayWhatHidesTheFlight) {
  const vr::Image open = render(building(false), true, "open");
  const vr::Image inside = render(building(true), true, "inside");
  // Under a ceiling and between walls, drawn whole, the path would be behind two or more
  // translucent layers everywhere: no pixel of the leader's own blue. Cut away, at least half of
  // what the same flight shows in the open is seen (the walls' lower parts still hide some).
  const double seen_open = share(open, leaderBlue), seen_inside = share(inside, leaderBlue);
  ASSERT_GT(seen_open, 0.0);
  EXPECT_GT(seen_inside, 0.5 * seen_open);
  EXPECT_LT(share(inside, pink), 0.5);
}
