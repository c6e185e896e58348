#include "tradeoff_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "oasis/support/json_writer.h"
#include "oasis/survey/survey_output.h"

namespace oasis::benchmarks {
namespace {

const char* const kStrategies[] = {"open-loop", "det", "pdn", "proposed"};

// The median of one figure over a point's runs.
double MedianOf(const std::vector<TradeoffRun>& runs, double TradeoffRun::*figure) {
  std::vector<double> values;
  for (const TradeoffRun& run : runs) values.push_back(run.*figure);
  return survey::Median(values);
}

void WriteFigures(const TradeoffRun& r, JsonWriter* json) {
  json->Key("path_length_m").Double(r.path_length_m);
  json->Key("exploration_mean_uncertainty_fraction").Double(r.exploration_mean_uncertainty_fraction);
  json->Key("exploration_max_uncertainty_fraction").Double(r.exploration_max_uncertainty_fraction);
  json->Key("final_uncertainty_fraction").Double(r.final_uncertainty_fraction);
  json->Key("final_rmse_m").Double(r.final_rmse_m);
}

TradeoffRun MediansAsRun(const TradeoffPointResult& p) {
  TradeoffRun medians;
  medians.path_length_m = p.path_length_m;
  medians.exploration_mean_uncertainty_fraction = p.exploration_mean_uncertainty_fraction;
  medians.exploration_max_uncertainty_fraction = p.exploration_max_uncertainty_fraction;
  medians.final_uncertainty_fraction = p.final_uncertainty_fraction;
  medians.final_rmse_m = p.final_rmse_m;
  return medians;
}

// A strategy's points sorted by path length: its front.
std::vector<const TradeoffPointResult*> FrontOf(const std::vector<TradeoffPointResult>& points,
                                                const std::string& strategy) {
  std::vector<const TradeoffPointResult*> front;
  for (const TradeoffPointResult& p : points) {
    if (p.strategy == strategy) front.push_back(&p);
  }
  std::sort(front.begin(), front.end(), [](const TradeoffPointResult* a, const TradeoffPointResult* b) {
    return a->path_length_m < b->path_length_m;
  });
  return front;
}

const TradeoffPointResult* DefaultOf(const std::vector<TradeoffPointResult>& points, const std::string& strategy) {
  for (const TradeoffPointResult& p : points) {
    if (p.strategy == strategy && p.is_default) return &p;
  }
  return nullptr;
}

// The front's mean U at a path length, linear between its points; NaN outside its range.
double MeanUncertaintyAt(const std::vector<const TradeoffPointResult*>& front, double length) {
  for (size_t k = 0; k + 1 < front.size(); ++k) {
    const double x0 = front[k]->path_length_m, x1 = front[k + 1]->path_length_m;
    if (length < x0 || length > x1) continue;
    const double y0 = front[k]->exploration_mean_uncertainty_fraction;
    const double y1 = front[k + 1]->exploration_mean_uncertainty_fraction;
    return x1 > x0 ? y0 + (y1 - y0) * (length - x0) / (x1 - x0) : std::min(y0, y1);
  }
  if (front.size() == 1 && front[0]->path_length_m == length) {
    return front[0]->exploration_mean_uncertainty_fraction;
  }
  return std::nan("");
}

}  // namespace

StatusOr<std::vector<TradeoffPointResult>> SummarizePoints(const SweepHeader& header,
                                                           const std::vector<TradeoffRun>& runs) {
  std::map<int, TradeoffPointResult> by_point;
  for (const TradeoffRun& run : runs) {
    auto [it, inserted] = by_point.try_emplace(run.point);
    TradeoffPointResult& p = it->second;
    if (inserted) {
      p.strategy = run.strategy;
      p.setting = run.setting;
      p.is_default = run.is_default;
    } else if (p.strategy != run.strategy || p.setting != run.setting || p.is_default != run.is_default) {
      return InvalidArgumentError("run " + std::to_string(run.index) + " disagrees with point " +
                                  std::to_string(run.point) + "'s strategy, setting or default");
    }
    p.runs.push_back(run);
    p.cpu_seconds += run.cpu_seconds;
  }
  std::vector<TradeoffPointResult> points;
  for (auto& [index, p] : by_point) {
    if (p.runs.size() != header.seeds.size()) {
      return InvalidArgumentError("point " + std::to_string(index) + " (" + p.strategy + " " + p.setting + ") has " +
                                  std::to_string(p.runs.size()) + " runs for " +
                                  std::to_string(header.seeds.size()) + " seeds");
    }
    p.path_length_m = MedianOf(p.runs, &TradeoffRun::path_length_m);
    p.exploration_mean_uncertainty_fraction = MedianOf(p.runs, &TradeoffRun::exploration_mean_uncertainty_fraction);
    p.exploration_max_uncertainty_fraction = MedianOf(p.runs, &TradeoffRun::exploration_max_uncertainty_fraction);
    p.final_uncertainty_fraction = MedianOf(p.runs, &TradeoffRun::final_uncertainty_fraction);
    p.final_rmse_m = MedianOf(p.runs, &TradeoffRun::final_rmse_m);
    points.push_back(std::move(p));
  }
  return points;
}

std::string TradeoffJson(const SweepHeader& header, const std::vector<TradeoffPointResult>& points) {
  JsonWriter json;
  json.BeginObject().Key("scenario").String(header.scenario).Key("threshold_m_rad").Double(header.threshold_m_rad);
  json.Key("iterations").Int(header.iterations).Key("budget_ms").Double(header.budget_ms);
  json.Key("imagery").String(header.imagery);
  json.Key("seeds").BeginArray();
  for (unsigned seed : header.seeds) json.Int(seed);
  json.EndArray().Key("strategies").BeginObject();
  for (const char* strategy : kStrategies) {
    json.Key(strategy).BeginArray();
    for (const TradeoffPointResult& p : points) {
      if (p.strategy != strategy) continue;
      json.BeginObject().Key("setting").String(p.setting).Key("default").Bool(p.is_default);
      json.Key("cpu_seconds").Double(p.cpu_seconds).Key("median").BeginObject();
      WriteFigures(MediansAsRun(p), &json);
      json.EndObject().Key("runs").BeginArray();
      for (const TradeoffRun& r : p.runs) {
        json.BeginObject().Key("seed").Int(r.seed);
        WriteFigures(r, &json);
        json.Key("cpu_seconds").Double(r.cpu_seconds).EndObject();
      }
      json.EndArray().EndObject();
    }
    json.EndArray();
  }
  json.EndObject().EndObject();
  return json.str() + "\n";
}

std::string TradeoffTable(const std::vector<TradeoffPointResult>& points) {
  std::string text;
  char line[256];
  std::snprintf(line, sizeof(line), "%-10s %-16s %3s %9s %8s %8s %8s %8s %9s\n", "strategy", "setting", "def",
                "path m", "mean U", "max U", "final U", "rmse m", "cpu s");
  text += line;
  for (const TradeoffPointResult& p : points) {
    std::snprintf(line, sizeof(line), "%-10s %-16s %3s %9.1f %8.3f %8.3f %8.3f %8.3f %9.1f\n", p.strategy.c_str(),
                  p.setting.c_str(), p.is_default ? "*" : "", p.path_length_m, p.exploration_mean_uncertainty_fraction,
                  p.exploration_max_uncertainty_fraction, p.final_uncertainty_fraction, p.final_rmse_m,
                  p.cpu_seconds);
    text += line;
  }
  text += "(medians over the seeds; U as a fraction of U_upper while exploring; *: the scenario's own setting; "
          "cpu s: summed over the point's runs)\n";

  const std::vector<const TradeoffPointResult*> proposed = FrontOf(points, "proposed");
  for (const char* baseline : {"pdn", "det"}) {
    const TradeoffPointResult* b = DefaultOf(points, baseline);
    if (b == nullptr) continue;
    const double at = MeanUncertaintyAt(proposed, b->path_length_m);
    if (std::isnan(at)) {
      std::snprintf(line, sizeof(line), "proposed front at %s's default path (%.1f m): outside its range %.1f-%.1f m\n",
                    baseline, b->path_length_m, proposed.empty() ? 0.0 : proposed.front()->path_length_m,
                    proposed.empty() ? 0.0 : proposed.back()->path_length_m);
    } else {
      std::snprintf(line, sizeof(line), "proposed front at %s's default path (%.1f m): mean U %.3f = %.3f x %s's %.3f\n",
                    baseline, b->path_length_m, at, at / b->exploration_mean_uncertainty_fraction, baseline,
                    b->exploration_mean_uncertainty_fraction);
    }
    text += line;
  }
  const TradeoffPointResult* chosen = DefaultOf(points, "proposed");
  if (chosen != nullptr) {
    int dominating = 0;
    for (const TradeoffPointResult& p : points) {
      if (p.strategy == "proposed") continue;
      if (p.path_length_m <= 0.98 * chosen->path_length_m &&
          p.exploration_mean_uncertainty_fraction <= 0.98 * chosen->exploration_mean_uncertainty_fraction) {
        std::snprintf(line, sizeof(line), "  %s %s is shorter and lower than the proposed default by >= 2%%\n",
                      p.strategy.c_str(), p.setting.c_str());
        text += line;
        ++dominating;
      }
    }
    std::snprintf(line, sizeof(line), "baseline points both shorter and lower than the proposed default (%s) by >= 2%%: %d\n",
                  chosen->setting.c_str(), dominating);
    text += line;
  }
  return text;
}

}  // namespace oasis::benchmarks
