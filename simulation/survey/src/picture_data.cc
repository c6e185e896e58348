#include "oasis/survey/picture_data.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "oasis/base/atomic_file.h"
#include "oasis/support/json_writer.h"

namespace oasis::survey {
namespace {

constexpr double kMapMargin = 1.0;  // m around the chart
constexpr double kFinestCell = 0.1;  // m
constexpr int kMaxCellsPerSide = 400;

std::ostringstream CsvStream() {
  std::ostringstream out;
  out.precision(10);
  return out;
}

}  // namespace

MapGrid PictureMapGrid(const World& world) {
  const Scenario& s = world.scenario();
  const Eigen::Vector2d a = world.MapOf(world.PositionAt(-kMapMargin, -kMapMargin));
  const Eigen::Vector2d b = world.MapOf(world.PositionAt(s.length_u + kMapMargin, s.length_v + kMapMargin));
  const Eigen::Vector2d low = a.cwiseMin(b), size = (a - b).cwiseAbs();
  MapGrid grid;
  grid.x0 = low.x();
  grid.y0 = low.y();
  grid.cell = std::max(kFinestCell, size.maxCoeff() / kMaxCellsPerSide);
  grid.nx = std::max(1, static_cast<int>(std::ceil(size.x() / grid.cell)));
  grid.ny = std::max(1, static_cast<int>(std::ceil(size.y() / grid.cell)));
  return grid;
}

std::string TrackCsv(const SurveyResult& result, const World& world) {
  std::ostringstream out = CsvStream();
  out << "id,time_s,path_length_m,mode,true_map_x,true_map_y,final_map_x,final_map_y,true_v\n";
  for (const KeyframeRecord& k : result.keyframes) {
    const Eigen::Vector2d truth = world.MapOf(k.true_position), estimate = world.MapOf(k.final_estimate);
    out << k.id << ',' << k.time << ',' << k.path_length << ',' << ToString(k.mode) << ',' << truth.x() << ','
        << truth.y() << ',' << estimate.x() << ',' << estimate.y() << ',' << world.ChartOf(k.true_position).y()
        << '\n';
  }
  return out.str();
}

std::string LoopClosuresCsv(const SurveyResult& result) {
  std::ostringstream out = CsvStream();
  out << "target,current,false_match,rejected\n";
  for (const RegistrationRecord& r : result.registrations) {
    if (!r.success) continue;
    out << r.target << ',' << r.current << ',' << int{r.false_match} << ',' << int{r.rejected} << '\n';
  }
  return out.str();
}

StatusOr<std::string> SaliencyMapCsv(const World& world, const SaliencyGp& saliency) {
  const MapGrid grid = PictureMapGrid(world);
  std::vector<Eigen::Vector3d> positions;  // the vehicle positions imaging each cell's centre
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) positions.push_back(world.PositionOnMap(grid.Centre(i, j)));
  }
  std::vector<SaliencyPrediction> predictions;
  OASIS_RETURN_IF_ERROR(saliency.PredictBatch(positions, &predictions));
  std::ostringstream out = CsvStream();
  out << "map_x,map_y,true_saliency,predicted_saliency\n";
  for (int j = 0, k = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i, ++k) {
      const Eigen::Vector2d centre = grid.Centre(i, j), chart = world.ChartOf(positions[k]);
      out << centre.x() << ',' << centre.y() << ',' << world.TrueSaliency(chart.x(), chart.y()) << ','
          << std::clamp(predictions[k].mean, 0.0, 1.0) << '\n';
    }
  }
  return out.str();
}

std::string PicturesJson(const SurveyResult& result, const World& world) {
  const MapGrid grid = PictureMapGrid(world);
  JsonWriter json;
  json.BeginObject();
  json.Key("title").String(result.scenario + ", " + ToString(result.strategy) + " (seed " +
                           std::to_string(result.seed) + ")");
  json.Key("map_x_label").String(world.MapLabel(0));
  json.Key("map_y_label").String(world.MapLabel(1));
  json.Key("map_cells").BeginArray().Int(grid.nx).Int(grid.ny).EndArray();
  json.Key("reliability_min_attempts").Int(kReliabilityMinAttempts);
  json.EndObject();
  return json.str() + "\n";
}

Status WritePictureData(const SurveyResult& result, const World& world, const SaliencyGp& saliency,
                        const std::string& directory) {
  const std::filesystem::path dir(directory);
  OASIS_ASSIGN_OR_RETURN(const std::string saliency_map, SaliencyMapCsv(world, saliency));
  OASIS_RETURN_IF_ERROR(WriteFileAtomically((dir / "track.csv").string(), TrackCsv(result, world)));
  OASIS_RETURN_IF_ERROR(WriteFileAtomically((dir / "loop_closures.csv").string(), LoopClosuresCsv(result)));
  OASIS_RETURN_IF_ERROR(WriteFileAtomically((dir / "saliency_map.csv").string(), saliency_map));
  return WriteFileAtomically((dir / "pictures.json").string(), PicturesJson(result, world));
}

}  // namespace oasis::survey
