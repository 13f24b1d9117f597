#include "learning/clustering.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "util/errors.h"

namespace partscope {
namespace {
// The pair i < j of live clusters with the smallest cost (ties: lowest i, then j); returns the cost.
double closestAlivePair(const Eigen::MatrixXd& cost, const std::vector<char>& alive, int* bi, int* bj) {
  double best = std::numeric_limits<double>::infinity();
  const int n = static_cast<int>(cost.rows());
  for (int i = 0; i < n; ++i) {
    if (!alive[i]) continue;
    for (int j = i + 1; j < n; ++j)
      if (alive[j] && cost(i, j) < best) {
        best = cost(i, j);
        *bi = i;
        *bj = j;
      }
  }
  return best;
}

using Merges = std::vector<std::pair<int, int>>;  // (survivor, absorbed) in merge order; survivor < absorbed

// Root of each point's cluster once the first n - k merges are applied (k clusters). A root is the
// smallest member index of its cluster (the survivor of a merge is the lower id).
std::vector<int> rootsAfterMerges(const Merges& merges, int n, int k) {
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (int m = 0; m < n - k; ++m) parent[merges[m].second] = merges[m].first;
  std::vector<int> root(n);
  for (int i = 0; i < n; ++i) {
    int r = i;
    while (parent[r] != r) r = parent[r];
    root[i] = r;
  }
  return root;
}

// The size rule of agglomerativeCentroidClustering on a full hierarchy: the coarsest cut with
// numClusters large clusters (>= minClusterSize points and, when minGroups > 1, points of >= minGroups
// groups); when no cut meets the coverage, the size rule alone decides; when no cut meets that either,
// the finest cut. Returns the roots of that cut's numClusters largest clusters (ties: the smaller root)
// and sets *root to the cut.
std::vector<int> survivorsOfCoarsestCut(const Merges& merges, int n, int numClusters, int minClusterSize,
                                        const std::vector<int>& group, int minGroups, std::vector<int>* root) {
  std::vector<int> groupsOf(n, 0);
  auto largeClustersAt = [&](int k, bool useCoverage) {
    *root = rootsAfterMerges(merges, n, k);
    std::vector<int> cnt(n, 0);
    for (int i = 0; i < n; ++i) ++cnt[(*root)[i]];
    if (useCoverage) {
      std::vector<std::vector<int>> members(n);
      for (int i = 0; i < n; ++i) members[(*root)[i]].push_back(group[i]);
      for (int i = 0; i < n; ++i) {
        std::sort(members[i].begin(), members[i].end());
        groupsOf[i] = static_cast<int>(std::unique(members[i].begin(), members[i].end()) - members[i].begin());
      }
    }
    std::vector<int> large;
    for (int i = 0; i < n; ++i)
      if (cnt[i] >= minClusterSize && (!useCoverage || groupsOf[i] >= minGroups)) large.push_back(i);
    return std::make_pair(std::move(cnt), std::move(large));
  };
  auto largest = [&](std::vector<int> roots, const std::vector<int>& cnt) {
    std::stable_sort(roots.begin(), roots.end(), [&](int x, int y) { return cnt[x] > cnt[y]; });
    roots.resize(numClusters);
    return roots;
  };
  for (const bool useCoverage : {true, false}) {
    if (useCoverage && minGroups <= 1) continue;
    for (int k = numClusters; k <= n; ++k) {
      auto [cnt, large] = largeClustersAt(k, useCoverage);
      if (static_cast<int>(large.size()) >= numClusters) return largest(std::move(large), cnt);
    }
  }
  // Cannot happen for minClusterSize <= n / numClusters: the numClusters largest clusters of the finest cut.
  const std::vector<int> cnt = largeClustersAt(n, false).first;
  std::vector<int> all(n);
  std::iota(all.begin(), all.end(), 0);
  return largest(std::move(all), cnt);
}

// Labels by smallest member index (and the sizes) from each point's root.
void labelsFromRoots(const std::vector<int>& root, AgglomerativeResult* r) {
  const int n = static_cast<int>(root.size());
  std::vector<int> idOfRoot(n, -1);
  r->labels.resize(n);
  int next = 0;
  for (int i = 0; i < n; ++i) {
    if (idOfRoot[root[i]] < 0) idOfRoot[root[i]] = next++;
    r->labels[i] = idOfRoot[root[i]];
  }
  r->sizes.assign(next, 0);
  for (int l : r->labels) ++r->sizes[l];
}
}  // namespace

AgglomerativeResult agglomerativeCentroidClustering(const Eigen::MatrixXd& points, int numClusters, int minClusterSize,
                                                    const std::vector<int>& group, int minGroups) {
  const int n = static_cast<int>(points.rows());
  if (numClusters < 1 || n < numClusters)
    throw InvalidInput("agglomerative clustering: need n >= numClusters >= 1 (n = " + std::to_string(n) +
                       ", clusters = " + std::to_string(numClusters) + ")");
  if (minClusterSize < 1) throw InvalidInput("agglomerative clustering: minClusterSize must be >= 1");
  if (!points.allFinite()) throw InvalidInput("agglomerative clustering: non-finite point");
  if (minGroups < 1) throw InvalidInput("agglomerative clustering: minGroups must be >= 1");
  if (minGroups > 1 && static_cast<int>(group.size()) != n)
    throw InvalidInput("agglomerative clustering: minGroups > 1 needs one group id per point");
  const bool coverage = minGroups > 1;
  // Full hierarchy down to one cluster (the cut is chosen afterwards when outliers are handled).
  // Cached squared-distance matrix updated after each merge (centroid linkage is not reducible,
  // so nearest-neighbour chains do not apply). O(n^3) worst case: fine for hundreds of segments.
  Eigen::MatrixXd centroid = points;
  std::vector<int> size(n, 1);
  std::vector<char> alive(n, 1);
  Eigen::MatrixXd dist(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) dist(i, j) = (points.row(i) - points.row(j)).squaredNorm();
  Merges merges;
  std::vector<double> mergeDist;
  const int stopAt = minClusterSize > 1 || coverage ? 1 : numClusters;
  for (int remaining = n; remaining > stopAt; --remaining) {
    int bi = -1, bj = -1;
    const double best = closestAlivePair(dist, alive, &bi, &bj);
    merges.emplace_back(bi, bj);
    mergeDist.push_back(std::sqrt(best));
    centroid.row(bi) = (size[bi] * centroid.row(bi) + size[bj] * centroid.row(bj)) / double(size[bi] + size[bj]);
    size[bi] += size[bj];
    alive[bj] = 0;
    for (int k = 0; k < n; ++k)
      if (alive[k]) dist(bi, k) = dist(k, bi) = (centroid.row(bi) - centroid.row(k)).squaredNorm();
  }

  std::vector<int> root = rootsAfterMerges(merges, n, numClusters);
  std::vector<int> keep;  // roots of the clusters that survive
  if (minClusterSize > 1 || coverage) {
    // The coarsest cut with at least numClusters large clusters; its numClusters largest survive
    // and every other cluster joins the surviving one with the nearest centroid.
    keep = survivorsOfCoarsestCut(merges, n, numClusters, minClusterSize, group, minGroups, &root);
    // Centroids of all clusters of this cut, then reassign the small ones.
    Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, points.cols());
    std::vector<int> cnt(n, 0);
    for (int i = 0; i < n; ++i) {
      c.row(root[i]) += points.row(i);
      ++cnt[root[i]];
    }
    std::vector<char> kept(n, 0);
    for (int r : keep) kept[r] = 1;
    std::vector<int> target(n, -1);
    for (int r = 0; r < n; ++r) {
      if (!cnt[r]) continue;
      if (kept[r]) {
        target[r] = r;
        continue;
      }
      double bd = std::numeric_limits<double>::infinity();
      for (int k : keep) {
        const double d = (c.row(r) / cnt[r] - c.row(k) / cnt[k]).squaredNorm();
        if (d < bd) {
          bd = d;
          target[r] = k;
        }
      }
    }
    for (int i = 0; i < n; ++i) root[i] = target[root[i]];
  }

  AgglomerativeResult r;
  r.mergeDistances.assign(mergeDist.begin(), mergeDist.begin() + (n - numClusters));
  labelsFromRoots(root, &r);
  const int next = static_cast<int>(r.sizes.size());
  r.centroids = Eigen::MatrixXd::Zero(next, points.cols());
  for (int i = 0; i < n; ++i) r.centroids.row(r.labels[i]) += points.row(i);
  for (int c = 0; c < next; ++c) r.centroids.row(c) /= r.sizes[c];
  return r;
}

AgglomerativeResult agglomerativeWardClustering(const Eigen::MatrixXd& points, const Eigen::VectorXd& weights,
                                                int numClusters) {
  const int n = static_cast<int>(points.rows());
  if (numClusters < 1 || n < numClusters)
    throw InvalidInput("Ward clustering: need n >= numClusters >= 1 (n = " + std::to_string(n) +
                       ", clusters = " + std::to_string(numClusters) + ")");
  if (weights.size() != n) throw InvalidInput("Ward clustering: one weight per point required");
  if (!points.allFinite() || !weights.allFinite() || (weights.array() <= 0.0).any())
    throw InvalidInput("Ward clustering: points must be finite and weights finite and > 0");
  Eigen::MatrixXd centroid = points;
  Eigen::VectorXd w = weights;
  std::vector<char> alive(n, 1);
  auto cost = [&](int a, int b) {
    return w[a] * w[b] / (w[a] + w[b]) * (centroid.row(a) - centroid.row(b)).squaredNorm();
  };
  Eigen::MatrixXd c(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) c(i, j) = i == j ? 0.0 : cost(i, j);
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  AgglomerativeResult r;
  for (int remaining = n; remaining > numClusters; --remaining) {
    int bi = -1, bj = -1;
    const double best = closestAlivePair(c, alive, &bi, &bj);
    r.mergeDistances.push_back(std::sqrt(best));
    centroid.row(bi) = (w[bi] * centroid.row(bi) + w[bj] * centroid.row(bj)) / (w[bi] + w[bj]);
    w[bi] += w[bj];
    alive[bj] = 0;
    parent[bj] = bi;
    for (int k = 0; k < n; ++k)
      if (alive[k] && k != bi) c(bi, k) = c(k, bi) = cost(bi, k);
  }
  std::vector<int> root(n);
  for (int i = 0; i < n; ++i) {
    root[i] = i;
    while (parent[root[i]] != root[i]) root[i] = parent[root[i]];
  }
  labelsFromRoots(root, &r);
  const int next = static_cast<int>(r.sizes.size());
  r.centroids = Eigen::MatrixXd::Zero(next, points.cols());
  Eigen::VectorXd cw = Eigen::VectorXd::Zero(next);
  for (int i = 0; i < n; ++i) {
    r.centroids.row(r.labels[i]) += weights[i] * points.row(i);
    cw[r.labels[i]] += weights[i];
  }
  for (int k = 0; k < next; ++k) r.centroids.row(k) /= cw[k];
  return r;
}

AgglomerativeResult agglomerativeAverageClustering(const Eigen::MatrixXd& distance, int numClusters,
                                                   int minClusterSize) {
  const int n = static_cast<int>(distance.rows());
  if (distance.cols() != n) throw InvalidInput("average-linkage clustering: the distance matrix must be square");
  if (numClusters < 1 || n < numClusters)
    throw InvalidInput("average-linkage clustering: need n >= numClusters >= 1 (n = " + std::to_string(n) +
                       ", clusters = " + std::to_string(numClusters) + ")");
  if (minClusterSize < 1) throw InvalidInput("average-linkage clustering: minClusterSize must be >= 1");
  if (!distance.allFinite() || (distance.array() < 0.0).any() || !distance.isApprox(distance.transpose(), 1e-12))
    throw InvalidInput("average-linkage clustering: distances must be finite, >= 0 and symmetric");
  // Lance-Williams update for average linkage: d(a+b, k) = (|a| d(a, k) + |b| d(b, k)) / (|a| + |b|).
  Eigen::MatrixXd d = distance;
  std::vector<int> size(n, 1);
  std::vector<char> alive(n, 1);
  Merges merges;
  AgglomerativeResult r;
  const int stopAt = minClusterSize > 1 ? 1 : numClusters;
  for (int remaining = n; remaining > stopAt; --remaining) {
    int bi = -1, bj = -1;
    const double best = closestAlivePair(d, alive, &bi, &bj);
    merges.emplace_back(bi, bj);
    if (remaining > numClusters) r.mergeDistances.push_back(best);
    for (int k = 0; k < n; ++k)
      if (alive[k] && k != bi && k != bj)
        d(bi, k) = d(k, bi) = (size[bi] * d(bi, k) + size[bj] * d(bj, k)) / double(size[bi] + size[bj]);
    size[bi] += size[bj];
    alive[bj] = 0;
  }
  std::vector<int> root = rootsAfterMerges(merges, n, numClusters);
  if (minClusterSize > 1) {
    const std::vector<int> keep = survivorsOfCoarsestCut(merges, n, numClusters, minClusterSize, {}, 1, &root);
    // Every other cluster of the cut joins the survivor with the smallest mean distance to it.
    std::vector<std::vector<int>> members(n);
    for (int i = 0; i < n; ++i) members[root[i]].push_back(i);
    std::vector<char> kept(n, 0);
    for (int k : keep) kept[k] = 1;
    std::vector<int> target(n, -1);
    for (int c = 0; c < n; ++c) {
      if (members[c].empty()) continue;
      if (kept[c]) {
        target[c] = c;
        continue;
      }
      double bd = std::numeric_limits<double>::infinity();
      for (int k : keep) {
        double sum = 0.0;
        for (int i : members[c])
          for (int j : members[k]) sum += distance(i, j);
        const double mean = sum / double(members[c].size() * members[k].size());
        if (mean < bd) {
          bd = mean;
          target[c] = k;
        }
      }
    }
    for (int i = 0; i < n; ++i) root[i] = target[root[i]];
  }
  labelsFromRoots(root, &r);
  return r;
}

}  // namespace partscope
