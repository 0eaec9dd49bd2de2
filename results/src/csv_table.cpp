#include "csv_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "vleader/common/atomic_file.hpp"
#include "vleader/common/input_error.hpp"

namespace vleader::results_detail {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  for (auto& s : out) {
    const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    s = b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  }
  return out;
}

}  // namespace

void fail(const std::string& file, int line, const std::string& what, const std::string& key) {
  throw InputError({file, key, line, 0}, what);
}

double parseNumber(const std::string& s, const std::string& file, int line, const std::string& column) {
  double v = 0;
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (!s.empty() && *begin == '+') ++begin;
  const auto res = std::from_chars(begin, end, v);
  if (s.empty() || res.ec != std::errc() || res.ptr != end)
    fail(file, line, "column '" + column + "': '" + s + "' is not a number");
  if (!std::isfinite(v)) fail(file, line, "column '" + column + "': value is not finite");
  return v;
}

int CsvTable::column(const std::string& name, bool required) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) {
    if (required) fail(file, 1, "missing column '" + name + "' in the header");
    return -1;
  }
  return int(it - header.begin());
}

CsvTable readCsvTable(const std::string& path, bool has_header) {
  CsvTable csv;
  csv.file = path;
  // Result logs of long flights are large; the bound is readFile's for result logs.
  std::istringstream in(readFile(path, kMaxLargeInputBytes));
  std::string line;
  int n = 0;
  std::size_t width = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    auto fields = splitCsv(line);
    if (has_header && csv.header.empty()) {
      csv.header = fields;
      width = fields.size();
      continue;
    }
    if (width == 0) width = fields.size();
    if (fields.size() != width)
      fail(path, n, "expected " + std::to_string(width) + " fields, found " + std::to_string(fields.size()));
    csv.rows.emplace_back(n, std::move(fields));
  }
  if (has_header && csv.header.empty()) fail(path, 0, "empty file (no header)");
  return csv;
}

void forEachRobotRow(const std::string& path, const std::vector<const char*>& names, std::size_t required,
                     const std::function<void(std::string robot, const std::vector<double>& values)>& row) {
  const CsvTable csv = readCsvTable(path);
  std::vector<int> cols;
  for (std::size_t k = 0; k < names.size(); ++k) cols.push_back(csv.column(names[k], k < required));
  const int cr = csv.column("robot", true);
  std::vector<double> values(names.size());
  for (const auto& [line, f] : csv.rows) {
    if (f[std::size_t(cr)].empty()) fail(path, line, "empty robot name");
    for (std::size_t k = 0; k < names.size(); ++k)
      values[k] = cols[k] < 0 ? 0.0 : parseNumber(f[std::size_t(cols[k])], path, line, names[k]);
    row(f[std::size_t(cr)], values);
  }
}

}  // namespace vleader::results_detail
