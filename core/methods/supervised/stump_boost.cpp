// GentleBoost with presorted regression stumps.
#include "methods/supervised/stump_boost.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "util/errors.h"

namespace partscope {

double StumpBoostModel::score(const double* x) const {
  double s = 0.0;
  for (const Stump& st : stumps) s += double(float(x[st.feature])) <= st.threshold ? st.left : st.right;
  return s;
}

StumpBoostModel trainStumpBoost(const Eigen::MatrixXf& X, const std::vector<std::uint8_t>& y,
                                const std::vector<double>& w0, const StumpBoostOptions& options,
                                const RunControl& control) {
  const int n = static_cast<int>(X.rows()), d = static_cast<int>(X.cols());
  if (n == 0 || d == 0 || static_cast<int>(y.size()) != n || static_cast<int>(w0.size()) != n)
    throw InvalidInput("gentleboost: sample, label and weight counts differ or are zero");
  if (options.rounds < 1) throw InvalidInput("gentleboost: rounds must be >= 1");
  if (!X.allFinite()) throw InvalidInput("gentleboost: non-finite feature value");
  std::vector<double> w(w0);
  double sum = 0.0;
  for (double v : w) {
    if (!(v >= 0.0) || !std::isfinite(v)) throw InvalidInput("gentleboost: weights must be finite and >= 0");
    sum += v;
  }
  if (!(sum > 0.0)) throw InvalidInput("gentleboost: all weights are zero");
  for (double& v : w) v /= sum;

  // Presort: order[j] lists the samples by increasing feature j.
  std::vector<std::vector<int>> order(d);
  tbb::parallel_for(0, d, [&](int j) {
    order[j].resize(n);
    std::iota(order[j].begin(), order[j].end(), 0);
    std::stable_sort(order[j].begin(), order[j].end(), [&](int a, int b) { return X(a, j) < X(b, j); });
  });
  std::vector<double> yy(n);
  for (int i = 0; i < n; ++i) yy[i] = y[i] ? 1.0 : -1.0;

  struct Best {
    double gain = -1.0;
    Stump stump;
  };
  StumpBoostModel model;
  std::vector<Best> perFeature(d);
  for (int round = 0; round < options.rounds; ++round) {
    control.checkpoint(round, options.rounds, "gentleboost");
    double W = 0.0, WY = 0.0;
    for (int i = 0; i < n; ++i) {
      W += w[i];
      WY += w[i] * yy[i];
    }
    const double minW = options.minWeightFraction * W;
    tbb::parallel_for(0, d, [&](int j) {
      const std::vector<int>& o = order[j];
      Best best;
      double wl = 0.0, wyl = 0.0;
      for (int k = 0; k + 1 < n; ++k) {
        const int i = o[k];
        wl += w[i];
        wyl += w[i] * yy[i];
        const float xv = X(i, j), xn = X(o[k + 1], j);
        if (xv == xn) continue;  // split only between distinct values
        const double wr = W - wl, wyr = WY - wyl;
        if (wl < minW || wr < minW) continue;
        // Weighted least squares of a two-valued fit: the reduction in error is this sum.
        const double gain = wyl * wyl / wl + wyr * wyr / wr;
        if (gain > best.gain) {
          best.gain = gain;
          best.stump = Stump{j, 0.5 * (double(xv) + double(xn)), wyl / wl, wyr / wr};
        }
      }
      perFeature[j] = best;
    });
    // Deterministic reduction: highest gain, lowest feature index on ties.
    int bj = -1;
    for (int j = 0; j < d; ++j)
      if (perFeature[j].gain >= 0.0 && (bj < 0 || perFeature[j].gain > perFeature[bj].gain)) bj = j;
    if (bj < 0) {
      // No feature separates anything (constant features): a constant stump ends training.
      if (model.stumps.empty())
        model.stumps.push_back(Stump{0, std::numeric_limits<double>::infinity(), WY / W, WY / W});
      break;
    }
    const Stump st = perFeature[bj].stump;
    model.stumps.push_back(st);
    double s2 = 0.0;
    for (int i = 0; i < n; ++i) {
      const double f = X(i, st.feature) <= st.threshold ? st.left : st.right;
      w[i] *= std::exp(-yy[i] * f);
      s2 += w[i];
    }
    for (double& v : w) v /= s2;
  }
  return model;
}

}  // namespace partscope
