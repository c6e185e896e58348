// The sweep behind bench_tradeoff: which runs it makes (each strategy's own knob over a list of
// settings, on paired seeds), how they are split into shards, and the run file a shard writes so
// that shards run anywhere can be merged into the report the whole sweep would have made.
#pragma once

#include <string>
#include <vector>

#include "oasis/base/status.h"
#include "oasis/survey/scenario.h"
#include "oasis/survey/strategy.h"

namespace oasis::benchmarks {

// One setting of one strategy: the scenario with that strategy's knob set.
struct TradeoffPoint {
  survey::Strategy strategy = survey::Strategy::kOpenLoop;
  std::string setting;       // "alpha=0.9", "pdn_trigger=1", "det_every=2"; "" for open-loop
  bool is_default = false;   // the scenario's own setting
  survey::Scenario scenario;
};

struct SweepLists {
  std::vector<double> alphas;        // the proposed planner's α
  std::vector<double> pdn_triggers;  // PDN's trigger, fractions of U_upper
  std::vector<int> det_every;        // DET's retrace period, tracklines
};

// Open-loop once, then DET, PDN and proposed over their lists, in list order with repeats
// dropped. Each strategy's scenario setting is its default point: marked where a list has it,
// appended where it does not. InvalidArgument naming the list and value of a setting the
// scenario refuses (α outside [0, 1], a trigger ≤ 0, a period < 1).
StatusOr<std::vector<TradeoffPoint>> SweepPoints(const survey::Scenario& scenario, const SweepLists& lists);

// One point's run on one seed: the figures the report needs.
struct TradeoffRun {
  int index = 0;  // point · (number of seeds) + the seed's position in the list
  int point = 0;
  std::string strategy;
  std::string setting;
  bool is_default = false;
  unsigned seed = 0;
  double path_length_m = 0.0;
  double exploration_mean_uncertainty_fraction = 0.0;
  double exploration_max_uncertainty_fraction = 0.0;
  double final_uncertainty_fraction = 0.0;
  double final_rmse_m = 0.0;
  double cpu_seconds = 0.0;  // CPU time of the thread that ran it
};

// Shard K of N (1 ≤ K ≤ N) makes the runs whose index is K − 1 modulo N.
struct Shard {
  int index = 1;
  int count = 1;
  bool Holds(int run_index) const { return run_index % count == index - 1; }
};
// "K/N". InvalidArgument "--shard: '…' is not K/N with 1 <= K <= N".
StatusOr<Shard> ParseShard(const std::string& text);

// What identifies a sweep: shards of one sweep have equal headers but for `shard`.
struct SweepHeader {
  std::string scenario;
  double threshold_m_rad = 0.0;
  int iterations = 0;
  double budget_ms = 0.0;
  std::string imagery;
  std::vector<unsigned> seeds;
  int total_runs = 0;
  Shard shard;
};

// The run file of a shard: "key=value" header lines, then a CSV of its runs with every number
// written exactly (ExactNumber: the shortest text that reads back to the same double), so a merged sweep reports bit for bit what the whole one would.
std::string RunFileText(const SweepHeader& header, const std::vector<TradeoffRun>& runs);
// InvalidArgument naming the file and line of anything malformed.
Status ReadRunFile(const std::string& path, SweepHeader* header, std::vector<TradeoffRun>* runs);

// Joins shard files of one sweep: every header equal but for the shard, one file per shard
// 1…N, every run exactly once. InvalidArgument naming the file and what does not fit. Runs come
// out in index order.
Status MergeRunFiles(const std::vector<std::string>& paths, SweepHeader* header, std::vector<TradeoffRun>* runs);

}  // namespace oasis::benchmarks
