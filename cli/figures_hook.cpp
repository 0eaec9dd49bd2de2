#include "figures_hook.hpp"

#include "vleader/render/figures.hpp"

namespace vleader::cli {

int renderFiguresFor(const std::string& dir, const RenderSpec& spec, const GlobalOptions& g) {
  render::FigureOptions o;
  o.width = spec.width;
  o.height = spec.height;
  o.azimuth_deg = spec.azimuth_deg;
  o.elevation_deg = spec.elevation_deg;
  // The loader accepted only png, svg and pdf.
  o.format = render::parseFigureFormat(spec.format).value_or(render::FigureFormat::Png);
  const auto has = [&](const char* v) {
    for (const auto& s : spec.views)
      if (s == v) return true;
    return false;
  };
  o.flight_3d = has("perspective");
  o.flight_top = has("top");
  const auto data = render::readResultDirectory(dir);
  const auto written = render::renderResultFigures(data, o, dir + "/figures");
  info(g, "figures: " + std::to_string(written.size()) + " written to " + dir + "/figures/");
  return static_cast<int>(written.size());
}

}  // namespace vleader::cli
