#include "vleader/results/result_directory.hpp"

#include <filesystem>
#include <utility>
#include <vector>

namespace vleader {

std::string ResultDirectory::file(const std::string& relative) {
  written_.insert(relative);
  return dir_ + "/" + relative;
}

void ResultDirectory::removeStale() const {
  namespace fs = std::filesystem;
  std::vector<std::string> owned = {"trajectory.csv", "scene.json", "metrics.json", "events.json",
                                    "objectives.csv"};
  // Figures in every format render.format can choose: a PNG run after an SVG one leaves no SVG.
  for (const auto& [sub, ext] : {std::pair<const char*, const char*>{"mrs", ".txt"},
                                 {"figures", ".png"},
                                 {"figures", ".svg"},
                                 {"figures", ".pdf"}}) {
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

}  // namespace vleader
