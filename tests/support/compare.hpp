#pragma once
// One matrix/vector comparison helper with explicit absolute/relative modes.
// Prints both matrices and the worst entry on failure.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

namespace vleader::test {

enum class Tol { Absolute, Relative };

/// Relative: |a − b| ≤ tol · max(1, |b|) per entry (the 1 keeps entries near zero absolute).
template <class A, class B>
::testing::AssertionResult compareMatrices(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b,
                                           double tol, Tol mode = Tol::Absolute) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure()
           << "size " << a.rows() << "x" << a.cols() << " vs " << b.rows() << "x" << b.cols();
  double worst = 0.0;
  Eigen::Index wr = 0, wc = 0;
  for (Eigen::Index r = 0; r < a.rows(); ++r)
    for (Eigen::Index c = 0; c < a.cols(); ++c) {
      const double scale = mode == Tol::Relative ? std::max(1.0, std::abs(double(b(r, c)))) : 1.0;
      const double err = std::abs(double(a(r, c)) - double(b(r, c))) / scale;
      if (!(err <= worst)) {  // also catches NaN
        worst = std::isnan(err) ? INFINITY : err;
        wr = r;
        wc = c;
      }
    }
  if (worst <= tol) return ::testing::AssertionSuccess();
  std::ostringstream s;
  s << "worst " << (mode == Tol::Relative ? "relative" : "absolute") << " error " << worst << " > " << tol
    << " at (" << wr << "," << wc << "): " << a(wr, wc) << " vs " << b(wr, wc);
  if (a.size() <= 64) s << "\nactual:\n" << a << "\nexpected:\n" << b;
  return ::testing::AssertionFailure() << s.str();
}

/// h = ε^(1/3): the central difference's step that balances its truncation (~h²) against its
/// round-off (~ε/h); also a relative tolerance for derivatives checked with it.
inline const double kCentralStep = std::cbrt(std::numeric_limits<double>::epsilon());

/// Central finite-difference Jacobian of f: R^n -> R^m at x with step h·max(1,|x_i|).
inline Eigen::MatrixXd numericJacobian(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f,
                                       const Eigen::VectorXd& x, double h = 1e-6) {
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd J(f0.size(), x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double step = h * std::max(1.0, std::abs(x[i]));
    Eigen::VectorXd xp = x, xm = x;
    xp[i] += step;
    xm[i] -= step;
    J.col(i) = (f(xp) - f(xm)) / (2 * step);
  }
  return J;
}

}  // namespace vleader::test
