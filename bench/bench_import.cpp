// docs/performance.md: import of osrf_first_office.dae <= 10 s (Release, one core).

#include <benchmark/benchmark.h>

#include <string>

#include "vleader/importers/mesh_import.hpp"

namespace {

void importMeshFile(benchmark::State& state, const std::string& file) {
  const std::string path = std::string(VLEADER_TEST_DATA) + "/meshes/" + file;
  vleader::ImportResult r;
  for (auto _ : state) {
    r = vleader::importMesh(path);
    benchmark::DoNotOptimize(r.obstacles.data());
  }
  state.counters["obstacles"] = double(r.obstacles.size());
  state.counters["triangles"] = double(r.input_triangles);
  state.counters["worst_gap_m"] = r.worst_uncovered_distance;
}

BENCHMARK_CAPTURE(importMeshFile, osrf_first_office, std::string("osrf_first_office.dae"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(importMeshFile, aws_house_wall_b, std::string("aws_house_wall_b.dae"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(importMeshFile, nist_maze_wall_240, std::string("nist_maze_wall_240.dae"))
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
