// LinkCalibration: online recalibration of predicted link probabilities against the outcomes of
// the registrations the robot attempts (our addition to METHOD §4).
//
// The link model's P_L can be wrong in level however well g is learned: the saliency GP's
// prediction at a place not yet imaged, the drift that spoils an expected overlap and SLAM's
// screening all stand between a predicted and a real loop closure. So every attempt SLAM makes is
// also scored as a prediction: P_L as the planner would have predicted it (the GP's prediction at
// the new keyframe's position, before its image was seen) beside the outcome. The calibration
// map c is the monotone regression of outcome on prediction, binned:
//
//   bin k of B over [0, 1]:  n_k predictions, s_k successes, Σp_k their sum;
//   knot  x_k = (Σp_k + w c_k)/(n_k + w),   value  y_k = (s_k + w c_k)/(n_k + w),
//
// c_k the bin's centre and w the prior strength (w pseudo-attempts per bin that came true exactly
// as predicted: with no outcomes c is the identity). y is projected onto nondecreasing sequences
// by weighted pool-adjacent-violators (weights n_k + w), and c(p) interpolates (0, 0), (x_k, y_k)
// and (1, 1) linearly: continuous, nondecreasing, c(0) = 0, c(1) = 1.
//
// A prediction's level can be wrong differently where the GP knows the saliency and where it does
// not: on ground not yet imaged its conservative prior mean makes P_L low, over mapped ground it
// is well informed. So the map is fitted per context, C classes of the GP's relative variance at
// the virtual pose, r = σ²/σ0 ∈ [0, 1] (class ⌊r C⌋, the last closed): the predictions of one
// class calibrate only that class.
//
// ProbabilityBins is the tally behind it, and behind the reliability diagram of a run (predicted
// probabilities, binned, against the observed success frequency).
#pragma once

#include <vector>

#include "oasis/base/status.h"
#include "oasis/planning/prior_level.h"

namespace oasis {

// Predictions of an event's probability and their outcomes, in B equal bins over [0, 1] (bin k =
// [k/B, (k+1)/B), the last closed).
class ProbabilityBins {
 public:
  struct Bin {
    double low = 0.0, high = 0.0;  // the bin's range of predicted probabilities
    int predictions = 0;
    int successes = 0;
    double predicted_sum = 0.0;    // Σ of the predicted probabilities in the bin

    double mean_predicted() const;  // NaN for an empty bin
    double observed() const;        // successes / predictions; NaN for an empty bin
    // Pools another tally of the same range (e.g. another run's) into this one.
    Bin& operator+=(const Bin& other) {
      predictions += other.predictions;
      successes += other.successes;
      predicted_sum += other.predicted_sum;
      return *this;
    }
  };

  // InvalidArgument naming `bins` unless in [1, 1000].
  static StatusOr<ProbabilityBins> Create(int bins);
  ProbabilityBins() : ProbabilityBins(10) {}

  // InvalidArgument "predicted probability must be in [0, 1], got …" (nothing recorded).
  Status Add(double predicted, bool success);

  const std::vector<Bin>& bins() const { return bins_; }
  int predictions() const { return predictions_; }
  int successes() const { return successes_; }
  double predicted_sum() const { return predicted_sum_; }

 private:
  explicit ProbabilityBins(int bins);

  std::vector<Bin> bins_;
  int predictions_ = 0;
  int successes_ = 0;
  double predicted_sum_ = 0.0;
};

// How demanding a bound on a reliability diagram is for bins of these sizes: the probability that
// calibrated predictions would leave every bin of at least `min_predictions` within `tolerance`
// of its mean prediction, |observed − mean predicted| ≤ tolerance. Each bin's successes are taken
// as Binomial(n, p̄), p̄ its mean prediction (attempts calibrated at their own probabilities
// scatter a little less: a Poisson-binomial has at most that variance), independent across
// bins, so the probability is the product over the bins of the exact binomial sums. 1 when no bin
// qualifies. (A bin of 20 attempts at 0.5 is within 0.10 with probability 0.737.)
double CalibratedChanceWithin(const std::vector<ProbabilityBins::Bin>& bins, int min_predictions,
                              double tolerance);

struct LinkCalibrationOptions {
  // Bins over the predicted probability. Default 10, range [1, 1000].
  int bins = 10;
  // w, pseudo-attempts per bin at the identity. Default 3, range (0, 1e9]: the map moves halfway
  // to a bin's observed frequency after w outcomes in it. (Was 10: a run's mid-range bins hold
  // 10–20 attempts, so 10 held the map near the identity for most of a run; 3 cut the reliability
  // bins more than 2 standard errors off from 31 to 22, on five scenarios and seeds 1–3 and 6–10;
  // docs/predictions.md §2d.)
  double prior_strength = 3.0;
  // Choose w from the outcomes instead, at every refit: the candidate of
  // DefaultPriorStrengthCandidates() with the largest beta-binomial evidence of the outcomes
  // under the identity (each bin's prior mean its mean prediction; prior_strength.h),
  // prior_strength when none beats it. Default false: one w for all bins, chosen where most
  // bins agree with the identity, let the few that do not chase the latest regime (on basin-band
  // the largest reliability gap went from 0.13 to 0.36; docs/predictions.md §2).
  bool fit_prior_strength = false;
  // The map's form.
  //  kBinned (default): the binned monotone regression above, w pseudo-attempts per bin at the
  //   identity: each bin learns its own level, so a regime that ends (basin-band's salient first
  //   trackline) misleads only the bins it filled.
  //  kLogitLinear: c(p) = σ(a + b logit p), (a, b) the penalized likelihood fit of the context's
  //   outcomes (prior_level.h; penalty λ/2 (a² + (b − 1)²) at the identity, λ = logit_penalty).
  //   Two numbers per context, so a run's few hundred attempts move it, and it corrects a map
  //   too flat or too steep as well as one too low; but it follows an early regime as readily
  //   (docs/predictions.md §2c has both measured).
  enum class Form { kBinned, kLogitLinear };
  Form form = Form::kBinned;
  double logit_penalty = 1.0;  // (0, 1e9]
  // C, the classes of the GP's relative variance that are calibrated apart. Default 3 (our
  // choice: mapped, partly known and unknown ground), range [1, 100].
  int contexts = 3;

  Status Validate() const;  // names the field and its value
};

// A copyable value; const methods are thread-safe.
class LinkCalibration {
 public:
  // The identity with default options.
  LinkCalibration();
  static StatusOr<LinkCalibration> Create(const LinkCalibrationOptions& options);

  // Records a prediction and its outcome, made where the GP's relative variance was
  // `relative_variance` (σ²/σ0, clamped to [0, 1]; NaN counts as 1: unknown), and refits that
  // context's map (O(bins)). InvalidArgument for a prediction outside [0, 1] (nothing recorded).
  Status Record(double predicted, bool success, double relative_variance = 0.0);

  // c(predicted) in the context of `relative_variance`; predicted is clamped to [0, 1], NaN
  // stays NaN.
  double Calibrate(double predicted, double relative_variance = 0.0) const;

  const LinkCalibrationOptions& options() const { return options_; }
  // The context class of a relative variance, in [0, contexts).
  int ContextOf(double relative_variance) const;
  // Predictions recorded, over all contexts.
  int predictions() const;
  // Per context (0 ≤ context < options().contexts): the outcomes; with kBinned, the map's knots
  // and values (x_k, y_k), k < bins, after the monotone projection, and the w in use
  // (options().prior_strength, or the fitted one); with kLogitLinear, its (a, b).
  const ProbabilityBins& outcomes(int context = 0) const { return maps_[context].outcomes; }
  const std::vector<double>& knots(int context = 0) const { return maps_[context].knots; }
  const std::vector<double>& values(int context = 0) const { return maps_[context].values; }
  double prior_strength(int context = 0) const { return maps_[context].prior_strength; }
  const PriorLevel& logit_linear(int context = 0) const { return maps_[context].logit_linear; }

 private:
  struct Map {
    ProbabilityBins outcomes;
    ProbabilityBins fine;  // 100 bins: the logit-linear fit's data (kLogitLinear only)
    PriorLevel logit_linear;
    std::vector<double> knots;
    std::vector<double> values;
    double prior_strength = 0.0;
  };
  LinkCalibration(const LinkCalibrationOptions& options, const ProbabilityBins& empty);
  void Fit(Map* map) const;

  LinkCalibrationOptions options_;
  std::vector<Map> maps_;
};

}  // namespace oasis
