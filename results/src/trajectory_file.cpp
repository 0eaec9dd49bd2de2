#include "vleader/results/trajectory_file.hpp"

#include <ostream>

#include "csv_table.hpp"
#include "number_text.hpp"
#include "vleader/common/atomic_file.hpp"

namespace vleader {

using namespace results_detail;

bool operator==(const TrajectoryRow& a, const TrajectoryRow& b) {
  return a.t == b.t && a.robot == b.robot && a.position == b.position && a.yaw == b.yaw && a.vt == b.vt &&
         a.vn == b.vn && a.omega == b.omega;
}

void writeTrajectoryCsv(const std::string& path, const std::vector<TrajectoryRow>& rows) {
  writeFileAtomically(path, [&](std::ostream& o) {
    o << "t,robot,x,y,z,yaw,vt,vn,omega\n";
    for (const auto& r : rows) {
      putFixed(o, r.t, "%.4f");
      o << ',' << r.robot;
      for (double v : {r.position.x(), r.position.y(), r.position.z(), r.yaw, r.vt, r.vn, r.omega}) {
        o << ',';
        putFixed(o, v);
      }
      o << '\n';
    }
  });
}

std::vector<TrajectoryRow> readTrajectoryCsv(const std::string& path) {
  std::vector<TrajectoryRow> rows;
  forEachRobotRow(path, {"t", "x", "y", "z", "yaw", "vt", "vn", "omega"}, 8,
                  [&](std::string robot, const std::vector<double>& v) {
                    rows.push_back({v[0], std::move(robot), {v[1], v[2], v[3]}, v[4], v[5], v[6], v[7]});
                  });
  if (rows.empty()) fail(path, 0, "no trajectory rows");
  return rows;
}

}  // namespace vleader
