#include "learning/kmeans.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "util/errors.h"

namespace partscope {

namespace {
struct Run {
  std::vector<int> labels;
  Eigen::MatrixXd centroids;
  double inertia = std::numeric_limits<double>::infinity();
};

// Index drawn with probability proportional to p (p >= 0, sum > 0); uniform draw u in [0, 1).
int drawIndex(const Eigen::VectorXd& p, double u) {
  const double total = p.sum();
  double acc = 0.0, t = u * total;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    acc += p[i];
    if (t < acc) return static_cast<int>(i);
  }
  for (Eigen::Index i = p.size() - 1; i >= 0; --i)
    if (p[i] > 0) return static_cast<int>(i);
  return 0;
}

Run lloyd(const Eigen::MatrixXd& X, const Eigen::VectorXd& w, int k, int maxIter, std::mt19937_64& rng) {
  const Eigen::Index n = X.rows();
  std::uniform_real_distribution<double> U(0.0, 1.0);
  Run r;
  r.centroids.resize(k, X.cols());
  // k-means++: first centre by weight, each next by weight x squared distance to the nearest centre.
  r.centroids.row(0) = X.row(drawIndex(w, U(rng)));
  Eigen::VectorXd d2 = (X.rowwise() - r.centroids.row(0)).rowwise().squaredNorm();
  for (int c = 1; c < k; ++c) {
    const Eigen::VectorXd p = w.cwiseProduct(d2);
    const int i = p.sum() > 0 ? drawIndex(p, U(rng)) : drawIndex(w, U(rng));
    r.centroids.row(c) = X.row(i);
    d2 = d2.cwiseMin((X.rowwise() - r.centroids.row(c)).rowwise().squaredNorm());
  }
  r.labels.assign(static_cast<std::size_t>(n), -1);
  for (int it = 0; it < maxIter; ++it) {
    bool changed = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      int best = 0;
      double bd = std::numeric_limits<double>::infinity();
      for (int c = 0; c < k; ++c)
        if (const double d = (X.row(i) - r.centroids.row(c)).squaredNorm(); d < bd) bd = d, best = c;
      if (r.labels[i] != best) r.labels[i] = best, changed = true;
    }
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(k, X.cols());
    Eigen::VectorXd mass = Eigen::VectorXd::Zero(k);
    for (Eigen::Index i = 0; i < n; ++i) sum.row(r.labels[i]) += w[i] * X.row(i), mass[r.labels[i]] += w[i];
    for (int c = 0; c < k; ++c) {
      if (mass[c] > 0) {
        r.centroids.row(c) = sum.row(c) / mass[c];
        continue;
      }
      // Empty cluster: take the point farthest from its own centroid (deterministic: lowest index).
      Eigen::Index far = 0;
      double fd = -1.0;
      for (Eigen::Index i = 0; i < n; ++i)
        if (const double d = (X.row(i) - r.centroids.row(r.labels[i])).squaredNorm(); d > fd) fd = d, far = i;
      r.centroids.row(c) = X.row(far);
      r.labels[far] = c;
      changed = true;
    }
    if (!changed && it > 0) break;
  }
  r.inertia = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) r.inertia += w[i] * (X.row(i) - r.centroids.row(r.labels[i])).squaredNorm();
  return r;
}
}  // namespace

KMeansResult weightedKMeans(const Eigen::MatrixXd& X, const Eigen::VectorXd& weights, int k, const KMeansOptions& o) {
  const Eigen::Index n = X.rows();
  if (k < 1 || n < k)
    throw InvalidInput("weightedKMeans: need n >= k >= 1 (n = " + std::to_string(n) + ", k = " + std::to_string(k) +
                       ")");
  if (!X.allFinite()) throw InvalidInput("weightedKMeans: non-finite point coordinates");
  if (o.restarts < 1 || o.maxIterations < 1) throw InvalidInput("weightedKMeans: restarts and maxIterations >= 1");
  Eigen::VectorXd w = weights.size() == 0 ? Eigen::VectorXd::Ones(n) : weights;
  if (w.size() != n) throw InvalidInput("weightedKMeans: one weight per point");
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(w[i] > 0.0) || !std::isfinite(w[i])) throw InvalidInput("weightedKMeans: weights must be finite and > 0");
  std::mt19937_64 rng(o.seed);
  Run best;
  for (int r = 0; r < o.restarts; ++r) {
    Run run = lloyd(X, w, k, o.maxIterations, rng);
    if (best.labels.empty() || run.inertia < best.inertia - 1e-12 * std::max(1.0, best.inertia)) best = std::move(run);
  }
  // Renumber by smallest member index.
  std::vector<int> map(k, -1);
  int next = 0;
  KMeansResult res;
  res.labels.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    int& m = map[best.labels[i]];
    if (m < 0) m = next++;
    res.labels[i] = m;
  }
  res.centroids.resize(k, X.cols());
  res.sizes.assign(k, 0);
  for (int c = 0; c < k; ++c)
    if (map[c] >= 0) res.centroids.row(map[c]) = best.centroids.row(c);
  for (int l : res.labels) ++res.sizes[l];
  res.inertia = best.inertia;
  return res;
}

}  // namespace partscope
