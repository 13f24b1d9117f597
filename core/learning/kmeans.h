#pragma once
// Weighted k-means with k-means++ seeding [Arthur and Vassilvitskii 2007] and restarts: the
// clustering step of standard spectral clustering [Ng, Jordan and Weiss 2002], offered for
// co-segmentation beside the thesis's centroid linkage (section 4.4). Weights let large segments
// count more than slivers (eq. 4.12 is area-weighted).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace partscope {

struct KMeansOptions {
  int restarts = 20;        // independent k-means++ seedings; the lowest weighted inertia wins; >= 1
  int maxIterations = 100;  // Lloyd iterations per restart; >= 1
  std::uint64_t seed = 1;   // seeding randomness
};

struct KMeansResult {
  std::vector<int> labels;    // per point, in [0, k); renumbered by smallest member index
  Eigen::MatrixXd centroids;  // k x d, weighted means (same order as the labels)
  std::vector<int> sizes;     // points per cluster (every cluster non-empty)
  double inertia = 0.0;       // sum_i w_i ||x_i - c(i)||^2 of the winning restart
};

// Pre: points n x d finite, n >= k >= 1; weights empty (all 1) or n finite values > 0.
// An emptied cluster is re-seeded at the point farthest from its centroid, so all k clusters are
// non-empty when n >= k. Deterministic for a seed. Throws InvalidInput. Threading: pure, serial.
KMeansResult weightedKMeans(const Eigen::MatrixXd& points, const Eigen::VectorXd& weights, int k,
                            const KMeansOptions& options = {});

}  // namespace partscope
