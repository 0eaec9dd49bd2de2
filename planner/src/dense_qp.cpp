#include "dense_qp.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>
#include "vleader/common/constants.hpp"

namespace vleader {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One constraint nᵀx ≥ b of the active set: row `index` of C (normal sign·C_i) or variable
// bound `index` (normal sign·e_i). Equalities are added first and never dropped.
struct Constraint {
  bool row = true;
  int index = 0;
  double sign = 1.0;
  bool equality = false;
};

class GoldfarbIdnani {
 public:
  GoldfarbIdnani(const DenseQp& qp, double tol) : qp_(qp), tol_(tol), n_(static_cast<int>(qp.g.size())) {
    Ct_ = qp.C.transpose();
    row_norm_.resize(qp.C.rows());
    for (int i = 0; i < qp.C.rows(); ++i) row_norm_[i] = std::max(1.0, Ct_.col(i).norm());
    R_.setZero(n_, n_);
    u_.setZero(n_);
    d_.resize(n_);
    active_lo_.assign(qp.C.rows() + n_, 0);
    active_hi_.assign(qp.C.rows() + n_, 0);
  }

  using Factor = Eigen::LLT<Eigen::MatrixXd, Eigen::Upper>;  // U stored: invertUpper reads its columns

  DenseQpResult solve(const Factor& llt, int max_iterations) {
    DenseQpResult res;
    const int m = static_cast<int>(qp_.C.rows());
    res.y.setZero(m);
    res.z.setZero(n_);
    max_iterations_ = max_iterations > 0 ? max_iterations : 10 * (n_ + m) + 100;
    if (llt.info() != Eigen::Success) {
      res.status = DenseQpStatus::NotConvex;
      res.x.setZero(n_);
      return res;
    }
    // J = L⁻ᵀ: then Jᵀ H J = I, and x = −H⁻¹g is the unconstrained minimum.
    invertUpper(llt.matrixLLT());
    x_ = -llt.solve(qp_.g);

    auto finish = [&](DenseQpStatus status) {
      res.status = status;
      res.x = x_;
      res.iterations = iterations_;
      for (int k = 0; k < q_; ++k) {
        const Constraint& c = active_[k];
        (c.row ? res.y : res.z)[c.index] += c.sign * u_[k];
      }
      return res;
    };

    // Equalities first (thesis-independent: the goal rows of a problem may be equalities).
    for (int i = 0; i < m; ++i) {
      if (!(qp_.c_l[i] > -kBoundInfinity && qp_.c_u[i] < kBoundInfinity && qp_.c_u[i] - qp_.c_l[i] <= 0.0))
        continue;
      Constraint c{true, i, 1.0, true};
      if (Ct_.col(i).dot(x_) - qp_.c_l[i] > 0.0) c.sign = -1.0;
      const Outcome o = add(c);
      if (o != Outcome::Added && o != Outcome::Redundant)
        return finish(o == Outcome::Limit ? DenseQpStatus::MaxIterations : DenseQpStatus::Infeasible);
    }

    Eigen::VectorXd cx(m);
    for (;;) {
      // The most violated constraint, by its violation relative to the row's norm.
      cx.noalias() = qp_.C * x_;
      double worst = -tol_;
      Constraint p;
      bool found = false;
      auto consider = [&](double slack, double norm, const Constraint& c) {
        if (slack < -tol_ * norm && slack / norm < worst) {
          worst = slack / norm;
          p = c;
          found = true;
        }
      };
      for (int i = 0; i < m; ++i) {
        if (qp_.c_u[i] - qp_.c_l[i] <= 0.0) continue;  // equality (already active)
        if (!active_lo_[i] && qp_.c_l[i] > -kBoundInfinity)
          consider(cx[i] - qp_.c_l[i], row_norm_[i], {true, i, 1.0, false});
        if (!active_hi_[i] && qp_.c_u[i] < kBoundInfinity)
          consider(qp_.c_u[i] - cx[i], row_norm_[i], {true, i, -1.0, false});
      }
      for (int j = 0; j < n_; ++j) {
        if (!active_lo_[m + j] && qp_.x_l[j] > -kBoundInfinity)
          consider(x_[j] - qp_.x_l[j], 1.0, {false, j, 1.0, false});
        if (!active_hi_[m + j] && qp_.x_u[j] < kBoundInfinity)
          consider(qp_.x_u[j] - x_[j], 1.0, {false, j, -1.0, false});
      }
      if (!found) return finish(DenseQpStatus::Optimal);
      const Outcome o = add(p);
      if (o == Outcome::Infeasible) return finish(DenseQpStatus::Infeasible);
      if (o == Outcome::Limit) return finish(DenseQpStatus::MaxIterations);
    }
  }

 private:
  enum class Outcome { Added, Redundant, Infeasible, Limit };

  double bound(const Constraint& c) const {
    if (c.row) return c.sign > 0 ? qp_.c_l[c.index] : -qp_.c_u[c.index];
    return c.sign > 0 ? qp_.x_l[c.index] : -qp_.x_u[c.index];
  }
  double dotNormal(const Constraint& c, const Eigen::VectorXd& v) const {
    return c.sign * (c.row ? Ct_.col(c.index).dot(v) : v[c.index]);
  }
  double slack(const Constraint& c) const { return dotNormal(c, x_) - bound(c); }
  void markActive(const Constraint& c, char on) {
    const int k = c.row ? c.index : static_cast<int>(qp_.C.rows()) + c.index;
    (c.sign > 0 || c.equality ? active_lo_ : active_hi_)[k] = on;
  }

  // Steps towards satisfying p (Goldfarb–Idnani step 2): primal along z = J₂J₂ᵀn within the
  // null space of the active normals, dual along r = R⁻¹J₁ᵀn; a partial step drops the active
  // constraint whose multiplier reaches 0 first.
  Outcome add(const Constraint& p) {
    double up = 0.0;  // p's multiplier
    for (;;) {
      if (++iterations_ > max_iterations_) return Outcome::Limit;
      const double sp = slack(p);
      if (p.row)
        d_.noalias() = J_.transpose() * Ct_.col(p.index);
      else
        d_ = J_.row(p.index).transpose();
      d_ *= p.sign;
      const int free = n_ - q_;
      z_.noalias() = J_.rightCols(free) * d_.tail(free);
      r_ = R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solve(d_.head(q_));
      double t1 = kInf;
      int k = -1;
      for (int j = 0; j < q_; ++j)
        if (!active_[j].equality && r_[j] > 1e-14 && u_[j] / r_[j] < t1) {
          t1 = u_[j] / r_[j];
          k = j;
        }
      const double zn = d_.tail(free).squaredNorm();  // = nᵀz
      const bool dependent = !(zn > 1e-20 * std::max(1.0, d_.squaredNorm()));
      const double t2 = dependent ? kInf : -sp / zn;
      if (dependent && k < 0) return sp >= -tol_ ? Outcome::Redundant : Outcome::Infeasible;
      const double t = std::min(t1, t2);
      // NaN data (or no step at all) must not reach drop(−1).
      if (!(t < kInf) || (k < 0 && !(t2 <= t1))) return Outcome::Infeasible;
      if (!dependent) x_ += t * z_;
      u_.head(q_) -= t * r_;
      up += t;
      if (!dependent && t2 <= t1) {
        reflectTail();
        R_.col(q_).head(q_ + 1) = d_.head(q_ + 1);
        active_.push_back(p);
        u_[q_] = up;
        ++q_;
        markActive(p, 1);
        return Outcome::Added;
      }
      drop(k);
    }
  }

  // J = U⁻¹ for the Cholesky factor U = Lᵀ (stored as `llt`'s upper triangle), column by column
  // with the triangle's zeros left out: n³/6 flops, a third of a triangular solve with the
  // identity as a dense right-hand side.
  void invertUpper(const Eigen::MatrixXd& llt) {
    J_.setZero(n_, n_);
    for (int j = 0; j < n_; ++j) {
      auto x = J_.col(j);
      x[j] = 1.0;
      for (int k = j; k >= 0; --k) {
        x[k] /= llt(k, k);
        x.head(k).noalias() -= x[k] * llt.col(k).head(k);
      }
    }
  }

  // Makes d's entries beyond q zero but for the first, d[q] = ±|d_tail|, with one Householder
  // reflection P = I − τ v vᵀ of J's columns q..n−1 (J ← J P, orthogonal): the add step's O(n²)
  // work as two matrix–vector products instead of n − q − 1 Givens rotations of two columns each.
  void reflectTail() {
    const int free = n_ - q_;
    if (free <= 1) return;
    auto tail = d_.tail(free);
    const double norm = tail.norm();
    if (norm == 0.0) return;
    const double beta = tail[0] > 0.0 ? -norm : norm;  // the sign that avoids cancellation in v₀
    v_ = tail;
    v_[0] -= beta;
    const double tau = 2.0 / v_.squaredNorm();
    auto cols = J_.rightCols(free);
    w_.noalias() = cols * v_;
    cols.noalias() -= (tau * w_) * v_.transpose();
    if (beta < 0.0) cols.col(0) *= -1.0;  // R's diagonal stays positive, as with rotations
    tail.setZero();
    tail[0] = std::abs(beta);
  }

  // Givens rotation G with G·[a; b] = [h; 0] (a, b entries of R: far from overflow in a²), applied
  // to J's columns i, j.
  void rotateColumns(int i, int j, double a, double b) {
    if (b == 0.0) return;
    const double h = std::sqrt(a * a + b * b), c = a / h, s = b / h;
    for (int r = 0; r < n_; ++r) {
      const double ji = J_(r, i), jj = J_(r, j);
      J_(r, i) = c * ji + s * jj;
      J_(r, j) = -s * ji + c * jj;
    }
  }

  // Removes the k-th active constraint; R's Hessenberg part is made triangular again.
  void drop(int k) {
    markActive(active_[k], 0);
    active_.erase(active_.begin() + k);
    for (int j = k; j + 1 < q_; ++j) {
      u_[j] = u_[j + 1];
      R_.col(j).head(q_) = R_.col(j + 1).head(q_);
    }
    R_.col(q_ - 1).setZero();
    u_[q_ - 1] = 0.0;
    --q_;
    for (int j = k; j < q_; ++j) {
      const double a = R_(j, j), b = R_(j + 1, j);
      if (b == 0.0) continue;
      const double h = std::sqrt(a * a + b * b), c = a / h, s = b / h;
      for (int col = j; col < q_; ++col) {
        const double rj = R_(j, col), rj1 = R_(j + 1, col);
        R_(j, col) = c * rj + s * rj1;
        R_(j + 1, col) = -s * rj + c * rj1;
      }
      R_(j + 1, j) = 0.0;
      rotateColumns(j, j + 1, a, b);
    }
  }

  const DenseQp& qp_;
  double tol_;
  int n_;
  int q_ = 0;
  int iterations_ = 0, max_iterations_ = 0;
  Eigen::MatrixXd Ct_, J_, R_;
  Eigen::VectorXd x_, u_, d_, z_, r_, v_, w_;
  std::vector<double> row_norm_;
  std::vector<Constraint> active_;
  std::vector<char> active_lo_, active_hi_;
};

}  // namespace

namespace {

using Factor = Eigen::LLT<Eigen::MatrixXd, Eigen::Upper>;

// The rows held as equalities: every equality, and the guessed rows on their guessed side (+1: at
// c_l, multiplier ≥ 0; −1: at c_u, ≤ 0; 0: an equality).
struct HeldRows {
  std::vector<int> rows;
  std::vector<double> side;
};

HeldRows guessedRows(const DenseQp& qp) {
  HeldRows h;
  for (int i = 0; i < static_cast<int>(qp.C.rows()); ++i) {
    const bool lo = qp.c_l[i] > -kBoundInfinity, hi = qp.c_u[i] < kBoundInfinity;
    if (lo && hi && qp.c_u[i] - qp.c_l[i] <= 0.0) {
      h.rows.push_back(i), h.side.push_back(0.0);
    } else if ((qp.row_guess[i] < 0 && lo) || (qp.row_guess[i] > 0 && hi)) {
      h.rows.push_back(i), h.side.push_back(qp.row_guess[i] < 0 ? 1.0 : -1.0);
    }
  }
  return h;
}

// min ½xᵀHx + gᵀx with the held rows as equalities, by the range-space method: with H = LLᵀ,
// V = L⁻¹Aᵀ and w = L⁻¹g the multipliers solve (VᵀV) λ = b + Vᵀw and x = L⁻ᵀ(Vλ − w) (Nocedal &
// Wright 16.2): a few triangular solves instead of one dual step per active row. `w` is L⁻¹g (the
// same for every correction of a guess). false: the held rows are dependent (VᵀV singular).
bool solveHeld(const DenseQp& qp, const Factor& llt, const Eigen::VectorXd& w, const HeldRows& h, Eigen::VectorXd& x,
               Eigen::VectorXd& lambda) {
  const int n = static_cast<int>(qp.g.size()), q = static_cast<int>(h.rows.size());
  Eigen::MatrixXd V(n, q);
  Eigen::VectorXd b(q);
  for (int k = 0; k < q; ++k) {
    V.col(k) = qp.C.row(h.rows[k]).transpose();
    b[k] = h.side[k] < 0.0 ? qp.c_u[h.rows[k]] : qp.c_l[h.rows[k]];
  }
  llt.matrixL().solveInPlace(V);
  const Eigen::LLT<Eigen::MatrixXd> normal(V.transpose() * V);
  if (normal.info() != Eigen::Success || !(normal.rcond() > 1e-12)) return false;
  lambda = normal.solve(b + V.transpose() * w);
  x = V * lambda - w;
  llt.matrixU().solveInPlace(x);
  return x.allFinite() && lambda.allFinite();
}

// Solves with the guessed active rows (DenseQp::row_guess) and corrects the guess a few times, a
// primal-dual active-set step each (Hintermüller, Ito & Kunisch 2002): a held row whose
// multiplier has the wrong sign is released, the most violated other row is held. true: x is the
// QP's solution (every row and bound met to the dual method's tolerance, every held inequality's
// multiplier of its side's sign: the KKT point of a strictly convex QP, unique). Bounds are not
// held here (DenseQp::bound_guess does that): a violated bound ends the attempt.
constexpr int kGuessRounds = 3;

bool solveGuessedActiveSet(const DenseQp& qp, const Factor& llt, double tol, DenseQpResult& out) {
  const int n = static_cast<int>(qp.g.size()), m = static_cast<int>(qp.C.rows());
  HeldRows h = guessedRows(qp);
  if (h.rows.empty()) return false;
  Eigen::VectorXd x, lambda;
  const Eigen::VectorXd norm = qp.C.rowwise().norm().cwiseMax(1.0);
  const Eigen::VectorXd w = llt.matrixL().solve(qp.g);
  for (int round = 0; round < kGuessRounds; ++round) {
    if (static_cast<int>(h.rows.size()) > n || !solveHeld(qp, llt, w, h, x, lambda)) return false;
    for (int j = 0; j < n; ++j)
      if (x[j] - qp.x_l[j] < -tol || qp.x_u[j] - x[j] < -tol) return false;
    const double dual_tol = 1e-12 * std::max(1.0, lambda.lpNorm<Eigen::Infinity>());
    HeldRows kept;
    for (size_t k = 0; k < h.rows.size(); ++k)
      if (!(h.side[k] * lambda[k] < -dual_tol)) kept.rows.push_back(h.rows[k]), kept.side.push_back(h.side[k]);
    const Eigen::VectorXd cx = qp.C * x;
    int worst = -1;
    double worst_side = 0.0, worst_slack = -tol;
    for (int i = 0; i < m; ++i) {
      const double lo = (cx[i] - qp.c_l[i]) / norm[i], hi = (qp.c_u[i] - cx[i]) / norm[i];
      if (lo < worst_slack) worst = i, worst_side = 1.0, worst_slack = lo;
      if (hi < worst_slack) worst = i, worst_side = -1.0, worst_slack = hi;
    }
    if (worst < 0 && kept.rows.size() == h.rows.size()) {
      out.y.setZero(m);
      for (size_t k = 0; k < h.rows.size(); ++k) out.y[h.rows[k]] = h.side[k] * lambda[k] < 0.0 ? 0.0 : lambda[k];
      out.status = DenseQpStatus::Optimal;
      out.x = std::move(x);
      out.z.setZero(n);
      out.iterations = round;
      return true;
    }
    if (worst >= 0 && std::find(kept.rows.begin(), kept.rows.end(), worst) == kept.rows.end())
      kept.rows.push_back(worst), kept.side.push_back(worst_side);
    h = std::move(kept);
    if (h.rows.empty()) return false;
  }
  return false;
}

DenseQpResult solveFull(const DenseQp& qp, double tol, int max_iterations) {
  const Factor llt(qp.H);
  DenseQpResult r;
  if (llt.info() == Eigen::Success && static_cast<int>(qp.row_guess.size()) == qp.C.rows() &&
      solveGuessedActiveSet(qp, llt, tol, r))
    return r;
  GoldfarbIdnani solver(qp, tol);
  return solver.solve(llt, max_iterations);
}

// The QP with the variables of `held` (−1 / +1: at their lower / upper bound) fixed there: the
// others' QP, its right-hand sides moved by the held part of the step. `free` lists the others.
DenseQp heldAtBounds(const DenseQp& qp, const std::vector<signed char>& held, const std::vector<int>& free,
                     Eigen::VectorXd& d) {
  const int n = static_cast<int>(qp.g.size()), nf = static_cast<int>(free.size());
  d.setZero(n);
  for (int j = 0; j < n; ++j)
    if (held[j]) d[j] = held[j] < 0 ? qp.x_l[j] : qp.x_u[j];
  const Eigen::VectorXd Hd = qp.H * d, Cd = qp.C * d;
  DenseQp r;
  r.H.resize(nf, nf);
  r.g.resize(nf);
  r.C.resize(qp.C.rows(), nf);
  r.x_l.resize(nf);
  r.x_u.resize(nf);
  for (int a = 0; a < nf; ++a) {
    const int i = free[a];
    for (int b = 0; b < nf; ++b) r.H(b, a) = qp.H(free[b], i);
    r.g[a] = qp.g[i] + Hd[i];
    r.C.col(a) = qp.C.col(i);
    r.x_l[a] = qp.x_l[i];
    r.x_u[a] = qp.x_u[i];
  }
  r.c_l = qp.c_l - Cd;
  r.c_u = qp.c_u - Cd;
  r.row_guess = qp.row_guess;
  // Infinite sides stay infinite (|bound| ≥ kBoundInfinity) whatever the shift.
  for (int i = 0; i < r.c_l.size(); ++i) {
    if (qp.c_l[i] <= -kBoundInfinity) r.c_l[i] = qp.c_l[i];
    if (qp.c_u[i] >= kBoundInfinity) r.c_u[i] = qp.c_u[i];
  }
  return r;
}

// Solves with the guessed bounds held (DenseQp::bound_guess). false: no guess left, or the smaller
// QP was not solved (the caller solves the whole QP).
bool solveWithHeldBounds(const DenseQp& qp, double tol, int max_iterations, DenseQpResult& out) {
  const int n = static_cast<int>(qp.g.size());
  std::vector<signed char> held(n, 0);
  for (int j = 0; j < n; ++j) {
    const double b = qp.bound_guess[j] < 0 ? qp.x_l[j] : qp.x_u[j];
    if (qp.bound_guess[j] != 0 && std::abs(b) < kBoundInfinity && qp.x_l[j] < qp.x_u[j]) held[j] = qp.bound_guess[j];
  }
  for (int attempt = 0; attempt < 3; ++attempt) {
    std::vector<int> free;
    for (int j = 0; j < n; ++j)
      if (!held[j]) free.push_back(j);
    if (static_cast<int>(free.size()) == n) return false;
    Eigen::VectorXd d;
    const DenseQp reduced = heldAtBounds(qp, held, free, d);
    const DenseQpResult r = solveFull(reduced, tol, max_iterations);
    if (r.status != DenseQpStatus::Optimal) return false;
    for (size_t a = 0; a < free.size(); ++a) d[free[a]] = r.x[a];
    // The held bounds' multipliers: z = H d + g − Cᵀy over their entries (the others' are r.z).
    const Eigen::VectorXd z = qp.H * d + qp.g - qp.C.transpose() * r.y;
    const double scale = 1e-9 * std::max({1.0, qp.g.lpNorm<Eigen::Infinity>(), z.lpNorm<Eigen::Infinity>()});
    bool released = false;
    for (int j = 0; j < n; ++j)
      if (held[j] && held[j] * z[j] > scale) {  // lower bound: z ≥ 0; upper: z ≤ 0
        held[j] = 0;
        released = true;
      }
    if (released) continue;
    out.status = DenseQpStatus::Optimal;
    out.x = d;
    out.y = r.y;
    out.z.setZero(n);
    for (size_t a = 0; a < free.size(); ++a) out.z[free[a]] = r.z[a];
    for (int j = 0; j < n; ++j)
      if (held[j]) out.z[j] = held[j] < 0 ? std::max(0.0, z[j]) : std::min(0.0, z[j]);
    out.iterations = r.iterations;
    return true;
  }
  return false;
}

}  // namespace

DenseQpResult solveDenseQp(const DenseQp& qp, double feasibility_tolerance, int max_iterations) {
  DenseQpResult r;
  if (static_cast<int>(qp.bound_guess.size()) == qp.g.size() &&
      solveWithHeldBounds(qp, feasibility_tolerance, max_iterations, r))
    return r;
  return solveFull(qp, feasibility_tolerance, max_iterations);
}

}  // namespace vleader
