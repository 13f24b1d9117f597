#pragma once
// Diffusion maps [Coifman and Lafon 2006; Nadler et al. 2005] of a set of items given their
// pairwise dissimilarities: thesis eq. 4.4-4.5, used to embed all segments of a set (section 4.4).
//
//   W_ij = exp(-D_ij / (2 sigma^2))         (eq. 4.4, the thesis applies the kernel to D, not D^2)
//   M = Deg^-1 W, eigenpairs (lambda_k, psi_k), lambda_0 = 1 >= lambda_1 >= ...
//   Psi_t(s) = (lambda_1^t psi_1(s), ..., lambda_m^t psi_m(s))        (eq. 4.5)
//
// The spectrum is computed from the symmetric S = Deg^-1/2 W Deg^-1/2 (same eigenvalues; psi =
// Deg^-1/2 v) with Eigen's SelfAdjointEigenSolver: the segments of a set number in the hundreds,
// where a dense solver takes milliseconds. psi_k is normalised so that sum_z pi(z) psi_k(z)^2 = 1
// with pi the stationary distribution; then the Euclidean distance between full embeddings equals
// the diffusion distance of eq. 4.6 with w(z) = 1 / pi(z).
//
// sigma has no universal default (field notes): unless given, sigma^2 = sigmaScale * median over
// items of the dissimilarity to their k-th nearest neighbour, so that the typical neighbour pair
// has affinity exp(-1/2) at sigmaScale = 1. The value used is returned.
// A second eigenvalue ~1 means the affinity graph is (numerically) disconnected: the embedding
// then separates components rather than clusters; this is reported, not hidden.
#include <Eigen/Core>

#include "util/run_control.h"

namespace partscope {

struct DiffusionMapOptions {
  int time = 3;                         // diffusion time t of eq. 4.5 (thesis: 3 for segments); >= 0
  int dimensions = 3;                   // non-trivial eigenvectors kept (thesis: 3); >= 1
  double sigma = 0.0;                   // kernel width of eq. 4.4; 0 = choose from the data
  int sigmaNeighbour = 1;               // k of the k-th nearest neighbour used when choosing sigma; >= 1
  double sigmaScale = 1.0;              // sigma^2 = sigmaScale * median k-NN dissimilarity; > 0
  double disconnectedTolerance = 1e-6;  // lambda_1 > 1 - tolerance => disconnected affinity graph
  // Self-tuning local scaling [Zelnik-Manor and Perona 2004] instead of one global sigma: k > 0
  // gives W_ij = exp(-D_ij^2 / (s_i s_j)) with s_i = D to item i's k-th nearest neighbour (their
  // k = 7), so dense and sparse regions of the descriptor space both keep their local neighbours.
  // 0 = eq. 4.4 with the global sigma above (thesis).
  int localScalingNeighbour = 0;
  // An affinity added to eq. 4.4's (empty = none; else n x n, symmetric, finite, >= 0, zero diagonal): W + g E with
  // g = sum_{i != j} W_ij / sum E_ij, so the added term has the same total weight as the kernel's off-diagonal
  // part (an all-zero E adds nothing). Used by the co-segmentation's map term (CosegOptions::mapAffinity).
  Eigen::MatrixXd extraAffinity;
};

struct DiffusionMapResult {
  Eigen::MatrixXd coordinates;      // n x dimensions: Psi_t of each item (eq. 4.5)
  Eigen::VectorXd eigenvalues;      // all n eigenvalues of M, descending (lambda_0 = 1 first)
  Eigen::MatrixXd eigenvectors;     // n x n right eigenvectors psi_k of M (columns, same order), pi-normalised
  Eigen::VectorXd stationary;       // pi(z) = Deg_zz / sum Deg
  double sigma = 0.0;               // the kernel width used
  double extraAffinityScale = 0.0;  // g applied to DiffusionMapOptions::extraAffinity (0 = none)
  bool disconnected = false;        // lambda_1 within tolerance of 1
  int numNearUnitEigenvalues = 1;   // eigenvalues > 1 - tolerance (= number of components when disconnected)
};

// Affinity W of eq. 4.4 for a symmetric dissimilarity matrix. Throws InvalidInput.
Eigen::MatrixXd diffusionAffinity(const Eigen::MatrixXd& dissimilarity, double sigma);
// Locally scaled affinity (see DiffusionMapOptions::localScalingNeighbour). W_ii = 1. Items whose
// k-th neighbour is at distance 0 use the smallest positive scale of the set. Throws InvalidInput.
Eigen::MatrixXd locallyScaledAffinity(const Eigen::MatrixXd& dissimilarity, int k);

// Spectral embedding of normalised spectral clustering [Ng, Jordan and Weiss 2002], as used by
// self-tuning spectral clustering [Zelnik-Manor and Perona 2004]: with A the affinity and its
// diagonal set to 0 (NJW), N = Deg^-1/2 A Deg^-1/2; the k leading eigenvectors of N (the trivial
// one included) form an n x k matrix whose rows are scaled to unit length (a zero row stays zero:
// an item with no affinity to any other). k-means on these rows gives the clusters.
// Pre: affinity square, symmetric, finite, >= 0; 1 <= k <= n. Signs: each column's entry of largest
// magnitude is positive (deterministic). Throws InvalidInput, SolverError. Threading: pure.
Eigen::MatrixXd normalizedSpectralEmbedding(const Eigen::MatrixXd& affinity, int k);

// Cross-shape match graph (pre-registered candidate SY, docs/RESULTS.md "Matches between shapes
// instead of one global affinity"), the input of permutation synchronisation [Pachauri, Kondor and
// Singh 2013]: item a of group S is matched to its most similar item of every other group T (ties:
// the lower index); A_ab = 1 when b is a's match or a is b's match, else 0. No edge inside a group,
// A_aa = 0. Two items of one group end up together only when they match the same items elsewhere.
// Pre: dissimilarity square, symmetric, finite, >= 0; one group id per item. Throws InvalidInput.
// Threading: pure.
Eigen::MatrixXd crossGroupMatchGraph(const Eigen::MatrixXd& dissimilarity, const std::vector<int>& group);
// The directed matches behind that graph: per item, its most similar item of every other group (ties:
// the lower index), listed in ascending order of the other groups' ids. Same preconditions.
std::vector<std::vector<int>> crossGroupMatches(const Eigen::MatrixXd& dissimilarity, const std::vector<int>& group);

// sigma chosen from the data as described above. Pre: n >= 2. Throws InvalidInput.
double chooseDiffusionSigma(const Eigen::MatrixXd& dissimilarity, int kthNeighbour, double scale);

// Pre: dissimilarity square (n >= 2), symmetric, finite, >= 0, zero diagonal; dimensions < n.
// Throws InvalidInput, SolverError (eigen solver failure), Cancelled.
// Threading: single-threaded; pure.
DiffusionMapResult diffusionMap(const Eigen::MatrixXd& dissimilarity, const DiffusionMapOptions& options = {},
                                const RunControl& control = {});

}  // namespace partscope
