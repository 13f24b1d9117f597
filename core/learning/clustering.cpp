#include "learning/clustering.h"

#include <limits>
#include <numeric>

#include "util/errors.h"

namespace partscope {

AgglomerativeResult agglomerativeCentroidClustering(const Eigen::MatrixXd& points, int numClusters) {
  const int n = static_cast<int>(points.rows());
  if (numClusters < 1 || n < numClusters)
    throw InvalidInput("agglomerative clustering: need n >= numClusters >= 1 (n = " + std::to_string(n) +
                       ", clusters = " + std::to_string(numClusters) + ")");
  if (!points.allFinite()) throw InvalidInput("agglomerative clustering: non-finite point");
  // Cluster state: centroid, size, alive; a cached squared-distance matrix updated after each merge
  // (centroid linkage is not reducible, so nearest-neighbour chains do not apply).
  Eigen::MatrixXd centroid = points;
  std::vector<int> size(n, 1), parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> alive(n, 1);
  Eigen::MatrixXd dist(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) dist(i, j) = (points.row(i) - points.row(j)).squaredNorm();
  AgglomerativeResult r;
  for (int remaining = n; remaining > numClusters; --remaining) {
    int bi = -1, bj = -1;
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      if (!alive[i]) continue;
      for (int j = i + 1; j < n; ++j)
        if (alive[j] && dist(i, j) < best) {
          best = dist(i, j);
          bi = i;
          bj = j;
        }
    }
    r.mergeDistances.push_back(std::sqrt(best));
    centroid.row(bi) = (size[bi] * centroid.row(bi) + size[bj] * centroid.row(bj)) / double(size[bi] + size[bj]);
    size[bi] += size[bj];
    alive[bj] = 0;
    parent[bj] = bi;
    for (int k = 0; k < n; ++k)
      if (alive[k]) dist(bi, k) = dist(k, bi) = (centroid.row(bi) - centroid.row(k)).squaredNorm();
  }
  // Root of each point, then ids by smallest member index.
  auto root = [&](int i) {
    while (parent[i] != i) i = parent[i];
    return i;
  };
  std::vector<int> idOfRoot(n, -1);
  r.labels.resize(n);
  int next = 0;
  for (int i = 0; i < n; ++i) {
    const int rt = root(i);
    if (idOfRoot[rt] < 0) idOfRoot[rt] = next++;
    r.labels[i] = idOfRoot[rt];
  }
  r.sizes.assign(numClusters, 0);
  r.centroids = Eigen::MatrixXd::Zero(numClusters, points.cols());
  for (int i = 0; i < n; ++i) {
    ++r.sizes[r.labels[i]];
    r.centroids.row(r.labels[i]) += points.row(i);
  }
  for (int c = 0; c < numClusters; ++c) r.centroids.row(c) /= r.sizes[c];
  return r;
}

}  // namespace partscope
