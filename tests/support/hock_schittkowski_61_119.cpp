// Problems 61–119 of Hock & Schittkowski (1981), one function per problem: formulas, starting
// points, bounds, optimal values and points as the book gives them (hock_schittkowski.hpp).
// Indices are 0-based here: the book's x1 is x[0].
//
// Unlike problems 1–60, whose derivatives are written out by hand, these problems are written
// once, as the book's formulas, over a forward-mode number type (Ad below) that carries each
// quantity's gradient and Hessian with respect to the variables: the first and second
// derivatives are then exact (the chain rule applied operation by operation, no differencing),
// and many of these problems (a data sum of 19 terms in 70, 46 products in 119,
// the power laws of 101–104) would otherwise need pages of hand-derived second derivatives in
// which a slip is easy and hard to see. The port tests hold both against central differences.
//
// Rows: the book writes g(x) ≥ 0 and h(x) = 0; where it bounds an expression on both sides
// (a ≤ e(x) ≤ b) that is two rows, e − a ≥ 0 then b − e ≥ 0. Where the published x* has fewer
// digits than the comparison needs, star_tolerance says how many it has.
//
// Not ported (the file's list function skips them): 67 (its functions are defined by an inner
// iteration, not a closed form), 82, 94 and 115 (the book has no such problems), 85 (a chain of
// 20 tabulated auxiliary formulas whose data could not be checked against the book here) and 87
// (a piecewise, non-smooth objective), 105 (the published x* is no stationary point of the
// formula as it could be found, and f(x*) = 1136.67 differs from f* = 1138.42), 89–92 (88's family
// in 3–6 variables: the bounds and x* of the public ports differ and could not be checked against
// the book).

#include <cmath>
#include <functional>
#include <initializer_list>

#include "hock_schittkowski.hpp"

namespace vleader::test {
namespace {

using V = Eigen::VectorXd;
using M = Eigen::MatrixXd;
using P = HockSchittkowskiProblem;

// A value with its gradient d and Hessian h with respect to the problem's variables. An empty d
// or h is zero (a constant has neither; h is not carried when only first derivatives are asked
// for). Every operation applies the chain rule to both exactly.
struct Ad {
  double v = 0;
  V d;
  M h;
  Ad(double value = 0) : v(value) {}  // NOLINT: constants enter formulas implicitly
};

// a x + b y, with empty meaning zero.
V combine(double a, const V& x, double b, const V& y) {
  if (x.size() == 0) return y.size() == 0 ? V() : V(b * y);
  if (y.size() == 0) return a * x;
  return a * x + b * y;
}

M combine(double a, const M& x, double b, const M& y) {
  if (x.size() == 0) return y.size() == 0 ? M() : M(b * y);
  if (y.size() == 0) return a * x;
  return a * x + b * y;
}

bool carriesHessian(const Ad& x, const Ad& y) { return x.h.size() != 0 || y.h.size() != 0; }

Ad operator+(const Ad& x, const Ad& y) {
  Ad r(x.v + y.v);
  r.d = combine(1, x.d, 1, y.d);
  r.h = combine(1, x.h, 1, y.h);
  return r;
}

Ad operator-(const Ad& x, const Ad& y) {
  Ad r(x.v - y.v);
  r.d = combine(1, x.d, -1, y.d);
  r.h = combine(1, x.h, -1, y.h);
  return r;
}

Ad operator-(const Ad& x) { return Ad(0) - x; }

// (x y)'' = y x'' + x y'' + x' y'ᵀ + y' x'ᵀ.
Ad operator*(const Ad& x, const Ad& y) {
  Ad r(x.v * y.v);
  r.d = combine(y.v, x.d, x.v, y.d);
  if (carriesHessian(x, y)) {
    r.h = combine(y.v, x.h, x.v, y.h);
    if (x.d.size() != 0 && y.d.size() != 0) {
      const M outer = x.d * y.d.transpose();
      if (r.h.size() == 0) r.h = M::Zero(x.d.size(), x.d.size());
      r.h += outer + outer.transpose();
    }
  }
  return r;
}

// φ(x) with φ(x) = f0, φ'(x) = f1, φ''(x) = f2: d = f1 x', h = f1 x'' + f2 x' x'ᵀ.
Ad chain(const Ad& x, double f0, double f1, double f2) {
  Ad r(f0);
  if (x.d.size() != 0) r.d = f1 * x.d;
  if (x.h.size() != 0) {
    r.h = f1 * x.h;
    if (x.d.size() != 0) r.h += f2 * x.d * x.d.transpose();
  }
  return r;
}

Ad inverse(const Ad& x) { return chain(x, 1 / x.v, -1 / (x.v * x.v), 2 / (x.v * x.v * x.v)); }
Ad operator/(const Ad& x, const Ad& y) { return y.d.size() == 0 ? x * Ad(1 / y.v) : x * inverse(y); }
Ad& operator+=(Ad& x, const Ad& y) { return x = x + y; }
Ad& operator-=(Ad& x, const Ad& y) { return x = x - y; }

Ad exp(const Ad& x) {
  const double e = std::exp(x.v);
  return chain(x, e, e, e);
}
Ad log(const Ad& x) { return chain(x, std::log(x.v), 1 / x.v, -1 / (x.v * x.v)); }
Ad sin(const Ad& x) { return chain(x, std::sin(x.v), std::cos(x.v), -std::sin(x.v)); }
Ad cos(const Ad& x) { return chain(x, std::cos(x.v), -std::sin(x.v), -std::cos(x.v)); }
Ad sqrt(const Ad& x) {
  const double s = std::sqrt(x.v);
  return chain(x, s, 0.5 / s, -0.25 / (s * x.v));
}
// x^p for a constant p (x > 0 where p is not an integer).
Ad pow(const Ad& x, double p) {
  return chain(x, std::pow(x.v, p), p * std::pow(x.v, p - 1), p * (p - 1) * std::pow(x.v, p - 2));
}
// x^y with both varying (x > 0): exp(y log x).
Ad pow(const Ad& x, const Ad& y) { return exp(y * log(x)); }
Ad sq(const Ad& x) { return x * x; }
// The standard normal distribution function Φ (problems 68, 69): Φ' = φ, Φ'' = −t φ.
Ad normalCdf(const Ad& t) {
  const double density = std::exp(-0.5 * t.v * t.v) / std::sqrt(2 * M_PI);
  return chain(t, 0.5 * std::erfc(-t.v / std::sqrt(2.0)), density, -t.v * density);
}

using X = std::vector<Ad>;
// f and every row g[i] (g comes in sized and zero) at the variables x.
using Model = std::function<void(const X& x, Ad& f, X& g)>;

// The model at x, the variables seeded with unit gradients (and zero Hessians if `second`).
void run(const Model& model, const V& x, int m, bool second, Ad& f, X& g) {
  const Eigen::Index n = x.size();
  X vars(static_cast<size_t>(n));
  for (Eigen::Index j = 0; j < n; ++j) {
    vars[j].v = x[j];
    vars[j].d = V::Unit(n, j);
    if (second) vars[j].h = M::Zero(n, n);
  }
  f = Ad();
  g.assign(static_cast<size_t>(m), Ad());
  model(vars, f, g);
}

// Sets p.eval and p.hessian from the model.
void setModel(P& p, Model model) {
  const int m = p.numConstraints();
  p.eval = [model, m](const V& x, double& f, V& df, V& g, M& dg) {
    Ad fa;
    X ga;
    run(model, x, m, false, fa, ga);
    f = fa.v;
    if (fa.d.size() != 0) df = fa.d;
    for (int i = 0; i < m; ++i) {
      g[i] = ga[i].v;
      if (ga[i].d.size() != 0) dg.row(i) = ga[i].d.transpose();
    }
  };
  p.hessian = [model, m](const V& x, M& hf, std::vector<M>& hg) {
    Ad fa;
    X ga;
    run(model, x, m, true, fa, ga);
    // Symmetric term by term up to rounding (vectorised and scalar loops may round a product
    // differently): the mean of both triangles is symmetric exactly.
    if (fa.h.size() != 0) hf = 0.5 * (fa.h + fa.h.transpose());
    for (int i = 0; i < m; ++i)
      if (ga[i].h.size() != 0) hg[static_cast<size_t>(i)] = 0.5 * (ga[i].h + ga[i].h.transpose());
  };
}

V vec(std::initializer_list<double> v) {
  V out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double d : v) out[i++] = d;
  return out;
}

V constant(int n, double c) { return V::Constant(n, c); }

// Σ_j a[j] x[j] over the first a.size() variables from `first` on.
Ad dot(std::initializer_list<double> a, const X& x, int first = 0) {
  Ad s;
  int j = first;
  for (double c : a) {
    if (c != 0) s += c * x[static_cast<size_t>(j)];
    ++j;
  }
  return s;
}

P hs61() {
  P p(61, 3, 2);
  p.equality(0);
  p.equality(1);
  p.f_star = -143.6461422;
  p.x_star = vec({5.32677, -2.11900, 3.21046});
  p.star_tolerance = 1e-5;
  setModel(p, [](const X& x, Ad& f, X& g) {
    f = 4 * sq(x[0]) + 2 * sq(x[1]) + 2 * sq(x[2]) - 33 * x[0] + 16 * x[1] - 24 * x[2];
    g[0] = 3 * x[0] - 2 * sq(x[1]) - 7;
    g[1] = 4 * x[0] - sq(x[2]) - 11;
  });
  return p;
}

P hs62() {
  P p(62, 3, 1);
  p.equality(0);
  p.x0 = vec({0.7, 0.2, 0.1});
  p.xl = constant(3, 0);
  p.xu = constant(3, 1);
  p.f_star = -26272.51448;
  p.x_star = vec({0.617813, 0.328202, 0.0539851});
  p.star_tolerance = 1e-5;
  setModel(p, [](const X& x, Ad& f, X& g) {
    const Ad a = x[0] + x[1] + x[2] + 0.03, b = 0.09 * x[0] + x[1] + x[2] + 0.03;
    const Ad c = x[1] + x[2] + 0.03, d = 0.07 * x[1] + x[2] + 0.03;
    const Ad e = x[2] + 0.03, h = 0.13 * x[2] + 0.03;
    f = -32.174 * (255 * log(a / b) + 280 * log(c / d) + 290 * log(e / h));
    g[0] = x[0] + x[1] + x[2] - 1;
  });
  return p;
}

P hs63() {
  P p(63, 3, 2);
  p.equality(0);
  p.equality(1);
  p.x0 = constant(3, 2);
  p.xl = constant(3, 0);
  p.f_star = 961.7151721;
  p.x_star = vec({3.51212, 0.216988, 3.55217});
  p.star_tolerance = 1e-5;
  setModel(p, [](const X& x, Ad& f, X& g) {
    f = 1000 - sq(x[0]) - 2 * sq(x[1]) - sq(x[2]) - x[0] * x[1] - x[0] * x[2];
    g[0] = 8 * x[0] + 14 * x[1] + 7 * x[2] - 56;
    g[1] = sq(x[0]) + sq(x[1]) + sq(x[2]) - 25;
  });
  return p;
}

P hs64() {
  P p(64, 3, 1);
  p.x0 = constant(3, 1);
  p.xl = constant(3, 1e-5);
  p.f_star = 6299.842428;
  p.x_star = vec({108.7347175, 85.12613942, 204.3247078});
  p.star_tolerance = 1e-8;
  setModel(p, [](const X& x, Ad& f, X& g) {
    f = 5 * x[0] + 50000 / x[0] + 20 * x[1] + 72000 / x[1] + 10 * x[2] + 144000 / x[2];
    g[0] = 1 - 4 / x[0] - 32 / x[1] - 120 / x[2];
  });
  return p;
}

P hs65() {
  P p(65, 3, 1);
  p.x0 = vec({-5, 5, 0});
  p.xl = vec({-4.5, -4.5, -5});
  p.xu = vec({4.5, 4.5, 5});
  p.f_star = 0.9535288567;
  p.x_star = vec({3.65046, 3.65046, 4.62042});
  p.star_tolerance = 1e-5;
  setModel(p, [](const X& x, Ad& f, X& g) {
    f = sq(x[0] - x[1]) + sq(x[0] + x[1] - 10) / 9 + sq(x[2] - 5);
    g[0] = 48 - sq(x[0]) - sq(x[1]) - sq(x[2]);
  });
  return p;
}

P hs66() {
  P p(66, 3, 2);
  p.x0 = vec({0, 1.05, 2.9});
  p.xl = constant(3, 0);
  p.xu = vec({100, 100, 10});
  p.f_star = 0.5181632741;
  p.x_star = vec({0.184127, 1.20217, 3.32732});
  p.star_tolerance = 1e-5;
  setModel(p, [](const X& x, Ad& f, X& g) {
    f = 0.2 * x[2] - 0.8 * x[0];
    g[0] = x[1] - exp(x[0]);
    g[1] = x[2] - exp(x[1]);
  });
  return p;
}

// Problems 68 and 69: a, b, d, n of the book's family.
P hs68or69(int number, double a, double b, double d, double n) {
  P p(number, 4, 2);
  p.equality(0);
  p.equality(1);
  p.x0 = constant(4, 1);
  p.xl = vec({1e-4, 0, 0, 0});
  p.xu = vec({100, 100, 2, 2});
  setModel(p, [a, b, d, n](const X& x, Ad& f, X& g) {
    const Ad e = exp(x[0]) - 1;
    f = (a * n - (b * e - x[2]) * x[3] / (e + x[3])) / x[0];
    const double w = d * std::sqrt(n);
    g[0] = x[2] - 2 * normalCdf(-x[1]);
    g[1] = x[3] - normalCdf(-x[1] + w) - normalCdf(-x[1] - w);
  });
  return p;
}

P hs68() {
  P p = hs68or69(68, 1e-4, 1, 1, 24);
  p.f_star = -0.920425026;
  p.x_star = vec({0.06785874, 3.6461717, 0.00026617, 0.8948622});
  p.star_tolerance = 1e-6;
  return p;
}

P hs69() {
  P p = hs68or69(69, 0.1, 1000, 1, 4);
  p.f_star = -956.71288;
  p.x_star = vec({0.0293714, 1.19025, 0.233947, 0.791668});
  p.star_tolerance = 1e-5;
  return p;
}

P hs70() {
  P p(70, 4, 1);
  p.x0 = vec({2, 4, 0.04, 2});
  p.xl = constant(4, 1e-5);
  p.xu = vec({100, 100, 1, 100});
  p.f_star = 0.007498464;
  p.x_star = vec({12.27695, 4.631788, 0.3128625, 2.029290});
  p.star_tolerance = 1e-6;
  setModel(p, [](const X& x, Ad& f, X& g) {
    static const double y_obs[19] = {0.00189, 0.1038, 0.268,  0.506,   0.577,  0.604, 0.725,
                                     0.898,   0.947,  0.845,  0.702,   0.528,  0.385, 0.257,
                                     0.159,   0.0869, 0.0453, 0.01509, 0.00189};
    const Ad b = x[2] + (1 - x[2]) * x[3];
    const Ad k1 = x[2] * pow(b, x[1]) * sqrt(x[1] / 6.2832) / (1 + 1 / (12 * x[1]));
    const Ad k2 = (1 - x[2]) * pow(b / x[3], x[0]) * sqrt(x[0] / 6.2832) / (1 + 1 / (12 * x[0]));
    f = Ad();
    for (int i = 0; i < 19; ++i) {
      const double c = i == 0 ? 0.1 : i;
      const double lc = std::log(c / 7.658);
      const Ad y = k1 * exp((x[1] - 1) * lc + x[1] - b * c * x[1] / 7.658) +
                   k2 * exp((x[0] - 1) * lc + x[0] - b * c * x[0] / (7.658 * x[3]));
      f += sq(y - y_obs[i]);
    }
    g[0] = b;
  });
  return p;
}

P hs71() {
  P p(71, 4, 2);
  p.equality(1);
  p.x0 = vec({1, 5, 5, 1});
  p.xl = constant(4, 1);
  p.xu = constant(4, 5);
  p.f_star = 17.0140173;
  p.x_star = vec({1, 4.7429994, 3.8211503, 1.3794082});
  p.star_tolerance = 1e-6;  // x* to 8 digits, the product row of order 25
  setModel(p, [](const X& x, Ad& f, X& g) {
    f = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
    g[0] = x[0] * x[1] * x[2] * x[3] - 25;
    g[1] = sq(x[0]) + sq(x[1]) + sq(x[2]) + sq(x[3]) - 40;
  });
  return p;
}

P hs72() {
  P p(72, 4, 2);
  p.x0 = constant(4, 1);
  p.xl = constant(4, 1e-3);
  p.xu = vec({4e5, 3e5, 2e5, 1e5});
  p.f_star = 727.67937;
  p.x_star = vec({193.4071, 179.5475, 185.0186, 168.7062});
  p.star_tolerance = 1e-6;
  setModel(p, [](const X& x, Ad& f, X& g) {
    f = 1 + x[0] + x[1] + x[2] + x[3];
    g[0] = 0.0401 - 4 / x[0] - 2.25 / x[1] - 1 / x[2] - 0.25 / x[3];
    g[1] = 0.010085 - 0.16 / x[0] - 0.36 / x[1] - 0.64 / x[2] - 0.64 / x[3];
  });
  return p;
}

P hs73() {
  P p(73, 4, 3);
  p.equality(2);
  p.x0 = constant(4, 1);
  p.xl = constant(4, 0);
  p.f_star = 29.894378;
  p.x_star = vec({0.6355216, 0, 0.3127019, 0.05177655});
  p.star_tolerance = 1e-6;
  setModel(p, [](const X& x, Ad& f, X& g) {
    f = 24.55 * x[0] + 26.75 * x[1] + 39 * x[2] + 40.50 * x[3];
    g[0] = 2.3 * x[0] + 5.6 * x[1] + 11.1 * x[2] + 1.3 * x[3] - 5;
    g[1] = 12 * x[0] + 11.9 * x[1] + 41.8 * x[2] + 52.1 * x[3] - 21 -
           1.645 * sqrt(0.28 * sq(x[0]) + 0.19 * sq(x[1]) + 20.5 * sq(x[2]) + 0.62 * sq(x[3]));
    g[2] = x[0] + x[1] + x[2] + x[3] - 1;
  });
  return p;
}

// Problems 74 and 75: the bound a on x3, x4 and their difference.
P hs74or75(int number, double a) {
  P p(number, 4, 5);
  for (int i = 2; i < 5; ++i) p.equality(i);
  p.x0 = constant(4, 0);
  p.xl = vec({0, 0, -a, -a});
  p.xu = vec({1200, 1200, a, a});
  setModel(p, [a](const X& x, Ad& f, X& g) {
    f = 3 * x[0] + 1e-6 * x[0] * sq(x[0]) + 2 * x[1] + 2e-6 / 3 * x[1] * sq(x[1]);
    g[0] = x[3] - x[2] + a;
    g[1] = x[2] - x[3] + a;
    g[2] = 1000 * sin(-x[2] - 0.25) + 1000 * sin(-x[3] - 0.25) + 894.8 - x[0];
    g[3] = 1000 * sin(x[2] - 0.25) + 1000 * sin(x[2] - x[3] - 0.25) + 894.8 - x[1];
    g[4] = 1000 * sin(x[3] - 0.25) + 1000 * sin(x[3] - x[2] - 0.25) + 1294.8;
  });
  return p;
}

P hs74() {
  P p = hs74or75(74, 0.55);
  p.f_star = 5126.4981;
  p.x_star = vec({679.9453, 1026.067, 0.1188764, -0.3962336});
  p.star_tolerance = 1e-6;
  return p;
}

P hs75() {
  P p = hs74or75(75, 0.48);
  p.f_star = 5174.4129;
  p.x_star = vec({776.1592, 925.1949, 0.05110879, -0.4288911});
  p.star_tolerance = 1e-6;
  return p;
}

P hs76() {
  P p(76, 4, 3);
  p.x0 = constant(4, 0.5);
  p.xl = constant(4, 0);
  // x* = (3, 23, 0, 6) / 11 exactly (the book: 0.2727273, 2.090909, 0, 0.5454545).
  p.f_star = -4.681818181;
  p.x_star = vec({3.0 / 11, 23.0 / 11, 0, 6.0 / 11});
  p.star_tolerance = 1e-9;
  setModel(p, [](const X& x, Ad& f, X& g) {
    f = sq(x[0]) + 0.5 * sq(x[1]) + sq(x[2]) + 0.5 * sq(x[3]) - x[0] * x[2] + x[2] * x[3] - x[0] - 3 * x[1] +
        x[2] - x[3];
    g[0] = 5 - x[0] - 2 * x[1] - x[2] - x[3];
    g[1] = 4 - 3 * x[0] - x[1] - 2 * x[2] + x[3];
    g[2] = x[1] + 4 * x[2] - 1.5;
  });
  return p;
}

P hs77() {
  P p(77, 5, 2);
  p.equality(0);
  p.equality(1);
  p.x0 = constant(5, 2);
  p.f_star = 0.24150513;
  p.x_star = vec({1.166172, 1.182111, 1.380257, 1.506036, 0.6109203});
  p.star_tolerance = 1e-5;  // x* to 7 digits, x3⁴ x4² of order 10
  setModel(p, [](const X& x, Ad& f, X& g) {
    f = sq(x[0] - 1) + sq(x[0] - x[1]) + sq(x[2] - 1) + pow(x[3] - 1, 4) + pow(x[4] - 1, 6);
    g[0] = sq(x[0]) * x[3] + sin(x[3] - x[4]) - 2 * std::sqrt(2.0);
    g[1] = x[1] + pow(x[2], 4) * sq(x[3]) - 8 - std::sqrt(2.0);
  });
  return p;
}

// The rows of problems 78, 80 and 81.
void rows78(const X& x, X& g) {
  g[0] = sq(x[0]) + sq(x[1]) + sq(x[2]) + sq(x[3]) + sq(x[4]) - 10;
  g[1] = x[1] * x[2] - 5 * x[3] * x[4];
  g[2] = pow(x[0], 3) + pow(x[1], 3) + 1;
}

Ad product(const X& x) {
  Ad s = x[0];
  for (size_t j = 1; j < x.size(); ++j) s = s * x[j];
  return s;
}

P hs78() {
  P p(78, 5, 3);
  for (int i = 0; i < 3; ++i) p.equality(i);
  p.x0 = vec({-2, 1.5, 2, -1, -1});
  p.f_star = -2.91970041;
  p.x_star = vec({-1.717143, 1.595709, 1.827247, -0.7636413, -0.7636450});
  p.star_tolerance = 1e-6;
  setModel(p, [](const X& x, Ad& f, X& g) {
    f = product(x);
    rows78(x, g);
  });
  return p;
}

P hs79() {
  P p(79, 5, 3);
  for (int i = 0; i < 3; ++i) p.equality(i);
  p.x0 = constant(5, 2);
  p.f_star = 0.0787768209;
  p.x_star = vec({1.191127, 1.362603, 1.472818, 1.635017, 1.679081});
  p.star_tolerance = 1e-6;
  setModel(p, [](const X& x, Ad& f, X& g) {
    f = sq(x[0] - 1) + sq(x[0] - x[1]) + sq(x[1] - x[2]) + pow(x[2] - x[3], 4) + pow(x[3] - x[4], 4);
    g[0] = x[0] + sq(x[1]) + pow(x[2], 3) - 2 - 3 * std::sqrt(2.0);
    g[1] = x[1] - sq(x[2]) + x[3] + 2 - 2 * std::sqrt(2.0);
    g[2] = x[0] * x[4] - 2;
  });
  return p;
}

// Problems 80 and 81 (the objective differs).
P hs80or81(int number) {
  P p(number, 5, 3);
  for (int i = 0; i < 3; ++i) p.equality(i);
  p.x0 = vec({-2, 2, 2, -1, -1});
  p.xl = vec({-2.3, -2.3, -3.2, -3.2, -3.2});
  p.xu = vec({2.3, 2.3, 3.2, 3.2, 3.2});
  p.f_star = 0.0539498478;
  p.x_star = vec({-1.717143, 1.595709, 1.827247, -0.7636413, -0.7636450});
  p.star_tolerance = 1e-6;
  setModel(p, [number](const X& x, Ad& f, X& g) {
    f = exp(product(x));
    if (number == 81) f -= 0.5 * sq(pow(x[0], 3) + pow(x[1], 3) + 1);
    rows78(x, g);
  });
  return p;
}

P hs80() { return hs80or81(80); }
P hs81() { return hs80or81(81); }

P hs83() {
  P p(83, 5, 6);
  p.x0 = vec({78, 33, 27, 27, 27});
  p.xl = vec({78, 33, 27, 27, 27});
  p.xu = vec({102, 45, 45, 45, 45});
  p.f_star = -30665.53867;
  p.x_star = vec({78, 33, 29.99526, 45, 36.77581});
  p.star_tolerance = 1e-6;
  setModel(p, [](const X& x, Ad& f, X& g) {
    f = 5.3578547 * sq(x[2]) + 0.8356891 * x[0] * x[4] + 37.293239 * x[0] - 40792.141;
    const Ad e1 = 85.334407 + 0.0056858 * x[1] * x[4] + 0.0006262 * x[0] * x[3] - 0.0022053 * x[2] * x[4];
    const Ad e2 = 80.51249 + 0.0071317 * x[1] * x[4] + 0.0029955 * x[0] * x[1] + 0.0021813 * sq(x[2]);
    const Ad e3 = 9.300961 + 0.0047026 * x[2] * x[4] + 0.0012547 * x[0] * x[2] + 0.0019085 * x[2] * x[3];
    g[0] = e1;
    g[1] = 92 - e1;
    g[2] = e2 - 90;
    g[3] = 110 - e2;
    g[4] = e3 - 20;
    g[5] = 25 - e3;
  });
  return p;
}

P hs84() {
  P p(84, 5, 6);
  p.x0 = vec({2.52, 2, 37.5, 9.25, 6.8});
  p.xl = vec({0, 1.2, 20, 9, 6.5});
  p.xu = vec({1000, 2.4, 60, 9.3, 7});
  p.f_star = -5280335.133;
  p.x_star = vec({4.53743, 2.4, 60, 9.3, 7});
  p.star_tolerance = 1e-6;
  // x1* has 6 digits and the rows are of order 3e5: an active row is off its bound by ~0.3.
  p.x_star_slack = 1;
  setModel(p, [](const X& x, Ad& f, X& g) {
    static const double a[21] = {
        -24345,    -8720288.849, 150512.5253,  -156.6950325, 476470.3222,  729482.8271, -145421.402,
        2931.1506, -40.427932,   5106.192,     15711.36,     -155011.1084, 4360.53352,  12.9492344,
        10236.884, 13176.786,    -326669.5104, 7390.68412,   -27.8986976,  16643.076,   30988.146};
    f = -a[0] - a[1] * x[0] - a[2] * x[0] * x[1] - a[3] * x[0] * x[2] - a[4] * x[0] * x[3] -
        a[5] * x[0] * x[4];
    const double bound[3] = {294000, 294000, 277200};
    for (int k = 0; k < 3; ++k) {
      const double* c = a + 6 + 5 * k;
      const Ad e =
          c[0] * x[0] + c[1] * x[0] * x[1] + c[2] * x[0] * x[2] + c[3] * x[0] * x[3] + c[4] * x[0] * x[4];
      g[2 * k] = e;
      g[2 * k + 1] = bound[k] - e;
    }
  });
  return p;
}

// The data of problems 86 and 117 (the book's table, a: 10 × 5, c: 5 × 5 symmetric).
const double kA86[10][5] = {
    {-16, 2, 0, 1, 0}, {0, -2, 0, 4, 2},     {-3.5, 0, 2, 0, 0},   {0, -2, 0, -4, -1}, {0, -9, -2, 1, -2.8},
    {2, 0, -4, 0, 0},  {-1, -1, -1, -1, -1}, {-1, -2, -3, -2, -1}, {1, 2, 3, 4, 5},    {1, 1, 1, 1, 1}};
const double kB86[10] = {-40, -2, -0.25, -4, -4, -1, -40, -60, 5, 1};
const double kC86[5][5] = {{30, -20, -10, 32, -10},
                           {-20, 39, -6, -31, 32},
                           {-10, -6, 10, -6, -10},
                           {32, -31, -6, 39, -20},
                           {-10, 32, -10, -20, 30}};
const double kD86[5] = {4, 8, 10, 6, 2};
const double kE86[5] = {-15, -27, -36, -18, -12};

P hs86() {
  P p(86, 5, 10);
  p.x0 = vec({0, 0, 0, 0, 1});
  p.xl = constant(5, 0);
  p.f_star = -32.34867897;
  p.x_star = vec({0.3, 0.33346761, 0.4, 0.42831010, 0.22396487});
  p.star_tolerance = 1e-7;
  setModel(p, [](const X& x, Ad& f, X& g) {
    f = Ad();
    for (int j = 0; j < 5; ++j) {
      f += kE86[j] * x[j] + kD86[j] * pow(x[j], 3);
      for (int i = 0; i < 5; ++i) f += kC86[i][j] * x[i] * x[j];
    }
    for (int i = 0; i < 10; ++i) {
      Ad s = -kB86[i];
      for (int j = 0; j < 5; ++j)
        if (kA86[i][j] != 0) s += kA86[i][j] * x[j];
      g[i] = s;
    }
  });
  return p;
}

// The roots μ_1 < μ_2 < … of μ tan μ = 1 (Newton's method on μ sin μ − cos μ from (j − 1)π +
// 1/((j − 1)π + 1)), the 30 that problems 88–92 sum over.
const std::vector<double>& tanRoots() {
  static const std::vector<double> roots = [] {
    std::vector<double> mu;
    for (int j = 0; j < 30; ++j) {
      double m = j * M_PI + 1.0 / (j * M_PI + 1.0);
      for (int k = 0; k < 50; ++k) {
        const double step = (m * std::sin(m) - std::cos(m)) / (2 * std::sin(m) + m * std::cos(m));
        m -= step;
        if (std::abs(step) <= 1e-15 * m) break;
      }
      mu.push_back(m);
    }
    return mu;
  }();
  return roots;
}

// Problems 88–92 (n = 2 … 6): min Σ x_i² subject to one row, a series over the roots μ_j of
// μ tan μ = 1 (the book's formulation of a parabolic control problem):
//   g(x) = 1e-4 − 2/15 − Σ_j [A_j² ρ_j(x)² μ_j⁴ (sin μ_j cos μ_j / (2μ_j) + 1/2)
//                              + A_j ρ_j(x) (2 cos μ_j − 2 sin μ_j / μ_j)],
//   A_j = 2 sin μ_j / (μ_j + sin μ_j cos μ_j),
//   ρ_j(x) = −μ_j⁻² [e^(−μ_j² Σ_{i≥1} x_i²) − 2 e^(−μ_j² Σ_{i≥2} x_i²) + … + (−1)^(n−1) 2 e^(−μ_j² x_n²) +
//   (−1)^n].
P hs88to92(int number, int n) {
  P p(number, n, 1);
  for (int i = 0; i < n; ++i) p.x0[i] = i % 2 == 0 ? 0.5 : -0.5;
  p.f_star = 1.36265681;
  setModel(p, [n](const X& x, Ad& f, X& g) {
    f = Ad();
    for (const Ad& xi : x) f += sq(xi);
    // tail[k] = Σ_{i ≥ k} x_i²
    X tail(static_cast<size_t>(n + 1));
    for (int k = n - 1; k >= 0; --k) tail[k] = tail[k + 1] + sq(x[k]);
    Ad sum;
    for (double mu : tanRoots()) {
      const double sn = std::sin(mu), cs = std::cos(mu), m2 = mu * mu;
      const double a = 2 * sn / (mu + sn * cs);
      Ad bracket = exp(-m2 * tail[0]);
      for (int k = 1; k < n; ++k) bracket += (k % 2 == 1 ? -2.0 : 2.0) * exp(-m2 * tail[k]);
      bracket += n % 2 == 0 ? 1.0 : -1.0;
      const Ad rho = -bracket / m2;
      sum += a * a * sq(bracket) * (sn * cs / (2 * mu) + 0.5) + a * rho * (2 * cs - 2 * sn / mu);
    }
    g[0] = 1e-4 - 2.0 / 15 - sum;
  });
  return p;
}

P hs88() {
  P p = hs88to92(88, 2);
  p.x_star = vec({1.074319, -0.4566137});
  p.star_tolerance = 1e-5;
  // The row's terms cancel to 1e-4 and its gradient at x* is of order 1e-3: a violation within
  // the backends' 1e-6 moves x by ~1e-3 along it and f by as much (limited-memory Ipopt ends at
  // f 1.36169 with violation 9e-7).
  p.lower_values_possible = true;
  p.note = "ill-conditioned row: a violation under 1e-6 buys f 1e-3 below f*";
  return p;
}

P hs93() {
  P p(93, 6, 2);
  p.x0 = vec({5.54, 4.4, 12.02, 11.82, 0.702, 0.852});
  p.xl = constant(6, 0);
  p.f_star = 135.075961;
  p.x_star = vec({5.332666, 4.656744, 10.43299, 12.08230, 0.7526074, 0.8786508});
  p.star_tolerance = 1e-6;
  setModel(p, [](const X& x, Ad& f, X& g) {
    const Ad u = x[0] * x[3] * (x[0] + x[1] + x[2]), w = x[1] * x[2] * (x[0] + 1.57 * x[1] + x[3]);
    f = 0.0204 * u + 0.0187 * w + 0.0607 * u * sq(x[4]) + 0.0437 * w * sq(x[5]);
    g[0] = 0.001 * product(x) - 2.07;
    g[1] = 1 - 0.00062 * u * sq(x[4]) - 0.00058 * w * sq(x[5]);
  });
  return p;
}

// Problems 95–98: the right-hand sides b of the four rows differ.
P hs95to98(int number, const V& b) {
  P p(number, 6, 4);
  p.x0 = constant(6, 0);
  p.xl = constant(6, 0);
  p.xu = vec({0.31, 0.046, 0.068, 0.042, 0.028, 0.0134});
  setModel(p, [b](const X& x, Ad& f, X& g) {
    f = dot({4.3, 31.8, 63.3, 15.8, 68.5, 4.7}, x);
    g[0] = dot({17.1, 38.2, 204.2, 212.3, 623.4, 1495.5}, x) - 169 * x[0] * x[2] - 3580 * x[2] * x[4] -
           3810 * x[3] * x[4] - 18500 * x[3] * x[5] - 24300 * x[4] * x[5] - b[0];
    g[1] = dot({17.9, 36.8, 113.9, 169.7, 337.8, 1385.2}, x) - 139 * x[0] * x[2] - 2450 * x[3] * x[4] -
           16600 * x[3] * x[5] - 17200 * x[4] * x[5] - b[1];
    g[2] = -273 * x[1] - 70 * x[3] - 819 * x[4] + 26000 * x[3] * x[4] - b[2];
    g[3] = 159.9 * x[0] - 311 * x[1] + 587 * x[3] + 391 * x[4] + 2198 * x[5] - 14000 * x[0] * x[5] - b[3];
  });
  return p;
}

P hs95() {
  P p = hs95to98(95, vec({4.97, -1.88, -29.08, -78.02}));
  p.f_star = 0.015619514;
  p.x_star = vec({0, 0, 0, 0, 0, 0.00332331});
  p.star_tolerance = 1e-6;
  p.x_star_slack = 1e-4;  // x6* to 6 digits, times the row's 1495.5
  return p;
}

P hs96() {
  P p = hs95to98(96, vec({4.97, -1.88, -69.08, -118.02}));
  p.f_star = 0.015619514;
  p.x_star = vec({0, 0, 0, 0, 0, 0.00332331});
  p.star_tolerance = 1e-6;
  p.x_star_slack = 1e-4;  // x6* to 6 digits, times the row's 1495.5
  return p;
}

P hs97() {
  P p = hs95to98(97, vec({32.97, 25.12, -29.08, -78.02}));
  p.f_star = 3.1358091;
  p.x_star = vec({0.2685649, 0, 0, 0, 0.028, 0.0134});
  p.star_tolerance = 1e-6;
  return p;
}

P hs98() {
  P p = hs95to98(98, vec({32.97, 25.12, -124.08, -173.02}));
  p.f_star = 3.1358091;
  p.x_star = vec({0.2685649, 0, 0, 0, 0.028, 0.0134});
  p.star_tolerance = 1e-6;
  return p;
}

P hs99() {
  P p(99, 7, 2);
  p.equality(0);
  p.equality(1);
  p.x0 = constant(7, 0.5);
  p.xl = constant(7, 0);
  p.xu = constant(7, 1.58);
  p.f_star = -0.831079892e9;
  p.x_star = vec({0.542468, 0.529021, 0.508449, 0.480269, 0.451236, 0.409183, 0.352788});
  p.star_tolerance = 1e-5;
  p.x_star_slack = 1;  // x* to 6 digits, and the first row is of order 1e5
  setModel(p, [](const X& x, Ad& f, X& g) {
    static const double a[8] = {0, 50, 50, 75, 75, 75, 100, 100};
    static const double t[8] = {0, 25, 50, 100, 150, 200, 290, 380};
    const double b = 32;
    Ad r, s, q;
    for (int i = 1; i < 8; ++i) {
      const double dt = t[i] - t[i - 1];
      const Ad push = a[i] * sin(x[i - 1]) - b;
      r += a[i] * dt * cos(x[i - 1]);
      q += 0.5 * dt * dt * push + dt * s;  // s of the previous stage
      s += dt * push;
    }
    f = -sq(r);
    g[0] = q - 1e5;
    g[1] = s - 1e3;
  });
  return p;
}

P hs100() {
  P p(100, 7, 4);
  p.x0 = vec({1, 2, 0, 4, 0, 1, 1});
  p.f_star = 680.6300573;
  p.x_star = vec({2.330499, 1.951372, -0.4775414, 4.365726, -0.6244870, 1.038131, 1.594227});
  p.star_tolerance = 1e-6;
  p.x_star_slack = 1e-4;  // x* to 7 digits, rows of order 100
  setModel(p, [](const X& x, Ad& f, X& g) {
    f = sq(x[0] - 10) + 5 * sq(x[1] - 12) + pow(x[2], 4) + 3 * sq(x[3] - 11) + 10 * pow(x[4], 6) +
        7 * sq(x[5]) + pow(x[6], 4) - 4 * x[5] * x[6] - 10 * x[5] - 8 * x[6];
    g[0] = 127 - 2 * sq(x[0]) - 3 * pow(x[1], 4) - x[2] - 4 * sq(x[3]) - 5 * x[4];
    g[1] = 282 - 7 * x[0] - 3 * x[1] - 10 * sq(x[2]) - x[3] + x[4];
    g[2] = 196 - 23 * x[0] - sq(x[1]) - 6 * sq(x[5]) + 8 * x[6];
    g[3] = -4 * sq(x[0]) - sq(x[1]) + 3 * x[0] * x[1] - 2 * sq(x[2]) - 5 * x[5] + 11 * x[6];
  });
  return p;
}

// Problems 101–103: the exponent a of x7 in the objective's first term.
P hs101to103(int number, double a) {
  P p(number, 7, 6);
  p.x0 = constant(7, 6);
  p.xl = vec({0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.01});
  p.xu = constant(7, 10);
  setModel(p, [a](const X& x, Ad& f, X& g) {
    const auto w = [&x](int j, double e) { return pow(x[static_cast<size_t>(j)], e); };
    const Ad cost = 10 * x[0] * w(3, 2) * w(6, a) / (x[1] * w(5, 3)) +
                    15 * x[2] * x[3] / (x[0] * w(1, 2) * x[4] * w(6, 0.5)) +
                    20 * x[1] * x[5] / (w(0, 2) * x[3] * w(4, 2)) +
                    25 * w(0, 2) * w(1, 2) * w(4, 0.5) * x[6] / (x[2] * w(5, 2));
    f = cost;
    g[0] = 1 - 0.5 * w(0, 0.5) * x[6] / (x[2] * w(5, 2)) - 0.7 * w(0, 3) * x[1] * x[5] * w(6, 0.5) / w(2, 2) -
           0.2 * x[2] * w(5, 2.0 / 3) * w(6, 0.25) / (x[1] * w(3, 0.5));
    g[1] = 1 - 1.3 * x[1] * x[5] / (w(0, 0.5) * x[2] * x[4]) - 0.8 * x[2] * w(5, 2) / (x[3] * x[4]) -
           3.1 * w(1, 0.5) * w(5, 1.0 / 3) / (x[0] * w(3, 2) * x[4]);
    g[2] = 1 - 2 * x[0] * x[4] * w(6, 1.0 / 3) / (w(2, 1.5) * x[5]) -
           0.1 * x[1] * x[4] / (w(2, 0.5) * x[5] * w(6, 0.5)) - x[1] * w(2, 0.5) * x[4] / x[0] -
           0.65 * x[2] * x[4] * x[6] / (w(1, 2) * x[5]);
    g[3] = 1 - 0.2 * x[1] * w(4, 0.5) * w(6, 1.0 / 3) / (w(0, 2) * x[3]) -
           0.3 * w(0, 0.5) * w(1, 2) * x[2] * w(3, 1.0 / 3) * w(6, 0.25) / w(4, 2.0 / 3) -
           0.4 * x[2] * x[4] * w(6, 0.75) / (w(0, 3) * w(1, 2)) - 0.5 * x[3] * w(6, 0.5) / w(2, 2);
    g[4] = cost - 100;
    g[5] = 3000 - cost;
  });
  return p;
}

P hs101() {
  P p = hs101to103(101, -0.25);
  p.f_star = 1809.76476;
  p.x_star = vec({2.85616, 0.610823, 2.15081, 4.71287, 0.999488, 1.34751, 0.0316528});
  p.star_tolerance = 1e-5;
  return p;
}

P hs102() {
  P p = hs101to103(102, 0.125);
  p.f_star = 911.880571;
  p.x_star = vec({3.89625, 0.809359, 2.66439, 4.30091, 0.853555, 1.09529, 0.0273105});
  p.star_tolerance = 1e-5;
  return p;
}

P hs103() {
  P p = hs101to103(103, 0.5);
  p.f_star = 543.667958;
  p.x_star = vec({4.3941, 0.854469, 2.84323, 3.39998, 0.722926, 0.870406, 0.0246388});
  p.star_tolerance = 1e-5;
  return p;
}

P hs104() {
  P p(104, 8, 6);
  p.x0 = vec({6, 3, 0.4, 0.2, 6, 6, 1, 0.5});
  p.xl = constant(8, 0.1);
  p.xu = constant(8, 10);
  p.f_star = 3.9511634396;
  p.x_star = vec({6.465114, 2.232709, 0.6673975, 0.5957564, 5.932676, 5.527235, 1.013322, 0.4006682});
  p.star_tolerance = 1e-6;
  setModel(p, [](const X& x, Ad& f, X& g) {
    const Ad cost = 0.4 * pow(x[0], 0.67) * pow(x[6], -0.67) + 0.4 * pow(x[1], 0.67) * pow(x[7], -0.67) + 10 -
                    x[0] - x[1];
    f = cost;
    g[0] = 1 - 0.0588 * x[4] * x[6] - 0.1 * x[0];
    g[1] = 1 - 0.0588 * x[5] * x[7] - 0.1 * x[0] - 0.1 * x[1];
    g[2] = 1 - 4 * x[2] / x[4] - 2 / (pow(x[2], 0.71) * x[4]) - 0.0588 * x[6] / pow(x[2], 1.3);
    g[3] = 1 - 4 * x[3] / x[5] - 2 / (pow(x[3], 0.71) * x[5]) - 0.0588 * x[7] / pow(x[3], 1.3);
    g[4] = cost - 0.1;
    g[5] = 4.2 - cost;
  });
  return p;
}

P hs106() {
  P p(106, 8, 6);
  p.x0 = vec({5000, 5000, 5000, 200, 350, 150, 225, 425});
  p.xl = vec({100, 1000, 1000, 10, 10, 10, 10, 10});
  p.xu = vec({10000, 10000, 10000, 1000, 1000, 1000, 1000, 1000});
  p.f_star = 7049.24776020595;
  p.x_star = vec({579.307, 1359.97, 5109.97, 182.018, 295.601, 217.982, 286.417, 395.601});
  p.star_tolerance = 1e-5;
  p.x_star_slack = 1;  // x* to 6 digits, rows of order 5e6 (x3 x8)
  setModel(p, [](const X& x, Ad& f, X& g) {
    f = x[0] + x[1] + x[2];
    g[0] = 1 - 0.0025 * (x[3] + x[5]);
    g[1] = 1 - 0.0025 * (x[4] + x[6] - x[3]);
    g[2] = 1 - 0.01 * (x[7] - x[4]);
    g[3] = x[0] * x[5] - 833.33252 * x[3] - 100 * x[0] + 83333.333;
    g[4] = x[1] * x[6] - 1250 * x[4] - x[1] * x[3] + 1250 * x[3];
    g[5] = x[2] * x[7] - 1250000 - x[2] * x[4] + 2500 * x[4];
  });
  return p;
}

P hs107() {
  P p(107, 9, 6);
  for (int i = 0; i < 6; ++i) p.equality(i);
  p.x0 = vec({0.8, 0.8, 0.2, 0.2, 1.0454, 1.0454, 1.0454, 0, 0});
  p.xl = vec({0, 0, -kHsInfinity, -kHsInfinity, 0.90909, 0.90909, 0.90909, -kHsInfinity, -kHsInfinity});
  p.xu = vec(
      {kHsInfinity, kHsInfinity, kHsInfinity, kHsInfinity, 1.0909, 1.0909, 1.0909, kHsInfinity, kHsInfinity});
  p.f_star = 5055.011803;
  p.x_star =
      vec({0.6670128, 1.022388, 0.2282879, 0.1848220, 1.090900, 1.090900, 1.069036, 0.1066126, -0.3387867});
  // The published x* reproduces f* and the rows to 3e-6 only.
  p.star_tolerance = 1e-5;
  setModel(p, [](const X& x, Ad& f, X& g) {
    const double c = 48.4 / 50.176 * std::sin(0.25), d = 48.4 / 50.176 * std::cos(0.25);
    const Ad y1 = sin(x[7]), y2 = cos(x[7]), y3 = sin(x[8]), y4 = cos(x[8]);
    const Ad y5 = sin(x[7] - x[8]), y6 = cos(x[7] - x[8]);
    f = 3000 * x[0] + 1000 * pow(x[0], 3) + 2000 * x[1] + 666.667 * pow(x[1], 3);
    g[0] = 0.4 - x[0] + 2 * c * sq(x[4]) - x[4] * x[5] * (d * y1 + c * y2) - x[4] * x[6] * (d * y3 + c * y4);
    g[1] = 0.4 - x[1] + 2 * c * sq(x[5]) + x[4] * x[5] * (d * y1 - c * y2) + x[5] * x[6] * (d * y5 - c * y6);
    g[2] = 0.8 + 2 * c * sq(x[6]) + x[4] * x[6] * (d * y3 - c * y4) - x[5] * x[6] * (d * y5 + c * y6);
    g[3] = 0.2 - x[2] + 2 * d * sq(x[4]) + x[4] * x[5] * (c * y1 - d * y2) + x[4] * x[6] * (c * y3 - d * y4);
    g[4] = 0.2 - x[3] + 2 * d * sq(x[5]) - x[4] * x[5] * (c * y1 + d * y2) - x[5] * x[6] * (c * y5 + d * y6);
    g[5] = -0.337 + 2 * d * sq(x[6]) - x[4] * x[6] * (c * y3 + d * y4) + x[5] * x[6] * (c * y5 - d * y6);
  });
  return p;
}

P hs108() {
  P p(108, 9, 13);
  p.x0 = constant(9, 1);
  p.xl[8] = 0;
  p.f_star = -0.8660254038;
  p.x_star =
      vec({-0.554603, -0.831898, 0.44323, -0.896408, -0.554697, -0.832052, 0.443331, -0.896141, 0.0002167});
  p.star_tolerance = 1e-5;
  setModel(p, [](const X& x, Ad& f, X& g) {
    f = -0.5 * (x[0] * x[3] - x[1] * x[2] + x[2] * x[8] - x[4] * x[8] + x[4] * x[7] - x[5] * x[6]);
    g[0] = 1 - sq(x[2]) - sq(x[3]);
    g[1] = 1 - sq(x[4]) - sq(x[5]);
    g[2] = 1 - sq(x[8]);
    g[3] = 1 - sq(x[0]) - sq(x[1] - x[8]);
    g[4] = 1 - sq(x[0] - x[4]) - sq(x[1] - x[5]);
    g[5] = 1 - sq(x[0] - x[6]) - sq(x[1] - x[7]);
    g[6] = 1 - sq(x[2] - x[6]) - sq(x[3] - x[7]);
    g[7] = 1 - sq(x[2] - x[4]) - sq(x[3] - x[5]);
    g[8] = 1 - sq(x[6]) - sq(x[7] - x[8]);
    g[9] = x[0] * x[3] - x[1] * x[2];
    g[10] = x[2] * x[8];
    g[11] = -x[4] * x[8];
    g[12] = x[4] * x[7] - x[5] * x[6];
  });
  return p;
}

P hs109() {
  P p(109, 9, 10);
  for (int i = 4; i < 10; ++i) p.equality(i);
  p.x0 = constant(9, 0);
  p.xl = vec({0, 0, -0.55, -0.55, 196, 196, 196, -400, -400});
  p.xu = vec({kHsInfinity, kHsInfinity, 0.55, 0.55, 252, 252, 252, 800, 800});
  p.f_star = 5362.06928;
  p.x_star = vec({675.025, 1134.02, 0.133485, -0.37119, 252, 252, 201.466, 426.619, 368.488});
  p.star_tolerance = 1e-5;
  p.x_star_slack = 0.1;  // x* to 6 digits, rows of order 1e6 (2250000 − x1² − x8²)
  setModel(p, [](const X& x, Ad& f, X& g) {
    const double a = 50.176, b = std::sin(0.25), c = std::cos(0.25);
    f = 3 * x[0] + 1e-6 * pow(x[0], 3) + 2 * x[1] + 0.522074e-6 * pow(x[1], 3);
    g[0] = x[3] - x[2] + 0.55;
    g[1] = x[2] - x[3] + 0.55;
    g[2] = 2250000 - sq(x[0]) - sq(x[7]);
    g[3] = 2250000 - sq(x[1]) - sq(x[8]);
    g[4] = x[4] * x[5] * sin(-x[2] - 0.25) + x[4] * x[6] * sin(-x[3] - 0.25) + 2 * b * sq(x[4]) - a * x[0] +
           400 * a;
    g[5] = x[4] * x[5] * sin(x[2] - 0.25) + x[5] * x[6] * sin(x[2] - x[3] - 0.25) + 2 * b * sq(x[5]) -
           a * x[1] + 400 * a;
    g[6] = x[4] * x[6] * sin(x[3] - 0.25) + x[5] * x[6] * sin(x[3] - x[2] - 0.25) + 2 * b * sq(x[6]) +
           881.779 * a;
    g[7] = a * x[7] + x[4] * x[5] * cos(-x[2] - 0.25) + x[4] * x[6] * cos(-x[3] - 0.25) - 200 * a -
           2 * c * sq(x[4]) + 0.7533e-3 * a * sq(x[4]);
    g[8] = a * x[8] + x[4] * x[5] * cos(x[2] - 0.25) + x[5] * x[6] * cos(x[2] - x[3] - 0.25) -
           2 * c * sq(x[5]) + 0.7533e-3 * a * sq(x[5]) - 200 * a;
    g[9] = x[4] * x[6] * cos(x[3] - 0.25) + x[5] * x[6] * cos(x[3] - x[2] - 0.25) - 2 * c * sq(x[6]) -
           22.938 * a + 0.7533e-3 * a * sq(x[6]);
  });
  return p;
}

P hs110() {
  P p(110, 10, 0);
  p.x0 = constant(10, 9);
  p.xl = constant(10, 2.001);
  p.xu = constant(10, 9.999);
  p.f_star = -45.77846971;
  // x* is the root of the stationarity condition on the diagonal x = (t, …, t), 2 ln(t − 2)/(t − 2)
  // − 2 ln(10 − t)/(10 − t) = 0.2 t: t = 9.3502658 (the book's 9.35025655 leaves a gradient of
  // 6e-5; f* agrees with both to 10 digits).
  p.x_star = constant(10, 9.3502658);
  p.star_tolerance = 1e-8;
  setModel(p, [](const X& x, Ad& f, X&) {
    f = -pow(product(x), 0.2);
    for (const Ad& xi : x) f += sq(log(xi - 2)) + sq(log(10 - xi));
  });
  return p;
}

const double kC111[10] = {-6.089,  -17.164, -34.054, -5.914,  -24.721,
                          -14.986, -24.100, -10.708, -26.662, -22.179};

P hs111() {
  P p(111, 10, 3);
  for (int i = 0; i < 3; ++i) p.equality(i);
  p.x0 = constant(10, -2.3);
  p.xl = constant(10, -100);
  p.xu = constant(10, 100);
  p.f_star = -47.76109026;
  p.x_star = vec(
      {-3.20231, -1.91237, -0.244427, -6.56118, -0.723098, -7.27423, -3.59724, -4.02032, -3.28838, -2.33437});
  p.star_tolerance = 1e-5;
  setModel(p, [](const X& x, Ad& f, X& g) {
    X e(10);
    Ad total;
    for (int j = 0; j < 10; ++j) {
      e[j] = exp(x[j]);
      total += e[j];
    }
    const Ad log_total = log(total);
    f = Ad();
    for (int j = 0; j < 10; ++j) f += e[j] * (kC111[j] + x[j] - log_total);
    g[0] = e[0] + 2 * e[1] + 2 * e[2] + e[5] + e[9] - 2;
    g[1] = e[3] + 2 * e[4] + e[5] + e[6] - 1;
    g[2] = e[2] + e[6] + e[7] + 2 * e[8] + e[9] - 1;
  });
  return p;
}

P hs112() {
  P p(112, 10, 3);
  for (int i = 0; i < 3; ++i) p.equality(i);
  p.x0 = constant(10, 0.1);
  p.xl = constant(10, 1e-6);
  p.f_star = -47.76109026;
  p.x_star = vec({0.0406681, 0.14773, 0.783153, 0.00141422, 0.485247, 0.000693175, 0.0273993, 0.0179473,
                  0.0373144, 0.0968713});
  p.star_tolerance = 1e-5;
  setModel(p, [](const X& x, Ad& f, X& g) {
    Ad total;
    for (const Ad& xi : x) total += xi;
    const Ad log_total = log(total);
    f = Ad();
    for (int j = 0; j < 10; ++j) f += x[j] * (kC111[j] + log(x[j]) - log_total);
    g[0] = x[0] + 2 * x[1] + 2 * x[2] + x[5] + x[9] - 2;
    g[1] = x[3] + 2 * x[4] + x[5] + x[6] - 1;
    g[2] = x[2] + x[6] + x[7] + 2 * x[8] + x[9] - 1;
  });
  return p;
}

P hs113() {
  P p(113, 10, 8);
  p.x0 = vec({2, 3, 5, 5, 1, 2, 7, 3, 6, 10});
  p.f_star = 24.3062091;
  p.x_star = vec(
      {2.171996, 2.363683, 8.773926, 5.095984, 0.9906548, 1.430574, 1.321644, 9.828726, 8.280092, 8.375927});
  p.star_tolerance = 1e-5;  // x* to 7 digits, rows of order 100
  setModel(p, [](const X& x, Ad& f, X& g) {
    f = sq(x[0]) + sq(x[1]) + x[0] * x[1] - 14 * x[0] - 16 * x[1] + sq(x[2] - 10) + 4 * sq(x[3] - 5) +
        sq(x[4] - 3) + 2 * sq(x[5] - 1) + 5 * sq(x[6]) + 7 * sq(x[7] - 11) + 2 * sq(x[8] - 10) +
        sq(x[9] - 7) + 45;
    g[0] = 105 - 4 * x[0] - 5 * x[1] + 3 * x[6] - 9 * x[7];
    g[1] = -10 * x[0] + 8 * x[1] + 17 * x[6] - 2 * x[7];
    g[2] = 8 * x[0] - 2 * x[1] - 5 * x[8] + 2 * x[9] + 12;
    g[3] = -3 * sq(x[0] - 2) - 4 * sq(x[1] - 3) - 2 * sq(x[2]) + 7 * x[3] + 120;
    g[4] = -5 * sq(x[0]) - 8 * x[1] - sq(x[2] - 6) + 2 * x[3] + 40;
    g[5] = -0.5 * sq(x[0] - 8) - 2 * sq(x[1] - 4) - 3 * sq(x[4]) + x[5] + 30;
    g[6] = -sq(x[0]) - 2 * sq(x[1] - 2) + 2 * x[0] * x[1] - 14 * x[4] + 6 * x[5];
    g[7] = 3 * x[0] - 6 * x[1] - 12 * sq(x[8] - 8) + 7 * x[9];
  });
  return p;
}

P hs114() {
  P p(114, 10, 11);
  for (int i = 8; i < 11; ++i) p.equality(i);
  p.x0 = vec({1745, 12000, 110, 3048, 1974, 89.2, 92.8, 8, 3.6, 145});
  p.xl = vec({1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 85, 90, 3, 1.2, 145});
  p.xu = vec({2000, 16000, 120, 5000, 2000, 93, 95, 12, 4, 162});
  p.f_star = -1768.80696;
  p.x_star = vec({1698.096, 15818.73, 54.10228, 3031.226, 2000, 90.11537, 95, 10.49336, 1.561636, 153.5353});
  p.star_tolerance = 1e-6;
  p.x_star_slack = 1e-2;  // x* to 7 digits, rows of order 3000 (a x4)
  setModel(p, [](const X& x, Ad& f, X& g) {
    const double a = 0.99, b = 0.9;
    f = 5.04 * x[0] + 0.035 * x[1] + 10 * x[2] + 3.36 * x[4] - 0.063 * x[3] * x[6];
    const Ad g1 = 35.82 - 0.222 * x[9] - b * x[8];
    const Ad g2 = -133 + 3 * x[6] - a * x[9];
    const Ad g5 = 1.12 * x[0] + 0.13167 * x[0] * x[7] - 0.00667 * x[0] * sq(x[7]) - a * x[3];
    const Ad g6 = 57.425 + 1.098 * x[7] - 0.038 * sq(x[7]) + 0.325 * x[5] - a * x[6];
    g[0] = g1;
    g[1] = g2;
    g[2] = -g1 + x[8] * (1 / b - b);
    g[3] = -g2 + (1 / a - a) * x[9];
    g[4] = g5;
    g[5] = g6;
    g[6] = -g5 + (1 / a - a) * x[3];
    g[7] = -g6 + (1 / a - a) * x[6];
    g[8] = 1.22 * x[3] - x[0] - x[4];
    g[9] = 98000 * x[2] / (x[3] * x[8] + 1000 * x[2]) - x[5];
    g[10] = (x[1] + x[4]) / x[0] - x[7];
  });
  return p;
}

P hs116() {
  P p(116, 13, 15);
  p.x0 = vec({0.5, 0.8, 0.9, 0.1, 0.14, 0.5, 489, 80, 650, 450, 150, 150, 150});
  p.xl = vec({0.1, 0.1, 0.1, 1e-4, 0.1, 0.1, 0.1, 0.1, 500, 0.1, 1, 1e-4, 1e-4});
  p.xu = vec({1, 1, 1, 0.1, 0.9, 0.9, 1000, 1000, 1000, 500, 150, 150, 150});
  p.f_star = 97.588409;
  p.x_star = vec({0.8037703, 0.8999860, 0.9709724, 0.09999952, 0.1908154, 0.4605717, 574.0803, 74.08043,
                  500.0162, 0.1000000, 20.23413, 77.34755, 0.006730451});
  p.star_tolerance = 1e-6;
  p.x_star_slack = 1e-3;  // x* to 7 digits, rows of order 500²
  setModel(p, [](const X& x, Ad& f, X& g) {
    const double a = 0.002, b = 1.262626, c = 1.231059, d = 0.03475, e = 0.975, h = 0.00975;
    f = x[10] + x[11] + x[12];
    g[0] = x[2] - x[1];
    g[1] = x[1] - x[0];
    g[2] = 1 - a * x[6] + a * x[7];
    g[3] = x[10] + x[11] + x[12] - 50;
    g[4] = x[12] - b * x[9] + c * x[2] * x[9];
    g[5] = x[4] - d * x[1] - e * x[1] * x[4] + h * sq(x[1]);
    g[6] = x[5] - d * x[2] - e * x[2] * x[5] + h * sq(x[2]);
    g[7] = x[3] - d * x[0] - e * x[0] * x[3] + h * sq(x[0]);
    g[8] = x[11] - b * x[8] + c * x[1] * x[8];
    g[9] = x[10] - b * x[7] + c * x[0] * x[7];
    g[10] = x[4] * x[6] - x[0] * x[7] - x[3] * x[6] + x[3] * x[7];
    g[11] = 1 - a * (x[1] * x[8] + x[4] * x[7] - x[0] * x[7] - x[5] * x[8]) - x[4] - x[5];
    g[12] = x[1] * x[8] - x[2] * x[9] - x[5] * x[8] - 500 * x[1] + 500 * x[5] + x[1] * x[9];
    g[13] = x[1] - 0.9 - a * (x[1] * x[9] - x[2] * x[9]);
    g[14] = 250 - x[10] - x[11] - x[12];
  });
  return p;
}

P hs117() {
  P p(117, 15, 5);
  p.x0 = constant(15, 0.001);
  p.x0[6] = 60;
  p.xl = constant(15, 0);
  p.f_star = 32.34867897;
  p.x_star = vec(
      {0, 0, 5.174040, 0, 3.061108, 11.83954, 0, 0, 0.1038961, 0, 0.3, 0.3334676, 0.4, 0.4283101, 0.2239649});
  p.star_tolerance = 1e-6;
  p.x_star_slack = 1e-4;  // x* to 7 digits, rows of order 100
  setModel(p, [](const X& x, Ad& f, X& g) {
    f = Ad();
    for (int i = 0; i < 10; ++i) f -= kB86[i] * x[i];
    for (int j = 0; j < 5; ++j) {
      f += 2 * kD86[j] * pow(x[10 + j], 3);
      for (int k = 0; k < 5; ++k) f += kC86[k][j] * x[10 + k] * x[10 + j];
    }
    for (int j = 0; j < 5; ++j) {
      Ad s = kE86[j] + 3 * kD86[j] * sq(x[10 + j]);
      for (int k = 0; k < 5; ++k) s += 2 * kC86[k][j] * x[10 + k];
      for (int k = 0; k < 10; ++k)
        if (kA86[k][j] != 0) s -= kA86[k][j] * x[k];
      g[j] = s;
    }
  });
  return p;
}

P hs118() {
  P p(118, 15, 29);
  p.x0 = vec({20, 55, 15, 20, 60, 20, 20, 60, 20, 20, 60, 20, 20, 60, 20});
  p.xl = vec({8, 43, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  p.xu = vec({21, 57, 16, 90, 120, 60, 90, 120, 60, 90, 120, 60, 90, 120, 60});
  p.f_star = 664.8204500;
  p.x_star = vec({8, 49, 3, 1, 56, 0, 1, 63, 6, 3, 70, 12, 5, 77, 18});
  p.star_tolerance = 1e-9;
  setModel(p, [](const X& x, Ad& f, X& g) {
    f = Ad();
    for (int k = 0; k < 5; ++k) {
      const Ad &a = x[3 * k], &b = x[3 * k + 1], &c = x[3 * k + 2];
      f += 2.3 * a + 1e-4 * sq(a) + 1.7 * b + 1e-4 * sq(b) + 2.2 * c + 1.5e-4 * sq(c);
    }
    // Ramping limits between consecutive periods: −7 ≤ x_{3j+i} − x_{3(j−1)+i} ≤ 6 (7 for the
    // second unit), lower sides first.
    const double up[3] = {6, 7, 6};
    int row = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 1; j <= 4; ++j) g[row++] = x[3 * j + i] - x[3 * (j - 1) + i] + 7;
    for (int i = 0; i < 3; ++i)
      for (int j = 1; j <= 4; ++j) g[row++] = up[i] - x[3 * j + i] + x[3 * (j - 1) + i];
    const double demand[5] = {60, 50, 70, 85, 100};
    for (int k = 0; k < 5; ++k) g[row++] = x[3 * k] + x[3 * k + 1] + x[3 * k + 2] - demand[k];
  });
  return p;
}

P hs119() {
  P p(119, 16, 8);
  for (int i = 0; i < 8; ++i) p.equality(i);
  p.x0 = constant(16, 10);
  p.xl = constant(16, 0);
  p.xu = constant(16, 5);
  p.f_star = 244.899698;
  p.x_star = vec({0.0398474, 0.791983, 0.20287, 0.844358, 1.26991, 0.934739, 1.68196, 0.155301, 1.56787, 0, 0,
                  0, 0.660204, 0, 0.674256, 0});
  p.star_tolerance = 1e-5;
  setModel(p, [](const X& x, Ad& f, X& g) {
    // The 1-based pairs (i, j), i ≤ j, with a_ij = 1 (all other a_ij are 0).
    static const int pairs[][2] = {
        {1, 1},   {1, 4},   {1, 7},   {1, 8},   {1, 16},  {2, 2},   {2, 3},   {2, 7},   {2, 10},  {3, 3},
        {3, 7},   {3, 9},   {3, 10},  {3, 14},  {4, 4},   {4, 7},   {4, 11},  {4, 15},  {5, 5},   {5, 6},
        {5, 10},  {5, 12},  {5, 16},  {6, 6},   {6, 8},   {6, 15},  {7, 7},   {7, 11},  {7, 13},  {8, 8},
        {8, 10},  {8, 15},  {9, 9},   {9, 12},  {9, 16},  {10, 10}, {10, 14}, {11, 11}, {11, 13}, {12, 12},
        {12, 14}, {13, 13}, {13, 14}, {14, 14}, {15, 15}, {16, 16}};
    X u(16);
    for (int j = 0; j < 16; ++j) u[j] = sq(x[j]) + x[j] + 1;
    f = Ad();
    for (const auto& ij : pairs) f += u[ij[0] - 1] * u[ij[1] - 1];
    // b: 8 × 16 (each row also has a 1 at column 9 + row), and the right-hand sides c.
    static const double b[8][8] = {{0.22, 0.2, 0.19, 0.25, 0.15, 0.11, 0.12, 0.13},
                                   {-1.46, 0, -1.3, 1.82, -1.15, 0, 0.8, 0},
                                   {1.29, -0.89, 0, 0, -1.16, -0.96, 0, -0.49},
                                   {-1.1, -1.06, 0.95, -0.54, 0, -1.78, -0.41, 0},
                                   {0, 0, 0, -1.43, 1.51, 0.59, -0.33, -0.43},
                                   {0, -1.72, -0.33, 0, 1.62, 1.24, 0.21, -0.26},
                                   {1.12, 0, 0, 0.31, 0, 0, 1.12, 0},
                                   {0, 0.45, 0.26, -1.1, 0.58, 0, -1.03, 0.1}};
    static const double c[8] = {2.5, 1.1, -3.1, -3.5, 1.3, 2.1, 2.3, -1.5};
    for (int i = 0; i < 8; ++i) {
      Ad s = x[8 + i] - c[i];
      for (int j = 0; j < 8; ++j)
        if (b[i][j] != 0) s += b[i][j] * x[j];
      g[i] = s;
    }
    g[6] -= 0.36 * x[8];  // row 7 also has −0.36 x9
  });
  return p;
}

}  // namespace

const std::vector<HockSchittkowskiProblem>& hockSchittkowskiProblems61To119() {
  static const std::vector<HockSchittkowskiProblem> all = [] {
    using Make = P (*)();
    static const Make make[] = {hs61,  hs62,  hs63,  hs64,  hs65,  hs66,  hs68,  hs69,  hs70,  hs71,
                                hs72,  hs73,  hs74,  hs75,  hs76,  hs77,  hs78,  hs79,  hs80,  hs81,
                                hs83,  hs84,  hs86,  hs88,  hs93,  hs95,  hs96,  hs97,  hs98,  hs99,
                                hs100, hs101, hs102, hs103, hs104, hs106, hs107, hs108, hs109, hs110,
                                hs111, hs112, hs113, hs114, hs116, hs117, hs118, hs119};
    std::vector<HockSchittkowskiProblem> v;
    for (Make m : make) v.push_back(m());
    return v;
  }();
  return all;
}

const std::vector<std::pair<int, std::string>>& hockSchittkowskiSkipped61To119() {
  static const std::vector<std::pair<int, std::string>> skipped = {
      {67, "functions defined by an inner iteration, not a closed form"},
      {82, "no such problem in the book"},
      {85, "20 tabulated auxiliary formulas, data not verified against the book"},
      {87, "piecewise, non-smooth objective"},
      {89, "bounds and x* differ between the public ports, not checked against the book"},
      {90, "bounds and x* differ between the public ports, not checked against the book"},
      {91, "bounds and x* differ between the public ports, not checked against the book"},
      {92, "bounds and x* differ between the public ports, not checked against the book"},
      {94, "no such problem in the book"},
      {105, "the published x* is not stationary for the formula as found (f(x*) 1136.67 vs f* 1138.42)"},
      {115, "no such problem in the book"}};
  return skipped;
}

}  // namespace vleader::test
