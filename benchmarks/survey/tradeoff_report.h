// The report of a bench_tradeoff sweep, from its runs (all shards'): per point the medians over the
// paired seeds and the CPU time; the JSON, a table and how the proposed
// front compares with the baselines' default points.
#pragma once

#include <string>
#include <vector>

#include "oasis/base/status.h"
#include "tradeoff_sweep.h"

namespace oasis::benchmarks {

struct TradeoffPointResult {
  std::string strategy;
  std::string setting;
  bool is_default = false;
  double cpu_seconds = 0.0;  // summed over the point's runs
  // Medians over the seeds.
  double path_length_m = 0.0;
  double exploration_mean_uncertainty_fraction = 0.0;
  double exploration_max_uncertainty_fraction = 0.0;
  double final_uncertainty_fraction = 0.0;
  double final_rmse_m = 0.0;
  std::vector<TradeoffRun> runs;
};

// The points in sweep order. InvalidArgument when the runs disagree on a point's strategy,
// setting or default, or a point lacks a seed's run.
StatusOr<std::vector<TradeoffPointResult>> SummarizePoints(const SweepHeader& header,
                                                           const std::vector<TradeoffRun>& runs);

// {"scenario", "threshold_m_rad", "iterations", "budget_ms", "imagery", "seeds", "strategies":
// {NAME: [{"setting", "default", "cpu_seconds", "median": {…}, "runs": […]}]}}.
std::string TradeoffJson(const SweepHeader& header, const std::vector<TradeoffPointResult>& points);

// The table of points, then the comparisons the fronts are judged by: the proposed front's mean
// U at PDN's and at DET's default path length (linear between its points, sorted by length)
// over theirs, and any baseline point both shorter and lower than the proposed default by 2 %.
std::string TradeoffTable(const std::vector<TradeoffPointResult>& points);

}  // namespace oasis::benchmarks
