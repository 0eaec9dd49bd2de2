// One 1920x1080 flight figure (the 3D view of the golden "flight" fixture), render + PNG write:
// docs/performance.md target <= 1 s. The OSMesa context is created once per process (first iteration).

#include <benchmark/benchmark.h>

#include <filesystem>

#include "vleader/render/figures.hpp"
#include "vleader/render/result_data.hpp"

namespace vr = vleader::render;
namespace fs = std::filesystem;

static void BM_FlightFigure1080p(benchmark::State& state) {
  const fs::path fixture = fs::path(VLEADER_TEST_DATA).parent_path() / "golden" / "fixtures" / "flight";
  const auto data = vr::readResultDirectory(fixture.string());
  vr::FigureOptions o;
  o.width = 1920;
  o.height = 1080;
  o.flight_top = false;
  o.plan = o.objectives = o.leader_state = false;  // only flight_3d.png
  const fs::path out = fs::temp_directory_path() / "vleader_bench_render";
  for (auto _ : state) {
    const auto files = vr::renderResultFigures(data, o, out.string());
    benchmark::DoNotOptimize(files.data());
  }
  fs::remove_all(out);
}
BENCHMARK(BM_FlightFigure1080p)->Unit(benchmark::kMillisecond)->MinTime(3.0);

BENCHMARK_MAIN();
