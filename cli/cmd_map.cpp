// `vleader map MAP.yaml -o FIG.png [--slice Z]`: look at a map before flying in it: the preview
// (top view and 3D side by side), or with --slice a top-down section at height Z to choose a
// flight height, a start and a goal (docs/outputs.md).

#include <array>
#include <filesystem>
#include <memory>

#include "command.hpp"
#include "vleader/common/atomic_file.hpp"
#include "vleader/common/input_error.hpp"
#include "vleader/render/figures.hpp"
#include "vleader/scenarios/scenario_loader.hpp"

namespace vleader::cli {
namespace {

struct MapArgs {
  std::string map;
  std::string output;
  std::optional<double> slice;
  std::vector<double> range;
  int width = kFigureWidth;
  int height = kFigureHeight;
  double grid = 1.0;
};

int drawMap(const MapArgs& a, const GlobalOptions& g) {
  resolveOutputFile(a.output);  // a refused path is bad input before any drawing
  if (!a.range.empty() && (a.range[0] >= a.range[2] || a.range[1] >= a.range[3]))
    throw InputError({"", "--range"}, "need X0 < X1 and Y0 < Y1 (got " + std::to_string(a.range[0]) + " " +
                                          std::to_string(a.range[1]) + " " + std::to_string(a.range[2]) +
                                          " " + std::to_string(a.range[3]) + ")");
  const std::vector<Obstacle> obstacles =
      detectFileKind(a.map) == VleaderFileKind::Scenario ? loadScenario(a.map).obstacles : loadMap(a.map);
  const std::string name = std::filesystem::path(a.map).stem().string();
  if (!a.slice) {
    render::PreviewOptions po;
    po.title = name;
    po.width = a.width;
    po.height = a.height;
    render::renderMapPreview(obstacles, a.output, po);
    info(g, "map: preview of " + std::to_string(obstacles.size()) + " obstacles -> " + a.output);
    return kSuccess;
  }
  render::SliceOptions so;
  so.title = name;
  so.width = a.width;
  so.height = a.height;
  so.grid_step = a.grid;
  if (!a.range.empty()) so.range = std::array<double, 4>{a.range[0], a.range[1], a.range[2], a.range[3]};
  const int cut = render::renderMapSlice(obstacles, *a.slice, a.output, so);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", *a.slice);
  info(g, "map: section at z = " + std::string(buf) + " m cuts " + std::to_string(cut) + " of " +
              std::to_string(obstacles.size()) + " obstacles -> " + a.output);
  return kSuccess;
}

VLEADER_COMMAND(
    "map", "Draw a map: its preview, or a section at a height (--slice Z)", 45,
    [](CLI::App& sub, const GlobalOptions& g) -> std::function<int()> {
      auto a = std::make_shared<MapArgs>();
      sub.add_option("map", a->map, "Map file (YAML) or a scenario whose map to draw")->required();
      sub.add_option("-o,--output", a->output, "Figure to write (PNG)")->required();
      sub.add_option("--slice", a->slice, "[m] draw the section with the plane z = Z");
      sub.add_option("--range", a->range, "[m] X0 Y0 X1 Y1: the part of the map shown (default: all)")
          ->expected(4);
      sub.add_option("--grid", a->grid, "[m] grid step of a section (0: none)")
          ->check(CLI::Range(0.0, 1e6))
          ->capture_default_str();
      sub.add_option("--width", a->width, "Figure width in pixels")
          ->check(CLI::Range(64, 8192))
          ->capture_default_str();
      sub.add_option("--height", a->height, "Figure height in pixels")
          ->check(CLI::Range(64, 8192))
          ->capture_default_str();
      return [a, &g]() { return drawMap(*a, g); };
    });

}  // namespace
}  // namespace vleader::cli
