// Golden-image tests (docs/outputs.md): the fixture result directories under
// tests/golden/fixtures are rendered at 640x400 and compared with tests/golden/expected/*.png.
// Refresh after an intended change: VLEADER_UPDATE_GOLDEN=1 ./test_golden, then look at every
// changed PNG before committing it. On failure the actual and diff images are written to
// <build>/golden_failures/.

#include <gtest/gtest.h>

#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "vleader/render/figures.hpp"
#include "vleader/render/image.hpp"
#include "vleader/render/image_compare.hpp"
#include "vleader/render/result_data.hpp"

namespace vr = vleader::render;
namespace fs = std::filesystem;

namespace {

// VLEADER_UPDATE_GOLDEN=1 rewrites the golden files instead of comparing (the test reads it; the
// render library reads no environment).
bool updateGolden() {
  const char* env = std::getenv("VLEADER_UPDATE_GOLDEN");
  return env && *env && std::string(env) != "0";
}

const fs::path kGolden = VLEADER_GOLDEN_DIR;

// The goldens are made with Mesa llvmpipe of this distribution and are byte-identical on it, but
// another Mesa build may antialias edges differently: a few edge pixels may differ by up to 64,
// while the mean stays tiny. A changed colour or a moved element exceeds both.
constexpr vr::CompareThresholds kThresholds{64.0, 0.25};

fs::path outDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("vleader_golden_" + name);
  fs::remove_all(d);
  return d;
}

std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

vr::FigureOptions smallFigures() {
  vr::FigureOptions o;
  o.width = 640;
  o.height = 400;
  return o;
}

void compareAll(const std::string& fixture, const std::vector<std::string>& expected_names) {
  const auto data = vr::readResultDirectory((kGolden / "fixtures" / fixture).string());
  const fs::path out = outDir(fixture);
  const auto files = vr::renderResultFigures(data, smallFigures(), out.string());
  std::vector<std::string> names;
  for (const auto& f : files) names.push_back(fs::path(f).filename().string());
  EXPECT_EQ(names, expected_names);
  for (const auto& f : files) {
    const std::string golden =
        (kGolden / "expected" / (fixture + "_" + fs::path(f).filename().string())).string();
    const auto r = vr::compareWithGolden(vr::readPng(f), golden,
                                         (fs::current_path() / "golden_failures").string(), kThresholds,
                                         updateGolden());
    EXPECT_TRUE(r.passed) << r.message;
  }
  fs::remove_all(out);
}

}  // namespace

TEST(GoldenFigures, Flight) {
  compareAll("flight", {"flight_3d.png", "flight_top.png", "objectives.png", "leader_state.png"});
}

TEST(GoldenFigures, Plan) {
  compareAll("plan", {"flight_3d.png", "flight_top.png", "plan.png", "leader_state.png"});
}

TEST(GoldenFigures, MapPreview) {
  const auto data = vr::readResultDirectory((kGolden / "fixtures" / "flight").string());
  const fs::path out = outDir("preview");
  vr::PreviewOptions po;
  po.width = 640;
  po.height = 320;
  vr::renderMapPreview(data.scene.obstacles, (out / "preview.png").string(), po);
  const auto r = vr::compareWithGolden(vr::readPng((out / "preview.png").string()),
                                       (kGolden / "expected" / "map_preview.png").string(),
                                       (fs::current_path() / "golden_failures").string(), kThresholds,
                                       updateGolden());
  EXPECT_TRUE(r.passed) << r.message;
  fs::remove_all(out);
}

TEST(GoldenFigures, ByteIdenticalRunToRun) {
  const auto data = vr::readResultDirectory((kGolden / "fixtures" / "flight").string());
  const fs::path a = outDir("run_a"), b = outDir("run_b");
  const auto fa = vr::renderResultFigures(data, smallFigures(), a.string());
  const auto fb = vr::renderResultFigures(data, smallFigures(), b.string());
  ASSERT_EQ(fa.size(), fb.size());
  for (std::size_t i = 0; i < fa.size(); ++i) EXPECT_EQ(readBytes(fa[i]), readBytes(fb[i])) << fa[i];
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(GoldenFigures, RenderCommandOnMissingOrCorruptDirectoryExits2) {
  const fs::path bad = outDir("corrupt");
  fs::create_directories(bad);
  fs::copy(kGolden / "fixtures" / "plan", bad, fs::copy_options::recursive);
  std::ofstream(bad / "scene.json") << "{\"obstacles\": [ {\"type\": \"convex\", ";
  const std::string cmd =
      std::string(VLEADER_BINARY) + " render " + bad.string() + " 2>" + (bad / "err.txt").string();
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_NE(readBytes(bad / "err.txt").find("scene.json"), std::string::npos) << readBytes(bad / "err.txt");
  const std::string cmd2 =
      std::string(VLEADER_BINARY) + " render " + (bad / "nope").string() + " 2>/dev/null";
  EXPECT_EQ(WEXITSTATUS(std::system(cmd2.c_str())), 2);
  fs::remove_all(bad);
}

TEST(GoldenFigures, ByteIdenticalAcrossLlvmpipeThreadCounts) {
  const fs::path a = outDir("threads_1"), b = outDir("threads_4");
  fs::copy(kGolden / "fixtures" / "flight", a, fs::copy_options::recursive);
  fs::copy(kGolden / "fixtures" / "flight", b, fs::copy_options::recursive);
  const std::string bin = VLEADER_BINARY;
  ASSERT_EQ(std::system(("LP_NUM_THREADS=1 " + bin + " render " + a.string() +
                         " --width 640 --height 400 >/dev/null 2>&1")
                            .c_str()),
            0);
  ASSERT_EQ(std::system(("LP_NUM_THREADS=4 " + bin + " render " + b.string() +
                         " --width 640 --height 400 >/dev/null 2>&1")
                            .c_str()),
            0);
  for (const char* f : {"flight_3d.png", "flight_top.png", "objectives.png", "leader_state.png"})
    EXPECT_EQ(readBytes(a / "figures" / f), readBytes(b / "figures" / f)) << f;
  fs::remove_all(a);
  fs::remove_all(b);
}
