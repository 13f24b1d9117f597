#include "learning/mean_shift.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <nanoflann.hpp>
#include <numeric>

#include "util/errors.h"

namespace partscope {
namespace {

// nanoflann adaptor over the rows of a row-major point list.
struct RowCloud {
  const std::vector<double>* data = nullptr;
  int dims = 0;
  std::size_t kdtree_get_point_count() const { return data->size() / static_cast<std::size_t>(dims); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return (*data)[i * dims + d]; }
  template <class B>
  bool kdtree_get_bbox(B&) const {
    return false;
  }
};
using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, RowCloud>, RowCloud, -1, std::size_t>;

}  // namespace

MeanShiftResult meanShift(const Eigen::MatrixXd& points, const Eigen::VectorXd& weightsIn,
                          const MeanShiftOptions& options, const RunControl& control) {
  const Eigen::Index n = points.rows();
  const int dims = static_cast<int>(points.cols());
  if (n < 1 || dims < 1) throw InvalidInput("meanShift: no points");
  if (!points.allFinite()) throw InvalidInput("meanShift: non-finite point coordinate");
  if (weightsIn.size() != 0 && weightsIn.size() != n) throw InvalidInput("meanShift: weights size differs from points");
  if (weightsIn.size() != 0 && ((weightsIn.array() < 0.0).any() || !weightsIn.allFinite()))
    throw InvalidInput("meanShift: negative or non-finite weight");
  if (!(options.bandwidthFraction > 0.0 && options.bandwidthFraction <= 1.0))
    throw InvalidInput("meanShift: bandwidthFraction must be in (0, 1]");
  if (!(options.binFraction > 0.0 && options.binFraction <= 1.0))
    throw InvalidInput("meanShift: binFraction must be in (0, 1]");
  if (options.maxIterations < 1 || !(options.convergence > 0.0) || !(options.mergeTolerance >= 0.0))
    throw InvalidInput("meanShift: maxIterations >= 1, convergence > 0, mergeTolerance >= 0 required");
  if (options.bandwidth.size() != 0 && (options.bandwidth.size() != dims || (options.bandwidth.array() <= 0.0).any()))
    throw InvalidInput("meanShift: explicit bandwidth must have one positive entry per dimension");

  const Eigen::VectorXd weights = weightsIn.size() ? weightsIn : Eigen::VectorXd::Ones(n);
  MeanShiftResult result;
  result.bandwidth.resize(dims);
  for (int d = 0; d < dims; ++d) {
    if (options.bandwidth.size()) {
      result.bandwidth[d] = options.bandwidth[d];
    } else {
      const double range = points.col(d).maxCoeff() - points.col(d).minCoeff();
      result.bandwidth[d] = range > 0.0 ? options.bandwidthFraction * range : 1.0;
    }
  }
  // Scaled coordinates: the kernel is the unit ball.
  Eigen::MatrixXd scaled = points;
  for (int d = 0; d < dims; ++d) scaled.col(d) /= result.bandwidth[d];

  // Quantise into bins (std::map: deterministic bin order).
  const double bin = options.binFraction;
  std::map<std::vector<long long>, int> binOf;
  std::vector<int> pointBin(n);
  std::vector<double> binSum;   // weighted coordinate sums, row-major
  std::vector<double> binMass;  // total weight
  std::vector<long long> key(dims);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int d = 0; d < dims; ++d) key[d] = static_cast<long long>(std::floor(scaled(i, d) / bin));
    auto [it, inserted] = binOf.try_emplace(key, static_cast<int>(binMass.size()));
    if (inserted) {
      binMass.push_back(0.0);
      binSum.resize(binSum.size() + dims, 0.0);
    }
    const int b = it->second;
    pointBin[i] = b;
    // Zero-weight points still need a position for their bin: add a tiny mass.
    const double w = weights[i] > 0.0 ? weights[i] : 1e-300;
    binMass[b] += w;
    for (int d = 0; d < dims; ++d) binSum[b * dims + d] += w * scaled(i, d);
  }
  const int numBins = static_cast<int>(binMass.size());
  result.numBins = numBins;
  std::vector<double> centroids(binSum.size());
  for (int b = 0; b < numBins; ++b)
    for (int d = 0; d < dims; ++d) centroids[b * dims + d] = binSum[b * dims + d] / binMass[b];

  RowCloud cloud{&centroids, dims};
  KdTree tree(dims, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();

  // Shift every bin centroid to its mode.
  std::vector<double> modeOfBin(centroids.size());
  std::vector<std::pair<std::size_t, double>> found;
  nanoflann::SearchParams params(32, 0.0f, false);
  std::vector<double> x(dims), next(dims);
  for (int b = 0; b < numBins; ++b) {
    if ((b & 255) == 0)
      control.checkpoint(static_cast<std::size_t>(b), static_cast<std::size_t>(numBins), "mean-shift");
    std::copy(centroids.begin() + b * dims, centroids.begin() + (b + 1) * dims, x.begin());
    int it = 0;
    for (; it < options.maxIterations; ++it) {
      found.clear();
      tree.radiusSearch(x.data(), 1.0, found, params);  // squared radius 1 = unit ball
      std::fill(next.begin(), next.end(), 0.0);
      double mass = 0.0;
      // No sort needed for determinism: the tree is built deterministically and visits the
      // same nodes in the same order for the same query.
      for (const auto& [j, dist2] : found) {
        mass += binMass[j];
        for (int d = 0; d < dims; ++d) next[d] += binMass[j] * centroids[j * dims + d];
      }
      if (mass <= 0.0) break;  // cannot happen (the seed's own bin is within 1) but keeps x valid
      double shift2 = 0.0;
      for (int d = 0; d < dims; ++d) {
        next[d] /= mass;
        shift2 += (next[d] - x[d]) * (next[d] - x[d]);
      }
      x.swap(next);
      if (shift2 < options.convergence * options.convergence) break;
    }
    result.maxIterationsUsed = std::max(result.maxIterationsUsed, it + 1);
    std::copy(x.begin(), x.end(), modeOfBin.begin() + b * dims);
  }

  // Merge modes: visit bins by decreasing density at their mode (mass of the bin as a tie-break
  // proxy is not enough, so we use the kernel mass at the converged point), heaviest first.
  std::vector<double> modeDensity(numBins, 0.0);
  for (int b = 0; b < numBins; ++b) {
    found.clear();
    tree.radiusSearch(&modeOfBin[b * dims], 1.0, found, params);
    for (const auto& [j, dist2] : found) modeDensity[b] += binMass[j];
  }
  std::vector<int> order(numBins);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return modeDensity[a] > modeDensity[b]; });
  std::vector<int> binToMode(numBins, -1);
  std::vector<std::vector<double>> modes;  // scaled coordinates of the surviving modes
  const double tol2 = options.mergeTolerance * options.mergeTolerance;
  for (int b : order) {
    int target = -1;
    double best = tol2;
    for (std::size_t m = 0; m < modes.size(); ++m) {
      double d2 = 0.0;
      for (int d = 0; d < dims; ++d)
        d2 += (modes[m][d] - modeOfBin[b * dims + d]) * (modes[m][d] - modeOfBin[b * dims + d]);
      if (d2 <= best) {
        best = d2;
        target = static_cast<int>(m);
      }
    }
    if (target < 0) {
      target = static_cast<int>(modes.size());
      modes.emplace_back(modeOfBin.begin() + b * dims, modeOfBin.begin() + (b + 1) * dims);
    }
    binToMode[b] = target;
  }

  // Assign points, then renumber modes by decreasing assigned weight (ties: lower old id first).
  const int numModes = static_cast<int>(modes.size());
  std::vector<double> weightOf(numModes, 0.0);
  for (Eigen::Index i = 0; i < n; ++i) weightOf[binToMode[pointBin[i]]] += weights[i];
  std::vector<int> modeOrder(numModes);
  std::iota(modeOrder.begin(), modeOrder.end(), 0);
  std::stable_sort(modeOrder.begin(), modeOrder.end(), [&](int a, int b) { return weightOf[a] > weightOf[b]; });
  std::vector<int> rename(numModes);
  for (int k = 0; k < numModes; ++k) rename[modeOrder[k]] = k;
  result.labels.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) result.labels[i] = rename[binToMode[pointBin[i]]];
  result.modes.resize(numModes, dims);
  result.modeWeight.resize(numModes);
  for (int k = 0; k < numModes; ++k) {
    for (int d = 0; d < dims; ++d) result.modes(k, d) = modes[modeOrder[k]][d] * result.bandwidth[d];
    result.modeWeight[k] = weightOf[modeOrder[k]];
  }
  return result;
}

}  // namespace partscope
