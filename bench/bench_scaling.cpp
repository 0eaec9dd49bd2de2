// How a closed-loop flight scales (docs/performance.md, "Scaling"): generated formations of 4, 10,
// 25 and 50 followers, maps of 100, 1 000 and 10 000 pillars beside the path, straight flights of
// 20 m and 200 m, and the shipped corridor and 6.5 flights. Each case is one whole `vleader run`
// flight (scenarioFlightSetup + flyFormation, no files); the counters say what a user plans with:
//   cpu_per_sim_s   CPU seconds per simulated second (1 / the real-time factor on one core)
//   realtime        simulated seconds per CPU second
//   peak_rss_mb     the process' peak resident memory so far (run one case per process for a
//                   clean figure: scripts/scaling-benchmark does)
//   success         1 when the flight reached its goal (the scenario's own judgement)
// Run: taskset -c 1 ./build/bench/bench_scaling --benchmark_filter=... (one core).

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>

#include "vleader/scenarios/scenario_flight.hpp"
#include "vleader/scenarios/scenario_loader.hpp"

namespace {

using namespace vleader;

constexpr double kSpacing = 0.8;       // [m] between neighbouring followers (p and q)
constexpr double kPillarPitch = 2.5;   // [m] between pillar centres
constexpr double kCorridorMargin = 3;  // [m] from the formation's side to the nearest pillar centre

// Followers on a grid behind the leader: ceil(√n) abreast, rows kSpacing apart.
std::string formationYaml(int followers, double* half_width) {
  const int abreast = static_cast<int>(std::ceil(std::sqrt(followers)));
  std::ostringstream y;
  y << "formation:\n  safety_radius: 0.3\n  followers:\n";
  for (int i = 0; i < followers; ++i) {
    const int row = i / abreast, col = i % abreast;
    const double q = (col - 0.5 * (abreast - 1)) * kSpacing;
    y << "    - {p: " << kSpacing * (row + 1) << ", q: " << q << ", r: 0}\n";
  }
  *half_width = 0.5 * (abreast - 1) * kSpacing;
  return y.str();
}

// `count` pillars (0.4 × 0.4 × 3 m) on a square grid centred on the path's middle, the cells
// nearest the path first, none within the corridor: a building of many small obstacles around a
// clear route, so the count tests the distance field and not the route.
std::string pillarsYaml(int count, double length, double corridor) {
  std::ostringstream y;
  y << "map:\n  obstacles:\n";
  int placed = 0;
  for (int ring = 0; placed < count; ++ring) {
    for (int i = -ring; i <= ring && placed < count; ++i)
      for (int j = -ring; j <= ring && placed < count; ++j) {
        if (std::max(std::abs(i), std::abs(j)) != ring) continue;  // this ring's cells only
        const double x = 0.5 * length + i * kPillarPitch, yy = (j + 0.5) * kPillarPitch;
        if (std::abs(yy) < corridor && x > -corridor && x < length + corridor) continue;
        y << "    - {type: box, center: [" << x << ", " << yy << ", 1.5], size: [0.4, 0.4, 3.0]}\n";
        ++placed;
      }
  }
  return y.str();
}

// A straight flight of `length` metres along +x at 1.5 m, with the shipped scenarios' robot,
// limits and planner settings; the leader's elements are at most 5 s long so its vector stays
// short on long flights.
std::string generatedScenario(int followers, int pillars, double length) {
  double half = 0.0;
  const std::string formation = formationYaml(followers, &half);
  std::ostringstream y;
  y << "name: scaling_" << followers << "_" << pillars << "_" << length << "\n";
  if (pillars > 0) y << pillarsYaml(pillars, length, half + kCorridorMargin);
  y << "start: {position: [0, 0, 1.5], yaw: 0}\n"
    << "goal: {position: [" << length << ", 0, 1.5], tolerance: 0.3}\n"
    << formation << "robot_radius: 0.15\nsafety_distance: 0.2\nmin_separation: 0.3\n"
    << "limits: {vt_min: 0.0, vt_max: 1.0, vn_max: 0.5, omega_max: 1.0, accel_max: 1.0, omega_accel_max: 2.0}\n"
    << "planner: {horizon_fixed: 6, horizon_variable: " << std::ceil(length / 0.8 / 5.0) + 1
    << ", dt: 0.25, dt_max: 5.0}\n"
    << "initial: {type: waypoints, waypoints: [[" << length << ", 0, 1.5]], speed: 0.8}\n"
    << "simulation: {max_time: " << 2 * length + 60 << ", seed: 1}\n";
  return y.str();
}

double peakRssMb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0.0;
}

double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

void fly(benchmark::State& state, const Scenario& s) {
  const FlightSetup setup = scenarioFlightSetup(s);
  for (auto _ : state) {
    const double cpu0 = cpuSeconds();
    const FlightResult r = flyFormation(setup);
    const double cpu = cpuSeconds() - cpu0;
    state.counters["sim_s"] = r.time_of_flight;
    state.counters["cpu_per_sim_s"] = cpu / std::max(r.time_of_flight, 1e-9);
    state.counters["realtime"] = r.time_of_flight / std::max(cpu, 1e-9);
    state.counters["success"] = scenarioFlightMetrics(s, r).status == "success";
  }
  state.counters["peak_rss_mb"] = peakRssMb();
  state.counters["followers"] = static_cast<double>(s.formation.followers.size());
  state.counters["obstacles"] = static_cast<double>(s.obstacles.size());
}

void BM_GeneratedFlight(benchmark::State& state) {
  const int followers = static_cast<int>(state.range(0)), pillars = static_cast<int>(state.range(1));
  const double length = static_cast<double>(state.range(2));
  fly(state, loadScenarioFromString(generatedScenario(followers, pillars, length), "generated.yaml"));
}
// Formation size (100 pillars, 20 m), map size (4 followers, 20 m), flight length (4 followers,
// 1 000 pillars).
BENCHMARK(BM_GeneratedFlight)
    ->ArgNames({"followers", "pillars", "length_m"})
    ->Args({4, 100, 20})
    ->Args({10, 100, 20})
    ->Args({25, 100, 20})
    ->Args({50, 100, 20})
    ->Args({4, 1000, 20})
    ->Args({4, 10000, 20})
    ->Args({4, 1000, 200})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

void BM_ShippedFlight(benchmark::State& state, const char* name) {
  fly(state, loadScenario(std::string(VLEADER_SCENARIOS_DIR) + "/" + name + ".yaml"));
}
BENCHMARK_CAPTURE(BM_ShippedFlight, corridor, "corridor")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_ShippedFlight, large_formation, "large_formation")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_ShippedFlight, office, "office")->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
