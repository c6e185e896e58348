#include "oasis/planning/saliency_gp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <ostream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "oasis/planning/saliency_gp_fit.h"

namespace oasis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool Contains(const Status& status, const std::string& text) {
  return status.message().find(text) != std::string::npos;
}

// k(a, b) from the 1-D profile and the metric, for either kernel form.
double ReferenceCovariance(const SaliencyGpOptions& options, const SurveyMetric& metric,
                           const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double l = options.length_scale;
  if (options.kernel_form == KernelForm::kIsotropic) {
    return MelkumyanRamosCovariance(metric.Distance(a, b), l, options.signal_variance);
  }
  const Eigen::Vector3d difference = metric.ToScaled(a) - metric.ToScaled(b);
  double k = options.signal_variance;
  for (int axis = 0; axis < 3; ++axis) {
    k *= MelkumyanRamosCovariance(std::abs(difference[axis]), l, 1.0);
  }
  return k;
}

double SmallestEigenvalue(const Eigen::MatrixXd& matrix) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(matrix, Eigen::EigenvaluesOnly)
      .eigenvalues()
      .minCoeff();
}

// The Gram matrix of the options' kernel on the points.
Eigen::MatrixXd Gram(const SaliencyGpOptions& options, const std::vector<Eigen::Vector3d>& points) {
  const SurveyMetric metric(options);
  Eigen::MatrixXd K(points.size(), points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    for (size_t j = 0; j < points.size(); ++j) {
      K(i, j) = ReferenceCovariance(options, metric, points[i], points[j]);
    }
  }
  return K;
}

// The GP of saliency_gp.h computed densely: K from MelkumyanRamosCovariance on the metric's
// distances, C = K + σn² I by Eigen's dense LLT.
class DenseGp {
 public:
  DenseGp(const SaliencyGpOptions& options, const std::vector<Eigen::Vector3d>& positions,
          const std::vector<double>& saliency)
      : options_(options), metric_(options), positions_(positions) {
    const int n = static_cast<int>(positions.size());
    prior_mean_ = options.constant_prior_mean;
    if (options.prior_mean == PriorMean::kTrainingMean && n > 0) {
      prior_mean_ = 0.0;
      for (double s : saliency) prior_mean_ += s / n;
    }
    Eigen::MatrixXd C(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) C(i, j) = Kernel(positions[i], positions[j]);
      C(i, i) += options.noise_variance;
    }
    llt_.compute(C);
    Eigen::VectorXd residual(n);
    for (int i = 0; i < n; ++i) residual[i] = saliency[i] - prior_mean_;
    alpha_ = llt_.solve(residual);
    const Eigen::VectorXd diagonal = Eigen::MatrixXd(llt_.matrixL()).diagonal();
    log_marginal_likelihood_ =
        -0.5 * residual.dot(alpha_) - diagonal.array().log().sum() - 0.5 * n * std::log(2.0 * M_PI);
  }

  double Kernel(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    return ReferenceCovariance(options_, metric_, a, b);
  }

  SaliencyPrediction Predict(const Eigen::Vector3d& x) const {
    const int n = static_cast<int>(positions_.size());
    Eigen::VectorXd k(n);
    for (int i = 0; i < n; ++i) k[i] = Kernel(x, positions_[i]);
    const Eigen::VectorXd v = llt_.matrixL().solve(k);
    return {prior_mean_ + k.dot(alpha_), options_.signal_variance - v.squaredNorm()};
  }

  double log_marginal_likelihood() const { return log_marginal_likelihood_; }
  double prior_mean() const { return prior_mean_; }

 private:
  SaliencyGpOptions options_;
  SurveyMetric metric_;
  std::vector<Eigen::Vector3d> positions_;
  double prior_mean_ = 0.0;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd alpha_;
  double log_marginal_likelihood_ = 0.0;
};

std::vector<Eigen::Vector3d> RandomPositions(int n, const Eigen::Vector3d& low,
                                             const Eigen::Vector3d& high, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> positions(n);
  for (auto& p : positions) {
    for (int a = 0; a < 3; ++a) p[a] = low[a] + (high[a] - low[a]) * unit(rng);
  }
  return positions;
}

std::vector<double> RandomSaliency(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> saliency(n);
  for (double& s : saliency) s = unit(rng);
  return saliency;
}

// A boustrophedon survey: `lines` tracklines of `per_line` keyframes, Δd and Δh apart, along
// the options' heading from its origin, at z = −5.
std::vector<Eigen::Vector3d> Lawnmower(const SaliencyGpOptions& options, int lines, int per_line) {
  const SurveyMetric metric(options);
  const Eigen::Matrix3d& R = metric.rotation_world_survey();
  std::vector<Eigen::Vector3d> positions;
  for (int line = 0; line < lines; ++line) {
    for (int k = 0; k < per_line; ++k) {
      const int along = line % 2 == 0 ? k : per_line - 1 - k;
      const Eigen::Vector3d s(along * options.keyframe_spacing, line * options.trackline_spacing,
                              -5.0);
      positions.push_back(options.survey_origin + R * s);
    }
  }
  return positions;
}

SaliencyGp TrainOrDie(const SaliencyGpOptions& options,
                      const std::vector<Eigen::Vector3d>& positions,
                      const std::vector<double>& saliency) {
  StatusOr<SaliencyGp> gp = SaliencyGp::Create(options);
  EXPECT_TRUE(gp.ok()) << gp.status().ToString();
  const Status trained = gp->Train(positions, saliency);
  EXPECT_TRUE(trained.ok()) << trained.ToString();
  return *gp;
}

// ---------------------------------------------------------------------------------------------
// The kernel

TEST(SaliencyGpKernel, EqualsSignalVarianceAtZeroAndASixthAtHalfTheSupport) {
  EXPECT_DOUBLE_EQ(MelkumyanRamosCovariance(0.0, 10.0, 10.0), 10.0);
  EXPECT_DOUBLE_EQ(MelkumyanRamosCovariance(0.0, 3.0, 0.25), 0.25);
  // d = l/2: (2 + cos π)/3 · ½ + sin π/(2π) = 1/6.
  EXPECT_NEAR(MelkumyanRamosCovariance(5.0, 10.0, 6.0), 1.0, 1e-14);
}

TEST(SaliencyGpKernel, IsExactlyZeroFromTheSupportOn) {
  for (double d : {10.0, 10.0 + 1e-12, 15.0, 1e9, kInf}) {
    EXPECT_EQ(MelkumyanRamosCovariance(d, 10.0, 10.0), 0.0) << "d = " << d;
  }
}

TEST(SaliencyGpKernel, IsContinuousAndDecreasingUpToTheSupport) {
  const double l = 10.0;
  EXPECT_LT(MelkumyanRamosCovariance(l * (1.0 - 1e-3), l, 10.0), 1e-10);
  EXPECT_GT(MelkumyanRamosCovariance(l * (1.0 - 1e-3), l, 10.0), 0.0);
  double previous = MelkumyanRamosCovariance(0.0, l, 10.0);
  for (int i = 1; i <= 1000; ++i) {
    const double value = MelkumyanRamosCovariance(l * i / 1000.0, l, 10.0);
    EXPECT_LE(value, previous) << "d = " << l * i / 1000.0;
    EXPECT_GE(value, 0.0);
    previous = value;
  }
}

TEST(SaliencyGpKernel, SaliencyCovarianceIsTheProfileOnTheMetricForBothForms) {
  SaliencyGpOptions options;
  options.survey_heading = 0.6;
  options.length_scale = 7.0;
  const SurveyMetric metric(options);
  const std::vector<Eigen::Vector3d> points = RandomPositions(50, {0, 0, -2}, {5, 15, 2}, 3);
  for (KernelForm form : {KernelForm::kIsotropic, KernelForm::kProduct}) {
    options.kernel_form = form;
    for (size_t i = 1; i < points.size(); ++i) {
      EXPECT_NEAR(SaliencyCovariance(options, points[i - 1], points[i]),
                  ReferenceCovariance(options, metric, points[i - 1], points[i]), 1e-14);
    }
    EXPECT_DOUBLE_EQ(SaliencyCovariance(options, points[0], points[0]), options.signal_variance);
  }
  // Off the survey axes the two forms differ: at u − u' = (3, 4, 0), d = 5.
  options.survey_heading = 0.0;
  const Eigen::Vector3d a(0, 0, 0);
  const Eigen::Vector3d b(3 * options.keyframe_spacing, 4 * options.trackline_spacing, 0);
  options.kernel_form = KernelForm::kIsotropic;
  EXPECT_NEAR(SaliencyCovariance(options, a, b), MelkumyanRamosCovariance(5.0, 7.0, 10.0), 1e-14);
  options.kernel_form = KernelForm::kProduct;
  EXPECT_NEAR(SaliencyCovariance(options, a, b),
              MelkumyanRamosCovariance(3.0, 7.0, 10.0) * MelkumyanRamosCovariance(4.0, 7.0, 1.0),
              1e-14);
}

TEST(SaliencyGpKernel, ProductFormGramMatrixIsPositiveSemidefiniteIn3d) {
  SaliencyGpOptions options;
  options.kernel_form = KernelForm::kProduct;
  options.length_scale = 4.0;
  options.signal_variance = 1.0;
  options.survey_heading = 0.9;
  for (unsigned seed : {7u, 8u}) {
    const Eigen::MatrixXd K = Gram(options, RandomPositions(300, {0, 0, -2}, {4, 12, 2}, seed));
    const int nonzeros = static_cast<int>((K.array() != 0.0).count());
    EXPECT_GT(nonzeros, 2 * 300);  // sparse, but not trivially so
    EXPECT_LT(nonzeros, 300 * 300 / 2);
    EXPECT_GE(SmallestEigenvalue(K), -1e-10) << "seed " << seed;
  }
  // Dense 2-D lawnmower, where the isotropic form fails (next test).
  options.length_scale = 10.0;
  EXPECT_GE(SmallestEigenvalue(Gram(options, Lawnmower(options, 10, 40))), -1e-10);
}

TEST(SaliencyGpKernel, IsotropicFormIsPositiveSemidefiniteIn1dOnly) {
  SaliencyGpOptions options;
  options.signal_variance = 1.0;
  options.kernel_form = KernelForm::kIsotropic;
  options.survey_heading = -0.4;
  // Points on one trackline: 1-D, positive semi-definite.
  std::vector<Eigen::Vector3d> line = Lawnmower(options, 1, 300);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  const Eigen::Vector3d along = SurveyMetric(options).rotation_world_survey().col(0);
  for (Eigen::Vector3d& p : line) p += jitter(rng) * along;
  EXPECT_GE(SmallestEigenvalue(Gram(options, line)), -1e-10);
  // A 2-D lawnmower (METHOD's d): K is indefinite, by far more than rounding. K + σn² I is
  // still positive definite with the default σn².
  const Eigen::MatrixXd K = Gram(options, Lawnmower(options, 10, 40));
  const double smallest = SmallestEigenvalue(K);
  EXPECT_LT(smallest, -1e-3);
  EXPECT_GT(smallest + SaliencyGpOptions().noise_variance / SaliencyGpOptions().signal_variance,
            0.0);
  std::printf("isotropic kernel, 10 x 40 lawnmower, l = 10: smallest eigenvalue of K %.3g sigma0\n",
              smallest);
}

// ---------------------------------------------------------------------------------------------
// The survey metric

TEST(SaliencyGpMetric, WeightsAlongTrackByKeyframeSpacingAndCrossTrackByTracklineSpacing) {
  SaliencyGpOptions options;
  options.survey_heading = 0.7;
  options.survey_origin = {30.0, -12.0, -4.0};
  options.keyframe_spacing = 0.5;
  options.trackline_spacing = 2.0;
  const SurveyMetric metric(options);
  const Eigen::Vector3d along(std::cos(0.7), std::sin(0.7), 0.0);
  const Eigen::Vector3d cross(-std::sin(0.7), std::cos(0.7), 0.0);
  const Eigen::Vector3d p(31.0, -9.0, -6.0);
  EXPECT_NEAR(metric.Distance(p, p + 0.5 * along), 1.0, 1e-12);
  EXPECT_NEAR(metric.Distance(p, p + 3 * 0.5 * along), 3.0, 1e-12);
  EXPECT_NEAR(metric.Distance(p, p + 2.0 * cross), 1.0, 1e-12);
  EXPECT_NEAR(metric.Distance(p, p + Eigen::Vector3d(0, 0, 1)), 1.0, 1e-12);
  // Moving along world x is neither along- nor cross-track at this heading.
  EXPECT_NEAR(metric.Distance(p, p + Eigen::Vector3d(1, 0, 0)),
              std::hypot(std::cos(0.7) / 0.5, std::sin(0.7) / 2.0), 1e-12);
  EXPECT_TRUE(metric.ToSurveyFrame(options.survey_origin + 5.0 * along + 2.0 * cross)
                  .isApprox(Eigen::Vector3d(5.0, 2.0, 0.0), 1e-12));
  EXPECT_TRUE(metric.ToScaled(options.survey_origin + 5.0 * along + 2.0 * cross)
                  .isApprox(Eigen::Vector3d(10.0, 1.0, 0.0), 1e-12));
}

TEST(SaliencyGpMetric, VerticalLanesTakeDepthAsAlongTrack) {
  SaliencyGpOptions options;
  options.survey_plane = SurveyPlane::kVerticalLanes;
  options.survey_heading = 0.4;
  options.keyframe_spacing = 0.5;
  options.trackline_spacing = 2.0;
  ASSERT_TRUE(options.Validate().ok());
  const SurveyMetric metric(options);
  const Eigen::Matrix3d& R = metric.rotation_world_survey();
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  EXPECT_TRUE((R.transpose() * R).isIdentity(1e-12));
  const Eigen::Vector3d p(1.0, 2.0, -3.0);
  const Eigen::Vector3d along_hull(std::cos(0.4), std::sin(0.4), 0.0);
  EXPECT_NEAR(metric.Distance(p, p + Eigen::Vector3d(0, 0, -0.5)), 1.0, 1e-12);  // one keyframe down
  EXPECT_NEAR(metric.Distance(p, p + 2.0 * along_hull), 1.0, 1e-12);           // one lane along
  EXPECT_NEAR(metric.Distance(p, p + Eigen::Vector3d(std::sin(0.4), -std::cos(0.4), 0.0)), 1.0, 1e-12);
}

TEST(SaliencyGpMetric, VerticalSurveyPlaneTakesDepthAsCrossTrack) {
  SaliencyGpOptions options;
  options.survey_plane = SurveyPlane::kVertical;
  options.survey_heading = -1.2;
  options.keyframe_spacing = 0.25;
  options.trackline_spacing = 1.5;
  const SurveyMetric metric(options);
  const Eigen::Matrix3d& R = metric.rotation_world_survey();
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  EXPECT_TRUE((R.transpose() * R).isIdentity(1e-12));
  const Eigen::Vector3d p(1.0, 2.0, -3.0);
  const Eigen::Vector3d along(std::cos(-1.2), std::sin(-1.2), 0.0);
  EXPECT_NEAR(metric.Distance(p, p + 0.25 * along), 1.0, 1e-12);
  EXPECT_NEAR(metric.Distance(p, p + Eigen::Vector3d(0, 0, 1.5)), 1.0, 1e-12);
  // Off the hull, horizontally across the tracklines: metres.
  const Eigen::Vector3d normal(std::sin(-1.2), -std::cos(-1.2), 0.0);
  EXPECT_NEAR(metric.Distance(p, p + 0.8 * normal), 0.8, 1e-12);
}

// One training point y at p0 (constant prior 0): μ(x) = k(d) y/(σ0 + σn²) and
// σ²(x) = σ0 − k(d)²/(σ0 + σn²), so the prediction reads d off the kernel.
class SaliencyGpFormTest : public ::testing::TestWithParam<KernelForm> {};

TEST_P(SaliencyGpFormTest, PredictionMovesOneUnitPerKeyframeSpacingAlongTrackInARotatedFrame) {
  SaliencyGpOptions options;
  options.kernel_form = GetParam();
  options.survey_heading = 2.3;
  options.survey_origin = {-7.0, 4.0, 0.0};
  options.prior_mean = PriorMean::kConstant;
  options.constant_prior_mean = 0.0;
  const Eigen::Vector3d p0(2.0, 3.0, -5.0);
  const SaliencyGp gp = TrainOrDie(options, {p0}, {0.9});
  const double c = options.signal_variance + options.noise_variance;
  const Eigen::Vector3d along(std::cos(2.3), std::sin(2.3), 0.0);
  const Eigen::Vector3d cross(-std::sin(2.3), std::cos(2.3), 0.0);
  for (double units : {0.0, 1.0, 3.5, 9.9, 10.0, 12.0}) {
    const double k = MelkumyanRamosCovariance(units, options.length_scale, options.signal_variance);
    for (const Eigen::Vector3d& step :
         {Eigen::Vector3d(options.keyframe_spacing * along),
          Eigen::Vector3d(options.trackline_spacing * cross), Eigen::Vector3d(0, 0, 1)}) {
      StatusOr<SaliencyPrediction> prediction = gp.Predict(p0 + units * step);
      ASSERT_TRUE(prediction.ok()) << prediction.status().ToString();
      EXPECT_NEAR(prediction->mean, k * 0.9 / c, 1e-12) << units << " units";
      EXPECT_NEAR(prediction->variance, options.signal_variance - k * k / c, 1e-12);
    }
  }
  // One keyframe spacing along-track is a far smaller step than one metre in world x.
  const double k1 = MelkumyanRamosCovariance(1.0, options.length_scale, options.signal_variance);
  EXPECT_GT(gp.Predict(p0 + Eigen::Vector3d(1.0, 0.0, 0.0))->mean, 0.0);
  EXPECT_LT(gp.Predict(p0 + 2.0 * options.keyframe_spacing * along)->mean, k1 * 0.9 / c);
}

INSTANTIATE_TEST_SUITE_P(Forms, SaliencyGpFormTest,
                         ::testing::Values(KernelForm::kIsotropic, KernelForm::kProduct),
                         [](const ::testing::TestParamInfo<KernelForm>& info) {
                           return std::string(ToString(info.param));
                         });

// ---------------------------------------------------------------------------------------------
// Sparse GP against the dense GP

struct DenseCase {
  double length_scale;
  PriorMean prior_mean;
  KernelForm kernel_form;
};

void PrintTo(const DenseCase& c, std::ostream* os) {
  *os << "l = " << c.length_scale << ", " << ToString(c.prior_mean) << ", "
      << ToString(c.kernel_form);
}

class SaliencyGpDenseTest : public ::testing::TestWithParam<DenseCase> {};

TEST_P(SaliencyGpDenseTest, MeanVarianceAndLikelihoodEqualTheDenseGp) {
  SaliencyGpOptions options;
  options.length_scale = GetParam().length_scale;
  options.prior_mean = GetParam().prior_mean;
  options.kernel_form = GetParam().kernel_form;
  options.constant_prior_mean = 0.2;
  options.batch_sharing_min_nonzeros = 0;  // PredictBatch shares its forward substitutions
  options.survey_heading = 0.4;
  options.survey_origin = {100.0, 50.0, 0.0};
  const Eigen::Vector3d low(90.0, 40.0, -6.0), high(110.0, 80.0, -3.0);
  const std::vector<Eigen::Vector3d> training = RandomPositions(200, low, high, /*seed=*/1);
  const std::vector<double> saliency = RandomSaliency(200, /*seed=*/2);
  const SaliencyGp gp = TrainOrDie(options, training, saliency);
  const DenseGp dense(options, training, saliency);
  EXPECT_EQ(gp.num_training_points(), 200);
  EXPECT_NEAR(gp.prior_mean(), dense.prior_mean(), 1e-14);
  EXPECT_NEAR(gp.LogMarginalLikelihood(), dense.log_marginal_likelihood(),
              1e-9 * std::abs(dense.log_marginal_likelihood()));

  // 80 queries among the data, 20 far away (farther than l from every point: the prior).
  std::vector<Eigen::Vector3d> queries = RandomPositions(80, low, high, /*seed=*/3);
  const std::vector<Eigen::Vector3d> far =
      RandomPositions(20, {300.0, 300.0, -10.0}, {400.0, 400.0, 10.0}, /*seed=*/4);
  queries.insert(queries.begin() + 37, far.begin(), far.end());
  int near_data = 0;
  std::vector<SaliencyPrediction> batch;
  ASSERT_TRUE(gp.PredictBatch(queries, &batch).ok());
  ASSERT_EQ(batch.size(), queries.size());
  for (size_t q = 0; q < queries.size(); ++q) {
    StatusOr<SaliencyPrediction> sparse = gp.Predict(queries[q]);
    ASSERT_TRUE(sparse.ok()) << sparse.status().ToString();
    const SaliencyPrediction expected = dense.Predict(queries[q]);
    EXPECT_NEAR(sparse->mean, expected.mean, 1e-9) << "query " << q;
    EXPECT_NEAR(sparse->variance, expected.variance, 1e-9) << "query " << q;
    EXPECT_NEAR(batch[q].mean, sparse->mean, 1e-12) << "query " << q;
    EXPECT_NEAR(batch[q].variance, sparse->variance, 1e-12) << "query " << q;
    near_data += sparse->variance < options.signal_variance - 1e-6;
  }
  EXPECT_GE(near_data, 75);  // the near queries really are informed by the data
  for (const Eigen::Vector3d& x : far) {
    const SaliencyPrediction prediction = *gp.Predict(x);
    EXPECT_EQ(prediction.mean, gp.prior_mean());
    EXPECT_EQ(prediction.variance, options.signal_variance);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SaliencyGpDenseTest,
    ::testing::Values(DenseCase{10.0, PriorMean::kTrainingMean, KernelForm::kIsotropic},
                      DenseCase{10.0, PriorMean::kConstant, KernelForm::kIsotropic},
                      DenseCase{3.0, PriorMean::kTrainingMean, KernelForm::kIsotropic},
                      DenseCase{10.0, PriorMean::kTrainingMean, KernelForm::kProduct},
                      DenseCase{3.0, PriorMean::kConstant, KernelForm::kProduct}),
    [](const ::testing::TestParamInfo<DenseCase>& info) {
      return "l" + std::to_string(static_cast<int>(info.param.length_scale)) +
             ToString(info.param.prior_mean) + ToString(info.param.kernel_form);
    });

TEST(SaliencyGp, RepeatedTrainingPositionsAreAccepted) {
  SaliencyGpOptions options;
  std::vector<Eigen::Vector3d> training = RandomPositions(40, {0, 0, -5}, {10, 20, -5}, 5);
  const std::vector<Eigen::Vector3d> copy = training;
  training.insert(training.end(), copy.begin(), copy.end());         // every position twice,
  training.insert(training.end(), copy.begin(), copy.begin() + 10);  // some three times
  const std::vector<double> saliency = RandomSaliency(static_cast<int>(training.size()), 6);
  const SaliencyGp gp = TrainOrDie(options, training, saliency);
  const DenseGp dense(options, training, saliency);
  EXPECT_NEAR(gp.LogMarginalLikelihood(), dense.log_marginal_likelihood(),
              1e-9 * std::abs(dense.log_marginal_likelihood()));
  for (const Eigen::Vector3d& x : RandomPositions(30, {0, 0, -6}, {10, 20, -4}, 8)) {
    const SaliencyPrediction expected = dense.Predict(x);
    EXPECT_NEAR(gp.Predict(x)->mean, expected.mean, 1e-9);
    EXPECT_NEAR(gp.Predict(x)->variance, expected.variance, 1e-9);
  }
  // At a repeated position the variance is below that of a single observation there.
  const SaliencyGp single = TrainOrDie(options, {copy[0]}, {0.5});
  EXPECT_LT(gp.Predict(copy[0])->variance, single.Predict(copy[0])->variance);
}

TEST(SaliencyGp, WithoutTrainingPointsPredictsThePrior) {
  SaliencyGpOptions options;
  options.constant_prior_mean = 0.35;
  const SaliencyGp gp = TrainOrDie(options, {}, {});
  EXPECT_TRUE(gp.is_trained());
  EXPECT_EQ(gp.num_training_points(), 0);
  EXPECT_EQ(gp.LogMarginalLikelihood(), 0.0);
  StatusOr<SaliencyPrediction> prediction = gp.Predict({1.0, 2.0, 3.0});
  ASSERT_TRUE(prediction.ok());
  EXPECT_EQ(prediction->mean, 0.35);  // the constant (also kTrainingMean's without data)
  EXPECT_EQ(prediction->variance, options.signal_variance);
  std::vector<SaliencyPrediction> batch;
  ASSERT_TRUE(gp.PredictBatch({{0, 0, 0}, {5, 5, 5}}, &batch).ok());
  ASSERT_EQ(batch.size(), 2u);
  EXPECT_EQ(batch[1].mean, 0.35);
}

TEST(SaliencyGp, FarFromDataRevertsToTheChosenPriorMean) {
  const std::vector<Eigen::Vector3d> training = {{0, 0, 0}, {0.5, 0, 0}, {1, 0, 0}};
  const std::vector<double> saliency = {0.2, 0.6, 0.7};
  SaliencyGpOptions options;
  options.prior_mean = PriorMean::kTrainingMean;
  EXPECT_NEAR(TrainOrDie(options, training, saliency).Predict({500, 0, 0})->mean, 0.5, 1e-15);
  options.prior_mean = PriorMean::kConstant;
  options.constant_prior_mean = 0.1;
  const SaliencyGp constant = TrainOrDie(options, training, saliency);
  EXPECT_EQ(constant.Predict({500, 0, 0})->mean, 0.1);
  EXPECT_GT(constant.Predict({0.5, 0, 0})->mean, 0.1);
}

TEST(SaliencyGp, CopiesShareTheTrainedModelAndRetrainingOneLeavesTheOther) {
  const std::vector<Eigen::Vector3d> training = RandomPositions(50, {0, 0, 0}, {10, 10, 0}, 9);
  SaliencyGp gp = TrainOrDie(SaliencyGpOptions(), training, RandomSaliency(50, 10));
  const SaliencyGp copy = gp;
  const Eigen::Vector3d x(5.0, 5.0, 0.0);
  const SaliencyPrediction before = *gp.Predict(x);
  EXPECT_EQ(copy.Predict(x)->mean, before.mean);
  ASSERT_TRUE(gp.Train(training, RandomSaliency(50, 11)).ok());
  EXPECT_NE(gp.Predict(x)->mean, before.mean);
  EXPECT_EQ(copy.Predict(x)->mean, before.mean);
  EXPECT_EQ(copy.Predict(x)->variance, before.variance);
  const SaliencyGp moved = std::move(gp);
  EXPECT_EQ(moved.num_training_points(), 50);
}

TEST(SaliencyGp, ConcurrentAndBatchPredictionsEqualSequentialOnes) {
  SaliencyGpOptions options;
  options.batch_sharing_min_nonzeros = 0;
  const std::vector<Eigen::Vector3d> training = Lawnmower(options, 8, 60);
  std::vector<double> saliency(training.size());
  for (size_t i = 0; i < training.size(); ++i) saliency[i] = 0.5 + 0.4 * std::sin(0.05 * i);
  const SaliencyGp gp = TrainOrDie(options, training, saliency);
  // More queries than PredictBatch takes in one window (1,024).
  const std::vector<Eigen::Vector3d> queries =
      RandomPositions(1500, {-2, -2, -6}, {32, 16, -4}, 12);
  std::vector<SaliencyPrediction> expected(queries.size());
  for (size_t q = 0; q < queries.size(); ++q) expected[q] = *gp.Predict(queries[q]);
  std::vector<SaliencyPrediction> first(queries.size()), second;
  std::thread single([&] {
    for (size_t q = 0; q < queries.size(); ++q) first[q] = *gp.Predict(queries[q]);
  });
  std::thread batched([&] { EXPECT_TRUE(gp.PredictBatch(queries, &second).ok()); });
  single.join();
  batched.join();
  for (size_t q = 0; q < queries.size(); ++q) {
    EXPECT_EQ(first[q].mean, expected[q].mean);
    EXPECT_EQ(first[q].variance, expected[q].variance);
    EXPECT_NEAR(second[q].mean, expected[q].mean, 1e-12);
    EXPECT_NEAR(second[q].variance, expected[q].variance, 1e-12);
  }
}

// ---------------------------------------------------------------------------------------------
// Bad input

TEST(SaliencyGp, InvalidOptionsAreRefusedNamingTheField) {
  const auto expect_refused = [](SaliencyGpOptions options, const std::string& field) {
    const Status status = options.Validate();
    EXPECT_EQ(status.code(), StatusCode::kInvalidArgument) << field;
    EXPECT_TRUE(Contains(status, "SaliencyGpOptions." + field)) << status.ToString();
    EXPECT_FALSE(SaliencyGp::Create(options).ok()) << field;
  };
  EXPECT_TRUE(SaliencyGpOptions().Validate().ok());
  SaliencyGpOptions options;
  options.length_scale = -1.0;
  expect_refused(options, "length_scale must be finite and > 0, got -1");
  options = SaliencyGpOptions();
  options.signal_variance = 0.0;
  expect_refused(options, "signal_variance");
  options = SaliencyGpOptions();
  options.noise_variance = 0.0;
  expect_refused(options, "noise_variance");
  options = SaliencyGpOptions();
  options.keyframe_spacing = kNaN;
  expect_refused(options, "keyframe_spacing");
  options = SaliencyGpOptions();
  options.trackline_spacing = kInf;
  expect_refused(options, "trackline_spacing");
  options = SaliencyGpOptions();
  options.survey_origin.y() = kNaN;
  expect_refused(options, "survey_origin");
  options = SaliencyGpOptions();
  options.survey_heading = kInf;
  expect_refused(options, "survey_heading");
  options = SaliencyGpOptions();
  options.constant_prior_mean = 1.5;
  expect_refused(options, "constant_prior_mean must be in [0, 1], got 1.5");
  options = SaliencyGpOptions();
  options.batch_sharing_min_nonzeros = -1;
  expect_refused(options, "batch_sharing_min_nonzeros");
}

TEST(SaliencyGp, BadTrainingDataIsRefusedNamingIndexAndValue) {
  SaliencyGp gp;
  const std::vector<Eigen::Vector3d> three = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  Status status = gp.Train(three, {0.1, 0.2});
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(Contains(status, "positions has 3 entries but saliency has 2")) << status.message();
  status = gp.Train(three, {0.1, 1.5, 0.2});
  EXPECT_TRUE(Contains(status, "saliency[1] = 1.5 is not in [0, 1]")) << status.message();
  status = gp.Train(three, {0.1, 0.2, -0.01});
  EXPECT_TRUE(Contains(status, "saliency[2] = -0.01")) << status.message();
  status = gp.Train(three, {kNaN, 0.2, 0.3});
  EXPECT_TRUE(Contains(status, "saliency[0] = nan")) << status.message();
  status = gp.Train({{0, 0, 0}, {1, kNaN, 0}, {2, 0, 0}}, {0.1, 0.2, 0.3});
  EXPECT_TRUE(Contains(status, "positions[1] = (1, nan, 0) is not finite")) << status.message();
  status = gp.Train({{0, 0, 0}, {1, 0, 0}, {1e300, 0, 0}}, {0.1, 0.2, 0.3});
  EXPECT_TRUE(Contains(status, "positions[2]")) << status.message();
  EXPECT_TRUE(Contains(status, "too far")) << status.message();
  EXPECT_FALSE(gp.is_trained());

  // A failed Train keeps the previous training.
  ASSERT_TRUE(gp.Train(three, {0.1, 0.2, 0.3}).ok());
  EXPECT_FALSE(gp.Train(three, {0.1, 0.2, 3.0}).ok());
  EXPECT_EQ(gp.num_training_points(), 3);
  EXPECT_TRUE(gp.Predict({0, 0, 0}).ok());
}

TEST(SaliencyGp, PredictionErrors) {
  SaliencyGp gp;
  StatusOr<SaliencyPrediction> prediction = gp.Predict({0, 0, 0});
  EXPECT_EQ(prediction.status().code(), StatusCode::kFailedPrecondition);
  std::vector<SaliencyPrediction> batch;
  EXPECT_EQ(gp.PredictBatch({{0, 0, 0}}, &batch).code(), StatusCode::kFailedPrecondition);
  ASSERT_TRUE(gp.Train({{0, 0, 0}}, {0.5}).ok());
  prediction = gp.Predict({kNaN, 0, 0});
  EXPECT_EQ(prediction.status().code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(Contains(prediction.status(), "nan")) << prediction.status().message();
  const Status status = gp.PredictBatch({{0, 0, 0}, {1, 1, 1}, {0, 0, 0}, {0, kInf, 0}}, &batch);
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(Contains(status, "positions[3]")) << status.message();
  EXPECT_EQ(gp.PredictBatch({{0, 0, 0}}, nullptr).code(), StatusCode::kInvalidArgument);
}

// ---------------------------------------------------------------------------------------------
// Hyper-parameter fitting

// A lawnmower survey over a salient rectangle (0.8) in non-salient ground (0.1), with small
// noise: a clear pattern on a scale of a few keyframe and trackline spacings.
struct PatternData {
  SaliencyGpOptions options;
  std::vector<Eigen::Vector3d> positions;
  std::vector<double> saliency;
};

PatternData SalientRectangle() {
  PatternData data;
  data.options.survey_heading = 0.3;
  data.options.survey_origin = {20.0, 10.0, 0.0};
  data.positions = Lawnmower(data.options, 8, 32);
  const SurveyMetric metric(data.options);
  std::mt19937 rng(21);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (const Eigen::Vector3d& p : data.positions) {
    const Eigen::Vector3d s = metric.ToSurveyFrame(p);
    const bool salient = s.x() > 4.0 && s.x() < 11.0 && s.y() > 3.0 && s.y() < 10.0;
    data.saliency.push_back(std::clamp((salient ? 0.8 : 0.1) + noise(rng), 0.0, 1.0));
  }
  return data;
}

void ExpectInside(const SaliencyGpOptions& fitted, const SaliencyGpFitOptions& fit) {
  EXPECT_GE(fitted.length_scale, fit.min_length_scale);
  EXPECT_LE(fitted.length_scale, fit.max_length_scale);
  EXPECT_GE(fitted.signal_variance, fit.min_signal_variance);
  EXPECT_LE(fitted.signal_variance, fit.max_signal_variance);
  EXPECT_GE(fitted.noise_variance, fit.min_noise_variance);
  EXPECT_LE(fitted.noise_variance, fit.max_noise_variance);
}

TEST(SaliencyGpFit, ImprovesOnTheDefaultsForASalientPatternAndStaysInBounds) {
  const PatternData data = SalientRectangle();
  const SaliencyGpFitOptions fit;
  SaliencyGpFitSummary summary;
  StatusOr<SaliencyGpOptions> fitted =
      FitSaliencyGpHyperparameters(data.options, data.positions, data.saliency, fit, &summary);
  ASSERT_TRUE(fitted.ok()) << fitted.status().ToString();
  ExpectInside(*fitted, fit);
  const double default_likelihood =
      TrainOrDie(data.options, data.positions, data.saliency).LogMarginalLikelihood();
  const double fitted_likelihood =
      TrainOrDie(*fitted, data.positions, data.saliency).LogMarginalLikelihood();
  EXPECT_NEAR(summary.start_log_marginal_likelihood, default_likelihood, 1e-9);
  EXPECT_NEAR(summary.log_marginal_likelihood, fitted_likelihood,
              1e-8 * std::abs(fitted_likelihood));
  // The defaults (σ0 = 10 for data in [0, 1], σn² = 0.75 for noise of 0.05²) are far off.
  EXPECT_GT(fitted_likelihood, default_likelihood + 100.0) << summary.ToString();
  EXPECT_LT(fitted->noise_variance, 0.05);
  EXPECT_LT(fitted->signal_variance, 1.0);
  // Everything else is kept.
  EXPECT_EQ(fitted->survey_heading, data.options.survey_heading);
  EXPECT_EQ(fitted->prior_mean, data.options.prior_mean);
  std::printf("salient rectangle: %s; l = %.3g, sigma0 = %.3g, noise = %.3g\n",
              summary.ToString().c_str(), fitted->length_scale, fitted->signal_variance,
              fitted->noise_variance);
}

TEST(SaliencyGpFit, RecoversTheHyperparametersOfDataSampledFromTheGp) {
  // Sampling needs a positive semi-definite kernel: the product form.
  SaliencyGpOptions truth;
  truth.kernel_form = KernelForm::kProduct;
  truth.length_scale = 6.0;
  truth.signal_variance = 0.04;
  truth.noise_variance = 0.0025;
  truth.survey_heading = -0.5;
  const std::vector<Eigen::Vector3d> positions = Lawnmower(truth, 10, 32);
  const int n = static_cast<int>(positions.size());
  // y = 0.5 + f + ε with f ~ GP(0, k): a sample through the dense Cholesky factor of K + σn² I.
  const DenseGp dense(truth, positions, std::vector<double>(n, 0.5));
  Eigen::MatrixXd C(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) C(i, j) = dense.Kernel(positions[i], positions[j]);
    C(i, i) += truth.noise_variance;
  }
  std::mt19937 rng(33);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd z(n);
  for (int i = 0; i < n; ++i) z[i] = normal(rng);
  const Eigen::VectorXd f = Eigen::LLT<Eigen::MatrixXd>(C).matrixL() * z;
  std::vector<double> saliency(n);
  for (int i = 0; i < n; ++i) saliency[i] = std::clamp(0.5 + f[i], 0.0, 1.0);

  SaliencyGpOptions start;  // the defaults, in the product form, around the data's own mean
  start.kernel_form = KernelForm::kProduct;
  start.survey_heading = truth.survey_heading;
  start.prior_mean = PriorMean::kTrainingMean;
  SaliencyGpFitOptions fit;
  fit.max_length_scale = 12.0;  // twice the truth; keeps the test fast
  fit.min_signal_variance = 1e-3;  // below the truth's 0.04 (the default floor is 0.1)
  SaliencyGpFitSummary summary;
  StatusOr<SaliencyGpOptions> fitted =
      FitSaliencyGpHyperparameters(start, positions, saliency, fit, &summary);
  ASSERT_TRUE(fitted.ok()) << fitted.status().ToString();
  ExpectInside(*fitted, fit);
  EXPECT_GE(summary.log_marginal_likelihood, summary.start_log_marginal_likelihood);
  const double truth_likelihood = TrainOrDie(truth, positions, saliency).LogMarginalLikelihood();
  EXPECT_GE(summary.log_marginal_likelihood, truth_likelihood - 1e-6);
  EXPECT_GT(fitted->length_scale, truth.length_scale / 1.5);
  EXPECT_LT(fitted->length_scale, truth.length_scale * 1.5);
  EXPECT_GT(fitted->signal_variance, truth.signal_variance / 3.0);
  EXPECT_LT(fitted->signal_variance, truth.signal_variance * 3.0);
  EXPECT_GT(fitted->noise_variance, truth.noise_variance / 2.0);
  EXPECT_LT(fitted->noise_variance, truth.noise_variance * 2.0);
  std::printf("GP sample: %s; l = %.3g (6), sigma0 = %.3g (0.04), noise = %.3g (0.0025)\n",
              summary.ToString().c_str(), fitted->length_scale, fitted->signal_variance,
              fitted->noise_variance);
}

// One homogeneous salient trackline (the first of a survey) says nothing about the next one:
// with the defaults (fixed prior mean 0, σ0 ≥ 0.1, l capped by the tracklines seen) the fitted GP
// must not predict the next trackline salient with confidence, as the training mean, a σ0 of 1e-3
// and a long l once did (μ 0.85, σ² 0.001 where the truth was 0.15).
TEST(SaliencyGpFit, OneHomogeneousTracklineLeavesTheNextOneUncertain) {
  SaliencyGpOptions options;
  options.keyframe_spacing = 0.5;
  options.trackline_spacing = 0.6;
  const std::vector<Eigen::Vector3d> positions = Lawnmower(options, 1, 21);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.03);
  std::vector<double> saliency;
  for (size_t i = 0; i < positions.size(); ++i) saliency.push_back(std::clamp(0.85 + noise(rng), 0.0, 1.0));
  StatusOr<SaliencyGpOptions> fitted =
      FitSaliencyGpHyperparameters(options, positions, saliency, SaliencyGpFitOptions{});
  ASSERT_TRUE(fitted.ok()) << fitted.status().ToString();
  // One trackline: span 0, so the support across tracklines is capped at 2 trackline spacings
  // (along the trackline l is free).
  EXPECT_LE(fitted->length_scale * fitted->cross_track_length_ratio, 2.0 + 1e-9);
  EXPECT_GE(fitted->signal_variance, 0.1);
  const SaliencyGp gp = TrainOrDie(*fitted, positions, saliency);
  const SurveyMetric metric(*fitted);
  for (double along : {1.0, 5.0, 9.0}) {
    const Eigen::Vector3d next_trackline =
        metric.rotation_world_survey() * Eigen::Vector3d(along, options.trackline_spacing, -5.0);
    StatusOr<SaliencyPrediction> prediction = gp.Predict(next_trackline);
    ASSERT_TRUE(prediction.ok());
    // Mostly the prior (0, σ0 ≥ 0.1): the next trackline is not predicted salient.
    EXPECT_LT(prediction->mean, 0.3) << along;
    EXPECT_GE(prediction->variance, 0.08) << along;
  }
  // On the trackline itself it has learned the saliency.
  StatusOr<SaliencyPrediction> on_it = gp.Predict(positions[10]);
  ASSERT_TRUE(on_it.ok());
  EXPECT_NEAR(on_it->mean, 0.85, 0.05);
  EXPECT_LT(on_it->variance, 0.03);
}

// Bands along the tracklines (every other trackline salient): saliency stays alike far along a
// trackline and changes from one trackline to the next, so the fitted support across tracklines
// is much shorter than along them, and a trackline between two salient ones is not predicted
// salient.
TEST(SaliencyGpFit, BandsAlongTheTracklinesGiveAShortCrossTrackSupport) {
  SaliencyGpOptions options;
  options.keyframe_spacing = 0.5;
  options.trackline_spacing = 0.6;
  const std::vector<Eigen::Vector3d> positions = Lawnmower(options, 6, 24);
  const SurveyMetric metric(options);
  std::mt19937 rng(8);
  std::normal_distribution<double> noise(0.0, 0.03);
  std::vector<double> saliency;
  for (const Eigen::Vector3d& p : positions) {
    const int line = static_cast<int>(std::lround(metric.ToSurveyFrame(p).y() / options.trackline_spacing));
    saliency.push_back(std::clamp((line % 2 == 0 ? 0.8 : 0.1) + noise(rng), 0.0, 1.0));
  }
  StatusOr<SaliencyGpOptions> fitted =
      FitSaliencyGpHyperparameters(options, positions, saliency, SaliencyGpFitOptions{});
  ASSERT_TRUE(fitted.ok()) << fitted.status().ToString();
  EXPECT_LT(fitted->cross_track_length_ratio, 0.5) << "l " << fitted->length_scale;
  EXPECT_LE(fitted->length_scale * fitted->cross_track_length_ratio, 2.0);
  // Trained on the tracklines other than 3 (non-salient, between two salient ones): predicted low.
  std::vector<Eigen::Vector3d> held_positions;
  std::vector<double> held_saliency;
  for (size_t i = 0; i < positions.size(); ++i) {
    const int line = static_cast<int>(std::lround(metric.ToSurveyFrame(positions[i]).y() / options.trackline_spacing));
    if (line == 3) continue;
    held_positions.push_back(positions[i]);
    held_saliency.push_back(saliency[i]);
  }
  const SaliencyGp gp = TrainOrDie(*fitted, held_positions, held_saliency);
  const Eigen::Vector3d on_line_3 =
      metric.rotation_world_survey() * Eigen::Vector3d(6.0, 3 * options.trackline_spacing, -5.0);
  StatusOr<SaliencyPrediction> prediction = gp.Predict(on_line_3);
  ASSERT_TRUE(prediction.ok());
  EXPECT_LT(prediction->mean, 0.5);
}

TEST(SaliencyGpFit, IsDeterministic) {
  const PatternData data = SalientRectangle();
  SaliencyGpFitOptions fit;
  fit.grid_size = 3;
  fit.max_refinement_evaluations = 20;
  SaliencyGpFitSummary first_summary, second_summary;
  const StatusOr<SaliencyGpOptions> first = FitSaliencyGpHyperparameters(
      data.options, data.positions, data.saliency, fit, &first_summary);
  const StatusOr<SaliencyGpOptions> second = FitSaliencyGpHyperparameters(
      data.options, data.positions, data.saliency, fit, &second_summary);
  ASSERT_TRUE(first.ok() && second.ok());
  EXPECT_EQ(first->length_scale, second->length_scale);
  EXPECT_EQ(first->signal_variance, second->signal_variance);
  EXPECT_EQ(first->noise_variance, second->noise_variance);
  EXPECT_EQ(first_summary.log_marginal_likelihood, second_summary.log_marginal_likelihood);
  EXPECT_EQ(first_summary.num_evaluations, second_summary.num_evaluations);
}

TEST(SaliencyGpFit, EqualBoundsFixTheHyperparameters) {
  const PatternData data = SalientRectangle();
  SaliencyGpFitOptions fit;
  fit.min_length_scale = fit.max_length_scale = 4.0;
  fit.min_signal_variance = fit.max_signal_variance = 0.5;
  fit.min_noise_variance = fit.max_noise_variance = 0.01;
  SaliencyGpFitSummary summary;
  StatusOr<SaliencyGpOptions> fitted =
      FitSaliencyGpHyperparameters(data.options, data.positions, data.saliency, fit, &summary);
  ASSERT_TRUE(fitted.ok()) << fitted.status().ToString();
  EXPECT_DOUBLE_EQ(fitted->length_scale, 4.0);
  EXPECT_DOUBLE_EQ(fitted->signal_variance, 0.5);
  EXPECT_DOUBLE_EQ(fitted->noise_variance, 0.01);
  EXPECT_NEAR(summary.log_marginal_likelihood,
              TrainOrDie(*fitted, data.positions, data.saliency).LogMarginalLikelihood(), 1e-8);
}

TEST(SaliencyGpFit, BadInputIsRefused) {
  const PatternData data = SalientRectangle();
  SaliencyGpFitOptions fit;
  fit.min_length_scale = 0.0;
  Status status =
      FitSaliencyGpHyperparameters(data.options, data.positions, data.saliency, fit).status();
  EXPECT_TRUE(Contains(status, "SaliencyGpFitOptions.min_length_scale")) << status.message();
  fit = SaliencyGpFitOptions();
  fit.max_noise_variance = fit.min_noise_variance / 2;
  status = FitSaliencyGpHyperparameters(data.options, data.positions, data.saliency, fit).status();
  EXPECT_TRUE(Contains(status, "SaliencyGpFitOptions.max_noise_variance")) << status.message();
  fit = SaliencyGpFitOptions();
  fit.grid_size = 1;
  status = FitSaliencyGpHyperparameters(data.options, data.positions, data.saliency, fit).status();
  EXPECT_TRUE(Contains(status, "SaliencyGpFitOptions.grid_size")) << status.message();
  fit = SaliencyGpFitOptions();
  SaliencyGpOptions bad_start = data.options;
  bad_start.noise_variance = -1.0;
  status = FitSaliencyGpHyperparameters(bad_start, data.positions, data.saliency, fit).status();
  EXPECT_TRUE(Contains(status, "SaliencyGpOptions.noise_variance")) << status.message();
  status = FitSaliencyGpHyperparameters(data.options, {}, {}, fit).status();
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  std::vector<double> saliency = data.saliency;
  saliency[17] = 2.0;
  status = FitSaliencyGpHyperparameters(data.options, data.positions, saliency, fit).status();
  EXPECT_TRUE(Contains(status, "saliency[17] = 2")) << status.message();
}

// ---------------------------------------------------------------------------------------------
// Performance sanity print (not an assertion): a lawnmower of OASIS_SALIENCY_GP_BENCH_LINES
// tracklines (default 20) of OASIS_SALIENCY_GP_BENCH_PER_LINE keyframes (default 100), 0.5 m
// along-track, 2 m cross-track, default options.

TEST(SaliencyGpPerformance, PrintsTrainAndPredictTimesOnALawnmower) {
  int lines = 20, per_line = 100;
  if (const char* env = std::getenv("OASIS_SALIENCY_GP_BENCH_LINES")) lines = std::atoi(env);
  if (const char* env = std::getenv("OASIS_SALIENCY_GP_BENCH_PER_LINE")) per_line = std::atoi(env);
  lines = std::max(lines, 1);
  per_line = std::max(per_line, 1);
  SaliencyGpOptions options;
  options.survey_heading = 0.25;
  const std::vector<Eigen::Vector3d> training = Lawnmower(options, lines, per_line);
  std::vector<double> saliency(training.size());
  const SurveyMetric metric(options);
  for (size_t i = 0; i < training.size(); ++i) {
    const Eigen::Vector3d s = metric.ToSurveyFrame(training[i]);
    saliency[i] = 0.5 + 0.4 * std::sin(0.3 * s.x()) * std::cos(0.2 * s.y());
  }
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  SaliencyGp gp;
  const auto t0 = Clock::now();
  ASSERT_TRUE(gp.Train(training, saliency).ok());
  const auto t1 = Clock::now();
  // Queries over the survey area and 2 m beyond, in a path-like order (the planner's poses).
  const Eigen::Vector3d low = options.survey_origin;
  std::vector<Eigen::Vector3d> queries;
  const int num_queries = 1000;
  const double length = per_line * options.keyframe_spacing;
  const double width = lines * options.trackline_spacing;
  for (int q = 0; q < num_queries; ++q) {
    const double t = static_cast<double>(q) / num_queries;
    const Eigen::Vector3d s(-2.0 + (length + 4.0) * std::fmod(7.0 * t, 1.0),
                            -2.0 + (width + 4.0) * t, -5.0);
    queries.push_back(low + metric.rotation_world_survey() * s);
  }
  double checksum = 0.0;
  for (const Eigen::Vector3d& x : queries) checksum += gp.Predict(x)->variance;
  const auto t2 = Clock::now();
  std::vector<SaliencyPrediction> batch;
  ASSERT_TRUE(gp.PredictBatch(queries, &batch).ok());
  const auto t3 = Clock::now();
  double batch_checksum = 0.0;
  for (const SaliencyPrediction& p : batch) batch_checksum += p.variance;
  EXPECT_NEAR(checksum, batch_checksum, 1e-9 * std::abs(checksum));
  std::printf(
      "lawnmower %d x %d = %zu points: Train %.3f s (nnz(L) %lld); Predict %.1f us/query, "
      "PredictBatch %.1f us/query\n",
      lines, per_line, training.size(), seconds(t0, t1),
      static_cast<long long>(gp.factor_nonzeros()), 1e6 * seconds(t1, t2) / num_queries,
      1e6 * seconds(t2, t3) / num_queries);
}

}  // namespace
}  // namespace oasis
