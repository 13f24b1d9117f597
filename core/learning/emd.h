#pragma once
// 1-D earth mover's distance between histograms over the same, equally spaced bins (thesis eq. 4.3
// compares the per-segment descriptor histograms h_i^d with it). In one dimension the EMD between
// two distributions of equal mass is the L1 distance between their cumulative distributions
// [Levina and Bickel 2001], so no transport problem needs solving.
#include <Eigen/Core>
#include <cmath>

#include "util/errors.h"

namespace partscope {

// EMD between histograms a and b, each normalised to unit mass first, with bins binWidth apart:
// sum_k |A_k - B_k| * binWidth where A, B are the cumulative sums. A histogram of zero mass is
// treated as empty (distance to anything = 0 only if both are empty, else the other's mass moved
// nowhere: we return 0 for two empties and throw for a single empty one, which is a caller bug).
// Pre: a.size() == b.size() >= 1, entries finite and >= 0. Throws InvalidInput.
// Threading: pure function.
inline double earthMoversDistance1D(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double binWidth = 1.0) {
  if (a.size() != b.size() || a.size() == 0)
    throw InvalidInput("earthMoversDistance1D: histograms of different or zero size");
  if (!(binWidth > 0.0)) throw InvalidInput("earthMoversDistance1D: binWidth must be > 0");
  if ((a.array() < 0.0).any() || (b.array() < 0.0).any() || !a.allFinite() || !b.allFinite())
    throw InvalidInput("earthMoversDistance1D: negative or non-finite bin");
  const double ma = a.sum(), mb = b.sum();
  if (ma == 0.0 && mb == 0.0) return 0.0;
  if (ma == 0.0 || mb == 0.0) throw InvalidInput("earthMoversDistance1D: one histogram is empty");
  double ca = 0.0, cb = 0.0, d = 0.0;
  // The last CDF entries are both 1, so the sum over all bins equals the sum over the first n-1.
  for (Eigen::Index k = 0; k < a.size(); ++k) {
    ca += a[k] / ma;
    cb += b[k] / mb;
    d += std::abs(ca - cb);
  }
  return d * binWidth;
}

}  // namespace partscope
