#pragma once
// Numbers as the result files print them: fixed precision, C locale, never "-0", so equal results
// are equal bytes.

#include <cmath>
#include <cstdio>
#include <ostream>

namespace vleader::results_detail {

/// printf format `f` (one double); values within 5e-7 of zero print as 0 (no "-0.000000").
inline void putFixed(std::ostream& o, double v, const char* f = "%.6f") {
  char buf[64];
  if (std::abs(v) < 5e-7) v = 0.0;
  std::snprintf(buf, sizeof buf, f, v);
  o << buf;
}

}  // namespace vleader::results_detail
