#include "vleader/results/stats_batch_file.hpp"

#include <cstdlib>

#include "json_reader.hpp"
#include "provenance_json.hpp"
#include "vleader/common/input_error.hpp"
#include "vleader/results/stats_runs_file.hpp"

namespace vleader {

using namespace results_detail;

StatsShard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  auto bad = [&](const std::string& why) {
    return InputError(InputLocation{"", "--shard", 0, 0},
                      "expected K/N with 1 <= K <= N (e.g. 2/3), got '" + text + "': " + why);
  };
  if (slash == std::string::npos) throw bad("no '/'");
  auto number = [&](const std::string& part) {
    if (part.empty() || part.size() > 9 || part.find_first_not_of("0123456789") != std::string::npos)
      throw bad("'" + part + "' is not a positive integer");
    return std::stoi(part);
  };
  StatsShard s;
  s.index = number(text.substr(0, slash));
  s.count = number(text.substr(slash + 1));
  if (s.count < 1) throw bad("N must be at least 1");
  if (s.index < 1) throw bad("K must be at least 1");
  if (s.index > s.count) throw bad("K must not exceed N");
  return s;
}

bool StatsBatch::sameBatch(const StatsBatch& o) const {
  if (scenario != o.scenario || runs != o.runs || seed != o.seed || weights.size() != o.weights.size())
    return false;
  for (std::size_t i = 0; i < weights.size(); ++i)
    if (formatWeight(weights[i]) != formatWeight(o.weights[i])) return false;
  return true;
}

void writeBatchJson(const std::string& path, const StatsBatch& b) {
  json w = json::array();
  for (double x : b.weights) w.push_back(formatWeight(x));
  json j{{"scenario", b.scenario},
         {"runs", b.runs},
         {"weights", w},
         {"seed", b.seed},
         {"shard", std::to_string(b.shard.index) + "/" + std::to_string(b.shard.count)}};
  addProvenance(j, b.provenance);
  writeJsonFile(path, j);
}

StatsBatch readBatchJson(const std::string& path) {
  const json j = parseJsonObjectFile(path, "not a stats batch file: expected a JSON object");
  const JsonReader in{path};
  StatsBatch b;
  if (j.contains("provenance")) b.provenance = provenanceOf(j, path);  // absent in older batches
  checkFormatVersion(j, path);
  b.scenario = in.string(j, "scenario", "");
  b.runs = static_cast<int>(in.integer(j, "runs", ""));
  const json& w = in.member(j, "weights", "");
  if (!w.is_array()) in.fail("expected an array", "weights");
  for (std::size_t i = 0; i < w.size(); ++i) {
    const std::string key = "weights[" + std::to_string(i) + "]";
    const std::string text = in.string(w[i], key);
    char* end = nullptr;
    b.weights.push_back(std::strtod(text.c_str(), &end));
    if (text.empty() || end != text.c_str() + text.size()) in.fail("'" + text + "' is not a number", key);
  }
  const json& seed = in.member(j, "seed", "");
  if (!seed.is_number_unsigned()) in.fail("expected a non-negative integer", "seed");
  b.seed = seed.get<std::uint64_t>();
  try {
    b.shard = parseShard(in.string(j, "shard", ""));
  } catch (const InputError& e) {
    in.fail(e.problem(), "shard");
  }
  return b;
}

}  // namespace vleader
