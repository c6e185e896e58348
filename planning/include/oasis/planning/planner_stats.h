// What a planning event did (the paper's Table 3 columns, plus the roadmap's size).
#pragma once

#include <string>

namespace oasis {

enum class PlanAction { kExplore, kRevisit };
const char* ToString(PlanAction action);  // "explore" / "revisit"

struct PlannerStats {
  long long candidates_propagated = 0;  // PropagatePath calls
  long long candidates_processed = 0;   // queue pops
  int iterations = 0;                   // sampling iterations
  int vertices = 0;
  int edges = 0;
  double total_seconds = 0.0;           // steady clock, the whole event
  double seconds_to_best = 0.0;         // until the selected path was found
  // The sampling iteration that found it, counted from 1 (0 when exploring): unlike the
  // seconds, the same on every machine for the same seed.
  int iterations_to_best = 0;
  // Where the event's time went (steady clock): Setup (the snapshot's factorization), the
  // roadmap's edges (link proposals and their information), the prior covariances of the
  // keyframes the edges register with, and the candidates' evaluations. Setup is not part of
  // total_seconds.
  double setup_seconds = 0.0;
  double edge_seconds = 0.0;
  double keyframe_covariance_seconds = 0.0;
  double evaluation_seconds = 0.0;
  PlanAction action = PlanAction::kExplore;
  double predicted_uncertainty = 0.0;   // U at the end of the selected path
  double predicted_length = 0.0;        // metres, the selected path

  // "revisit: U 3.1e-05 over 12.5 m; 812 propagated, 640 processed, 40 iterations, 0.84 s
  // (best after 0.31 s)".
  std::string ToString() const;
};

}  // namespace oasis
