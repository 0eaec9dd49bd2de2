#pragma once
// Reading the comma-separated result files (trajectory.csv, objectives.csv, mrs/*.txt): columns
// found by header name, so a reader keeps working when columns are added; every error is an
// InputError naming the file, the line and the column.

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace vleader::results_detail {

[[noreturn]] void fail(const std::string& file, int line, const std::string& what, const std::string& key = "");

/// A finite number in C-locale notation ("+1", "1e-3"); else fails naming `column` at `line`.
double parseNumber(const std::string& s, const std::string& file, int line, const std::string& column);

struct CsvTable {
  std::string file;
  std::vector<std::string> header;  ///< empty for a file without a header line
  std::vector<std::pair<int, std::vector<std::string>>> rows;  ///< (1-based line, trimmed fields)

  /// The index of column `name`; -1 when absent and not required (fails when required).
  int column(const std::string& name, bool required) const;
};

/// Reads `path`; blank lines are skipped, every row must have as many fields as the first line
/// (the header when `has_header`).
CsvTable readCsvTable(const std::string& path, bool has_header = true);

/// The rows of a log with a `robot` column and the numeric columns `names`, in file order: for each
/// row, `row(robot, values)` with the values in the order of `names`. The first `required` names
/// must be in the header; an absent later one reads as 0. An empty robot name fails.
void forEachRobotRow(const std::string& path, const std::vector<const char*>& names, std::size_t required,
                     const std::function<void(std::string robot, const std::vector<double>& values)>& row);

}  // namespace vleader::results_detail
