#pragma once
// How every result file names a robot: the virtual leader "leader", follower i of the formation
// (1-based) "f<i>"; a plan adds its initial trajectory as "initial". The files are joined on these
// names (trajectory.csv, objectives.csv, events.json, metrics.json, mrs/<robot>.txt).

#include <string>

namespace vleader {

/// 0: "leader"; i ≥ 1: "f<i>".
std::string robotName(int index);

/// "f" followed by digits only.
bool isFollowerName(const std::string& name);

/// The order figures and readers list robots in: the leader, the followers by number (f2 before
/// f10), then every other name alphabetically.
bool robotOrderLess(const std::string& a, const std::string& b);

}  // namespace vleader
