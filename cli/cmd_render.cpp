// `vleader render DIR [--width W --height H] [--format png|svg|pdf]`: redraws every figure of a
// result directory from its logs (no planning) into DIR/figures/. What is not given on the command line is the
// scenario's `render` settings as scene.json recorded them (so it redraws what `run` drew),
// else the built-in defaults.

#include <algorithm>
#include <filesystem>
#include <memory>

#include "command.hpp"
#include "vleader/common/figure_defaults.hpp"
#include "vleader/render/figures.hpp"
#include "vleader/render/result_data.hpp"

namespace vleader::cli {
namespace {

struct RenderArgs {
  std::string dir;
  int width = kFigureWidth;  // a scenario's render defaults: `run` drew the same
  int height = kFigureHeight;
  double azimuth = kFigureAzimuthDeg;
  double elevation = kFigureElevationDeg;
  int snapshots = 5;
  CLI::Option *width_opt = nullptr, *height_opt = nullptr, *azimuth_opt = nullptr, *elevation_opt = nullptr;
  std::string format = "png";
};

render::FigureOptions figureOptions(const RenderArgs& a, const render::ResultData& data) {
  render::FigureOptions opt;
  opt.width = a.width;
  opt.height = a.height;
  opt.azimuth_deg = a.azimuth;
  opt.elevation_deg = a.elevation;
  opt.snapshots = a.snapshots;
  opt.format = render::parseFigureFormat(a.format).value_or(render::FigureFormat::Png);
  if (const auto& r = data.scene.render) {
    if (a.width_opt->count() == 0) opt.width = r->width;
    if (a.height_opt->count() == 0) opt.height = r->height;
    if (a.azimuth_opt->count() == 0) opt.azimuth_deg = r->azimuth_deg;
    if (a.elevation_opt->count() == 0) opt.elevation_deg = r->elevation_deg;
    const auto has = [&](const char* v) {
      return std::find(r->views.begin(), r->views.end(), v) != r->views.end();
    };
    opt.flight_3d = has("perspective");
    opt.flight_top = has("top");
  }
  return opt;
}

VLEADER_COMMAND("render", "Redraw every figure of a result directory (no planning)", 30,
                [](CLI::App& sub, const GlobalOptions& g) -> std::function<int()> {
                  auto a = std::make_shared<RenderArgs>();
                  sub.add_option("dir", a->dir, "Result directory written by run or plan")->required();
                  a->width_opt =
                      sub.add_option("--width", a->width, "Figure width in pixels (default: the scenario's)")
                          ->check(CLI::Range(64, 8192))
                          ->capture_default_str();
                  a->height_opt = sub.add_option("--height", a->height,
                                                 "Figure height in pixels (default: the scenario's)")
                                      ->check(CLI::Range(64, 8192))
                                      ->capture_default_str();
                  a->azimuth_opt = sub.add_option("--azimuth", a->azimuth,
                                                  "3D camera azimuth [deg] (default: the scenario's)")
                                       ->capture_default_str();
                  a->elevation_opt = sub.add_option("--elevation", a->elevation,
                                                    "3D camera elevation [deg] (default: the scenario's)")
                                         ->check(CLI::Range(-89.0, 89.0))
                                         ->capture_default_str();
                  sub.add_option("--snapshots", a->snapshots, "Robot glyphs at this many times")
                      ->check(CLI::Range(0, 100))
                      ->capture_default_str();
                  sub.add_option("--format", a->format,
                                 "File format of the figures: png, or vector svg or pdf (3D views as images)")
                      ->check(CLI::IsMember({"png", "svg", "pdf"}))
                      ->capture_default_str();
                  return [a, &g]() {
                    const render::ResultData data = render::readResultDirectory(a->dir);
                    const render::FigureOptions opt = figureOptions(*a, data);
                    const auto out = (std::filesystem::path(a->dir) / "figures").string();
                    const auto files = render::renderResultFigures(data, opt, out);
                    for (const auto& f : files) info(g, "wrote " + f);
                    return int(kSuccess);
                  };
                });

}  // namespace
}  // namespace vleader::cli
