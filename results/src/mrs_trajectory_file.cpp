#include "vleader/results/mrs_trajectory_file.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>

#include "csv_table.hpp"
#include "number_text.hpp"
#include "vleader/common/atomic_file.hpp"

namespace vleader {

using namespace results_detail;

bool operator==(const MrsTrajectoryPoint& a, const MrsTrajectoryPoint& b) {
  return a.position == b.position && a.heading == b.heading;
}

std::vector<MrsTrajectoryPoint> resampleMrsTrajectory(const std::vector<TrajectoryRow>& all, const std::string& robot,
                                                      double step) {
  std::vector<const TrajectoryRow*> rows;
  for (const auto& r : all)
    if (r.robot == robot) rows.push_back(&r);
  std::vector<MrsTrajectoryPoint> out;
  if (rows.empty()) return out;
  const double t_end = rows.back()->t;
  size_t i = 0;
  for (int k = 0;; ++k) {
    const double t = rows.front()->t + k * step;
    if (t > t_end + 1e-9) break;
    while (i + 1 < rows.size() && rows[i + 1]->t <= t) ++i;
    const TrajectoryRow& a = *rows[i];
    const TrajectoryRow& b = i + 1 < rows.size() ? *rows[i + 1] : a;
    const double w = b.t > a.t ? std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0) : 0.0;
    const double yaw = a.yaw + w * std::remainder(b.yaw - a.yaw, 2 * M_PI);
    out.push_back({(1 - w) * a.position + w * b.position, std::remainder(yaw, 2 * M_PI)});
  }
  return out;
}

void writeMrsTrajectory(const std::string& path, const std::vector<MrsTrajectoryPoint>& points) {
  writeFileAtomically(path, [&](std::ostream& o) {
    for (const auto& p : points) {
      putFixed(o, p.position.x(), "%.4f");
      o << ',';
      putFixed(o, p.position.y(), "%.4f");
      o << ',';
      putFixed(o, p.position.z(), "%.4f");
      o << ',';
      putFixed(o, p.heading, "%.4f");
      o << '\n';
    }
  });
}

void writeMrsTrajectory(const std::string& path, const std::vector<TrajectoryRow>& rows, const std::string& robot,
                        double step) {
  writeMrsTrajectory(path, resampleMrsTrajectory(rows, robot, step));
}

std::vector<MrsTrajectoryPoint> readMrsTrajectory(const std::string& path) {
  const CsvTable csv = readCsvTable(path, false);
  const char* names[] = {"x", "y", "z", "heading"};
  std::vector<MrsTrajectoryPoint> out;
  for (const auto& [line, f] : csv.rows) {
    if (f.size() != 4) fail(path, line, "expected 4 fields (x,y,z,heading), found " + std::to_string(f.size()));
    double v[4];
    for (int k = 0; k < 4; ++k) v[k] = parseNumber(f[std::size_t(k)], path, line, names[k]);
    out.push_back({{v[0], v[1], v[2]}, v[3]});
  }
  return out;
}

}  // namespace vleader
