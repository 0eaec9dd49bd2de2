#include "vleader/planner/leader_problem.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "vleader/planner/rotation_penalty.hpp"
#include "vleader/scene/distance_field.hpp"

namespace vleader {

namespace {

constexpr double kManeuverEps = 0.05;   // [rad] α below this is "no maneuver" (issue 3: 0.05 rad)
constexpr double kSmoothMaxK = 3.0;     // sharpness of the smooth maximum of obstacle penalties
constexpr double kSampleMargin = 0.03;  // [m] between samples a path may pass closer than at them
constexpr double kSoftMinK = 40.0;      // soft-min of distances: conservative by at most ln(K+1)/40 m
constexpr double kPenaltyCap = 4.0;     // u = (D−c)/(D−s) capped: deep inside, the constraint rules
constexpr double kAbsEps =
    0.1;  // smoothing of |ω| [rad/s]: quadratic below ~0.1 rad/s, so ω = 0 is no stiff kink
constexpr double kSpeedEps = 1e-3;  // smoothing of the speed norm [m/s]

double smoothAbs(double v, double eps, double* d) {
  const double r = std::sqrt(v * v + eps * eps);
  if (d) *d = v / r;
  return r - eps;
}

Eigen::Matrix2d rot2(double a) {
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r;
}
Eigen::Matrix2d drot2(double a) {
  Eigen::Matrix2d r;
  r << -std::sin(a), -std::cos(a), std::cos(a), -std::sin(a);
  return r;
}

// The elements a sample belongs to: sample s > 0 is the end of element (s−1)/K and, at element
// boundaries, the start of the next; sample 0 is the start of element 0.
std::vector<int> elementsOfSample(int s, int K, int E) {
  if (s == 0) return {0};
  const int j = (s - 1) / K;
  if ((s - 1) % K == K - 1 && j + 1 < E) return {j, j + 1};
  return {j};
}

}  // namespace

double obstaclePenalty(double c, double D, double s, double* d) {
  if (c >= D) {
    if (d) *d = 0.0;
    return 0.0;
  }
  double u = (D - c) / (D - s);
  if (u > kPenaltyCap) {
    if (d) *d = 0.0;
    return kPenaltyCap * kPenaltyCap * kPenaltyCap;
  }
  if (d) *d = -3.0 * u * u / (D - s);
  return u * u * u;
}

double LeaderProblem::maneuverIndicator(double a, double* d) {
  const double e2 = kManeuverEps * kManeuverEps, den = a * a + e2;
  if (d) *d = 2.0 * a * e2 / (den * den);
  return a * a / den;
}

double LeaderProblem::hoverTime(double v_before, double v_after) const {
  const double acc = setup_.limits.accel_max;
  return std::abs(v_before) / acc + setup_.settings.migration_time + std::abs(v_after) / acc;
}

LeaderProblem::LeaderProblem(LeaderProblemSetup setup, const std::vector<ControlElement>& reference,
                             double margin)
    : setup_(std::move(setup)) {
  if (!setup_.field) throw std::invalid_argument("LeaderProblem: no distance field");
  if (numElements() < 1) throw std::invalid_argument("LeaderProblem: no elements");
  const int E = numElements(), K = setup_.settings.samples_per_element;
  num_samples_ = E * K + 1;
  for (int s = 0; s < num_samples_; ++s)
    sample_cols_.push_back(kElementVars * ((s == 0 ? 0 : (s - 1) / K) + 1));

  // Candidate obstacles from the reference trajectory. Constraint rows: per (element, obstacle
  // within safety distance + `margin` of one of its samples). Penalty terms: the few nearest
  // obstacles within detection distance + margin of each sample (and of the followers' positions).
  // An AABB test first keeps this cheap on maps of hundreds of obstacles.
  const auto& obstacles = setup_.field->obstacles();
  const int n_obs = static_cast<int>(obstacles.size());
  candidates_.assign(num_samples_, {});
  penalized_.assign(num_samples_, {});
  follower_candidates_.assign(num_samples_, {});
  element_candidates_.assign(E, {});
  const double reach = setup_.settings.detection_distance + margin;
  const double creach = setup_.safety_distance + margin;
  const double freach = reach + setup_.formation.bounding_radius;
  constexpr size_t kPenaltyNearest = 4;
  std::vector<Pose> ref_poses;
  if (static_cast<int>(reference.size()) == E) {
    SamplingOptions so;
    so.samples_per_element = K;
    so.jacobian = false;
    ref_poses = sampleTrajectory(setup_.start, reference, setup_.formation.migration, so).poses;
  }
  std::vector<Aabb> boxes;
  boxes.reserve(n_obs);
  for (const auto& o : obstacles) boxes.push_back(vleader::bounds(o));
  std::vector<std::pair<double, int>> near;
  for (int s = 0; s < num_samples_; ++s) {
    const int j = s == 0 ? 0 : (s - 1) / K;
    near.clear();
    std::vector<std::pair<double, int>> fnear;
    for (int i = 0; i < n_obs; ++i) {
      double d = -1.0;
      if (!ref_poses.empty()) {
        const Eigen::Vector3d& p = ref_poses[s].position;
        const Eigen::Vector3d out = (boxes[i].min - p).cwiseMax(p - boxes[i].max).cwiseMax(0.0);
        if (out.norm() - setup_.robot_radius >= freach) continue;
        d = setup_.field->queryOne(i, p, setup_.robot_radius).distance;
      }
      if (d < reach) near.emplace_back(d, i);
      if (d < freach) fnear.emplace_back(d, i);
    }
    std::sort(near.begin(), near.end());
    std::sort(fnear.begin(), fnear.end());
    for (size_t k = 0; k < near.size(); ++k) {
      const bool constrained = near[k].first < creach;
      const bool penalized = k < kPenaltyNearest || ref_poses.empty();
      if (!constrained && !penalized) continue;
      candidates_[s].push_back(near[k].second);
      penalized_[s].push_back(penalized);
      if (constrained) {
        auto& ec = element_candidates_[j];
        if (std::find(ec.begin(), ec.end(), near[k].second) == ec.end()) ec.push_back(near[k].second);
      }
    }
    for (size_t k = 0; k < fnear.size() && (k < kPenaltyNearest + 2 || ref_poses.empty()); ++k)
      follower_candidates_[s].push_back(fnear[k].second);
  }
  // Element durations change during a solve, so an obstacle near element j's samples on the
  // reference may come near those of j ± 1: each element's rows cover its neighbours' obstacles
  // too (without this the leader slipped past the far side of a slalom pillar between rounds).
  if (!ref_poses.empty()) {
    std::vector<std::vector<int>> widened(E);
    for (int j = 0; j < E; ++j) {
      for (int dj = -1; dj <= 1; ++dj)
        if (j + dj >= 0 && j + dj < E)
          widened[j].insert(widened[j].end(), element_candidates_[j + dj].begin(),
                            element_candidates_[j + dj].end());
      std::sort(widened[j].begin(), widened[j].end());
      widened[j].erase(std::unique(widened[j].begin(), widened[j].end()), widened[j].end());
    }
    element_candidates_ = std::move(widened);
    for (int s = 0; s < num_samples_; ++s) {
      for (int jj : elementsOfSample(s, K, E))
        for (int oi : element_candidates_[jj])
          if (std::find(candidates_[s].begin(), candidates_[s].end(), oi) == candidates_[s].end()) {
            candidates_[s].push_back(oi);
            penalized_[s].push_back(false);
          }
    }
  }
  int row = 0;
  for (int j = 0; j < E; ++j) {
    std::sort(element_candidates_[j].begin(), element_candidates_[j].end());
    for (size_t k = 0; k < element_candidates_[j].size(); ++k, ++row)
      for (int c = 0; c < kElementVars * (j + 1); ++c) structure_.emplace_back(row, c);
  }
  num_obstacle_rows_ = row;
  // Goal: three rows, the end point's offset per axis (a squared norm would have a zero gradient
  // at the goal, where the initial trajectory ends: no constraint qualification there).
  const int goal_row = num_obstacle_rows_;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < kElementVars * E; ++c) structure_.emplace_back(goal_row + r, c);
  // Acceleration rows: 6 per element (v_t, v_n, ω; each two-sided), over elements j−1 and j.
  for (int j = 0; j < E; ++j) {
    const int first = kElementVars * std::max(0, j - 1), last = kElementVars * (j + 1);
    for (int r = 0; r < 6; ++r)
      for (int c = first; c < last; ++c) structure_.emplace_back(goal_row + 3 + 6 * j + r, c);
  }
}

int LeaderProblem::numConstraints() const { return num_obstacle_rows_ + 3 + 6 * numElements(); }

void LeaderProblem::bounds(Eigen::VectorXd& xl, Eigen::VectorXd& xu, Eigen::VectorXd& gl,
                           Eigen::VectorXd& gu) const {
  const int E = numElements();
  const auto& L = setup_.limits;
  const auto& S = setup_.settings;
  xl.resize(kElementVars * E);
  xu.resize(kElementVars * E);
  for (int j = 0; j < E; ++j) {
    const bool fixed = j < setup_.fixed_elements;
    const bool alpha_free =
        setup_.alpha_free.empty() || (j < static_cast<int>(setup_.alpha_free.size()) && setup_.alpha_free[j]);
    const double a0 = j < static_cast<int>(setup_.alpha_fixed.size()) ? setup_.alpha_fixed[j] : 0.0;
    xl.segment<5>(5 * j) << (alpha_free ? -M_PI : a0), L.vt_min, -L.vn_max, -L.omega_max,
        fixed ? S.dt : S.dt_min;
    xu.segment<5>(5 * j) << (alpha_free ? M_PI : a0), L.vt_max, L.vn_max, L.omega_max,
        fixed ? S.dt : S.dt_max;
  }
  const int m = numConstraints();
  gl.setZero(m);
  gu.setConstant(m, 2e19);  // Ipopt's +infinity
  // Per axis within tol/√3: the box lies inside the tolerance ball.
  const double h = setup_.goal_tolerance / std::sqrt(3.0);
  for (int r = 0; r < 3; ++r) {
    gl[num_obstacle_rows_ + r] = -h;
    gu[num_obstacle_rows_ + r] = h;
  }
}

LeaderTerms LeaderProblem::terms(const Eigen::VectorXd& x) const {
  LeaderTerms t;
  NlpEvaluation e;
  evaluateImpl(x, false, e, &t);
  return t;
}

void LeaderProblem::evaluate(const Eigen::VectorXd& x, bool derivatives, NlpEvaluation& out) const {
  evaluateImpl(x, derivatives, out, nullptr);
}

void LeaderProblem::evaluateImpl(const Eigen::VectorXd& x, bool deriv, NlpEvaluation& out,
                                 LeaderTerms* terms) const {
  const int E = numElements(), n = kElementVars * E;
  const auto elements = unpackElements(x);
  const auto& S = setup_.settings;
  const auto& W = S.weights;
  const auto& Lim = setup_.limits;

  SamplingOptions so;
  so.samples_per_element = S.samples_per_element;
  so.include_start = true;
  so.jacobian = deriv;
  const SampledTrajectory traj = sampleTrajectory(setup_.start, elements, setup_.formation.migration, so);
  const int ns = static_cast<int>(traj.poses.size());

  out.g.setZero(numConstraints());
  if (deriv) {
    out.grad.setZero(n);
    out.jac_values.setZero(static_cast<Eigen::Index>(structure_.size()));
  }
  size_t jv = 0;  // running index into jac_values (rows in structure order)

  // --- Obstacle constraints at the leader's samples and penalty terms (thesis 4.4) ---
  const double D = S.detection_distance, safety = setup_.safety_distance;
  // Smooth maximum M = (1/k) ln(1 + Σ (e^{k p_i} − 1)): 0 when every penalty is 0, → max p_i.
  double lse_sum = 0.0;
  std::vector<double> pen_exp;               // e^{k p_i} per penalised point
  std::vector<Eigen::RowVectorXd> pen_grad;  // dp_i/dx per penalised point (only if p_i > 0)
  auto addPenaltyPoint = [&](double clearance, const Eigen::RowVectorXd* dclear_dx) {
    double dp = 0.0;
    const double p = obstaclePenalty(clearance, D, safety, &dp);
    if (p <= 0.0) return;
    const double ek = std::exp(kSmoothMaxK * p);
    lse_sum += ek - 1.0;
    if (deriv && dclear_dx) {
      pen_exp.push_back(ek);
      pen_grad.push_back(dp * *dclear_dx);
    }
  };

  const auto& offsets = setup_.formation.offsets;
  const Eigen::Vector2d c = setup_.formation.migration.center_offset;
  Eigen::RowVectorXd drow(n);
  // Per (element, obstacle): soft-min over the element's samples (its start and its K samples),
  // −(1/k) ln Σ e^{−k d_s} ≤ min d_s, so the constraint is conservative by at most ln(K+1)/k.
  const int K = S.samples_per_element;
  struct RowAcc {
    double sum = 0.0, dmin = 1e300;
    std::vector<double> w;
    std::vector<Eigen::RowVectorXd> grads;
  };
  std::vector<std::vector<RowAcc>> acc(E);
  for (int j = 0; j < E; ++j) acc[j].resize(element_candidates_[j].size());
  for (int s = 0; s < ns; ++s) {
    const Pose& P = traj.poses[s];
    const int cols = sample_cols_[s];
    for (size_t ci = 0; ci < candidates_[s].size(); ++ci) {
      const int oi = candidates_[s][ci];
      const DistanceResult dr = setup_.field->queryOne(oi, P.position, setup_.robot_radius);
      if (deriv) {
        drow.setZero();
        drow.head(cols) = dr.gradient.transpose() * traj.jacobian.block(4 * s, 0, 3, cols);
      }
      if (penalized_[s][ci]) addPenaltyPoint(dr.distance, deriv ? &drow : nullptr);
      for (int j : elementsOfSample(s, K, E)) {
        const auto& ec = element_candidates_[j];
        const auto it = std::lower_bound(ec.begin(), ec.end(), oi);
        if (it == ec.end() || *it != oi) continue;
        RowAcc& r = acc[j][it - ec.begin()];
        r.dmin = std::min(r.dmin, dr.distance);
        r.w.push_back(dr.distance);
        if (deriv) r.grads.push_back(drow);
      }
    }
    if (!S.include_followers) continue;
    // Followers' desired positions, straight-formation approximation (thesis 5.2.3) with the
    // offsets rotated by the maneuvers so far: D = P + R(θ−A)(d − c) + R(θ)c + r ẑ.
    const double A = traj.alpha_sum[s];  // Σ α of elements 0..element(s)
    const double th = P.yaw;
    const int j = traj.element[s];
    for (const auto& o : offsets) {
      const Eigen::Vector2d e = Eigen::Vector2d(-o.p, o.q) - c;
      Eigen::Vector3d Dp;
      Dp.head<2>() = P.position.head<2>() + rot2(th - A) * e + rot2(th) * c;
      Dp.z() = P.position.z() + o.r;
      for (int oi : follower_candidates_[s]) {
        const DistanceResult fr = setup_.field->queryOne(oi, Dp, setup_.robot_radius);
        if (fr.distance >= D) continue;
        Eigen::RowVectorXd fd;
        if (deriv) {
          const int cols = kElementVars * (j + 1);
          const Eigen::Vector2d dth = drot2(th - A) * e + drot2(th) * c;
          const Eigen::Vector2d dA = -drot2(th - A) * e;
          fd.setZero(n);
          const auto Jb = traj.jacobian.block(4 * s, 0, 4, cols);
          Eigen::RowVectorXd dpos = fr.gradient.transpose() * Jb.topRows(3);
          dpos += (fr.gradient.head<2>().dot(dth)) * Jb.row(3);
          fd.head(cols) = dpos;
          const double gA = fr.gradient.head<2>().dot(dA);
          for (int i = 0; i <= j; ++i) fd[5 * i + kAlpha] += gA;
        }
        addPenaltyPoint(fr.distance, deriv ? &fd : nullptr);
      }
    }
  }
  {
    int orow = 0;
    for (int j = 0; j < E; ++j)
      for (size_t c = 0; c < element_candidates_[j].size(); ++c, ++orow) {
        RowAcc& r = acc[j][c];
        const int cols = kElementVars * (j + 1);
        if (r.w.empty()) {  // no sample of this element near it (cannot happen by construction)
          out.g[orow] = 1e6;
          if (deriv) jv += cols;
          continue;
        }
        double sum = 0.0;
        for (double d : r.w) sum += std::exp(-kSoftMinK * (d - r.dmin));
        out.g[orow] = r.dmin - std::log(sum) / kSoftMinK - safety - kSampleMargin;
        if (deriv) {
          Eigen::RowVectorXd g = Eigen::RowVectorXd::Zero(n);
          for (size_t q = 0; q < r.w.size(); ++q)
            g += (std::exp(-kSoftMinK * (r.w[q] - r.dmin)) / sum) * r.grads[q];
          for (int k = 0; k < cols; ++k) out.jac_values[jv++] = g[k];
        }
      }
  }
  const double obstacle_term = std::log1p(lse_sum) / kSmoothMaxK;
  if (deriv) {
    for (size_t i = 0; i < pen_exp.size(); ++i)
      out.grad += W.obstacle * (pen_exp[i] / (1.0 + lse_sum)) * pen_grad[i].transpose();
  }

  // --- Goal constraint and term ---
  const Pose& Pend = traj.poses.back();
  const Eigen::Vector3d eg = Pend.position - setup_.goal;
  const double goal_term = eg.squaredNorm();
  for (int r = 0; r < 3; ++r) out.g[num_obstacle_rows_ + r] = eg[r];
  if (deriv) {
    const auto Jend = traj.jacobian.block(4 * (ns - 1), 0, 3, n);
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < n; ++k) out.jac_values[jv++] = Jend(r, k);
    out.grad += W.goal * (2.0 * eg.transpose() * Jend).transpose();
  }

  // --- Acceleration limits between consecutive elements (relaxed across a maneuver's hover) ---
  const int base = num_obstacle_rows_ + 3;
  for (int j = 0; j < E; ++j) {
    const ControlElement& cur = elements[j];
    const ControlElement& prev = j == 0 ? setup_.current : elements[j - 1];
    double ds = 0.0;
    const double sa = maneuverIndicator(cur.alpha, &ds);
    const double tau = j == 0 ? cur.dt : 0.5 * (prev.dt + cur.dt);
    const double dtau_dprev = j == 0 ? 0.0 : 0.5, dtau_dcur = j == 0 ? 1.0 : 0.5;
    struct Channel {
      int var;
      double accel, relax, delta;
    };
    const Channel ch[3] = {{kVt, Lim.accel_max, Lim.vt_max, cur.vt - prev.vt},
                           {kVn, Lim.accel_max, 2 * Lim.vn_max, cur.vn - prev.vn},
                           {kOmega, Lim.omega_accel_max, 2 * Lim.omega_max, cur.omega - prev.omega}};
    const int first = kElementVars * std::max(0, j - 1), last = kElementVars * (j + 1);
    for (int q = 0; q < 3; ++q) {
      for (int side = 0; side < 2; ++side) {
        const double sign = side == 0 ? -1.0 : 1.0;  // g = a τ + V s(α) ∓ Δ ≥ 0
        out.g[base + 6 * j + 2 * q + side] = ch[q].accel * tau + ch[q].relax * sa + sign * ch[q].delta;
        if (deriv) {
          Eigen::VectorXd row = Eigen::VectorXd::Zero(n);
          row[5 * j + ch[q].var] += sign;
          if (j > 0) row[5 * (j - 1) + ch[q].var] -= sign;
          row[5 * j + kDt] += ch[q].accel * dtau_dcur;
          if (j > 0) row[5 * (j - 1) + kDt] += ch[q].accel * dtau_dprev;
          row[5 * j + kAlpha] += ch[q].relax * ds;
          for (int k = first; k < last; ++k) out.jac_values[jv++] = row[k];
        }
      }
    }
  }

  // --- Curvature, length, time of flight, rotation penalty ---
  double curvature = 0, length = 0, time = 0, rotation = 0;
  for (int j = 0; j < E; ++j) {
    const ControlElement& e = elements[j];
    double dabs;
    const double aw = smoothAbs(e.omega, kAbsEps, &dabs);
    curvature += aw * e.dt;  // Σ|ω_j|Δt_j: the total heading change (thesis 6.6's curvature)
    const double sp = std::sqrt(e.vt * e.vt + e.vn * e.vn + kSpeedEps * kSpeedEps);
    length += sp * e.dt;
    time += e.dt;
    double dsa;
    const double sa = maneuverIndicator(e.alpha, &dsa);
    const double vprev = j == 0 ? setup_.current.vt : elements[j - 1].vt;
    const double hover = hoverTime(vprev, e.vt);
    time += sa * hover;
    double drot;
    rotation += rotationPenaltySmooth(e.alpha, S.rotation_penalty, &drot);
    if (deriv) {
      auto g = out.grad.segment<5>(5 * j);
      g[kOmega] += W.curvature * dabs * e.dt;
      g[kDt] += W.curvature * aw + W.length * sp + W.time;
      g[kVt] += W.length * e.vt / sp * e.dt;
      g[kVn] += W.length * e.vn / sp * e.dt;
      g[kAlpha] += W.time * dsa * hover + W.rotation * drot;
      const double acc = Lim.accel_max;
      g[kVt] += W.time * sa * (e.vt >= 0 ? 1.0 : -1.0) / acc;
      if (j > 0) out.grad[5 * (j - 1) + kVt] += W.time * sa * (vprev >= 0 ? 1.0 : -1.0) / acc;
    }
  }

  double smooth = 0.0;
  for (int j = 1; j < E; ++j) {
    for (int v : {kVt, kVn, kOmega, kDt}) {
      const double d = x[5 * j + v] - x[5 * (j - 1) + v];
      smooth += d * d;
      if (deriv) {
        out.grad[5 * j + v] += W.smoothness * 2 * d;
        out.grad[5 * (j - 1) + v] -= W.smoothness * 2 * d;
      }
    }
  }
  out.f = W.obstacle * obstacle_term + W.curvature * curvature + W.length * length + W.time * time +
          W.goal * goal_term + W.rotation * rotation + W.smoothness * smooth;
  if (terms) {
    terms->obstacle = obstacle_term;
    terms->curvature = curvature;
    terms->length = length;
    terms->time = time;
    terms->goal = goal_term;
    terms->rotation = rotation;
    terms->total = out.f;
  }
}

}  // namespace vleader
