#include "vleader/planner/leader_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "leader_constants.hpp"
#include "leader_data.hpp"
#include "smooth_terms.hpp"
#include "trajectory_chain.hpp"
#include "vleader/planner/rotation_penalty.hpp"
#include "vleader/scene/box.hpp"
#include "vleader/scene/distance_field.hpp"
#include "vleader/common/constants.hpp"

namespace vleader {

namespace {

// A formation row already violated on the reference in the fixed horizon (the formation deformed
// now, near an obstacle) is bounded by its reference value less this: no worse than now.
constexpr double kFormationSlack = 0.02;  // [m]

// The elements a sample belongs to: sample s > 0 is the end of element (s−1)/K and, at element
// boundaries, the start of the next; sample 0 is the start of element 0.
std::vector<int> elementsOfSample(int s, int K, int E) {
  if (s == 0) return {0};
  const int j = (s - 1) / K;
  if ((s - 1) % K == K - 1 && j + 1 < E) return {j, j + 1};
  return {j};
}

// obstaclePenalty's body, inline in the evaluation's penalty points (~2700 per corridor
// evaluation, where the call cost a quarter of a point's work besides its exponential).
inline double penaltyOf(double c, double D, double s, double* d) {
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

// A column-major 4 × cols block row by row (the layout applyPost and covector read).
void toRows(const double* P, int cols, double* R) {
  for (int k = 0; k < cols; ++k)
    for (int r = 0; r < 4; ++r) R[r * cols + k] = P[4 * k + r];
}

// The chain's Jacobian factors row by row: LeaderData::post_rows and jp_rows.
void factorRows(const TrajectoryChain& chain, int E, int S, LeaderData& d) {
  d.post_rows.resize(postOffset(E));
  for (int j = 0; j < E; ++j) toRows(chain.postOf(j), kElementVars * j + 1, d.post_rows.data() + postOffset(j));
  d.jp_rows.resize(32 * static_cast<size_t>(S));
  for (int s = 0; s < S; ++s) toRows(chain.jpOf(s), 8, d.jp_rows.data() + 32 * static_cast<size_t>(s));
}

}  // namespace

double obstaclePenalty(double c, double D, double s, double* d) { return penaltyOf(c, D, s, d); }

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
                             double margin, const std::vector<std::vector<int>>& kept_rows)
    : setup_(std::move(setup)) {
  if (!setup_.field) throw std::invalid_argument("LeaderProblem: no distance field");
  if (numElements() < 1) throw std::invalid_argument("LeaderProblem: no elements");
  const int E = numElements(), K = setup_.settings.samples_per_element;
  num_samples_ = E * K + 1;
  for (int s = 0; s < num_samples_; ++s) {
    sample_cols_.push_back(kElementVars * ((s == 0 ? 0 : (s - 1) / K) + 1));
    // TrajectoryChain::fractionOf's value, kept so covector needs no integer division per call.
    sample_fraction_.push_back(sampleFraction(s - 1, K));
  }
  std::vector<Pose> ref_poses;
  if (static_cast<int>(reference.size()) == E) {
    SamplingOptions so;
    so.samples_per_element = K;
    so.jacobian = false;
    ref_poses = sampleTrajectory(setup_.start, reference, setup_.formation.migration, so).poses;
  }
  findCandidates(ref_poses, margin);
  widenRows(kept_rows, !ref_poses.empty());
  layOutRows();
  setUpFormationRows(reference);
  setUpVolumeRows(ref_poses);
}

// Candidate obstacles from the reference trajectory's samples (all of them without one).
// Constraint rows: per (element, obstacle within safety distance + `margin` of one of its
// samples). Penalty terms: the few nearest obstacles within detection distance + margin of each
// sample (and of the followers' positions). An AABB test first keeps this cheap on maps of
// hundreds of obstacles.
void LeaderProblem::findCandidates(const std::vector<Pose>& ref_poses, double margin) {
  const int E = numElements(), K = setup_.settings.samples_per_element;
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
  for (int i = 0; i < n_obs; ++i) {
    const Aabb b = vleader::bounds(obstacles[i]);
    box_min_.push_back(b.min);
    box_max_.push_back(b.max);
    boxes_.push_back(setup_.field->box(i));
  }
  std::vector<std::pair<double, int>> near, fnear;
  for (int s = 0; s < num_samples_; ++s) {
    const int j = s == 0 ? 0 : (s - 1) / K;
    near.clear();
    fnear.clear();
    for (int i = 0; i < n_obs; ++i) {
      double d = -1.0;
      if (!ref_poses.empty()) {
        const Eigen::Vector3d& p = ref_poses[s].position;
        const Eigen::Vector3d out = (box_min_[i] - p).cwiseMax(p - box_max_[i]).cwiseMax(0.0);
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
}

// Rows kept from earlier rounds join their elements. Element durations change during a solve, so
// an obstacle near element j's samples on the reference may come near those of j ± 1: each
// element's rows cover its neighbours' obstacles too (without this the leader slipped past the
// far side of a slalom pillar between rounds), and every sample queries its elements' rows.
void LeaderProblem::widenRows(const std::vector<std::vector<int>>& kept_rows, bool have_reference) {
  const int E = numElements(), K = setup_.settings.samples_per_element;
  if (static_cast<int>(kept_rows.size()) == E)
    for (int j = 0; j < E; ++j)
      for (int oi : kept_rows[j])
        if (std::find(element_candidates_[j].begin(), element_candidates_[j].end(), oi) ==
            element_candidates_[j].end())
          element_candidates_[j].push_back(oi);
  if (!have_reference) return;
  std::vector<std::vector<int>> widened(E);
  for (int j = 0; j < E; ++j) {
    for (int dj = -1; dj <= 1; ++dj)
      if (j + dj >= 0 && j + dj < E)
        widened[j].insert(widened[j].end(), element_candidates_[j + dj].begin(), element_candidates_[j + dj].end());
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

// The Jacobian structure of the obstacle, goal and acceleration rows, and the static maps of the
// evaluation's inner loop: which rows each (sample, candidate) feeds, where each row's soft-min
// entries go.
void LeaderProblem::layOutRows() {
  const int E = numElements(), K = setup_.settings.samples_per_element;
  int row = 0;
  for (int j = 0; j < E; ++j) {
    std::sort(element_candidates_[j].begin(), element_candidates_[j].end());
    for (size_t k = 0; k < element_candidates_[j].size(); ++k, ++row)
      for (int c = 0; c < kElementVars * (j + 1); ++c) structure_.emplace_back(row, c);
  }
  num_obstacle_rows_ = row;
  row_element_.clear();
  for (int j = 0; j < E; ++j) row_element_.insert(row_element_.end(), element_candidates_[j].size(), j);
  std::vector<int> element_row(E + 1, 0);
  for (int j = 0; j < E; ++j)
    element_row[j + 1] = element_row[j] + static_cast<int>(element_candidates_[j].size());
  slot_begin_.assign(num_samples_ + 1, 0);
  for (int s = 0; s < num_samples_; ++s)
    slot_begin_[s + 1] = slot_begin_[s] + static_cast<int>(candidates_[s].size());
  slot_rows_.assign(slot_begin_.back(), {-1, -1});
  std::vector<int> row_entries(num_obstacle_rows_, 0);
  for (int s = 0; s < num_samples_; ++s) {
    for (size_t ci = 0; ci < candidates_[s].size(); ++ci) {
      int k = 0;
      for (int j : elementsOfSample(s, K, E)) {
        const auto& ec = element_candidates_[j];
        const auto it = std::lower_bound(ec.begin(), ec.end(), candidates_[s][ci]);
        if (it == ec.end() || *it != candidates_[s][ci]) continue;
        const int r = element_row[j] + static_cast<int>(it - ec.begin());
        slot_rows_[slot_begin_[s] + ci][k++] = r;
        ++row_entries[r];
      }
    }
  }
  row_entry_begin_.assign(num_obstacle_rows_ + 1, 0);
  for (int r = 0; r < num_obstacle_rows_; ++r) row_entry_begin_[r + 1] = row_entry_begin_[r] + row_entries[r];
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

// One row per (element, follower): the soft-min clearance of the follower's desired position over
// the element's samples and the obstacles near them, ≥ safety − formation_deformation (thesis 6.2:
// the formation may deform, by at most that much, where a gap is narrower than it).
void LeaderProblem::setUpFormationRows(const std::vector<ControlElement>& reference) {
  const int E = numElements(), F = static_cast<int>(setup_.formation.offsets.size());
  if (!setup_.settings.formation_rows || F == 0) return;
  num_formation_rows_ = E * F;
  const int first_row = formationConstraintIndex();
  for (int j = 0; j < E; ++j)
    for (int i = 0; i < F; ++i)
      for (int c = 0; c < kElementVars * (j + 1); ++c) structure_.emplace_back(first_row + j * F + i, c);
  const double nominal = setup_.safety_distance - setup_.settings.formation_deformation;
  formation_lower_.assign(num_formation_rows_, nominal);
  if (static_cast<int>(reference.size()) != E) return;
  NlpEvaluation ref;
  evaluate(packElements(reference), false, ref);
  for (int r = 0; r < setup_.fixed_elements * F && r < num_formation_rows_; ++r)
    formation_lower_[r] = std::min(nominal, ref.g[first_row + r] - kFormationSlack);
}

// Flight volume rows (flight_volume.hpp): per element, its end point's x, y and z within the
// volume less the robot's radius (z also less the followers' heights r above or below the leader,
// thesis 4.5: a follower flies at the leader's z + r). Thesis 5.4 keeps the formation off the
// obstacles it knows; a roofless building has no ceiling to keep it down and a floor slab pushes the
// whole flight up through the obstacle term, so the volume bounds the altitude as rows of their own.
// z is linear in time within an element (v_n constant, thesis 4.3), so rows at the element ends hold
// it everywhere; x, y are held at the ends (an arc bulges by at most v_t Δt·ωΔt/8 between them).
// Row (j, a) = P_a(t_j) with t_j the end of element j; its Jacobian is the chain rule's through the
// end sample (covector, applyPost). An element in the fixed horizon whose reference end already lies
// outside (the state now) is bounded by that value: no worse than now.
void LeaderProblem::setUpVolumeRows(const std::vector<Pose>& ref_poses) {
  const FlightVolume& v = setup_.flight_volume;
  const bool bounded = !(v.min.array().isInf().all() && v.max.array().isInf().all());
  if (!bounded) return;
  const int E = numElements(), K = setup_.settings.samples_per_element;
  num_volume_rows_ = 3 * E;
  const int first_row = volumeConstraintIndex();
  double below = 0.0, above = 0.0;
  for (const auto& o : setup_.formation.offsets) {
    below = std::max(below, -o.r);
    above = std::max(above, o.r);
  }
  const Eigen::Vector3d lo = v.min + Eigen::Vector3d(setup_.robot_radius, setup_.robot_radius, setup_.robot_radius + below);
  const Eigen::Vector3d hi = v.max - Eigen::Vector3d(setup_.robot_radius, setup_.robot_radius, setup_.robot_radius + above);
  volume_lower_.assign(num_volume_rows_, 0.0);
  volume_upper_.assign(num_volume_rows_, 0.0);
  for (int j = 0; j < E; ++j)
    for (int a = 0; a < 3; ++a) {
      const int r = 3 * j + a;
      for (int c = 0; c < kElementVars * (j + 1); ++c) structure_.emplace_back(first_row + r, c);
      volume_lower_[r] = std::isfinite(lo[a]) ? lo[a] : -kNoBound;
      volume_upper_[r] = std::isfinite(hi[a]) ? hi[a] : kNoBound;
      if (j < setup_.fixed_elements && !ref_poses.empty()) {
        const double now = ref_poses[(j + 1) * K].position[a];
        volume_lower_[r] = std::min(volume_lower_[r], now - kFormationSlack);
        volume_upper_[r] = std::max(volume_upper_[r], now + kFormationSlack);
      }
    }
}

int LeaderProblem::numConstraints() const {
  return num_obstacle_rows_ + 3 + 6 * numElements() + num_formation_rows_ + num_volume_rows_;
}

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
  gu.setConstant(m, kNoBound);
  for (int r = 0; r < num_formation_rows_; ++r) gl[formationConstraintIndex() + r] = formation_lower_[r];
  for (int r = 0; r < num_volume_rows_; ++r) {
    gl[volumeConstraintIndex() + r] = volume_lower_[r];
    gu[volumeConstraintIndex() + r] = volume_upper_[r];
  }
  const double h = goalBoxHalfWidth(setup_.goal_tolerance);
  for (int r = 0; r < 3; ++r) {
    gl[num_obstacle_rows_ + r] = -h;
    gu[num_obstacle_rows_ + r] = h;
  }
}

void LeaderDataDeleter::operator()(LeaderData* data) const { delete data; }

LeaderDataPtr LeaderProblem::createData() const { return LeaderDataPtr(new LeaderData()); }

namespace {

// The data object of the NlpProblem overrides: one per thread (the rule in leader_problem.hpp).
// Its contents never outlive one evaluation, so every LeaderProblem a thread evaluates may share it.
LeaderData& threadData() {
  thread_local LeaderData data;
  return data;
}

}  // namespace

LeaderTerms LeaderProblem::terms(const Eigen::VectorXd& x) const { return terms(x, threadData()); }

LeaderTerms LeaderProblem::terms(const Eigen::VectorXd& x, LeaderData& data) const {
  NlpEvaluation e;
  return terms(x, e, data);
}

LeaderTerms LeaderProblem::terms(const Eigen::VectorXd& x, NlpEvaluation& out) const {
  return terms(x, out, threadData());
}

LeaderTerms LeaderProblem::terms(const Eigen::VectorXd& x, NlpEvaluation& out, LeaderData& data) const {
  LeaderTerms t;
  evaluateImpl(x, false, out, &t, data);
  return t;
}

void LeaderProblem::evaluate(const Eigen::VectorXd& x, bool derivatives, NlpEvaluation& out) const {
  evaluateImpl(x, derivatives, out, nullptr, threadData());
}

void LeaderProblem::evaluate(const Eigen::VectorXd& x, bool derivatives, NlpEvaluation& out,
                             LeaderData& data) const {
  evaluateImpl(x, derivatives, out, nullptr, data);
}

// The terms of the objective in α alone, w_rot·pen(α) + w_time·s(α)·hover (hover taken as fixed):
// their α-derivative and the convex part of their second derivative; s(α) = α²/(α² + ε²) has
// s'' = 2ε²(ε² − 3α²)/(α² + ε²)³.
bool LeaderProblem::separableTerms(const Eigen::VectorXd& x, Eigen::VectorXd& gradient,
                                   Eigen::VectorXd& curvature) const {
  const auto& S = setup_.settings;
  const int E = numElements();
  gradient.setZero(kElementVars * E);
  curvature.setZero(kElementVars * E);
  const double e2 = kManeuverEps * kManeuverEps;
  for (int j = 0; j < E; ++j) {
    const double a = x[kElementVars * j + kAlpha], a2 = a * a, den = a2 + e2;
    const double vprev = j == 0 ? setup_.current.vt : x[kElementVars * (j - 1) + kVt];
    const double hover = hoverTime(vprev, x[kElementVars * j + kVt]);
    const double s2 = std::max(0.0, 2.0 * e2 * (e2 - 3.0 * a2) / (den * den * den));
    double dsa, drot;
    maneuverIndicator(a, &dsa);
    rotationPenaltySmooth(a, S.rotation_penalty, &drot);
    gradient[kElementVars * j + kAlpha] = S.weights.time * dsa * hover + S.weights.rotation * drot;
    curvature[kElementVars * j + kAlpha] =
        S.weights.rotation * rotationPenaltyConvexCurvature(a, S.rotation_penalty) + S.weights.time * s2 * hover;
  }
  return true;
}


// λᵀ d(x, y, z, yaw)_s/dx = (J4(s)ᵀλ)ᵀ Jpost(e) + λᵀ (own columns of e), e the sample's element
// (the factored chain rule, trajectory_chain.hpp): adds J4(s)ᵀλ to e's 4-vector u and the own
// columns to row.
void LeaderProblem::covector(const LeaderData& d, int s, const double* lam, double* u, double* row) const {
  // J4(s) | own columns row by row (d.jp_rows, 4 × 8): the eight sums Jᵀλ vectorise, each in
  // the order of a column's dot product.
  const double* J = d.jp_rows.data() + 32 * static_cast<size_t>(s);
  const double l0 = lam[0], l1 = lam[1], l2 = lam[2], l3 = lam[3];
  double dot[8];
  for (int i = 0; i < 8; ++i) dot[i] = J[i] * l0 + J[8 + i] * l1 + J[16 + i] * l2 + J[24 + i] * l3;
  for (int i = 0; i < 4; ++i) u[i] += dot[i];
  if (s == 0) return;  // the start after migration has no own columns
  const double frac = sample_fraction_[s];
  double* own = row + (sample_cols_[s] - kElementVars);
  own[kVt] += dot[4];
  own[kVn] += dot[5];
  own[kOmega] += dot[6];
  own[kDt] += dot[7] * frac;
}

// row[k] += u · Jpost(e)[:, k] over Jpost(e)'s 5e + 1 columns, Jpost(e) read row by row
// (d.post_rows: contiguous, so vectorised; each column's sum in the same order as before).
void LeaderProblem::applyPost(const LeaderData& d, int e, const double* u, double* row) const {
  const int cols = kElementVars * e + 1;
  const double* P0 = d.post_rows.data() + postOffset(e);
  const double *P1 = P0 + cols, *P2 = P1 + cols, *P3 = P2 + cols;
  const double u0 = u[0], u1 = u[1], u2 = u[2], u3 = u[3];
  for (int k = 0; k < cols; ++k) row[k] += u0 * P0[k] + u1 * P1[k] + u2 * P2[k] + u3 * P3[k];
}

// Row value −(1/k) ln(e^{−k cap} + Σ_e e^{−k d_e}) ≤ min(cap, min d_e) (thesis 6.2's deformed
// formation; the soft minimum of smooth_terms.hpp): conservative like the obstacle rows,
// continuous as entries come within reach (they enter at d ≈ cap). Entries come from element j's
// samples, so the Jacobian factors through Jpost(j), plus every α up to j (Σα turns the offsets,
// thesis 5.2.3).
void LeaderProblem::positionRow(const LeaderData& d, int s, int e, int axis, int cols, double* row) const {
  std::fill(row, row + cols, 0.0);
  double u[4] = {0.0, 0.0, 0.0, 0.0}, lam[4] = {0.0, 0.0, 0.0, 0.0};
  lam[axis] = 1.0;
  covector(d, s, lam, u, row);
  applyPost(d, e, u, row);
}

void LeaderProblem::formationRows(LeaderData& d, NlpEvaluation& out, bool deriv, size_t& jv) const {
  const int F = static_cast<int>(setup_.formation.offsets.size());
  const double cap = setup_.safety_distance + kFormationReach;
  const int first_row = formationConstraintIndex();
  for (int r = 0; r < num_formation_rows_; ++r) {
    const int j = r / F, cols = kElementVars * (j + 1);
    auto& en = d.formation_entries[r];
    const SoftMin m = softMin(
        kSoftMinK, cap, static_cast<int>(en.size()), [&](int q) { return en[q].distance; },
        [&](int q, double w) { en[q].weight = w; });
    out.g[first_row + r] = m.value();
    if (!deriv) continue;
    double* row = out.jac_values.data() + jv;
    std::fill(row, row + cols, 0.0);
    jv += cols;
    double u[4] = {0.0, 0.0, 0.0, 0.0}, alpha = 0.0;
    for (const auto& e : en) {
      const double w = e.weight / m.sum;
      const double lam[4] = {w * e.lam[0], w * e.lam[1], w * e.lam[2], w * e.lam[3]};
      covector(d, e.sample, lam, u, row);  // the sample's element is j: its own columns, J4ᵀλ into u
      alpha += w * e.dA;
    }
    applyPost(d, j, u, row);
    for (int i = 0; i <= j; ++i) row[kElementVars * i + kAlpha] += alpha;
  }
}

// The volume rows (setUpVolumeRows): element j's end sample, one row per axis.
void LeaderProblem::volumeRows(const LeaderData& d, NlpEvaluation& out, bool deriv, size_t& jv) const {
  const int K = setup_.settings.samples_per_element, first_row = volumeConstraintIndex();
  for (int j = 0; j < numElements(); ++j) {
    const int s = (j + 1) * K, cols = kElementVars * (j + 1);
    for (int a = 0; a < 3; ++a) {
      out.g[first_row + 3 * j + a] = d.chain.poses[s].position[a];
      if (!deriv) continue;
      positionRow(d, s, j, a, cols, out.jac_values.data() + jv);
      jv += cols;
    }
  }
}

// A box in closed form, inline (most maps' obstacles; the follower loop alone queries ~2000 per
// evaluation, and queryOne's checks, witness and calls cost more than the box's distance):
// DistanceField::box says it is queryOne's distance bit for bit. The evaluation has checked that
// every point it queries is finite (evaluateImpl), which is all queryOne would check.
inline double LeaderProblem::clearance(int oi, const Eigen::Vector3d& p, Eigen::Vector3d& gradient) const {
  if (const OrientedBox* b = boxes_[oi]) return b->distance(p, gradient) - setup_.robot_radius;
  const DistanceResult r = setup_.field->queryOne(oi, p, setup_.robot_radius);
  gradient = r.gradient;
  return r.distance;
}

// One point of the obstacle term, the smooth maximum of the penalties (thesis 4.4,
// smooth_terms.hpp): returns its e^{k p} dp/dc, accumulated per sample and divided by 1 + Σ at
// the end (obstacleGradient).
inline double LeaderProblem::penaltyPoint(double clearance, SmoothMax& smooth_max) const {
  double dp = 0.0;
  const double p = penaltyOf(clearance, setup_.settings.detection_distance, setup_.safety_distance, &dp);
  return smooth_max.add(p, dp);
}

// The leader's own sample s: its penalty points and the soft-min entries of the obstacle rows it
// feeds. The rows of an element that starts here with a migration (thesis 5.2.2) take the start
// after it instead: the leader stands there, on the migration circle, and the element's first
// sample is a fraction of it later (the fine clearance check found a plan 8 cm inside the safety
// distance just after a 25° migration that every row met). Sample −1 − j marks that entry.
void LeaderProblem::queryLeaderSample(LeaderData& d, int s, bool deriv, SmoothMax& smooth_max) const {
  const Pose& P = d.chain.poses[s];
  double* ws = deriv ? &d.sample_weight[4 * s] : nullptr;
  const int slot0 = slot_begin_[s], K = setup_.settings.samples_per_element;
  // The element that starts at this sample: its rows' entry is its start after its migration,
  // a query of its own where α ≠ 0 (at α = 0 the same point, but its derivative in α is not 0).
  const int starts = s > 0 && s % K == 0 && s / K < numElements() ? s / K : -1;
  const bool moved = starts >= 0 && d.chain.migrates[starts];
  for (size_t ci = 0; ci < candidates_[s].size(); ++ci) {
    const int oi = candidates_[s][ci];
    Eigen::Vector3d grad;
    const double dist = clearance(oi, P.position, grad);
    if (penalized_[s][ci]) {
      const double f = penaltyPoint(dist, smooth_max);
      if (deriv)
        for (int a = 0; a < 3; ++a) ws[a] += f * grad[a];
    }
    for (int r : slot_rows_[slot0 + ci]) {
      if (r < 0) break;
      const bool after = row_element_[r] == starts;
      Eigen::Vector3d qg = grad;
      const double qd = after && moved ? clearance(oi, d.chain.post_poses[starts].position, qg) : dist;
      LeaderData::SoftMinEntry& en = d.entries[row_entry_begin_[r] + d.row_count[r]++];
      en.distance = qd;
      en.sample = after ? -1 - starts : s;
      if (deriv) en.gradient = qg;
    }
  }
}

// The followers' desired positions at sample s, straight-formation approximation (thesis 5.2.3)
// with the offsets rotated by the maneuvers so far: D = P + R(θ−A)(d − c) + R(θ)c + r ẑ. Feeds
// the formation rows' entries and (settings.include_followers) the penalty points.
void LeaderProblem::queryFollowers(LeaderData& d, int s, bool deriv, SmoothMax& smooth_max) const {
  const auto& S = setup_.settings;
  const double D = S.detection_distance;
  const bool rows_f = num_formation_rows_ > 0;
  const double fcap = setup_.safety_distance + kFormationReach;
  const int F = static_cast<int>(setup_.formation.offsets.size());
  const Eigen::Vector2d c = setup_.formation.migration.center_offset;
  const Pose& P = d.chain.poses[s];
  const double A = d.chain.alpha_sum[s];  // Σ α of elements 0..element(s)
  const double th = P.yaw;
  const int j = elementOfSample(s);
  // The sample's weights, summed here in the loop's order and stored once: through a pointer
  // every store would make the loop reload what it might alias.
  double ws[4] = {0.0, 0.0, 0.0, 0.0}, wa = 0.0;
  if (deriv) {
    std::copy_n(&d.sample_weight[4 * s], 4, ws);
    wa = d.alpha_weight[j];
  }
  const Eigen::Matrix2d R_rel = rot2(th - A);
  // Box distance b ≥ D + r > 0 implies clearance ≥ D; inside a box (b = 0) it implies nothing.
  const double reach = std::max(S.include_followers ? D : 0.0, rows_f ? fcap : 0.0) + setup_.robot_radius;
  const double reach2 = reach > 0.0 ? reach * reach : std::numeric_limits<double>::infinity();
  const Eigen::Vector2d Rc = rot2(th) * c;
  for (int fi = 0; fi < F; ++fi) {
    const CurvilinearOffset& o = setup_.formation.offsets[fi];
    const Eigen::Vector2d e = Eigen::Vector2d(-o.p, o.q) - c;
    Eigen::Vector3d Dp;
    Dp.head<2>() = P.position.head<2>() + R_rel * e + Rc;
    Dp.z() = P.position.z() + o.r;
    // d D / d yaw and d D / d Σα (cheap next to one distance query).
    const Eigen::Vector2d dth = drot2(th - A) * e + drot2(th) * c, dA = -drot2(th - A) * e;
    for (int oi : follower_candidates_[s]) {
      // Clearances ≥ D add nothing, and the obstacle lies inside its box: a box that far away
      // needs no query (saves many of the followers' queries).
      const Eigen::Vector3d outside = (box_min_[oi] - Dp).cwiseMax(Dp - box_max_[oi]).cwiseMax(0.0);
      if (outside.squaredNorm() >= reach2) continue;
      Eigen::Vector3d grad;
      const double dist = clearance(oi, Dp, grad);
      const Eigen::Vector2d g2 = grad.head<2>();
      if (rows_f && s > 0 && dist < fcap)  // sample 0 is the current state: no row
        d.formation_entries[j * F + fi].push_back(
            {{grad[0], grad[1], grad[2], g2.dot(dth)}, g2.dot(dA), dist, 0.0, s, oi});
      if (!S.include_followers || dist >= D) continue;
      const double f = penaltyPoint(dist, smooth_max);
      if (!deriv || f == 0.0) continue;
      for (int a = 0; a < 3; ++a) ws[a] += f * grad[a];
      ws[3] += f * g2.dot(dth);
      wa += f * g2.dot(dA);  // D depends on every α up to element j
    }
  }
  if (!deriv) return;
  std::copy_n(ws, 4, &d.sample_weight[4 * s]);
  d.alpha_weight[j] = wa;
}

// Per (element, obstacle) (thesis 4.4's clearance constraint): the soft minimum over the
// element's samples (its start and its K samples; smooth_terms.hpp), −(1/k) ln Σ e^{−k d_s} ≤
// min d_s, so the constraint is conservative by at most ln(K+1)/k.
void LeaderProblem::obstacleRows(LeaderData& d, NlpEvaluation& out, bool deriv, size_t& jv) const {
  int orow = 0;
  for (int j = 0; j < numElements(); ++j)
    for (size_t ec = 0; ec < element_candidates_[j].size(); ++ec, ++orow) {
      const int cols = kElementVars * (j + 1);
      const int count = d.row_count[orow];
      LeaderData::SoftMinEntry* en = d.entries.data() + row_entry_begin_[orow];
      if (count == 0) {  // no sample of this element near it (cannot happen by construction)
        out.g[orow] = 1e6;
        if (deriv)
          for (int k = 0; k < cols; ++k) out.jac_values[jv++] = 0.0;
        continue;
      }
      const SoftMin m = softMin(
          kSoftMinK, std::numeric_limits<double>::infinity(), count, [&](int q) { return en[q].distance; },
          [&](int q, double w) { en[q].weight = w; });
      out.g[orow] = m.value() - setup_.safety_distance - kSampleMargin;
      if (!deriv) continue;
      double* row = out.jac_values.data() + jv;
      std::fill(row, row + cols, 0.0);
      // The element's samples factor through Jpost(j), its start sample through Jpost(j − 1) (or,
      // after a migration, Jpost(j) itself).
      double u[2][4] = {};
      for (int q = 0; q < count; ++q) {
        const double w = en[q].weight / m.sum;
        const Eigen::Vector3d& g = en[q].gradient;
        if (en[q].sample < 0) {  // the start after j's migration: its Jacobian is Jpost(j)'s
          for (int a = 0; a < 3; ++a) u[1][a] += w * g[a];
          continue;
        }
        const double lam[4] = {w * g[0], w * g[1], w * g[2], 0.0};
        covector(d, en[q].sample, lam, u[elementOfSample(en[q].sample) - j + 1], row);
      }
      for (int e = std::max(0, j - 1); e <= j; ++e) applyPost(d, e, u[e - j + 1], row);
      jv += cols;
    }
}

// The obstacle term's gradient (thesis 4.4) from the per-sample weights the queries accumulated.
void LeaderProblem::obstacleGradient(LeaderData& d, const SmoothMax& smooth_max, NlpEvaluation& out) const {
  const int E = numElements(), n = kElementVars * E;
  const double scale = smooth_max.gradientScale(setup_.settings.weights.obstacle);
  d.u.assign(4 * static_cast<size_t>(E), 0.0);
  d.row.assign(n, 0.0);
  for (int s = 0; s < num_samples_; ++s) {
    const double* ws = &d.sample_weight[4 * s];
    if (ws[0] == 0.0 && ws[1] == 0.0 && ws[2] == 0.0 && ws[3] == 0.0) continue;
    covector(d, s, ws, &d.u[4 * elementOfSample(s)], d.row.data());
  }
  for (int e = 0; e < E; ++e) applyPost(d, e, &d.u[4 * e], d.row.data());
  double later = 0.0;  // Σ over elements j ≥ i: α_i enters every later Σα
  for (int i = E - 1; i >= 0; --i) {
    later += d.alpha_weight[i];
    d.row[kElementVars * i + kAlpha] += later;
  }
  for (int k = 0; k < n; ++k) out.grad[k] += scale * d.row[k];
}

// The goal rows (the end position within the tolerance box, thesis 4.4) and the goal term
// |p_end − goal|²; returns the term.
double LeaderProblem::goalRowsAndTerm(LeaderData& d, NlpEvaluation& out, bool deriv, size_t& jv) const {
  const int n = numVariables(), s_end = num_samples_ - 1, e_end = elementOfSample(s_end);
  const Eigen::Vector3d eg = d.chain.poses.back().position - setup_.goal;
  for (int r = 0; r < 3; ++r) out.g[num_obstacle_rows_ + r] = eg[r];
  if (!deriv) return eg.squaredNorm();
  for (int r = 0; r < 3; ++r) {
    positionRow(d, s_end, e_end, r, n, out.jac_values.data() + jv);
    jv += n;
  }
  const double lam[4] = {2.0 * eg[0], 2.0 * eg[1], 2.0 * eg[2], 0.0};
  double u[4] = {0.0, 0.0, 0.0, 0.0};
  d.row.assign(n, 0.0);
  covector(d, s_end, lam, u, d.row.data());
  applyPost(d, e_end, u, d.row.data());
  for (int k = 0; k < n; ++k) out.grad[k] += setup_.settings.weights.goal * d.row[k];
  return eg.squaredNorm();
}

// Acceleration limits between consecutive elements (thesis 4.4), relaxed across a maneuver's
// hover (smooth_terms.hpp): g = a τ + V s(α) ∓ Δ ≥ 0 per channel (v_t, v_n, ω) and side.
void LeaderProblem::accelerationRows(const std::vector<ControlElement>& elements, NlpEvaluation& out, bool deriv,
                                     size_t& jv) const {
  const auto& Lim = setup_.limits;
  const int base = num_obstacle_rows_ + 3;
  for (int j = 0; j < numElements(); ++j) {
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
        const double sign = accelerationSign(side);
        out.g[base + 6 * j + 2 * q + side] = accelerationRow(ch[q].accel, tau, ch[q].relax, sa, side, ch[q].delta);
        if (!deriv) continue;
        double* row = out.jac_values.data() + jv;  // columns first .. last−1 (elements j−1 and j)
        std::fill(row, row + (last - first), 0.0);
        auto at = [&](int col) -> double& { return row[col - first]; };
        at(kElementVars * j + ch[q].var) += sign;
        if (j > 0) at(kElementVars * (j - 1) + ch[q].var) -= sign;
        at(kElementVars * j + kDt) += ch[q].accel * dtau_dcur;
        if (j > 0) at(kElementVars * (j - 1) + kDt) += ch[q].accel * dtau_dprev;
        at(kElementVars * j + kAlpha) += ch[q].relax * ds;
        jv += last - first;
      }
    }
  }
}

namespace {

// One element's share of an objective term: its value and the weighted partial derivatives the
// gradient takes from it (w the term's weight). elementTerms adds the shares in one fixed order.
struct ElementShare {
  double value = 0.0;
  double d_alpha = 0.0, d_vt = 0.0, d_vn = 0.0, d_omega = 0.0, d_dt = 0.0;
  double d_prev_vt = 0.0;  ///< v_t of the element before (the hover's deceleration)
};

// Curvature |ω|Δt, |ω| smoothed (thesis 4.4; Σ over the elements is the total heading change,
// thesis 6.6's curvature).
ElementShare curvatureShare(const ControlElement& e, double w) {
  ElementShare c;
  double dabs;
  const double aw = smoothAbs(e.omega, kOmegaSmoothing, &dabs);
  c.value = aw * e.dt;
  c.d_omega = w * dabs * e.dt;
  c.d_dt = w * aw;
  return c;
}

// Length |v|Δt, the speed's norm smoothed (thesis 4.4).
ElementShare lengthShare(const ControlElement& e, double w) {
  ElementShare l;
  const double sp = std::sqrt(e.vt * e.vt + e.vn * e.vn + kSpeedEps * kSpeedEps);
  l.value = sp * e.dt;
  l.d_vt = w * e.vt / sp * e.dt;
  l.d_vn = w * e.vn / sp * e.dt;
  l.d_dt = w * sp;
  return l;
}

// Time: the element's Δt and a maneuver's hover s(α)·hover (thesis 5.3: the formation hovers
// while the virtual leader migrates); the value is the hover's share (the caller adds Δt).
// `hover` = |v_prev|/a + migration time + |v_t|/a.
ElementShare timeShare(const ControlElement& e, double vprev, double hover, double accel, double w) {
  ElementShare t;
  double dsa;
  const double sa = LeaderProblem::maneuverIndicator(e.alpha, &dsa);
  t.value = sa * hover;
  t.d_dt = w;
  t.d_alpha = w * dsa * hover;
  t.d_vt = w * sa * (e.vt >= 0 ? 1.0 : -1.0) / accel;
  t.d_prev_vt = w * sa * (vprev >= 0 ? 1.0 : -1.0) / accel;
  return t;
}

// The rotation penalty pen(α) (thesis 5.3).
ElementShare rotationShare(const ControlElement& e, const RotationPenaltyParams& params, double w) {
  ElementShare r;
  double drot;
  r.value = rotationPenaltySmooth(e.alpha, params, &drot);
  r.d_alpha = w * drot;
  return r;
}

}  // namespace

// The element-wise terms — curvature, length, time of flight with every maneuver's hover, the
// rotation penalty (thesis 4.4, 5.3) — into t and the gradient. The shares' partials are summed
// in this order per variable (the order the recorded results were computed in).
void LeaderProblem::elementTerms(const std::vector<ControlElement>& elements, bool deriv, NlpEvaluation& out,
                                 LeaderTerms& t) const {
  const auto& S = setup_.settings;
  const auto& W = S.weights;
  for (int j = 0; j < numElements(); ++j) {
    const ControlElement& e = elements[j];
    const double vprev = j == 0 ? setup_.current.vt : elements[j - 1].vt;
    const ElementShare c = curvatureShare(e, W.curvature), l = lengthShare(e, W.length);
    const ElementShare tm = timeShare(e, vprev, hoverTime(vprev, e.vt), setup_.limits.accel_max, W.time);
    const ElementShare r = rotationShare(e, S.rotation_penalty, W.rotation);
    t.curvature += c.value;
    t.length += l.value;
    t.time += e.dt;
    t.time += tm.value;
    t.rotation += r.value;
    if (!deriv) continue;
    auto g = out.grad.segment<kElementVars>(kElementVars * j);
    g[kOmega] += c.d_omega;
    g[kDt] += c.d_dt + l.d_dt + tm.d_dt;
    g[kVt] += l.d_vt;
    g[kVn] += l.d_vn;
    g[kAlpha] += tm.d_alpha + r.d_alpha;
    g[kVt] += tm.d_vt;
    if (j > 0) out.grad[kElementVars * (j - 1) + kVt] += tm.d_prev_vt;
  }
}

// Smoothness: Σ of squared differences of consecutive elements' v_t, v_n, ω, Δt. Not the thesis':
// a small regulariser that makes the optimum unique (LeaderWeights::smoothness says why).
double LeaderProblem::smoothnessTerm(const Eigen::VectorXd& x, bool deriv, NlpEvaluation& out) const {
  const double w = setup_.settings.weights.smoothness;
  double smooth = 0.0;
  for (int j = 1; j < numElements(); ++j) {
    for (int v : {kVt, kVn, kOmega, kDt}) {
      const double d = x[kElementVars * j + v] - x[kElementVars * (j - 1) + v];
      smooth += d * d;
      if (deriv) {
        out.grad[kElementVars * j + v] += w * 2 * d;
        out.grad[kElementVars * (j - 1) + v] -= w * 2 * d;
      }
    }
  }
  return smooth;
}

// The objective (thesis 4.4, 5.3) and the constraint rows, in structure order: obstacle rows,
// goal rows, acceleration rows, formation rows, volume rows. Writes only `out`, `terms` and `d`.
void LeaderProblem::evaluateImpl(const Eigen::VectorXd& x, bool deriv, NlpEvaluation& out, LeaderTerms* terms,
                                 LeaderData& d) const {
  const int E = numElements(), n = kElementVars * E;
  const auto elements = unpackElements(x);
  const auto& W = setup_.settings.weights;
  ChainOptions co;
  co.samples_per_element = setup_.settings.samples_per_element;
  co.jacobian = deriv;
  sampleChain(setup_.start, elements, setup_.formation.migration, co, d.chain);
  if (deriv) factorRows(d.chain, E, num_samples_, d);
  out.g.setZero(numConstraints());
  if (deriv) {
    out.grad.setZero(n);
    out.jac_values.resize(static_cast<Eigen::Index>(structure_.size()));  // every entry is written
  }
  // A point whose samples are not finite is not queried (distance queries refuse a non-finite
  // centre): every value NaN, which each backend takes as a failed evaluation (nlp.hpp).
  bool finite = x.allFinite();
  for (int s = 0; s < num_samples_ && finite; ++s)
    finite = d.chain.poses[s].position.allFinite() && std::isfinite(d.chain.poses[s].yaw);
  if (!finite) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.f = nan;
    out.g.setConstant(nan);
    if (deriv) {
      out.grad.setConstant(nan);
      out.jac_values.setConstant(nan);
    }
    if (terms) *terms = LeaderTerms{nan, nan, nan, nan, nan, nan, nan};
    return;
  }
  d.row_count.assign(num_obstacle_rows_, 0);
  d.entries.resize(row_entry_begin_.back());
  if (deriv) {
    d.sample_weight.assign(4 * static_cast<size_t>(num_samples_), 0.0);
    d.alpha_weight.assign(E, 0.0);
  }
  d.formation_entries.resize(num_formation_rows_);
  for (auto& fe : d.formation_entries) fe.clear();
  SmoothMax smooth_max(kSmoothMaxK);
  for (int s = 0; s < num_samples_; ++s) {
    queryLeaderSample(d, s, deriv, smooth_max);
    if (setup_.settings.include_followers || num_formation_rows_ > 0) queryFollowers(d, s, deriv, smooth_max);
  }
  size_t jv = 0;  // running index into jac_values (rows in structure order)
  obstacleRows(d, out, deriv, jv);
  LeaderTerms t;
  t.obstacle = smooth_max.value();
  if (deriv) obstacleGradient(d, smooth_max, out);
  t.goal = goalRowsAndTerm(d, out, deriv, jv);
  accelerationRows(elements, out, deriv, jv);
  if (num_formation_rows_ > 0) formationRows(d, out, deriv, jv);
  if (num_volume_rows_ > 0) volumeRows(d, out, deriv, jv);
  elementTerms(elements, deriv, out, t);
  const double smooth = smoothnessTerm(x, deriv, out);
  out.f = W.obstacle * t.obstacle + W.curvature * t.curvature + W.length * t.length + W.time * t.time +
          W.goal * t.goal + W.rotation * t.rotation + W.smoothness * smooth;
  t.total = out.f;
  if (terms) *terms = t;
}

}  // namespace vleader
