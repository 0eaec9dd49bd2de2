#pragma once
// The formation's shape: curvilinear offsets of each follower relative to the leader
// (thesis 4.5, Barfoot & Clark), and the virtual leader's safety radius r_s (thesis 5.2.2).

#include <string>
#include <vector>

namespace vleader {

/// Follower i's position relative to the leader: p behind along the leader's path, q along
/// the path's left normal, r above (thesis 4.5, figures 4 and 5).
struct CurvilinearOffset {
  double p = 0.0;
  double q = 0.0;
  double r = 0.0;
};

struct FormationSpec {
  std::vector<CurvilinearOffset> followers;
  /// Additional safety radius r_s of the migration circle (thesis 5.2.2). Empty: derived so that
  /// the leader sits on its circle as given by the offsets.
  double safety_radius = -1.0;  ///< < 0 means "derive"
};

}  // namespace vleader
