// `vleader render DIR [--width W --height H] [--format png|svg|pdf]`: redraws every figure of a
// result directory from its logs (no planning) into DIR/figures/.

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
  std::string format = "png";
};

VLEADER_COMMAND("render", "Redraw every figure of a result directory (no planning)", 30,
                [](CLI::App& sub, const GlobalOptions& g) -> std::function<int()> {
                  auto a = std::make_shared<RenderArgs>();
                  sub.add_option("dir", a->dir, "Result directory written by run or plan")->required();
                  sub.add_option("--width", a->width, "Figure width in pixels")
                      ->check(CLI::Range(64, 8192))
                      ->capture_default_str();
                  sub.add_option("--height", a->height, "Figure height in pixels")
                      ->check(CLI::Range(64, 8192))
                      ->capture_default_str();
                  sub.add_option("--azimuth", a->azimuth, "3D camera azimuth [deg]")->capture_default_str();
                  sub.add_option("--elevation", a->elevation, "3D camera elevation [deg]")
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
                    render::FigureOptions opt;
                    opt.width = a->width;
                    opt.height = a->height;
                    opt.azimuth_deg = a->azimuth;
                    opt.elevation_deg = a->elevation;
                    opt.snapshots = a->snapshots;
                    opt.format = render::parseFigureFormat(a->format).value_or(render::FigureFormat::Png);
                    const auto out = (std::filesystem::path(a->dir) / "figures").string();
                    const auto files = render::renderResultFigures(data, opt, out);
                    for (const auto& f : files) info(g, "wrote " + f);
                    return int(kSuccess);
                  };
                });

}  // namespace
}  // namespace vleader::cli
