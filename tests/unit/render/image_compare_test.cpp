#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "vleader/render/image_compare.hpp"
#include "vleader/render/plot.hpp"

namespace vr = vleader::render;
namespace fs = std::filesystem;

namespace {

// A small scene rendered through the real pipeline: one obstacle, one path; the obstacle's
// fill colour can be changed deliberately (alpha 0 keeps the thesis red).
vr::Image scene(vr::Color obstacle_fill) {
  vr::FigureSpec f;
  f.width = 320;
  f.height = 200;
  vr::MapView m;
  m.legend = false;
  vleader::Obstacle o;
  o.shape = vleader::ObstacleShape::Box;
  o.center = {2, 1, 1};
  o.size = {2, 1.5, 2};
  m.obstacles.push_back(o);
  vr::MapPath p;
  p.points = {{0, 0, 1}, {4, 3, 1}};
  m.paths.push_back(p);
  if (obstacle_fill.a > 0) m.obstacle_fill = obstacle_fill;
  f.panels.push_back(m);
  return vr::renderFigure(f);
}

}  // namespace

TEST(ImageCompare, IdenticalImagesPass) {
  vr::Image a(16, 8, 200);
  const auto r = vr::compareImages(a, a, {0, 0});
  EXPECT_TRUE(r.passed) << r.message;
  EXPECT_EQ(r.max_delta, 0);
  EXPECT_EQ(r.differing_pixels, 0);
}

TEST(ImageCompare, OnePixelSlightDifferencePassesUnderThresholds) {
  vr::Image a(64, 64, 255), b = a;
  b.pixel(10, 20)[1] = 245;  // one pixel, one channel, off by 10
  const auto r = vr::compareImages(b, a, {16, 0.01});
  EXPECT_TRUE(r.passed) << r.message;
  EXPECT_EQ(r.max_delta, 10);
  EXPECT_EQ(r.differing_pixels, 1);
  EXPECT_NEAR(r.mean_delta, 10.0 / (64 * 64), 1e-12);
  EXPECT_FALSE(vr::compareImages(b, a, {9, 1}).passed);  // the max threshold alone fails it
}

TEST(ImageCompare, SizeMismatchFails) {
  const auto r = vr::compareImages(vr::Image(4, 4), vr::Image(4, 5), {255, 255});
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(r.size_mismatch);
}

TEST(ImageCompare, RenderedSceneIsDeterministic) {
  const vr::Image a = scene({0, 0, 0, 0}), b = scene({0, 0, 0, 0});
  EXPECT_EQ(a.rgba, b.rgba);
}

TEST(ImageCompare, RecolouredObstacleFails) {
  const vr::Image golden = scene({0, 0, 0, 0});
  const vr::Image recoloured = scene({0.2f, 0.7f, 0.2f, 0.3f});  // obstacle green instead of red
  ASSERT_NE(golden.rgba, recoloured.rgba) << "the recolouring found no obstacle pixels";
  // The thresholds the golden tests use.
  const auto r = vr::compareImages(recoloured, golden, {48, 0.5});
  EXPECT_FALSE(r.passed) << r.message;
  EXPECT_GT(r.max_delta, 48);
}

TEST(ImageCompare, GoldenWorkflowWritesActualAndDiff) {
  const fs::path dir = fs::temp_directory_path() / "vleader_compare_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  vr::Image a(32, 32, 255), b = a;
  for (int x = 0; x < 32; ++x) b.pixel(x, 5)[0] = 0;
  vr::writePng(a, (dir / "g.png").string());
  const auto ok = vr::compareWithGolden(a, (dir / "g.png").string(), (dir / "fail").string(), {0, 0});
  EXPECT_TRUE(ok.passed) << ok.message;
  const auto bad = vr::compareWithGolden(b, (dir / "g.png").string(), (dir / "fail").string(), {10, 1});
  EXPECT_FALSE(bad.passed);
  EXPECT_TRUE(fs::exists(dir / "fail" / "g.actual.png"));
  EXPECT_TRUE(fs::exists(dir / "fail" / "g.diff.png"));
  EXPECT_NE(bad.message.find("g.diff.png"), std::string::npos) << bad.message;
  const auto missing = vr::compareWithGolden(a, (dir / "none.png").string(), (dir / "fail").string(), {0, 0});
  EXPECT_FALSE(missing.passed);
  EXPECT_NE(missing.message.find("update the golden files"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Png, RoundTrip) {
  const fs::path p = fs::temp_directory_path() / "vleader_png_roundtrip.png";
  vr::Image a(7, 3, 0);
  for (std::size_t i = 0; i < a.rgba.size(); ++i) a.rgba[i] = std::uint8_t(i * 13);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 7; ++x) a.pixel(x, y)[3] = 255;
  vr::writePng(a, p.string());
  const vr::Image b = vr::readPng(p.string());
  EXPECT_EQ(a.rgba, b.rgba);
  fs::remove(p);
}
