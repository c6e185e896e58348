// The imagery flags of the survey programs (oasis_survey, oasis_compare):
//   --imagery=synthetic|rendered   where saliency and registrations come from
//   --texture=PATH|generated       rendered: the photograph laid on the surface (default: aero1.jpg
//                                  of ../shared/data/images when present, else a generated one)
//   --lighting_change=L, --pixel_noise=σ   rendered: SurveyRenderer's options
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "oasis/rendered_survey/survey_renderer.h"
#include "oasis/survey/keyframe_imagery.h"
#include "oasis/survey/scenario.h"

namespace oasis::rendered_survey {

struct ImageryChoice {
  std::string description;                           // for the log: the mode and its texture
  std::shared_ptr<const SurveyRenderer> renderer;    // null for synthetic imagery
  // A run's imagery for its seed; null (synthetic imagery) when there is no renderer.
  std::unique_ptr<survey::KeyframeImagery> Make(unsigned seed) const;
};

// Runs on several threads each render and register their own images: OpenCV's worker threads
// would then only oversubscribe the cores, so with more than one run they are turned off.
void ShareCoresWithParallelRuns(int parallel_runs);

// The renderer's survey texture as a PNG (the surface the images are rendered from).
Status WriteTexturePicture(const SurveyRenderer& renderer, const std::string& path);

// From the flags, for `scenario`. Rendered imagery also turns on SLAM's registration screening
// (scenario->screen_registrations = 1): registrations computed from images have outliers, as on
// the robot (docs/rendered_imagery.md has the measured errors). InvalidArgument naming the flag
// and its value (also for a rendered-imagery flag given with synthetic imagery); NotFound for a
// texture that cannot be read.
StatusOr<ImageryChoice> ImageryFromFlags(survey::Scenario* scenario);

}  // namespace oasis::rendered_survey
