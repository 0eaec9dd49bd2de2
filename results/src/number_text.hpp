#pragma once
// Numbers as the result files print them: fixed precision, C locale, never "-0", so equal results
// are equal bytes.

#include <cmath>
#include <cstdio>
#include <ostream>

namespace vleader::results_detail {

/// printf format `f` (one double); a value that rounds to zero at the format's precision prints
/// without its sign (no "-0.000000", no "-0.0000").
inline void putFixed(std::ostream& o, double v, const char* f = "%.6f") {
  char buf[64];
  if (std::abs(v) < 5e-7) v = 0.0;
  std::snprintf(buf, sizeof buf, f, v);
  const char* text = buf;
  if (buf[0] == '-') {
    bool zero = true;
    for (const char* c = buf + 1; *c && zero; ++c) zero = (*c == '0' || *c == '.');
    if (zero) ++text;
  }
  o << text;
}

}  // namespace vleader::results_detail
