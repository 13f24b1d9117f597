#include "learning/diffusion_map.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "util/errors.h"

namespace partscope {
namespace {

void checkDissimilarity(const Eigen::MatrixXd& D) {
  if (D.rows() != D.cols() || D.rows() < 2)
    throw InvalidInput("diffusion map: dissimilarity must be square with n >= 2");
  if (!D.allFinite() || (D.array() < 0.0).any())
    throw InvalidInput("diffusion map: dissimilarity must be finite and >= 0");
  const double scale = std::max(1.0, D.cwiseAbs().maxCoeff());
  if ((D - D.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale)
    throw InvalidInput("diffusion map: dissimilarity not symmetric");
}

}  // namespace

Eigen::MatrixXd diffusionAffinity(const Eigen::MatrixXd& D, double sigma) {
  checkDissimilarity(D);
  if (!(sigma > 0.0) || !std::isfinite(sigma)) throw InvalidInput("diffusion map: sigma must be > 0");
  return (-D.array() / (2.0 * sigma * sigma)).exp().matrix();
}

namespace {
// Per item: dissimilarity to its k-th nearest other item (k clamped to n - 1).
std::vector<double> kthNeighbourDistances(const Eigen::MatrixXd& D, int k) {
  const Eigen::Index n = D.rows();
  const int kk = static_cast<int>(std::min<Eigen::Index>(k, n - 1));
  std::vector<double> kth(n), row;
  for (Eigen::Index i = 0; i < n; ++i) {
    row.clear();
    for (Eigen::Index j = 0; j < n; ++j)
      if (j != i) row.push_back(D(i, j));
    std::nth_element(row.begin(), row.begin() + (kk - 1), row.end());
    kth[i] = row[kk - 1];
  }
  return kth;
}
}  // namespace

Eigen::MatrixXd locallyScaledAffinity(const Eigen::MatrixXd& D, int k) {
  checkDissimilarity(D);
  if (k < 1) throw InvalidInput("diffusion map: localScalingNeighbour must be >= 1");
  std::vector<double> s = kthNeighbourDistances(D, k);
  double minPositive = 0.0;
  for (double v : s)
    if (v > 0.0 && (minPositive == 0.0 || v < minPositive)) minPositive = v;
  if (minPositive == 0.0) minPositive = 1.0;  // all items identical: W = 1 whatever the scale
  for (double& v : s) v = v > 0.0 ? v : minPositive;
  const Eigen::Index n = D.rows();
  Eigen::MatrixXd W(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) W(i, j) = std::exp(-D(i, j) * D(i, j) / (s[i] * s[j]));
  return W;
}

Eigen::MatrixXd normalizedSpectralEmbedding(const Eigen::MatrixXd& affinity, int k) {
  const Eigen::Index n = affinity.rows();
  if (n < 1 || affinity.cols() != n) throw InvalidInput("spectral embedding: affinity must be square and non-empty");
  if (!affinity.allFinite() || (affinity.array() < 0.0).any())
    throw InvalidInput("spectral embedding: affinity must be finite and >= 0");
  if ((affinity - affinity.transpose()).cwiseAbs().maxCoeff() > 1e-9 * std::max(1.0, affinity.cwiseAbs().maxCoeff()))
    throw InvalidInput("spectral embedding: affinity must be symmetric");
  if (k < 1 || k > n) throw InvalidInput("spectral embedding: k must be in [1, n] (n = " + std::to_string(n) + ")");
  Eigen::MatrixXd A = affinity;
  A.diagonal().setZero();
  const Eigen::VectorXd deg = A.rowwise().sum();
  Eigen::VectorXd isd(n);
  for (Eigen::Index i = 0; i < n; ++i) isd[i] = deg[i] > 0.0 ? 1.0 / std::sqrt(deg[i]) : 0.0;  // isolated: row 0
  const Eigen::MatrixXd N = isd.asDiagonal() * A * isd.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(N);
  if (solver.info() != Eigen::Success) throw SolverError("spectral embedding: eigen decomposition failed");
  Eigen::MatrixXd X = solver.eigenvectors().rightCols(k).rowwise().reverse();  // descending eigenvalues
  for (Eigen::Index c = 0; c < k; ++c) {
    Eigen::Index idx;
    X.col(c).cwiseAbs().maxCoeff(&idx);
    if (X(idx, c) < 0.0) X.col(c) *= -1.0;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const double len = X.row(i).norm();
    if (len > 0.0) X.row(i) /= len;
  }
  return X;
}

std::vector<std::vector<int>> crossGroupMatches(const Eigen::MatrixXd& D, const std::vector<int>& group) {
  checkDissimilarity(D);
  const Eigen::Index n = D.rows();
  if (static_cast<Eigen::Index>(group.size()) != n) throw InvalidInput("match graph: one group id per item");
  std::map<int, std::vector<int>> members;  // group id -> items, ascending
  for (int i = 0; i < static_cast<int>(n); ++i) members[group[i]].push_back(i);
  std::vector<std::vector<int>> matches(n);
  for (int a = 0; a < static_cast<int>(n); ++a)
    for (const auto& [g, items] : members) {
      if (g == group[a]) continue;
      int best = items.front();
      for (int b : items)
        if (D(a, b) < D(a, best)) best = b;  // strict: ties keep the lower index
      matches[a].push_back(best);
    }
  return matches;
}

Eigen::MatrixXd crossGroupMatchGraph(const Eigen::MatrixXd& D, const std::vector<int>& group) {
  const std::vector<std::vector<int>> matches = crossGroupMatches(D, group);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(D.rows(), D.rows());
  for (std::size_t a = 0; a < matches.size(); ++a)
    for (int b : matches[a]) A(static_cast<Eigen::Index>(a), b) = A(b, static_cast<Eigen::Index>(a)) = 1.0;
  return A;
}

double chooseDiffusionSigma(const Eigen::MatrixXd& D, int k, double scale) {
  checkDissimilarity(D);
  if (k < 1 || !(scale > 0.0)) throw InvalidInput("diffusion map: sigmaNeighbour >= 1 and sigmaScale > 0 required");
  const Eigen::Index n = D.rows();
  std::vector<double> kth = kthNeighbourDistances(D, k);
  std::nth_element(kth.begin(), kth.begin() + n / 2, kth.end());
  double median = kth[n / 2];
  if (!(median > 0.0)) {
    // Duplicates everywhere: fall back to the median of all positive dissimilarities.
    std::vector<double> all;
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = i + 1; j < n; ++j)
        if (D(i, j) > 0.0) all.push_back(D(i, j));
    if (all.empty()) return 1.0;  // all items identical: any sigma gives W = 1
    std::nth_element(all.begin(), all.begin() + all.size() / 2, all.end());
    median = all[all.size() / 2];
  }
  return std::sqrt(scale * median);
}

DiffusionMapResult diffusionMap(const Eigen::MatrixXd& D, const DiffusionMapOptions& options,
                                const RunControl& control) {
  checkDissimilarity(D);
  const Eigen::Index n = D.rows();
  if (options.time < 0) throw InvalidInput("diffusion map: time must be >= 0");
  if (options.dimensions < 1 || options.dimensions >= n)
    throw InvalidInput("diffusion map: dimensions must be in [1, n-1] (n = " + std::to_string(n) + ")");
  if (options.sigma < 0.0) throw InvalidInput("diffusion map: sigma must be >= 0");
  control.throwIfCancelled();

  DiffusionMapResult r;
  if (options.localScalingNeighbour < 0) throw InvalidInput("diffusion map: localScalingNeighbour must be >= 0");
  Eigen::MatrixXd W;
  if (options.localScalingNeighbour > 0) {
    W = locallyScaledAffinity(D, options.localScalingNeighbour);
    r.sigma = 0.0;  // no global width
  } else {
    r.sigma = options.sigma > 0.0 ? options.sigma : chooseDiffusionSigma(D, options.sigmaNeighbour, options.sigmaScale);
    W = diffusionAffinity(D, r.sigma);
  }
  if (options.extraAffinity.size() > 0) {
    const Eigen::MatrixXd& E = options.extraAffinity;
    if (E.rows() != n || E.cols() != n || !E.allFinite() || (E.array() < 0.0).any() ||
        E.diagonal().cwiseAbs().maxCoeff() > 0.0 ||
        (E - E.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + E.maxCoeff()))
      throw InvalidInput("diffusion map: extraAffinity must be n x n, symmetric, finite, >= 0 with a zero diagonal");
    const double added = E.sum();
    if (added > 0.0) {
      r.extraAffinityScale = (W.sum() - W.diagonal().sum()) / added;
      W += r.extraAffinityScale * E;
    }
  }
  const Eigen::VectorXd deg = W.rowwise().sum();  // >= 1 (W_ii = 1)
  const Eigen::VectorXd isd = deg.array().rsqrt();
  const Eigen::MatrixXd S = isd.asDiagonal() * W * isd.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(S);
  if (solver.info() != Eigen::Success) throw SolverError("diffusion map: eigen decomposition failed");
  control.throwIfCancelled();

  // Eigen returns ascending order; we want descending.
  r.eigenvalues = solver.eigenvalues().reverse();
  const Eigen::MatrixXd V = solver.eigenvectors().rowwise().reverse();
  r.stationary = deg / deg.sum();
  // psi = Deg^-1/2 v, scaled so that sum pi psi^2 = 1: with v unit, sum pi (v/sqrt(deg))^2 = 1/sum(deg).
  r.eigenvectors = std::sqrt(deg.sum()) * (isd.asDiagonal() * V);
  // Fix signs deterministically: the entry of largest magnitude is positive.
  for (Eigen::Index k = 0; k < n; ++k) {
    Eigen::Index idx;
    r.eigenvectors.col(k).cwiseAbs().maxCoeff(&idx);
    if (r.eigenvectors(idx, k) < 0.0) r.eigenvectors.col(k) *= -1.0;
  }
  r.numNearUnitEigenvalues = 0;
  for (Eigen::Index k = 0; k < n; ++k)
    if (r.eigenvalues[k] > 1.0 - options.disconnectedTolerance) ++r.numNearUnitEigenvalues;
  r.disconnected = r.numNearUnitEigenvalues > 1;

  r.coordinates.resize(n, options.dimensions);
  for (int k = 0; k < options.dimensions; ++k)
    r.coordinates.col(k) = std::pow(r.eigenvalues[k + 1], options.time) * r.eigenvectors.col(k + 1);
  return r;
}

}  // namespace partscope
