// SVG and PDF figures (docs/outputs.md "Figure formats"): the SVG is well-formed XML with strokes,
// circles and real text, the PDF is a PDF with its text, and both, rasterised at the figure's pixel
// size by an independent renderer (poppler's pdftocairo, librsvg's rsvg-convert), look like the PNG
// drawn with OpenGL from the same figure description. The tools come with scripts/setup; a test
// that needs one skips when it is absent.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "vleader/render/figures.hpp"
#include "vleader/render/image.hpp"
#include "vleader/render/image_compare.hpp"
#include "vleader/render/plot.hpp"
#include "vleader/render/result_data.hpp"
#include "vleader/render/stats_figures.hpp"

namespace vr = vleader::render;
namespace fs = std::filesystem;

namespace {

constexpr int kW = 1280, kH = 800;

fs::path outDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("vleader_vector_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool haveTool(const char* tool) {
  return std::system((std::string("command -v ") + tool + " > /dev/null 2>&1").c_str()) == 0;
}

vr::ResultData fixture(const std::string& name) {
  return vr::readResultDirectory((fs::path(VLEADER_GOLDEN_DIR) / "fixtures" / name).string());
}

std::vector<std::string> renderFixture(const std::string& name, vr::FigureFormat format, const fs::path& dir,
                                       int snapshots = 5) {
  vr::FigureOptions o;
  o.width = kW;
  o.height = kH;
  o.format = format;
  o.snapshots = snapshots;
  return vr::renderResultFigures(fixture(name), o, dir.string());
}

// A strict little XML reader: every tag closed in order, attributes quoted, one root. Counts the
// elements by name and collects the character data of <text> elements.
struct XmlSummary {
  bool well_formed = false;
  std::string error;
  std::string root;
  std::map<std::string, int> elements;
  std::vector<std::string> texts;
  std::map<std::string, std::string> root_attributes;
};

std::map<std::string, std::string> attributes(const std::string& tag, std::size_t from, bool& ok) {
  std::map<std::string, std::string> out;
  std::size_t i = from;
  while (true) {
    while (i < tag.size() && std::isspace(static_cast<unsigned char>(tag[i]))) ++i;
    if (i >= tag.size()) return out;
    const std::size_t eq = tag.find('=', i);
    if (eq == std::string::npos || eq + 1 >= tag.size() || (tag[eq + 1] != '"' && tag[eq + 1] != '\'')) {
      ok = false;
      return out;
    }
    const std::size_t close = tag.find(tag[eq + 1], eq + 2);
    if (close == std::string::npos) {
      ok = false;
      return out;
    }
    out[tag.substr(i, eq - i)] = tag.substr(eq + 2, close - eq - 2);
    i = close + 1;
  }
}

XmlSummary readXml(const std::string& doc) {
  XmlSummary s;
  std::vector<std::string> stack;
  std::size_t i = 0;
  bool in_text = false;
  std::string text;
  while ((i = doc.find('<', i)) != std::string::npos) {
    const std::size_t end = doc.find('>', i);
    if (end == std::string::npos) return s.error = "unterminated tag", s;
    std::string tag = doc.substr(i + 1, end - i - 1);
    const std::size_t next = end + 1;
    if (tag.rfind("?", 0) == 0 || tag.rfind("!", 0) == 0) {
      i = next;
      continue;
    }
    if (tag[0] == '/') {
      if (stack.empty() || stack.back() != tag.substr(1))
        return s.error = "mismatched </" + tag.substr(1) + ">", s;
      if (stack.back() == "text") s.texts.push_back(text), in_text = false;
      stack.pop_back();
    } else {
      const bool self_closing = tag.back() == '/';
      if (self_closing) tag.pop_back();
      const std::size_t name_end = std::min(tag.find_first_of(" \t\n"), tag.size());
      const std::string name = tag.substr(0, name_end);
      bool ok = true;
      auto attrs = attributes(tag, name_end, ok);
      if (!ok) return s.error = "bad attribute in <" + name + ">", s;
      if (stack.empty()) {
        if (!s.root.empty()) return s.error = "two roots", s;
        s.root = name;
        s.root_attributes = attrs;
      }
      ++s.elements[name];
      if (!self_closing) stack.push_back(name);
      if (name == "text" && !self_closing) in_text = true, text.clear();
    }
    const std::size_t lt = doc.find('<', next);
    if (in_text) text += doc.substr(next, lt == std::string::npos ? std::string::npos : lt - next);
    i = next;
  }
  s.well_formed = stack.empty() && !s.root.empty();
  if (!stack.empty()) s.error = "<" + stack.back() + "> not closed";
  return s;
}

bool containsText(const std::vector<std::string>& texts, const std::string& needle) {
  for (const auto& t : texts)
    if (t.find(needle) != std::string::npos) return true;
  return false;
}

// The PDF as poppler rasterises it (pdftocairo: poppler's cairo backend, exact-area antialiasing;
// pdftoppm's Splash backend snaps thin strokes to whole pixels) at the figure's pixel size.
vr::Image pdfToImage(const fs::path& pdf) {
  const fs::path prefix = pdf.parent_path() / (pdf.stem().string() + "_poppler");
  const std::string cmd = "pdftocairo -png -singlefile -scale-to-x " + std::to_string(kW) + " -scale-to-y " +
                          std::to_string(kH) + " '" + pdf.string() + "' '" + prefix.string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return vr::readPng(prefix.string() + ".png");
}

vr::Image svgToImage(const fs::path& svg) {
  const fs::path png = svg.parent_path() / (svg.stem().string() + "_rsvg.png");
  const std::string cmd = "rsvg-convert -w " + std::to_string(kW) + " -h " + std::to_string(kH) + " -o '" +
                          png.string() + "' '" + svg.string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return vr::readPng(png.string());
}

// The average of each k×k block of pixels.
vr::Image blocks(const vr::Image& a, int k) {
  vr::Image out(a.width / k, a.height / k);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 4; ++c) {
        int sum = 0;
        for (int j = 0; j < k; ++j)
          for (int i = 0; i < k; ++i) sum += a.pixel(x * k + i, y * k + j)[c];
        out.pixel(x, y)[c] = std::uint8_t((sum + k * k / 2) / (k * k));
      }
  return out;
}

// The golden comparator, on 8×8-pixel blocks. At full resolution a vector figure rasterised by
// another renderer differs from the PNG along every edge although nothing moved: the PNG's glyphs
// are FreeType's hinted bitmaps and its edges 4× multisampled, poppler and librsvg draw unhinted
// outlines with exact-area coverage (the largest delta is 255 on every figure, the mean 1-2.7).
// Averaged over 8×8 blocks (a 1280×800 figure becomes 160×100, finer than a legend swatch or a
// robot glyph) those edge differences mostly cancel, while an element moved, missing or recoloured
// changes its block as a whole. Measured on the fixtures' eight figures at 1280×800: largest block
// delta 42-58 and mean <= 0.85 for both PDF and SVG (largest 78, mean <= 0.79 on the rotation maneuver's
// 1600×1000 figures); the control below (robots drawn at other times) 180. Thresholds: largest
// block delta 96, mean 1.5 — room for another poppler or librsvg, well below the control.
constexpr int kBlock = 8;
constexpr vr::CompareThresholds kPdfThresholds{96.0, 1.5};
constexpr vr::CompareThresholds kSvgThresholds = kPdfThresholds;

vr::CompareResult compareBlocks(const vr::Image& actual, const vr::Image& expected,
                                const vr::CompareThresholds& t) {
  return vr::compareImages(blocks(actual, kBlock), blocks(expected, kBlock), t);
}

}  // namespace

TEST(VectorFigures, SvgIsWellFormedWithStrokesCirclesAndText) {
  const fs::path dir = outDir("svg");
  const auto files = renderFixture("flight", vr::FigureFormat::Svg, dir);
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(fs::path(files[1]).filename(), "flight_top.svg");
  const XmlSummary top = readXml(slurp(files[1]));
  ASSERT_TRUE(top.well_formed) << top.error;
  EXPECT_EQ(top.root, "svg");
  EXPECT_EQ(top.root_attributes.at("width"), std::to_string(kW));
  EXPECT_EQ(top.root_attributes.at("viewBox"), "0 0 1280 800");
  // Lines as strokes: each robot's path is one <polyline>, not hundreds of triangles.
  const auto data = fixture("flight");
  EXPECT_GE(top.elements.count("polyline") ? top.elements.at("polyline") : 0, int(data.tracks.size()));
  EXPECT_LT(top.elements.at("polygon") + top.elements.at("polyline"), 2000);
  EXPECT_GE(top.elements.at("circle"), 1);     // the goal tolerance, the rotor rings are polylines
  EXPECT_EQ(top.elements.count("image"), 0u);  // a top view has no raster part
  EXPECT_GE(top.elements.at("clipPath"), 1);   // the plot area
  EXPECT_TRUE(containsText(top.texts, "Formation flight, top view")) << "title missing";
  EXPECT_TRUE(containsText(top.texts, "x [m]"));
  EXPECT_TRUE(containsText(top.texts, "leader"));  // the legend
  EXPECT_GE(top.elements.at("text"), 15);          // title, legend, ticks, axis labels
  // The 3D view: its drawing one embedded PNG, its words still text.
  const XmlSummary persp = readXml(slurp(files[0]));
  ASSERT_TRUE(persp.well_formed) << persp.error;
  EXPECT_EQ(persp.elements.at("image"), 1);
  EXPECT_TRUE(containsText(persp.texts, "Formation flight, 3D view"));
  EXPECT_TRUE(containsText(persp.texts, "z [m]"));
  for (const auto& f : files) EXPECT_TRUE(readXml(slurp(f)).well_formed) << f;
  fs::remove_all(dir);
}

TEST(VectorFigures, PdfIsAPdfWithItsText) {
  const fs::path dir = outDir("pdf");
  const auto files = renderFixture("plan", vr::FigureFormat::Pdf, dir);
  ASSERT_FALSE(files.empty());
  for (const auto& f : files) {
    const std::string pdf = slurp(f);
    EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u) << f;
    EXPECT_NE(pdf.find("%%EOF", pdf.size() - 16), std::string::npos) << f << ": no trailer";
    EXPECT_NE(pdf.find("/FontFile2"), std::string::npos) << f << ": no embedded TrueType font";
  }
  if (!haveTool("pdftotext") || !haveTool("pdfinfo")) GTEST_SKIP() << "poppler-utils not installed";
  for (const auto& f : files) {
    const fs::path txt = fs::path(f).replace_extension(".txt");
    ASSERT_EQ(std::system(("pdftotext -q '" + f + "' '" + txt.string() + "'").c_str()), 0) << f;
    const fs::path info = fs::path(f).replace_extension(".info");
    ASSERT_EQ(std::system(("pdfinfo '" + f + "' > '" + info.string() + "'").c_str()), 0) << f;
    // 1280 × 800 px at 96 px per inch: 960 × 600 pt.
    EXPECT_NE(slurp(info).find("960 x 600 pts"), std::string::npos) << slurp(info);
  }
  EXPECT_NE(slurp(dir / "plan.txt").find("Initial and optimised leader trajectory"), std::string::npos);
  // Drawn again, the same bytes: no date or random name in the file.
  const auto again = renderFixture("plan", vr::FigureFormat::Pdf, dir / "again");
  for (std::size_t i = 0; i < files.size(); ++i) EXPECT_EQ(slurp(files[i]), slurp(again[i])) << files[i];
  EXPECT_NE(slurp(dir / "leader_state.txt").find("leader's velocity"), std::string::npos);
  fs::remove_all(dir);
}

// Every 2D figure of both fixtures and the 3D ones (an embedded image), rasterised by poppler and
// librsvg, against the PNG.
TEST(VectorFigures, PdfAndSvgRasterisedMatchThePng) {
  if (!haveTool("pdftocairo") || !haveTool("rsvg-convert"))
    GTEST_SKIP() << "pdftocairo (poppler-utils) or rsvg-convert (librsvg2-bin) not installed";
  for (const std::string name : {"flight", "plan"}) {
    const fs::path dir = outDir("match_" + name);
    const auto png = renderFixture(name, vr::FigureFormat::Png, dir / "png");
    const auto pdf = renderFixture(name, vr::FigureFormat::Pdf, dir / "pdf");
    const auto svg = renderFixture(name, vr::FigureFormat::Svg, dir / "svg");
    ASSERT_EQ(png.size(), pdf.size());
    ASSERT_EQ(png.size(), svg.size());
    for (std::size_t i = 0; i < png.size(); ++i) {
      const vr::Image expected = vr::readPng(png[i]);
      const auto p = compareBlocks(pdfToImage(pdf[i]), expected, kPdfThresholds);
      EXPECT_TRUE(p.passed) << pdf[i] << ": " << p.message;
      const auto s = compareBlocks(svgToImage(svg[i]), expected, kSvgThresholds);
      EXPECT_TRUE(s.passed) << svg[i] << ": " << s.message;
      std::printf("%s: PDF mean %.3f max %.0f, SVG mean %.3f max %.0f\n", png[i].c_str(), p.mean_delta,
                  p.max_delta, s.mean_delta, s.max_delta);
    }
    fs::remove_all(dir);
  }
}

// The control: the thresholds tell figures apart. The same flight with its robots drawn at other
// times (2 snapshots instead of 5) must not pass against the PNG.
TEST(VectorFigures, AnotherDrawingDoesNotMatch) {
  if (!haveTool("pdftocairo") || !haveTool("rsvg-convert"))
    GTEST_SKIP() << "pdftocairo (poppler-utils) or rsvg-convert (librsvg2-bin) not installed";
  const fs::path dir = outDir("control");
  const auto png = renderFixture("flight", vr::FigureFormat::Png, dir / "png", 5);
  const auto pdf = renderFixture("flight", vr::FigureFormat::Pdf, dir / "pdf", 2);
  const auto svg = renderFixture("flight", vr::FigureFormat::Svg, dir / "svg", 2);
  const vr::Image expected = vr::readPng(png[1]);
  const auto p = compareBlocks(pdfToImage(pdf[1]), expected, kPdfThresholds);
  EXPECT_FALSE(p.passed) << "flight_top.pdf with 2 snapshots passed against 5: " << p.message;
  const auto s = compareBlocks(svgToImage(svg[1]), expected, kSvgThresholds);
  EXPECT_FALSE(s.passed) << "flight_top.svg with 2 snapshots passed against 5: " << s.message;
  std::printf("control: PDF max %.0f mean %.3f, SVG max %.0f mean %.3f\n", p.max_delta, p.mean_delta,
              s.max_delta, s.mean_delta);
  fs::remove_all(dir);
}

TEST(VectorFigures, StatisticsBoxPlotsInEveryFormat) {
  const fs::path dir = outDir("stats");
  std::vector<vleader::StatsRunResult> runs;
  for (int w = 0; w < 3; ++w)
    for (int i = 0; i < 30; ++i) {
      vleader::StatsRunResult r;
      r.run = i;
      r.weight = 25.0 * (w + 1);
      r.feasible = true;
      r.min_obstacle_distance = 1.0 + 0.01 * i - 0.1 * w + (i == 3 ? 0.6 : 0);
      r.time_of_flight = 40 + i % 7 + w;
      r.curvature = 0.5 + 0.02 * i + 0.3 * w;
      runs.push_back(r);
    }
  const std::vector<double> weights{25, 50, 75};
  const auto png = vr::writeStatsBoxPlots(dir.string(), runs, weights, vr::FigureFormat::Png);
  const auto svg = vr::writeStatsBoxPlots(dir.string(), runs, weights, vr::FigureFormat::Svg);
  const auto pdf = vr::writeStatsBoxPlots(dir.string(), runs, weights, vr::FigureFormat::Pdf);
  ASSERT_EQ(svg.size(), 3u);
  EXPECT_EQ(fs::path(svg[2]).filename(), "box_curvature.svg");
  EXPECT_EQ(fs::path(pdf[2]).filename(), "box_curvature.pdf");
  const XmlSummary s = readXml(slurp(svg[2]));
  ASSERT_TRUE(s.well_formed) << s.error;
  EXPECT_TRUE(containsText(s.texts, "Trajectory curvature"));
  EXPECT_TRUE(containsText(s.texts, "75"));  // a weight under its box
  // Dashed whiskers stay dashed strokes.
  EXPECT_NE(slurp(svg[2]).find("stroke-dasharray"), std::string::npos);
  EXPECT_EQ(slurp(pdf[2]).rfind("%PDF-", 0), 0u);
  for (const auto& f : png) EXPECT_EQ(vr::readPng(f).width, 1280);
  fs::remove_all(dir);
}
