#include "vleader/scenarios/scenario.hpp"

namespace vleader {

InputLocation Scenario::where(const std::string& key_path) const {
  // Walk up the key path: "a.b[2].c" -> "a.b[2]" -> "a.b" -> "a"; the message keeps the full path.
  std::string k = key_path;
  while (!k.empty()) {
    const auto it = key_positions.find(k);
    if (it != key_positions.end()) return InputLocation{source_file, key_path, it->second.first, it->second.second};
    const size_t cut = k.find_last_of(".[");
    k = cut == std::string::npos ? std::string() : k.substr(0, cut);
  }
  return InputLocation{source_file, key_path, 0, 0};
}

}  // namespace vleader
