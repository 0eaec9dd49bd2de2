#pragma once
// What one evaluation of a LeaderProblem writes (internal to planner/): the samples and their
// Jacobian factors, the soft-min entries of the rows, the smooth maximum's weights. The problem
// itself stays read-only during an evaluation, so any number of threads may evaluate it at
// once, each with its own LeaderData (LeaderProblem::createData, leader_problem.hpp).
//
// Every buffer is rewritten (or cleared) at the start of each evaluation before it is read:
// nothing carries from one evaluation to the next, so one object may serve evaluations of
// different problems in turn. Buffers only grow: the solver evaluates thousands of times, and
// fresh rows per distance query were most of its cost.

#include <Eigen/Core>
#include <vector>

#include "trajectory_chain.hpp"

namespace vleader {

struct LeaderData {
  struct SoftMinEntry {
    Eigen::Vector3d gradient;  ///< d distance / d position at the sample
    double distance;
    double weight;  ///< e^{−k(d − d_min)}
    int sample;     ///< the sample it was queried at; −1 − j: element j's start after its migration
  };
  /// Formation rows' soft-min entries: a follower's desired position near one obstacle at one
  /// sample; λ = d clearance / d(x, y, z, yaw) of the sample, dA = d clearance / d Σα.
  struct FormationEntry {
    double lam[4];
    double dA;
    double distance;
    double weight;  ///< e^{−k(d − d_min)}, written by the row's soft minimum
    int sample;
    int obstacle;  ///< the obstacle queried (the exact Hessian queries it again, leader_hessian.cpp)
  };

  TrajectoryChain chain;              ///< the leader's samples (sample 0: the start)
  /// Each Jpost(j) row by row at postOffset(j) (4 rows of 5j + 1): LeaderProblem::applyPost's
  /// pass then reads four contiguous rows, which the compiler vectorises.
  std::vector<double> post_rows;
  /// Each sample's propagate Jacobian (TrajectoryChain::jp) row by row, 32 per sample (4 rows of
  /// 8): LeaderProblem::covector's eight sums then vectorise.
  std::vector<double> jp_rows;
  std::vector<double> u;              ///< 4 per element: Σ J4ᵀλ of its samples
  std::vector<double> row;            ///< n: one gradient being assembled
  std::vector<SoftMinEntry> entries;  ///< row r's at row_entry_begin_[r] .. + row_count[r]
  std::vector<int> row_count;
  /// Σ e^{k p} dp/dc · dc/d(x, y, z, yaw) of the penalised points per sample (4 per sample):
  /// chained with the sample's Jacobian once at the end, when the smooth maximum's Σ is known.
  std::vector<double> sample_weight;
  std::vector<double> alpha_weight;  ///< same for the followers' Σα dependence, per element
  std::vector<std::vector<FormationEntry>> formation_entries;  ///< per formation row
};

}  // namespace vleader
