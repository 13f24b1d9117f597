#include "geometry/coalign.h"

#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <nanoflann.hpp>
#include <string>

#include "mesh/point_labels.h"
#include "util/errors.h"

namespace partscope {

namespace {

using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using Tree = nanoflann::KDTreeEigenMatrixAdaptor<Points, 3, nanoflann::metric_L2_Simple>;

}  // namespace

std::vector<Eigen::Matrix3d> cubeSymmetries(bool withReflections) {
  std::vector<Eigen::Matrix3d> proper, improper;
  std::array<int, 3> perm{0, 1, 2};
  do {
    for (int s = 0; s < 8; ++s) {
      Eigen::Matrix3d q = Eigen::Matrix3d::Zero();
      for (int r = 0; r < 3; ++r) q(r, perm[r]) = (s >> r) & 1 ? -1.0 : 1.0;
      (q.determinant() > 0 ? proper : improper).push_back(q);
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  if (withReflections) proper.insert(proper.end(), improper.begin(), improper.end());
  return proper;
}

namespace {

// Area-weighted surface samples of a mesh (seeded), centred on the area-weighted centroid and scaled
// to unit RMS radius. The seed is mixed with the shape index so shapes do not share sample patterns.
Points surfaceSamples(const Mesh& mesh, int n, std::uint64_t seed) {
  const Eigen::VectorXd& area = mesh.faceAreas();
  const int F = mesh.numFaces();
  std::vector<double> weights(static_cast<std::size_t>(F));
  double acc = 0.0;
  for (int f = 0; f < F; ++f) acc += (weights[static_cast<std::size_t>(f)] = std::max(0.0, area[f]));
  if (!(acc > 0.0) || !std::isfinite(acc)) throw InvalidInput("coalignShapes: mesh has no positive area");
  Points P = sampleSurface(mesh, weights, n, seed).points;
  // Centre on the area-weighted centroid of the surface (not of the samples: fewer random effects).
  Eigen::RowVector3d c = Eigen::RowVector3d::Zero();
  const auto& C = mesh.faceCentroids();
  for (int f = 0; f < F; ++f) c += std::max(0.0, area[f]) / acc * C.row(f);
  P.rowwise() -= c;
  const double rms = std::sqrt(P.rowwise().squaredNorm().mean());
  if (rms > 0.0) P /= rms;
  return P;
}

}  // namespace

Eigen::Matrix3d principalAxes(const Mesh::Vertices& P) {
  const Eigen::Matrix3d cov = P.transpose() * P / static_cast<double>(P.rows());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  Eigen::Matrix3d E;
  for (int k = 0; k < 3; ++k) E.col(k) = es.eigenvectors().col(2 - k);
  if (E.determinant() < 0) E.col(2) = -E.col(2);
  return E;
}

namespace {

struct Shape {
  Points local;  // samples in the principal frame
  Points raw;    // samples in centred, scaled file coordinates
  Eigen::Matrix3d axes;
  std::unique_ptr<Tree> localTree, rawTree;
};

// Nearest sample of the tree to row i of query: its index, and the squared distance in *d2.
std::size_t nearest(const Tree& tree, const Points& query, Eigen::Index i, double* d2) {
  std::size_t idx = 0;
  nanoflann::KNNResultSet<double, std::size_t> rs(1);
  rs.init(&idx, d2);
  const double q[3] = {query(i, 0), query(i, 1), query(i, 2)};
  tree.index->findNeighbors(rs, q, nanoflann::SearchParams());
  return idx;
}

double meanNearest(const Tree& tree, const Points& query) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < query.rows(); ++i) {
    double d2 = 0.0;
    nearest(tree, query, i, &d2);
    sum += std::sqrt(std::max(0.0, d2));
  }
  return sum / static_cast<double>(query.rows());
}

// Symmetric Chamfer between a (rotated by Q: rows y Q^T) and b, both in their principal frames.
// NN of y Q^T in b == NN of (b-row) Q in a, since Q is orthogonal.
double chamfer(const Shape& a, const Shape& b, const Eigen::Matrix3d& Q) {
  const Points aq = a.local * Q.transpose();
  const Points bq = b.local * Q;
  return 0.5 * (meanNearest(*b.localTree, aq) + meanNearest(*a.localTree, bq));
}

template <class F>
void forRange(bool parallel, int n, F&& f) {
  if (parallel)
    tbb::parallel_for(0, n, [&](int i) { f(i); });
  else
    for (int i = 0; i < n; ++i) f(i);
}

std::vector<Shape> prepare(const std::vector<const Mesh*>& meshes, int n, std::uint64_t seed, bool parallel) {
  std::vector<Shape> shapes(meshes.size());
  forRange(parallel, static_cast<int>(meshes.size()), [&](int i) {
    Shape& s = shapes[i];
    s.raw = surfaceSamples(*meshes[i], n, seed * 1000003ull + static_cast<std::uint64_t>(i));
    s.axes = principalAxes(s.raw);
    s.local = s.raw * s.axes;
    s.localTree = std::make_unique<Tree>(3, std::cref(s.local), 10);
    s.localTree->index->buildIndex();
    s.rawTree = std::make_unique<Tree>(3, std::cref(s.raw), 10);
    s.rawTree->index->buildIndex();
  });
  return shapes;
}

}  // namespace

CoalignResult coalignShapes(const std::vector<const Mesh*>& meshes, const CoalignOptions& o,
                            const RunControl& control) {
  if (meshes.empty()) throw InvalidInput("coalignShapes: empty set");
  for (const Mesh* m : meshes)
    if (!m || m->numFaces() == 0) throw InvalidInput("coalignShapes: null mesh or mesh without faces");
  if (o.samples < 16 || o.medoidSamples < 16 || o.icpIterations < 0)
    throw InvalidInput("coalignShapes: samples and medoidSamples must be >= 16, icpIterations >= 0");
  const int S = static_cast<int>(meshes.size());
  const std::vector<Eigen::Matrix3d> group = cubeSymmetries(o.allowReflections);

  CoalignResult res;
  res.pairCost = Eigen::MatrixXd::Zero(S, S);
  res.rotation.assign(S, Eigen::Matrix3d::Identity());
  res.residual.assign(S, 0.0);

  // Steps 1-3: medoid under the discrete-candidate cost, on few samples.
  {
    const std::vector<Shape> small = prepare(meshes, o.medoidSamples, o.seed ^ 0x9e3779b97f4a7c15ull, o.parallel);
    std::vector<std::pair<int, int>> pairs;
    for (int i = 0; i < S; ++i)
      for (int j = i + 1; j < S; ++j) pairs.emplace_back(i, j);
    std::atomic<std::size_t> done{0};
    forRange(o.parallel, static_cast<int>(pairs.size()), [&](int p) {
      const auto [i, j] = pairs[p];
      double best = std::numeric_limits<double>::infinity();
      for (const auto& Q : group) best = std::min(best, chamfer(small[i], small[j], Q));
      res.pairCost(i, j) = res.pairCost(j, i) = best;
      control.checkpoint(++done, pairs.size() + S, "co-alignment: pairs");
    });
    double bestSum = std::numeric_limits<double>::infinity();
    for (int i = 0; i < S; ++i)
      if (const double s = res.pairCost.row(i).sum(); s < bestSum) bestSum = s, res.reference = i;
  }

  // Step 4: align every shape to the reference on more samples.
  const std::vector<Shape> shapes = prepare(meshes, o.samples, o.seed, o.parallel);
  const Shape& ref = shapes[res.reference];
  forRange(o.parallel, S, [&](int i) {
    control.throwIfCancelled();
    const Shape& s = shapes[i];
    if (i == res.reference) return;
    double best = std::numeric_limits<double>::infinity();
    Eigen::Matrix3d bestQ = Eigen::Matrix3d::Identity();
    for (const auto& Q : group)
      if (const double c = chamfer(s, ref, Q); c < best) best = c, bestQ = Q;
    // Rows: y_ref ~ y_i Q^T  =>  x_ref E_r ~ x_i E_i Q^T  =>  x_ref ~ x_i (E_r Q E_i^T)^T.
    Eigen::Matrix3d R = ref.axes * bestQ * s.axes.transpose();
    const double det0 = R.determinant() > 0 ? 1.0 : -1.0;
    for (int it = 0; it < o.icpIterations; ++it) {
      const Points moved = s.raw * R.transpose();
      Points target(moved.rows(), 3);
      for (Eigen::Index k = 0; k < moved.rows(); ++k) {
        double d2 = 0.0;
        target.row(k) = ref.raw.row(static_cast<Eigen::Index>(nearest(*ref.rawTree, moved, k, &d2)));
      }
      // Orthogonal Procrustes: min ||raw R^T - target|| over R with det R = det0.
      R = orthogonalProcrustes(s.raw.transpose() * target, det0);
    }
    const Points moved = s.raw * R.transpose();
    Points back = ref.raw * R;  // reference samples in shape i's frame
    res.residual[i] = 0.5 * (meanNearest(*ref.rawTree, moved) + meanNearest(*s.rawTree, back));
    res.rotation[i] = R;
  });
  control.checkpoint(1, 1, "co-alignment: done");
  return res;
}

Eigen::Vector3d areaCentroid(const Mesh& m, const char* what, double* totalArea) {
  const Eigen::VectorXd& area = m.faceAreas();
  const auto& C = m.faceCentroids();
  double A = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int f = 0; f < m.numFaces(); ++f) {
    const double a = std::max(0.0, area[f]);
    A += a;
    mean += a * C.row(f).transpose();
  }
  if (!(A > 0.0) || !std::isfinite(A)) throw InvalidInput(std::string(what) + ": mesh has no positive area");
  if (totalArea) *totalArea = A;
  return mean / A;
}

Eigen::Matrix3d orthogonalProcrustes(const Eigen::Matrix3d& M, double determinant) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() * determinant < 0) D(2, 2) = -1.0;
  return svd.matrixV() * D * svd.matrixU().transpose();
}

OrthogonalFit fitOrthogonal(const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3d>& y,
                            const std::vector<char>& use, double determinant) {
  OrthogonalFit fit;
  Eigen::Vector3d mx = Eigen::Vector3d::Zero(), my = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < x.size(); ++k)
    if (use[k]) mx += x[k], my += y[k], ++fit.used;
  if (fit.used < 3) return fit;
  mx /= fit.used;
  my /= fit.used;
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < x.size(); ++k)
    if (use[k]) M += (x[k] - mx) * (y[k] - my).transpose();
  fit.rotation = orthogonalProcrustes(M, determinant);
  fit.shift = my - fit.rotation * mx;
  return fit;
}

ShapeNormalisation shapeNormalisation(const Mesh& m) {
  const Eigen::VectorXd& area = m.faceAreas();
  const auto& C = m.faceCentroids();
  double A = 0.0;
  const Eigen::Vector3d mean = areaCentroid(m, "shape normalisation", &A);
  double ms = 0.0;
  for (int f = 0; f < m.numFaces(); ++f) ms += std::max(0.0, area[f]) * (C.row(f).transpose() - mean).squaredNorm();
  const double r = std::sqrt(ms / A);
  if (!(r > 0.0)) throw InvalidInput("shape normalisation: mesh has no extent");
  return {mean, r};
}

std::vector<Eigen::MatrixXd> coalignedFacePositions(const std::vector<const Mesh*>& meshes,
                                                    const CoalignResult& alignment) {
  if (meshes.size() != alignment.rotation.size())
    throw InvalidInput("coalignedFacePositions: " + std::to_string(meshes.size()) + " meshes for " +
                       std::to_string(alignment.rotation.size()) + " aligned shapes");
  std::vector<Eigen::MatrixXd> out(meshes.size());
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    if (!meshes[i]) throw InvalidInput("coalignedFacePositions: null mesh");
    const Mesh& m = *meshes[i];
    const ShapeNormalisation n = shapeNormalisation(m);
    const Eigen::RowVector3d mean = n.centre.transpose();
    const double r = n.radius;
    const auto& C = m.faceCentroids();
    const Eigen::Matrix3d& R = alignment.rotation[i];
    out[i].resize(m.numFaces(), 3);
    for (int f = 0; f < m.numFaces(); ++f) out[i].row(f) = (R * (C.row(f) - mean).transpose() / r).transpose();
  }
  return out;
}

std::vector<Eigen::Vector3d> coalignedUpVectors(const CoalignResult& a, const std::vector<Eigen::Vector3d>& ownUp) {
  if (ownUp.size() != a.rotation.size())
    throw InvalidInput("coalignedUpVectors: " + std::to_string(ownUp.size()) + " up vectors for " +
                       std::to_string(a.rotation.size()) + " aligned shapes");
  if (ownUp.empty()) return {};
  const std::size_t S = ownUp.size();
  std::vector<Eigen::Vector3d> v(S);
  for (std::size_t i = 0; i < S; ++i) v[i] = a.rotation[i] * ownUp[i].normalized();
  // Mode, not mean: the mean of estimates that point along different axes is a meaningless diagonal.
  // Each mapped estimate is a candidate; its support is the number of estimates within 45 degrees
  // (ties: larger summed cosine, then lower index). up_ref = normalised mean of its supporters.
  const double cos45 = std::sqrt(0.5);
  std::size_t best = 0;
  int bestCount = -1;
  double bestSum = -1e300;
  for (std::size_t k = 0; k < S; ++k) {
    int count = 0;
    double sum = 0.0;
    for (std::size_t j = 0; j < S; ++j)
      if (const double c = v[j].dot(v[k]); c > cos45) ++count, sum += c;
    if (count > bestCount || (count == bestCount && sum > bestSum + 1e-12)) best = k, bestCount = count, bestSum = sum;
  }
  Eigen::Vector3d upRef = Eigen::Vector3d::Zero();
  for (std::size_t j = 0; j < S; ++j)
    if (v[j].dot(v[best]) > cos45) upRef += v[j];
  upRef = upRef.norm() > 1e-12 ? Eigen::Vector3d(upRef.normalized()) : v[best];
  std::vector<Eigen::Vector3d> out(S);
  for (std::size_t i = 0; i < S; ++i) out[i] = (a.rotation[i].transpose() * upRef).normalized();
  return out;
}

Eigen::Vector3d snapToAxis(const Eigen::Vector3d& v) {
  Eigen::Index k = 0;
  v.cwiseAbs().maxCoeff(&k);
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  out[k] = v[k] < 0 ? -1.0 : 1.0;
  return out;
}

}  // namespace partscope
