// bench_imagery: what the rendered survey imagery costs per image and how accurate its
// registrations are against the true relation, by how far apart the two views are.
//
//   bench_imagery [--scenario=basin-band] [--texture=IMG|generated] [--lighting_change=L]
//                 [--views=200] [--seed=1] [--json=OUT]
//
// Takes --views random vehicle poses over the chart (true attitude jittered by 1° in roll and
// pitch and 10° in yaw, depth by 5 cm), renders each, and times rendering, saliency (the online
// vocabulary) and feature detection per image, separately for salient (true saliency ≥ 0.5) and
// non-salient views. Then registers every pair of views whose chart distance is below the
// footprint and prints, per distance bin, how many registered and the median and 90th percentile
// of the bearing and rotation errors, and the time per registration. One thread; run with
// OPENBLAS_NUM_THREADS=1 (scripts/bench_imagery).
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "oasis/base/so3.h"
#include "oasis/support/json_writer.h"
#include "oasis/factors/camera_registration_factor.h"
#include "oasis/imagery/image_saliency.h"
#include "oasis/imagery/two_view_registration.h"
#include "oasis/rendered_survey/imagery_flags.h"
#include "oasis/rendered_survey/rendered_imagery.h"
#include "oasis/survey/scenario_choice.h"
#include "oasis/survey/survey_output.h"
#include "oasis/support/program.h"

DEFINE_string(scenario, "", "built-in scenario (default basin-band)");
DEFINE_int32(views, 200, "random views over the chart");
DEFINE_uint32(seed, 1, "seed of the views");
DEFINE_string(json, "", "write the tables here (JSON)");

namespace oasis::benchmarks {
namespace {

using Clock = std::chrono::steady_clock;


double Milliseconds(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

struct View {
  Pose3 T_w_v;
  Eigen::Vector2d chart;
  bool salient = false;
  imagery::ImageFeatures features;
};

int Main() {
  auto scenario = survey::ChooseScenario(FLAGS_scenario, "", "basin-band");
  if (!scenario.ok()) return FailProgram(1, scenario.status());
  if (FLAGS_views < 2) return FailProgram(1, InvalidArgumentError("--views must be >= 2, got " + std::to_string(FLAGS_views)));
  gflags::SetCommandLineOption("imagery", "rendered");
  cv::setNumThreads(1);  // OpenCV's own worker threads would share the timed work
  const auto choice = rendered_survey::ImageryFromFlags(&*scenario);
  if (!choice.ok()) return FailProgram(1, choice.status());
  const rendered_survey::SurveyRenderer& renderer = *choice->renderer;
  const survey::World world(*scenario);
  std::fprintf(stderr, "bench_imagery: %s, %s, %d views\n", scenario->name.c_str(), choice->description.c_str(),
               FLAGS_views);

  std::mt19937_64 rng(FLAGS_seed);
  std::uniform_real_distribution<double> u(0.0, scenario->length_u), v(0.0, scenario->length_v);
  std::normal_distribution<double> normal(0.0, 1.0);
  constexpr double kDegree = M_PI / 180.0;
  const rendered_survey::RenderedImageryOptions options;
  imagery::SaliencyVocabulary vocabulary(options.saliency);
  std::vector<View> views;
  std::vector<double> render_ms[2], saliency_ms[2], features_ms[2], s_l[2];
  for (int k = 0; k < FLAGS_views; ++k) {
    View view;
    view.chart = Eigen::Vector2d(u(rng), v(rng));
    const Eigen::Vector3d jitter(normal(rng) * kDegree, normal(rng) * kDegree, normal(rng) * 10.0 * kDegree);
    view.T_w_v = Pose3(world.PositionAt(view.chart.x(), view.chart.y()) + Eigen::Vector3d(0, 0, 0.05 * normal(rng)),
                       world.NominalRotation() * ExpQuaternion(jitter));
    view.salient = world.TrueSaliency(view.chart.x(), view.chart.y()) >= 0.5;
    auto start = Clock::now();
    const cv::Mat image = renderer.Render(view.T_w_v, k);
    render_ms[view.salient].push_back(Milliseconds(start));
    start = Clock::now();
    const auto saliency = vocabulary.Add(image);
    saliency_ms[view.salient].push_back(Milliseconds(start));
    if (!saliency.ok()) return FailProgram(2, saliency.status());
    s_l[view.salient].push_back(saliency->local);
    start = Clock::now();
    auto features = imagery::DetectFeatures(image, options.registration_features, /*subpixel=*/true);
    features_ms[view.salient].push_back(Milliseconds(start));
    if (!features.ok()) return FailProgram(2, features.status());
    view.features = *std::move(features);
    views.push_back(std::move(view));
    if ((k + 1) % 50 == 0) std::fprintf(stderr, "  rendered %d/%d views\n", k + 1, FLAGS_views);
  }

  JsonWriter json;
  json.BeginObject().Key("scenario").String(scenario->name).Key("imagery").String(choice->description);
  json.Key("vocabulary_words").Int(vocabulary.size());
  json.Key("per_image").BeginArray();
  std::printf("\nvocabulary after %d views: %d words\n", FLAGS_views, vocabulary.size());
  std::printf("per image (ms, median / p90)      views   render   saliency   features   S_L median\n");
  for (int salient = 1; salient >= 0; --salient) {
    const char* name = salient ? "salient (true S >= 0.5)" : "non-salient (blurred)";
    std::printf("%-32s %6zu %5.2f/%-5.2f %5.2f/%-5.2f %5.2f/%-5.2f %8.3f\n", name, render_ms[salient].size(),
                survey::Quantile(render_ms[salient], 0.5), survey::Quantile(render_ms[salient], 0.9),
                survey::Quantile(saliency_ms[salient], 0.5), survey::Quantile(saliency_ms[salient], 0.9),
                survey::Quantile(features_ms[salient], 0.5), survey::Quantile(features_ms[salient], 0.9),
                survey::Quantile(s_l[salient], 0.5));
    json.BeginObject().Key("views").String(name).Key("count").Int(static_cast<long>(render_ms[salient].size()));
    json.Key("render_ms_median").Double(survey::Quantile(render_ms[salient], 0.5));
    json.Key("saliency_ms_median").Double(survey::Quantile(saliency_ms[salient], 0.5));
    json.Key("features_ms_median").Double(survey::Quantile(features_ms[salient], 0.5));
    json.Key("local_saliency_median").Double(survey::Quantile(s_l[salient], 0.5)).EndObject();
  }
  json.EndArray();

  // Pairs by chart distance, both views salient.
  const double footprint = scenario->footprint;
  const std::vector<double> edges = {0.2, 0.5 * footprint, 0.75 * footprint, footprint};
  struct Bin {
    int pairs = 0, registered = 0, non_salient_pairs = 0, non_salient_registered = 0;
    std::vector<double> bearing, rotation, ms;
  };
  std::vector<Bin> bins(edges.size() - 1);
  for (size_t a = 0; a < views.size(); ++a) {
    for (size_t b = a + 1; b < views.size(); ++b) {
      const double distance = (views[a].chart - views[b].chart).norm();
      int bin = -1;
      for (size_t e = 0; e + 1 < edges.size(); ++e) {
        if (distance >= edges[e] && distance < edges[e + 1]) bin = static_cast<int>(e);
      }
      if (bin < 0) continue;
      const auto start = Clock::now();
      const auto registration =
          imagery::RegisterFeatures(views[a].features, views[b].features, renderer.intrinsics(), options.registration);
      const double ms = Milliseconds(start);
      if (!registration.ok()) return FailProgram(2, registration.status());
      const survey::KeyframeRegistration outcome =
          rendered_survey::ToKeyframeRegistration(*registration);
      const bool success = outcome.success;
      Bin& slot = bins[bin];
      if (!(views[a].salient && views[b].salient)) {
        if (!views[a].salient && !views[b].salient) {
          ++slot.non_salient_pairs;
          slot.non_salient_registered += success;
        }
        continue;
      }
      ++slot.pairs;
      slot.ms.push_back(ms);
      if (!success) continue;
      ++slot.registered;
      const auto truth = CameraRegistrationFactor::Predict(views[a].T_w_v, views[b].T_w_v, world.CameraExtrinsic());
      if (!truth.ok()) return FailProgram(2, truth.status());
      const survey::RegistrationError error = survey::CompareRegistrations(*truth, outcome.measurement);
      slot.bearing.push_back(error.bearing / kDegree);
      slot.rotation.push_back(error.rotation / kDegree);
    }
  }
  json.Key("pairs").BeginArray();
  std::printf("\nsalient pairs by chart distance   pairs  registered  bearing err (deg) med/p90/max  "
              "rotation err (deg) med/p90/max  ms/register   | blurred pairs registered\n");
  for (size_t e = 0; e < bins.size(); ++e) {
    const Bin& bin = bins[e];
    std::printf("  %.2f-%.2f m %22d %6d (%3.0f%%)   %5.2f / %5.2f / %5.2f          %5.2f / %5.2f / %5.2f       %6.2f"
                "      | %d of %d\n",
                edges[e], edges[e + 1], bin.pairs, bin.registered, 100.0 * bin.registered / std::max(bin.pairs, 1),
                survey::Quantile(bin.bearing, 0.5), survey::Quantile(bin.bearing, 0.9), survey::Quantile(bin.bearing, 1.0),
                survey::Quantile(bin.rotation, 0.5), survey::Quantile(bin.rotation, 0.9), survey::Quantile(bin.rotation, 1.0),
                survey::Quantile(bin.ms, 0.5), bin.non_salient_registered, bin.non_salient_pairs);
    json.BeginObject().Key("distance_min_m").Double(edges[e]).Key("distance_max_m").Double(edges[e + 1]);
    json.Key("salient_pairs").Int(bin.pairs).Key("registered").Int(bin.registered);
    json.Key("bearing_error_deg_median").Double(survey::Quantile(bin.bearing, 0.5));
    json.Key("bearing_error_deg_p90").Double(survey::Quantile(bin.bearing, 0.9));
    json.Key("rotation_error_deg_median").Double(survey::Quantile(bin.rotation, 0.5));
    json.Key("rotation_error_deg_p90").Double(survey::Quantile(bin.rotation, 0.9));
    json.Key("register_ms_median").Double(survey::Quantile(bin.ms, 0.5));
    json.Key("blurred_pairs").Int(bin.non_salient_pairs).Key("blurred_registered").Int(bin.non_salient_registered);
    json.EndObject();
  }
  json.EndArray().EndObject();
  std::printf("(the scenario's registration sigma: bearing %.2f deg, rotation %.2f deg)\n",
              scenario->sensors.registration_sigma[0] / kDegree, scenario->sensors.registration_sigma[2] / kDegree);
  if (!FLAGS_json.empty()) {
    const Status written = json.WriteFile(FLAGS_json);
    if (!written.ok()) return FailProgram(2, written);
  }
  return 0;
}

}  // namespace
}  // namespace oasis::benchmarks

int main(int argc, char** argv) {
  oasis::InitProgram(&argc, &argv, "bench_imagery [--scenario=basin-band] [--texture=IMG] [--views=200] [--json=OUT]");
  return oasis::benchmarks::Main();
}
