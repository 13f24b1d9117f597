#pragma once
// Binary GentleBoost [Friedman, Hastie, Tibshirani 2000] with regression stumps, as used by the
// supervised pipeline (thesis 3.3 per-label classifiers, 3.4 true/false assignment classifier).
// Features are presorted once (re-sorting per round was measured 10x slower elsewhere, see
// field notes). This is the supervised pipeline's own small learner; core/learning's GentleBoost
// (labeling branch) had no commits when this was written, and the model file stores these stumps.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "util/run_control.h"

namespace partscope {

struct Stump {
  int feature = 0;         // column of the feature matrix
  double threshold = 0.0;  // x[feature] <= threshold -> left
  double left = 0.0;       // regression output on the left side
  double right = 0.0;      // and on the right
};

struct StumpBoostOptions {
  int rounds = 150;                 // boosting rounds (stumps); >= 1
  double minWeightFraction = 1e-6;  // a split side must carry at least this fraction of the weight
};

struct StumpBoostModel {
  std::vector<Stump> stumps;
  // F(x) = sum of stump outputs, approximately half the log-odds of the positive class.
  double score(const double* x) const;
  template <class Row>
  double scoreRow(const Row& r) const {
    double s = 0.0;
    // Compared as float, exactly as in training.
    for (const Stump& st : stumps) s += double(float(r(st.feature))) <= st.threshold ? st.left : st.right;
    return s;
  }
};

// Trains on rows of X with labels y (true = positive) and initial weights w (>= 0, any scale).
// Pre: X.rows() == y.size() == w.size() > 0, X finite. Throws InvalidInput, Cancelled.
// Threading: parallel over features (TBB); the result is independent of thread count.
StumpBoostModel trainStumpBoost(const Eigen::MatrixXf& X, const std::vector<std::uint8_t>& y,
                                const std::vector<double>& w, const StumpBoostOptions& options = {},
                                const RunControl& control = {});

}  // namespace partscope
