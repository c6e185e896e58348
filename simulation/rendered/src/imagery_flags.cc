#include "oasis/rendered_survey/imagery_flags.h"

#include <gflags/gflags.h>

#include <fstream>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "oasis/base/atomic_file.h"
#include "oasis/imagery/image_saliency.h"
#include "oasis/rendered_survey/rendered_imagery.h"
#include "oasis/survey/comparison.h"

DEFINE_string(imagery, "synthetic",
              "synthetic (the scenario's saliency map and registration model) or rendered (images "
              "rendered from a textured surface, registered with OpenCV)");
DEFINE_string(texture, "",
              "rendered imagery: the photograph laid on the surface, or 'generated' (default: aero1.jpg of "
              "../shared/data/images when present, else generated)");
DEFINE_double(lighting_change, 0.0, "rendered imagery: per-image gain and gradient, in [0, 1]");
DEFINE_double(pixel_noise, 0.0, "rendered imagery: grey-level noise (1 sigma)");

namespace oasis::rendered_survey {
namespace {

constexpr const char* kDefaultPhotograph = OASIS_SHARED_DATA_DIR "/images/aero1.jpg";

bool Readable(const std::string& path) { return std::ifstream(path).good(); }

}  // namespace

Status WriteTexturePicture(const SurveyRenderer& renderer, const std::string& path) {
  // Rows of the texture run along the map's second axis; flip them so that it points up.
  cv::Mat picture;
  cv::flip(renderer.texture().image, picture, 0);
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", picture, png)) return InternalError("cannot encode the texture picture");
  return WriteFileAtomically(path, std::string(png.begin(), png.end()));
}

std::unique_ptr<survey::KeyframeImagery> ImageryChoice::Make(unsigned seed) const {
  if (renderer == nullptr) return nullptr;
  return std::make_unique<RenderedImagery>(renderer, seed);
}

void ShareCoresWithParallelRuns(int parallel_runs) {
  if (parallel_runs > 1) cv::setNumThreads(1);
}

StatusOr<ImageryChoice> ImageryFromFlags(survey::Scenario* scenario) {
  ImageryChoice choice;
  if (FLAGS_imagery == "synthetic") {
    for (const char* flag : {"texture", "lighting_change", "pixel_noise"}) {
      if (!gflags::GetCommandLineFlagInfoOrDie(flag).is_default) {
        return InvalidArgumentError(std::string("--") + flag + " applies to --imagery=rendered only");
      }
    }
    choice.description = survey::kSyntheticImageryDescription;
    return choice;
  }
  if (FLAGS_imagery != "rendered") {
    return InvalidArgumentError("--imagery must be synthetic or rendered, got '" + FLAGS_imagery + "'");
  }
  std::string source = FLAGS_texture;
  if (source.empty()) source = Readable(kDefaultPhotograph) ? kDefaultPhotograph : "generated";
  cv::Mat photograph;
  if (source == "generated") {
    photograph = GeneratedPhotograph(1024, 768, 1);
  } else {
    StatusOr<cv::Mat> read = imagery::ReadGrayImage(source);
    if (!read.ok()) return read.status().WithContext("--texture");
    photograph = *std::move(read);
  }
  RenderOptions options;
  options.lighting_change = FLAGS_lighting_change;
  options.pixel_noise = FLAGS_pixel_noise;
  const StatusOr<std::shared_ptr<const SurveyRenderer>> renderer =
      SurveyRenderer::Create(survey::World(*scenario), photograph, options);
  if (!renderer.ok()) return renderer.status().WithContext("rendered imagery (--lighting_change, --pixel_noise)");
  choice.renderer = *renderer;
  scenario->screen_registrations = 1;
  choice.description = "rendered imagery: texture " + source + ", " + std::to_string(options.width) + "x" +
                       std::to_string(options.height) + " images, registrations screened";
  return choice;
}

}  // namespace oasis::rendered_survey
