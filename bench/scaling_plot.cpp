// Draws docs/figures/scaling.png from the CSV scripts/scaling-benchmark writes: CPU per simulated
// second against the formation size and against the map size, and peak memory against the map
// size (the generated cases of bench_scaling.cpp).
//   scaling_plot CASES.csv OUT.png

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "vleader/render/plot.hpp"

namespace {

struct Case {
  std::string name;
  double followers = 0, obstacles = 0, cpu_per_sim_s = 0, peak_mb = 0, wall_per_sim_s = 0;
};

std::vector<Case> readCases(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<Case> cases;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<std::string> f;
    for (std::string v; std::getline(ss, v, ',');) f.push_back(v);
    if (f.size() < 10) continue;
    cases.push_back({f[0], std::stod(f[1]), std::stod(f[2]), std::stod(f[4]), std::stod(f[6]), std::stod(f[9])});
  }
  return cases;
}

// The generated cases whose name holds `fixed` and ends in `tail` (e.g. "pillars:100/", "length_m:20"), as (x, y).
vleader::render::Series series(const std::vector<Case>& cases, const std::string& fixed, const std::string& tail,
                               double (*x)(const Case&),
                               double (*y)(const Case&), int colour, const std::string& label = "") {
  vleader::render::Series s;
  s.label = label;
  s.color = vleader::render::colors::series(colour);
  s.marker = vleader::render::MarkerShape::FilledCircle;
  for (const Case& c : cases)
    if (c.name.rfind("GeneratedFlight", 0) == 0 && c.name.find(fixed) != std::string::npos &&
        c.name.size() >= tail.size() && c.name.compare(c.name.size() - tail.size(), tail.size(), tail) == 0) {
      s.x.push_back(x(c));
      s.y.push_back(y(c));
    }
  return s;
}

// A panel, its y axis from zero: the panels compare growth, not offsets.
vleader::render::LinePlot plot(const std::string& title, const std::string& x_label, const std::string& y_label,
                               std::vector<vleader::render::Series> series) {
  vleader::render::LinePlot p;
  p.title = title;
  p.x_label = x_label;
  p.y_label = y_label;
  p.legend = series.size() > 1;
  double top = 0.0;
  for (const auto& s : series)
    for (double v : s.y) top = std::max(top, v);
  p.y_range = std::make_pair(0.0, 1.1 * top);
  p.series = std::move(series);
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: scaling_plot CASES.csv OUT.png\n");
    return 2;
  }
  namespace vr = vleader::render;
  const std::vector<Case> cases = readCases(argv[1]);
  const auto followers = [](const Case& c) { return c.followers; };
  const auto log_obstacles = [](const Case& c) { return std::log10(c.obstacles); };
  const auto obstacles = [](const Case& c) { return c.obstacles; };
  const auto cpu = [](const Case& c) { return c.cpu_per_sim_s; };
  const auto wall = [](const Case& c) { return c.wall_per_sim_s; };
  const auto memory = [](const Case& c) { return c.peak_mb; };
  const std::string cpu_label = "CPU per simulated second [s]";
  const vr::LinePlot panels[] = {
      plot("Formation size (100 pillars, 20 m)", "followers", "seconds per simulated second",
           {series(cases, "pillars:100/length_m:20/", "threads:1", followers, cpu, 0, "CPU, one thread"),
            series(cases, "pillars:100/length_m:20/", "threads:2", followers, wall, 1, "wall, two threads")}),
      plot("Map size (4 followers, 20 m)", "log10 obstacles", cpu_label,
           {series(cases, "followers:4/", "length_m:20/threads:1", log_obstacles, cpu, 0)}),
      plot("Peak memory (4 followers, 20 m)", "obstacles", "peak resident memory [MB]",
           {series(cases, "followers:4/", "length_m:20/threads:1", obstacles, memory, 2)})};
  vr::FigureSpec f;
  f.width = 1800;
  f.height = 600;
  f.columns = 3;
  f.title = "Closed-loop flight cost against size (bench_scaling)";
  f.panels.assign(std::begin(panels), std::end(panels));
  vr::writeFigure(f, argv[2]);
  return 0;
}
