// bench_false_registrations: how false loop closures break the map, with and without SLAM's
// screening (a χ² test of each registration against the current estimate, then a Cauchy loss).
//
//   bench_false_registrations [--scenario=basin-band | --scenario_file=F] [--strategy=det]
//                             [--rates=0,0.05,0.1,0.2] [--seeds=1,2,3] [--json=OUT]
//
// For every rate of false matches among the successful registrations, and screening off and on,
// it runs the survey over the seeds and prints the medians of the final trajectory error (RMS of
// the final estimate's positions against the truth), of the loop closures SLAM added and how many
// of them were false, and of the registrations the screening refused, and how many runs broke
// (SLAM stopped with an error: the map became singular); the medians are over the runs that
// finished. Same seed, same survey up
// to the registrations: the rate draws only where it is > 0.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cstdio>
#include <string>
#include <vector>

#include "oasis/support/flag_lists.h"
#include "oasis/support/json_writer.h"
#include "oasis/survey/scenario_choice.h"
#include "oasis/survey/survey_output.h"
#include "oasis/survey/survey_simulator.h"
#include "oasis/support/program.h"

DEFINE_string(scenario, "", "built-in scenario (default basin-band)");
DEFINE_string(scenario_file, "", "a scenario file instead of --scenario");
DEFINE_string(strategy, "det", "open-loop, det, pdn or proposed (det closes the most loops)");
DEFINE_string(rates, "0,0.05,0.1,0.2", "false-match rates among successful registrations");
DEFINE_string(seeds, "1,2,3", "seeds");
DEFINE_string(json, "", "write the table here (JSON)");

namespace oasis::benchmarks {
namespace {

using survey::SurveySummary;


struct Row {
  double rate = 0.0;
  bool screened = false;
  SurveySummary median;
  int broken = 0;  // runs SLAM could not finish
};

int Main() {
  auto scenario = survey::ChooseScenario(FLAGS_scenario, FLAGS_scenario_file, "basin-band");
  if (!scenario.ok()) return FailProgram(1, scenario.status());
  const auto strategy = survey::ParseStrategy(FLAGS_strategy);
  if (!strategy.ok()) return FailProgram(1, strategy.status().WithContext("--strategy"));
  const auto rates = ParseNumberListFlag(FLAGS_rates, "rates");
  if (!rates.ok()) return FailProgram(1, rates.status());
  const auto seeds = ParseSeedList(FLAGS_seeds, "seeds");
  if (!seeds.ok()) return FailProgram(1, seeds.status());
  if (seeds->empty()) return FailProgram(1, InvalidArgumentError("--seeds is empty"));

  std::vector<Row> rows;
  for (double rate : *rates) {
    for (int screened = 0; screened <= 1; ++screened) {
      survey::Scenario variant = *scenario;
      variant.false_registration_rate = rate;
      variant.screen_registrations = screened;
      if (const Status valid = variant.Validate(); !valid.ok()) return FailProgram(1, valid);
      std::vector<SurveySummary> summaries;
      int broken = 0;
      for (unsigned seed : *seeds) {
        auto simulator = survey::SurveySimulator::Create(variant, *strategy, seed);
        if (!simulator.ok()) return FailProgram(1, simulator.status());
        const auto result = (*simulator)->Run();
        if (!result.ok()) {  // the map broke so badly that SLAM could not go on
          std::fprintf(stderr, "  rate %.2f, screening %s, seed %u: broken: %s\n", rate,
                       screened ? "on" : "off", seed, result.status().ToString().c_str());
          ++broken;
          continue;
        }
        summaries.push_back(result->Summarize());
        const SurveySummary& s = summaries.back();
        std::fprintf(stderr, "  rate %.2f, screening %s, seed %u: RMSE %.3f m, %d closures (%d false), %d refused\n",
                     rate, screened ? "on" : "off", seed, s.final_rmse_m, s.loop_closures,
                     s.false_loop_closures, s.rejected_registrations);
      }
      rows.push_back({rate, screened == 1, survey::MedianSummary(summaries), broken});  // NaN medians if none finished
    }
  }

  std::printf("%s, %s, medians over seeds %s\n", scenario->name.c_str(), FLAGS_strategy.c_str(),
              FLAGS_seeds.c_str());
  std::printf("%6s %10s %12s %9s %7s %8s %8s\n", "rate", "screening", "final_rmse_m", "closures",
              "false", "refused", "broken");
  for (size_t r = 0; r < rows.size(); ++r) {
    const Row& row = rows[r];
    std::printf("%6.2f %10s %12.3f %9d %7d %8d %5d/%zu\n", row.rate, row.screened ? "on" : "off",
                row.median.final_rmse_m, row.median.loop_closures, row.median.false_loop_closures,
                row.median.rejected_registrations, row.broken, seeds->size());
  }
  std::printf("(broken: runs SLAM could not finish, its map singular; the medians are over the "
              "runs that finished)\n");
  if (!FLAGS_json.empty()) {
    JsonWriter json;
    json.BeginObject().Key("scenario").String(scenario->name).Key("strategy").String(FLAGS_strategy)
        .Key("rows").BeginArray();
    for (const Row& row : rows) {
      json.BeginObject().Key("rate").Double(row.rate).Key("screening").Bool(row.screened)
          .Key("broken_runs").Int(row.broken).Key("median");
      json.BeginObject();
      survey::WriteSummaryFields(row.median, &json);
      json.EndObject().EndObject();
    }
    json.EndArray().EndObject();
    const Status written = json.WriteFile(FLAGS_json);
    if (!written.ok()) return FailProgram(1, written);
  }
  return 0;
}

}  // namespace
}  // namespace oasis::benchmarks

int main(int argc, char** argv) {
  oasis::InitProgram(&argc, &argv, "bench_false_registrations [--scenario=basin-band] [--rates=0,0.05,0.1,0.2]");
  return oasis::benchmarks::Main();
}
