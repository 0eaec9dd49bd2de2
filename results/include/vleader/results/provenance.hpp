#pragma once
// What every JSON output records about where it came from (docs/outputs.md, "Provenance"): the
// version of its format, the vleader that wrote it, the scenario file (its SHA-256), the seed and
// the solvers. Written by each JSON writer of this module (metrics.json, events.json, scene.json,
// batch.json) as the top-level keys `format_version` and `provenance`.

#include <cstdint>
#include <string>

namespace vleader {

/// The version of the JSON result formats; a reader refuses files of a newer one.
constexpr int kResultFormatVersion = 1;

struct Provenance {
  std::string vleader_version;   ///< empty: the running program's (vleaderVersion()) is written
  std::string scenario_sha256;   ///< of the scenario file's bytes
  std::uint64_t seed = 0;        ///< simulation.seed (a flight, a plan) or the batch's seed
  std::string leader_solver;     ///< sqp, slsqp or ipopt, as the scenario's planner.solver
  std::string follower_solver;   ///< as follower.solver
};

bool operator==(const Provenance& a, const Provenance& b);

/// The `provenance` object of any JSON output of this module; throws InputError naming the file
/// and key when it is missing or malformed, or when its format_version is newer than this
/// program's.
Provenance readProvenance(const std::string& path);

}  // namespace vleader
