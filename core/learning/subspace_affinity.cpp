#include "learning/subspace_affinity.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "util/errors.h"

namespace partscope {

SubspaceAffinityResult subspaceAffinity(const Eigen::MatrixXd& X, const SubspaceAffinityOptions& options) {
  const Eigen::Index d = X.rows(), n = X.cols();
  if (d < 1 || n < 2) throw InvalidInput("subspaceAffinity: need d >= 1 rows and n >= 2 items (columns)");
  if (!X.allFinite()) throw InvalidInput("subspaceAffinity: non-finite feature");
  if (options.rank < 1) throw InvalidInput("subspaceAffinity: rank must be >= 1");
  if (options.exponent < 2 || options.exponent % 2 != 0)
    throw InvalidInput("subspaceAffinity: exponent must be even and >= 2");
  // BDCSVD: Eigen's advice for matrices past ~16 x 16 (a set's features are ~52 x 200).
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(X, Eigen::ComputeThinV);
  SubspaceAffinityResult r;
  r.singularValues = svd.singularValues();
  const double largest = r.singularValues[0];
  if (!(largest > 0.0)) throw InvalidInput("subspaceAffinity: all features are zero");
  // Numerical rank, as Eigen's rank(): values below max(d, n) x eps x the largest count as zero; the
  // singular vectors of those are arbitrary, so they are never kept.
  const double zero = static_cast<double>(std::max(d, n)) * std::numeric_limits<double>::epsilon() * largest;
  int numerical = 0;
  while (numerical < r.singularValues.size() && r.singularValues[numerical] > zero) ++numerical;
  r.rank = std::min(numerical, options.rank);
  // Rows of V_r scaled to unit length; an item with a zero row (a zero feature vector) has no affinity.
  Eigen::MatrixXd u = svd.matrixV().leftCols(r.rank);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double len = u.row(i).norm();
    if (len > 0.0) u.row(i) /= len;
  }
  // u u^T does not depend on the signs the solver gives the singular vectors, nor on the basis it picks for
  // a repeated singular value when all its copies are among the r kept.
  r.affinity = u * u.transpose();
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      const double c = std::min(1.0, std::abs(r.affinity(i, j)));  // |u_i . u_j| <= 1 up to rounding
      r.affinity(i, j) = i == j ? 0.0 : std::pow(c, options.exponent);
    }
  return r;
}

}  // namespace partscope
