// `vleader export mrs RESULT_DIR -o BUNDLE`: a flight for the MRS UAV system (docs/outputs.md,
// "vleader export mrs"); results makes and writes the bundle. A flight that asks more of a UAV than
// the profile allows is a warning naming the worst sample (MRS's own tracker enforces its
// constraints, the UAV then lags behind); with --strict it is exit code 1, the bundle written. A
// scenario whose robots are smaller than the real platform (MrsPlatform) is a warning: the
// clearances of the plan do not hold for the UAV.

#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "export_command.hpp"
#include "vleader/common/atomic_file.hpp"
#include "vleader/results/mrs_bundle.hpp"

namespace vleader::cli {
namespace {

struct ExportMrsArgs {
  std::string dir;
  std::string output;
  double dt = 0.2;  // the MRS trajectory loader's default sampling
  std::string profile = "medium";
  bool strict = false;
  double latitude = 0.0, longitude = 0.0;
};

std::string report(const MrsBundle& b, const std::string& out) {
  std::ostringstream s;
  s << std::setprecision(3) << "wrote " << out << ": " << b.uavs.size() << " UAVs every " << b.dt << " s, profile "
    << b.profile.name << "; " << b.limited_headings << " headings rate-limited (by at most " << b.max_heading_lag
    << " rad); worst sample " << b.worst.uav << " at t=" << b.worst.t << " s: " << b.worst.quantity << " "
    << b.worst.value << " of " << b.worst.limit;
  return s.str();
}

std::function<int()> setupExportMrs(CLI::App& sub, const GlobalOptions& g) {
  auto a = std::make_shared<ExportMrsArgs>();
  sub.add_option("dir", a->dir, "Result directory of `vleader run` (its trajectory.csv)")->required();
  sub.add_option("-o,--output", a->output, "Bundle directory to write")->required();
  sub.add_option("--dt", a->dt, "[s] sampling of the trajectories")->check(CLI::Range(0.01, 10.0))->capture_default_str();
  sub.add_option("--profile", a->profile, "MRS constraint profile: slow (0.5 rad/s heading) or medium (1.0 rad/s)")
      ->check(CLI::IsMember({"slow", "medium"}))
      ->capture_default_str();
  sub.add_flag("--strict", a->strict, "Exit code 1 when a speed or acceleration exceeds the profile");
  sub.add_option("--latitude", a->latitude, "[deg] WGS84 latitude of the map origin (world_config.yaml)")
      ->check(CLI::Range(-90.0, 90.0))
      ->capture_default_str();
  sub.add_option("--longitude", a->longitude, "[deg] WGS84 longitude of the map origin (world_config.yaml)")
      ->check(CLI::Range(-180.0, 180.0))
      ->capture_default_str();
  return [a, &g]() {
    checkOutputDirectory(a->output);
    MrsBundle b = readMrsBundle(a->dir, mrsProfile(a->profile), a->dt);
    b.origin_latitude = a->latitude;
    b.origin_longitude = a->longitude;
    writeMrsBundle(a->output, b, a->dir);
    info(g, report(b, a->output));
    if (b.radiusBelowPlatform())
      std::cerr << "vleader: warning: the scenario's robot radius " << b.robot_radius << " m is below the "
                << b.platform.name << "'s " << b.platform.radius
                << " m (centre to propeller tip): the planned clearances do not hold for it\n";
    if (b.withinProfile()) return int(kSuccess);
    std::cerr << "vleader: " << (a->strict ? "" : "warning: ") << "the flight exceeds the " << b.profile.name << " profile: " << b.worst.uav << " at t="
              << b.worst.t << " s, " << b.worst.quantity << " " << b.worst.value << " > " << b.worst.limit << "\n";
    return int(a->strict ? kFlightFailed : kSuccess);
  };
}
const ExportTargetRegistrar kMrs("mrs", "MRS UAV system bundle of a flight: per-follower trajectories, spawn, mapping",
                                 20, setupExportMrs);

}  // namespace
}  // namespace vleader::cli
