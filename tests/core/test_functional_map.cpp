// Tests of core/geometry/functional_map: the Laplace-Beltrami spectrum of a sphere scaled to unit area against
// the analytic l(l + 1) / R^2 with its multiplicities 1, 3, 5, and the basis mass-orthonormal; vertices of no
// face left out and connected components counted by zero eigenvalues; the wave kernel signature unchanged by a
// rigid motion; a map from an asymmetric shape to a turned copy with its vertices and faces renumbered sends
// almost every sample to its own counterpart (and the map after ZoomOut does better than the least squares
// alone); the even draw of sample faces (all faces when they are fewer, one per far component with its area,
// spread by extent and not by face count on a rectangle meshed 16 times finer on one half, deterministic) and given
// sample weights; bad input.
#include <QtTest>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <numeric>
#include <random>

#include "geometry/functional_map.h"
#include "test_meshes.h"
#include "util/errors.h"

using namespace partscope;
using namespace partscope::test;

namespace {

// A sphere with four bumps of different heights in directions with no symmetry: no isometry maps it onto itself
// but the identity, so a correct map from it to a copy is the identity.
Mesh bumpySphere(int levels) {
  const Mesh s = icosphere(levels);
  const std::array<Eigen::Vector3d, 4> at = {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0.2).normalized(),
                                             Eigen::Vector3d(-0.6, -0.3, 0.75).normalized(),
                                             Eigen::Vector3d(0.1, -0.9, -0.4).normalized()};
  const std::array<double, 4> height = {0.9, 0.65, 0.45, 0.3};
  Mesh::Vertices V = s.vertices();
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    const Eigen::Vector3d p = V.row(i).transpose();
    double r = 1.0;
    for (int b = 0; b < 4; ++b) r += height[b] * std::exp(-(p - at[b]).squaredNorm() / 0.15);
    V.row(i) *= r;
  }
  return Mesh(V, s.faces(), {}, "bumpy");
}

// m turned by a rotation, with vertex ids and face ids renumbered by fixed permutations; newFace[f] is the id face
// f of m gets.
Mesh renumbered(const Mesh& m, std::vector<int>& newFace, double stretch = 1.0) {
  std::mt19937 rng(5);
  std::vector<int> newVertex(static_cast<std::size_t>(m.numVertices()));
  std::iota(newVertex.begin(), newVertex.end(), 0);
  std::shuffle(newVertex.begin(), newVertex.end(), rng);
  newFace.resize(static_cast<std::size_t>(m.numFaces()));
  std::iota(newFace.begin(), newFace.end(), 0);
  std::shuffle(newFace.begin(), newFace.end(), rng);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  Mesh::Vertices V(m.numVertices(), 3);
  for (int v = 0; v < m.numVertices(); ++v) {
    Eigen::Vector3d p = m.vertex(v);
    p.x() *= stretch;
    V.row(newVertex[v]) = (R * p).transpose();
  }
  Mesh::Faces F(m.numFaces(), 3);
  for (int f = 0; f < m.numFaces(); ++f)
    for (int c = 0; c < 3; ++c) F(newFace[f], c) = newVertex[m.faces()(f, c)];
  return Mesh(std::move(V), std::move(F), {}, "renumbered");
}

struct MapShares {
  double zoomed = 0.0;    // share of the target samples mapped to their own counterpart, after ZoomOut
  double fitted = 0.0;    // the same for the least squares alone (k = 20)
  double coverage = 0.0;  // of the ZoomOut map
  double diagonal = 0.0;  // smallest |C_jj| of the first 10
};

// Maps 500 faces of a onto their counterparts in b (face f of a is face newFace[f] of b); a target sample is
// placed when it goes to a source sample within 0.05 of its own counterpart on a (samples are about 0.2 apart).
MapShares mapShares(const Mesh& a, const Mesh& b, const std::vector<int>& newFace) {
  const LaplaceBasis ba = laplaceBasis(a), bb = laplaceBasis(b);
  std::vector<int> samplesA, samplesB;
  std::mt19937 rng(3);
  for (int s = 0; s < 500; ++s) {
    const int f = static_cast<int>(rng() % static_cast<unsigned>(a.numFaces()));
    samplesA.push_back(f);
    samplesB.push_back(newFace[static_cast<std::size_t>(f)]);
  }
  const SpectralShape sa = spectralShapeAtFaces(a, ba, waveKernelSignature(ba), samplesA);
  const SpectralShape sb = spectralShapeAtFaces(b, bb, waveKernelSignature(bb), samplesB);
  auto share = [&](const FunctionalMapResult& r) {
    int placed = 0;
    for (std::size_t s = 0; s < samplesB.size(); ++s) {
      const Eigen::Vector3d p = a.faceCentroids().row(samplesA[static_cast<std::size_t>(r.targetToSource[s])]);
      const Eigen::Vector3d q = a.faceCentroids().row(samplesA[s]);
      if ((p - q).norm() < 0.05) ++placed;
    }
    return static_cast<double>(placed) / static_cast<double>(samplesB.size());
  };
  const FunctionalMapResult zoomed = functionalMap(sa, sb);
  FunctionalMapOptions plain;
  plain.finalSize = plain.initialSize;
  MapShares m;
  m.zoomed = share(zoomed);
  m.fitted = share(functionalMap(sa, sb, plain));
  m.coverage = zoomed.coverage;
  m.diagonal = zoomed.C.topLeftCorner(10, 10).diagonal().cwiseAbs().minCoeff();
  return m;
}

}  // namespace

class TestFunctionalMap : public QObject {
  Q_OBJECT

 private slots:
  void sphereSpectrum() {
    // Unit area: 4 pi R^2 = 1, so lambda_l = l (l + 1) / R^2 = 4 pi l (l + 1), with multiplicity 2l + 1.
    // 5120 faces; the radius must not matter. Every vertex is moved along its radius by up to 0.1%: the icosphere's
    // exact symmetries make some eigenvalues exactly equal, and a Lanczos solver may return fewer copies of such
    // an eigenvalue than its multiplicity (seen here without the jitter: 6 of the 7 of l = 3 at k = 17).
    const Mesh round = icosphere(4, 3.0);
    Mesh::Vertices V = round.vertices();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> jitter(-1e-3, 1e-3);
    for (Eigen::Index i = 0; i < V.rows(); ++i) V.row(i) *= 1.0 + jitter(rng);
    const Mesh sphere(V, round.faces());
    LaplaceBasisOptions o;
    o.numEigenpairs = 17;
    const LaplaceBasis b = laplaceBasis(sphere, o);
    QCOMPARE(b.eigenvalues.size(), Eigen::Index(17));
    QVERIFY(std::abs(b.eigenvalues[0]) < 1e-6);
    int index = 1;
    for (int l = 1; l <= 3; ++l) {
      const double expected = 4.0 * M_PI * l * (l + 1);
      for (int m = 0; m < 2 * l + 1; ++m, ++index)
        QVERIFY2(std::abs(b.eigenvalues[index] - expected) < 0.01 * expected,
                 qPrintable(QString("lambda_%1 = %2, expected %3").arg(index).arg(b.eigenvalues[index]).arg(expected)));
    }
    const double l4 = 4.0 * M_PI * 20;  // l = 4 next
    QVERIFY2(std::abs(b.eigenvalues[index] - l4) < 0.01 * l4, qPrintable(QString::number(b.eigenvalues[index])));
    const Eigen::MatrixXd gram = b.eigenvectors.transpose() * b.mass.asDiagonal() * b.eigenvectors;
    QVERIFY((gram - Eigen::MatrixXd::Identity(17, 17)).cwiseAbs().maxCoeff() < 1e-8);
    QVERIFY(std::abs(b.mass.sum() - 1.0) < 1e-9);
  }

  void unusedVerticesAndComponents() {
    const Mesh one = icosphere(2);
    const Mesh other = icosphere(2, 1.0, Eigen::Vector3d(5, 0, 0));
    // Two spheres side by side, and a vertex that no face uses.
    Mesh::Vertices V(one.numVertices() * 2 + 1, 3);
    V << one.vertices(), other.vertices(), Eigen::RowVector3d(9, 9, 9);
    Mesh::Faces F(one.numFaces() * 2, 3);
    F << one.faces(), (other.faces().array() + one.numVertices()).matrix();
    const Mesh two(V, F);
    LaplaceBasisOptions o;
    o.numEigenpairs = 8;
    const LaplaceBasis b = laplaceBasis(two, o);
    QVERIFY(b.eigenvalues[0] < 1e-6 && b.eigenvalues[1] < 1e-6);  // one zero eigenvalue per component
    QVERIFY(b.eigenvalues[2] > 1.0);                              // and no third: the lone vertex is left out
    QCOMPARE(b.eigenvectors.row(two.numVertices() - 1).norm(), 0.0);
    QCOMPARE(b.mass[two.numVertices() - 1], 0.0);
    // Each sphere has half the area: its first non-zero eigenvalue is that of a sphere of area 1/2, 2 x 8 pi.
    QVERIFY(std::abs(b.eigenvalues[2] - 16.0 * M_PI) < 0.02 * 16.0 * M_PI);
  }

  void mapToARenumberedCopy() {
    const Mesh a = bumpySphere(4);
    std::vector<int> newFace;
    const Mesh b = renumbered(a, newFace);
    const LaplaceBasis ba = laplaceBasis(a), bb = laplaceBasis(b);
    for (int j = 0; j < 60; ++j)
      QVERIFY(std::abs(ba.eigenvalues[j] - bb.eigenvalues[j]) < 1e-6 * (1 + ba.eigenvalues[j]));
    const Eigen::MatrixXd wa = waveKernelSignature(ba), wb = waveKernelSignature(bb);
    // The signature is intrinsic: a vertex and its renumbered copy have the same one.
    double worst = 0.0;
    for (int f = 0; f < a.numFaces(); ++f)
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, (wa.row(a.faces()(f, c)) - wb.row(b.faces()(newFace[f], c))).norm());
    QVERIFY2(worst < 1e-6, qPrintable(QString::number(worst)));

    const MapShares shares = mapShares(a, b, newFace);
    qInfo("copy: in place %.3f after ZoomOut, %.3f by the least squares alone; coverage %.3f", shares.zoomed,
          shares.fitted, shares.coverage);
    QVERIFY2(shares.zoomed > 0.98, qPrintable(QString("ZoomOut: %1 of the samples in place").arg(shares.zoomed)));
    QVERIFY(shares.coverage > 0.9 && shares.coverage <= 1.0);
    // A map onto a copy is the identity up to the signs of the basis (fixed the same way on both).
    QVERIFY(shares.diagonal > 0.8);
  }

  void mapToAStretchedCopy() {
    // Stretched by 15% along x: no longer an isometry. The least squares alone places 14% of the samples (seen);
    // ZoomOut must place almost all of them (99.6% seen). At 30% both fail (2% and 1%): a map this simple needs
    // shapes that are close to isometric, as the classes of labeledDb mostly are.
    const Mesh a = bumpySphere(4);
    std::vector<int> newFace;
    const Mesh b = renumbered(a, newFace, 1.15);
    const MapShares shares = mapShares(a, b, newFace);
    qInfo("stretched: in place %.3f after ZoomOut, %.3f by the least squares alone; coverage %.3f", shares.zoomed,
          shares.fitted, shares.coverage);
    QVERIFY2(shares.zoomed > 0.95, qPrintable(QString::number(shares.zoomed)));
    QVERIFY(shares.coverage > 0.9);
    QVERIFY2(shares.zoomed > shares.fitted,
             qPrintable(QString("ZoomOut %1 against the least squares %2").arg(shares.zoomed).arg(shares.fitted)));
  }

  void evenSampleOfFewFaces() {
    const Mesh grid = planeGrid(3);  // 18 faces of equal area
    const FaceSample all = evenFaceSample(grid, 100);
    std::vector<int> ids(18);
    std::iota(ids.begin(), ids.end(), 0);
    QCOMPARE(all.faces, ids);
    for (Eigen::Index r = 0; r < all.weights.size(); ++r) QVERIFY(std::abs(all.weights[r] - 1.0 / 18.0) < 1e-12);
  }

  void evenSampleOfFarComponents() {
    // Two spheres 100 apart, radii 1 and 2: two samples fall one on each, each weighing its sphere's area.
    const Mesh a = icosphere(2, 1.0), b = icosphere(2, 2.0);
    const Mesh both = joinedMeshes(a, movedMesh(b, Eigen::Matrix3d::Identity(), Eigen::Vector3d(100, 0, 0)), "joined");
    const FaceSample two = evenFaceSample(both, 2);
    QCOMPARE(two.faces.size(), std::size_t(2));
    QVERIFY(two.faces[0] < a.numFaces() && two.faces[1] >= a.numFaces());
    const double shareA = a.totalArea() / both.totalArea();
    QVERIFY(std::abs(two.weights[0] - shareA) < 1e-12);
    QVERIFY(std::abs(two.weights[1] - (1.0 - shareA)) < 1e-12);
  }

  void evenSampleFollowsExtentNotFaceCount() {
    // [0, 2] x [0, 1]: the left unit square in 40 x 40 squares (3200 faces), the right one in 10 x 10 (200). A
    // random draw of 64 faces would put about 60 on the left; the even draw puts about half on each, and its
    // Voronoi weights give each half about half the area.
    const Mesh rect = joinedMeshes(
        gridMesh(40, 40, 1.0, 1.0),
        movedMesh(gridMesh(10, 10, 1.0, 1.0), Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 0, 0)), "joined");
    const FaceSample s = evenFaceSample(rect, 64);
    QCOMPARE(s.faces.size(), std::size_t(64));
    QVERIFY(std::is_sorted(s.faces.begin(), s.faces.end()));
    QVERIFY(std::adjacent_find(s.faces.begin(), s.faces.end()) == s.faces.end());
    int left = 0;
    double leftWeight = 0.0;
    for (std::size_t r = 0; r < s.faces.size(); ++r)
      if (s.faces[r] < 3200) {
        ++left;
        leftWeight += s.weights[static_cast<Eigen::Index>(r)];
      }
    qInfo("even draw: %d of 64 samples on the finely meshed half, its weight %.3f", left, leftWeight);
    QVERIFY2(left >= 24 && left <= 40, qPrintable(QString("%1 of 64 samples on the finely meshed half").arg(left)));
    QVERIFY2(std::abs(leftWeight - 0.5) < 0.08, qPrintable(QString::number(leftWeight)));
    QVERIFY(std::abs(s.weights.sum() - 1.0) < 1e-12);
    QVERIFY(s.weights.minCoeff() > 0.0);
    const FaceSample again = evenFaceSample(rect, 64);
    QCOMPARE(again.faces, s.faces);
    QCOMPARE(again.weights, s.weights);
  }

  void badInput() {
    const Mesh sphere = icosphere(1);  // 42 vertices
    QVERIFY_THROWS_EXCEPTION(InvalidInput, evenFaceSample(sphere, 0));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, evenFaceSample(Mesh(), 10));
    LaplaceBasisOptions o;
    o.numEigenpairs = 42;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, laplaceBasis(sphere, o));
    o.numEigenpairs = 1;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, laplaceBasis(sphere, o));
    o.numEigenpairs = 8;
    o.shift = 0.0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, laplaceBasis(sphere, o));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, laplaceBasis(Mesh()));
    o.shift = -1e-4;
    const LaplaceBasis b = laplaceBasis(sphere, o);
    const Eigen::MatrixXd w = waveKernelSignature(b, 10);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, spectralShapeAtFaces(sphere, b, w, {}));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, spectralShapeAtFaces(sphere, b, w, {sphere.numFaces()}));
    const SpectralShape s = spectralShapeAtFaces(sphere, b, w, {0, 1, 2});
    const SpectralShape given = spectralShapeAtFaces(sphere, b, w, {0, 1, 2}, Eigen::Vector3d(2, 2, 4));
    QVERIFY((given.pointWeights - Eigen::Vector3d(0.25, 0.25, 0.5)).norm() < 1e-15);
    QCOMPARE(given.points, s.points);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, spectralShapeAtFaces(sphere, b, w, {0, 1, 2}, Eigen::Vector2d(1, 1)));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, spectralShapeAtFaces(sphere, b, w, {0, 1, 2}, Eigen::Vector3d(1, -1, 1)));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, spectralShapeAtFaces(sphere, b, w, {0, 1, 2}, Eigen::Vector3d::Zero()));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, spectralShapeAtFaces(sphere, b, w, {0, 1, 99}, Eigen::Vector3d(1, 1, 1)));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, functionalMap(s, s));  // 8 eigenpairs, the default asks 60
    FunctionalMapOptions fo;
    fo.initialSize = 4;
    fo.finalSize = 8;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, functionalMap(s, s, fo));  // 3 samples cannot carry 8 functions
    const SpectralShape ten = spectralShapeAtFaces(sphere, b, w, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9});
    const FunctionalMapResult self = functionalMap(ten, ten, fo);
    QCOMPARE(self.targetToSource.size(), std::size_t(10));
    fo.finalSize = fo.initialSize = 3;
    QCOMPARE(functionalMap(s, s, fo).C.rows(), Eigen::Index(3));  // no ZoomOut: the least squares alone
    fo.step = 0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, functionalMap(s, s, fo));
  }
};

QTEST_APPLESS_MAIN(TestFunctionalMap)
#include "test_functional_map.moc"
