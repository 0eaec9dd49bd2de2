#include "maneuver_search.hpp"

#include <algorithm>
#include <cmath>
#include "vleader/common/constants.hpp"

namespace vleader {

namespace {
}

std::vector<Turn> findTurns(const std::vector<ControlElement>& elements, double min_rate, double min_change) {
  std::vector<Turn> turns;
  const int E = static_cast<int>(elements.size());
  for (int j = 0; j < E;) {
    const double w = elements[j].omega;
    if (std::abs(w) <= min_rate || std::abs(elements[j].alpha) > kManeuverThreshold) {
      ++j;
      continue;
    }
    Turn t;
    t.first = j;
    for (; j < E && elements[j].omega * w > 0.0 && std::abs(elements[j].omega) > min_rate &&
           std::abs(elements[j].alpha) <= kManeuverThreshold;
         ++j)
      t.heading_change += elements[j].omega * elements[j].dt;
    t.last = j - 1;
    if (std::abs(t.heading_change) >= min_change) turns.push_back(t);
  }
  std::stable_sort(turns.begin(), turns.end(), [](const Turn& a, const Turn& b) {
    return std::abs(a.heading_change) > std::abs(b.heading_change);
  });
  return turns;
}

std::vector<ControlElement> turnAsManeuver(const std::vector<ControlElement>& elements, const Turn& turn) {
  std::vector<ControlElement> out = elements;
  const int mid = (turn.first + turn.last + 1) / 2;
  for (int j = turn.first; j <= turn.last; ++j) out[j].omega = 0.0;
  out[mid].alpha = std::clamp(turn.heading_change, -M_PI, M_PI);
  return out;
}

}  // namespace vleader
