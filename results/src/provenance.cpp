#include "vleader/results/provenance.hpp"

#include "json_reader.hpp"
#include "provenance_json.hpp"
#include "vleader/common/version.hpp"

namespace vleader {

using namespace results_detail;

bool operator==(const Provenance& a, const Provenance& b) {
  return a.vleader_version == b.vleader_version && a.scenario_sha256 == b.scenario_sha256 && a.seed == b.seed &&
         a.leader_solver == b.leader_solver && a.follower_solver == b.follower_solver;
}

namespace results_detail {

void addProvenance(json& j, const Provenance& p) {
  j["format_version"] = kResultFormatVersion;
  j["provenance"] = {{"vleader_version", p.vleader_version.empty() ? std::string(vleaderVersion()) : p.vleader_version},
                     {"scenario_sha256", p.scenario_sha256},
                     {"seed", p.seed},
                     {"solvers", {{"leader", p.leader_solver}, {"follower", p.follower_solver}}}};
}

void checkFormatVersion(const json& j, const std::string& file) {
  const JsonReader r{file};
  const json* v = r.optional(j, "format_version");
  if (!v) return;  // files written before the key existed
  const long long version = r.integer(*v, "format_version");
  if (version > kResultFormatVersion)
    r.fail("format_version " + std::to_string(version) + " is newer than this vleader reads (" +
               std::to_string(kResultFormatVersion) + "); use a newer vleader",
           "format_version");
}

Provenance provenanceOf(const json& j, const std::string& file) {
  checkFormatVersion(j, file);
  const JsonReader r{file};
  const json& p = r.member(j, "provenance", "");
  Provenance out;
  out.vleader_version = r.string(p, "vleader_version", "provenance");
  out.scenario_sha256 = r.string(p, "scenario_sha256", "provenance");
  const json& seed = r.member(p, "seed", "provenance");
  if (!seed.is_number_unsigned()) r.fail("expected a non-negative integer", "provenance.seed");
  out.seed = seed.get<std::uint64_t>();
  const json& s = r.member(p, "solvers", "provenance");
  out.leader_solver = r.string(s, "leader", "provenance.solvers");
  out.follower_solver = r.string(s, "follower", "provenance.solvers");
  return out;
}

}  // namespace results_detail

Provenance readProvenance(const std::string& path) { return provenanceOf(parseJsonObjectFile(path), path); }

}  // namespace vleader
