#pragma once
// Gaussian class models of co-segmentation (thesis section 4.5): a multivariate Gaussian per
// cluster of segments over the face descriptors (eq. 4.7), estimated by expectation-maximisation,
// and class posteriors by Bayes' rule with area priors (eq. 4.8).
//
// The thesis uses one Gaussian per class ("as opposed to mixtures"); with one component EM reduces
// to the weighted maximum-likelihood estimate in a single step. The EM below handles K >= 1
// components so the choice can be compared; co-segmentation uses K = 1.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace partscope {

class Gaussian {
 public:
  Gaussian() = default;
  // Pre: mean d, covariance d x d symmetric positive definite. Throws InvalidInput.
  Gaussian(Eigen::VectorXd mean, Eigen::MatrixXd covariance);
  const Eigen::VectorXd& mean() const { return m_mean; }
  const Eigen::MatrixXd& covariance() const { return m_cov; }
  // log N(x; mean, covariance), including the normalisation constant C of eq. 4.7.
  double logDensity(const Eigen::VectorXd& x) const;

 private:
  Eigen::VectorXd m_mean;
  Eigen::MatrixXd m_cov;
  Eigen::LLT<Eigen::MatrixXd> m_llt;
  double m_logNorm = 0.0;
};

struct GaussianFitOptions {
  int components = 1;            // K mixture components; >= 1
  int maxIterations = 100;       // EM iterations; >= 1
  double tolerance = 1e-8;       // stop when the mean log-likelihood improves by less; > 0
  double regularization = 1e-6;  // added to the covariance diagonal (relative to the data variance); >= 0
  std::uint64_t seed = 1;        // initial responsibilities (K > 1)
};

struct GaussianMixture {
  std::vector<double> weights;  // mixing weights, sum 1
  std::vector<Gaussian> components;
  double logLikelihood = 0.0;  // weighted mean log-likelihood of the data
  int iterations = 0;
  double logDensity(const Eigen::VectorXd& x) const;  // log sum_k w_k N_k(x)
};

// Fits a K-component Gaussian mixture to the rows of X (n x d) with per-row weights (empty = 1;
// e.g. face areas) by EM. Pre: n >= 1, total weight > 0, finite. Throws InvalidInput.
// Threading: pure; deterministic for a seed.
GaussianMixture fitGaussianMixture(const Eigen::MatrixXd& X, const Eigen::VectorXd& weights = {},
                                   const GaussianFitOptions& options = {});

// Log posteriors log p(c_i | x) for every row of X (eq. 4.8): log p(x|c_i) + log p(c_i) - log Z,
// computed with log-sum-exp so no class underflows to exactly -inf. priors: per class, > 0 (they
// are normalised). Returns n x numClasses. Throws InvalidInput.
Eigen::MatrixXd classLogPosteriors(const std::vector<GaussianMixture>& models, const std::vector<double>& priors,
                                   const Eigen::MatrixXd& X);

// One shape's members of one class, for shapeAdaptedShifts: their feature rows, their weights (e.g. area / shape
// area), and how many independent units of evidence they are (co-segmentation: stage-2 segments, since the faces of
// one segment are not independent draws). A shape without members has zero rows and units 0.
struct ShapeClassMembers {
  const Eigen::MatrixXd* features = nullptr;  // n x d
  const Eigen::VectorXd* weights = nullptr;   // n, >= 0
  double units = 0.0;                         // >= 0; > 0 whenever n > 0
};

// Per shape, how far a class model fitted to the whole set moves toward that shape's own members (co-segmentation
// candidate SA, docs/RESULTS.md "Class models adapted to each shape"): per dimension d, with xbar_i the weighted
// mean of shape i's members, mu the weighted mean of all members, v_d the pooled within-shape weighted variance,
// e_id = v_d / units_i, B_d the unbiased variance of xbar_id over the P shapes with members (around their
// unweighted mean), tau2_d = max(0, B_d - mean_i e_id) (the between-shape variance by the method of moments of
// empirical Bayes), alpha_id = tau2_d / (tau2_d + e_id) (0 when tau2_d = 0) and shift_i = alpha_i * (xbar_i - mu).
// No shift at all when P < 2; a shape without members gets no shift (alpha 0).
struct ShapeAdaptation {
  std::vector<Eigen::VectorXd> shift;  // per shape, d (zero: no shift)
  std::vector<Eigen::VectorXd> alpha;  // per shape, d, in [0, 1]
  int shapesWithMembers = 0;           // P
};
// Pre: every entry has features and weights of matching sizes, one d for all, finite values, units > 0 where
// there are members, and some weight > 0 overall. Throws InvalidInput. Threading: pure.
ShapeAdaptation shapeAdaptedShifts(const std::vector<ShapeClassMembers>& shapes);

// The mixture translated by shift (every component's mean; weights and covariances unchanged).
GaussianMixture translated(const GaussianMixture& model, const Eigen::VectorXd& shift);

}  // namespace partscope
