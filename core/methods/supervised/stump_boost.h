#pragma once
// The supervised pipeline's view of GentleBoost [Friedman, Hastie, Tibshirani 2000] with
// regression stumps (thesis 3.3 per-label classifiers, 3.4 true/false assignment classifier).
// Training delegates to core/learning/gentle_boost.h (presorted features, parallel over
// features); this header keeps the plain stump list that the supervised model file stores, and
// the per-shape weighting that the one-vs-rest training needs (passed as sample weights).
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
  int rounds = 150;        // boosting rounds (stumps); >= 1
  double shrinkage = 1.0;  // learning rate per stump; (0, 1]; 1 = Friedman's plain GentleBoost
};

struct StumpBoostModel {
  std::vector<Stump> stumps;
  // F(x) = sum of stump outputs, approximately half the log-odds of the positive class.
  double score(const double* x) const;
  template <class Row>
  double scoreRow(const Row& r) const {
    double s = 0.0;
    for (const Stump& st : stumps) s += r(st.feature) <= st.threshold ? st.left : st.right;
    return s;
  }
};

// Trains on rows of X with labels y (true = positive) and weights w (>= 0, any scale; used as
// given, no further class balancing: the caller balances).
// Pre: X.rows() == y.size() == w.size() > 0, X finite, both classes present.
// Throws InvalidInput, Cancelled. Threading: parallel over features; independent of thread count.
StumpBoostModel trainStumpBoost(const Eigen::MatrixXd& X, const std::vector<std::uint8_t>& y,
                                const std::vector<double>& w, const StumpBoostOptions& options = {},
                                const RunControl& control = {});

}  // namespace partscope
