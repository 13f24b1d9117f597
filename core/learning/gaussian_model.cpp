#include "learning/gaussian_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>

#include "util/errors.h"

namespace partscope {
namespace {
constexpr double kLog2Pi = 1.8378770664093453;

double logSumExp(const Eigen::VectorXd& v) {
  const double m = v.maxCoeff();
  if (!std::isfinite(m)) return m;
  return m + std::log((v.array() - m).exp().sum());
}
}  // namespace

Gaussian::Gaussian(Eigen::VectorXd mean, Eigen::MatrixXd covariance)
    : m_mean(std::move(mean)), m_cov(std::move(covariance)) {
  if (m_cov.rows() != m_mean.size() || m_cov.cols() != m_mean.size() || m_mean.size() == 0)
    throw InvalidInput("Gaussian: mean/covariance sizes differ");
  if (!m_mean.allFinite() || !m_cov.allFinite()) throw InvalidInput("Gaussian: non-finite parameters");
  m_llt.compute(m_cov);
  if (m_llt.info() != Eigen::Success) throw InvalidInput("Gaussian: covariance not positive definite");
  const Eigen::MatrixXd L = m_llt.matrixL();
  double logDet = 0.0;
  for (Eigen::Index i = 0; i < L.rows(); ++i) logDet += 2.0 * std::log(L(i, i));
  m_logNorm = -0.5 * (static_cast<double>(m_mean.size()) * kLog2Pi + logDet);
}

double Gaussian::logDensity(const Eigen::VectorXd& x) const {
  const Eigen::VectorXd z = m_llt.matrixL().solve(x - m_mean);
  return m_logNorm - 0.5 * z.squaredNorm();
}

double GaussianMixture::logDensity(const Eigen::VectorXd& x) const {
  Eigen::VectorXd t(components.size());
  for (std::size_t k = 0; k < components.size(); ++k) t[k] = std::log(weights[k]) + components[k].logDensity(x);
  return logSumExp(t);
}

GaussianMixture fitGaussianMixture(const Eigen::MatrixXd& X, const Eigen::VectorXd& weightsIn,
                                   const GaussianFitOptions& o) {
  const Eigen::Index n = X.rows(), d = X.cols();
  if (n < 1 || d < 1) throw InvalidInput("fitGaussianMixture: no data");
  if (!X.allFinite()) throw InvalidInput("fitGaussianMixture: non-finite data");
  if (weightsIn.size() != 0 && weightsIn.size() != n) throw InvalidInput("fitGaussianMixture: weights size differs");
  if (o.components < 1 || o.maxIterations < 1 || !(o.tolerance > 0.0) || !(o.regularization >= 0.0))
    throw InvalidInput("fitGaussianMixture: invalid options");
  const Eigen::VectorXd w = weightsIn.size() ? weightsIn : Eigen::VectorXd::Ones(n);
  if ((w.array() < 0.0).any() || !w.allFinite() || !(w.sum() > 0.0))
    throw InvalidInput("fitGaussianMixture: bad weights");
  const double W = w.sum();
  const int K = o.components;

  // Regularisation relative to the overall variance, so that it is scale-free; a floor keeps
  // constant data (variance 0) fittable.
  const Eigen::VectorXd mean0 = (X.transpose() * w) / W;
  const Eigen::VectorXd var0 =
      ((X.rowwise() - mean0.transpose()).array().square().colwise() * w.array()).colwise().sum() / W;
  const double scale = std::max(var0.mean(), 1e-12);
  const double ridge = o.regularization * scale + 1e-12;

  // Responsibilities R (n x K). K = 1: all ones. K > 1: hard assignment to the nearest of K seeded
  // distinct data points.
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(n, K);
  if (K == 1) {
    R.setOnes();
  } else {
    std::mt19937_64 rng(o.seed);
    std::vector<Eigen::Index> seeds;
    std::uniform_int_distribution<Eigen::Index> pick(0, n - 1);
    for (int k = 0; k < K; ++k) seeds.push_back(pick(rng));
    for (Eigen::Index i = 0; i < n; ++i) {
      int best = 0;
      double bd = std::numeric_limits<double>::infinity();
      for (int k = 0; k < K; ++k) {
        const double dd = (X.row(i) - X.row(seeds[k])).squaredNorm();
        if (dd < bd) {
          bd = dd;
          best = k;
        }
      }
      R(i, best) = 1.0;
    }
  }

  GaussianMixture gm;
  double prevLL = -std::numeric_limits<double>::infinity();
  for (int it = 0; it < o.maxIterations; ++it) {
    // M step.
    gm.weights.assign(K, 0.0);
    gm.components.clear();
    for (int k = 0; k < K; ++k) {
      const Eigen::VectorXd rw = R.col(k).cwiseProduct(w);
      double mass = rw.sum();
      Eigen::VectorXd mu = mass > 0.0 ? Eigen::VectorXd((X.transpose() * rw) / mass) : mean0;
      Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(d, d);
      if (mass > 0.0) {
        const Eigen::MatrixXd C = X.rowwise() - mu.transpose();
        cov = (C.transpose() * rw.asDiagonal() * C) / mass;
      } else {
        cov = var0.asDiagonal();  // an emptied component restarts broad
      }
      cov.diagonal().array() += ridge;
      gm.weights[k] = std::max(mass / W, 1e-12);
      gm.components.emplace_back(mu, cov);
    }
    const double ws = std::accumulate(gm.weights.begin(), gm.weights.end(), 0.0);
    for (double& x : gm.weights) x /= ws;
    // E step and log-likelihood.
    double ll = 0.0;
    Eigen::VectorXd t(K);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::VectorXd x = X.row(i).transpose();
      for (int k = 0; k < K; ++k) t[k] = std::log(gm.weights[k]) + gm.components[k].logDensity(x);
      const double lse = logSumExp(t);
      ll += w[i] * lse;
      R.row(i) = (t.array() - lse).exp().transpose();
    }
    gm.logLikelihood = ll / W;
    gm.iterations = it + 1;
    if (K == 1 || gm.logLikelihood - prevLL < o.tolerance) break;
    prevLL = gm.logLikelihood;
  }
  return gm;
}

Eigen::MatrixXd classLogPosteriors(const std::vector<GaussianMixture>& models, const std::vector<double>& priors,
                                   const Eigen::MatrixXd& X) {
  const std::size_t C = models.size();
  if (C == 0 || priors.size() != C) throw InvalidInput("classLogPosteriors: one prior per model required");
  double ps = 0.0;
  for (double p : priors) {
    if (!(p > 0.0) || !std::isfinite(p)) throw InvalidInput("classLogPosteriors: priors must be > 0");
    ps += p;
  }
  Eigen::MatrixXd out(X.rows(), C);
  Eigen::VectorXd t(C);
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    const Eigen::VectorXd x = X.row(i).transpose();
    for (std::size_t c = 0; c < C; ++c) t[c] = models[c].logDensity(x) + std::log(priors[c] / ps);
    const double lse = logSumExp(t);
    out.row(i) = (t.array() - lse).transpose();
  }
  return out;
}

ShapeAdaptation shapeAdaptedShifts(const std::vector<ShapeClassMembers>& shapes) {
  const std::size_t S = shapes.size();
  Eigen::Index d = -1;
  for (std::size_t i = 0; i < S; ++i) {
    const ShapeClassMembers& m = shapes[i];
    if (!m.features || !m.weights)
      throw InvalidInput("shapeAdaptedShifts: shape " + std::to_string(i) + " has no data");
    if (m.features->rows() != m.weights->size())
      throw InvalidInput("shapeAdaptedShifts: shape " + std::to_string(i) + ": features and weights differ in size");
    if (m.features->rows() == 0) continue;
    if (d >= 0 && m.features->cols() != d) throw InvalidInput("shapeAdaptedShifts: shapes differ in dimension");
    d = m.features->cols();
    if (!m.features->allFinite() || !m.weights->allFinite() || (m.weights->array() < 0.0).any())
      throw InvalidInput("shapeAdaptedShifts: shape " + std::to_string(i) + ": non-finite values or negative weights");
    if (!(m.units > 0.0) || !std::isfinite(m.units))
      throw InvalidInput("shapeAdaptedShifts: shape " + std::to_string(i) + " has members but no units");
  }
  if (d <= 0) throw InvalidInput("shapeAdaptedShifts: no members");
  std::vector<double> mass(S, 0.0);
  std::vector<Eigen::VectorXd> mean(S, Eigen::VectorXd::Zero(d));
  Eigen::VectorXd mu = Eigen::VectorXd::Zero(d), within = Eigen::VectorXd::Zero(d);
  double total = 0.0;
  for (std::size_t i = 0; i < S; ++i) {
    const ShapeClassMembers& m = shapes[i];
    if (m.features->rows() == 0) continue;
    mass[i] = m.weights->sum();
    if (!(mass[i] > 0.0)) continue;
    mean[i] = m.features->transpose() * *m.weights / mass[i];
    within += ((m.features->rowwise() - mean[i].transpose()).array().square().colwise() * m.weights->array())
                  .colwise()
                  .sum()
                  .transpose()
                  .matrix();
    mu += mass[i] * mean[i];
    total += mass[i];
  }
  if (!(total > 0.0)) throw InvalidInput("shapeAdaptedShifts: the members weigh nothing");
  mu /= total;
  within /= total;
  ShapeAdaptation out;
  out.shift.assign(S, Eigen::VectorXd::Zero(d));
  out.alpha.assign(S, Eigen::VectorXd::Zero(d));
  std::vector<std::size_t> present;
  for (std::size_t i = 0; i < S; ++i)
    if (mass[i] > 0.0) present.push_back(i);
  out.shapesWithMembers = static_cast<int>(present.size());
  if (present.size() < 2) return out;
  const double P = static_cast<double>(present.size());
  Eigen::VectorXd centre = Eigen::VectorXd::Zero(d), noise = Eigen::VectorXd::Zero(d);
  for (std::size_t i : present) {
    centre += mean[i];
    noise += within / shapes[i].units;
  }
  centre /= P;
  noise /= P;
  Eigen::VectorXd between = Eigen::VectorXd::Zero(d);
  for (std::size_t i : present) between += (mean[i] - centre).array().square().matrix();
  between /= P - 1.0;
  const Eigen::VectorXd tau2 = (between - noise).cwiseMax(0.0);
  for (std::size_t i : present)
    for (Eigen::Index k = 0; k < d; ++k) {
      if (!(tau2[k] > 0.0)) continue;
      const double e = within[k] / shapes[i].units;
      out.alpha[i][k] = tau2[k] / (tau2[k] + e);
      out.shift[i][k] = out.alpha[i][k] * (mean[i][k] - mu[k]);
    }
  return out;
}

GaussianMixture translated(const GaussianMixture& model, const Eigen::VectorXd& shift) {
  GaussianMixture out = model;
  for (Gaussian& g : out.components) {
    if (g.mean().size() != shift.size()) throw InvalidInput("translated: the shift and the model differ in dimension");
    g = Gaussian(g.mean() + shift, g.covariance());
  }
  return out;
}

}  // namespace partscope
