#include "stats_text.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace vleader::results_detail {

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

double LineReader::number(const std::string& s, const char* column) const {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) throw error(std::string(column) + ": '" + s + "' is not a number");
  return v;
}

long long LineReader::integer(const std::string& s, const char* column) const {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
    throw error(std::string(column) + ": '" + s + "' is not a non-negative integer");
  return std::stoll(s);
}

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

}  // namespace vleader::results_detail
