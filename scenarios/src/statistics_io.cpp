// Text formats of the statistical analysis (docs/statistics.md): fixed precision and the C locale's
// decimal point, so equal results are equal bytes whatever the thread count or sharding.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "vleader/common/input_error.hpp"
#include "vleader/scenarios/statistics.hpp"

namespace vleader {

namespace {

std::string fixed(double v, int decimals) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);  // never "-0.000"
  return s;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(line);
  while (std::getline(in, item, sep)) out.push_back(item);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

struct LineReader {
  const std::string& file;
  int line;
  InputError error(const std::string& what) const {
    return InputError(InputLocation{file, "", line, 0}, what);
  }
  double number(const std::string& s, const char* column) const {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size())
      throw error(std::string(column) + ": '" + s + "' is not a number");
    return v;
  }
  long long integer(const std::string& s, const char* column) const {
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
      throw error(std::string(column) + ": '" + s + "' is not a non-negative integer");
    return std::stoll(s);
  }
};

/// The complete lines of a text after its header; a last line without newline is dropped.
std::vector<std::string> bodyLines(const std::string& text, const std::string& file, std::string* header) {
  std::vector<std::string> lines;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const auto nl = text.find('\n', pos);
    if (nl == std::string::npos) break;  // interrupted while writing this line
    lines.push_back(text.substr(pos, nl - pos));
    pos = nl + 1;
  }
  if (lines.empty()) throw InputError(InputLocation{file, "", 1, 0}, "no header line");
  *header = lines.front();
  lines.erase(lines.begin());
  return lines;
}

}  // namespace

std::string formatWeight(double w) {
  std::string s = fixed(w, 6);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

std::string runsCsvHeader() {
  return "run,weight,seed,status,feasible,time_of_flight,rotation_maneuvers,min_obstacle_distance,curvature";
}

std::string runsCsvLine(const StatsRunResult& r) {
  return std::to_string(r.run) + "," + formatWeight(r.weight) + "," + std::to_string(r.seed) + "," +
         r.status + "," + (r.feasible ? "1" : "0") + "," + fixed(r.time_of_flight, 6) + "," +
         std::to_string(r.rotation_maneuvers) + "," + fixed(r.min_obstacle_distance, 6) + "," +
         fixed(r.curvature, 6);
}

std::string timingCsvHeader() { return "run,weight,solve_ms"; }

std::string timingCsvLine(const StatsRunResult& r) {
  return std::to_string(r.run) + "," + formatWeight(r.weight) + "," + fixed(r.solve_ms, 3);
}

std::string partialCsvHeader() { return runsCsvHeader() + ",solve_ms"; }

std::string partialCsvLine(const StatsRunResult& r) { return runsCsvLine(r) + "," + fixed(r.solve_ms, 3); }

std::vector<StatsRunResult> parseRunsCsv(const std::string& text, const std::string& file) {
  std::string header;
  const auto lines = bodyLines(text, file, &header);
  const bool partial = header == partialCsvHeader();
  if (!partial && header != runsCsvHeader())
    throw InputError(InputLocation{file, "", 1, 0},
                     "unexpected header '" + header + "', expected '" + runsCsvHeader() + "'");
  const std::size_t columns = partial ? 10 : 9;
  std::vector<StatsRunResult> out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const LineReader in{file, static_cast<int>(i) + 2};
    if (lines[i].empty()) continue;
    const auto f = split(lines[i], ',');
    if (f.size() != columns)
      throw in.error("expected " + std::to_string(columns) + " columns, got " + std::to_string(f.size()));
    StatsRunResult r;
    r.run = static_cast<int>(in.integer(f[0], "run"));
    r.weight = in.number(f[1], "weight");
    if (f[2].empty() || f[2].find_first_not_of("0123456789") != std::string::npos)
      throw in.error("seed: '" + f[2] + "' is not an unsigned integer");
    r.seed = std::strtoull(f[2].c_str(), nullptr, 10);
    r.status = f[3];
    if (f[4] != "0" && f[4] != "1") throw in.error("feasible: expected 0 or 1, got '" + f[4] + "'");
    r.feasible = f[4] == "1";
    r.time_of_flight = in.number(f[5], "time_of_flight");
    r.rotation_maneuvers = static_cast<int>(in.integer(f[6], "rotation_maneuvers"));
    r.min_obstacle_distance = in.number(f[7], "min_obstacle_distance");
    r.curvature = in.number(f[8], "curvature");
    if (partial) r.solve_ms = in.number(f[9], "solve_ms");
    out.push_back(r);
  }
  return out;
}

void applyTimingCsv(const std::string& text, const std::string& file, std::vector<StatsRunResult>& results) {
  std::string header;
  const auto lines = bodyLines(text, file, &header);
  if (header != timingCsvHeader())
    throw InputError(InputLocation{file, "", 1, 0},
                     "unexpected header '" + header + "', expected '" + timingCsvHeader() + "'");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const LineReader in{file, static_cast<int>(i) + 2};
    if (lines[i].empty()) continue;
    const auto f = split(lines[i], ',');
    if (f.size() != 3) throw in.error("expected 3 columns, got " + std::to_string(f.size()));
    const int run = static_cast<int>(in.integer(f[0], "run"));
    const double w = in.number(f[1], "weight");
    const double ms = in.number(f[2], "solve_ms");
    for (auto& r : results)
      if (r.run == run && std::abs(r.weight - w) <= 1e-9 * std::max(1.0, std::abs(w))) r.solve_ms = ms;
  }
}

std::string statsTableCsv(const std::vector<StatsTableColumn>& table) {
  std::ostringstream o;
  o << "quantity";
  for (const auto& c : table) o << "," << formatWeight(c.weight);
  o << "\n";
  auto row = [&](const char* name, auto value) {
    o << name;
    for (const auto& c : table) o << "," << value(c);
    o << "\n";
  };
  row("maneuvers_2", [](const StatsTableColumn& c) { return std::to_string(c.maneuvers_2); });
  row("maneuvers_1", [](const StatsTableColumn& c) { return std::to_string(c.maneuvers_1); });
  row("maneuvers_0", [](const StatsTableColumn& c) { return std::to_string(c.maneuvers_0); });
  row("avg_time_of_flight", [](const StatsTableColumn& c) { return fixed(c.avg_time_of_flight, 6); });
  row("avg_min_obstacle_distance",
      [](const StatsTableColumn& c) { return fixed(c.avg_min_obstacle_distance, 6); });
  row("avg_curvature", [](const StatsTableColumn& c) { return fixed(c.avg_curvature, 6); });
  row("feasible", [](const StatsTableColumn& c) { return std::to_string(c.feasible); });
  row("runs", [](const StatsTableColumn& c) { return std::to_string(c.runs); });
  row("maneuvers_more_than_2", [](const StatsTableColumn& c) { return std::to_string(c.maneuvers_more); });
  return o.str();
}

std::string statsTableMarkdown(const std::vector<StatsTableColumn>& table) {
  std::ostringstream o;
  o << "| objective weight |";
  for (const auto& c : table) o << " " << formatWeight(c.weight) << " |";
  o << "\n| :--- |";
  for (std::size_t i = 0; i < table.size(); ++i) o << " ---: |";
  o << "\n";
  auto row = [&](const char* name, auto value) {
    o << "| " << name << " |";
    for (const auto& c : table) o << " " << value(c) << " |";
    o << "\n";
  };
  row("2 rotation maneuvers", [](const StatsTableColumn& c) { return std::to_string(c.maneuvers_2); });
  row("1 rotation maneuver", [](const StatsTableColumn& c) { return std::to_string(c.maneuvers_1); });
  row("no rotation maneuvers", [](const StatsTableColumn& c) { return std::to_string(c.maneuvers_0); });
  row("avg. time of flight [s]", [](const StatsTableColumn& c) { return fixed(c.avg_time_of_flight, 2); });
  row("avg. min. obstacle distance [m]",
      [](const StatsTableColumn& c) { return fixed(c.avg_min_obstacle_distance, 3); });
  row("avg. trajectory curvature [rad]", [](const StatsTableColumn& c) { return fixed(c.avg_curvature, 3); });
  row("feasible / runs",
      [](const StatsTableColumn& c) { return std::to_string(c.feasible) + " / " + std::to_string(c.runs); });
  o << "\n\"2 rotation maneuvers\" counts runs with two or more";
  int more = 0;
  for (const auto& c : table) more += c.maneuvers_more;
  o << " (" << more << " with more than two); averages are over the feasible runs.\n";
  return o.str();
}

}  // namespace vleader
