#include "vleader/planner/follower_problem.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "smooth_terms.hpp"
#include "vleader/planner/kinematics.hpp"
#include "vleader/planner/leader_problem.hpp"
#include "vleader/scene/distance_field.hpp"
#include "vleader/common/constants.hpp"

namespace vleader {

namespace {

constexpr int kFollowerVars = 3;     // [v_t, v_n, ω] per element (thesis 4.5: no α, fixed Δt)
constexpr double kSmoothMaxK = 8.0;  // sharpness of the smooth maximum (thesis 4.4; the leader's is 3)
constexpr double kMinNorm = 1e-9;    // robots closer than this: no direction for the gradient [m]

// Element variable of each follower variable (column 5j + kElementVar[q] -> 3j + q).
constexpr int kElementVar[kFollowerVars] = {kVt, kVn, kOmega};

// Row counts, in the order of the constraint vector.
constexpr double kFarRow = 1e6;  // [m] the value of a volume row whose axis is unbounded

struct Layout {
  int N = 0, K = 0, robots = 0;
  int obstacle = 0, separation = 0, deviation = 0, accel = 0, volume = 0;  // first row of each block
  int volume_rows = 0;  // 6 per element with a bounded flight volume, else 0
  int rows = 0;
};

bool boundedVolume(const FlightVolume& v) { return !(v.min.array().isInf().all() && v.max.array().isInf().all()); }

Layout layoutOf(const FollowerProblemSetup& s) {
  Layout l;
  l.N = s.horizon;
  l.K = s.samples_per_element;
  l.robots = static_cast<int>(s.others.size());
  l.obstacle = 0;
  l.separation = l.N * l.K;
  l.deviation = l.separation + l.robots * l.N;
  l.accel = l.deviation + l.N;
  l.volume = l.accel + 6 * l.N;
  l.volume_rows = boundedVolume(s.flight_volume) ? 6 * l.N : 0;
  l.rows = l.volume + l.volume_rows;
  return l;
}

std::vector<ControlElement> toElements(const FollowerProblemSetup& s, const Eigen::VectorXd& x) {
  std::vector<ControlElement> e(s.horizon);
  for (int j = 0; j < s.horizon; ++j) {
    e[j].alpha = 0.0;
    e[j].vt = x[kFollowerVars * j + 0];
    e[j].vn = x[kFollowerVars * j + 1];
    e[j].omega = x[kFollowerVars * j + 2];
    e[j].dt = s.dt;
  }
  return e;
}

// One evaluation; objective, constraints and derivatives share the sampled trajectory and the
// distance queries (nlp.hpp). Values are written in the order of the constructor's structure:
// obstacle rows, separation rows, deviation rows, acceleration rows, volume rows.
class FollowerEvaluation {
 public:
  FollowerEvaluation(const FollowerProblemSetup& setup, const Eigen::VectorXd& x, bool deriv, NlpEvaluation& out)
      : setup_(setup), L_(layoutOf(setup)), x_(x), deriv_(deriv), out_(out), elements_(toElements(setup, x)) {
    const int n = kFollowerVars * L_.N;
    SamplingOptions so;
    so.samples_per_element = L_.K;
    so.include_start = false;  // the start pose does not depend on x
    so.jacobian = deriv;
    so.migrations = false;  // followers do not migrate (thesis 4.5)
    traj_ = sampleTrajectory(setup.start, elements_, MigrationModel{}, so);
    out.g.setZero(L_.rows);
    if (deriv) {
      out.grad.setZero(n);
      // Structure size: per element j the position rows use 3(j+1) columns.
      int nnz = 0;
      for (int j = 0; j < L_.N; ++j)
        nnz += (L_.K + L_.robots + 1 + (L_.volume_rows > 0 ? 6 : 0)) * kFollowerVars * (j + 1) + 6 * (j > 0 ? 2 : 1);
      out.jac_values.setZero(nnz);
    }
    Jpos_.resize(3, n);
    drow_.resize(n);
    lse_grad_ = Eigen::VectorXd::Zero(deriv ? n : 0);
  }

  void run(FollowerTerms* terms) {
    const auto& W = setup_.settings.weights;
    if (!finiteTrajectory()) return;
    obstacleRows();
    separationRows();
    const double obstacle_term = smooth_max_.value();
    if (deriv_) out_.grad += smooth_max_.gradientScale(W.obstacle) * lse_grad_;
    const double formation = deviationRows();
    accelerationRows();
    if (L_.volume_rows > 0) volumeRows();
    double curvature = 0.0, control = 0.0;
    controlTerms(curvature, control);
    assert(!deriv_ || jv_ == out_.jac_values.size());
    out_.f = W.obstacle * obstacle_term + W.formation * formation + W.curvature * curvature + W.control * control;
    if (terms) {
      terms->obstacle = obstacle_term;
      terms->formation = formation;
      terms->curvature = curvature;
      terms->control = control;
      terms->total = out_.f;
    }
  }

 private:
  // A point whose trajectory is not finite (a solver's NaN step, or one that overflows) is not
  // queried (distance queries refuse a non-finite centre): every value is NaN, which each solver
  // backend takes as a failed evaluation (nlp.hpp), so the step fails cleanly and the follower
  // flies its safest plan.
  bool finiteTrajectory() {
    bool finite = x_.allFinite();
    for (const auto& p : traj_.poses) finite = finite && p.position.allFinite() && std::isfinite(p.yaw);
    if (finite) return true;
    out_.f = std::numeric_limits<double>::quiet_NaN();
    out_.g.setConstant(std::numeric_limits<double>::quiet_NaN());
    if (deriv_) {
      out_.grad.setConstant(std::numeric_limits<double>::quiet_NaN());
      out_.jac_values.setConstant(std::numeric_limits<double>::quiet_NaN());
    }
    return false;
  }

  // d position_s / d x in follower columns (only the leading 3(j+1) columns are non-zero).
  void positionJacobian(int s, int cols) {
    for (int c = 0; c < cols; ++c)
      Jpos_.col(c) =
          traj_.jacobian.block<3, 1>(4 * s, kElementVars * (c / kFollowerVars) + kElementVar[c % kFollowerVars]);
  }
  // Element-end samples: P_k at t = Δt·k, k = 1..N (sample index kK − 1).
  int endSample(int j) const { return j * L_.K + L_.K - 1; }

  // The smooth maximum of the penalties, as the leader's (thesis 4.4; smooth_terms.hpp), with the
  // other robots counted as obstacles (thesis 4.5).
  void addPenalty(double clearance, const Eigen::RowVectorXd* dclear, int cols) {
    double dp = 0.0;
    const double p = obstaclePenalty(clearance, setup_.settings.detection_distance, setup_.safety_distance, &dp);
    const double f = smooth_max_.add(p, dp);  // e^{k p} dp/dc; 0 when p ≤ 0 or dp = 0
    if (deriv_ && dclear && f != 0.0) lse_grad_.head(cols) += f * dclear->head(cols).transpose();
  }

  // Obstacle clearance rows, one per sample (thesis 4.5: as the leader's), and their penalties.
  void obstacleRows() {
    for (int s = 0; s < L_.N * L_.K; ++s) {
      const int j = traj_.element[s], cols = kFollowerVars * (j + 1);
      const Eigen::Vector3d& P = traj_.poses[s].position;
      DistanceResult dr;
      dr.distance = INFINITY;
      if (setup_.field) dr = setup_.field->query(P, setup_.robot_radius);
      const double clearance = std::min(dr.distance, 1e6);  // +inf when there is no obstacle
      out_.g[L_.obstacle + s] = clearance - setup_.safety_distance;
      const bool has = dr.obstacle >= 0;
      if (deriv_) {
        drow_.head(cols).setZero();
        if (has) {
          positionJacobian(s, cols);
          drow_.head(cols) = dr.gradient.transpose() * Jpos_.leftCols(cols);
        }
        for (int c = 0; c < cols; ++c) out_.jac_values[jv_++] = drow_[c];
      }
      addPenalty(clearance, has ? &drow_ : nullptr, cols);
    }
  }

  // Separation from the other robots' predicted positions; their penalty points.
  void separationRows() {
    const int N = L_.N;
    const double min_sep2 = setup_.min_separation * setup_.min_separation;
    for (int i = 0; i < L_.robots; ++i) {
      for (int j = 0; j < N; ++j) {
        const int s = endSample(j), cols = kFollowerVars * (j + 1);
        const Eigen::Vector3d d = traj_.poses[s].position - setup_.others[i][j];
        const double d2 = d.squaredNorm(), dist = std::sqrt(d2);
        out_.g[L_.separation + i * N + j] = d2 - min_sep2;
        if (deriv_) {
          positionJacobian(s, cols);
          drow_.head(cols) = 2.0 * d.transpose() * Jpos_.leftCols(cols);
          for (int c = 0; c < cols; ++c) out_.jac_values[jv_++] = drow_[c];
        }
        // Robot-robot clearance between the two spheres' surfaces (thesis 4.5).
        const double clearance = dist - 2.0 * setup_.robot_radius;
        if (deriv_ && dist > kMinNorm) {
          drow_.head(cols) *= 0.5 / dist;  // d|d|/dx = dᵀ/|d| · J
          addPenalty(clearance, &drow_, cols);
        } else {
          addPenalty(clearance, nullptr, cols);
        }
      }
    }
  }

  // Deviation from the desired positions: constraint and formation term (thesis 4.5); returns
  // the term.
  double deviationRows() {
    const double max_dev2 = setup_.settings.max_deviation * setup_.settings.max_deviation;
    double formation = 0.0;
    for (int j = 0; j < L_.N; ++j) {
      const int s = endSample(j), cols = kFollowerVars * (j + 1);
      const Eigen::Vector3d e = traj_.poses[s].position - setup_.desired[j];
      const double e2 = e.squaredNorm();
      formation += e2;
      out_.g[L_.deviation + j] = max_dev2 - e2;
      if (deriv_) {
        positionJacobian(s, cols);
        drow_.head(cols) = 2.0 * e.transpose() * Jpos_.leftCols(cols);
        for (int c = 0; c < cols; ++c) out_.jac_values[jv_++] = -drow_[c];
        out_.grad.head(cols) += setup_.settings.weights.formation * drow_.head(cols).transpose();
      }
    }
    return formation;
  }

  // The flight volume (flight_volume.hpp), as the leader's volume rows: per element end and axis
  // P_a − (min_a + radius) ≥ 0 and (max_a − radius) − P_a ≥ 0; z is linear within an element (v_n
  // constant), so the ends hold it throughout. A bound the follower is already past (the state now)
  // is moved to where it is: no worse than now. Unbounded axes are rows far from active.
  void volumeRows() {
    const FlightVolume& v = setup_.flight_volume;
    const Eigen::Vector3d& now = setup_.start.position;
    for (int j = 0; j < L_.N; ++j) {
      const int s = endSample(j), cols = kFollowerVars * (j + 1);
      if (deriv_) positionJacobian(s, cols);
      for (int a = 0; a < 3; ++a) {
        const double lo = std::min(v.min[a] + setup_.robot_radius, now[a]);
        const double hi = std::max(v.max[a] - setup_.robot_radius, now[a]);
        const double P = traj_.poses[s].position[a];
        const int row = L_.volume + 6 * j + 2 * a;
        out_.g[row] = std::isfinite(lo) ? P - lo : kFarRow;
        out_.g[row + 1] = std::isfinite(hi) ? hi - P : kFarRow;
        if (!deriv_) continue;
        for (int side = 0; side < 2; ++side) {
          const double sign = side == 0 ? (std::isfinite(lo) ? 1.0 : 0.0) : (std::isfinite(hi) ? -1.0 : 0.0);
          for (int c = 0; c < cols; ++c) out_.jac_values[jv_++] = sign * Jpos_(a, c);
        }
      }
    }
  }

  // Acceleration limits between consecutive elements (and from `current`), as the leader's
  // without the maneuver relaxation (smooth_terms.hpp): g = a Δt ∓ (u_j − u_{j−1}) ≥ 0.
  void accelerationRows() {
    const auto& Lim = setup_.limits;
    const double accel[kFollowerVars] = {Lim.accel_max, Lim.accel_max, Lim.omega_accel_max};
    const double cur0[kFollowerVars] = {setup_.current.vt, setup_.current.vn, setup_.current.omega};
    for (int j = 0; j < L_.N; ++j) {
      for (int q = 0; q < kFollowerVars; ++q) {
        const double prev = j == 0 ? cur0[q] : x_[kFollowerVars * (j - 1) + q];
        const double delta = x_[kFollowerVars * j + q] - prev;
        for (int side = 0; side < 2; ++side) {
          const double sign = accelerationSign(side);
          out_.g[L_.accel + 6 * j + 2 * q + side] = accelerationRow(accel[q], setup_.dt, 0.0, 0.0, side, delta);
          if (deriv_) {
            if (j > 0) out_.jac_values[jv_++] = -sign;  // column 3(j−1)+q, then 3j+q
            out_.jac_values[jv_++] = sign;
          }
        }
      }
    }
  }

  // Curvature Σ|ω|Δt and the control difference from the offset-adapted leader controls.
  void controlTerms(double& curvature, double& control) {
    const auto& W = setup_.settings.weights;
    for (int j = 0; j < L_.N; ++j) {
      const ControlElement& e = elements_[j];
      const ControlElement& r = setup_.reference[j];
      double dabs = 0.0;
      curvature += smoothAbs(e.omega, kOmegaSmoothing, &dabs) * setup_.dt;
      const Eigen::Vector3d du(e.vt - r.vt, e.vn - r.vn, e.omega - r.omega);
      control += du.squaredNorm();
      if (deriv_) {
        auto g = out_.grad.segment<kFollowerVars>(kFollowerVars * j);
        g += 2.0 * W.control * du;
        g[2] += W.curvature * dabs * setup_.dt;
      }
    }
  }

  const FollowerProblemSetup& setup_;
  const Layout L_;
  const Eigen::VectorXd& x_;
  const bool deriv_;
  NlpEvaluation& out_;
  const std::vector<ControlElement> elements_;
  SampledTrajectory traj_;
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jpos_;
  Eigen::RowVectorXd drow_;
  Eigen::VectorXd lse_grad_;  // Σ e^{k p_i} dp_i/dx
  SmoothMax smooth_max_{kSmoothMaxK};
  Eigen::Index jv_ = 0;
};

void evaluateFollower(const FollowerProblemSetup& setup, const Eigen::VectorXd& x, bool deriv,
                      NlpEvaluation& out, FollowerTerms* terms) {
  FollowerEvaluation(setup, x, deriv, out).run(terms);
}

}  // namespace

FollowerProblem::FollowerProblem(FollowerProblemSetup setup) : setup_(std::move(setup)) {
  const int N = setup_.horizon;
  if (N < 1) throw std::invalid_argument("FollowerProblem: horizon < 1");
  if (setup_.samples_per_element < 1) throw std::invalid_argument("FollowerProblem: samples_per_element < 1");
  if (!(setup_.dt > 0.0)) throw std::invalid_argument("FollowerProblem: dt <= 0");
  if (static_cast<int>(setup_.desired.size()) != N)
    throw std::invalid_argument("FollowerProblem: desired positions != horizon");
  if (static_cast<int>(setup_.reference.size()) != N)
    throw std::invalid_argument("FollowerProblem: reference controls != horizon");
  for (const auto& o : setup_.others)
    if (static_cast<int>(o.size()) != N)
      throw std::invalid_argument("FollowerProblem: other robot's predictions != horizon");

  // Position-based rows of element j depend on the controls of elements 0..j only.
  const Layout L = layoutOf(setup_);
  auto addRow = [&](int row, int j) {
    for (int c = 0; c < kFollowerVars * (j + 1); ++c) structure_.emplace_back(row, c);
  };
  for (int s = 0; s < N * L.K; ++s) addRow(L.obstacle + s, s / L.K);
  for (int i = 0; i < L.robots; ++i)
    for (int j = 0; j < N; ++j) addRow(L.separation + i * N + j, j);
  for (int j = 0; j < N; ++j) addRow(L.deviation + j, j);
  // Acceleration rows: the channel's own column in elements j−1 and j.
  for (int j = 0; j < N; ++j)
    for (int q = 0; q < kFollowerVars; ++q)
      for (int side = 0; side < 2; ++side) {
        const int row = L.accel + 6 * j + 2 * q + side;
        if (j > 0) structure_.emplace_back(row, kFollowerVars * (j - 1) + q);
        structure_.emplace_back(row, kFollowerVars * j + q);
      }
  for (int r = 0; r < L.volume_rows; ++r) addRow(L.volume + r, r / 6);
}

int FollowerProblem::numVariables() const { return kFollowerVars * setup_.horizon; }

int FollowerProblem::numConstraints() const { return layoutOf(setup_).rows; }

void FollowerProblem::bounds(Eigen::VectorXd& xl, Eigen::VectorXd& xu, Eigen::VectorXd& gl,
                             Eigen::VectorXd& gu) const {
  const int N = setup_.horizon;
  const auto& Lim = setup_.limits;
  xl.resize(kFollowerVars * N);
  xu.resize(kFollowerVars * N);
  // The leader's limits, not its plan's speeds: a follower behind its place may fly faster.
  for (int j = 0; j < N; ++j) {
    xl.segment<kFollowerVars>(kFollowerVars * j) << Lim.vt_min, -Lim.vn_max, -Lim.omega_max;
    xu.segment<kFollowerVars>(kFollowerVars * j) << Lim.vt_max, Lim.vn_max, Lim.omega_max;
  }
  gl.setZero(numConstraints());  // every row is written as g ≥ 0
  gu.setConstant(numConstraints(), kNoBound);
}

const std::vector<std::pair<int, int>>& FollowerProblem::jacobianStructure() const { return structure_; }

void FollowerProblem::evaluate(const Eigen::VectorXd& x, bool derivatives, NlpEvaluation& out) const {
  evaluateFollower(setup_, x, derivatives, out, nullptr);
}

FollowerTerms FollowerProblem::terms(const Eigen::VectorXd& x) const {
  FollowerTerms t;
  NlpEvaluation e;
  evaluateFollower(setup_, x, false, e, &t);
  return t;
}

double FollowerProblem::clearanceMargin(const Eigen::VectorXd& x) const {
  NlpEvaluation e;
  evaluateFollower(setup_, x, false, e, nullptr);
  const Layout L = layoutOf(setup_);
  return e.g.segment(L.obstacle, L.separation - L.obstacle).minCoeff();
}

std::vector<ControlElement> FollowerProblem::elements(const Eigen::VectorXd& x) const {
  return toElements(setup_, x);
}

Eigen::VectorXd FollowerProblem::pack(const std::vector<ControlElement>& elements) const {
  if (static_cast<int>(elements.size()) != setup_.horizon)
    throw std::invalid_argument("FollowerProblem::pack: elements != horizon");
  Eigen::VectorXd x(kFollowerVars * setup_.horizon);
  for (int j = 0; j < setup_.horizon; ++j)
    x.segment<kFollowerVars>(kFollowerVars * j) << elements[j].vt, elements[j].vn, elements[j].omega;
  return x;
}

std::vector<ControlElement> brakingPlan(const ControlElement& current, const MotionLimits& lim, int n,
                                        double dt) {
  auto toward0 = [](double v, double step) {
    return v > 0 ? std::max(0.0, v - step) : std::min(0.0, v + step);
  };
  std::vector<ControlElement> p(n);
  ControlElement c = current;
  for (auto& e : p) {
    c.vt = toward0(c.vt, lim.accel_max * dt);
    c.vn = toward0(c.vn, lim.accel_max * dt);
    c.omega = toward0(c.omega, lim.omega_accel_max * dt);
    e = ControlElement{0.0, c.vt, c.vn, c.omega, dt};
  }
  return p;
}

std::vector<ControlElement> safestPlan(const FollowerProblem& fp,
                                       const std::vector<std::vector<ControlElement>>& plans) {
  size_t best = 0;
  double best_clear = -1e300, best_viol = 1e300;
  for (size_t k = 0; k < plans.size(); ++k) {
    const Eigen::VectorXd x = fp.pack(plans[k]);
    const double clear = std::min(fp.clearanceMargin(x), 0.0), viol = maxViolation(fp, x);
    if (clear > best_clear + 1e-9 || (clear > best_clear - 1e-9 && viol < best_viol)) {
      best = k;
      best_clear = clear;
      best_viol = viol;
    }
  }
  return plans[best];
}

}  // namespace vleader
