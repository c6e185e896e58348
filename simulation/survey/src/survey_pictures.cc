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

// The picture box: the chart grown by kMapMargin, in map coordinates (World::MapOf).
plot::Grid MapGrid(const World& world) {
  const Scenario& s = world.scenario();
  const Eigen::Vector2d a = world.MapOf(world.PositionAt(-kMapMargin, -kMapMargin));
  const Eigen::Vector2d b = world.MapOf(world.PositionAt(s.length_u + kMapMargin, s.length_v + kMapMargin));
  const Eigen::Vector2d low = a.cwiseMin(b), size = (a - b).cwiseAbs();
  plot::Grid grid;
  grid.x0 = low.x();
  grid.y0 = low.y();
  grid.dx = grid.dy = kMapCell;
  grid.nx = static_cast<int>(std::ceil(size.x() / kMapCell));
  grid.ny = static_cast<int>(std::ceil(size.y() / kMapCell));
  grid.values.resize(static_cast<size_t>(grid.nx) * grid.ny);
  return grid;
}

// The vehicle positions imaging each cell's centre, row by row.
std::vector<Eigen::Vector3d> CellPositions(const World& world, const plot::Grid& grid) {
  std::vector<Eigen::Vector3d> positions;
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      positions.push_back(world.PositionOnMap({grid.x0 + (i + 0.5) * grid.dx, grid.y0 + (j + 0.5) * grid.dy}));
    }
  }
  return positions;
}

plot::Grid TrueSaliencyGrid(const World& world) {
  plot::Grid grid = MapGrid(world);
  const std::vector<Eigen::Vector3d> positions = CellPositions(world, grid);
  for (size_t k = 0; k < positions.size(); ++k) {
    const Eigen::Vector2d chart = world.ChartOf(positions[k]);
    grid.values[k] = world.TrueSaliency(chart.x(), chart.y());
  }
  return grid;
}

StatusOr<plot::Grid> PredictedSaliencyGrid(const World& world, const SaliencyGp& saliency) {
  plot::Grid grid = MapGrid(world);
  std::vector<SaliencyPrediction> predictions;
  OASIS_RETURN_IF_ERROR(saliency.PredictBatch(CellPositions(world, grid), &predictions));
  for (size_t k = 0; k < predictions.size(); ++k) grid.values[k] = std::clamp(predictions[k].mean, 0.0, 1.0);
  return grid;
}

struct MapTrack {
  std::vector<double> x, y;
};

MapTrack TrackOf(const World& world, const SurveyResult& result, Eigen::Vector3d KeyframeRecord::*field) {
  MapTrack track;
  for (const KeyframeRecord& k : result.keyframes) {
    const Eigen::Vector2d p = world.MapOf(k.*field);
    track.x.push_back(p.x());
    track.y.push_back(p.y());
  }
  return track;
}

std::vector<plot::Segment> LoopClosureLinks(const World& world, const SurveyResult& result, bool against_time) {
  std::vector<plot::Segment> links;
  for (const RegistrationRecord& r : result.registrations) {
    if (!r.success) continue;
    const KeyframeRecord& a = result.keyframes[r.target];
    const KeyframeRecord& b = result.keyframes[r.current];
    if (against_time) {
      links.push_back({a.time, world.ChartOf(a.true_position).y(), b.time, world.ChartOf(b.true_position).y()});
    } else {
      const Eigen::Vector2d ma = world.MapOf(a.true_position), mb = world.MapOf(b.true_position);
      links.push_back({ma.x(), ma.y(), mb.x(), mb.y()});
    }
  }
  return links;
}

std::string Title(const SurveyResult& result, const std::string& what) {
  return result.scenario + ", " + ToString(result.strategy) + " (seed " + std::to_string(result.seed) + "): " + what;
}

}  // namespace

Status WriteSurveyPictures(const SurveyResult& result, const World& world, const SaliencyGp& saliency,
                           const std::string& directory) {
  const std::string x_label = world.MapLabel(0), y_label = world.MapLabel(1);
  {
    plot::Figure figure(1000, 600);
    figure.SetTitle(Title(result, "trajectory and loop closures")).SetXLabel(x_label).SetYLabel(y_label);
    figure.SetEqualAspect();
    figure.AddGrid("true saliency", TrueSaliencyGrid(world), 0.0, 1.0);
    figure.AddSegments("loop closures", LoopClosureLinks(world, result, false), plot::kRed, 1);
    const MapTrack truth = TrackOf(world, result, &KeyframeRecord::true_position);
    const MapTrack estimate = TrackOf(world, result, &KeyframeRecord::final_estimate);
    figure.AddLine("true", truth.x, truth.y, plot::kBlack, 2);
    figure.AddLine("SLAM (final)", estimate.x, estimate.y, plot::kOrange, 1, true);
    OASIS_RETURN_IF_ERROR(figure.WritePng(In(directory, "trajectory_top.png")));
  }
  {
    plot::Figure figure(1000, 500);
    figure.SetTitle(Title(result, "cross-track position against time")).SetXLabel("time (s)").SetYLabel("cross-track position v (m)");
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
    const MapTrack estimate = TrackOf(world, result, &KeyframeRecord::final_estimate);
    plot::Figure left(700, 450), right(700, 450);
    left.SetTitle("GP predicted saliency (keyframes: dots)").SetXLabel(x_label).SetYLabel(y_label).SetEqualAspect();
    left.AddGrid("S_L", predicted, 0.0, 1.0);
    left.AddPoints("", estimate.x, estimate.y, plot::kBlack, 1);
    right.SetTitle("true saliency").SetXLabel(x_label).SetYLabel(y_label).SetEqualAspect();
    right.AddGrid("S_L", TrueSaliencyGrid(world), 0.0, 1.0);
    OASIS_RETURN_IF_ERROR(plot::WritePngRow({&left, &right}, In(directory, "saliency.png")));
  }
  if (!result.link_reliability.empty()) {
    // Bins with attempts: observed frequency against mean prediction, on the diagonal when
    // calibrated. Marker size does not show counts; summary.json has them.
    plot::Figure figure(650, 600);
    figure.SetTitle(Title(result, "link reliability")).SetXLabel("predicted P_L (bin mean)").SetYLabel("observed loop-closure frequency");
    figure.SetXRange(0.0, 1.0).SetYRange(0.0, 1.0);
    figure.AddLine("perfect calibration", {0.0, 1.0}, {0.0, 1.0}, plot::kGray, 1, true);
    std::vector<double> predicted, observed, sparse_predicted, sparse_observed;
    for (const ProbabilityBins::Bin& bin : result.link_reliability) {
      if (bin.predictions == 0) continue;
      const bool enough = bin.predictions >= kReliabilityMinAttempts;
      (enough ? predicted : sparse_predicted).push_back(bin.mean_predicted());
      (enough ? observed : sparse_observed).push_back(bin.observed());
    }
    figure.AddLine("bins with >= 20 attempts", predicted, observed, plot::kBlue, 2);
    figure.AddPoints("", predicted, observed, plot::kBlue, 5);
    figure.AddPoints("bins with fewer", sparse_predicted, sparse_observed, plot::kOrange, 3);
    OASIS_RETURN_IF_ERROR(figure.WritePng(In(directory, "link_reliability.png")));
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
