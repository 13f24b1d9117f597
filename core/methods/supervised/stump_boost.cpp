// Adapter from the supervised pipeline to core/learning's GentleBoost.
#include "methods/supervised/stump_boost.h"

#include "learning/gentle_boost.h"
#include "util/errors.h"

namespace partscope {

double StumpBoostModel::score(const double* x) const {
  double s = 0.0;
  for (const Stump& st : stumps) s += x[st.feature] <= st.threshold ? st.left : st.right;
  return s;
}

StumpBoostModel trainStumpBoost(const Eigen::MatrixXd& X, const std::vector<std::uint8_t>& y,
                                const std::vector<double>& w, const StumpBoostOptions& options,
                                const RunControl& control) {
  if (X.rows() == 0 || static_cast<Eigen::Index>(y.size()) != X.rows() ||
      static_cast<Eigen::Index>(w.size()) != X.rows())
    throw InvalidInput("gentleboost: sample, label and weight counts differ or are zero");
  std::vector<int> labels(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) labels[i] = y[i] ? 1 : -1;
  GentleBoostOptions o;
  o.rounds = options.rounds;
  o.shrinkage = options.shrinkage;
  o.balanceClasses = false;  // the supervised training passes balanced weights itself
  const GentleBoostClassifier c = trainGentleBoost(X, labels, o, w, control);
  StumpBoostModel m;
  for (const RegressionStump& s : c.stumps()) m.stumps.push_back({s.feature, s.threshold, s.left, s.right});
  return m;
}

}  // namespace partscope
