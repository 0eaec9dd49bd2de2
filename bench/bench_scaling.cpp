// How a closed-loop flight scales (docs/performance.md, "Scaling"): generated formations of 4, 10,
// 25 and 50 followers, maps of 100, 1 000 and 10 000 pillars beside the path, straight flights of
// 20 m, 200 m and 1 km, and the shipped corridor and 6.5 flights. Each case is one whole `vleader run`
// flight (scenarioFlightSetup + flyFormation, no files); the counters say what a user plans with:
//   cpu_per_sim_s   CPU seconds per simulated second (1 / the real-time factor on one core)
//   realtime        simulated seconds per CPU second
//   wall_per_sim_s  wall seconds per simulated second (the two-thread cases' measure)
//   leader_share, follower_share  the leader's and the followers' solve times as shares of the
//                   flight's wall time (the followers' summed over their threads)
//   peak_rss_mb     the process' peak resident memory so far (run one case per process for a
//                   clean figure: scripts/scaling-benchmark does)
//   success         1 when the flight reached its goal (the scenario's own judgement)
// Run: taskset -c 1 ./build/bench/bench_scaling --benchmark_filter=... (one core).

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>

#include "generated_scenario.hpp"
#include "vleader/scenarios/scenario_flight.hpp"
#include "vleader/scenarios/scenario_loader.hpp"

namespace {

using namespace vleader;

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

// `threads` followers' solver threads (FlightSetup::threads): 1 for the one-core cases.
void fly(benchmark::State& state, const Scenario& s, int threads = 1) {
  FlightSetup setup = scenarioFlightSetup(s);
  setup.threads = threads;
  for (auto _ : state) {
    const double cpu0 = cpuSeconds();
    const auto wall0 = std::chrono::steady_clock::now();
    const FlightResult r = flyFormation(setup);
    const double cpu = cpuSeconds() - cpu0;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    state.counters["sim_s"] = r.time_of_flight;
    state.counters["cpu_per_sim_s"] = cpu / std::max(r.time_of_flight, 1e-9);
    state.counters["realtime"] = r.time_of_flight / std::max(cpu, 1e-9);
    state.counters["wall_per_sim_s"] = wall / std::max(r.time_of_flight, 1e-9);
    state.counters["success"] = scenarioFlightMetrics(s, r).status == "success";
    double leader_ms = 0.0, follower_ms = 0.0;
    for (double ms : r.leader_solve_ms) leader_ms += ms;
    for (double ms : r.follower_solve_ms) follower_ms += ms;
    state.counters["leader_share"] = leader_ms / (1000.0 * std::max(wall, 1e-9));      // of the flight's wall time
    state.counters["follower_share"] = follower_ms / (1000.0 * std::max(wall, 1e-9));  // summed over threads
  }
  state.counters["peak_rss_mb"] = peakRssMb();
  state.counters["followers"] = static_cast<double>(s.formation.followers.size());
  state.counters["obstacles"] = static_cast<double>(s.obstacles.size());
  state.counters["threads"] = threads;
}

void BM_GeneratedFlight(benchmark::State& state) {
  const int followers = static_cast<int>(state.range(0)), pillars = static_cast<int>(state.range(1));
  const double length = static_cast<double>(state.range(2));
  const int threads = state.range(3);
  fly(state, loadScenarioFromString(test::generatedScenario(followers, pillars, length), "generated.yaml"), threads);
}
// Formation size (100 pillars, 20 m; one and two solver threads), map size (4 followers, 20 m),
// flight length (4 followers, 1 000 pillars; and a 1 km open flight).
BENCHMARK(BM_GeneratedFlight)
    ->ArgNames({"followers", "pillars", "length_m", "threads"})
    ->Args({4, 100, 20, 1})
    ->Args({10, 100, 20, 1})
    ->Args({25, 100, 20, 1})
    ->Args({50, 100, 20, 1})
    ->Args({10, 100, 20, 2})
    ->Args({50, 100, 20, 2})
    ->Args({4, 1000, 20, 1})
    ->Args({4, 10000, 20, 1})
    ->Args({4, 1000, 200, 1})
    ->Args({4, 0, 1000, 1})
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
