#include "vleader/results/stats_table_file.hpp"

#include <sstream>

#include "stats_text.hpp"
#include "vleader/common/atomic_file.hpp"
#include "vleader/results/stats_runs_file.hpp"

namespace vleader {

using namespace results_detail;

namespace {

using Column = StatsTableColumn;

// The integer rows of table.csv, in file order.
const std::vector<std::pair<const char*, int Column::*>>& countRows() {
  static const std::vector<std::pair<const char*, int Column::*>> rows = {
      {"maneuvers_2", &Column::maneuvers_2}, {"maneuvers_1", &Column::maneuvers_1},
      {"maneuvers_0", &Column::maneuvers_0}, {"feasible", &Column::feasible},
      {"runs", &Column::runs},               {"maneuvers_more_than_2", &Column::maneuvers_more}};
  return rows;
}

const std::vector<std::pair<const char*, double Column::*>>& averageRows() {
  static const std::vector<std::pair<const char*, double Column::*>> rows = {
      {"avg_time_of_flight", &Column::avg_time_of_flight},
      {"avg_min_obstacle_distance", &Column::avg_min_obstacle_distance},
      {"avg_curvature", &Column::avg_curvature}};
  return rows;
}

}  // namespace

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
  const auto& counts = countRows();
  for (int k = 0; k < 3; ++k)
    row(counts[k].first, [&](const Column& c) { return std::to_string(c.*counts[k].second); });
  for (const auto& [name, m] : averageRows()) row(name, [m = m](const Column& c) { return fixed(c.*m, 6); });
  for (int k = 3; k < 6; ++k)
    row(counts[k].first, [&](const Column& c) { return std::to_string(c.*counts[k].second); });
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
  row("2 rotation maneuvers", [](const Column& c) { return std::to_string(c.maneuvers_2); });
  row("1 rotation maneuver", [](const Column& c) { return std::to_string(c.maneuvers_1); });
  row("no rotation maneuvers", [](const Column& c) { return std::to_string(c.maneuvers_0); });
  row("avg. time of flight [s]", [](const Column& c) { return fixed(c.avg_time_of_flight, 2); });
  row("avg. min. obstacle distance [m]", [](const Column& c) { return fixed(c.avg_min_obstacle_distance, 3); });
  row("avg. trajectory curvature [rad]", [](const Column& c) { return fixed(c.avg_curvature, 3); });
  row("feasible / runs",
      [](const Column& c) { return std::to_string(c.feasible) + " / " + std::to_string(c.runs); });
  o << "\n\"2 rotation maneuvers\" counts runs with two or more";
  int more = 0;
  for (const auto& c : table) more += c.maneuvers_more;
  o << " (" << more << " with more than two); averages are over the feasible runs.\n";
  return o.str();
}

void writeStatsTableCsv(const std::string& path, const std::vector<StatsTableColumn>& table) {
  writeFileAtomically(path, statsTableCsv(table));
}

void writeStatsTableMarkdown(const std::string& path, const std::vector<StatsTableColumn>& table) {
  writeFileAtomically(path, statsTableMarkdown(table));
}

std::vector<StatsTableColumn> readStatsTableCsv(const std::string& path) {
  std::string header;
  const auto lines = bodyLines(readFile(path), path, &header);
  const auto weights = split(header, ',');
  if (weights.empty() || weights[0] != "quantity")
    throw InputError(InputLocation{path, "", 1, 0}, "expected a header 'quantity,<weight>,...'");
  std::vector<StatsTableColumn> table(weights.size() - 1);
  for (std::size_t k = 1; k < weights.size(); ++k)
    table[k - 1].weight = LineReader{path, 1}.number(weights[k], "weight");
  std::size_t seen = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const LineReader in{path, static_cast<int>(i) + 2};
    const auto f = split(lines[i], ',');
    if (f.size() != weights.size())
      throw in.error("expected " + std::to_string(weights.size()) + " columns, got " + std::to_string(f.size()));
    bool known = false;
    for (const auto& [name, m] : countRows())
      if (f[0] == name) {
        known = true;
        for (std::size_t k = 1; k < f.size(); ++k) table[k - 1].*m = static_cast<int>(in.integer(f[k], name));
      }
    for (const auto& [name, m] : averageRows())
      if (f[0] == name) {
        known = true;
        for (std::size_t k = 1; k < f.size(); ++k) table[k - 1].*m = in.number(f[k], name);
      }
    if (!known) throw in.error("unknown row '" + f[0] + "'");
    ++seen;
  }
  if (seen != countRows().size() + averageRows().size())
    throw InputError(InputLocation{path, "", 0, 0}, "expected " +
                                                        std::to_string(countRows().size() + averageRows().size()) +
                                                        " rows, found " + std::to_string(seen));
  return table;
}

}  // namespace vleader
