#include "vleader/results/robot_name.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

namespace vleader {

std::string robotName(int index) { return index == 0 ? "leader" : "f" + std::to_string(index); }

bool isFollowerName(const std::string& name) {
  return name.size() > 1 && name[0] == 'f' &&
         std::all_of(name.begin() + 1, name.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

bool robotOrderLess(const std::string& a, const std::string& b) {
  auto rank = [](const std::string& s) -> std::pair<int, long> {
    if (s == "leader") return {0, 0};
    if (isFollowerName(s)) return {1, std::stol(s.substr(1))};
    return {2, 0};
  };
  const auto ra = rank(a), rb = rank(b);
  if (ra != rb) return ra < rb;
  return a < b;
}

}  // namespace vleader
