#pragma once
// Text helpers of the statistics batch files (runs.csv, timing.csv, table.csv): exact headers and
// whole lines, since these files are machine-written and read back by resume and merge.

#include <string>
#include <vector>

#include "vleader/common/input_error.hpp"

namespace vleader::results_detail {

/// `decimals` fixed decimals; "nan", "inf", "-inf"; never "-0.000".
std::string fixed(double v, int decimals);

std::vector<std::string> split(const std::string& line, char sep);

/// Values of one line of `file`, with errors naming the file and the line.
struct LineReader {
  const std::string& file;
  int line;
  InputError error(const std::string& what) const { return InputError(InputLocation{file, "", line, 0}, what); }
  double number(const std::string& s, const char* column) const;
  long long integer(const std::string& s, const char* column) const;
};

/// The complete lines of a text after its header; a last line without newline is dropped.
std::vector<std::string> bodyLines(const std::string& text, const std::string& file, std::string* header);

}  // namespace vleader::results_detail
