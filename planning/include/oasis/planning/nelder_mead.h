// Nelder–Mead minimization in a box (reflection 1, expansion 2, contraction ½, shrink ½; Nelder &
// Mead 1965), for small smooth problems such as fitting the saliency GP's hyperparameters.
//
// Every vertex is clamped to [lower, upper]. Only the dimensions with step[d] > 0 move; the first
// simplex is `start` and `start` + step[d] e_d for each of them (− step[d] where that would leave
// the box). It stops when the simplex spans less than `tolerance` in every moving dimension, or
// before a step whose evaluations the budget can no longer pay for.
#pragma once

#include <functional>

#include <Eigen/Core>

#include "oasis/base/status.h"

namespace oasis {

struct NelderMeadOptions {
  int max_evaluations = 100;  // cost evaluations after the start's, ≥ 0
  double tolerance = 1e-3;    // largest extent of the simplex at which it stops, > 0
};

struct NelderMeadResult {
  Eigen::VectorXd best;     // the best vertex seen (the start if nothing was better)
  double best_cost = 0.0;
  int evaluations = 0;      // of `cost`, the start's not counted
};

// `cost` may fail: its error is returned. `start_cost` is cost(start), already known.
// InvalidArgument when the vectors' sizes differ or lower > upper.
StatusOr<NelderMeadResult> MinimizeNelderMead(
    const std::function<StatusOr<double>(const Eigen::VectorXd&)>& cost,
    const Eigen::VectorXd& start, double start_cost, const Eigen::VectorXd& step,
    const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, const NelderMeadOptions& options);

}  // namespace oasis
