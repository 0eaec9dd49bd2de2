#pragma once
// objectives.csv (docs/outputs.md): `t,robot,total,obstacle,formation,curvature,control,deviation`,
// one row per follower solve (the terms of the plan it flies, thesis 4.5) and per leader re-plan
// (the objective of the plan the leader flies on, thesis 4.4, figure 21).

#include <string>
#include <vector>

namespace vleader {

struct ObjectiveRow {
  double t = 0.0;     ///< [s]
  std::string robot;  ///< "leader", "f1".."fN"
  double total = 0.0, obstacle = 0.0, formation = 0.0, curvature = 0.0, control = 0.0;
  double deviation = 0.0;  ///< |position − desired position| at t [m]; 0 for the leader
};

bool operator==(const ObjectiveRow& a, const ObjectiveRow& b);

void writeObjectivesCsv(const std::string& path, const std::vector<ObjectiveRow>& rows);

/// The rows in file order; columns by header name (deviation may be absent: 0, as in files
/// written before it was logged; others are ignored). Throws InputError naming file, line, column.
std::vector<ObjectiveRow> readObjectivesCsv(const std::string& path);

}  // namespace vleader
