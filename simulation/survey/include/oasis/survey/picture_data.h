// The data a survey's pictures are drawn from, beside survey_output.h's files. The pictures
// themselves are drawn by scripts/draw_pictures.py (matplotlib): `draw_pictures.py survey DIR`.
// Positions are in the pictures' coordinates (World::MapOf: the seafloor from above in world
// x, y; a hull face-on in world x, z):
//   track.csv          one row per keyframe: id, time_s, path_length_m, mode, the true and the
//                      final estimated map positions, and the true cross-track position v
//   loop_closures.csv  one row per registration that reported success: the target and current
//                      keyframe ids, and whether it was a false match or refused by screening
//   saliency_map.csv   one row per cell of the map (row by row in map_y): the cell centre, the
//                      true saliency and the GP's predicted mean (clamped to [0, 1])
//   pictures.json      {"title", "map_x_label", "map_y_label", "map_cells": [nx, ny],
//                       "reliability_min_attempts"}
#pragma once

#include <string>

#include "oasis/planning/saliency_gp.h"
#include "oasis/survey/survey_result.h"
#include "oasis/survey/world.h"

namespace oasis::survey {

// Bins of the reliability diagram with fewer attempts than this are drawn apart (too few to
// judge calibration by).
inline constexpr int kReliabilityMinAttempts = 20;

// The map the pictures show: the chart grown by a margin, on square cells.
struct MapGrid {
  double x0 = 0.0, y0 = 0.0;  // the lower-left corner, map coordinates (m)
  double cell = 0.0;          // the cells' side (m)
  int nx = 0, ny = 0;
  Eigen::Vector2d Centre(int i, int j) const { return {x0 + (i + 0.5) * cell, y0 + (j + 0.5) * cell}; }
};
// The chart grown by 1 m on every side, on 0.1 m cells (coarser when a side would exceed 400).
MapGrid PictureMapGrid(const World& world);

std::string TrackCsv(const SurveyResult& result, const World& world);
std::string LoopClosuresCsv(const SurveyResult& result);
// InvalidArgument (from the GP) when a cell cannot be predicted.
StatusOr<std::string> SaliencyMapCsv(const World& world, const SaliencyGp& saliency);
std::string PicturesJson(const SurveyResult& result, const World& world);

// Writes the four files into `directory` (which must exist); errors name the file.
Status WritePictureData(const SurveyResult& result, const World& world, const SaliencyGp& saliency,
                        const std::string& directory);

}  // namespace oasis::survey
