#include "vleader/results/objectives_file.hpp"

#include <cstdio>
#include <ostream>

#include "csv_table.hpp"
#include "vleader/common/atomic_file.hpp"

namespace vleader {

using namespace results_detail;

bool operator==(const ObjectiveRow& a, const ObjectiveRow& b) {
  return a.t == b.t && a.robot == b.robot && a.total == b.total && a.obstacle == b.obstacle &&
         a.formation == b.formation && a.curvature == b.curvature && a.control == b.control &&
         a.deviation == b.deviation;
}

void writeObjectivesCsv(const std::string& path, const std::vector<ObjectiveRow>& rows) {
  writeFileAtomically(path, [&](std::ostream& o) {
    o << "t,robot,total,obstacle,formation,curvature,control,deviation\n";
    char buf[256];
    for (const auto& x : rows) {
      std::snprintf(buf, sizeof buf, "%.4f,%s,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", x.t, x.robot.c_str(), x.total,
                    x.obstacle, x.formation, x.curvature, x.control, x.deviation);
      o << buf;
    }
  });
}

std::vector<ObjectiveRow> readObjectivesCsv(const std::string& path) {
  std::vector<ObjectiveRow> rows;
  forEachRobotRow(path, {"t", "total", "obstacle", "formation", "curvature", "control", "deviation"}, 6,
                  [&](std::string robot, const std::vector<double>& v) {
                    rows.push_back({v[0], std::move(robot), v[1], v[2], v[3], v[4], v[5], v[6]});
                  });
  return rows;
}

}  // namespace vleader
