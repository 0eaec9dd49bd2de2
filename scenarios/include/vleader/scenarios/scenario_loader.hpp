#pragma once
// Loads and validates scenario and map files (yaml-cpp stays in the .cpp).

#include <string>
#include <vector>

#include "vleader/scenarios/scenario.hpp"

namespace vleader {

/// The scenario and map formats' version (their optional top-level key `format_version`): a file
/// of a newer version is refused. docs/schemas/ holds the JSON Schemas of this version.
constexpr int kScenarioFormatVersion = 1;

/// The top-level keys a scenario file may have (the loader refuses any other; the schema test
/// checks docs/schemas/scenario.schema.json against them and the nested keys).
const std::vector<std::string>& scenarioKeys();
/// The same for a map file.
const std::vector<std::string>& mapKeys();

/// Loads a scenario file; throws InputError naming file, key path and line for any problem
/// (unknown key, wrong type, NaN/inf, negative duration/radius/limit, min > max, no follower,
/// duplicate obstacle name, missing include, ...).
Scenario loadScenario(const std::string& path);

/// Same, from text (for tests); `name_for_errors` stands in for the file name, and relative
/// includes are resolved against `base_dir`.
Scenario loadScenarioFromString(const std::string& yaml, const std::string& name_for_errors,
                                const std::string& base_dir = ".");

/// Loads a map file: a list of obstacles (top-level key `obstacles`, optional `source`, `options`).
std::vector<Obstacle> loadMap(const std::string& path);

/// What kind of file a path holds: "scenario" (has `start`) or "map".
enum class VleaderFileKind { Scenario, Map };
VleaderFileKind detectFileKind(const std::string& path);

/// Validates any file (scenario or map); returns the problems found, each "file:line:column: key:
/// problem" with, for a scenario's planning rules, a second line "  hint: ..." (InputError only:
/// any other exception is a bug and propagates). The loader stops at its first problem; a
/// scenario that loads is then checked by every rule `run` and `plan` refuse before planning
/// (scenario_checks.hpp), all findings reported. The warnings among them (a weaker initial
/// trajectory, which `run` and `plan` plan from) go to `warnings`, not into the problems.
std::vector<std::string> validateFile(const std::string& path, std::vector<std::string>* warnings = nullptr);

}  // namespace vleader
