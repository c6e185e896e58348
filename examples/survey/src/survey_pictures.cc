#include "oasis/survey/survey_pictures.h"

#include <algorithm>
#include <filesystem>

#include "oasis/plot/figure.h"

namespace oasis::survey {
namespace {

// Map pictures sample the chart (grown by a margin) on cells of this size, metres.
constexpr double kMapMargin = 1.0;
constexpr double kMapCell = 0.1;

std::string In(const std::string& directory, const char* file) {
  return (std::filesystem::path(directory) / file).string();
}

plot::Grid ChartGrid(const World& world) {
  const Scenario& s = world.scenario();
  plot::Grid grid;
  grid.x0 = -kMapMargin;
  grid.y0 = -kMapMargin;
  grid.dx = grid.dy = kMapCell;
  grid.nx = static_cast<int>(std::ceil((s.length_u + 2 * kMapMargin) / kMapCell));
  grid.ny = static_cast<int>(std::ceil((s.length_v + 2 * kMapMargin) / kMapCell));
  grid.values.resize(static_cast<size_t>(grid.nx) * grid.ny);
  return grid;
}

Eigen::Vector2d CellCentre(const plot::Grid& grid, int i, int j) {
  return {grid.x0 + (i + 0.5) * grid.dx, grid.y0 + (j + 0.5) * grid.dy};
}

plot::Grid TrueSaliencyGrid(const World& world) {
  plot::Grid grid = ChartGrid(world);
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      const Eigen::Vector2d c = CellCentre(grid, i, j);
      grid.values[j * grid.nx + i] = world.TrueSaliency(c.x(), c.y());
    }
  }
  return grid;
}

StatusOr<plot::Grid> PredictedSaliencyGrid(const World& world, const SaliencyGp& saliency) {
  plot::Grid grid = ChartGrid(world);
  std::vector<Eigen::Vector3d> positions;
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      const Eigen::Vector2d c = CellCentre(grid, i, j);
      positions.push_back(world.PositionAt(c.x(), c.y()));
    }
  }
  std::vector<SaliencyPrediction> predictions;
  OASIS_RETURN_IF_ERROR(saliency.PredictBatch(positions, &predictions));
  for (size_t k = 0; k < predictions.size(); ++k) grid.values[k] = std::clamp(predictions[k].mean, 0.0, 1.0);
  return grid;
}

struct ChartTrack {
  std::vector<double> u, v;
};

ChartTrack TrackOf(const World& world, const SurveyResult& result, Eigen::Vector3d KeyframeRecord::*field) {
  ChartTrack track;
  for (const KeyframeRecord& k : result.keyframes) {
    const Eigen::Vector2d c = world.ChartOf(k.*field);
    track.u.push_back(c.x());
    track.v.push_back(c.y());
  }
  return track;
}

std::vector<plot::Segment> LoopClosureLinks(const World& world, const SurveyResult& result, bool against_time) {
  std::vector<plot::Segment> links;
  for (const RegistrationRecord& r : result.registrations) {
    if (!r.success) continue;
    const KeyframeRecord& a = result.keyframes[r.target];
    const KeyframeRecord& b = result.keyframes[r.current];
    const Eigen::Vector2d ca = world.ChartOf(a.true_position), cb = world.ChartOf(b.true_position);
    links.push_back(against_time ? plot::Segment{a.time, ca.y(), b.time, cb.y()}
                                 : plot::Segment{ca.x(), ca.y(), cb.x(), cb.y()});
  }
  return links;
}

std::string Title(const SurveyResult& result, const std::string& what) {
  return result.scenario + ", " + ToString(result.strategy) + " (seed " + std::to_string(result.seed) + "): " + what;
}

}  // namespace

Status WriteSurveyPictures(const SurveyResult& result, const World& world, const SaliencyGp& saliency,
                           const std::string& directory) {
  const char* v_label = world.scenario().kind == SurveyKind::kSeafloor ? "v, cross-track (m)" : "v, depth below top trackline (m)";
  {
    plot::Figure figure(1000, 600);
    figure.SetTitle(Title(result, "trajectory and loop closures")).SetXLabel("u, along-track (m)").SetYLabel(v_label);
    figure.SetEqualAspect();
    figure.AddGrid("true saliency", TrueSaliencyGrid(world), 0.0, 1.0);
    figure.AddSegments("loop closures", LoopClosureLinks(world, result, false), plot::kRed, 1);
    const ChartTrack truth = TrackOf(world, result, &KeyframeRecord::true_position);
    const ChartTrack estimate = TrackOf(world, result, &KeyframeRecord::final_estimate);
    figure.AddLine("true", truth.u, truth.v, plot::kBlack, 2);
    figure.AddLine("SLAM (final)", estimate.u, estimate.v, plot::kOrange, 1, true);
    OASIS_RETURN_IF_ERROR(figure.WritePng(In(directory, "trajectory_top.png")));
  }
  {
    plot::Figure figure(1000, 500);
    figure.SetTitle(Title(result, "cross-track position against time")).SetXLabel("time (s)").SetYLabel(v_label);
    std::vector<double> time, v;
    for (const KeyframeRecord& k : result.keyframes) {
      time.push_back(k.time);
      v.push_back(world.ChartOf(k.true_position).y());
    }
    figure.AddSegments("loop closures", LoopClosureLinks(world, result, true), plot::kRed, 1);
    figure.AddLine("vehicle", time, v, plot::kBlack, 2);
    OASIS_RETURN_IF_ERROR(figure.WritePng(In(directory, "trajectory_time.png")));
  }
  OASIS_RETURN_IF_ERROR(WriteUncertaintyComparison({&result}, Title(result, "uncertainty"),
                                                   In(directory, "uncertainty.png")));
  {
    OASIS_ASSIGN_OR_RETURN(const plot::Grid predicted, PredictedSaliencyGrid(world, saliency));
    const ChartTrack estimate = TrackOf(world, result, &KeyframeRecord::final_estimate);
    plot::Figure left(700, 450), right(700, 450);
    left.SetTitle("GP predicted saliency (keyframes: dots)").SetXLabel("u (m)").SetYLabel(v_label).SetEqualAspect();
    left.AddGrid("S_L", predicted, 0.0, 1.0);
    left.AddPoints("", estimate.u, estimate.v, plot::kBlack, 1);
    right.SetTitle("true saliency").SetXLabel("u (m)").SetYLabel(v_label).SetEqualAspect();
    right.AddGrid("S_L", TrueSaliencyGrid(world), 0.0, 1.0);
    OASIS_RETURN_IF_ERROR(plot::WritePngRow({&left, &right}, In(directory, "saliency.png")));
  }
  return Status::Ok();
}

Status WriteUncertaintyComparison(const std::vector<const SurveyResult*>& runs, const std::string& title,
                                  const std::string& path) {
  plot::Figure figure(1000, 550);
  figure.SetTitle(title).SetXLabel("path length (m)").SetYLabel("U / U_upper");
  double length = 0.0;
  for (size_t r = 0; r < runs.size(); ++r) {
    std::vector<double> x, y;
    for (const KeyframeRecord& k : runs[r]->keyframes) {
      x.push_back(k.path_length);
      y.push_back(k.uncertainty / runs[r]->threshold);
    }
    if (!x.empty()) length = std::max(length, x.back());
    const std::string label = runs.size() == 1 ? "U (all keyframes)" : ToString(runs[r]->strategy);
    figure.AddLine(label, x, y, plot::SeriesColor(static_cast<int>(r)), 2);
    if (runs.size() == 1) {
      std::vector<double> rx, ry;
      for (const KeyframeRecord& k : runs[r]->keyframes) {
        if (k.mode != Mode::kRevisit) continue;
        rx.push_back(k.path_length);
        ry.push_back(k.uncertainty / runs[r]->threshold);
      }
      if (!rx.empty()) figure.AddPoints("revisiting", rx, ry, plot::kOrange, 2);
    }
  }
  figure.AddHorizontalLine("threshold", 1.0, plot::kGray, true);
  return figure.WritePng(path);
}

}  // namespace oasis::survey
