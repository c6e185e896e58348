#include "tradeoff_sweep.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "oasis/base/number_text.h"
#include "oasis/support/flag_lists.h"

namespace oasis::benchmarks {
namespace {

using survey::Scenario;
using survey::Strategy;

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

// The points of one strategy: one per distinct value, then the scenario's own when missing.
// `field(scenario)` is the knob's field in a scenario.
template <typename T, typename Field>
Status AddPoints(Strategy strategy, const char* knob, const std::vector<T>& values, Field field,
                 const Scenario& scenario, std::vector<TradeoffPoint>* points) {
  Scenario own = scenario;
  const T default_value = field(own);
  std::vector<T> distinct;
  for (T value : values) {
    if (std::find(distinct.begin(), distinct.end(), value) == distinct.end()) distinct.push_back(value);
  }
  if (std::find(distinct.begin(), distinct.end(), default_value) == distinct.end()) {
    distinct.push_back(default_value);
  }
  for (T value : distinct) {
    TradeoffPoint point;
    point.strategy = strategy;
    point.setting = std::string(knob) + "=" + Number(static_cast<double>(value));
    point.is_default = value == default_value;
    point.scenario = scenario;
    field(point.scenario) = value;
    OASIS_RETURN_IF_ERROR(point.scenario.Validate());
    points->push_back(std::move(point));
  }
  return Status::Ok();
}

const char* const kColumns =
    "run,point,strategy,setting,default,seed,path_length_m,exploration_mean_uncertainty_fraction,"
    "exploration_max_uncertainty_fraction,final_uncertainty_fraction,final_rmse_m,cpu_seconds";

std::string SeedText(const std::vector<unsigned>& seeds) {
  std::string text;
  for (size_t i = 0; i < seeds.size(); ++i) text += (i > 0 ? "," : "") + std::to_string(seeds[i]);
  return text;
}

// Header lines without the shard, which shards of one sweep differ in.
std::string SweepIdentity(const SweepHeader& h) {
  std::ostringstream text;
  text << "scenario=" << h.scenario << "\nthreshold_m_rad=" << ExactNumber(h.threshold_m_rad)
       << "\niterations=" << h.iterations << "\nbudget_ms=" << ExactNumber(h.budget_ms) << "\nimagery=" << h.imagery
       << "\nseeds=" << SeedText(h.seeds) << "\nruns=" << h.total_runs << "\n";
  return text.str();
}

bool ParseDouble(const std::string& text, double* value) {
  const std::optional<double> number = ParseNumber(text);
  if (number.has_value()) *value = *number;
  return number.has_value();
}

bool ParseInt(const std::string& text, long* value) {
  const std::optional<std::int64_t> number = ParseInteger64(text);
  if (number.has_value()) *value = static_cast<long>(*number);
  return number.has_value();
}

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

StatusOr<TradeoffRun> ParseRunLine(const std::string& line) {
  const std::vector<std::string> f = SplitFields(line);
  if (f.size() != 12) return InvalidArgumentError("expected 12 fields, got " + std::to_string(f.size()));
  TradeoffRun run;
  long index = 0, point = 0, is_default = 0, seed = 0;
  double* numbers[] = {&run.path_length_m, &run.exploration_mean_uncertainty_fraction,
                       &run.exploration_max_uncertainty_fraction, &run.final_uncertainty_fraction,
                       &run.final_rmse_m, &run.cpu_seconds};
  if (!ParseInt(f[0], &index) || !ParseInt(f[1], &point) || !ParseInt(f[4], &is_default) ||
      !ParseInt(f[5], &seed) || index < 0 || point < 0 || seed < 0 || (is_default != 0 && is_default != 1)) {
    return InvalidArgumentError("run, point, default or seed is not a valid integer");
  }
  for (int k = 0; k < 6; ++k) {
    if (!ParseDouble(f[6 + k], numbers[k])) return InvalidArgumentError("'" + f[6 + k] + "' is not a number");
  }
  run.index = static_cast<int>(index);
  run.point = static_cast<int>(point);
  run.strategy = f[2];
  run.setting = f[3];
  run.is_default = is_default == 1;
  run.seed = static_cast<unsigned>(seed);
  return run;
}

}  // namespace

StatusOr<std::vector<TradeoffPoint>> SweepPoints(const Scenario& scenario, const SweepLists& lists) {
  std::vector<TradeoffPoint> points;
  TradeoffPoint open_loop;
  open_loop.is_default = true;
  open_loop.scenario = scenario;
  points.push_back(open_loop);
  OASIS_RETURN_IF_ERROR(AddPoints(Strategy::kDeterministic, "det_every", lists.det_every,
                                  [](Scenario& s) -> int& { return s.det_every; },
                                  scenario, &points)
                            .WithContext("--det_every"));
  OASIS_RETURN_IF_ERROR(AddPoints(Strategy::kPdn, "pdn_trigger", lists.pdn_triggers,
                                  [](Scenario& s) -> double& { return s.pdn_trigger; },
                                  scenario, &points)
                            .WithContext("--pdn_triggers"));
  OASIS_RETURN_IF_ERROR(
      AddPoints(Strategy::kProposed, "alpha", lists.alphas,
                [](Scenario& s) -> double& { return s.active_slam.planner.alpha; }, scenario, &points)
          .WithContext("--alphas"));
  return points;
}

StatusOr<Shard> ParseShard(const std::string& text) {
  const size_t slash = text.find('/');
  long index = 0, count = 0;
  if (slash == std::string::npos || !ParseInt(text.substr(0, slash), &index) ||
      !ParseInt(text.substr(slash + 1), &count) || index < 1 || count < 1 || index > count || count > 1000000) {
    return InvalidArgumentError("--shard: '" + text + "' is not K/N with 1 <= K <= N");
  }
  return Shard{static_cast<int>(index), static_cast<int>(count)};
}

std::string RunFileText(const SweepHeader& header, const std::vector<TradeoffRun>& runs) {
  std::ostringstream text;
  text << "# bench_tradeoff runs (merge shards with bench_tradeoff --merge DIR...)\n" << SweepIdentity(header)
       << "shard=" << header.shard.index << "/" << header.shard.count << "\n"
       << kColumns << "\n";
  for (const TradeoffRun& r : runs) {
    text << r.index << "," << r.point << "," << r.strategy << "," << r.setting << "," << (r.is_default ? 1 : 0)
         << "," << r.seed << "," << ExactNumber(r.path_length_m) << "," << ExactNumber(r.exploration_mean_uncertainty_fraction)
         << "," << ExactNumber(r.exploration_max_uncertainty_fraction) << "," << ExactNumber(r.final_uncertainty_fraction)
         << "," << ExactNumber(r.final_rmse_m) << "," << ExactNumber(r.cpu_seconds) << "\n";
  }
  return text.str();
}

Status ReadRunFile(const std::string& path, SweepHeader* header, std::vector<TradeoffRun>* runs) {
  std::ifstream in(path);
  if (!in) return InvalidArgumentError(path + ": cannot open the run file");
  *header = SweepHeader();
  runs->clear();
  std::string line;
  int number = 0;
  bool in_runs = false;
  auto bad = [&](const std::string& what) {
    return InvalidArgumentError(path + ":" + std::to_string(number) + ": " + what);
  };
  std::vector<std::string> keys_seen;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (in_runs) {
      StatusOr<TradeoffRun> run = ParseRunLine(line);
      if (!run.ok()) return bad(run.status().message());
      runs->push_back(*std::move(run));
      continue;
    }
    if (line == kColumns) {
      in_runs = true;
      continue;
    }
    const size_t equals = line.find('=');
    if (equals == std::string::npos) return bad("expected key=value or the column line, got '" + line + "'");
    const std::string key = line.substr(0, equals), value = line.substr(equals + 1);
    keys_seen.push_back(key);
    long integer = 0;
    if (key == "scenario") {
      header->scenario = value;
    } else if (key == "imagery") {
      header->imagery = value;
    } else if (key == "threshold_m_rad" || key == "budget_ms") {
      if (!ParseDouble(value, key == "budget_ms" ? &header->budget_ms : &header->threshold_m_rad)) {
        return bad(key + " '" + value + "' is not a number");
      }
    } else if (key == "iterations" || key == "runs") {
      if (!ParseInt(value, &integer) || integer < 0) return bad(key + " '" + value + "' is not a count");
      (key == "runs" ? header->total_runs : header->iterations) = static_cast<int>(integer);
    } else if (key == "seeds") {
      StatusOr<std::vector<unsigned>> seeds = ParseSeedList(value, "seeds");
      if (!seeds.ok()) return bad(seeds.status().message());
      header->seeds = *seeds;
    } else if (key == "shard") {
      StatusOr<Shard> shard = ParseShard(value);
      if (!shard.ok()) return bad(shard.status().message());
      header->shard = *shard;
    } else {
      return bad("unknown key '" + key + "'");
    }
  }
  if (!in_runs) return InvalidArgumentError(path + ": no run lines (the column line is missing)");
  for (const char* key : {"scenario", "threshold_m_rad", "iterations", "budget_ms", "imagery", "seeds", "runs", "shard"}) {
    if (std::find(keys_seen.begin(), keys_seen.end(), key) == keys_seen.end()) {
      return InvalidArgumentError(path + ": the header lacks '" + key + "'");
    }
  }
  for (const TradeoffRun& run : *runs) {
    if (run.index >= header->total_runs || !header->shard.Holds(run.index)) {
      return InvalidArgumentError(path + ": run " + std::to_string(run.index) + " is not one of shard " +
                                  std::to_string(header->shard.index) + "/" + std::to_string(header->shard.count) +
                                  "'s " + std::to_string(header->total_runs) + " runs");
    }
  }
  return Status::Ok();
}

Status MergeRunFiles(const std::vector<std::string>& paths, SweepHeader* header, std::vector<TradeoffRun>* runs) {
  if (paths.empty()) return InvalidArgumentError("--merge: no run files given");
  runs->clear();
  std::vector<std::string> shard_files;
  for (size_t f = 0; f < paths.size(); ++f) {
    SweepHeader file_header;
    std::vector<TradeoffRun> file_runs;
    OASIS_RETURN_IF_ERROR(ReadRunFile(paths[f], &file_header, &file_runs));
    if (f == 0) {
      *header = file_header;
      shard_files.assign(file_header.shard.count, "");
    } else if (SweepIdentity(file_header) != SweepIdentity(*header) ||
               file_header.shard.count != header->shard.count) {
      return InvalidArgumentError(paths[f] + ": not a shard of the same sweep as " + paths[0]);
    }
    std::string& holder = shard_files[file_header.shard.index - 1];
    if (!holder.empty()) {
      return InvalidArgumentError(paths[f] + ": shard " + std::to_string(file_header.shard.index) +
                                  " is also in " + holder);
    }
    holder = paths[f];
    runs->insert(runs->end(), file_runs.begin(), file_runs.end());
  }
  for (size_t k = 0; k < shard_files.size(); ++k) {
    if (shard_files[k].empty()) {
      return InvalidArgumentError("--merge: shard " + std::to_string(k + 1) + "/" +
                                  std::to_string(shard_files.size()) + " is missing");
    }
  }
  std::sort(runs->begin(), runs->end(), [](const TradeoffRun& a, const TradeoffRun& b) { return a.index < b.index; });
  for (int i = 0; i < static_cast<int>(runs->size()); ++i) {
    if ((*runs)[i].index != i) {
      return InvalidArgumentError("--merge: run " + std::to_string(i) + " is missing or repeated");
    }
  }
  if (static_cast<int>(runs->size()) != header->total_runs) {
    return InvalidArgumentError("--merge: " + std::to_string(runs->size()) + " runs of " +
                                std::to_string(header->total_runs));
  }
  header->shard = Shard{};
  return Status::Ok();
}

}  // namespace oasis::benchmarks
