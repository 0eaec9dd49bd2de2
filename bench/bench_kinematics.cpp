// Sampling a 30-element trajectory with the exact derivatives of every sample.

#include <benchmark/benchmark.h>

#include <cmath>

#include "vleader/planner/kinematics.hpp"

namespace {

std::vector<vleader::ControlElement> thirtyElements() {
  std::vector<vleader::ControlElement> e;
  for (int j = 0; j < 30; ++j)
    e.push_back({j % 7 == 3 ? 0.8 : 0.0, 0.6 + 0.01 * j, 0.05 * std::sin(j), 0.3 * std::cos(0.7 * j),
                 0.25 + 0.05 * j});
  return e;
}

void BM_SampleWithJacobian(benchmark::State& state) {
  const auto elements = thirtyElements();
  vleader::MigrationModel m;
  m.center_offset = {-0.6, 0.0};
  vleader::SamplingOptions o;
  o.samples_per_element = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const auto s = vleader::sampleTrajectory(vleader::Pose{{0, 0, 1.5}, 0.0}, elements, m, o);
    benchmark::DoNotOptimize(s.jacobian.data());
  }
  state.counters["samples"] = 30 * o.samples_per_element + 1;
}
BENCHMARK(BM_SampleWithJacobian)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);

void BM_SampleOnly(benchmark::State& state) {
  const auto elements = thirtyElements();
  vleader::MigrationModel m;
  m.center_offset = {-0.6, 0.0};
  vleader::SamplingOptions o;
  o.samples_per_element = 8;
  o.jacobian = false;
  for (auto _ : state) {
    const auto s = vleader::sampleTrajectory(vleader::Pose{{0, 0, 1.5}, 0.0}, elements, m, o);
    benchmark::DoNotOptimize(s.poses.data());
  }
}
BENCHMARK(BM_SampleOnly)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
