// A survey with rendered imagery: loop closures come from the images — made where the surface is
// salient, accurate against the truth, and none where it is blurred — and the run reports what
// the images cost.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

#include "oasis/rendered_survey/rendered_imagery.h"
#include "oasis/rendered_survey/survey_texture.h"
#include "oasis/survey/survey_simulator.h"

namespace oasis::rendered_survey {
namespace {

// Two 5 m tracklines 0.6 m apart; `salient` makes the whole surface salient, else none of it.
survey::Scenario TwoTracklines(bool salient) {
  survey::Scenario s;
  s.name = salient ? "two-salient" : "two-blurred";
  s.length_u = 5.0;
  s.length_v = 0.6;
  s.background_saliency = 0.15;
  if (salient) s.patches = {{-5.0, -5.0, 10.0, 5.0, 0.85}};
  return s;
}

StatusOr<survey::SurveyResult> RunOpenLoop(const survey::Scenario& scenario) {
  OASIS_ASSIGN_OR_RETURN(const auto renderer,
                         SurveyRenderer::Create(survey::World(scenario), GeneratedPhotograph(1024, 768, 1)));
  OASIS_ASSIGN_OR_RETURN(auto simulator, survey::SurveySimulator::Create(scenario, survey::Strategy::kOpenLoop, 3,
                                                                         std::make_unique<RenderedImagery>(renderer, 3)));
  return simulator->Run();
}

TEST(RenderedSurveyTest, SalientSurfaceClosesAccurateLoops) {
  const auto result = RunOpenLoop(TwoTracklines(true));
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  const survey::SurveySummary summary = result->Summarize();
  EXPECT_EQ(result->imagery, "rendered");
  EXPECT_EQ(result->imagery_timings.images, summary.keyframes);
  EXPECT_GT(result->imagery_timings.registrations, 0);
  EXPECT_GT(result->imagery_timings.capture_seconds, 0.0);
  EXPECT_GE(summary.loop_closures, 5);
  EXPECT_LT(summary.median_bearing_error, 1.0 * M_PI / 180.0);
  EXPECT_LT(summary.median_rotation_error, 0.5 * M_PI / 180.0);
  for (const survey::KeyframeRecord& keyframe : result->keyframes) {
    EXPECT_GT(keyframe.measured_saliency, 0.5) << "keyframe " << keyframe.id;  // S_L of the images
  }
}

double MeanSaliency(const survey::SurveyResult& result) {
  double sum = 0.0;
  for (const survey::KeyframeRecord& keyframe : result.keyframes) sum += keyframe.measured_saliency;
  return sum / result.keyframes.size();
}

// A blurred image may keep a few corners of large shapes (and a handful of distinct words scores a
// high entropy), so the images' S_L is compared on average.
TEST(RenderedSurveyTest, BlurredSurfaceScoresLowerAndClosesNoLoops) {
  const auto salient = RunOpenLoop(TwoTracklines(true));
  const auto blurred = RunOpenLoop(TwoTracklines(false));
  ASSERT_TRUE(salient.ok() && blurred.ok());
  EXPECT_GT(blurred->imagery_timings.registrations, 0);  // attempted …
  EXPECT_EQ(blurred->Summarize().loop_closures, 0);      // … and failed
  EXPECT_LT(MeanSaliency(*blurred), 0.5 * MeanSaliency(*salient));
}

// oasis_compare runs surveys on several threads over one renderer: they must not disturb each other.
TEST(RenderedSurveyTest, ConcurrentRunsOnOneRendererMatchSequentialOnes) {
  const survey::Scenario scenario = TwoTracklines(true);
  const auto renderer = SurveyRenderer::Create(survey::World(scenario), GeneratedPhotograph(1024, 768, 1));
  ASSERT_TRUE(renderer.ok());
  const auto run = [&](unsigned seed) {
    auto simulator = survey::SurveySimulator::Create(scenario, survey::Strategy::kDeterministic, seed,
                                                     std::make_unique<RenderedImagery>(*renderer, seed));
    return simulator.ok() ? (*simulator)->Run() : StatusOr<survey::SurveyResult>(simulator.status());
  };
  std::vector<StatusOr<survey::SurveyResult>> parallel(2, InternalError("not run"));
  std::thread first([&] { parallel[0] = run(1); });
  std::thread second([&] { parallel[1] = run(2); });
  first.join();
  second.join();
  for (unsigned seed = 1; seed <= 2; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto alone = run(seed);
    ASSERT_TRUE(alone.ok() && parallel[seed - 1].ok());
    ASSERT_EQ(alone->keyframes.size(), parallel[seed - 1]->keyframes.size());
    for (size_t k = 0; k < alone->keyframes.size(); ++k) {
      EXPECT_EQ(alone->keyframes[k].measured_saliency, parallel[seed - 1]->keyframes[k].measured_saliency);
      EXPECT_EQ(alone->keyframes[k].final_estimate, parallel[seed - 1]->keyframes[k].final_estimate);
    }
    EXPECT_EQ(alone->Summarize().loop_closures, parallel[seed - 1]->Summarize().loop_closures);
  }
}

}  // namespace
}  // namespace oasis::rendered_survey
