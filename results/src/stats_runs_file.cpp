#include "vleader/results/stats_runs_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "stats_text.hpp"
#include "vleader/common/atomic_file.hpp"
#include "vleader/common/input_error.hpp"

namespace vleader {

using namespace results_detail;

namespace {

std::string joinLines(const std::string& header, const std::vector<StatsRunResult>& results,
                      std::string (*line)(const StatsRunResult&)) {
  std::string out = header + "\n";
  for (const auto& r : results) out += line(r) + "\n";
  return out;
}

StatsRunResult parseRunLine(const LineReader& in, const std::vector<std::string>& f, bool partial) {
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
  return r;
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
  return std::to_string(r.run) + "," + formatWeight(r.weight) + "," + std::to_string(r.seed) + "," + r.status +
         "," + (r.feasible ? "1" : "0") + "," + fixed(r.time_of_flight, 6) + "," +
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
    out.push_back(parseRunLine(in, f, partial));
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

std::vector<StatsRunResult> writeRunsCsv(const std::string& path, const std::vector<StatsRunResult>& results) {
  const std::string text = joinLines(runsCsvHeader(), results, runsCsvLine);
  auto as_written = parseRunsCsv(text, path);
  writeFileAtomically(path, text);
  return as_written;
}

std::vector<StatsRunResult> readRunsCsv(const std::string& path) {
  return parseRunsCsv(readFile(path, kMaxLargeInputBytes), path);
}

void writeTimingCsv(const std::string& path, const std::vector<StatsRunResult>& results) {
  writeFileAtomically(path, joinLines(timingCsvHeader(), results, timingCsvLine));
}

void readTimingCsv(const std::string& path, std::vector<StatsRunResult>& results) {
  applyTimingCsv(readFile(path, kMaxLargeInputBytes), path, results);
}

PartialRunsFile::PartialRunsFile(const std::string& path, const std::vector<StatsRunResult>& kept) : path_(path) {
  writeFileAtomically(path, joinLines(partialCsvHeader(), kept, partialCsvLine));
  out_.open(path, std::ios::app);
  if (!out_) throw InputError({path, "", 0, 0}, "cannot open for appending");
}

void PartialRunsFile::append(const StatsRunResult& r) {
  out_ << partialCsvLine(r) << "\n" << std::flush;
  if (!out_) throw InputError({path_, "", 0, 0}, "write failed (is the disk full?)");
}

}  // namespace vleader
