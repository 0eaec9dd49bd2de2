#include "result_files.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>

#include "vleader/common/atomic_file.hpp"

namespace vleader::cli {

namespace {
// Fixed precision keeps files byte-identical across runs and readable.
void put(std::ostream& o, double v, const char* f = "%.6f") {
  char buf[64];
  if (std::abs(v) < 5e-7) v = 0.0;  // no "-0.000000"
  std::snprintf(buf, sizeof buf, f, v);
  o << buf;
}
nlohmann::json vec(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }
}  // namespace

std::string ResultDirectory::file(const std::string& relative) {
  written_.insert(relative);
  return dir_ + "/" + relative;
}

void ResultDirectory::removeStale() const {
  namespace fs = std::filesystem;
  std::vector<std::string> owned = {"trajectory.csv", "scene.json", "metrics.json", "events.json",
                                    "objectives.csv"};
  for (const auto& [sub, ext] : {std::pair<const char*, const char*>{"mrs", ".txt"}, {"figures", ".png"}}) {
    std::error_code ec;
    for (fs::directory_iterator it(fs::path(dir_) / sub, ec), end; !ec && it != end; it.increment(ec))
      if (it->path().extension() == ext) owned.push_back(std::string(sub) + "/" + it->path().filename().string());
  }
  for (const auto& name : owned) {
    const fs::path p = fs::path(dir_) / name;
    std::error_code ec;
    // Only regular files: a link or anything else of that name is not one of ours.
    if (!written_.count(name) && fs::is_regular_file(fs::symlink_status(p, ec))) fs::remove(p, ec);
  }
}

void writeTrajectoryCsv(const std::string& path, const std::vector<TrajectoryRow>& rows) {
  writeFileAtomically(path, [&](std::ostream& o) {
    o << "t,robot,x,y,z,yaw,vt,vn,omega\n";
    for (const auto& r : rows) {
      put(o, r.t, "%.4f");
      o << ',' << r.robot << ',';
      put(o, r.pose.position.x());
      o << ',';
      put(o, r.pose.position.y());
      o << ',';
      put(o, r.pose.position.z());
      o << ',';
      put(o, r.pose.yaw);
      o << ',';
      put(o, r.vt);
      o << ',';
      put(o, r.vn);
      o << ',';
      put(o, r.omega);
      o << '\n';
    }
  });
}

void writeJson(const std::string& path, const nlohmann::json& j) {
  writeFileAtomically(path, j.dump(2) + "\n");
}

void writeSceneJson(const std::string& path, const Scenario& s, const std::vector<double>& discovered_at) {
  nlohmann::json obs = nlohmann::json::array();
  for (size_t i = 0; i < s.obstacles.size(); ++i) {
    const Obstacle& o = s.obstacles[i];
    nlohmann::json j;
    j["name"] = o.name;
    if (o.shape == ObstacleShape::Sphere) {
      j["type"] = "sphere";
      j["center"] = vec(o.center);
      j["radius"] = o.radius;
    } else {
      j["type"] = "convex";
      nlohmann::json v = nlohmann::json::array();
      for (const auto& p : o.vertices()) v.push_back(vec(p));
      j["vertices"] = v;
    }
    const double t = i < discovered_at.size() ? discovered_at[i] : 0.0;
    j["discovered_at"] =
        o.knownFromStart() || !std::isfinite(t) ? nlohmann::json(nullptr) : nlohmann::json(t);
    obs.push_back(j);
  }
  nlohmann::json j;
  j["obstacles"] = obs;
  j["robot_radius"] = s.robot_radius;
  j["safety_distance"] = s.safety_distance;
  j["min_separation"] = s.min_separation;
  j["start"] = vec(s.start.position);
  j["goal"] = vec(s.goal);
  j["goal_tolerance"] = s.goal_tolerance;
  j["scenario"] = s.name;
  writeJson(path, j);
}

nlohmann::json timeStats(std::vector<double> ms) {
  if (ms.empty()) return {{"median", 0.0}, {"p95", 0.0}, {"max", 0.0}};
  std::sort(ms.begin(), ms.end());
  auto q = [&](double f) {
    return ms[std::min(ms.size() - 1, static_cast<size_t>(std::floor(f * (ms.size() - 1) + 0.5)))];
  };
  return {{"median", q(0.5)}, {"p95", q(0.95)}, {"max", ms.back()}};
}

void writeMrsTrajectory(const std::string& path, const std::vector<TrajectoryRow>& all,
                        const std::string& robot, double step) {
  std::vector<const TrajectoryRow*> rows;
  for (const auto& r : all)
    if (r.robot == robot) rows.push_back(&r);
  writeFileAtomically(path, [&](std::ostream& o) {
    if (rows.empty()) return;
    const double t_end = rows.back()->t;
    size_t i = 0;
    for (int k = 0;; ++k) {
      const double t = rows.front()->t + k * step;
      if (t > t_end + 1e-9) break;
      while (i + 1 < rows.size() && rows[i + 1]->t <= t) ++i;
      const TrajectoryRow& a = *rows[i];
      const TrajectoryRow& b = i + 1 < rows.size() ? *rows[i + 1] : a;
      const double w = b.t > a.t ? std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0) : 0.0;
      const Eigen::Vector3d p = (1 - w) * a.pose.position + w * b.pose.position;
      const double yaw = a.pose.yaw + w * std::remainder(b.pose.yaw - a.pose.yaw, 2 * M_PI);
      put(o, p.x(), "%.4f");
      o << ',';
      put(o, p.y(), "%.4f");
      o << ',';
      put(o, p.z(), "%.4f");
      o << ',';
      put(o, std::remainder(yaw, 2 * M_PI), "%.4f");
      o << '\n';
    }
  });
}

}  // namespace vleader::cli
