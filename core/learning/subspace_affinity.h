#pragma once
// Affinity between items from the linear subspaces their feature vectors lie in: low-rank
// representation (LRR) subspace clustering [Liu et al. 2013, "Robust recovery of subspace structures by
// low-rank representation", TPAMI], in its closed form for noise-free data. Hu, Fan and Liu 2012
// ("Co-segmentation of 3D shapes via subspace clustering", SGP) co-segment shapes by subspace clustering
// (a sparse representation over several feature spaces); this is the simplest relative of that idea, for
// stage 3 of the co-segmentation beside the thesis's diffusion map (pre-registered candidate LRR,
// docs/RESULTS.md "Segments in linear subspaces").
//
// The items are the columns of X (d x n). With X_r its best rank-r approximation (the r largest singular
// values), the LRR of X_r, min ||Z||_* s.t. X_r = X_r Z, has the closed form Z = V_r V_r^T (the shape
// interaction matrix [Costeira and Kanade 1998]; Liu et al. 2013, Theorem 3.1), with V_r the r leading
// right singular vectors; it is block diagonal when the data lie in independent subspaces. The affinity
// is Liu et al.'s post-processing of Z = U S U^T: M = U S^(1/2) (here V_r), the rows of M scaled to unit
// length (u_i), A_ij = (u_i . u_j)^exponent, and a zero diagonal.
#include <Eigen/Core>

namespace partscope {

struct SubspaceAffinityOptions {
  int rank = 1;      // r: singular values kept (capped by the numerical rank of X); >= 1
  int exponent = 4;  // A_ij = (u_i . u_j)^exponent; even, >= 2 (Liu et al.'s 2 alpha, alpha = 2)
};

struct SubspaceAffinityResult {
  Eigen::MatrixXd affinity;        // n x n, symmetric, in [0, 1], zero diagonal
  int rank = 0;                    // singular values kept
  Eigen::VectorXd singularValues;  // of X, descending (min(d, n) values)
};

// Pre: X d x n finite, d >= 1, n >= 2, not all zero; options as documented. Throws InvalidInput.
// Threading: pure, serial.
SubspaceAffinityResult subspaceAffinity(const Eigen::MatrixXd& X, const SubspaceAffinityOptions& options = {});

}  // namespace partscope
