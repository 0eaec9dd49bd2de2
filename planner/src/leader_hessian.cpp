// The exact Hessian of the leader's Lagrangian σ f + Σ λ_i g_i (Ipopt's sign convention,
// nlp.hpp) for the objective of thesis 4.4 and 5.3 and every constraint row of leader_problem.cpp.
//
// Every pose-dependent term is a function of the sampled poses ζ_s = (x, y, z, yaw, A) (A = Σα,
// the followers' offsets turn with it, thesis 5.2.3) and of the elements' starts after their
// migration (thesis 5.2.2). Its Hessian splits in three parts:
//  1. pose level: each term's second derivative in its own sample's ζ (a distance's 3 × 3
//     Hessian, DistanceField::queryOne, pushed through the follower's offset map), collected per
//     element in the element's local coordinates y_j = (start pose P_j after the migration,
//     v_t, v_n, ω, Δt, A_j) as a 9 × 9 matrix M_j, and G_jᵀ M_j G_j added once per element
//     (G_j = ∂y_j/∂x: Jpost(j) of trajectory_chain.hpp, selectors);
//  2. the trajectory's own curvature: μ_s · ∇²ζ_s for the covector μ_s every term puts on a
//     sample, by a reverse sweep over the elements (the second-derivative chain rule): sample s is
//     propagate(P_j, u_j, τ = Δt·k/K) (thesis 4.3), whose second derivatives go into M_j
//     (kinematics_hessian.hpp), and P_j = migrate(end of j − 1, α_j), whose second derivatives in
//     (yaw, α_j) are added directly while the covector on P_j moves on to the end of element j − 1;
//  3. couplings across samples: the soft minimum of a row (thesis 4.4) gives −k Σ w v vᵀ + k v̄ v̄ᵀ
//     in its entries' gradients v = G_eᵀ a, kept in local coordinates (into M_{j−1}, M_j and a
//     cross block of the two elements a row's entries span); the smooth maximum of the obstacle
//     penalties gives −k ∇M ∇Mᵀ, one rank-one update over x.
// The element-wise terms (curvature, length, time with the hover, rotation penalty, smoothness)
// and the acceleration rows' s(α) are second derivatives in the element variables themselves.
//
// Kinks (not twice differentiable there; the branch the evaluation takes gives the one-sided
// second derivative): a distance where the nearest feature changes (face/edge/vertex, the nearest
// face inside; scene's distanceHessian), the penalty's cap u = 4 and its detection distance (C²
// there: 0 both sides), |v_t| and |v_prev| in the hover time (0 away from v = 0), the rotation
// penalty at |α| = α_min, an obstacle or formation entry entering or leaving a soft minimum, and
// the followers' box filter (exact: a filtered point has clearance ≥ D, penalty 0).
// Nothing is approximated: every other second derivative is the exact one.

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "kinematics_hessian.hpp"
#include "leader_constants.hpp"
#include "leader_data.hpp"
#include "smooth_terms.hpp"
#include "trajectory_chain.hpp"
#include "vleader/planner/leader_problem.hpp"
#include "vleader/planner/rotation_penalty.hpp"
#include "vleader/scene/distance_field.hpp"

namespace vleader {

namespace {

using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;
using Mat9 = Eigen::Matrix<double, 9, 9>;

// A queried point's clearance c in its sample's ζ = (x, y, z, yaw, A): γ = ∂c/∂ζ, Γ = ∂²c/∂ζ².
struct PointDerivatives {
  Vec5 gamma = Vec5::Zero();
  Mat5 Gamma = Mat5::Zero();
};

// The leader's own position: c depends on (x, y, z) alone.
PointDerivatives leaderPoint(const Eigen::Vector3d& g, const Eigen::Matrix3d& Hd) {
  PointDerivatives p;
  p.gamma.head<3>() = g;
  p.Gamma.topLeftCorner<3, 3>() = Hd;
  return p;
}

// A follower's desired position D = P + R(θ − A)e + R(θ)c + r ẑ (thesis 5.2.3), e = (−p, q) − c,
// at one sample: B = ∂D/∂ζ and the vectors of its second derivatives (R'' = −R), the same for every
// obstacle the follower's position is measured against.
struct FollowerMap {
  FollowerMap(double th, double A, const Eigen::Vector2d& e, const Eigen::Vector2d& c) {
    B.topLeftCorner<3, 3>().setIdentity();
    rel = rot2(th - A) * e;
    cen = rot2(th) * c;
    B.block<2, 1>(0, 3) = drot2(th - A) * e + drot2(th) * c;
    B.block<2, 1>(0, 4) = -drot2(th - A) * e;
  }
  Eigen::Matrix<double, 3, 5> B = Eigen::Matrix<double, 3, 5>::Zero();
  Eigen::Vector2d rel, cen;  ///< R(θ − A)e, R(θ)c
};

// The clearance at a follower's position: γ = Bᵀg, Γ = Bᵀ H_d B + Σ_a g_a ∇²D_a.
PointDerivatives followerPoint(const Eigen::Vector3d& g, const Eigen::Matrix3d& Hd, const FollowerMap& m) {
  PointDerivatives p;
  p.gamma.noalias() = m.B.transpose() * g;
  p.Gamma.noalias() = m.B.transpose() * (Hd * m.B);
  const Eigen::Vector2d g2 = g.head<2>();
  p.Gamma(3, 3) += g2.dot(-m.rel - m.cen);
  p.Gamma(3, 4) += g2.dot(m.rel);
  p.Gamma(4, 3) += g2.dot(m.rel);
  p.Gamma(4, 4) += g2.dot(-m.rel);
  return p;
}

// d²p/dc² of obstaclePenalty (thesis 4.4): p = u³, u = (D − c)/(D − s), so 6u/(D − s)²; 0 beyond D
// and past the cap (the branches obstaclePenalty takes).
double penaltySecond(double c, double D, double s) {
  if (c >= D) return 0.0;
  const double u = (D - c) / (D - s);
  return u > kPenaltyCap ? 0.0 : 6.0 * u / ((D - s) * (D - s));
}

// s''(α) of the maneuver indicator s = α²/(α² + ε²): 2ε²(ε² − 3α²)/(α² + ε²)³.
double indicatorSecond(double a) {
  const double e2 = kManeuverEps * kManeuverEps, den = a * a + e2;
  return 2.0 * e2 * (e2 - 3.0 * a * a) / (den * den * den);
}

}  // namespace

// What the sweep keeps between its parts (one per thread, reused: buffers only grow).
struct LeaderHessianWork {
  LeaderData data;
  NlpEvaluation eval;
  std::vector<Mat5> Hs;                  ///< per sample: pose-level Hessian in ζ
  std::vector<Eigen::Vector4d> mu;       ///< per sample: covector on (x, y, z, yaw)
  std::vector<Mat5> Hpen;                ///< per sample: Σ e^{kp}((k p'² + p'')γγᵀ + p'Γ), unscaled
  std::vector<Vec5> gpen;                ///< per sample: Σ e^{kp} p' γ, unscaled
  std::vector<Eigen::Matrix3d> HQ;       ///< per element: Hessian in its start position after migration
  std::vector<Eigen::Vector4d> nu;       ///< per element: covector on that start pose
  std::vector<Eigen::Matrix3d> entry_hessian;  ///< per obstacle-row entry: its distance's Hessian
  std::vector<int> row_fill;
  std::vector<Mat9> M;                   ///< per element: its local 9 × 9 (the sweep adds the rest)
  std::vector<Mat9> X;                   ///< per element j > 0: coupling of y_{j−1} (rows) and y_j
  Eigen::Matrix<double, 9, Eigen::Dynamic> a;  ///< a row's entries' local gradients (columns)
  std::vector<int> a_element;            ///< per entry: 0 in y_{j−1}, 1 in y_j
  Eigen::VectorXd vbar, v, weights;
  Eigen::Matrix<double, 9, Eigen::Dynamic> G, G2, T;
  Eigen::MatrixXd C;
  double penalty_sum = 0.0;              ///< the smooth maximum's Σ (e^{kp} − 1)
};

namespace {
LeaderHessianWork& hessianWork() {
  thread_local LeaderHessianWork w;
  return w;
}
}  // namespace

struct LeaderHessianSweep {
  const LeaderProblem& p;
  LeaderHessianWork& w;
  const LeaderData& d;
  double sigma;
  const Eigen::VectorXd& lam;
  Eigen::MatrixXd& H;
  const Eigen::VectorXd& x;

  void run();
  void reset();
  void addPoint(int s, const PointDerivatives& pd, double first, double second);
  void fullGradient(int s, const Vec5& gamma, double* out) const;
  Eigen::Matrix<double, 5, 9> localJacobian(int s) const;
  void addEntry(int q, int j, int s, const Vec5& gamma);
  void coupling(int j, int count, double factor);
  void crossBlock(int j);
  void buildG(int j, Eigen::Matrix<double, 9, Eigen::Dynamic>& G) const;
  void leaderQueries();
  void obstacleRows();
  void followerPenalties(int s);
  void penaltyTerm();
  void formationRows();
  void positionRows();
  void sweepElement(int j);
  void migrationStep(int j, const Eigen::Vector4d& cQ);
  void elementTerms();
  void accelerationAndSmoothness();
};

void LeaderHessianSweep::reset() {
  const int S = p.num_samples_, E = p.numElements(), n = p.numVariables();
  w.Hs.assign(S, Mat5::Zero());
  w.mu.assign(S, Eigen::Vector4d::Zero());
  w.Hpen.assign(S, Mat5::Zero());
  w.gpen.assign(S, Vec5::Zero());
  w.HQ.assign(E, Eigen::Matrix3d::Zero());
  w.nu.assign(E, Eigen::Vector4d::Zero());
  w.entry_hessian.resize(p.row_entry_begin_.back());
  w.row_fill.assign(p.num_obstacle_rows_, 0);
  w.M.assign(E, Mat9::Zero());
  w.X.assign(E, Mat9::Zero());
  w.G.resize(9, n);
  w.G2.resize(9, n);
  w.C.resize(n, n);
  w.T.resize(9, n);
  w.penalty_sum = 0.0;
  H.setZero(n, n);
}

// One point's term φ(c) at sample s: ζ-level Hessian φ'' γγᵀ + φ' Γ, covector φ' γ.
void LeaderHessianSweep::addPoint(int s, const PointDerivatives& pd, double first, double second) {
  w.Hs[s] += second * pd.gamma * pd.gamma.transpose() + first * pd.Gamma;
  w.mu[s] += first * pd.gamma.head<4>();
}

// The full gradient over x of a quantity with ζ-gradient γ at sample s (the evaluation's own
// factored chain rule, LeaderProblem::covector/applyPost; A = Σ_{i ≤ j} α_i).
void LeaderHessianSweep::fullGradient(int s, const Vec5& gamma, double* out) const {
  const int j = p.elementOfSample(s), cols = kElementVars * (j + 1);
  std::fill(out, out + cols, 0.0);
  double u[4] = {0.0, 0.0, 0.0, 0.0};
  const double g4[4] = {gamma[0], gamma[1], gamma[2], gamma[3]};
  p.covector(d, s, g4, u, out);
  p.applyPost(d, j, u, out);
  for (int i = 0; i <= j; ++i) out[kElementVars * i + kAlpha] += gamma[4];
}

// Sample s's ζ_s = Λ_s · y_e to first order, e its element, y_e = (P_e, v_t, v_n, ω, Δt, A_e):
// propagate's Jacobian at the sample (its τ column times the sample's fraction of Δt), A_e itself.
Eigen::Matrix<double, 5, 9> LeaderHessianSweep::localJacobian(int s) const {
  Eigen::Matrix<double, 5, 9> L = Eigen::Matrix<double, 5, 9>::Zero();
  L.topLeftCorner<4, 8>() = Eigen::Map<const Eigen::Matrix<double, 4, 8>>(d.chain.jpOf(s));
  L.col(7) *= s == 0 ? 0.0 : d.chain.fractionOf(s);
  L(4, 8) = 1.0;
  return L;
}

// Entry q of a row of element j: its local gradient Λ_sᵀγ in y_e, e = element of sample s ∈ {j − 1, j}
// (s < 0: the start of element j after its migration, whose position is y_j's first three).
void LeaderHessianSweep::addEntry(int q, int j, int s, const Vec5& gamma) {
  if (w.a.cols() <= q) w.a.conservativeResize(9, 2 * q + 8);
  if (static_cast<int>(w.a_element.size()) <= q) w.a_element.resize(2 * q + 8);
  if (s < 0) {
    w.a.col(q).setZero();
    w.a.col(q).head<3>() = gamma.head<3>();
    w.a_element[q] = 1;
    return;
  }
  w.a.col(q).noalias() = localJacobian(s).transpose() * gamma;
  w.a_element[q] = p.elementOfSample(s) - j + 1;
}

// A soft minimum's coupling (thesis 4.4): S = −(1/k) ln Σ e^{−k d_q} has ∇²S = Σ w_q ∇²d_q
// − k Σ w_q v_q v_qᵀ + k v̄ v̄ᵀ (w_q normalised, v_q = ∇d_q, v̄ = ∇S). The first sum is pose-level
// (addPoint). The rest, times `factor`, in local coordinates: v_q = G_eᵀ a_q, so it is
// −k (Σ w a aᵀ − ā āᵀ) over (y_{j−1}, y_j), split into M_{j−1}, M_j and the cross block X_j.
void LeaderHessianSweep::coupling(int j, int count, double factor) {
  Eigen::Matrix<double, 18, 1> abar = Eigen::Matrix<double, 18, 1>::Zero();
  Eigen::Matrix<double, 18, 18> C = Eigen::Matrix<double, 18, 18>::Zero();
  for (int q = 0; q < count; ++q) {
    const int o = 9 * w.a_element[q];
    C.block<9, 9>(o, o).noalias() += w.weights[q] * w.a.col(q) * w.a.col(q).transpose();
    abar.segment<9>(o) += w.weights[q] * w.a.col(q);
  }
  C.noalias() -= abar * abar.transpose();
  C *= -kSoftMinK * factor;
  w.M[j] += C.bottomRightCorner<9, 9>();
  if (j == 0) return;  // element 0's entries are all in y_0
  w.M[j - 1] += C.topLeftCorner<9, 9>();
  w.X[j] += C.topRightCorner<9, 9>();
}

// The leader's samples as queryLeaderSample walks them (leader_problem.cpp), each query again with
// its distance's Hessian: penalised candidates feed the smooth maximum (unscaled, penaltyTerm
// scales), the rows' entries keep their Hessian for obstacleRows. The entries' distances,
// gradients and weights are the evaluation's.
void LeaderHessianSweep::leaderQueries() {
  const LeaderProblemSetup& st = p.setup_;
  const double D = st.settings.detection_distance, k = kSmoothMaxK;
  const int K = st.settings.samples_per_element;
  Eigen::Matrix3d Hd, Hq;
  for (int s = 0; s < p.num_samples_; ++s) {
    const Pose& P = d.chain.poses[s];
    const int slot0 = p.slot_begin_[s];
    const int starts = s > 0 && s % K == 0 && s / K < p.numElements() ? s / K : -1;
    const bool moved = starts >= 0 && d.chain.migrates[starts];
    for (size_t ci = 0; ci < p.candidates_[s].size(); ++ci) {
      const int oi = p.candidates_[s][ci];
      const DistanceResult dr = st.field->queryOne(oi, P.position, st.robot_radius, Hd);
      double dp = 0.0;
      const double pen = obstaclePenalty(dr.distance, D, st.safety_distance, &dp);
      if (p.penalized_[s][ci] && pen > 0.0) {
        const double ek = std::exp(k * pen), d2p = penaltySecond(dr.distance, D, st.safety_distance);
        w.penalty_sum += ek - 1.0;
        const PointDerivatives pd = leaderPoint(dr.gradient, Hd);
        w.Hpen[s] += ek * ((k * dp * dp + d2p) * pd.gamma * pd.gamma.transpose() + dp * pd.Gamma);
        w.gpen[s] += ek * dp * pd.gamma;
      }
      for (int r : p.slot_rows_[slot0 + ci]) {
        if (r < 0) break;
        const bool after = p.row_element_[r] == starts;
        if (after && moved)
          st.field->queryOne(oi, d.chain.post_poses[starts].position, st.robot_radius, Hq);
        else
          Hq = Hd;
        w.entry_hessian[p.row_entry_begin_[r] + w.row_fill[r]++] = Hq;
      }
    }
    if (st.settings.include_followers) followerPenalties(s);
  }
}

// The followers' penalty points at sample s (queryFollowers' straight-formation positions).
void LeaderHessianSweep::followerPenalties(int s) {
  const LeaderProblemSetup& st = p.setup_;
  const double D = st.settings.detection_distance, k = kSmoothMaxK;
  const Eigen::Vector2d c = st.formation.migration.center_offset;
  const Pose& P = d.chain.poses[s];
  const double A = d.chain.alpha_sum[s], th = P.yaw;
  const double reach2 = (D + st.robot_radius) * (D + st.robot_radius);  // beyond: clearance ≥ D, p = 0
  Eigen::Matrix3d Hd;
  for (const CurvilinearOffset& o : st.formation.offsets) {
    const Eigen::Vector2d e = Eigen::Vector2d(-o.p, o.q) - c;
    Eigen::Vector3d Dp;
    Dp.head<2>() = P.position.head<2>() + rot2(th - A) * e + rot2(th) * c;
    Dp.z() = P.position.z() + o.r;
    const FollowerMap map(th, A, e, c);
    for (int oi : p.follower_candidates_[s]) {
      const Eigen::Vector3d out = (p.box_min_[oi] - Dp).cwiseMax(Dp - p.box_max_[oi]).cwiseMax(0.0);
      if (out.squaredNorm() >= reach2) continue;
      const DistanceResult fr = st.field->queryOne(oi, Dp, st.robot_radius, Hd);
      if (fr.distance >= D) continue;
      double dp = 0.0;
      const double pen = obstaclePenalty(fr.distance, D, st.safety_distance, &dp);
      if (pen <= 0.0) continue;
      const double ek = std::exp(k * pen), d2p = penaltySecond(fr.distance, D, st.safety_distance);
      w.penalty_sum += ek - 1.0;
      const PointDerivatives pd = followerPoint(fr.gradient, Hd, map);
      w.Hpen[s] += ek * ((k * dp * dp + d2p) * pd.gamma * pd.gamma.transpose() + dp * pd.Gamma);
      w.gpen[s] += ek * dp * pd.gamma;
    }
  }
}

// The smooth maximum M = (1/k) ln(1 + Σ(e^{k p_i} − 1)) (thesis 4.4): ∇²M = Σ e^{k p_i}(k ∇p_i ∇p_iᵀ
// + ∇²p_i)/(1 + Σ) − k ∇M ∇Mᵀ, weighted σ w_obs.
void LeaderHessianSweep::penaltyTerm() {
  const double scale = sigma * p.setup_.settings.weights.obstacle / (1.0 + w.penalty_sum);
  if (scale == 0.0 || w.penalty_sum == 0.0) return;
  const int n = p.numVariables();
  w.vbar.setZero(n);
  w.v.resize(n);
  double* v = w.v.data();
  for (int s = 0; s < p.num_samples_; ++s) {
    if (w.gpen[s].isZero(0.0)) continue;
    w.Hs[s] += scale * w.Hpen[s];
    w.mu[s] += scale * w.gpen[s].head<4>();
    const int cols = kElementVars * (p.elementOfSample(s) + 1);
    fullGradient(s, w.gpen[s], v);
    w.vbar.head(cols) += Eigen::Map<const Eigen::VectorXd>(v, cols) / (1.0 + w.penalty_sum);  // ∇M
  }
  H.selfadjointView<Eigen::Lower>().rankUpdate(w.vbar, -kSmoothMaxK * sigma * p.setup_.settings.weights.obstacle);
}

// The obstacle rows (thesis 4.4's clearance, a soft minimum over the element's samples): the
// entries' distance Hessians at their samples (or the element's start after its migration), the
// soft minimum's coupling in their full gradients.
void LeaderHessianSweep::obstacleRows() {
  int r = 0;
  for (int j = 0; j < p.numElements(); ++j)
    for (size_t ec = 0; ec < p.element_candidates_[j].size(); ++ec, ++r) {
      const double lr = lam[r];
      const int count = d.row_count[r];
      if (lr == 0.0 || count == 0) continue;
      const LeaderData::SoftMinEntry* en = d.entries.data() + p.row_entry_begin_[r];
      double sum = 0.0;  // the evaluation's soft-min Σ (no cap: its term is e^{−∞} = 0)
      for (int q = 0; q < count; ++q) sum += en[q].weight;
      w.weights.resize(std::max<Eigen::Index>(w.weights.size(), count));
      for (int q = 0; q < count; ++q) {
        const double wq = en[q].weight / sum;
        w.weights[q] = wq;
        const Eigen::Matrix3d& Hd = w.entry_hessian[p.row_entry_begin_[r] + q];
        Vec5 g = Vec5::Zero();
        g.head<3>() = en[q].gradient;
        addEntry(q, j, en[q].sample, g);
        if (en[q].sample < 0) {  // element j's start after its migration: y_j's position
          w.HQ[j] += lr * wq * Hd;
          w.nu[j].head<3>() += lr * wq * en[q].gradient;
        } else {
          addPoint(en[q].sample, leaderPoint(en[q].gradient, Hd), lr * wq, 0.0);
        }
      }
      coupling(j, count, lr);
    }
}

// The formation rows (a follower's clearance, the soft minimum with its cap, thesis 6.2): each
// entry's follower position again with its distance's Hessian, then the coupling.
void LeaderHessianSweep::formationRows() {
  const LeaderProblemSetup& st = p.setup_;
  const int F = static_cast<int>(st.formation.offsets.size()), first = p.formationConstraintIndex();
  const double cap = st.safety_distance + kFormationReach;
  const Eigen::Vector2d c = st.formation.migration.center_offset;
  Eigen::Matrix3d Hd;
  for (int r = 0; r < p.num_formation_rows_; ++r) {
    const double lr = lam[first + r];
    const auto& en = d.formation_entries[r];
    const int j = r / F, count = static_cast<int>(en.size());
    if (lr == 0.0 || count == 0) continue;
    double dmin = cap;
    for (const auto& e : en) dmin = std::min(dmin, e.distance);
    double sum = std::exp(-kSoftMinK * (cap - dmin));  // the evaluation's Σ, the cap's term first
    for (const auto& e : en) sum += e.weight;
    const CurvilinearOffset& o = st.formation.offsets[r % F];
    const Eigen::Vector2d ev = Eigen::Vector2d(-o.p, o.q) - c;
    w.weights.resize(std::max<Eigen::Index>(w.weights.size(), count));
    for (int q = 0; q < count; ++q) {
      const Pose& P = d.chain.poses[en[q].sample];
      const double A = d.chain.alpha_sum[en[q].sample], th = P.yaw;
      Eigen::Vector3d Dp;
      Dp.head<2>() = P.position.head<2>() + rot2(th - A) * ev + rot2(th) * c;
      Dp.z() = P.position.z() + o.r;
      const DistanceResult fr = st.field->queryOne(en[q].obstacle, Dp, st.robot_radius, Hd);
      const PointDerivatives pd = followerPoint(fr.gradient, Hd, FollowerMap(th, A, ev, c));
      w.weights[q] = en[q].weight / sum;
      addPoint(en[q].sample, pd, lr * w.weights[q], 0.0);
      addEntry(q, j, en[q].sample, pd.gamma);
    }
    coupling(j, count, lr);
  }
}

// Rows and terms linear in one sample's position: the goal term |p_end − goal|² (its Hessian 2I
// there) and the goal rows at the end sample, the volume rows at each element's end.
void LeaderHessianSweep::positionRows() {
  const LeaderProblemSetup& st = p.setup_;
  const int s_end = p.num_samples_ - 1, goal = p.goalConstraintIndex();
  const double wg = sigma * st.settings.weights.goal;
  const Eigen::Vector3d eg = d.chain.poses[s_end].position - st.goal;
  w.Hs[s_end].topLeftCorner<3, 3>() += 2.0 * wg * Eigen::Matrix3d::Identity();
  for (int a = 0; a < 3; ++a) w.mu[s_end][a] += 2.0 * wg * eg[a] + lam[goal + a];
  const int K = st.settings.samples_per_element, vol = p.volumeConstraintIndex();
  for (int r = 0; r < p.num_volume_rows_; ++r) w.mu[(r / 3 + 1) * K][r % 3] += lam[vol + r];
}

// Element j of the reverse sweep: its samples' ζ-level Hessians and the second derivatives of
// propagate (μ_s · ∇², kinematics_hessian.hpp) into M_j over y_j = (P_j, v_t, v_n, ω, Δt, A_j)
// (τ = Δt·k/K: the Δt row and column scale by k/K), then H += G_jᵀ M_j G_j and the migration.
void LeaderHessianSweep::sweepElement(int j) {
  const int K = p.setup_.settings.samples_per_element;
  Mat9 M = w.M[j];
  M.topLeftCorner<3, 3>() += w.HQ[j];
  Eigen::Vector4d cQ = w.nu[j];
  Eigen::Matrix<double, 5, 9> L;
  for (int s = (j == 0 ? 0 : j * K + 1); s <= (j + 1) * K; ++s) {
    const bool start = s == 0;
    const double f = start ? 0.0 : d.chain.fractionOf(s);
    const Eigen::Map<const Eigen::Matrix<double, 4, 8>> jp(d.chain.jpOf(s));
    L = localJacobian(s);
    M.noalias() += L.transpose() * w.Hs[s] * L;
    cQ.noalias() += jp.leftCols<4>().transpose() * w.mu[s];
    if (start || w.mu[s].isZero(0.0)) continue;
    const double* u = x.data() + kElementVars * j;
    const Eigen::Matrix<double, 8, 8> Hp =
        propagateHessian(d.chain.post_poses[j], u[kVt], u[kVn], u[kOmega], u[kDt] * f, w.mu[s].data());
    Eigen::Matrix<double, 8, 8> Hl = Hp;  // τ = f Δt
    Hl.row(7) *= f;
    Hl.col(7) *= f;
    M.topLeftCorner<8, 8>() += Hl;
  }
  const int cols = kElementVars * (j + 1);
  buildG(j, w.G);
  w.T.leftCols(cols).noalias() = M * w.G.leftCols(cols);
  H.topLeftCorner(cols, cols).noalias() += w.G.leftCols(cols).transpose() * w.T.leftCols(cols);
  if (j > 0 && !w.X[j].isZero(0.0)) crossBlock(j);
  migrationStep(j, cQ);
}

// G_j = ∂y_j/∂x (9 × 5(j + 1)): Jpost(j), the selectors of (v_t, v_n, ω, Δt)_j, A_j's α_0..α_j.
void LeaderHessianSweep::buildG(int j, Eigen::Matrix<double, 9, Eigen::Dynamic>& G) const {
  const int cols = kElementVars * (j + 1);
  G.leftCols(cols).setZero();
  G.topLeftCorner(4, kElementVars * j + 1) =
      Eigen::Map<const Eigen::MatrixXd>(d.chain.postOf(j), 4, kElementVars * j + 1);
  for (int v = 0; v < 4; ++v) G(4 + v, kElementVars * j + 1 + v) = 1.0;
  for (int i = 0; i <= j; ++i) G(8, kElementVars * i + kAlpha) = 1.0;
}

// The soft minima's coupling of y_{j−1} and y_j (rows whose entries straddle the element
// boundary): H += G_{j−1}ᵀ X_j G_j and its transpose (w.G holds G_j).
void LeaderHessianSweep::crossBlock(int j) {
  const int cols = kElementVars * (j + 1), prev = kElementVars * j;
  buildG(j - 1, w.G2);
  w.T.leftCols(cols).noalias() = w.X[j] * w.G.leftCols(cols);
  auto Z = w.C.topLeftCorner(prev, cols);  // a block of a buffer sized once: no allocation
  Z.noalias() = w.G2.leftCols(prev).transpose() * w.T.leftCols(cols);
  H.topLeftCorner(prev, cols) += Z;
  H.topLeftCorner(cols, prev) += Z.transpose();
}

// P_j = migrate(end of j − 1, α_j) (thesis 5.2.2): the covector cQ on P_j gives the migration's
// second derivatives in (yaw of the end, α_j) and moves on to the end sample j·K through ∂P_j/∂end
// (identity plus dP/dθ in the yaw column). Element 0 starts from the fixed start: only α_0.
void LeaderHessianSweep::migrationStep(int j, const Eigen::Vector4d& cQ) {
  const LeaderProblemSetup& st = p.setup_;
  const int K = st.settings.samples_per_element, a = kElementVars * j + kAlpha;
  const Pose& prev = j == 0 ? st.start : d.chain.poses[j * K];
  const double alpha = x[a];
  const Eigen::Matrix2d Wm = migrateHessian(prev.yaw, alpha, st.formation.migration, cQ.head<2>());
  H(a, a) += Wm(1, 1);
  if (j == 0) return;
  // ∇(yaw of the end) = Jpost(j)'s yaw row less α_j's 1 (θ' = θ + α): columns 0 .. 5j − 1.
  const double* P = d.chain.postOf(j);
  for (int k = 0; k < a; ++k) {
    const double tk = P[4 * k + 3];
    if (tk == 0.0) continue;
    for (int l = 0; l < a; ++l) H(k, l) += Wm(0, 0) * tk * P[4 * l + 3];
    H(a, k) += Wm(0, 1) * tk;
    H(k, a) += Wm(0, 1) * tk;
  }
  const Eigen::Vector2d c = st.formation.migration.center_offset;
  const Eigen::Vector2d dP_dtheta = (Eigen::Matrix2d::Identity() - rot2(alpha)) * drot2(prev.yaw) * c;
  Eigen::Vector4d push = cQ;
  push[3] += dP_dtheta.dot(cQ.head<2>());
  w.mu[j * K] += push;
}

// The element-wise terms (thesis 4.4, 5.3; leader_problem.cpp's shares), σ-weighted: curvature
// |ω|Δt and length |v|Δt with their smoothed norms, the hover s(α)·hover(v_prev, v_t) (|v| is
// piecewise linear: 0 second derivative, one-sided at v = 0), the rotation penalty.
void LeaderHessianSweep::elementTerms() {
  const LeaderProblemSetup& st = p.setup_;
  const auto& W = st.settings.weights;
  const double acc = st.limits.accel_max;
  for (int j = 0; j < p.numElements(); ++j) {
    const int b = kElementVars * j;
    const double al = x[b + kAlpha], vt = x[b + kVt], vn = x[b + kVn], om = x[b + kOmega], dt = x[b + kDt];
    auto add = [&](int r, int c, double v) {
      H(b + r, b + c) += sigma * v;
      if (r != c) H(b + c, b + r) += sigma * v;
    };
    const double e2 = kOmegaSmoothing * kOmegaSmoothing, ro = std::sqrt(om * om + e2);
    add(kOmega, kOmega, W.curvature * e2 / (ro * ro * ro) * dt);
    add(kOmega, kDt, W.curvature * om / ro);
    const double sp = std::sqrt(vt * vt + vn * vn + kSpeedEps * kSpeedEps), sp3 = sp * sp * sp;
    add(kVt, kVt, W.length * dt * (vn * vn + kSpeedEps * kSpeedEps) / sp3);
    add(kVn, kVn, W.length * dt * (vt * vt + kSpeedEps * kSpeedEps) / sp3);
    add(kVt, kVn, -W.length * dt * vt * vn / sp3);
    add(kVt, kDt, W.length * vt / sp);
    add(kVn, kDt, W.length * vn / sp);
    const double vprev = j == 0 ? st.current.vt : x[b - kElementVars + kVt];
    double ds = 0.0;
    LeaderProblem::maneuverIndicator(al, &ds);
    add(kAlpha, kAlpha, W.time * indicatorSecond(al) * p.hoverTime(vprev, vt));
    add(kAlpha, kVt, W.time * ds * (vt >= 0 ? 1.0 : -1.0) / acc);
    if (j > 0) {
      const double v = sigma * W.time * ds * (vprev >= 0 ? 1.0 : -1.0) / acc;
      H(b + kAlpha, b - kElementVars + kVt) += v;
      H(b - kElementVars + kVt, b + kAlpha) += v;
    }
    add(kAlpha, kAlpha, W.rotation * rotationPenaltySmoothSecond(al, st.settings.rotation_penalty));
  }
}

// The acceleration rows' relaxation V·s(α_j) (thesis 4.4; the rest of a row is linear) and the
// smoothness term w Σ (x_{j,v} − x_{j−1,v})².
void LeaderHessianSweep::accelerationAndSmoothness() {
  const LeaderProblemSetup& st = p.setup_;
  const auto& Lim = st.limits;
  const int base = p.goalConstraintIndex() + 3;
  const double relax[3] = {Lim.vt_max, 2 * Lim.vn_max, 2 * Lim.omega_max};
  for (int j = 0; j < p.numElements(); ++j) {
    double sum = 0.0;
    for (int q = 0; q < 3; ++q) sum += relax[q] * (lam[base + 6 * j + 2 * q] + lam[base + 6 * j + 2 * q + 1]);
    const int a = kElementVars * j + kAlpha;
    H(a, a) += sum * indicatorSecond(x[a]);
  }
  const double ws = 2.0 * sigma * st.settings.weights.smoothness;
  for (int j = 1; j < p.numElements(); ++j)
    for (int v : {kVt, kVn, kOmega, kDt}) {
      const int c = kElementVars * j + v, b = c - kElementVars;
      H(c, c) += ws;
      H(b, b) += ws;
      H(c, b) -= ws;
      H(b, c) -= ws;
    }
}

// Evaluation with derivatives (the chain's factors, the rows' soft-min entries), then the parts
// above; the rank-one updates filled the lower triangle only, so it is mirrored last.
void LeaderHessianSweep::run() {
  p.evaluate(x, true, w.eval, w.data);
  const int n = p.numVariables();
  if (!std::isfinite(w.eval.f)) {
    H.setConstant(n, n, std::numeric_limits<double>::quiet_NaN());
    return;
  }
  reset();
  leaderQueries();
  obstacleRows();
  penaltyTerm();
  if (p.num_formation_rows_ > 0) formationRows();
  positionRows();
  for (int j = p.numElements() - 1; j >= 0; --j) sweepElement(j);
  elementTerms();
  accelerationAndSmoothness();
  H.triangularView<Eigen::StrictlyUpper>() = H.transpose();
}

bool LeaderProblem::lagrangianHessian(const Eigen::VectorXd& x, double sigma, const Eigen::VectorXd& lambda,
                                      Eigen::MatrixXd& hessian) const {
  if (setup_.settings.samples_per_element < 1) return false;  // the sweep's element ends are samples
  LeaderHessianWork& w = hessianWork();
  LeaderHessianSweep sweep{*this, w, w.data, sigma, lambda, hessian, x};
  sweep.run();
  return true;
}

}  // namespace vleader
