// Every figure of the fixture results renders at a small and a large size, and the figure API
// skips what the data does not allow. VLEADER_KEEP_FIGURES=DIR keeps the PNGs for inspection.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "vleader/render/figures.hpp"
#include "vleader/render/image.hpp"
#include "vleader/render/plot.hpp"
#include "vleader/render/result_data.hpp"

namespace vr = vleader::render;
namespace fs = std::filesystem;

namespace {

fs::path outRoot() {
  if (const char* keep = std::getenv("VLEADER_KEEP_FIGURES"); keep && *keep) return keep;
  return fs::temp_directory_path() / "vleader_render_figures";
}

bool keep() {
  const char* k = std::getenv("VLEADER_KEEP_FIGURES");
  return k && *k;
}

}  // namespace

class FixtureFigures : public ::testing::TestWithParam<std::tuple<std::string, int, int>> {};

TEST_P(FixtureFigures, RenderAll) {
  const auto& [fixture, w, h] = GetParam();
  const auto data = vr::readResultDirectory((fs::path(VLEADER_GOLDEN_DIR) / "fixtures" / fixture).string());
  vr::FigureOptions o;
  o.width = w;
  o.height = h;
  const fs::path out = outRoot() / (fixture + "_" + std::to_string(w));
  const auto files = vr::renderResultFigures(data, o, out.string());
  EXPECT_EQ(files.size(), 4u);
  for (const auto& f : files) {
    const auto img = vr::readPng(f);
    EXPECT_EQ(img.width, w);
    EXPECT_EQ(img.height, h);
  }
  if (!keep()) fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(Sizes, FixtureFigures,
                         ::testing::Values(std::make_tuple("flight", 640, 400),
                                           std::make_tuple("flight", 1920, 1080),
                                           std::make_tuple("plan", 640, 400),
                                           std::make_tuple("plan", 1920, 1080)));

TEST(Figures, WithoutOptionalFilesOnlyTheFlightViews) {
  vr::ResultData d;
  vr::RobotTrack f1;
  f1.robot = "f1";
  for (int i = 0; i < 10; ++i) {
    vleader::TrajectoryRow s;
    s.t = i;
    s.position = {double(i), 0.5 * i, 1};
    f1.samples.push_back(s);
  }
  d.tracks.push_back(f1);
  const fs::path out = outRoot() / "no_leader";
  vr::FigureOptions o;
  o.width = 320;
  o.height = 200;
  const auto files = vr::renderResultFigures(d, o, out.string());
  ASSERT_EQ(files.size(), 2u);  // no leader: no leader_state; no objectives, no initial
  EXPECT_EQ(fs::path(files[0]).filename(), "flight_3d.png");
  if (!keep()) fs::remove_all(out);
}

TEST(Figures, StatisticsPrimitives) {
  // Box plots and a grid of top-view example panels, as the statistics figures use them.
  vr::FigureSpec f;
  f.width = 1200;
  f.height = 700;
  f.title = "Statistics primitives";
  f.columns = 3;
  vr::BoxPlot b;
  b.title = "Minimal distance to obstacles";
  b.x_label = "objective weight [-]";
  b.y_label = "distance [m]";
  for (int g = 0; g < 7; ++g) {
    vr::BoxGroup grp;
    grp.label = std::to_string(g * 25);
    for (int i = 0; i < 60; ++i)
      grp.values.push_back(1.2 - 0.02 * g + 0.1 * std::sin(i * 1.7 + g) + (i == 7 ? 0.5 : 0));
    b.groups.push_back(grp);
  }
  f.panels.push_back(b);
  for (int k = 0; k < 2; ++k) {
    vr::MapView m;
    m.title = "example " + std::to_string(k + 1);
    m.obstacles.push_back(vleader::Obstacle{});
    m.obstacles.back().shape = vleader::ObstacleShape::Box;
    m.obstacles.back().center = {4.0 + k, 1.0, 1.5};
    m.obstacles.back().size = {1.5, 1.5, 3};
    m.paths.push_back(
        {"initial", {{0, 0, 1.5}, {4, -1, 1.5}, {8, 2, 1.5}}, vr::colors::kInitial, 2, vr::LineStyle::Solid});
    m.paths.push_back({"optimised",
                       {{0, 0, 1.5}, {4, -1.5, 1.5}, {8, 2, 1.5}},
                       vr::colors::kOptimised,
                       2,
                       vr::LineStyle::Solid});
    m.legend = k == 0;
    f.panels.push_back(m);
  }
  vr::LinePlot lp;
  lp.title = "line plot";
  lp.x_label = "t [s]";
  lp.y_label = "value [-]";
  for (int s = 0; s < 3; ++s) {
    vr::Series se;
    se.label = "series " + std::to_string(s);
    se.color = vr::colors::series(s);
    for (int i = 0; i <= 50; ++i) {
      se.x.push_back(i * 0.2);
      se.y.push_back(std::sin(i * 0.2 + s) * (s + 1));
    }
    lp.series.push_back(se);
  }
  lp.vertical_lines.push_back({3.0, "maneuver", vr::colors::kGrey, vr::LineStyle::Dashed});
  f.panels.push_back(lp);
  vr::MapView p3;
  p3.title = "3D";
  p3.perspective = true;
  p3.obstacles.push_back(vleader::Obstacle{});
  p3.obstacles.back().shape = vleader::ObstacleShape::Sphere;
  p3.obstacles.back().center = {2, 2, 1};
  p3.obstacles.back().radius = 1;
  p3.legend = false;
  f.panels.push_back(p3);
  const fs::path out = outRoot() / "primitives.png";
  vr::writeFigure(f, out.string());
  EXPECT_EQ(vr::readPng(out.string()).width, 1200);
  if (!keep()) fs::remove(out);
}
