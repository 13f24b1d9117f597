#include "geometry/functional_map.h"

#include <Eigen/Cholesky>
#include <Eigen/SparseCholesky>
#include <Spectra/SymGEigsShiftSolver.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "geometry/laplacian.h"
#include "util/errors.h"

namespace partscope {

namespace {

// y = (L - sigma M)^-1 x by one sparse LDL^T factorisation (Spectra's own wrapper uses a sparse LU).
class ShiftInvertOp {
 public:
  using Scalar = double;
  ShiftInvertOp(const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& mass) : m_L(L), m_mass(mass) {}
  Eigen::Index rows() const { return m_L.rows(); }
  Eigen::Index cols() const { return m_L.cols(); }
  void set_shift(double sigma) {
    Eigen::SparseMatrix<double> A = m_L;
    for (Eigen::Index v = 0; v < A.rows(); ++v) A.coeffRef(v, v) -= sigma * m_mass[v];
    m_solver.compute(A);
    if (m_solver.info() != Eigen::Success) throw SolverError("laplaceBasis: factorisation of L - sigma M failed");
  }
  void perform_op(const double* x, double* y) const {
    Eigen::Map<Eigen::VectorXd>(y, rows()) = m_solver.solve(Eigen::Map<const Eigen::VectorXd>(x, rows()));
  }

 private:
  const Eigen::SparseMatrix<double>& m_L;
  const Eigen::VectorXd& m_mass;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> m_solver;
};

// y = M x for the diagonal (lumped) mass.
class DiagonalMassOp {
 public:
  using Scalar = double;
  explicit DiagonalMassOp(const Eigen::VectorXd& mass) : m_mass(mass) {}
  Eigen::Index rows() const { return m_mass.size(); }
  Eigen::Index cols() const { return m_mass.size(); }
  void perform_op(const double* x, double* y) const {
    Eigen::Map<Eigen::VectorXd>(y, rows()) = m_mass.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(x, rows()));
  }

 private:
  const Eigen::VectorXd& m_mass;
};

// For every row of `queries`, the index of the nearest row of `points` (squared Euclidean distance by one matrix
// product; ties: the lower index).
std::vector<int> nearestRows(const Eigen::MatrixXd& points, const Eigen::MatrixXd& queries) {
  const Eigen::VectorXd pn = points.rowwise().squaredNorm();
  const Eigen::MatrixXd cross = queries * points.transpose();
  std::vector<int> nearest(static_cast<std::size_t>(queries.rows()), 0);
  for (Eigen::Index q = 0; q < queries.rows(); ++q) {
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index p = 0; p < points.rows(); ++p) {
      const double d = pn[p] - 2.0 * cross(q, p);  // + |query|^2, the same for every p
      if (d < best) {
        best = d;
        nearest[static_cast<std::size_t>(q)] = static_cast<int>(p);
      }
    }
  }
  return nearest;
}

}  // namespace

LaplaceBasis laplaceBasis(const Mesh& mesh, const LaplaceBasisOptions& options, const RunControl& control) {
  if (!mesh.hasSurface()) throw InvalidInput("laplaceBasis: the mesh has no surface (no faces of positive area)");
  const int k = options.numEigenpairs;
  if (k < 2) throw InvalidInput("laplaceBasis: numEigenpairs must be >= 2");
  if (!(options.shift < 0.0) || !std::isfinite(options.shift)) throw InvalidInput("laplaceBasis: shift must be < 0");

  // Only the vertices of some face take part.
  std::vector<int> compact(static_cast<std::size_t>(mesh.numVertices()), -1);
  std::vector<int> original;
  for (int f = 0; f < mesh.numFaces(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.faces()(f, c);
      if (compact[static_cast<std::size_t>(v)] < 0) {
        compact[static_cast<std::size_t>(v)] = static_cast<int>(original.size());
        original.push_back(v);
      }
    }
  const int n = static_cast<int>(original.size());
  if (k >= n)
    throw InvalidInput("laplaceBasis: " + std::to_string(k) + " eigenpairs need more than " + std::to_string(n) +
                       " vertices");
  Mesh::Vertices V(n, 3);
  for (int i = 0; i < n; ++i) V.row(i) = mesh.vertices().row(original[static_cast<std::size_t>(i)]);
  Mesh::Faces F(mesh.numFaces(), 3);
  for (int f = 0; f < mesh.numFaces(); ++f)
    for (int c = 0; c < 3; ++c) F(f, c) = compact[static_cast<std::size_t>(mesh.faces()(f, c))];
  const Mesh used(std::move(V), std::move(F));
  const CotanLaplacian lap = mollifiedCotanLaplacian(used, options.mollifyFactor, "laplaceBasis", control);
  const double area = lap.intrinsicAreas.sum();
  if (!(area > 0.0)) throw InvalidInput("laplaceBasis: the mesh has no area");
  // Unit area: the cotangent stiffness is scale-free, the mass scales with the area.
  const Eigen::VectorXd mass = lap.mass / area;

  ShiftInvertOp op(lap.stiffness, mass);
  DiagonalMassOp bop(mass);
  const Eigen::Index ncv = std::min<Eigen::Index>(n, std::max(3 * k, 20));
  Spectra::SymGEigsShiftSolver<ShiftInvertOp, DiagonalMassOp, Spectra::GEigsMode::ShiftInvert> solver(op, bop, k, ncv,
                                                                                                      options.shift);
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10, Spectra::SortRule::SmallestAlge);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw SolverError("laplaceBasis: the eigensolver did not converge (" + std::to_string(k) + " eigenpairs, " +
                      std::to_string(n) + " vertices)");
  control.throwIfCancelled();

  LaplaceBasis b;
  b.eigenvalues = solver.eigenvalues().cwiseMax(0.0);
  const Eigen::MatrixXd vectors = solver.eigenvectors();
  // Deterministic signs: each eigenvector's entry of largest magnitude is positive.
  b.eigenvectors = Eigen::MatrixXd::Zero(mesh.numVertices(), k);
  b.mass = Eigen::VectorXd::Zero(mesh.numVertices());
  for (int j = 0; j < k; ++j) {
    Eigen::Index at = 0;
    vectors.col(j).cwiseAbs().maxCoeff(&at);
    const double sign = vectors(at, j) < 0.0 ? -1.0 : 1.0;
    for (int i = 0; i < n; ++i) b.eigenvectors(original[static_cast<std::size_t>(i)], j) = sign * vectors(i, j);
  }
  for (int i = 0; i < n; ++i) b.mass[original[static_cast<std::size_t>(i)]] = mass[i];
  return b;
}

Eigen::MatrixXd waveKernelSignature(const LaplaceBasis& basis, int numEnergies, double widthFactor) {
  const Eigen::Index k = basis.eigenvalues.size();
  if (k < 2 || basis.eigenvectors.cols() != k) throw InvalidInput("waveKernelSignature: needs >= 2 eigenpairs");
  if (numEnergies < 2 || !(widthFactor > 0.0)) throw InvalidInput("waveKernelSignature: bad energies or width");
  Eigen::VectorXd logE(k - 1);
  for (Eigen::Index j = 1; j < k; ++j) logE[j - 1] = std::log(std::max(basis.eigenvalues[j], 1e-8));
  const double lo = logE[0], hi = logE[k - 2];
  const double stepE = (hi - lo) / (numEnergies - 1);
  // A flat spectrum (every non-zero eigenvalue equal) still gets a positive width.
  const double sigma = widthFactor * (stepE > 0.0 ? stepE : 1.0);
  Eigen::MatrixXd weight(k - 1, numEnergies);
  for (int e = 0; e < numEnergies; ++e) {
    const double energy = lo + e * stepE;
    for (Eigen::Index j = 0; j < k - 1; ++j) {
      const double d = energy - logE[j];
      weight(j, e) = std::exp(-d * d / (2.0 * sigma * sigma));
    }
    weight.col(e) /= weight.col(e).sum();
  }
  Eigen::MatrixXd D = basis.eigenvectors.rightCols(k - 1).array().square().matrix() * weight;
  for (int e = 0; e < numEnergies; ++e) {
    const double norm = D.col(e).norm();
    if (norm > 0.0) D.col(e) /= norm;
  }
  return D;
}

FaceSample evenFaceSample(const Mesh& mesh, int count) {
  if (count < 1) throw InvalidInput("evenFaceSample: count must be >= 1");
  if (!mesh.hasSurface()) throw InvalidInput("evenFaceSample: the mesh has no faces of positive area");
  const int F = mesh.numFaces();
  const int m = std::min(count, F);
  const Mesh::Vertices& c = mesh.faceCentroids();
  const Eigen::VectorXd& area = mesh.faceAreas();
  const Eigen::RowVector3d centre = (area.asDiagonal() * c).colwise().sum() / area.sum();
  // Farthest-point sampling; nearest[f] is the sample (order of choice) nearest to face f so far.
  std::vector<double> dist(static_cast<std::size_t>(F));
  for (int f = 0; f < F; ++f) dist[static_cast<std::size_t>(f)] = (c.row(f) - centre).squaredNorm();
  std::vector<int> nearest(static_cast<std::size_t>(F), 0);
  std::vector<int> chosen;
  chosen.reserve(static_cast<std::size_t>(m));
  for (int r = 0; r < m; ++r) {
    // max_element keeps the first of equal values: ties go to the lower face id.
    const int next = static_cast<int>(std::max_element(dist.begin(), dist.end()) - dist.begin());
    chosen.push_back(next);
    for (int f = 0; f < F; ++f) {
      const double d = (c.row(f) - c.row(next)).squaredNorm();
      // The first sample replaces the distances to the centre; a later one only the distances it makes strictly
      // smaller, so a face as near to two samples stays with the earlier one.
      if (r == 0 || d < dist[static_cast<std::size_t>(f)]) {
        dist[static_cast<std::size_t>(f)] = d;
        nearest[static_cast<std::size_t>(f)] = r;
      }
    }
    dist[static_cast<std::size_t>(next)] = -1.0;  // never chosen twice, even when every distance left is 0
  }
  std::vector<double> cell(static_cast<std::size_t>(m), 0.0);
  for (int f = 0; f < F; ++f) cell[static_cast<std::size_t>(nearest[static_cast<std::size_t>(f)])] += area[f];
  std::vector<int> order(static_cast<std::size_t>(m));
  for (int r = 0; r < m; ++r) order[static_cast<std::size_t>(r)] = r;
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return chosen[static_cast<std::size_t>(a)] < chosen[static_cast<std::size_t>(b)]; });
  FaceSample out;
  out.weights.resize(m);
  for (int r = 0; r < m; ++r) {
    const std::size_t from = static_cast<std::size_t>(order[static_cast<std::size_t>(r)]);
    out.faces.push_back(chosen[from]);
    out.weights[r] = cell[from] / mesh.totalArea();
  }
  return out;
}

SpectralShape spectralShapeAtFaces(const Mesh& mesh, const LaplaceBasis& basis, const Eigen::MatrixXd& probes,
                                   const std::vector<int>& sampleFaces) {
  return spectralShapeAtFaces(mesh, basis, probes, sampleFaces, sampleFaceWeights(mesh, sampleFaces));
}

SpectralShape spectralShapeAtFaces(const Mesh& mesh, const LaplaceBasis& basis, const Eigen::MatrixXd& probes,
                                   const std::vector<int>& sampleFaces, const Eigen::VectorXd& weights) {
  if (basis.eigenvectors.rows() != mesh.numVertices() || probes.rows() != mesh.numVertices())
    throw InvalidInput("spectralShapeAtFaces: the basis or the probes do not fit the mesh");
  if (sampleFaces.empty()) throw InvalidInput("spectralShapeAtFaces: no sample faces");
  if (weights.size() != static_cast<Eigen::Index>(sampleFaces.size()) || !(weights.minCoeff() >= 0.0) ||
      !(weights.sum() > 0.0))
    throw InvalidInput("spectralShapeAtFaces: one weight >= 0 per sample face, with a positive sum");
  for (int f : sampleFaces)
    if (f < 0 || f >= mesh.numFaces()) throw InvalidInput("spectralShapeAtFaces: sample face out of range");
  SpectralShape s;
  s.eigenvalues = basis.eigenvalues;
  s.probes = basis.eigenvectors.transpose() * basis.mass.asDiagonal() * probes;
  const Eigen::Index k = basis.eigenvectors.cols();
  s.pointWeights = weights / weights.sum();
  s.points.resize(static_cast<Eigen::Index>(sampleFaces.size()), k);
  for (std::size_t r = 0; r < sampleFaces.size(); ++r) {
    const auto corners = mesh.faces().row(sampleFaces[r]);
    s.points.row(static_cast<Eigen::Index>(r)) =
        (basis.eigenvectors.row(corners[0]) + basis.eigenvectors.row(corners[1]) + basis.eigenvectors.row(corners[2])) /
        3.0;
  }
  return s;
}

Eigen::VectorXd sampleFaceWeights(const Mesh& mesh, const std::vector<int>& sampleFaces) {
  if (sampleFaces.empty()) throw InvalidInput("sampleFaceWeights: no sample faces");
  Eigen::VectorXd w(static_cast<Eigen::Index>(sampleFaces.size()));
  for (std::size_t r = 0; r < sampleFaces.size(); ++r) {
    const int f = sampleFaces[r];
    if (f < 0 || f >= mesh.numFaces()) throw InvalidInput("sampleFaceWeights: sample face out of range");
    w[static_cast<Eigen::Index>(r)] = mesh.faceAreas()[f];
  }
  const double total = w.sum();
  if (!(total > 0.0)) throw InvalidInput("sampleFaceWeights: the sample faces have no area");
  return w / total;
}

FunctionalMapResult functionalMap(const SpectralShape& source, const SpectralShape& target,
                                  const FunctionalMapOptions& options) {
  const int k0 = options.initialSize, kmax = options.finalSize;
  if (k0 < 1 || kmax < k0 || options.step < 1 || !(options.commutativityWeight >= 0.0))
    throw InvalidInput("functionalMap: bad sizes or weight");
  for (const SpectralShape* s : {&source, &target})
    if (s->eigenvalues.size() < kmax || s->points.cols() != s->eigenvalues.size() ||
        s->probes.rows() != s->eigenvalues.size() || s->points.rows() != s->pointWeights.size() || s->points.rows() < 1)
      throw InvalidInput("functionalMap: a shape has fewer than " + std::to_string(kmax) +
                         " eigenpairs or inconsistent sizes");
  if (source.probes.cols() != target.probes.cols()) throw InvalidInput("functionalMap: different probe functions");
  if (kmax > k0 && target.points.rows() < kmax)
    throw InvalidInput("functionalMap: ZoomOut to " + std::to_string(kmax) +
                       " needs at least as many target samples (" + std::to_string(target.points.rows()) + ")");

  // Row r of C: argmin |c A_s - A_t(r)|^2 + w sum_c (lambda_s(c) - lambda_t(r))^2 c_c^2.
  const Eigen::MatrixXd As = source.probes.topRows(k0), At = target.probes.topRows(k0);
  const Eigen::MatrixXd G = As * As.transpose();
  Eigen::MatrixXd C(k0, k0);
  for (int r = 0; r < k0; ++r) {
    Eigen::MatrixXd system = G;
    for (int c = 0; c < k0; ++c) {
      const double d = source.eigenvalues[c] - target.eigenvalues[r];
      system(c, c) += options.commutativityWeight * d * d;
    }
    C.row(r) = system.ldlt().solve(As * At.row(r).transpose()).transpose();
  }
  // ZoomOut: the point map at the current size, then the projection at the next.
  int k = k0;
  FunctionalMapResult result;
  while (true) {
    result.targetToSource = nearestRows(source.points.leftCols(k) * C.transpose(), target.points.leftCols(k));
    if (k == kmax) break;
    k = std::min(k + options.step, kmax);
    Eigen::MatrixXd pulled(target.points.rows(), k);
    for (Eigen::Index q = 0; q < target.points.rows(); ++q)
      pulled.row(q) = source.points.row(result.targetToSource[static_cast<std::size_t>(q)]).head(k);
    // C = Phi_t^+ Pi Phi_s with the weighted pseudo-inverse of the sampled basis (Melzi et al. 2019, eq. 8): with
    // all vertices and the mass as weights this is Phi_t^T M Pi Phi_s; on samples the plain product would not give
    // the identity even for the identity map, as the sampled basis is not exactly orthonormal.
    const Eigen::MatrixXd weighted = target.points.leftCols(k).transpose() * target.pointWeights.asDiagonal();
    C = (weighted * target.points.leftCols(k)).ldlt().solve(weighted * pulled);
  }
  result.C = C;
  std::vector<char> hit(static_cast<std::size_t>(source.points.rows()), 0);
  for (int p : result.targetToSource) hit[static_cast<std::size_t>(p)] = 1;
  double covered = 0.0;
  for (Eigen::Index p = 0; p < source.points.rows(); ++p)
    if (hit[static_cast<std::size_t>(p)]) covered += source.pointWeights[p];
  result.coverage = covered / source.pointWeights.sum();
  return result;
}

}  // namespace partscope
