#pragma once
// Agglomerative hierarchical clustering with centroid linkage (thesis section 4.4, "Clustering"):
// start with every point as a cluster and repeatedly merge the pair whose centroids are closest
// (Euclidean), until numClusters remain.
#include <Eigen/Core>
#include <vector>

namespace partscope {

struct AgglomerativeResult {
  std::vector<int> labels;    // per point, cluster id in [0, numClusters); ids ordered by smallest member index
  std::vector<int> sizes;     // points per cluster
  Eigen::MatrixXd centroids;  // numClusters x d
  std::vector<double> mergeDistances;  // centroid distance of each merge, in merge order
};

// minClusterSize > 1 makes the clustering robust to outliers (a diffusion map pushes weakly
// connected items far out, and centroid linkage would spend clusters on them): merging continues
// until numClusters clusters have at least minClusterSize points (or numClusters remain in all), and
// every smaller cluster then joins the large cluster with the nearest centroid. 1 = plain thesis
// behaviour.
// Coverage (a part-count prior): with minGroups > 1 and group[i] the group of point i (the shape of
// a segment), a cluster is large only when it also holds points of at least minGroups groups; when
// no cut of the hierarchy has numClusters such clusters, the size rule alone decides.
// Pre: points n x d with n >= numClusters >= 1, finite; minClusterSize >= 1; minGroups >= 1, and
// group has n entries when minGroups > 1. Ties are broken by the lower pair of
// cluster ids, so the result is deterministic. O(n^2) memory, O(n^3) worst-case time: meant for
// the hundreds of segments of a set (200 points: < 10 ms).
// Throws InvalidInput. Threading: pure.
AgglomerativeResult agglomerativeCentroidClustering(const Eigen::MatrixXd& points, int numClusters,
                                                    int minClusterSize = 1, const std::vector<int>& group = {},
                                                    int minGroups = 1);

// Agglomerative clustering with Ward's criterion on weighted points [Ward 1963]: repeatedly merge
// the pair of clusters whose merge increases the weighted within-cluster sum of squares least,
//   cost(a, b) = w_a w_b / (w_a + w_b) ||c_a - c_b||^2   (c = weighted centroid, w = summed weight),
// until numClusters remain. With segment areas as weights, a far but tiny group of segments is
// cheap to merge, so clusters are not spent on slivers (which centroid linkage does).
// Pre: points n x d finite, weights n > 0 finite, n >= numClusters >= 1. Ties: lower pair of ids.
// O(n^2) memory, O(n^3) time (hundreds of segments). Throws InvalidInput. Threading: pure.
AgglomerativeResult agglomerativeWardClustering(const Eigen::MatrixXd& points, const Eigen::VectorXd& weights,
                                                int numClusters);

// Agglomerative clustering with average linkage on a precomputed distance matrix (UPGMA): the
// distance between two clusters is the mean distance over their cross pairs, and the closest pair is
// merged until numClusters remain. This is the final step of evidence accumulation [Fred and Jain
// 2005], where distance = 1 - co-association. minClusterSize > 1 applies the size rule of
// agglomerativeCentroidClustering: the coarsest cut of the hierarchy with numClusters clusters of at
// least minClusterSize points; its numClusters largest survive (ties: the cluster with the smaller
// member index) and every other cluster joins the survivor with the smallest average distance to it.
// Centroids are not defined here (the result's centroids matrix is empty).
// Pre: distance n x n, symmetric, finite, >= 0; n >= numClusters >= 1; minClusterSize >= 1. Ties: lower
// pair of ids. O(n^2) memory, O(n^3) time (hundreds of segments). Throws InvalidInput. Threading: pure.
AgglomerativeResult agglomerativeAverageClustering(const Eigen::MatrixXd& distance, int numClusters,
                                                   int minClusterSize = 1);

}  // namespace partscope
