#pragma once
// The files one `run` or `plan` writes into its output directory (docs/outputs.md). A directory
// never mixes two results: once the logs are written, removeStale() deletes the files of an
// earlier result that this one did not overwrite — only the names vleader writes (trajectory.csv,
// scene.json, metrics.json, events.json, objectives.csv, mrs/*.txt, figures/*.png, .svg, .pdf), never other
// files. The figures are drawn after it from the logs alone, so no earlier log or figure can leak
// into them.

#include <set>
#include <string>

namespace vleader {

class ResultDirectory {
 public:
  explicit ResultDirectory(std::string dir) : dir_(std::move(dir)) {}
  /// DIR/relative, recorded as written.
  std::string file(const std::string& relative);
  void removeStale() const;

 private:
  std::string dir_;
  std::set<std::string> written_;  ///< relative to dir_
};

}  // namespace vleader
