#include "vleader/render/result_compare.hpp"

#include <filesystem>
#include <set>

#include "vleader/common/input_error.hpp"
#include "vleader/render/image.hpp"

namespace vleader::render {
namespace {

namespace fs = std::filesystem;

std::set<std::string> figureNames(const fs::path& dir) {
  std::set<std::string> names;
  if (!fs::is_directory(dir)) return names;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".png") names.insert(e.path().filename().string());
  return names;
}

}  // namespace

std::vector<FileDifference> compareResultFigures(const std::string& expected_dir, const std::string& actual_dir,
                                                 const CompareThresholds& thresholds, const std::string& diff_dir) {
  const fs::path ed = fs::path(expected_dir) / "figures", ad = fs::path(actual_dir) / "figures";
  const std::set<std::string> en = figureNames(ed), an = figureNames(ad);
  std::set<std::string> all = en;
  all.insert(an.begin(), an.end());
  std::vector<FileDifference> out;
  for (const auto& name : all) {
    if (!en.count(name) || !an.count(name)) {
      InputLocation where;
      where.file = ((en.count(name) ? ad : ed) / name).string();
      throw InputError(where, "missing (the other result directory has it)");
    }
    const Image expected = readPng((ed / name).string()), actual = readPng((ad / name).string());
    const CompareResult r = compareImages(actual, expected, thresholds);
    if (r.passed) continue;
    std::string reason = r.message;
    if (!diff_dir.empty()) {
      const std::string diff = (fs::path(diff_dir) / (fs::path(name).stem().string() + ".diff.png")).string();
      writePng(diffImage(actual, expected), diff);
      reason += "; diff: " + diff;
    }
    out.push_back({"figures/" + name, reason});
  }
  return out;
}

}  // namespace vleader::render
