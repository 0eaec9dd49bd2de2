// Problems 1–60 of Hock & Schittkowski (1981), one function per problem: formulas, starting
// points, bounds, optimal values and points as the book gives them (hock_schittkowski.hpp).
// Where the book's x* or f* is a rounded or known-inaccurate figure, the comment says what is
// used instead and why. Indices are 0-based here: the book's x1 is x[0].

#include "hock_schittkowski.hpp"

#include <cmath>
#include <initializer_list>

namespace vleader::test {

HockSchittkowskiProblem::HockSchittkowskiProblem(int no, int n, int m) : number(no), n_(n), m_(m) {
  x0 = Eigen::VectorXd::Zero(n);
  xl = Eigen::VectorXd::Constant(n, -kHsInfinity);
  xu = Eigen::VectorXd::Constant(n, kHsInfinity);
  gl = Eigen::VectorXd::Zero(m);
  gu = Eigen::VectorXd::Constant(m, kHsInfinity);
  for (int r = 0; r < m; ++r)
    for (int c = 0; c < n; ++c) structure_.emplace_back(r, c);
}

void HockSchittkowskiProblem::bounds(Eigen::VectorXd& x_l, Eigen::VectorXd& x_u, Eigen::VectorXd& g_l,
                                     Eigen::VectorXd& g_u) const {
  x_l = xl;
  x_u = xu;
  g_l = gl;
  g_u = gu;
}

void HockSchittkowskiProblem::evaluate(const Eigen::VectorXd& x, bool derivatives, NlpEvaluation& out) const {
  Eigen::VectorXd df = Eigen::VectorXd::Zero(n_);
  Eigen::MatrixXd dg = Eigen::MatrixXd::Zero(m_, n_);
  out.g = Eigen::VectorXd::Zero(m_);
  eval(x, out.f, df, out.g, dg);
  if (!derivatives) return;
  out.grad = df;
  out.jac_values.resize(static_cast<Eigen::Index>(m_) * n_);
  for (int r = 0; r < m_; ++r)
    for (int c = 0; c < n_; ++c) out.jac_values[r * n_ + c] = dg(r, c);
}

void HockSchittkowskiProblem::secondDerivatives(const Eigen::VectorXd& x, Eigen::MatrixXd& hf,
                                                std::vector<Eigen::MatrixXd>& hg) const {
  hf = Eigen::MatrixXd::Zero(n_, n_);
  hg.assign(static_cast<size_t>(m_), Eigen::MatrixXd::Zero(n_, n_));
  hessian(x, hf, hg);
}

bool HockSchittkowskiProblem::lagrangianHessian(const Eigen::VectorXd& x, double sigma,
                                                const Eigen::VectorXd& lambda, Eigen::MatrixXd& h) const {
  if (!hessian) return false;
  std::vector<Eigen::MatrixXd> hg;
  secondDerivatives(x, h, hg);
  h *= sigma;
  for (int i = 0; i < m_; ++i) h += lambda[i] * hg[static_cast<size_t>(i)];
  return true;
}

namespace {

using V = Eigen::VectorXd;
using M = Eigen::MatrixXd;
using P = HockSchittkowskiProblem;

V vec(std::initializer_list<double> v) {
  V out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double d : v) out[i++] = d;
  return out;
}

// Sets the off-diagonal pair (i, j), (j, i) of a symmetric matrix.
void sym(M& h, int i, int j, double v) {
  h(i, j) = v;
  h(j, i) = v;
}

// Adds the Hessian of φ(x_i − x_j) with φ'' = c: c (e_i − e_j)(e_i − e_j)ᵀ.
void addDifference(M& h, int i, int j, double c) {
  h(i, i) += c;
  h(j, j) += c;
  h(i, j) -= c;
  h(j, i) -= c;
}

// −scale · Π x_k: ∂²/∂x_i∂x_j = −scale · Π_{k ≠ i, j} x_k (i ≠ j), diagonal 0 (problems 40, 45).
void negativeProductHessian(const V& x, double scale, M& h) {
  const int n = static_cast<int>(x.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      double others = 1;
      for (int k = 0; k < n; ++k)
        if (k != i && k != j) others *= x[k];
      sym(h, i, j, -scale * others);
    }
}

// Rosenbrock's function 100 (x2 − x1²)² + (1 − x1)², the objective of problems 1, 2, 15–17, 20, 58.
void rosenbrock(const V& x, double& f, V& df) {
  const double r = x[1] - x[0] * x[0];
  f = 100 * r * r + (1 - x[0]) * (1 - x[0]);
  df[0] = -400 * x[0] * r - 2 * (1 - x[0]);
  df[1] = 200 * r;
}

void rosenbrockHessian(const V& x, M& h) {
  h(0, 0) = 1200 * x[0] * x[0] - 400 * x[1] + 2;
  sym(h, 0, 1, -400 * x[0]);
  h(1, 1) = 200;
}

P hs1() {
  P p(1, 2, 0);
  p.x0 = vec({-2, 1});
  p.xl[1] = -1.5;
  p.f_star = 0;
  p.x_star = vec({1, 1});
  p.eval = [](const V& x, double& f, V& df, V&, M&) { rosenbrock(x, f, df); };
  p.hessian = [](const V& x, M& hf, std::vector<M>&) { rosenbrockHessian(x, hf); };
  return p;
}

P hs2() {
  P p(2, 2, 0);
  p.x0 = vec({-2, 1});
  p.xl[1] = 1.5;
  // The book gives x1* and f* to 10 digits.
  p.f_star = 0.0504261879;
  p.x_star = vec({1.2243707487, 1.5});
  p.star_tolerance = 1e-9;
  p.eval = [](const V& x, double& f, V& df, V&, M&) { rosenbrock(x, f, df); };
  p.hessian = [](const V& x, M& hf, std::vector<M>&) { rosenbrockHessian(x, hf); };
  return p;
}

P hs3() {
  P p(3, 2, 0);
  p.x0 = vec({10, 1});
  p.xl[1] = 0;
  p.f_star = 0;
  p.x_star = vec({0, 0});
  p.eval = [](const V& x, double& f, V& df, V&, M&) {
    const double d = x[1] - x[0];
    f = x[1] + 1e-5 * d * d;
    df[0] = -2e-5 * d;
    df[1] = 1 + 2e-5 * d;
  };
  p.hessian = [](const V&, M& hf, std::vector<M>&) { addDifference(hf, 0, 1, 2e-5); };
  return p;
}

P hs4() {
  P p(4, 2, 0);
  p.x0 = vec({1.125, 0.125});
  p.xl = vec({1, 0});
  p.f_star = 8.0 / 3.0;
  p.x_star = vec({1, 0});
  p.eval = [](const V& x, double& f, V& df, V&, M&) {
    const double a = x[0] + 1;
    f = a * a * a / 3 + x[1];
    df[0] = a * a;
    df[1] = 1;
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>&) { hf(0, 0) = 2 * (x[0] + 1); };
  return p;
}

P hs5() {
  P p(5, 2, 0);
  p.x0 = vec({0, 0});
  p.xl = vec({-1.5, -3});
  p.xu = vec({4, 3});
  p.f_star = -std::sqrt(3.0) / 2 - M_PI / 3;
  p.x_star = vec({-M_PI / 3 + 0.5, -M_PI / 3 - 0.5});
  p.eval = [](const V& x, double& f, V& df, V&, M&) {
    const double d = x[0] - x[1];
    f = std::sin(x[0] + x[1]) + d * d - 1.5 * x[0] + 2.5 * x[1] + 1;
    const double c = std::cos(x[0] + x[1]);
    df[0] = c + 2 * d - 1.5;
    df[1] = c - 2 * d + 2.5;
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>&) {
    hf.setConstant(-std::sin(x[0] + x[1]));
    addDifference(hf, 0, 1, 2);
  };
  return p;
}

P hs6() {
  P p(6, 2, 1);
  p.equality(0);
  p.x0 = vec({-1.2, 1});
  p.f_star = 0;
  p.x_star = vec({1, 1});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    f = (1 - x[0]) * (1 - x[0]);
    df[0] = -2 * (1 - x[0]);
    g[0] = 10 * (x[1] - x[0] * x[0]);
    dg(0, 0) = -20 * x[0];
    dg(0, 1) = 10;
  };
  p.hessian = [](const V&, M& hf, std::vector<M>& hg) {
    hf(0, 0) = 2;
    hg[0](0, 0) = -20;
  };
  return p;
}

P hs7() {
  P p(7, 2, 1);
  p.equality(0);
  p.x0 = vec({2, 2});
  p.f_star = -std::sqrt(3.0);
  p.x_star = vec({0, std::sqrt(3.0)});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    const double a = 1 + x[0] * x[0];
    f = std::log(a) - x[1];
    df[0] = 2 * x[0] / a;
    df[1] = -1;
    g[0] = a * a + x[1] * x[1] - 4;
    dg(0, 0) = 4 * x[0] * a;
    dg(0, 1) = 2 * x[1];
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>& hg) {
    const double a = 1 + x[0] * x[0];
    hf(0, 0) = 2 * (1 - x[0] * x[0]) / (a * a);
    hg[0](0, 0) = 4 + 12 * x[0] * x[0];
    hg[0](1, 1) = 2;
  };
  return p;
}

P hs8() {
  P p(8, 2, 2);
  p.equality(0);
  p.equality(1);
  p.x0 = vec({2, 1});
  p.f_star = -1;
  // The intersection x1² + x2² = 25, x1 x2 = 9 in the first quadrant, exactly.
  p.x_star = vec({(std::sqrt(43.0) + std::sqrt(7.0)) / 2, (std::sqrt(43.0) - std::sqrt(7.0)) / 2});
  p.note = "constant objective: any feasible point is optimal";
  p.eval = [](const V& x, double& f, V&, V& g, M& dg) {
    f = -1;
    g[0] = x[0] * x[0] + x[1] * x[1] - 25;
    g[1] = x[0] * x[1] - 9;
    dg(0, 0) = 2 * x[0];
    dg(0, 1) = 2 * x[1];
    dg(1, 0) = x[1];
    dg(1, 1) = x[0];
  };
  p.hessian = [](const V&, M&, std::vector<M>& hg) {
    hg[0].diagonal() << 2, 2;
    sym(hg[1], 0, 1, 1);
  };
  return p;
}

P hs9() {
  P p(9, 2, 1);
  p.equality(0);
  p.x0 = vec({0, 0});
  p.f_star = -0.5;
  p.x_star = vec({-3, -4});  // x* = (12k − 3, 16k − 4) for any integer k; k = 0
  p.note = "optimal points (12k - 3, 16k - 4) for every integer k";
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    const double a = M_PI * x[0] / 12, b = M_PI * x[1] / 16;
    f = std::sin(a) * std::cos(b);
    df[0] = M_PI / 12 * std::cos(a) * std::cos(b);
    df[1] = -M_PI / 16 * std::sin(a) * std::sin(b);
    g[0] = 4 * x[0] - 3 * x[1];
    dg(0, 0) = 4;
    dg(0, 1) = -3;
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>&) {
    const double a = M_PI * x[0] / 12, b = M_PI * x[1] / 16, ka = M_PI / 12, kb = M_PI / 16;
    hf(0, 0) = -ka * ka * std::sin(a) * std::cos(b);
    sym(hf, 0, 1, -ka * kb * std::cos(a) * std::sin(b));
    hf(1, 1) = -kb * kb * std::sin(a) * std::cos(b);
  };
  return p;
}

P hs10() {
  P p(10, 2, 1);
  p.x0 = vec({-10, 10});
  p.f_star = -1;
  p.x_star = vec({0, 1});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    f = x[0] - x[1];
    df[0] = 1;
    df[1] = -1;
    g[0] = -3 * x[0] * x[0] + 2 * x[0] * x[1] - x[1] * x[1] + 1;
    dg(0, 0) = -6 * x[0] + 2 * x[1];
    dg(0, 1) = 2 * x[0] - 2 * x[1];
  };
  p.hessian = [](const V&, M&, std::vector<M>& hg) { hg[0] << -6, 2, 2, -2; };
  return p;
}

P hs11() {
  P p(11, 2, 1);
  p.x0 = vec({4.9, 0.1});
  // f* as published (10 digits); x* is the root of 2 x1³ + x1 − 5 = 0 (stationarity on the active
  // parabola x2 = x1²), to 11 digits, instead of the book's closed form.
  p.f_star = -8.498464223;
  p.x_star = vec({1.2347728251, 1.2347728251 * 1.2347728251});
  p.star_tolerance = 1e-9;
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    f = (x[0] - 5) * (x[0] - 5) + x[1] * x[1] - 25;
    df[0] = 2 * (x[0] - 5);
    df[1] = 2 * x[1];
    g[0] = -x[0] * x[0] + x[1];
    dg(0, 0) = -2 * x[0];
    dg(0, 1) = 1;
  };
  p.hessian = [](const V&, M& hf, std::vector<M>& hg) {
    hf.diagonal() << 2, 2;
    hg[0](0, 0) = -2;
  };
  return p;
}

P hs12() {
  P p(12, 2, 1);
  p.x0 = vec({0, 0});
  p.f_star = -30;
  p.x_star = vec({2, 3});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    f = 0.5 * x[0] * x[0] + x[1] * x[1] - x[0] * x[1] - 7 * x[0] - 7 * x[1];
    df[0] = x[0] - x[1] - 7;
    df[1] = 2 * x[1] - x[0] - 7;
    g[0] = 25 - 4 * x[0] * x[0] - x[1] * x[1];
    dg(0, 0) = -8 * x[0];
    dg(0, 1) = -2 * x[1];
  };
  p.hessian = [](const V&, M& hf, std::vector<M>& hg) {
    hf << 1, -1, -1, 2;
    hg[0].diagonal() << -8, -2;
  };
  return p;
}

P hs13() {
  P p(13, 2, 1);
  p.x0 = vec({-2, -2});
  p.xl = vec({0, 0});
  p.f_star = 1;
  p.x_star = vec({1, 0});
  // At x* the active constraint's gradient (0, −1) and the bound's (0, 1) are parallel: no
  // multipliers exist (the book's example of a failing constraint qualification).
  p.kkt_at_star = false;
  // Violating the cubic row by v lets x1 exceed 1 by v^(1/3): 1e-9 of violation buys 2e-3 of f.
  p.lower_values_possible = true;
  p.note = "x* is no KKT point (constraint qualification fails)";
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    f = (x[0] - 2) * (x[0] - 2) + x[1] * x[1];
    df[0] = 2 * (x[0] - 2);
    df[1] = 2 * x[1];
    const double a = 1 - x[0];
    g[0] = a * a * a - x[1];
    dg(0, 0) = -3 * a * a;
    dg(0, 1) = -1;
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>& hg) {
    hf.diagonal() << 2, 2;
    hg[0](0, 0) = 6 * (1 - x[0]);
  };
  return p;
}

P hs14() {
  P p(14, 2, 2);
  p.equality(1);
  p.x0 = vec({2, 2});
  const double s7 = std::sqrt(7.0);
  p.f_star = 9 - 23 * s7 / 8;
  p.x_star = vec({0.5 * (s7 - 1), 0.25 * (s7 + 1)});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    f = (x[0] - 2) * (x[0] - 2) + (x[1] - 1) * (x[1] - 1);
    df[0] = 2 * (x[0] - 2);
    df[1] = 2 * (x[1] - 1);
    g[0] = -x[0] * x[0] / 4 - x[1] * x[1] + 1;
    dg(0, 0) = -x[0] / 2;
    dg(0, 1) = -2 * x[1];
    g[1] = x[0] - 2 * x[1] + 1;
    dg(1, 0) = 1;
    dg(1, 1) = -2;
  };
  p.hessian = [](const V&, M& hf, std::vector<M>& hg) {
    hf.diagonal() << 2, 2;
    hg[0].diagonal() << -0.5, -2;
  };
  return p;
}

P hs15() {
  P p(15, 2, 2);
  p.x0 = vec({-2, 1});
  p.xu[0] = 0.5;  // the only bound: x2 is free
  p.f_star = 306.5;
  p.x_star = vec({0.5, 2});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    rosenbrock(x, f, df);
    g[0] = x[0] * x[1] - 1;
    dg(0, 0) = x[1];
    dg(0, 1) = x[0];
    g[1] = x[0] + x[1] * x[1];
    dg(1, 0) = 1;
    dg(1, 1) = 2 * x[1];
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>& hg) {
    rosenbrockHessian(x, hf);
    sym(hg[0], 0, 1, 1);
    hg[1](1, 1) = 2;
  };
  return p;
}

P hs16() {
  P p(16, 2, 2);
  p.x0 = vec({-2, 1});
  p.xl[0] = -0.5;
  p.xu = vec({0.5, 1});
  p.f_star = 0.25;
  p.x_star = vec({0.5, 0.25});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    rosenbrock(x, f, df);
    g[0] = x[0] + x[1] * x[1];
    dg(0, 0) = 1;
    dg(0, 1) = 2 * x[1];
    g[1] = x[0] * x[0] + x[1];
    dg(1, 0) = 2 * x[0];
    dg(1, 1) = 1;
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>& hg) {
    rosenbrockHessian(x, hf);
    hg[0](1, 1) = 2;
    hg[1](0, 0) = 2;
  };
  return p;
}

P hs17() {
  P p(17, 2, 2);
  p.x0 = vec({-2, 1});
  p.xl[0] = -0.5;
  p.xu = vec({0.5, 1});
  p.f_star = 1;
  p.x_star = vec({0, 0});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    rosenbrock(x, f, df);
    g[0] = x[1] * x[1] - x[0];
    dg(0, 0) = -1;
    dg(0, 1) = 2 * x[1];
    g[1] = x[0] * x[0] - x[1];
    dg(1, 0) = 2 * x[0];
    dg(1, 1) = -1;
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>& hg) {
    rosenbrockHessian(x, hf);
    hg[0](1, 1) = 2;
    hg[1](0, 0) = 2;
  };
  return p;
}

P hs18() {
  P p(18, 2, 2);
  p.x0 = vec({2, 2});
  p.xl = vec({2, 0});
  p.xu = vec({50, 50});
  p.f_star = 5;
  p.x_star = vec({std::sqrt(250.0), std::sqrt(2.5)});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    f = 0.01 * x[0] * x[0] + x[1] * x[1];
    df[0] = 0.02 * x[0];
    df[1] = 2 * x[1];
    g[0] = x[0] * x[1] - 25;
    dg(0, 0) = x[1];
    dg(0, 1) = x[0];
    g[1] = x[0] * x[0] + x[1] * x[1] - 25;
    dg(1, 0) = 2 * x[0];
    dg(1, 1) = 2 * x[1];
  };
  p.hessian = [](const V&, M& hf, std::vector<M>& hg) {
    hf.diagonal() << 0.02, 2;
    sym(hg[0], 0, 1, 1);
    hg[1].diagonal() << 2, 2;
  };
  return p;
}

P hs19() {
  P p(19, 2, 2);
  p.x0 = vec({20.1, 5.84});
  p.xl = vec({13, 0});
  p.xu = vec({100, 100});
  // x2* to 8 digits and f* to 9 as published.
  p.f_star = -6961.81381;
  p.x_star = vec({14.095, 0.84296079});
  p.star_tolerance = 1e-8;
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    const double a = x[0] - 10, b = x[1] - 20;
    f = a * a * a + b * b * b;
    df[0] = 3 * a * a;
    df[1] = 3 * b * b;
    g[0] = (x[0] - 5) * (x[0] - 5) + (x[1] - 5) * (x[1] - 5) - 100;
    dg(0, 0) = 2 * (x[0] - 5);
    dg(0, 1) = 2 * (x[1] - 5);
    g[1] = -(x[1] - 5) * (x[1] - 5) - (x[0] - 6) * (x[0] - 6) + 82.81;
    dg(1, 0) = -2 * (x[0] - 6);
    dg(1, 1) = -2 * (x[1] - 5);
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>& hg) {
    hf.diagonal() << 6 * (x[0] - 10), 6 * (x[1] - 20);
    hg[0].diagonal() << 2, 2;
    hg[1].diagonal() << -2, -2;
  };
  return p;
}

P hs20() {
  P p(20, 2, 3);
  p.x0 = vec({-2, 1});
  p.xl[0] = -0.5;
  p.xu[0] = 0.5;
  p.f_star = 81.5 - 25 * std::sqrt(3.0);
  p.x_star = vec({0.5, 0.5 * std::sqrt(3.0)});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    rosenbrock(x, f, df);
    g[0] = x[0] + x[1] * x[1];
    dg(0, 0) = 1;
    dg(0, 1) = 2 * x[1];
    g[1] = x[0] * x[0] + x[1];
    dg(1, 0) = 2 * x[0];
    dg(1, 1) = 1;
    g[2] = x[0] * x[0] + x[1] * x[1] - 1;
    dg(2, 0) = 2 * x[0];
    dg(2, 1) = 2 * x[1];
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>& hg) {
    rosenbrockHessian(x, hf);
    hg[0](1, 1) = 2;
    hg[1](0, 0) = 2;
    hg[2].diagonal() << 2, 2;
  };
  return p;
}

P hs21() {
  P p(21, 2, 1);
  p.x0 = vec({-1, -1});
  p.xl = vec({2, -50});
  p.xu = vec({50, 50});
  p.f_star = -99.96;
  p.x_star = vec({2, 0});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    f = 0.01 * x[0] * x[0] + x[1] * x[1] - 100;
    df[0] = 0.02 * x[0];
    df[1] = 2 * x[1];
    g[0] = 10 * x[0] - x[1] - 10;
    dg(0, 0) = 10;
    dg(0, 1) = -1;
  };
  p.hessian = [](const V&, M& hf, std::vector<M>&) { hf.diagonal() << 0.02, 2; };
  return p;
}

P hs22() {
  P p(22, 2, 2);
  p.x0 = vec({2, 2});
  p.f_star = 1;
  p.x_star = vec({1, 1});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    f = (x[0] - 2) * (x[0] - 2) + (x[1] - 1) * (x[1] - 1);
    df[0] = 2 * (x[0] - 2);
    df[1] = 2 * (x[1] - 1);
    g[0] = -x[0] - x[1] + 2;
    dg(0, 0) = -1;
    dg(0, 1) = -1;
    g[1] = -x[0] * x[0] + x[1];
    dg(1, 0) = -2 * x[0];
    dg(1, 1) = 1;
  };
  p.hessian = [](const V&, M& hf, std::vector<M>& hg) {
    hf.diagonal() << 2, 2;
    hg[1](0, 0) = -2;
  };
  return p;
}

P hs23() {
  P p(23, 2, 5);
  p.x0 = vec({3, 1});
  p.xl = V::Constant(2, -50);
  p.xu = V::Constant(2, 50);
  p.f_star = 2;
  p.x_star = vec({1, 1});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    f = x[0] * x[0] + x[1] * x[1];
    df = 2 * x;
    g[0] = x[0] + x[1] - 1;
    dg.row(0) << 1, 1;
    g[1] = x[0] * x[0] + x[1] * x[1] - 1;
    dg.row(1) << 2 * x[0], 2 * x[1];
    g[2] = 9 * x[0] * x[0] + x[1] * x[1] - 9;
    dg.row(2) << 18 * x[0], 2 * x[1];
    g[3] = x[0] * x[0] - x[1];
    dg.row(3) << 2 * x[0], -1;
    g[4] = x[1] * x[1] - x[0];
    dg.row(4) << -1, 2 * x[1];
  };
  p.hessian = [](const V&, M& hf, std::vector<M>& hg) {
    hf.diagonal() << 2, 2;
    hg[1].diagonal() << 2, 2;
    hg[2].diagonal() << 18, 2;
    hg[3](0, 0) = 2;
    hg[4](1, 1) = 2;
  };
  return p;
}

P hs24() {
  P p(24, 2, 3);
  p.x0 = vec({1, 0.5});
  p.xl = vec({0, 0});
  const double s3 = std::sqrt(3.0);
  p.f_star = -1;
  p.x_star = vec({3, s3});
  p.eval = [s3](const V& x, double& f, V& df, V& g, M& dg) {
    const double c = 1 / (27 * s3), a = x[0] - 3, b3 = x[1] * x[1] * x[1];
    f = c * (a * a - 9) * b3;
    df[0] = c * 2 * a * b3;
    df[1] = c * (a * a - 9) * 3 * x[1] * x[1];
    g[0] = x[0] / s3 - x[1];
    dg.row(0) << 1 / s3, -1;
    g[1] = x[0] + s3 * x[1];
    dg.row(1) << 1, s3;
    g[2] = -x[0] - s3 * x[1] + 6;
    dg.row(2) << -1, -s3;
  };
  p.hessian = [s3](const V& x, M& hf, std::vector<M>&) {
    // f = c (a² − 9) x2³ with a = x1 − 3; the rows are linear.
    const double c = 1 / (27 * s3), a = x[0] - 3;
    hf(0, 0) = 2 * c * x[1] * x[1] * x[1];
    sym(hf, 0, 1, 6 * c * a * x[1] * x[1]);
    hf(1, 1) = 6 * c * (a * a - 9) * x[1];
  };
  return p;
}

P hs25() {
  P p(25, 3, 0);
  p.x0 = vec({100, 12.5, 3});
  p.xl = vec({0.1, 0, 0});
  p.xu = vec({100, 25.6, 5});
  p.f_star = 0;
  p.x_star = vec({50, 25, 1.5});
  // f = Σ r_i², r_i = −0.01 i + exp(−(u_i − x2)^x3 / x1), u_i = 25 + (−50 ln(0.01 i))^(2/3);
  // u_i − x2 > 0 on the whole box (u_99 = 25.63 > 25.6).
  p.eval = [](const V& x, double& f, V& df, V&, M&) {
    f = 0;
    for (int i = 1; i <= 99; ++i) {
      const double u = 25 + std::pow(-50 * std::log(0.01 * i), 2.0 / 3.0);
      const double d = u - x[1], q = std::pow(d, x[2]), e = std::exp(-q / x[0]);
      const double r = -0.01 * i + e;
      f += r * r;
      df[0] += 2 * r * e * q / (x[0] * x[0]);
      df[1] += 2 * r * e * x[2] * std::pow(d, x[2] - 1) / x[0];
      df[2] += -2 * r * e * q * std::log(d) / x[0];
    }
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>&) {
    // f = Σ r_i², r_i = −0.01 i + e_i, e_i = exp(φ_i), φ_i = −d^x3 / x1 with d = u_i − x2:
    // ∇²f = Σ 2 (∇e ∇eᵀ + r ∇²e), ∇e = e ∇φ, ∇²e = e (∇φ ∇φᵀ + ∇²φ).
    for (int i = 1; i <= 99; ++i) {
      const double u = 25 + std::pow(-50 * std::log(0.01 * i), 2.0 / 3.0);
      const double d = u - x[1], q = std::pow(d, x[2]), q1 = std::pow(d, x[2] - 1), ld = std::log(d);
      const double e = std::exp(-q / x[0]), r = -0.01 * i + e;
      V dphi(3);
      dphi << q / (x[0] * x[0]), x[2] * q1 / x[0], -q * ld / x[0];
      M hphi(3, 3);
      hphi(0, 0) = -2 * q / (x[0] * x[0] * x[0]);
      hphi(0, 1) = hphi(1, 0) = -x[2] * q1 / (x[0] * x[0]);
      hphi(0, 2) = hphi(2, 0) = q * ld / (x[0] * x[0]);
      hphi(1, 1) = -x[2] * (x[2] - 1) * std::pow(d, x[2] - 2) / x[0];
      hphi(1, 2) = hphi(2, 1) = q1 * (1 + x[2] * ld) / x[0];
      hphi(2, 2) = -q * ld * ld / x[0];
      const M ddt = dphi * dphi.transpose();
      hf += 2 * (e * e * ddt + r * e * (ddt + hphi));
    }
  };
  return p;
}

P hs26() {
  P p(26, 3, 1);
  p.equality(0);
  p.x0 = vec({-2.6, 2, 2});
  p.f_star = 0;
  p.x_star = vec({1, 1, 1});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    const double a = x[0] - x[1], b = x[1] - x[2];
    f = a * a + b * b * b * b;
    df << 2 * a, -2 * a + 4 * b * b * b, -4 * b * b * b;
    g[0] = (1 + x[1] * x[1]) * x[0] + std::pow(x[2], 4) - 3;
    dg.row(0) << 1 + x[1] * x[1], 2 * x[1] * x[0], 4 * std::pow(x[2], 3);
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>& hg) {
    const double b = x[1] - x[2];
    addDifference(hf, 0, 1, 2);
    addDifference(hf, 1, 2, 12 * b * b);
    sym(hg[0], 0, 1, 2 * x[1]);
    hg[0](1, 1) = 2 * x[0];
    hg[0](2, 2) = 12 * x[2] * x[2];
  };
  return p;
}

P hs27() {
  P p(27, 3, 1);
  p.equality(0);
  p.x0 = vec({2, 2, 2});
  p.f_star = 0.04;
  p.x_star = vec({-1, 1, 0});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    const double r = x[1] - x[0] * x[0];
    f = 0.01 * (x[0] - 1) * (x[0] - 1) + r * r;
    df << 0.02 * (x[0] - 1) - 4 * x[0] * r, 2 * r, 0;
    g[0] = x[0] + x[2] * x[2] + 1;
    dg.row(0) << 1, 0, 2 * x[2];
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>& hg) {
    hf(0, 0) = 0.02 - 4 * x[1] + 12 * x[0] * x[0];
    sym(hf, 0, 1, -4 * x[0]);
    hf(1, 1) = 2;
    hg[0](2, 2) = 2;
  };
  return p;
}

P hs28() {
  P p(28, 3, 1);
  p.equality(0);
  p.x0 = vec({-4, 1, 1});
  p.f_star = 0;
  p.x_star = vec({0.5, -0.5, 0.5});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    const double a = x[0] + x[1], b = x[1] + x[2];
    f = a * a + b * b;
    df << 2 * a, 2 * a + 2 * b, 2 * b;
    g[0] = x[0] + 2 * x[1] + 3 * x[2] - 1;
    dg.row(0) << 1, 2, 3;
  };
  p.hessian = [](const V&, M& hf, std::vector<M>&) { hf << 2, 2, 0, 2, 4, 2, 0, 2, 2; };
  return p;
}

// −x1 x2 x3, the objective of problems 29, 36 and 37.
void negativeProduct3(const V& x, double& f, V& df) {
  f = -x[0] * x[1] * x[2];
  df << -x[1] * x[2], -x[0] * x[2], -x[0] * x[1];
}

// Its Hessian in the first three variables (the rest of h untouched).
void negativeProduct3Hessian(const V& x, M& h) {
  sym(h, 0, 1, -x[2]);
  sym(h, 0, 2, -x[1]);
  sym(h, 1, 2, -x[0]);
}

P hs29() {
  P p(29, 3, 1);
  p.x0 = vec({1, 1, 1});
  p.f_star = -16 * std::sqrt(2.0);
  p.x_star = vec({4, 2 * std::sqrt(2.0), 2});
  p.note = "also optimal: the sign changes of two coordinates of x*";
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    negativeProduct3(x, f, df);
    g[0] = -x[0] * x[0] - 2 * x[1] * x[1] - 4 * x[2] * x[2] + 48;
    dg.row(0) << -2 * x[0], -4 * x[1], -8 * x[2];
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>& hg) {
    negativeProduct3Hessian(x, hf);
    hg[0].diagonal() << -2, -4, -8;
  };
  return p;
}

P hs30() {
  P p(30, 3, 1);
  p.x0 = vec({1, 1, 1});
  p.xl = vec({1, -10, -10});
  p.xu = vec({10, 10, 10});
  p.f_star = 1;
  p.x_star = vec({1, 0, 0});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    f = x.squaredNorm();
    df = 2 * x;
    g[0] = x[0] * x[0] + x[1] * x[1] - 1;
    dg.row(0) << 2 * x[0], 2 * x[1], 0;
  };
  p.hessian = [](const V&, M& hf, std::vector<M>& hg) {
    hf.diagonal().setConstant(2);
    hg[0].diagonal() << 2, 2, 0;
  };
  return p;
}

P hs31() {
  P p(31, 3, 1);
  p.x0 = vec({1, 1, 1});
  p.xl = vec({-10, 1, -10});
  p.xu = vec({10, 10, 1});
  p.f_star = 6;
  p.x_star = vec({1 / std::sqrt(3.0), std::sqrt(3.0), 0});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    f = 9 * x[0] * x[0] + x[1] * x[1] + 9 * x[2] * x[2];
    df << 18 * x[0], 2 * x[1], 18 * x[2];
    g[0] = x[0] * x[1] - 1;
    dg.row(0) << x[1], x[0], 0;
  };
  p.hessian = [](const V&, M& hf, std::vector<M>& hg) {
    hf.diagonal() << 18, 2, 18;
    sym(hg[0], 0, 1, 1);
  };
  return p;
}

P hs32() {
  P p(32, 3, 2);
  p.equality(1);
  p.x0 = vec({0.1, 0.7, 0.2});
  p.xl = V::Zero(3);
  p.f_star = 1;
  p.x_star = vec({0, 0, 1});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    const double a = x[0] + 3 * x[1] + x[2], b = x[0] - x[1];
    f = a * a + 4 * b * b;
    df << 2 * a + 8 * b, 6 * a - 8 * b, 2 * a;
    g[0] = 6 * x[1] + 4 * x[2] - x[0] * x[0] * x[0] - 3;
    dg.row(0) << -3 * x[0] * x[0], 6, 4;
    g[1] = 1 - x[0] - x[1] - x[2];
    dg.row(1) << -1, -1, -1;
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>& hg) {
    hf << 10, -2, 2, -2, 26, 6, 2, 6, 2;
    hg[0](0, 0) = -6 * x[0];
  };
  return p;
}

P hs33() {
  P p(33, 3, 2);
  p.x0 = vec({0, 0, 3});
  p.xl = V::Zero(3);
  p.xu[2] = 5;
  p.f_star = std::sqrt(2.0) - 6;
  p.x_star = vec({0, std::sqrt(2.0), std::sqrt(2.0)});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    f = (x[0] - 1) * (x[0] - 2) * (x[0] - 3) + x[2];
    df << 3 * x[0] * x[0] - 12 * x[0] + 11, 0, 1;
    g[0] = x[2] * x[2] - x[0] * x[0] - x[1] * x[1];
    dg.row(0) << -2 * x[0], -2 * x[1], 2 * x[2];
    g[1] = x.squaredNorm() - 4;
    dg.row(1) = 2 * x.transpose();
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>& hg) {
    hf(0, 0) = 6 * x[0] - 12;
    hg[0].diagonal() << -2, -2, 2;
    hg[1].diagonal().setConstant(2);
  };
  return p;
}

P hs34() {
  P p(34, 3, 2);
  p.x0 = vec({0, 1.05, 2.9});
  p.xl = V::Zero(3);
  p.xu = vec({100, 100, 10});
  const double l10 = std::log(10.0);
  p.f_star = -std::log(l10);
  p.x_star = vec({std::log(l10), l10, 10});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    f = -x[0];
    df[0] = -1;
    g[0] = x[1] - std::exp(x[0]);
    dg.row(0) << -std::exp(x[0]), 1, 0;
    g[1] = x[2] - std::exp(x[1]);
    dg.row(1) << 0, -std::exp(x[1]), 1;
  };
  p.hessian = [](const V& x, M&, std::vector<M>& hg) {
    hg[0](0, 0) = -std::exp(x[0]);
    hg[1](1, 1) = -std::exp(x[1]);
  };
  return p;
}

P hs35() {
  P p(35, 3, 1);
  p.x0 = vec({0.5, 0.5, 0.5});
  p.xl = V::Zero(3);
  p.f_star = 1.0 / 9.0;
  p.x_star = vec({4.0 / 3, 7.0 / 9, 4.0 / 9});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    f = 9 - 8 * x[0] - 6 * x[1] - 4 * x[2] + 2 * x[0] * x[0] + 2 * x[1] * x[1] + x[2] * x[2] +
        2 * x[0] * x[1] + 2 * x[0] * x[2];
    df << -8 + 4 * x[0] + 2 * x[1] + 2 * x[2], -6 + 4 * x[1] + 2 * x[0], -4 + 2 * x[2] + 2 * x[0];
    g[0] = 3 - x[0] - x[1] - 2 * x[2];
    dg.row(0) << -1, -1, -2;
  };
  p.hessian = [](const V&, M& hf, std::vector<M>&) { hf << 4, 2, 2, 2, 4, 0, 2, 0, 2; };
  return p;
}

P hs36() {
  P p(36, 3, 1);
  p.x0 = vec({10, 10, 10});
  p.xl = V::Zero(3);
  p.xu = vec({20, 11, 42});
  p.f_star = -3300;
  p.x_star = vec({20, 11, 15});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    negativeProduct3(x, f, df);
    g[0] = 72 - x[0] - 2 * x[1] - 2 * x[2];
    dg.row(0) << -1, -2, -2;
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>&) { negativeProduct3Hessian(x, hf); };
  return p;
}

P hs37() {
  P p(37, 3, 2);
  p.x0 = vec({10, 10, 10});
  p.xl = V::Zero(3);
  p.xu = V::Constant(3, 42);
  p.f_star = -3456;
  p.x_star = vec({24, 12, 12});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    negativeProduct3(x, f, df);
    g[0] = 72 - x[0] - 2 * x[1] - 2 * x[2];
    dg.row(0) << -1, -2, -2;
    g[1] = x[0] + 2 * x[1] + 2 * x[2];
    dg.row(1) << 1, 2, 2;
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>&) { negativeProduct3Hessian(x, hf); };
  return p;
}

P hs38() {
  P p(38, 4, 0);  // Wood's function
  p.x0 = vec({-3, -1, -3, -1});
  p.xl = V::Constant(4, -10);
  p.xu = V::Constant(4, 10);
  p.f_star = 0;
  p.x_star = V::Ones(4);
  p.eval = [](const V& x, double& f, V& df, V&, M&) {
    const double r = x[1] - x[0] * x[0], s = x[3] - x[2] * x[2];
    const double a = x[1] - 1, b = x[3] - 1;
    f = 100 * r * r + (1 - x[0]) * (1 - x[0]) + 90 * s * s + (1 - x[2]) * (1 - x[2]) +
        10.1 * (a * a + b * b) + 19.8 * a * b;
    df[0] = -400 * x[0] * r - 2 * (1 - x[0]);
    df[1] = 200 * r + 20.2 * a + 19.8 * b;
    df[2] = -360 * x[2] * s - 2 * (1 - x[2]);
    df[3] = 180 * s + 20.2 * b + 19.8 * a;
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>&) {
    hf(0, 0) = 1200 * x[0] * x[0] - 400 * x[1] + 2;
    sym(hf, 0, 1, -400 * x[0]);
    hf(1, 1) = 220.2;
    sym(hf, 1, 3, 19.8);
    hf(2, 2) = 1080 * x[2] * x[2] - 360 * x[3] + 2;
    sym(hf, 2, 3, -360 * x[2]);
    hf(3, 3) = 200.2;
  };
  return p;
}

P hs39() {
  P p(39, 4, 2);
  p.equality(0);
  p.equality(1);
  p.x0 = V::Constant(4, 2);
  p.f_star = -1;
  p.x_star = vec({1, 1, 0, 0});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    f = -x[0];
    df[0] = -1;
    g[0] = x[1] - x[0] * x[0] * x[0] - x[2] * x[2];
    dg.row(0) << -3 * x[0] * x[0], 1, -2 * x[2], 0;
    g[1] = x[0] * x[0] - x[1] - x[3] * x[3];
    dg.row(1) << 2 * x[0], -1, 0, -2 * x[3];
  };
  p.hessian = [](const V& x, M&, std::vector<M>& hg) {
    hg[0](0, 0) = -6 * x[0];
    hg[0](2, 2) = -2;
    hg[1](0, 0) = 2;
    hg[1](3, 3) = -2;
  };
  return p;
}

P hs40() {
  P p(40, 4, 3);
  for (int i = 0; i < 3; ++i) p.equality(i);
  p.x0 = V::Constant(4, 0.8);
  p.f_star = -0.25;
  p.x_star =
      vec({std::pow(2.0, -1.0 / 3), std::pow(2.0, -0.5), std::pow(2.0, -11.0 / 12), std::pow(2.0, -0.25)});
  p.note = "also optimal: x* with x3, x4 negated";
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    f = -x[0] * x[1] * x[2] * x[3];
    df << -x[1] * x[2] * x[3], -x[0] * x[2] * x[3], -x[0] * x[1] * x[3], -x[0] * x[1] * x[2];
    g[0] = x[0] * x[0] * x[0] + x[1] * x[1] - 1;
    dg.row(0) << 3 * x[0] * x[0], 2 * x[1], 0, 0;
    g[1] = x[0] * x[0] * x[3] - x[2];
    dg.row(1) << 2 * x[0] * x[3], 0, -1, x[0] * x[0];
    g[2] = x[3] * x[3] - x[1];
    dg.row(2) << 0, -1, 0, 2 * x[3];
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>& hg) {
    negativeProductHessian(x, 1.0, hf);
    hg[0](0, 0) = 6 * x[0];
    hg[0](1, 1) = 2;
    hg[1](0, 0) = 2 * x[3];
    sym(hg[1], 0, 3, 2 * x[0]);
    hg[2](3, 3) = 2;
  };
  return p;
}

P hs41() {
  P p(41, 4, 1);
  p.equality(0);
  p.x0 = V::Constant(4, 2);
  p.xl = V::Zero(4);
  p.xu = vec({1, 1, 1, 2});
  p.f_star = 52.0 / 27;
  p.x_star = vec({2.0 / 3, 1.0 / 3, 1.0 / 3, 2});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    f = 2 - x[0] * x[1] * x[2];
    df << -x[1] * x[2], -x[0] * x[2], -x[0] * x[1], 0;
    g[0] = x[0] + 2 * x[1] + 2 * x[2] - x[3];
    dg.row(0) << 1, 2, 2, -1;
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>&) { negativeProduct3Hessian(x.head(3), hf); };
  return p;
}

P hs42() {
  P p(42, 4, 2);
  p.equality(0);
  p.equality(1);
  p.x0 = V::Ones(4);
  const double s2 = std::sqrt(2.0);
  p.f_star = 28 - 10 * s2;
  p.x_star = vec({2, 2, 0.6 * s2, 0.8 * s2});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    const V d = x - vec({1, 2, 3, 4});
    f = d.squaredNorm();
    df = 2 * d;
    g[0] = x[0] - 2;
    dg.row(0) << 1, 0, 0, 0;
    g[1] = x[2] * x[2] + x[3] * x[3] - 2;
    dg.row(1) << 0, 0, 2 * x[2], 2 * x[3];
  };
  p.hessian = [](const V&, M& hf, std::vector<M>& hg) {
    hf.diagonal().setConstant(2);
    hg[1](2, 2) = 2;
    hg[1](3, 3) = 2;
  };
  return p;
}

P hs43() {
  P p(43, 4, 3);
  p.x0 = V::Zero(4);
  p.f_star = -44;
  p.x_star = vec({0, 1, 2, -1});
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    const double a = x[0], b = x[1], c = x[2], d = x[3];
    f = a * a + b * b + 2 * c * c + d * d - 5 * a - 5 * b - 21 * c + 7 * d;
    df << 2 * a - 5, 2 * b - 5, 4 * c - 21, 2 * d + 7;
    g[0] = 8 - a * a - b * b - c * c - d * d - a + b - c + d;
    dg.row(0) << -2 * a - 1, -2 * b + 1, -2 * c - 1, -2 * d + 1;
    g[1] = 10 - a * a - 2 * b * b - c * c - 2 * d * d + a + d;
    dg.row(1) << -2 * a + 1, -4 * b, -2 * c, -4 * d + 1;
    g[2] = 5 - 2 * a * a - b * b - c * c - 2 * a + b + d;
    dg.row(2) << -4 * a - 2, -2 * b + 1, -2 * c, 1;
  };
  p.hessian = [](const V&, M& hf, std::vector<M>& hg) {
    hf.diagonal() << 2, 2, 4, 2;
    hg[0].diagonal() << -2, -2, -2, -2;
    hg[1].diagonal() << -2, -4, -2, -4;
    hg[2].diagonal() << -4, -2, -2, 0;
  };
  return p;
}

P hs44() {
  P p(44, 4, 6);
  p.x0 = V::Zero(4);
  p.xl = V::Zero(4);
  p.f_star = -15;
  p.x_star = vec({0, 3, 0, 4});
  p.note = "several local minima";
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    const double a = x[0], b = x[1], c = x[2], d = x[3];
    f = a - b - c - a * c + a * d + b * c - b * d;
    df << 1 - c + d, -1 + c - d, -1 - a + b, a - b;
    // Linear rows 8 − x1 − 2x2, 12 − 4x1 − x2, 12 − 3x1 − 4x2, 8 − 2x3 − x4, 8 − x3 − 2x4, 5 − x3 − x4.
    dg << -1, -2, 0, 0, -4, -1, 0, 0, -3, -4, 0, 0, 0, 0, -2, -1, 0, 0, -1, -2, 0, 0, -1, -1;
    g = vec({8, 12, 12, 8, 8, 5}) + dg * x;
  };
  p.hessian = [](const V&, M& hf, std::vector<M>&) {
    sym(hf, 0, 2, -1);
    sym(hf, 0, 3, 1);
    sym(hf, 1, 2, 1);
    sym(hf, 1, 3, -1);
  };
  return p;
}

P hs45() {
  P p(45, 5, 0);
  p.x0 = V::Constant(5, 2);
  p.xl = V::Zero(5);
  p.xu = vec({1, 2, 3, 4, 5});
  p.f_star = 1;
  p.x_star = vec({1, 2, 3, 4, 5});
  p.eval = [](const V& x, double& f, V& df, V&, M&) {
    f = 2 - x.prod() / 120;
    for (int i = 0; i < 5; ++i) {
      double others = 1;
      for (int j = 0; j < 5; ++j)
        if (j != i) others *= x[j];
      df[i] = -others / 120;
    }
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>&) { negativeProductHessian(x, 1.0 / 120, hf); };
  return p;
}

// ∇² of (x1 − x2)² + (x3 − 1)² + (x4 − 1)⁴ + (x5 − 1)⁶, the objective of problems 46 and 49.
void objective46Hessian(const V& x, M& h) {
  addDifference(h, 0, 1, 2);
  h(2, 2) = 2;
  h(3, 3) = 12 * std::pow(x[3] - 1, 2);
  h(4, 4) = 30 * std::pow(x[4] - 1, 4);
}

P hs46() {
  P p(46, 5, 2);
  p.equality(0);
  p.equality(1);
  p.x0 = vec({0.5 * std::sqrt(2.0), 1.75, 0.5, 2, 2});
  p.f_star = 0;
  p.x_star = V::Ones(5);
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    const double a = x[0] - x[1], c = x[2] - 1, d = x[3] - 1, e = x[4] - 1;
    f = a * a + c * c + std::pow(d, 4) + std::pow(e, 6);
    df << 2 * a, -2 * a, 2 * c, 4 * std::pow(d, 3), 6 * std::pow(e, 5);
    const double cs = std::cos(x[3] - x[4]);
    g[0] = x[0] * x[0] * x[3] + std::sin(x[3] - x[4]) - 1;
    dg.row(0) << 2 * x[0] * x[3], 0, 0, x[0] * x[0] + cs, -cs;
    const double x3_4 = std::pow(x[2], 4);
    g[1] = x[1] + x3_4 * x[3] * x[3] - 2;
    dg.row(1) << 0, 1, 4 * std::pow(x[2], 3) * x[3] * x[3], 2 * x3_4 * x[3], 0;
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>& hg) {
    objective46Hessian(x, hf);
    const double s = std::sin(x[3] - x[4]);
    hg[0](0, 0) = 2 * x[3];
    sym(hg[0], 0, 3, 2 * x[0]);
    hg[0](3, 3) = -s;
    sym(hg[0], 3, 4, s);
    hg[0](4, 4) = -s;
    hg[1](2, 2) = 12 * x[2] * x[2] * x[3] * x[3];
    sym(hg[1], 2, 3, 8 * std::pow(x[2], 3) * x[3]);
    hg[1](3, 3) = 2 * std::pow(x[2], 4);
  };
  return p;
}

P hs47() {
  P p(47, 5, 3);
  for (int i = 0; i < 3; ++i) p.equality(i);
  p.x0 = vec({2, std::sqrt(2.0), -1, 2 - std::sqrt(2.0), 0.5});
  p.f_star = 0;
  p.x_star = V::Ones(5);
  // x* = 1 is stationary (every term of f vanishes with its derivative) but no minimum: on the
  // constraint manifold the cubic (x2 − x3)³ takes f below 0 arbitrarily close to it
  // (f ≈ −0.0267 near x2 = 0.72, x3 = 1.22).
  p.lower_values_possible = true;
  p.note = "the book's x* is a saddle point; lower feasible values exist";
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    const double a = x[0] - x[1], b = x[1] - x[2], c = x[2] - x[3], d = x[3] - x[4];
    f = a * a + b * b * b + std::pow(c, 4) + std::pow(d, 4);
    df << 2 * a, -2 * a + 3 * b * b, -3 * b * b + 4 * std::pow(c, 3),
        -4 * std::pow(c, 3) + 4 * std::pow(d, 3), -4 * std::pow(d, 3);
    g[0] = x[0] + x[1] * x[1] + std::pow(x[2], 3) - 3;
    dg.row(0) << 1, 2 * x[1], 3 * x[2] * x[2], 0, 0;
    g[1] = x[1] - x[2] * x[2] + x[3] - 1;
    dg.row(1) << 0, 1, -2 * x[2], 1, 0;
    g[2] = x[0] * x[4] - 1;
    dg.row(2) << x[4], 0, 0, 0, x[0];
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>& hg) {
    const double b = x[1] - x[2], c = x[2] - x[3], d = x[3] - x[4];
    addDifference(hf, 0, 1, 2);
    addDifference(hf, 1, 2, 6 * b);
    addDifference(hf, 2, 3, 12 * c * c);
    addDifference(hf, 3, 4, 12 * d * d);
    hg[0](1, 1) = 2;
    hg[0](2, 2) = 6 * x[2];
    hg[1](2, 2) = -2;
    sym(hg[2], 0, 4, 1);
  };
  return p;
}

// Problems 48–53: rows A x = b (all equalities) with constant Jacobian A.
void linearEqualities(P& p, const M& A, const V& b) {
  for (int i = 0; i < A.rows(); ++i) p.equality(i);
  p.gl = b;
  p.gu = b;
}

P hs48() {
  P p(48, 5, 2);
  static const M A = (M(2, 5) << 1, 1, 1, 1, 1, 0, 0, 1, -2, -2).finished();
  linearEqualities(p, A, vec({5, -3}));
  p.x0 = vec({3, 5, -3, 2, -2});
  p.f_star = 0;
  p.x_star = V::Ones(5);
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    const double a = x[0] - 1, b = x[1] - x[2], c = x[3] - x[4];
    f = a * a + b * b + c * c;
    df << 2 * a, 2 * b, -2 * b, 2 * c, -2 * c;
    dg = A;
    g = A * x;
  };
  p.hessian = [](const V&, M& hf, std::vector<M>&) {
    hf(0, 0) = 2;
    addDifference(hf, 1, 2, 2);
    addDifference(hf, 3, 4, 2);
  };
  return p;
}

P hs49() {
  P p(49, 5, 2);
  static const M A = (M(2, 5) << 1, 1, 1, 4, 0, 0, 0, 1, 0, 5).finished();
  linearEqualities(p, A, vec({7, 6}));
  p.x0 = vec({10, 7, 2, -3, 0.8});
  p.f_star = 0;
  p.x_star = V::Ones(5);
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    const double a = x[0] - x[1], c = x[2] - 1, d = x[3] - 1, e = x[4] - 1;
    f = a * a + c * c + std::pow(d, 4) + std::pow(e, 6);
    df << 2 * a, -2 * a, 2 * c, 4 * std::pow(d, 3), 6 * std::pow(e, 5);
    dg = A;
    g = A * x;
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>&) { objective46Hessian(x, hf); };
  return p;
}

P hs50() {
  P p(50, 5, 3);
  static const M A = (M(3, 5) << 1, 2, 3, 0, 0, 0, 1, 2, 3, 0, 0, 0, 1, 2, 3).finished();
  linearEqualities(p, A, V::Constant(3, 6));
  p.x0 = vec({35, -31, 11, 5, -5});
  p.f_star = 0;
  p.x_star = V::Ones(5);
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    const double a = x[0] - x[1], b = x[1] - x[2], c = x[2] - x[3], d = x[3] - x[4];
    f = a * a + b * b + std::pow(c, 4) + d * d;
    df << 2 * a, -2 * a + 2 * b, -2 * b + 4 * std::pow(c, 3), -4 * std::pow(c, 3) + 2 * d, -2 * d;
    dg = A;
    g = A * x;
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>&) {
    const double c = x[2] - x[3];
    addDifference(hf, 0, 1, 2);
    addDifference(hf, 1, 2, 2);
    addDifference(hf, 2, 3, 12 * c * c);
    addDifference(hf, 3, 4, 2);
  };
  return p;
}

// (s x1 − x2)² + (x2 + x3 − 2)² + (x4 − 1)² + (x5 − 1)²: s = 1 in problems 51 and 53, 4 in 52.
void squares51(double s, const V& x, double& f, V& df) {
  const double a = s * x[0] - x[1], b = x[1] + x[2] - 2, c = x[3] - 1, d = x[4] - 1;
  f = a * a + b * b + c * c + d * d;
  df << 2 * s * a, -2 * a + 2 * b, 2 * b, 2 * c, 2 * d;
}

// Its (constant) Hessian.
void squares51Hessian(double s, M& h) {
  h(0, 0) = 2 * s * s;
  sym(h, 0, 1, -2 * s);
  h(1, 1) = 4;
  sym(h, 1, 2, 2);
  h(2, 2) = 2;
  h(3, 3) = 2;
  h(4, 4) = 2;
}

// The rows of problems 51–53: x1 + 3 x2 (= 4 in 51, 0 in 52 and 53), x3 + x4 − 2 x5, x2 − x5.
const M& rows51() {
  static const M A = (M(3, 5) << 1, 3, 0, 0, 0, 0, 0, 1, 1, -2, 0, 1, 0, 0, -1).finished();
  return A;
}

P hs51() {
  P p(51, 5, 3);
  linearEqualities(p, rows51(), vec({4, 0, 0}));
  p.x0 = vec({2.5, 0.5, 2, -1, 0.5});
  p.f_star = 0;
  p.x_star = V::Ones(5);
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    squares51(1, x, f, df);
    dg = rows51();
    g = rows51() * x;
  };
  p.hessian = [](const V&, M& hf, std::vector<M>&) { squares51Hessian(1, hf); };
  return p;
}

P hs52() {
  P p(52, 5, 3);
  linearEqualities(p, rows51(), V::Zero(3));
  p.x0 = V::Constant(5, 2);
  p.f_star = 1859.0 / 349;
  p.x_star = vec({-33, 11, 180, -158, 11}) / 349;
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    squares51(4, x, f, df);
    dg = rows51();
    g = rows51() * x;
  };
  p.hessian = [](const V&, M& hf, std::vector<M>&) { squares51Hessian(4, hf); };
  return p;
}

P hs53() {
  P p(53, 5, 3);
  linearEqualities(p, rows51(), V::Zero(3));
  p.x0 = V::Constant(5, 2);
  p.xl = V::Constant(5, -10);
  p.xu = V::Constant(5, 10);
  p.f_star = 176.0 / 43;
  p.x_star = vec({-33, 11, 27, -5, 11}) / 43;
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    squares51(1, x, f, df);
    dg = rows51();
    g = rows51() * x;
  };
  p.hessian = [](const V&, M& hf, std::vector<M>&) { squares51Hessian(1, hf); };
  return p;
}

P hs54() {
  P p(54, 6, 1);
  p.equality(0);
  p.x0 = vec({6e3, 1.5, 4e6, 2, 3e-3, 5e7});
  p.xl = vec({0, -10, 0, 0, -1, 0});
  p.xu = vec({2e4, 10, 1e7, 20, 1, 2e8});
  p.f_star = -std::exp(-27.0 / 280);
  p.x_star = vec({91600.0 / 7, 79.0 / 70, 2e6, 10, 1e-3, 1e8});
  // f = −exp(−h/2), h a positive quadratic in the shifted variables (a correlated Gaussian).
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    const double y1 = x[0] - 1e4, y2 = x[1] - 1;
    const double h = (y1 * y1 / 6.4e7 + y1 * y2 / 2e4 + y2 * y2) / 0.96 + std::pow(x[2] - 2e6, 2) / 4.9e13 +
                     std::pow(x[3] - 10, 2) / 2.5e3 + std::pow(x[4] - 1e-3, 2) / 2.5e-3 +
                     std::pow(x[5] - 1e8, 2) / 2.5e17;
    f = -std::exp(-h / 2);
    V dh(6);
    dh << (2 * y1 / 6.4e7 + y2 / 2e4) / 0.96, (y1 / 2e4 + 2 * y2) / 0.96, 2 * (x[2] - 2e6) / 4.9e13,
        2 * (x[3] - 10) / 2.5e3, 2 * (x[4] - 1e-3) / 2.5e-3, 2 * (x[5] - 1e8) / 2.5e17;
    df = -0.5 * f * dh;
    g[0] = x[0] + 4e3 * x[1] - 1.76e4;
    dg.row(0) << 1, 4e3, 0, 0, 0, 0;
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>&) {
    // f = −exp(−h/2): ∇²f = f (∇h ∇hᵀ / 4 − ∇²h / 2), ∇²h constant.
    const double y1 = x[0] - 1e4, y2 = x[1] - 1;
    const double h = (y1 * y1 / 6.4e7 + y1 * y2 / 2e4 + y2 * y2) / 0.96 + std::pow(x[2] - 2e6, 2) / 4.9e13 +
                     std::pow(x[3] - 10, 2) / 2.5e3 + std::pow(x[4] - 1e-3, 2) / 2.5e-3 +
                     std::pow(x[5] - 1e8, 2) / 2.5e17;
    const double f = -std::exp(-h / 2);
    V dh(6);
    dh << (2 * y1 / 6.4e7 + y2 / 2e4) / 0.96, (y1 / 2e4 + 2 * y2) / 0.96, 2 * (x[2] - 2e6) / 4.9e13,
        2 * (x[3] - 10) / 2.5e3, 2 * (x[4] - 1e-3) / 2.5e-3, 2 * (x[5] - 1e8) / 2.5e17;
    M hh = M::Zero(6, 6);
    hh(0, 0) = 2 / 6.4e7 / 0.96;
    sym(hh, 0, 1, 1 / 2e4 / 0.96);
    hh(1, 1) = 2 / 0.96;
    hh.diagonal().tail(4) << 2 / 4.9e13, 2 / 2.5e3, 2 / 2.5e-3, 2 / 2.5e17;
    hf = f * (0.25 * dh * dh.transpose() - 0.5 * hh);
  };
  return p;
}

P hs55() {
  P p(55, 6, 6);
  static const M A = (M(6, 6) << 1, 2, 0, 0, 5, 0,  //
                      1, 1, 1, 0, 0, 0,             //
                      0, 0, 0, 1, 1, 1,             //
                      1, 0, 0, 1, 0, 0,             //
                      0, 1, 0, 0, 1, 0,             //
                      0, 0, 1, 0, 0, 1)
                         .finished();
  linearEqualities(p, A, vec({6, 3, 2, 1, 2, 2}));
  p.x0 = vec({1, 2, 0, 0, 0, 2});
  p.xl = V::Zero(6);
  p.xu[0] = 1;
  p.xu[3] = 1;
  p.f_star = 19.0 / 3;
  p.x_star = vec({0, 4.0 / 3, 5.0 / 3, 1, 2.0 / 3, 1.0 / 3});
  p.note = "linearly dependent equality rows";
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    const double e = std::exp(x[0] * x[3]);
    f = x[0] + 2 * x[1] + 4 * x[4] + e;
    df << 1 + x[3] * e, 2, 0, x[0] * e, 4, 0;
    dg = A;
    g = A * x;
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>&) {
    const double e = std::exp(x[0] * x[3]);
    hf(0, 0) = x[3] * x[3] * e;
    sym(hf, 0, 3, (1 + x[0] * x[3]) * e);
    hf(3, 3) = x[0] * x[0] * e;
  };
  return p;
}

P hs56() {
  P p(56, 7, 4);
  for (int i = 0; i < 4; ++i) p.equality(i);
  const double a = std::asin(std::sqrt(1 / 4.2)), b = std::asin(std::sqrt(5 / 7.2));
  p.x0 = vec({1, 1, 1, a, a, a, b});
  p.f_star = -3.456;
  // The book's x4..x7 = 0.857072, 2.57765, 2.57765, 14.1372, here as the exact values they round.
  const double c = std::asin(std::sqrt(2.0 / 7));
  p.x_star = vec({2.4, 1.2, 1.2, std::asin(std::sqrt(4.0 / 7)), M_PI - c, M_PI - c, 4.5 * M_PI});
  p.note = "x4..x7 are determined up to the periods of sin^2";
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    f = -x[0] * x[1] * x[2];
    df << -x[1] * x[2], -x[0] * x[2], -x[0] * x[1], 0, 0, 0, 0;
    for (int i = 0; i < 3; ++i) {
      const double s = std::sin(x[3 + i]);
      g[i] = x[i] - 4.2 * s * s;
      dg(i, i) = 1;
      dg(i, 3 + i) = -4.2 * std::sin(2 * x[3 + i]);
    }
    const double s7 = std::sin(x[6]);
    g[3] = x[0] + 2 * x[1] + 2 * x[2] - 7.2 * s7 * s7;
    dg.row(3) << 1, 2, 2, 0, 0, 0, -7.2 * std::sin(2 * x[6]);
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>& hg) {
    negativeProduct3Hessian(x.head(3), hf);
    for (int i = 0; i < 3; ++i) hg[i](3 + i, 3 + i) = -8.4 * std::cos(2 * x[3 + i]);
    hg[3](6, 6) = -14.4 * std::cos(2 * x[6]);
  };
  return p;
}

// The data of problem 57: a_i and b_i of the residuals r_i = b_i − x1 − (0.49 − x1) exp(−x2 (a_i − 8)).
const double kHs57a[44] = {8,  8,  10, 10, 10, 10, 12, 12, 12, 12, 14, 14, 14, 16, 16,
                           16, 18, 18, 20, 20, 20, 22, 22, 22, 24, 24, 24, 26, 26, 26,
                           28, 28, 30, 30, 30, 32, 32, 34, 36, 36, 38, 38, 40, 42};
const double kHs57b[44] = {0.49, 0.49, 0.48, 0.47, 0.48, 0.47, 0.46, 0.46, 0.45, 0.43, 0.45,
                           0.43, 0.43, 0.44, 0.43, 0.43, 0.46, 0.45, 0.42, 0.42, 0.43, 0.41,
                           0.41, 0.40, 0.42, 0.40, 0.40, 0.41, 0.40, 0.41, 0.41, 0.40, 0.40,
                           0.40, 0.38, 0.41, 0.40, 0.40, 0.41, 0.38, 0.40, 0.40, 0.39, 0.39};

P hs57() {
  P p(57, 2, 1);
  p.x0 = vec({0.42, 5});
  p.xl = vec({0.4, -4});
  // x* to 9 digits and f* to 10 as published.
  p.f_star = 0.02845966972;
  p.x_star = vec({0.419952675, 1.284845629});
  p.star_tolerance = 1e-8;
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    f = 0;
    for (int i = 0; i < 44; ++i) {
      const double e = std::exp(-x[1] * (kHs57a[i] - 8));
      const double r = kHs57b[i] - x[0] - (0.49 - x[0]) * e;
      f += r * r;
      df[0] += 2 * r * (-1 + e);
      df[1] += 2 * r * (0.49 - x[0]) * (kHs57a[i] - 8) * e;
    }
    g[0] = 0.49 * x[1] - x[0] * x[1] - 0.09;
    dg.row(0) << -x[1], 0.49 - x[0];
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>& hg) {
    // f = Σ r_i², r_i = b_i − x1 − (0.49 − x1) e_i, e_i = exp(−x2 (a_i − 8)): ∇²f = Σ 2 (∇r ∇rᵀ + r ∇²r).
    for (int i = 0; i < 44; ++i) {
      const double t = kHs57a[i] - 8, e = std::exp(-x[1] * t);
      const double r = kHs57b[i] - x[0] - (0.49 - x[0]) * e;
      V dr(2);
      dr << -1 + e, (0.49 - x[0]) * t * e;
      M hr(2, 2);
      hr << 0, -t * e, -t * e, -(0.49 - x[0]) * t * t * e;
      hf += 2 * (dr * dr.transpose() + r * hr);
    }
    sym(hg[0], 0, 1, -1);
  };
  return p;
}

P hs58() {
  P p(58, 2, 3);
  p.x0 = vec({-2, 1});
  p.xl[0] = -2;
  p.xu[0] = 0.5;
  // The book prints x* = (−0.7864151542, 0.6176983125), f* = 3.190389950, but f there is 3.19134
  // and the point is no KKT point. The minimum is where rows 2 and 3 are both active:
  // x2 = x1² and x1² + x2² = 1, so x2 = (√5 − 1)/2, x1 = −√x2 and f* = (1 − x1)² = 3.190336744
  // (the Rosenbrock term vanishes there); every backend finds this point.
  const double x2 = (std::sqrt(5.0) - 1) / 2, x1 = -std::sqrt(x2);
  p.f_star = (1 - x1) * (1 - x1);
  p.x_star = vec({x1, x2});
  p.note = "published x*, f* inaccurate; exact optimum used";
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    rosenbrock(x, f, df);
    g[0] = x[1] * x[1] - x[0];
    dg.row(0) << -1, 2 * x[1];
    g[1] = x[0] * x[0] - x[1];
    dg.row(1) << 2 * x[0], -1;
    g[2] = x[0] * x[0] + x[1] * x[1] - 1;
    dg.row(2) << 2 * x[0], 2 * x[1];
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>& hg) {
    rosenbrockHessian(x, hf);
    hg[0](1, 1) = 2;
    hg[1](0, 0) = 2;
    hg[2].diagonal() << 2, 2;
  };
  return p;
}

// The objective of problem 59, a polynomial fit with a rational and an exponential term.
void objective59(const V& x, double& f, V& df) {
  const double a = x[0], b = x[1], a2 = a * a, a3 = a2 * a, a4 = a3 * a, b2 = b * b, b3 = b2 * b;
  const double e = 2.8673 * std::exp(0.0005 * a * b);
  f = -75.196 + 3.8112 * a + 0.0020567 * a3 - 1.0345e-5 * a4 + 6.8306 * b - 0.030234 * a * b +
      1.28134e-3 * b * a2 + 2.266e-7 * a4 * b - 0.25645 * b2 + 0.0034604 * b3 - 1.3514e-5 * b2 * b2 +
      28.106 / (b + 1) + 5.2375e-6 * a2 * b2 + 6.3e-8 * a3 * b2 - 7e-10 * a3 * b3 - 3.4054e-4 * a * b2 +
      1.6638e-6 * a * b3 + e - 3.5256e-5 * a3 * b - 0.12694 * a2;
  df[0] = 3.8112 + 3 * 0.0020567 * a2 - 4 * 1.0345e-5 * a3 - 0.030234 * b + 2 * 1.28134e-3 * a * b +
          4 * 2.266e-7 * a3 * b + 2 * 5.2375e-6 * a * b2 + 3 * 6.3e-8 * a2 * b2 - 3 * 7e-10 * a2 * b3 -
          3.4054e-4 * b2 + 1.6638e-6 * b3 + 0.0005 * b * e - 3 * 3.5256e-5 * a2 * b - 2 * 0.12694 * a;
  df[1] = 6.8306 - 0.030234 * a + 1.28134e-3 * a2 + 2.266e-7 * a4 - 2 * 0.25645 * b + 3 * 0.0034604 * b2 -
          4 * 1.3514e-5 * b3 - 28.106 / ((b + 1) * (b + 1)) + 2 * 5.2375e-6 * a2 * b + 2 * 6.3e-8 * a3 * b -
          3 * 7e-10 * a3 * b2 - 2 * 3.4054e-4 * a * b + 3 * 1.6638e-6 * a * b2 + 0.0005 * a * e -
          3.5256e-5 * a3;
}

// Its Hessian (the terms of f differentiated twice; e = 2.8673 exp(0.0005 x1 x2)).
void objective59Hessian(const V& x, M& h) {
  const double a = x[0], b = x[1], a2 = a * a, a3 = a2 * a, b2 = b * b, b3 = b2 * b;
  const double e = 2.8673 * std::exp(0.0005 * a * b);
  h(0, 0) = 6 * 0.0020567 * a - 12 * 1.0345e-5 * a2 + 2 * 1.28134e-3 * b + 12 * 2.266e-7 * a2 * b +
            2 * 5.2375e-6 * b2 + 6 * 6.3e-8 * a * b2 - 6 * 7e-10 * a * b3 + 0.0005 * 0.0005 * b2 * e -
            6 * 3.5256e-5 * a * b - 2 * 0.12694;
  sym(h, 0, 1,
      -0.030234 + 2 * 1.28134e-3 * a + 4 * 2.266e-7 * a3 + 4 * 5.2375e-6 * a * b + 6 * 6.3e-8 * a2 * b -
          9 * 7e-10 * a2 * b2 - 2 * 3.4054e-4 * b + 3 * 1.6638e-6 * b2 + 0.0005 * e * (1 + 0.0005 * a * b) -
          3 * 3.5256e-5 * a2);
  h(1, 1) = -2 * 0.25645 + 6 * 0.0034604 * b - 12 * 1.3514e-5 * b2 + 2 * 28.106 / std::pow(b + 1, 3) +
            2 * 5.2375e-6 * a2 + 2 * 6.3e-8 * a3 - 6 * 7e-10 * a3 * b - 2 * 3.4054e-4 * a +
            6 * 1.6638e-6 * a * b + 0.0005 * 0.0005 * a2 * e;
}

P hs59() {
  P p(59, 2, 3);
  p.x0 = vec({90, 10});
  p.xl = vec({0, 0});
  p.xu = vec({75, 65});
  // x* and f* to 10 digits as published. The coefficient of x1 x2² is −3.4054e−4 and the term
  // −0.12694 x1² belongs to f: only with both is f(x*) = f* (a port with −3.405e−4 gives −7.80278).
  p.f_star = -7.804226324;
  p.x_star = vec({13.55010424, 51.66018129});
  p.star_tolerance = 1e-8;
  // x* is off the active row x1 x2 ≥ 700 by 8.4e-4 (x* is good to ~6 digits, not 10): the optimum
  // on the row, (13.55009, 51.660173), has f = −7.8042360, 1.2e-6 (relative) below f*.
  p.x_star_slack = 1e-3;
  p.note = "published x* 8.4e-4 off its active row";
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    objective59(x, f, df);
    g[0] = x[0] * x[1] - 700;
    dg.row(0) << x[1], x[0];
    g[1] = x[1] - x[0] * x[0] / 125;
    dg.row(1) << -2 * x[0] / 125, 1;
    g[2] = (x[1] - 50) * (x[1] - 50) - 5 * (x[0] - 55);
    dg.row(2) << -5, 2 * (x[1] - 50);
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>& hg) {
    objective59Hessian(x, hf);
    sym(hg[0], 0, 1, 1);
    hg[1](0, 0) = -2.0 / 125;
    hg[2](1, 1) = 2;
  };
  return p;
}

P hs60() {
  P p(60, 3, 1);
  p.equality(0);
  p.x0 = vec({2, 2, 2});
  p.xl = V::Constant(3, -10);
  p.xu = V::Constant(3, 10);
  // x* and f* to 10 digits as published.
  p.f_star = 0.03256820025;
  p.x_star = vec({1.104859024, 1.196674194, 1.535262257});
  p.star_tolerance = 1e-8;
  p.eval = [](const V& x, double& f, V& df, V& g, M& dg) {
    const double a = x[0] - 1, b = x[0] - x[1], c = x[1] - x[2];
    f = a * a + b * b + std::pow(c, 4);
    df << 2 * a + 2 * b, -2 * b + 4 * std::pow(c, 3), -4 * std::pow(c, 3);
    g[0] = x[0] * (1 + x[1] * x[1]) + std::pow(x[2], 4) - 4 - 3 * std::sqrt(2.0);
    dg.row(0) << 1 + x[1] * x[1], 2 * x[0] * x[1], 4 * std::pow(x[2], 3);
  };
  p.hessian = [](const V& x, M& hf, std::vector<M>& hg) {
    const double c = x[1] - x[2];
    hf(0, 0) = 2;
    addDifference(hf, 0, 1, 2);
    addDifference(hf, 1, 2, 12 * c * c);
    sym(hg[0], 0, 1, 2 * x[1]);
    hg[0](1, 1) = 2 * x[0];
    hg[0](2, 2) = 12 * x[2] * x[2];
  };
  return p;
}

}  // namespace

const std::vector<HockSchittkowskiProblem>& hockSchittkowskiProblems() {
  static const std::vector<HockSchittkowskiProblem> all = [] {
    using Make = P (*)();
    static const Make make[] = {hs1,  hs2,  hs3,  hs4,  hs5,  hs6,  hs7,  hs8,  hs9,  hs10, hs11, hs12,
                                hs13, hs14, hs15, hs16, hs17, hs18, hs19, hs20, hs21, hs22, hs23, hs24,
                                hs25, hs26, hs27, hs28, hs29, hs30, hs31, hs32, hs33, hs34, hs35, hs36,
                                hs37, hs38, hs39, hs40, hs41, hs42, hs43, hs44, hs45, hs46, hs47, hs48,
                                hs49, hs50, hs51, hs52, hs53, hs54, hs55, hs56, hs57, hs58, hs59, hs60};
    std::vector<HockSchittkowskiProblem> v;
    for (Make m : make) v.push_back(m());
    return v;
  }();
  return all;
}

}  // namespace vleader::test
