#pragma once
// GentleBoost [Friedman, Hastie, Tibshirani 2000, "Additive logistic regression", Algorithm 4]
// with regression stumps, the per-face classifier of the supervised pipeline (thesis section 3.3,
// as in Kalogerakis et al. 2010), and a one-vs-rest multi-class wrapper with softmax probabilities.
//
// Binary model: F(x) = sum_m f_m(x), f_m(x) = x[feature_m] <= threshold_m ? left_m : right_m,
// each stump fitted by weighted least squares to y in {-1, +1}, shrunk by the learning rate, then
// w_i <- w_i exp(-y_i f_m(x_i)). F is a real confidence: P(y = +1 | x) ~ 1 / (1 + exp(-2 F(x))).
// Features are sorted once per column; a round scans each (sampled) feature once, in parallel.
// Stumps make F additive in the features (sum_j g_j(x_j), no interactions): an XOR of two raw
// features is out of reach (test_gentle_boost shows ~70%) unless a feature exposes the interaction.
#include <Eigen/Core>
#include <cstdint>
#include <iosfwd>
#include <vector>

#include "util/run_control.h"

namespace partscope {

struct GentleBoostOptions {
  int rounds = 200;            // boosting rounds (= stumps per binary model); >= 1
  double shrinkage = 0.5;      // learning rate nu applied to every stump; (0, 1]
  int maxFeaturesSampled = 0;  // features examined per round: 0 = all, else a seeded random subset
  bool balanceClasses = true;  // initial weights: positives and negatives each sum to 1/2
  std::uint64_t seed = 1;      // feature subsampling (only used when maxFeaturesSampled > 0)
};

// One weak learner: value left when x[feature] <= threshold, right otherwise (already shrunk).
struct RegressionStump {
  int feature = 0;
  double threshold = 0.0;
  double left = 0.0;
  double right = 0.0;
};

class GentleBoostClassifier {
 public:
  GentleBoostClassifier() = default;
  // Pre: every stump's feature in [0, numFeatures). Throws InvalidInput otherwise.
  GentleBoostClassifier(int numFeatures, std::vector<RegressionStump> stumps);

  int numFeatures() const { return m_numFeatures; }
  const std::vector<RegressionStump>& stumps() const { return m_stumps; }
  bool empty() const { return m_stumps.empty(); }

  // F(x). Pre: x.size() == numFeatures(). Throws InvalidInput otherwise.
  double confidence(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  // F per row of X (samples x features). Throws InvalidInput for a wrong column count.
  // Threading: parallel over rows; deterministic.
  Eigen::VectorXd confidences(const Eigen::MatrixXd& X) const;

  // Versioned text format ("partscope-gentleboost 1"); doubles with 17 significant digits, so a
  // round trip reproduces predictions bit for bit. load throws IoError for malformed input.
  void save(std::ostream& out) const;
  static GentleBoostClassifier load(std::istream& in);

 private:
  int m_numFeatures = 0;
  std::vector<RegressionStump> m_stumps;
};

// Trains a binary GentleBoost model. X: samples x features (finite); labels: -1 or +1 per sample,
// both classes present; sampleWeights: empty or one finite weight >= 0 per sample (e.g. face area),
// multiplied with the class balancing. Throws InvalidInput, Cancelled.
// Threading: parallel over features (TBB); the result is identical for any thread count.
GentleBoostClassifier trainGentleBoost(const Eigen::MatrixXd& X, const std::vector<int>& labels,
                                       const GentleBoostOptions& options = {},
                                       const std::vector<double>& sampleWeights = {}, const RunControl& control = {});

// One-vs-rest: one binary model per class (class k vs. the rest, each balanced);
// P(k | x) = softmax_k(2 F_k(x)), the multi-class form of the binary logistic link above.
class MultiClassGentleBoost {
 public:
  MultiClassGentleBoost() = default;
  // Pre: at least one model, all with the same numFeatures. Throws InvalidInput.
  explicit MultiClassGentleBoost(std::vector<GentleBoostClassifier> perClass);

  int numClasses() const { return static_cast<int>(m_models.size()); }
  int numFeatures() const { return m_models.empty() ? 0 : m_models.front().numFeatures(); }
  const std::vector<GentleBoostClassifier>& models() const { return m_models; }

  // samples x classes: F_k per row. Throws InvalidInput for a wrong column count.
  Eigen::MatrixXd confidences(const Eigen::MatrixXd& X) const;
  // samples x classes, rows sum to 1 (computed stably: max subtracted before exp).
  Eigen::MatrixXd probabilities(const Eigen::MatrixXd& X) const;
  // argmax class per row (lowest id on ties).
  std::vector<int> predict(const Eigen::MatrixXd& X) const;

  // Versioned ("partscope-gentleboost-multiclass 1") followed by each binary model.
  void save(std::ostream& out) const;
  static MultiClassGentleBoost load(std::istream& in);

 private:
  std::vector<GentleBoostClassifier> m_models;
};

// labels: class ids in [0, numClasses); numClasses <= 0 means max label + 1. A class without
// samples gets a model that always answers "not this class". Throws InvalidInput, Cancelled.
// Threading: as trainGentleBoost; class k uses seed options.seed + k.
MultiClassGentleBoost trainMultiClassGentleBoost(const Eigen::MatrixXd& X, const std::vector<int>& labels,
                                                 int numClasses = 0, const GentleBoostOptions& options = {},
                                                 const std::vector<double>& sampleWeights = {},
                                                 const RunControl& control = {});

}  // namespace partscope
