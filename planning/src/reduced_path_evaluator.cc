#include "oasis/planning/reduced_path_evaluator.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <vector>

#include "dense_kernels.h"

namespace oasis {
namespace {

constexpr int kBlock = kPoseTangentSize;

// The state's first row of a keyframe (−1 when it is not in the state).
int RowOf(const ReducedPathState& state, int keyframe) {
  const auto it = std::find(state.keyframes.begin(), state.keyframes.end(), keyframe);
  if (it == state.keyframes.end()) return -1;
  return kBlock * (static_cast<int>(it - state.keyframes.begin()) + (state.has_virtual ? 1 : 0));
}

// A new pose's column block of P, P_{rows, cols} B, with rows `first` … `first + m − 1` and the
// k columns from `column` of P (B is k × 6, leading dimension ldb), computed in the kernels into
// a buffer reused across calls (valid until the next one). P is symmetric, so its transpose is
// the block of rows Bᵀ P_{cols, rows}.
Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, kBlock>> ColumnBlock(
    const Eigen::Ref<Eigen::MatrixXd>& P, Eigen::Index first, Eigen::Index m, Eigen::Index column,
    Eigen::Index k, const double* B, Eigen::Index ldb) {
  thread_local std::vector<double> buffer;
  buffer.assign(static_cast<size_t>(m * kBlock), 0.0);
  planning_internal::SelectedDenseKernels().multiply_add(
      m, k, kBlock, P.data() + first + column * P.outerStride(), P.outerStride(), B, ldb,
      buffer.data(), m);
  return Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, kBlock>>(buffer.data(), m, kBlock);
}

// Writes `block` (m × 6) at rows `row`…, columns `column`… of P and its transpose at the mirror.
template <typename Block>
void SetSymmetricPair(Eigen::Index row, Eigen::Index column, const Block& block,
                      Eigen::Ref<Eigen::MatrixXd> P) {
  P.block(row, column, block.rows(), kBlock) = block;
  P.block(column, row, kBlock, block.rows()) = block.transpose();
}

}  // namespace

StatusOr<ReducedPathEvaluator> ReducedPathEvaluator::Create(const CovarianceRecovery* covariance,
                                                            NodeId current_node,
                                                            UtilityCriterion criterion) {
  if (covariance == nullptr) return InvalidArgumentError("covariance recovery is null");
  const InformationSnapshot& snapshot = *covariance->snapshot();
  OASIS_ASSIGN_OR_RETURN(const int current_index, snapshot.IndexOf(current_node));
  if (snapshot.is_fixed(current_index)) {
    return FailedPreconditionError("the current node " + std::to_string(current_node) +
                                   " is fixed: its covariance is zero");
  }
  OASIS_ASSIGN_OR_RETURN(KeyframeCovarianceCache cache,
                         KeyframeCovarianceCache::Create(covariance, current_index));
  auto root = std::make_shared<ReducedPathState>();
  root->keyframes = {current_index};
  root->covariance = cache.Block(current_index, current_index);
  const Eigen::LLT<Eigen::MatrixXd> prior(root->covariance);
  if (prior.info() != Eigen::Success) {
    return NumericalFailureError("the covariance of the current node " +
                                 std::to_string(current_node) + " is not positive definite");
  }
  root->prior_factor = std::make_shared<const Eigen::MatrixXd>(prior.matrixL());
  ReducedPathEvaluator evaluator(covariance, std::move(cache), criterion);
  evaluator.root_ = std::move(root);
  return evaluator;
}

ReducedPathEvaluator::ReducedPathEvaluator(const CovarianceRecovery* covariance,
                                           KeyframeCovarianceCache cache,
                                           UtilityCriterion criterion)
    : covariance_(covariance),
      cache_(std::make_unique<KeyframeCovarianceCache>(std::move(cache))),
      criterion_(criterion) {}

// x_k = F x_{k−1} + w replaces x_{k−1} in rows 0–5; from the root (`from_current`), x_{k−1} is c
// in rows 6–11 and stays.
void ReducedPathEvaluator::Predict(const EdgeStep& step, bool from_current,
                                   Eigen::Ref<Eigen::MatrixXd> P) const {
  const Eigen::Index n = P.rows();
  const Eigen::Index first = from_current ? kBlock : 0;  // the columns x_k's rows get
  const Eigen::Index m = n - first;
  // x_k's new column block, (F P_{x,·})ᵀ = P_{·,x} Fᵀ over rows first … n − 1.
  const Matrix6d transition_transpose = step.transition.transpose();
  const auto column =
      ColumnBlock(P, first, m, first, kBlock, transition_transpose.data(), kBlock);
  const Matrix6d variance =
      step.transition * column.topRows<kBlock>() + step.process_covariance;  // F Σ Fᵀ + Q
  SetSymmetricPair(first, 0, column, P);
  P.topLeftCorner<kBlock, kBlock>() = 0.5 * (variance + variance.transpose());
}

// Keyframe t enters by its regression on the state's keyframes S under the prior: P grows from
// n to n + 6 rows (P and L are allocated at their final size), L (the state's growing prior
// factor) from s to s + 6.
Status ReducedPathEvaluator::Augment(int keyframe, Eigen::Index n, ReducedPathState* state,
                                     Eigen::MatrixXd* prior_factor) const {
  Eigen::MatrixXd& P = state->covariance;
  const Eigen::Index s = n - kBlock;  // 6|S|: x_k's rows come first
  const auto L = prior_factor->topLeftCorner(s, s);
  // b = L⁻¹ Σ_{S,t} and Aᵀ = L⁻ᵀ b, by substitution in the kernels.
  const planning_internal::DenseKernels& kernels = planning_internal::SelectedDenseKernels();
  Eigen::Matrix<double, Eigen::Dynamic, kBlock> b(s, kBlock);
  for (Eigen::Index k = 0; k < s / kBlock; ++k) {
    b.middleRows<kBlock>(kBlock * k) = cache_->Block(state->keyframes[k], keyframe);
  }
  kernels.solve_lower(s, kBlock, L.data(), L.outerStride(), b.data(), s);
  Eigen::Matrix<double, Eigen::Dynamic, kBlock> a = b;  // Aᵀ
  kernels.solve_lower_transposed(s, kBlock, L.data(), L.outerStride(), a.data(), s);
  const Matrix6d conditional = cache_->Block(keyframe, keyframe) - b.transpose() * b;
  const Eigen::LLT<Matrix6d> conditional_factor(conditional);
  if (conditional_factor.info() != Eigen::Success) {
    return NumericalFailureError(
        "the prior joint covariance of the path's keyframes is singular at node " +
        std::to_string(covariance_->snapshot()->node_id(keyframe)));
  }
  // t's new column block, (A P_{S,·})ᵀ = P_{·,S} Aᵀ over rows 0 … n − 1.
  const auto column = ColumnBlock(P, 0, n, kBlock, s, a.data(), s);
  const Matrix6d variance = conditional + column.middleRows(kBlock, s).transpose() * a;
  SetSymmetricPair(0, n, column, P);
  P.block<kBlock, kBlock>(n, n) = 0.5 * (variance + variance.transpose());
  prior_factor->block(0, s, s, kBlock).setZero();
  prior_factor->block(s, 0, kBlock, s) = b.transpose();
  prior_factor->block<kBlock, kBlock>(s, s) = conditional_factor.matrixL();
  state->keyframes.push_back(keyframe);
  return Status::Ok();
}

// P ← P − G (I + Vᵀ P_II V)⁻¹ Gᵀ with G = P_{·,I} V: the information form's Λ + E Ω Eᵀ, inverted
// by Woodbury, as a symmetric rank-q update of P. A fixed target's rows of V are dropped (its pose
// is exact). With LLᵀ = I + Vᵀ P_II V and X = G L⁻ᵀ, the update is P ← P − X Xᵀ; the n × q and
// n × n products run in the kernels of dense_kernels.h.
Status ReducedPathEvaluator::Update(const EdgeStep& step, const ReducedPathState& state,
                                    Eigen::Ref<Eigen::MatrixXd> P) const {
  const Eigen::MatrixXd& V = step.measurement_root;
  const Eigen::Index q = V.cols();
  if (q == 0) return Status::Ok();
  // (first state row, first row of V) of each pose the measurements touch: x_k, then the targets.
  thread_local std::vector<std::pair<int, int>> poses;  // reused across steps, as the buffers
  poses.assign(1, {0, 0});
  for (size_t j = 0; j < step.registration_targets.size(); ++j) {
    const int row = RowOf(state, step.registration_targets[j]);
    if (row >= 0) poses.emplace_back(row, kBlock * (1 + static_cast<int>(j)));  // else fixed
  }
  const planning_internal::DenseKernels& kernels = planning_internal::SelectedDenseKernels();
  const Eigen::Index n = P.rows();
  thread_local std::vector<double> buffer;  // G (then X) and I + Vᵀ P_II V
  buffer.resize(static_cast<size_t>((n + q) * q));
  Eigen::Map<Eigen::MatrixXd> G(buffer.data(), n, q);
  Eigen::Map<Eigen::MatrixXd> inner(buffer.data() + n * q, q, q);
  G.setZero();
  for (const auto& [state_row, v_row] : poses) {
    kernels.multiply_add(n, kBlock, q, P.data() + state_row * P.outerStride(), P.outerStride(),
                         V.data() + v_row, V.outerStride(), G.data(), n);
  }
  inner.setIdentity();
  for (const auto& [state_row, v_row] : poses) {  // inner dimension 6: no blocked product
    inner.noalias() +=
        V.middleRows<kBlock>(v_row).transpose().lazyProduct(G.middleRows<kBlock>(state_row));
  }
  const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> factor(inner);  // in place, in the buffer
  if (factor.info() != Eigen::Success) {
    return NumericalFailureError("a path's measurement update is not positive definite");
  }
  kernels.solve_lower_transposed_right(n, q, factor.matrixLLT().data(), q, G.data(), n);
  kernels.subtract_gram(n, q, G.data(), n, P.data(), P.outerStride());
  return Status::Ok();
}

Status ReducedPathEvaluator::Prepare(const EdgeInformation& edge) const {
  const InformationSnapshot& snapshot = *covariance_->snapshot();
  std::vector<int> targets;
  for (const EdgeStep& step : edge.steps) {
    for (int t : step.registration_targets) {
      if (!snapshot.is_fixed(t)) targets.push_back(t);
    }
  }
  return cache_->Cover(targets);
}

// The child's P and L are allocated once, at their final size: x_k's rows (reserved at the root),
// the parent's keyframes, then the keyframes this edge registers with first, in that order.
StatusOr<std::shared_ptr<const ReducedPathState>> ReducedPathEvaluator::Extend(
    const ReducedPathState& state, const EdgeInformation& edge) const {
  const InformationSnapshot& snapshot = *covariance_->snapshot();
  OASIS_RETURN_IF_ERROR(Prepare(edge));
  std::vector<int> entering;
  for (const EdgeStep& step : edge.steps) {
    for (int t : step.registration_targets) {
      if (!snapshot.is_fixed(t) && RowOf(state, t) < 0 &&
          std::find(entering.begin(), entering.end(), t) == entering.end()) {
        entering.push_back(t);
      }
    }
  }
  const Eigen::Index s = state.prior_factor->rows();
  const Eigen::Index s_final = s + kBlock * static_cast<Eigen::Index>(entering.size());
  auto next = std::make_shared<ReducedPathState>();
  next->keyframes.reserve(state.keyframes.size() + entering.size());
  next->keyframes = state.keyframes;
  next->has_virtual = true;
  next->covariance.resize(kBlock + s_final, kBlock + s_final);
  if (state.has_virtual) {
    next->covariance.topLeftCorner(kBlock + s, kBlock + s) = state.covariance;
  } else {
    next->covariance.block(kBlock, kBlock, s, s) = state.covariance;
  }
  // The parent's factor and the entering keyframes' rows; while keyframes enter it is built here
  // (Augment) and next->prior_factor is set at the end.
  Eigen::MatrixXd grown_factor;
  if (entering.empty()) {
    next->prior_factor = state.prior_factor;
  } else {
    grown_factor.resize(s_final, s_final);
    grown_factor.topLeftCorner(s, s) = *state.prior_factor;
  }
  Eigen::Index n = kBlock + s;  // rows of P in use
  bool from_current = !state.has_virtual;
  for (const EdgeStep& step : edge.steps) {
    Predict(step, from_current, next->covariance.topLeftCorner(n, n));
    from_current = false;
    for (int t : step.registration_targets) {
      if (!snapshot.is_fixed(t) && RowOf(*next, t) < 0) {
        OASIS_RETURN_IF_ERROR(Augment(t, n, next.get(), &grown_factor));
        n += kBlock;
      }
    }
    OASIS_RETURN_IF_ERROR(Update(step, *next, next->covariance.topLeftCorner(n, n)));
  }
  if (!entering.empty()) {
    next->prior_factor = std::make_shared<const Eigen::MatrixXd>(std::move(grown_factor));
  }
  return std::shared_ptr<const ReducedPathState>(std::move(next));
}

const char* ReducedPathEvaluator::KernelName() {
  return planning_internal::SelectedDenseKernels().name;
}

StatusOr<PathUncertainty> ReducedPathEvaluator::Uncertainty(const ReducedPathState& state) const {
  PathUncertainty result;
  result.covariance = state.covariance.topLeftCorner<kBlock, kBlock>();
  result.covariance = 0.5 * (result.covariance + result.covariance.transpose()).eval();
  result.uncertainty = Utility(result.covariance, criterion_);
  if (!(result.uncertainty > 0.0)) {
    return NumericalFailureError("the terminating covariance of a path is not positive definite");
  }
  return result;
}

StatusOr<PathUncertainty> ReducedPathEvaluator::Evaluate(
    const std::vector<const EdgeInformation*>& path) const {
  std::shared_ptr<const ReducedPathState> state = Root();
  for (const EdgeInformation* edge : path) {
    OASIS_ASSIGN_OR_RETURN(state, Extend(*state, *edge));
  }
  return Uncertainty(*state);
}

StatusOr<std::vector<PathUncertainty>> ReducedPathEvaluator::EvaluatePrefixes(
    const std::vector<const EdgeInformation*>& path, size_t first) const {
  OASIS_RETURN_IF_ERROR(CheckPrefixLength(path.size(), first));
  std::vector<PathUncertainty> prefixes;
  std::shared_ptr<const ReducedPathState> state = Root();
  if (first == 0) {
    OASIS_ASSIGN_OR_RETURN(PathUncertainty at_root, Uncertainty(*state));
    prefixes.push_back(std::move(at_root));
  }
  for (size_t k = 0; k < path.size(); ++k) {
    OASIS_ASSIGN_OR_RETURN(state, Extend(*state, *path[k]));
    if (k + 1 < first) continue;
    OASIS_ASSIGN_OR_RETURN(PathUncertainty at_end, Uncertainty(*state));
    prefixes.push_back(std::move(at_end));
  }
  return prefixes;
}

}  // namespace oasis
