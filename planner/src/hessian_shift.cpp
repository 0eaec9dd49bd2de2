#include "hessian_shift.hpp"

#include <algorithm>
#include <vector>

#include "vleader/planner/control_element.hpp"

namespace vleader {

Eigen::MatrixXd shiftedHessian(const Eigen::MatrixXd& old, int old_fixed, int new_elements, int fixed) {
  const int old_elements = static_cast<int>(old.rows()) / kElementVars;
  if (old.rows() != old.cols() || old.rows() == 0 || old_fixed != fixed) return {};
  std::vector<int> from(new_elements, -1);
  if (new_elements == old_elements) {
    // (With no variable elements left, M = 0, the shift appends a hover element: the last has no
    // predecessor in the old vector.)
    for (int j = 0; j < new_elements; ++j) from[j] = j < fixed ? j + 1 : (j == fixed ? -1 : j);
    for (int& f : from)
      if (f >= old_elements) f = -1;
  } else if (new_elements == old_elements - 1) {
    for (int j = 0; j < new_elements; ++j) from[j] = j + 1;
  } else {
    return {};
  }
  const int n = kElementVars * new_elements;
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n, n);
  for (int a = 0; a < new_elements; ++a) {
    if (from[a] < 0) {
      const int src = kElementVars * std::min(fixed, old_elements - 1);
      for (int k = 0; k < kElementVars; ++k)
        h(kElementVars * a + k, kElementVars * a + k) = old(src + k, src + k);
      continue;
    }
    for (int b = 0; b < new_elements; ++b)
      if (from[b] >= 0)
        h.block<kElementVars, kElementVars>(kElementVars * a, kElementVars * b) =
            old.block<kElementVars, kElementVars>(kElementVars * from[a], kElementVars * from[b]);
  }
  return h;
}

}  // namespace vleader
