// Point-scene distance against N random convex hulls (docs/performance.md: <= 10 us median with 1000 hulls).
// Each hull is a yawed box given as its 8 corners, as in the thesis' maps; the hulls are spread over
// a 100 m x 100 m x 20 m region and the queries are random points of the same region.

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "vleader/scene/distance_field.hpp"

namespace {

std::vector<vleader::Obstacle> randomHulls(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> xy(-50.0, 50.0), z(0.0, 20.0), edge(0.5, 4.0),
      yaw(-3.14159, 3.14159);
  std::vector<vleader::Obstacle> hulls;
  hulls.reserve(n);
  for (int i = 0; i < n; ++i) {
    const auto box =
        vleader::makeBox("b", {xy(rng), xy(rng), z(rng)}, {edge(rng), edge(rng), edge(rng)}, yaw(rng));
    hulls.push_back(vleader::makeConvex("hull" + std::to_string(i), box.vertices()));
  }
  return hulls;
}

void BM_PointSceneDistance(benchmark::State& state) {
  std::mt19937 rng(42);
  const vleader::DistanceField field(randomHulls(static_cast<int>(state.range(0)), rng));
  std::uniform_real_distribution<double> xy(-50.0, 50.0), z(0.0, 20.0);
  std::vector<Eigen::Vector3d> queries(4096);
  for (auto& q : queries) q = Eigen::Vector3d(xy(rng), xy(rng), z(rng));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(field.query(queries[i++ & 4095]));
  }
}
BENCHMARK(BM_PointSceneDistance)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

// Same with the robot's sphere (radius 0.3 m), the planners' usual query.
void BM_SphereSceneDistance(benchmark::State& state) {
  std::mt19937 rng(42);
  const vleader::DistanceField field(randomHulls(static_cast<int>(state.range(0)), rng));
  std::uniform_real_distribution<double> xy(-50.0, 50.0), z(0.0, 20.0);
  std::vector<Eigen::Vector3d> queries(4096);
  for (auto& q : queries) q = Eigen::Vector3d(xy(rng), xy(rng), z(rng));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(field.query(queries[i++ & 4095], 0.3));
  }
}
BENCHMARK(BM_SphereSceneDistance)->Arg(1000)->Unit(benchmark::kMicrosecond);

// Round hulls (40 points on an ellipsoid, ~76 triangles): above the face-by-face limit, so this
// measures the GJK path of the narrow phase.
void BM_PointSceneDistanceRoundHulls(benchmark::State& state) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> xy(-50.0, 50.0), z(0.0, 20.0), edge(0.5, 4.0), u(-1.0, 1.0);
  std::vector<vleader::Obstacle> hulls;
  for (int i = 0; i < state.range(0); ++i) {
    const Eigen::Vector3d c(xy(rng), xy(rng), z(rng)), axes(edge(rng), edge(rng), edge(rng));
    std::vector<Eigen::Vector3d> pts;
    while (pts.size() < 40) {
      const Eigen::Vector3d d(u(rng), u(rng), u(rng));
      if (d.norm() > 0.1) pts.push_back(c + 0.5 * axes.cwiseProduct(d.normalized()));
    }
    hulls.push_back(vleader::makeConvex("round" + std::to_string(i), pts));
  }
  const vleader::DistanceField field(std::move(hulls));
  std::vector<Eigen::Vector3d> queries(4096);
  for (auto& q : queries) q = Eigen::Vector3d(xy(rng), xy(rng), z(rng));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(field.query(queries[i++ & 4095]));
  }
}
BENCHMARK(BM_PointSceneDistanceRoundHulls)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
