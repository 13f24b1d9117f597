// Co-segmentation learning units with analytic answers: 1-D EMD, mean-shift, diffusion maps
// (eq. 4.4-4.6), centroid-linkage clustering, Gaussian EM and class posteriors (eq. 4.7-4.8), and the
// weighted principal components the rich class models use.
#include <QtTest>
#include <cmath>
#include <random>

#include "learning/clustering.h"
#include "learning/diffusion_map.h"
#include "learning/emd.h"
#include "learning/gaussian_model.h"
#include "learning/kmeans.h"
#include "learning/label_sync.h"
#include "learning/mean_shift.h"
#include "learning/principal_components.h"
#include "learning/subspace_affinity.h"
#include "util/errors.h"

using namespace partscope;

namespace {
// Three tight blobs in 3-D at known centres.
Eigen::MatrixXd blobs(int perBlob, std::uint64_t seed, std::vector<int>* truth) {
  const Eigen::Vector3d c[3] = {{0, 0, 0}, {10, 0, 0}, {0, 10, 5}};
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 0.3);
  Eigen::MatrixXd X(3 * perBlob, 3);
  truth->clear();
  for (int b = 0; b < 3; ++b)
    for (int i = 0; i < perBlob; ++i) {
      X.row(b * perBlob + i) = (c[b] + Eigen::Vector3d(g(rng), g(rng), g(rng))).transpose();
      truth->push_back(b);
    }
  return X;
}
// |x_i - x_j| of points on a line.
Eigen::MatrixXd absDist(const Eigen::VectorXd& x) {
  Eigen::MatrixXd d(x.size(), x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i)
    for (Eigen::Index j = 0; j < x.size(); ++j) d(i, j) = std::abs(x[i] - x[j]);
  return d;
}
bool samePartition(const std::vector<int>& a, const std::vector<int>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = i + 1; j < a.size(); ++j)
      if ((a[i] == a[j]) != (b[i] == b[j])) return false;
  return true;
}
}  // namespace

class TestCosegLearning : public QObject {
  Q_OBJECT
 private slots:
  // ---- EMD ----
  void emdAnalytic() {
    Eigen::VectorXd a = Eigen::VectorXd::Zero(5), b = Eigen::VectorXd::Zero(5);
    a[0] = 1.0;
    b[3] = 2.0;  // mass is normalised
    QCOMPARE(earthMoversDistance1D(a, b, 0.25), 3 * 0.25);
    QCOMPARE(earthMoversDistance1D(a, a), 0.0);
    // Half the mass moves 2 bins, half stays: 1.
    Eigen::VectorXd c = Eigen::VectorXd::Zero(5);
    c[0] = 0.5;
    c[2] = 0.5;
    QCOMPARE(earthMoversDistance1D(a, c), 1.0);
    QCOMPARE(earthMoversDistance1D(c, a), 1.0);  // symmetric
    QVERIFY_THROWS_EXCEPTION(InvalidInput, earthMoversDistance1D(a, Eigen::VectorXd::Zero(4)));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, earthMoversDistance1D(a, -a));
  }

  // ---- mean-shift ----
  void meanShiftFindsBlobs() {
    std::vector<int> truth;
    const Eigen::MatrixXd X = blobs(400, 7, &truth);
    MeanShiftOptions o;
    o.bandwidthFraction = 0.15;
    const MeanShiftResult r = meanShift(X, {}, o);
    QCOMPARE(r.modes.rows(), Eigen::Index(3));
    QVERIFY(samePartition(r.labels, truth));
    // Modes near the blob centres (flat kernel over a symmetric blob: the mean).
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d m = r.modes.row(k).transpose();
      const double best =
          std::min({m.norm(), (m - Eigen::Vector3d(10, 0, 0)).norm(), (m - Eigen::Vector3d(0, 10, 5)).norm()});
      QVERIFY2(best < 0.3, qPrintable(QString::number(best)));
    }
    QCOMPARE(r.modeWeight[0] + r.modeWeight[1] + r.modeWeight[2], 1200.0);
    QVERIFY(r.numBins < 1200);  // binning did reduce the work
  }
  void meanShiftWeightsAndDeterminism() {
    std::vector<int> truth;
    Eigen::MatrixXd X = blobs(200, 3, &truth);
    Eigen::VectorXd w = Eigen::VectorXd::Ones(X.rows());
    w.segment(400, 200).setConstant(5.0);
    const MeanShiftResult a = meanShift(X, w), b = meanShift(X, w);
    QCOMPARE(a.labels, b.labels);
    // Modes ordered by weight: the heavy blob first.
    QCOMPARE(a.modeWeight[0], 1000.0);
    QCOMPARE(a.labels[450], 0);
  }
  void meanShiftMergesModesWithinTolerance() {
    // Two blobs 1.0 apart with explicit bandwidth 2: one mode (their union is unimodal at this
    // bandwidth); with bandwidth 0.3 and no merging they are two.
    Eigen::MatrixXd X(200, 1);
    for (int i = 0; i < 100; ++i) {
      X(i, 0) = 0.0 + 0.001 * i;
      X(100 + i, 0) = 1.0 + 0.001 * i;
    }
    MeanShiftOptions o;
    o.bandwidth = Eigen::VectorXd::Constant(1, 2.0);
    QCOMPARE(meanShift(X, {}, o).modes.rows(), Eigen::Index(1));
    o.bandwidth = Eigen::VectorXd::Constant(1, 0.3);
    o.mergeTolerance = 0.1;
    QCOMPARE(meanShift(X, {}, o).modes.rows(), Eigen::Index(2));
    o.mergeTolerance = 5.0;  // 5 bandwidths = 1.5 > 1.0 apart
    QCOMPARE(meanShift(X, {}, o).modes.rows(), Eigen::Index(1));
  }
  void meanShiftBadInput() {
    Eigen::MatrixXd X(2, 2);
    X << 0, 1, 2, std::nan("");
    QVERIFY_THROWS_EXCEPTION(InvalidInput, meanShift(X));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, meanShift(Eigen::MatrixXd(0, 3)));
    X(1, 1) = 0;
    MeanShiftOptions o;
    o.bandwidthFraction = 0.0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, meanShift(X, {}, o));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, meanShift(X, Eigen::VectorXd::Ones(3)));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, meanShift(X, Eigen::Vector2d(1.0, -1.0)));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, meanShift(X, Eigen::Vector2d(1.0, std::nan(""))));
    auto rejects = [&](auto change) {
      MeanShiftOptions bad;
      change(bad);
      try {
        meanShift(X, {}, bad);
      } catch (const InvalidInput&) {
        return true;
      }
      return false;
    };
    QVERIFY(rejects([](MeanShiftOptions& b) { b.binFraction = 0.0; }));
    QVERIFY(rejects([](MeanShiftOptions& b) { b.binFraction = 1.5; }));
    QVERIFY(rejects([](MeanShiftOptions& b) { b.maxIterations = 0; }));
    QVERIFY(rejects([](MeanShiftOptions& b) { b.convergence = 0.0; }));
    QVERIFY(rejects([](MeanShiftOptions& b) { b.mergeTolerance = -1.0; }));
    QVERIFY(rejects([](MeanShiftOptions& b) { b.bandwidth = Eigen::Vector3d::Ones(); }));     // one per dimension
    QVERIFY(rejects([](MeanShiftOptions& b) { b.bandwidth = Eigen::Vector2d(1.0, 0.0); }));   // positive
    QVERIFY(!rejects([](MeanShiftOptions& b) { b.bandwidth = Eigen::Vector2d(1.0, 0.5); }));  // a valid explicit one
  }

  // ---- diffusion maps ----
  void diffusionMapCompleteGraphSpectrum() {
    // All dissimilarities equal: W = (1-a) I + a 11^T with a = exp(-D / 2 sigma^2), so M has
    // eigenvalue 1 once and (1-a) / (1 + (n-1) a) with multiplicity n-1.
    const int n = 6;
    Eigen::MatrixXd D = Eigen::MatrixXd::Constant(n, n, 0.8);
    D.diagonal().setZero();
    DiffusionMapOptions o;
    o.sigma = 0.5;
    const DiffusionMapResult r = diffusionMap(D, o);
    const double a = std::exp(-0.8 / (2 * 0.25));
    QVERIFY(std::abs(r.eigenvalues[0] - 1.0) < 1e-12);
    for (int k = 1; k < n; ++k) QVERIFY(std::abs(r.eigenvalues[k] - (1 - a) / (1 + (n - 1) * a)) < 1e-12);
    QVERIFY(!r.disconnected);
    QCOMPARE(r.sigma, 0.5);
  }
  void diffusionSigmaFromTheData() {
    // sigma^2 = scale x the median over items of the distance to the k-th nearest other item.
    // Points 0, 1, 3, 6, 10: 1st-neighbour distances 1, 1, 2, 3, 4 (median 2); 2nd-neighbour
    // distances 3, 2, 3, 4, 7 (median 3).
    const Eigen::MatrixXd D = absDist(Eigen::Vector<double, 5>(0, 1, 3, 6, 10));
    QCOMPARE(chooseDiffusionSigma(D, 1, 1.0), std::sqrt(2.0));
    QCOMPARE(chooseDiffusionSigma(D, 1, 4.0), std::sqrt(8.0));
    QCOMPARE(chooseDiffusionSigma(D, 2, 4.0), std::sqrt(12.0));
    // k beyond n - 1: the farthest item, 10, 9, 7, 6, 10 (median 9).
    QCOMPARE(chooseDiffusionSigma(D, 10, 1.0), 3.0);
    // The diffusion map records the sigma it chose.
    DiffusionMapOptions o;
    o.sigmaNeighbour = 2;
    o.sigmaScale = 4.0;
    QCOMPARE(diffusionMap(D, o).sigma, std::sqrt(12.0));
    // Duplicates (0, 0, 1, 1, 3): every item but one has a twin, so the median neighbour distance is
    // 0, and the median of the positive dissimilarities (1 x4, 2 x2, 3 x2: the upper median is 2) is used.
    QCOMPARE(chooseDiffusionSigma(absDist(Eigen::Vector<double, 5>(0, 0, 1, 1, 3)), 1, 1.0), std::sqrt(2.0));
    // All items identical: any sigma gives W = 1.
    QCOMPARE(chooseDiffusionSigma(absDist(Eigen::Vector3d(2, 2, 2)), 1, 4.0), 1.0);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, chooseDiffusionSigma(D, 0, 1.0));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, chooseDiffusionSigma(D, 1, 0.0));
  }
  void diffusionMapEigenpairsAndDiffusionDistance() {
    // Random points on a line: check M psi = lambda psi and that the full embedding's Euclidean
    // distance equals the diffusion distance of eq. 4.6 with w(z) = 1 / pi(z).
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0, 3);
    const int n = 12;
    std::vector<double> x(n);
    for (double& v : x) v = u(rng);
    Eigen::MatrixXd D(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) D(i, j) = std::abs(x[i] - x[j]);
    DiffusionMapOptions o;
    o.time = 3;
    o.dimensions = n - 1;
    const DiffusionMapResult r = diffusionMap(D, o);
    Eigen::MatrixXd W = diffusionAffinity(D, r.sigma);
    Eigen::MatrixXd M = W.rowwise().sum().cwiseInverse().asDiagonal() * W;
    for (int k = 0; k < n; ++k)
      QVERIFY((M * r.eigenvectors.col(k) - r.eigenvalues[k] * r.eigenvectors.col(k)).norm() < 1e-9);
    QVERIFY((r.eigenvectors.col(0).array() - r.eigenvectors(0, 0)).abs().maxCoeff() < 1e-9);  // psi_0 constant
    const Eigen::MatrixXd Mt = M * M * M;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double dd = ((Mt.row(i) - Mt.row(j)).array().square() / r.stationary.transpose().array()).sum();
        const double de = (r.coordinates.row(i) - r.coordinates.row(j)).squaredNorm();
        QVERIFY2(std::abs(dd - de) < 1e-9 * std::max(1.0, dd), qPrintable(QString("%1 vs %2").arg(dd).arg(de)));
      }
    // sigma from the data: sigma^2 = median nearest-neighbour dissimilarity.
    std::vector<double> nn(n);
    for (int i = 0; i < n; ++i) {
      nn[i] = 1e300;
      for (int j = 0; j < n; ++j)
        if (j != i) nn[i] = std::min(nn[i], D(i, j));
    }
    std::nth_element(nn.begin(), nn.begin() + n / 2, nn.end());
    QCOMPARE(r.sigma, std::sqrt(nn[n / 2]));
  }
  void diffusionMapDetectsDisconnectedGraph() {
    // Two groups 1e4 apart: affinities underflow to 0 between them.
    const int n = 8;
    Eigen::MatrixXd D(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) D(i, j) = (i == j) ? 0.0 : ((i < 4) == (j < 4) ? 1.0 : 1e4);
    const DiffusionMapResult r = diffusionMap(D);
    QVERIFY(r.disconnected);
    QCOMPARE(r.numNearUnitEigenvalues, 2);
    // Both unit eigenvectors lie in the span of the two group indicators: constant per group.
    for (int i = 1; i < 4; ++i) {
      QVERIFY(std::abs(r.coordinates(i, 0) - r.coordinates(0, 0)) < 1e-9);
      QVERIFY(std::abs(r.coordinates(4 + i, 0) - r.coordinates(4, 0)) < 1e-9);
    }
  }
  void diffusionMapExtraAffinity() {
    // The two groups of the test above, and an added affinity linking item i of the first group to item 4 + i of
    // the second: the graph is connected again, and the added term weighs as much as the kernel's off-diagonal part.
    const int n = 8;
    Eigen::MatrixXd D(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) D(i, j) = (i == j) ? 0.0 : ((i < 4) == (j < 4) ? 1.0 : 1e4);
    Eigen::MatrixXd E = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < 4; ++i) E(i, 4 + i) = E(4 + i, i) = 0.5;
    DiffusionMapOptions o;
    o.extraAffinity = E;
    const DiffusionMapResult r = diffusionMap(D, o);
    QVERIFY(!r.disconnected);
    const Eigen::MatrixXd W = diffusionAffinity(D, r.sigma);
    const double offDiagonal = W.sum() - W.diagonal().sum();  // 24 entries of exp(-1 / (2 sigma^2))
    QVERIFY(std::abs(r.extraAffinityScale - offDiagonal / 4.0) < 1e-12 * offDiagonal);
    QCOMPARE(r.sigma, diffusionMap(D).sigma);  // sigma is still chosen from D alone
    // An all-zero term adds nothing.
    o.extraAffinity = Eigen::MatrixXd::Zero(n, n);
    const DiffusionMapResult z = diffusionMap(D, o);
    QVERIFY(z.disconnected);
    QCOMPARE(z.extraAffinityScale, 0.0);
    QVERIFY(z.eigenvalues.isApprox(diffusionMap(D).eigenvalues));
    // Wrong size, negative, not symmetric, a non-zero diagonal: refused.
    for (int bad = 0; bad < 4; ++bad) {
      Eigen::MatrixXd B = E;
      if (bad == 0) B = Eigen::MatrixXd::Zero(n - 1, n - 1);
      if (bad == 1) B(0, 4) = B(4, 0) = -0.5;
      if (bad == 2) B(0, 5) = 0.1;
      if (bad == 3) B(2, 2) = 1.0;
      o.extraAffinity = B;
      QVERIFY_THROWS_EXCEPTION(InvalidInput, diffusionMap(D, o));
    }
  }
  void diffusionMapBadInput() {
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(3, 3);
    D(0, 1) = 1.0;  // not symmetric
    QVERIFY_THROWS_EXCEPTION(InvalidInput, diffusionMap(D));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, diffusionMap(Eigen::MatrixXd::Zero(1, 1)));
    DiffusionMapOptions o;
    o.dimensions = 3;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, diffusionMap(Eigen::MatrixXd::Zero(3, 3), o));
  }

  // ---- clustering ----
  void centroidLinkageAnalytic() {
    // 1-D points 0, 1, 5, 6, 20: merges (0,1) d=1, (5,6) d=1, {0,1}-{5,6} centroids 0.5 vs 5.5 d=5,
    // then {0,1,5,6} (3) vs 20: d=17.
    Eigen::MatrixXd X(5, 1);
    X << 0, 1, 5, 6, 20;
    AgglomerativeResult r = agglomerativeCentroidClustering(X, 1);
    QCOMPARE(r.mergeDistances, (std::vector<double>{1, 1, 5, 17}));
    r = agglomerativeCentroidClustering(X, 3);
    QCOMPARE(r.labels, (std::vector<int>{0, 0, 1, 1, 2}));
    QCOMPARE(r.sizes, (std::vector<int>{2, 2, 1}));
    QCOMPARE(r.centroids(1, 0), 5.5);
    // Centroid (not single) linkage: 0,1,2 chain vs a point at 3.4; centroid of {0,1,2} is 1,
    // so 3.4 is 2.4 away while its single-link distance would be 1.4.
    Eigen::MatrixXd Y(5, 1);
    Y << 0, 1, 2, 3.4, 10;
    r = agglomerativeCentroidClustering(Y, 2);
    QCOMPARE(r.labels, (std::vector<int>{0, 0, 0, 0, 1}));
    std::vector<int> truth;
    r = agglomerativeCentroidClustering(blobs(30, 2, &truth), 3);
    QVERIFY(samePartition(r.labels, truth));
    // Outlier handling: 0..4 and 10..14 (5 each) plus an outlier at 100. Plain: 2 clusters give
    // {0..14} and {100}; with minClusterSize 2 the outlier joins the nearer group.
    Eigen::MatrixXd Z(11, 1);
    Z << 0, 1, 2, 3, 4, 10, 11, 12, 13, 14, 100;
    r = agglomerativeCentroidClustering(Z, 2);
    QCOMPARE(r.sizes, (std::vector<int>{10, 1}));
    r = agglomerativeCentroidClustering(Z, 2, 2);
    QCOMPARE(r.labels, (std::vector<int>{0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1}));
    QCOMPARE(r.sizes, (std::vector<int>{5, 6}));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, agglomerativeCentroidClustering(Z, 2, 0));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, agglomerativeCentroidClustering(X, 6));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, agglomerativeCentroidClustering(X, 0));
  }

  void centroidLinkageCoverage() {
    // 1-D: four shapes (groups 0-3) with one point near 0 and one near 10 each, and a far pair at
    // 100 from shape 0 alone. Two clusters by plain linkage: the far pair, and everything else.
    Eigen::MatrixXd X(10, 1);
    X << 0.0, 0.1, 0.2, 0.3, 10.0, 10.1, 10.2, 10.3, 100.0, 100.1;
    const std::vector<int> group{0, 1, 2, 3, 0, 1, 2, 3, 0, 0};
    const AgglomerativeResult plain = agglomerativeCentroidClustering(X, 2);
    QCOMPARE(plain.labels, (std::vector<int>{0, 0, 0, 0, 0, 0, 0, 0, 1, 1}));
    // Coverage of 3 shapes: the pair (one shape) is not a part class; the cut with two large clusters
    // is {near 0}, {near 10}, and the pair joins the nearest of them (10).
    const AgglomerativeResult cov = agglomerativeCentroidClustering(X, 2, 1, group, 3);
    QCOMPARE(cov.labels, (std::vector<int>{0, 0, 0, 0, 1, 1, 1, 1, 1, 1}));
    QCOMPARE(cov.sizes, (std::vector<int>{4, 6}));
    // No cut can have two clusters of 5 shapes (there are 4): the size rule alone decides (here
    // minClusterSize 1, so the plain partition).
    QCOMPARE(agglomerativeCentroidClustering(X, 2, 1, group, 5).labels, plain.labels);
    // minGroups 1 ignores the groups.
    QCOMPARE(agglomerativeCentroidClustering(X, 2, 1, group, 1).labels, plain.labels);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, agglomerativeCentroidClustering(X, 2, 1, group, 0));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, agglomerativeCentroidClustering(X, 2, 1, std::vector<int>{0, 1}, 3));
  }

  void wardLinkageAnalytic() {
    // 1-D points 0, 1, 5, 6, 20, unit weights: costs w_a w_b / (w_a + w_b) d^2 = 0.5, 0.5, then
    // {0,1} vs {5,6}: 2*2/4 * 5^2 = 25, then {0,1,5,6} (centroid 3) vs 20: 4/5 * 17^2 = 231.2.
    Eigen::MatrixXd X(5, 1);
    X << 0, 1, 5, 6, 20;
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(5);
    AgglomerativeResult r = agglomerativeWardClustering(X, ones, 1);
    QCOMPARE(r.mergeDistances.size(), std::size_t(4));
    const double expect[] = {std::sqrt(0.5), std::sqrt(0.5), 5.0, std::sqrt(231.2)};
    for (int k = 0; k < 4; ++k) QVERIFY(std::abs(r.mergeDistances[k] - expect[k]) < 1e-12);
    // Weights decide where a far point goes: 0..4 and 10..14 (weight 1 each) and a point at 100.
    // Weight 1: joining {10..14} costs 5/6 * 88^2 = 6453 > merging the groups (5*5/10 * 10^2 = 250),
    // so the point keeps its own cluster; weight 0.01: 0.05/5.01 * 88^2 = 77 < 250, it joins.
    Eigen::MatrixXd Z(11, 1);
    Z << 0, 1, 2, 3, 4, 10, 11, 12, 13, 14, 100;
    Eigen::VectorXd w = Eigen::VectorXd::Ones(11);
    r = agglomerativeWardClustering(Z, w, 2);
    QCOMPARE(r.sizes, (std::vector<int>{10, 1}));
    w[10] = 0.01;
    r = agglomerativeWardClustering(Z, w, 2);
    QCOMPARE(r.labels, (std::vector<int>{0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1}));
    QVERIFY(std::abs(r.centroids(1, 0) - (60.0 + 1.0) / 5.01) < 1e-12);  // weighted centroid
    std::vector<int> truth;
    const Eigen::MatrixXd B = blobs(30, 2, &truth);
    r = agglomerativeWardClustering(B, Eigen::VectorXd::Ones(B.rows()), 3);
    QVERIFY(samePartition(r.labels, truth));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, agglomerativeWardClustering(X, ones, 6));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, agglomerativeWardClustering(X, Eigen::VectorXd::Ones(4), 2));
    Eigen::VectorXd zero = ones;
    zero[2] = 0.0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, agglomerativeWardClustering(X, zero, 2));
  }

  void averageLinkageAnalytic() {
    // 1-D points 0, 1, 5, 6, 20 with |x_i - x_j|: merges at 1, 1, then {0,1} vs {5,6} = mean(5, 6, 4, 5)
    // = 5 (vs 19.5 and 14.5 to 20), then {0,1,5,6} vs 20 = mean(20, 19, 15, 14) = 17.
    Eigen::VectorXd x(5);
    x << 0, 1, 5, 6, 20;
    AgglomerativeResult r = agglomerativeAverageClustering(absDist(x), 1);
    QCOMPARE(r.mergeDistances, (std::vector<double>{1.0, 1.0, 5.0, 17.0}));
    QCOMPARE(agglomerativeAverageClustering(absDist(x), 3).labels, (std::vector<int>{0, 0, 1, 1, 2}));
    // Size rule: 0..3, 10..13 and a far point 100. Plainly the far point takes one of two clusters; with
    // minClusterSize 2 the cut at three clusters has two large ones, and 100 joins {10..13} (mean
    // distance 88.5 against 98.5).
    Eigen::VectorXd z(9);
    z << 0, 1, 2, 3, 10, 11, 12, 13, 100;
    QCOMPARE(agglomerativeAverageClustering(absDist(z), 2).labels, (std::vector<int>{0, 0, 0, 0, 0, 0, 0, 0, 1}));
    r = agglomerativeAverageClustering(absDist(z), 2, 2);
    QCOMPARE(r.labels, (std::vector<int>{0, 0, 0, 0, 1, 1, 1, 1, 1}));
    QCOMPARE(r.sizes, (std::vector<int>{4, 5}));
    // A 0/1 distance (a co-association of unanimous bags) gives back its blocks.
    const std::vector<int> block{0, 1, 0, 2, 1, 2, 0};
    Eigen::MatrixXd b(7, 7);
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 7; ++j) b(i, j) = block[i] == block[j] ? 0.0 : 1.0;
    QCOMPARE(agglomerativeAverageClustering(b, 3, 2).labels, block);
    std::vector<int> truth;
    const Eigen::MatrixXd B = blobs(30, 2, &truth);
    Eigen::MatrixXd dB(B.rows(), B.rows());
    for (Eigen::Index i = 0; i < B.rows(); ++i)
      for (Eigen::Index j = 0; j < B.rows(); ++j) dB(i, j) = (B.row(i) - B.row(j)).norm();
    QVERIFY(samePartition(agglomerativeAverageClustering(dB, 3).labels, truth));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, agglomerativeAverageClustering(absDist(x), 6));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, agglomerativeAverageClustering(Eigen::MatrixXd::Zero(3, 2), 1));
    Eigen::MatrixXd asym = absDist(x);
    asym(0, 1) = 2.0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, agglomerativeAverageClustering(asym, 2));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, agglomerativeAverageClustering(-absDist(x), 2));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, agglomerativeAverageClustering(absDist(x), 2, 0));
  }

  void locallyScaledAffinityAnalytic() {
    // Points 0, 1, 3 with k = 1: s = (1, 1, 2); W_ij = exp(-d^2 / (s_i s_j)).
    Eigen::MatrixXd D(3, 3);
    D << 0, 1, 3, 1, 0, 2, 3, 2, 0;
    const Eigen::MatrixXd W = locallyScaledAffinity(D, 1);
    QVERIFY(std::abs(W(0, 1) - std::exp(-1.0)) < 1e-15);
    QVERIFY(std::abs(W(0, 2) - std::exp(-9.0 / 2.0)) < 1e-15);
    QVERIFY(std::abs(W(1, 2) - std::exp(-4.0 / 2.0)) < 1e-15);
    QCOMPARE(W(2, 2), 1.0);
    QCOMPARE(W, Eigen::MatrixXd(W.transpose()));
    // Through the diffusion map: no global sigma, a valid spectrum.
    DiffusionMapOptions o;
    o.dimensions = 1;
    o.localScalingNeighbour = 1;
    const DiffusionMapResult r = diffusionMap(D, o);
    QCOMPARE(r.sigma, 0.0);
    QVERIFY(std::abs(r.eigenvalues[0] - 1.0) < 1e-12);
    QVERIFY(r.eigenvalues[1] < 1.0);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, locallyScaledAffinity(D, 0));
    o.localScalingNeighbour = -1;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, diffusionMap(D, o));
  }

  void subspaceAffinityAnalytic() {
    // Three independent 2-D subspaces of R^40, 20 points each (columns). Noise-free, the shape interaction
    // matrix V_r V_r^T (r = 6, the rank of the data) is block diagonal [Costeira and Kanade 1998], so the
    // affinity across subspaces is zero to rounding and NJW + k-means recovers the subspaces.
    std::mt19937_64 rng(7);
    std::normal_distribution<double> g(0.0, 1.0);
    const int d = 40, per = 20, groups = 3;
    Eigen::MatrixXd X(d, groups * per);
    std::vector<int> truth;
    for (int s = 0; s < groups; ++s) {
      Eigen::MatrixXd basis(d, 2);
      for (int i = 0; i < d; ++i)
        for (int k = 0; k < 2; ++k) basis(i, k) = g(rng);
      for (int p = 0; p < per; ++p) {
        X.col(s * per + p) = basis * Eigen::Vector2d(g(rng), g(rng));
        truth.push_back(s);
      }
    }
    const Eigen::Index n = X.cols();
    SubspaceAffinityOptions o;
    o.rank = 10;  // capped by the numerical rank
    SubspaceAffinityResult r = subspaceAffinity(X, o);
    QCOMPARE(r.rank, 6);
    QCOMPARE(r.singularValues.size(), Eigen::Index(d));
    double across = 0.0, withinMax = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      QCOMPARE(r.affinity(i, i), 0.0);
      for (Eigen::Index j = 0; j < n; ++j) {
        QCOMPARE(r.affinity(i, j), r.affinity(j, i));
        QVERIFY(r.affinity(i, j) >= 0.0 && r.affinity(i, j) <= 1.0);
        if (i == j) continue;
        if (truth[i] != truth[j])
          across = std::max(across, r.affinity(i, j));
        else
          withinMax = std::max(withinMax, r.affinity(i, j));
      }
    }
    QVERIFY2(across < 1e-20, qPrintable(QString::number(across)));
    QVERIFY(withinMax > 0.1);
    const Eigen::VectorXd w = Eigen::VectorXd::Ones(n);
    QVERIFY(samePartition(weightedKMeans(normalizedSpectralEmbedding(r.affinity, 3), w, 3).labels, truth));
    // With noise (sd 0.01 per entry against signal entries of sd ~1.4) and r = 6 the subspaces are still
    // recovered; the affinity is the same whatever signs the solver gives the singular vectors (-X).
    Eigen::MatrixXd noisy = X;
    std::normal_distribution<double> small(0.0, 0.01);
    for (Eigen::Index i = 0; i < noisy.size(); ++i) noisy.data()[i] += small(rng);
    o.rank = 6;
    r = subspaceAffinity(noisy, o);
    QCOMPARE(r.rank, 6);
    QVERIFY(samePartition(weightedKMeans(normalizedSpectralEmbedding(r.affinity, 3), w, 3).labels, truth));
    QVERIFY((subspaceAffinity(-noisy, o).affinity - r.affinity).cwiseAbs().maxCoeff() < 1e-9);
    // Rank 1: every item on the leading direction, so every affinity is 1 (collinear rows).
    o.rank = 1;
    r = subspaceAffinity(noisy, o);
    QCOMPARE(r.rank, 1);
    QVERIFY((r.affinity.array() + Eigen::MatrixXd::Identity(n, n).array() - 1.0).abs().maxCoeff() < 1e-9);
    // Two items on one line through the origin (opposite signs) have affinity 1; the exponent is even.
    Eigen::MatrixXd line(2, 3);
    line << 1.0, -2.0, 0.0, 1.0, -2.0, 1.0;
    o.rank = 2;
    QVERIFY(std::abs(subspaceAffinity(line, o).affinity(0, 1) - 1.0) < 1e-12);
    // Bad input.
    QVERIFY_THROWS_EXCEPTION(InvalidInput, subspaceAffinity(Eigen::MatrixXd::Ones(3, 1)));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, subspaceAffinity(Eigen::MatrixXd::Zero(3, 4)));
    Eigen::MatrixXd bad = X;
    bad(0, 0) = std::numeric_limits<double>::quiet_NaN();
    QVERIFY_THROWS_EXCEPTION(InvalidInput, subspaceAffinity(bad));
    o.exponent = 3;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, subspaceAffinity(X, o));
    o.exponent = 4;
    o.rank = 0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, subspaceAffinity(X, o));
  }

  void principalComponentsAnalytic() {
    // Column a = 100 z1 + 7 (metres), b = 0.01 (z1 + z2 / 2) (another unit), c = 3 (constant), with z1, z2
    // the +-1 patterns of four equally weighted rows (mean 0, variance 1, uncorrelated). Standardised, a and
    // b have correlation r = 1 / sqrt(1.25) and c drops out: the axes are (1, 1, 0) / sqrt 2 and
    // (1, -1, 0) / sqrt 2 with variances 1 + r and 1 - r, of a total of 2.
    Eigen::MatrixXd X(4, 3);
    X << 107, 0.015, 3, -93, -0.005, 3, 107, 0.005, 3, -93, -0.015, 3;
    const Eigen::VectorXd w = Eigen::VectorXd::Ones(4);
    const double r = 1.0 / std::sqrt(1.25);
    PrincipalComponents pc = fitPrincipalComponents({&X}, {&w}, 2);
    QVERIFY((pc.mean - Eigen::Vector3d(7, 0, 3)).cwiseAbs().maxCoeff() < 1e-12);
    QVERIFY((pc.scale - Eigen::Vector3d(100, 0.01 * std::sqrt(1.25), 1)).cwiseAbs().maxCoeff() < 1e-12);
    QVERIFY(std::abs(pc.totalVariance - 2.0) < 1e-12);
    QVERIFY((pc.variances - Eigen::Vector2d(1 + r, 1 - r)).cwiseAbs().maxCoeff() < 1e-12);
    QVERIFY((pc.axes.col(0) - Eigen::Vector3d(1, 1, 0) / std::sqrt(2.0)).cwiseAbs().maxCoeff() < 1e-12);
    QVERIFY(std::abs(std::abs(pc.axes.col(1).dot(Eigen::Vector3d(1, -1, 0) / std::sqrt(2.0))) - 1.0) < 1e-12);
    // The scores have weighted mean 0, the variances above and no correlation.
    const Eigen::MatrixXd y = pc.project(X);
    QVERIFY(y.colwise().mean().cwiseAbs().maxCoeff() < 1e-12);
    const Eigen::MatrixXd cov = y.transpose() * y / 4.0;
    QVERIFY((cov - Eigen::Matrix2d(pc.variances.asDiagonal())).cwiseAbs().maxCoeff() < 1e-12);
    // Units do not matter (each column is standardised), and the sign rule gives the same axes for -X.
    Eigen::MatrixXd scaled = X;
    scaled.col(1) = scaled.col(1) * 1e6 - Eigen::VectorXd::Constant(4, 40.0);
    const PrincipalComponents ps = fitPrincipalComponents({&scaled}, {&w}, 1);
    QVERIFY((ps.axes.col(0) - pc.axes.col(0)).cwiseAbs().maxCoeff() < 1e-9);
    const Eigen::MatrixXd neg = -X;
    QVERIFY((fitPrincipalComponents({&neg}, {&w}, 1).axes.col(0) - pc.axes.col(0)).cwiseAbs().maxCoeff() < 1e-12);
    // Two blocks are their rows together, and a weight of 2 is the row twice.
    const Eigen::MatrixXd top = X.topRows(2), bottom = X.bottomRows(2);
    const Eigen::VectorXd w2 = Eigen::VectorXd::Ones(2);
    const PrincipalComponents pb = fitPrincipalComponents({&top, &bottom}, {&w2, &w2}, 2);
    QVERIFY((pb.axes - pc.axes).cwiseAbs().maxCoeff() < 1e-12 && (pb.variances - pc.variances).norm() < 1e-12);
    Eigen::MatrixXd twice(5, 3);
    twice << X, X.row(0);
    const Eigen::VectorXd w5 = Eigen::VectorXd::Ones(5);
    Eigen::VectorXd wDouble = w;
    wDouble[0] = 2.0;
    const PrincipalComponents pt = fitPrincipalComponents({&twice}, {&w5}, 2);
    const PrincipalComponents pw = fitPrincipalComponents({&X}, {&wDouble}, 2);
    QVERIFY((pt.mean - pw.mean).norm() < 1e-12 && (pt.scale - pw.scale).norm() < 1e-12);
    QVERIFY((pt.variances - pw.variances).norm() < 1e-12 && (pt.axes.col(0) - pw.axes.col(0)).norm() < 1e-12);
    // Bad input.
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(4), negative = -w, three = Eigen::VectorXd::Ones(3);
    Eigen::MatrixXd nan = X;
    nan(1, 1) = std::numeric_limits<double>::quiet_NaN();
    const Eigen::MatrixXd narrow = X.leftCols(2);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, fitPrincipalComponents({}, {}, 1));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, fitPrincipalComponents({&X}, {&w}, 0));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, fitPrincipalComponents({&X}, {&w}, 4));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, fitPrincipalComponents({&X}, {&zero}, 1));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, fitPrincipalComponents({&X}, {&negative}, 1));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, fitPrincipalComponents({&X}, {&three}, 1));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, fitPrincipalComponents({&nan}, {&w}, 1));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, fitPrincipalComponents({&X, &narrow}, {&w, &w}, 1));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, fitPrincipalComponents({&X}, {&w, &w}, 1));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, pc.project(narrow));
  }

  void normalizedSpectralEmbeddingAnalytic() {
    // NJW's ideal case: an affinity of three disconnected blocks (sizes 3, 2, 4, uneven weights) and
    // one isolated item. The k = 3 leading eigenvectors of Deg^-1/2 A Deg^-1/2 (eigenvalue 1, three
    // times) span the blocks' indicators scaled by sqrt(deg), so the unit rows are equal within a
    // block and orthogonal across blocks, whatever rotation the solver picks in that eigenspace.
    const std::vector<int> block{0, 0, 0, 1, 1, 2, 2, 2, 2, -1};
    const Eigen::Index n = static_cast<Eigen::Index>(block.size());
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j)
        if (block[i] >= 0 && block[i] == block[j]) A(i, j) = 0.5 + 0.1 * static_cast<double>((i + j) % 3);
    // The diagonal is ignored (NJW sets it to 0): a large one must not change the answer.
    Eigen::MatrixXd withDiagonal = A;
    withDiagonal.diagonal().setConstant(7.0);
    const Eigen::MatrixXd X = normalizedSpectralEmbedding(A, 3);
    QCOMPARE(X.rows(), n);
    QCOMPARE(X.cols(), Eigen::Index(3));
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) {
        if (block[i] < 0 || block[j] < 0) continue;
        const double dot = X.row(i).dot(X.row(j));
        QVERIFY2(std::abs(dot - (block[i] == block[j] ? 1.0 : 0.0)) < 1e-9, qPrintable(QString::number(dot)));
      }
    QCOMPARE(X.row(n - 1).norm(), 0.0);  // the isolated item: a zero row
    QVERIFY((normalizedSpectralEmbedding(withDiagonal, 3) - X).cwiseAbs().maxCoeff() < 1e-9);
    // k-means on the rows recovers the blocks (the isolated item joins one of them).
    Eigen::VectorXd w = Eigen::VectorXd::Ones(n);
    const KMeansResult km = weightedKMeans(X.topRows(n - 1), w.head(n - 1), 3);
    QVERIFY(samePartition(km.labels, std::vector<int>(block.begin(), block.end() - 1)));
    // k = 1 on a connected affinity (the first block): the trivial eigenvector sqrt(deg) / norm alone,
    // every row becomes +1 (positive entries, unit length).
    const Eigen::MatrixXd one = normalizedSpectralEmbedding(A.topLeftCorner(3, 3), 1);
    for (Eigen::Index i = 0; i < 3; ++i) QVERIFY(std::abs(one(i, 0) - 1.0) < 1e-12);
    // Bad input.
    QVERIFY_THROWS_EXCEPTION(InvalidInput, normalizedSpectralEmbedding(A, 0));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, normalizedSpectralEmbedding(A, static_cast<int>(n) + 1));
    Eigen::MatrixXd asym = A;
    asym(0, 1) += 1.0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, normalizedSpectralEmbedding(asym, 2));
    Eigen::MatrixXd negative = A;
    negative(0, 1) = negative(1, 0) = -1.0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, normalizedSpectralEmbedding(negative, 2));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, normalizedSpectralEmbedding(Eigen::MatrixXd(2, 3), 1));
  }

  void crossGroupMatchGraphAnalytic() {
    // Items on a line in three groups: 0:(g0, 0) 1:(g0, 10) 2:(g1, 1) 3:(g1, 11) 4:(g2, 0.5)
    // 5:(g2, 10.5) 6:(g2, 20). Each item's nearest item of each other group, by hand:
    // 0->2,4  1->3,5  2->0,4  3->1,5  4->0,2  5->1,3  6->1,3 (the outlier of g2 hangs on the far triple).
    Eigen::VectorXd x(7);
    x << 0, 10, 1, 11, 0.5, 10.5, 20;
    const std::vector<int> g{0, 0, 1, 1, 2, 2, 2};
    const Eigen::MatrixXd D = absDist(x);
    const Eigen::MatrixXd A = crossGroupMatchGraph(D, g);
    Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(7, 7);
    for (auto [a, b] : std::vector<std::pair<int, int>>{{0, 2}, {0, 4}, {1, 3}, {1, 5}, {2, 4}, {3, 5}, {1, 6}, {3, 6}})
      expected(a, b) = expected(b, a) = 1.0;
    QCOMPARE(A, expected);  // no edge inside a group (0-1, 4-5-6), even where items are close
    // The spectral rounding of candidate SY on it gives back the two components.
    const Eigen::MatrixXd X = normalizedSpectralEmbedding(A, 2);
    QVERIFY(samePartition(weightedKMeans(X, Eigen::VectorXd::Ones(7), 2).labels, {0, 1, 0, 1, 0, 1, 1}));
    // Ties go to the lower index, and a link needs a match in one direction only: groups {0, 1} and
    // {2, 3}; 0 is equally far from 2 and 3 (-> 2), 1 equally far from 2 and 3 (-> 2), and 2 and 3
    // both match 1. So 0-3 is not an edge.
    Eigen::MatrixXd T(4, 4);
    T << 0, 9, 1, 1, 9, 0, 0.5, 0.5, 1, 0.5, 0, 9, 1, 0.5, 9, 0;
    Eigen::MatrixXd tie = Eigen::MatrixXd::Zero(4, 4);
    for (auto [a, b] : std::vector<std::pair<int, int>>{{0, 2}, {1, 2}, {1, 3}}) tie(a, b) = tie(b, a) = 1.0;
    QCOMPARE(crossGroupMatchGraph(T, {0, 0, 1, 1}), tie);
    // One group only: no edges at all.
    QCOMPARE(crossGroupMatchGraph(T, {5, 5, 5, 5}), Eigen::MatrixXd(Eigen::MatrixXd::Zero(4, 4)));
    // Bad input.
    QVERIFY_THROWS_EXCEPTION(InvalidInput, crossGroupMatchGraph(T, {0, 1}));
    Eigen::MatrixXd asym = T;
    asym(0, 1) = 3.0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, crossGroupMatchGraph(asym, {0, 0, 1, 1}));
  }

  void labelSyncRestoresPermutedLabels() {
    // Three shapes with parts A and B; shape 1 has its two labels swapped. Every item matches the same
    // part in the other shapes. By hand: J at the identity = 4 of 12 matches agree. Sweep 1: shape 0
    // ties (2 agree either way, kept), shape 1 swaps (4 agree), shape 2 keeps; sweep 2 changes nothing.
    const std::vector<int> labels{0, 1, 1, 0, 0, 1}, group{0, 0, 1, 1, 2, 2};
    const std::vector<std::vector<int>> matches{{2, 4}, {3, 5}, {0, 4}, {1, 5}, {0, 2}, {1, 3}};
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(6);
    LabelSyncResult r = synchronizeGroupLabels(labels, group, matches, ones, 2);
    QCOMPARE(r.labels, (std::vector<int>{0, 1, 0, 1, 0, 1}));
    QCOMPARE(r.permutation, (std::vector<std::vector<int>>{{0, 1}, {1, 0}, {0, 1}}));
    QCOMPARE(r.groups, (std::vector<int>{0, 1, 2}));
    QVERIFY(std::abs(r.agreementBefore - 4.0 / 12.0) < 1e-12);
    QCOMPARE(r.agreementAfter, 1.0);
    QCOMPARE(r.sweeps, 2);
    QVERIFY(r.converged);
    // One sweep already fixes the labels but cannot know it has converged.
    r = synchronizeGroupLabels(labels, group, matches, ones, 2, 1);
    QCOMPARE(r.labels, (std::vector<int>{0, 1, 0, 1, 0, 1}));
    QCOMPARE(r.sweeps, 1);
    QVERIFY(!r.converged);
    // Group ids need not be 0..G-1, and the weights decide: with shape 1's item 2 heavy, shape 0 takes
    // the swap in the first sweep (its matches into shape 1 weigh more than those into shape 2).
    Eigen::VectorXd heavy = ones;
    heavy[2] = 5.0;
    r = synchronizeGroupLabels(labels, {7, 7, 3, 3, 9, 9}, matches, heavy, 2);
    QCOMPARE(r.groups, (std::vector<int>{3, 7, 9}));
    QCOMPARE(r.agreementAfter, 1.0);
    QVERIFY(r.labels[0] == r.labels[2] && r.labels[0] == r.labels[4] && r.labels[0] != r.labels[1]);
  }

  void labelSyncReachesAPerGroupOptimum() {
    // Random labels, matches and weights: J never decreases, each group's permutation is a permutation,
    // the labels are the permuted ones, the run is deterministic, and at the end no group can raise J by
    // another permutation (checked by brute force over all 3! of them).
    std::mt19937_64 rng(11);
    const int G = 6, perGroup = 5, L = 3;
    std::vector<int> labels, group;
    for (int g = 0; g < G; ++g)
      for (int i = 0; i < perGroup; ++i) {
        group.push_back(g);
        labels.push_back(static_cast<int>(rng() % L));
      }
    const int n = G * perGroup;
    std::vector<std::vector<int>> matches(n);
    Eigen::VectorXd w(n);
    for (int a = 0; a < n; ++a) {
      w[a] = 0.1 + static_cast<double>(rng() % 100) / 100.0;
      for (int g = 0; g < G; ++g)
        if (g != group[a]) matches[a].push_back(g * perGroup + static_cast<int>(rng() % perGroup));
    }
    const LabelSyncResult r = synchronizeGroupLabels(labels, group, matches, w, L);
    QVERIFY(r.converged);
    QVERIFY(r.agreementAfter >= r.agreementBefore);
    QVERIFY(r.agreementAfter > r.agreementBefore);  // random labels: some permutation helps
    const LabelSyncResult again = synchronizeGroupLabels(labels, group, matches, w, L);
    QCOMPARE(again.labels, r.labels);
    for (int g = 0; g < G; ++g) {
      std::vector<int> p = r.permutation[g];
      std::sort(p.begin(), p.end());
      QCOMPARE(p, (std::vector<int>{0, 1, 2}));
    }
    for (int a = 0; a < n; ++a) QCOMPARE(r.labels[a], r.permutation[group[a]][labels[a]]);
    auto J = [&](const std::vector<std::vector<int>>& perm) {
      double j = 0.0, total = 0.0;
      for (int a = 0; a < n; ++a)
        for (int b : matches[a]) {
          total += w[a];
          if (perm[group[a]][labels[a]] == perm[group[b]][labels[b]]) j += w[a];
        }
      return j / total;
    };
    QVERIFY(std::abs(J(r.permutation) - r.agreementAfter) < 1e-12);
    for (int g = 0; g < G; ++g) {
      std::vector<int> p{0, 1, 2};
      do {
        std::vector<std::vector<int>> other = r.permutation;
        other[g] = p;
        QVERIFY2(J(other) <= r.agreementAfter + 1e-12, qPrintable(QString("group %1").arg(g)));
      } while (std::next_permutation(p.begin(), p.end()));
    }
    // Bad input.
    QVERIFY_THROWS_EXCEPTION(InvalidInput, synchronizeGroupLabels({0, 1}, {0}, {{}, {}}, Eigen::VectorXd::Ones(2), 2));
    QVERIFY_THROWS_EXCEPTION(InvalidInput,
                             synchronizeGroupLabels({0, 2}, {0, 1}, {{1}, {0}}, Eigen::VectorXd::Ones(2), 2));
    QVERIFY_THROWS_EXCEPTION(InvalidInput,
                             synchronizeGroupLabels({0, 1}, {0, 0}, {{1}, {0}}, Eigen::VectorXd::Ones(2), 2));
    QVERIFY_THROWS_EXCEPTION(InvalidInput,
                             synchronizeGroupLabels({0, 1}, {0, 1}, {{5}, {0}}, Eigen::VectorXd::Ones(2), 2));
    QVERIFY_THROWS_EXCEPTION(InvalidInput,
                             synchronizeGroupLabels({0, 1}, {0, 1}, {{1}, {0}}, Eigen::VectorXd::Constant(2, -1.0), 2));
    QVERIFY_THROWS_EXCEPTION(InvalidInput,
                             synchronizeGroupLabels({0, 0}, {0, 1}, {{1}, {0}}, Eigen::VectorXd::Ones(2), 0));
    // The directed matches behind crossGroupMatchGraph: per item, one per other group, ascending group id.
    Eigen::VectorXd x(4);
    x << 0, 10, 1, 9;
    QCOMPARE(crossGroupMatches(absDist(x), {0, 0, 1, 1}), (std::vector<std::vector<int>>{{2}, {3}, {0}, {1}}));
  }

  void weightedKMeansAnalytic() {
    // 1-D points 0, 1, 10, 11: k = 2 must find {0,1} and {10,11}, centroids 0.5 and 10.5, inertia 4 x 0.25.
    Eigen::MatrixXd X(4, 1);
    X << 0, 1, 10, 11;
    KMeansResult r = weightedKMeans(X, {}, 2);
    QCOMPARE(r.labels, (std::vector<int>{0, 0, 1, 1}));
    QCOMPARE(r.centroids(0, 0), 0.5);
    QCOMPARE(r.centroids(1, 0), 10.5);
    QVERIFY(std::abs(r.inertia - 1.0) < 1e-12);
    // Weights move the centroid: weight 3 on the point 1 gives (0 + 3) / 4 = 0.75.
    Eigen::VectorXd w(4);
    w << 1, 3, 1, 1;
    r = weightedKMeans(X, w, 2);
    QCOMPARE(r.centroids(0, 0), 0.75);
    // Blobs: the partition of the generator, whatever the seed; same seed, same answer.
    std::vector<int> truth;
    const Eigen::MatrixXd B = blobs(30, 3, &truth);
    KMeansOptions o;
    o.seed = 5;
    const KMeansResult a = weightedKMeans(B, {}, 3, o), b = weightedKMeans(B, {}, 3, o);
    QVERIFY(samePartition(a.labels, truth));
    QCOMPARE(a.labels, b.labels);
    QCOMPARE(a.sizes, (std::vector<int>{30, 30, 30}));
    // k = n: every point its own cluster (sizes 1).
    r = weightedKMeans(X, {}, 4);
    QCOMPARE(r.sizes, (std::vector<int>{1, 1, 1, 1}));
    // Duplicate points (0, 0, 10), k = 3: seeding can only place two distinct centres, so a cluster
    // empties and is re-seeded; still every cluster is non-empty, and the inertia is 0.
    Eigen::MatrixXd Dup(3, 1);
    Dup << 0, 0, 10;
    KMeansOptions one;
    one.restarts = 1;
    const KMeansResult dup = weightedKMeans(Dup, {}, 3, one);
    QCOMPARE(dup.sizes, (std::vector<int>{1, 1, 1}));
    QCOMPARE(dup.labels, (std::vector<int>{0, 1, 2}));
    QCOMPARE(dup.inertia, 0.0);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, weightedKMeans(X, {}, 5));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, weightedKMeans(X, {}, 0));
    Eigen::VectorXd bad(4);
    bad << 1, 0, 1, 1;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, weightedKMeans(X, bad, 2));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, weightedKMeans(X, Eigen::VectorXd::Ones(3), 2));
  }

  // ---- Gaussian models ----
  void gaussianLogDensityAnalytic() {
    Eigen::Vector2d mu(1, 2);
    Eigen::Matrix2d S;
    S << 4, 0, 0, 9;
    const Gaussian g(mu, S);
    // log N at the mean = -log(2 pi) - 0.5 log(36); one std-dev along x costs 0.5.
    QVERIFY(std::abs(g.logDensity(mu) - (-std::log(2 * M_PI) - 0.5 * std::log(36.0))) < 1e-12);
    QVERIFY(std::abs(g.logDensity(mu) - g.logDensity(Eigen::Vector2d(3, 2)) - 0.5) < 1e-12);
    Eigen::Matrix2d bad;
    bad << 1, 2, 2, 1;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, Gaussian(mu, bad));
  }
  void gaussianWeightedFit() {
    // Weighted ML: points 0 (w 3) and 4 (w 1): mean 1, variance (3*1 + 1*9)/4 = 3.
    Eigen::MatrixXd X(2, 1);
    X << 0, 4;
    Eigen::VectorXd w(2);
    w << 3, 1;
    GaussianFitOptions o;
    o.regularization = 0.0;
    const GaussianMixture gm = fitGaussianMixture(X, w, o);
    QCOMPARE(gm.components.size(), std::size_t(1));
    QVERIFY(std::abs(gm.components[0].mean()[0] - 1.0) < 1e-12);
    QVERIFY(std::abs(gm.components[0].covariance()(0, 0) - 3.0) < 1e-9);
  }
  void gaussianMixtureEmSeparates() {
    std::mt19937_64 rng(11);
    std::normal_distribution<double> a(-5.0, 1.0), b(5.0, 0.5);
    Eigen::MatrixXd X(2000, 1);
    for (int i = 0; i < 1000; ++i) X(i, 0) = a(rng);
    for (int i = 1000; i < 2000; ++i) X(i, 0) = b(rng);
    GaussianFitOptions o;
    o.components = 2;
    const GaussianMixture gm = fitGaussianMixture(X, {}, o);
    std::vector<double> means{gm.components[0].mean()[0], gm.components[1].mean()[0]};
    std::sort(means.begin(), means.end());
    QVERIFY(std::abs(means[0] + 5.0) < 0.15);
    QVERIFY(std::abs(means[1] - 5.0) < 0.1);
    QVERIFY(std::abs(gm.weights[0] - 0.5) < 0.02);
  }
  void classPosteriorsUsePriors() {
    // Two equal unit Gaussians at -1 and +1: at x = 0 the posterior equals the prior (eq. 4.8).
    Eigen::MatrixXd A(1, 1), B(1, 1);
    GaussianMixture ga, gb;
    ga.weights = gb.weights = {1.0};
    ga.components = {Gaussian(Eigen::VectorXd::Constant(1, -1.0), Eigen::MatrixXd::Identity(1, 1))};
    gb.components = {Gaussian(Eigen::VectorXd::Constant(1, 1.0), Eigen::MatrixXd::Identity(1, 1))};
    Eigen::MatrixXd X(2, 1);
    X << 0.0, 1.0;
    const Eigen::MatrixXd lp = classLogPosteriors({ga, gb}, {3.0, 1.0}, X);
    QVERIFY(std::abs(std::exp(lp(0, 0)) - 0.75) < 1e-12);
    // At x = 1: likelihood ratio exp(-2) vs 1, prior 3:1 -> p(a) = 3e^-2 / (3e^-2 + 1).
    const double pa = 3 * std::exp(-2.0) / (3 * std::exp(-2.0) + 1);
    QVERIFY(std::abs(std::exp(lp(1, 0)) - pa) < 1e-12);
    // Far away nothing underflows to -inf.
    Eigen::MatrixXd far(1, 1);
    far << 1e3;
    QVERIFY(classLogPosteriors({ga, gb}, {1, 1}, far).allFinite());
    QVERIFY_THROWS_EXCEPTION(InvalidInput, classLogPosteriors({ga, gb}, {1.0, 0.0}, X));
  }
  void shapeAdaptedShiftsAnalytic() {
    // Shape A: members 0 and 2 (mean 1), shape B: 4 and 6 (mean 5), equal weights, one unit each. Pooled variance
    // within shapes 1, mu 3; noise of a shape mean e = 1 / 1; between-shape variance ((1-3)^2 + (5-3)^2) / 1 = 8;
    // tau2 = 8 - 1 = 7, alpha = 7 / 8, shifts -+ 7/8 * 2.
    Eigen::MatrixXd xa(2, 1), xb(2, 1), none(0, 1);
    xa << 0, 2;
    xb << 4, 6;
    const Eigen::VectorXd w = Eigen::VectorXd::Constant(2, 0.5), wNone(0);
    ShapeAdaptation a = shapeAdaptedShifts({{&xa, &w, 1.0}, {&xb, &w, 1.0}});
    QCOMPARE(a.shapesWithMembers, 2);
    QVERIFY(std::abs(a.alpha[0][0] - 7.0 / 8.0) < 1e-12 && std::abs(a.alpha[1][0] - 7.0 / 8.0) < 1e-12);
    QVERIFY(std::abs(a.shift[0][0] + 1.75) < 1e-12 && std::abs(a.shift[1][0] - 1.75) < 1e-12);
    // Four units in shape A: its mean is surer (e = 1/4), so it moves further: tau2 = 8 - (1/4 + 1)/2 = 7.375.
    a = shapeAdaptedShifts({{&xa, &w, 4.0}, {&xb, &w, 1.0}});
    QVERIFY(std::abs(a.alpha[0][0] - 7.375 / 7.625) < 1e-12 && std::abs(a.alpha[1][0] - 7.375 / 8.375) < 1e-12);
    // A shape without members neither moves nor counts; with one shape left there is nothing to estimate.
    a = shapeAdaptedShifts({{&xa, &w, 1.0}, {&none, &wNone, 0.0}, {&xb, &w, 1.0}});
    QCOMPARE(a.shapesWithMembers, 2);
    QCOMPARE(a.shift[1][0], 0.0);
    QVERIFY(std::abs(a.shift[2][0] - 1.75) < 1e-12);
    a = shapeAdaptedShifts({{&xa, &w, 1.0}, {&none, &wNone, 0.0}});
    QCOMPARE(a.shapesWithMembers, 1);
    QCOMPARE(a.shift[0][0], 0.0);
    // Shapes with one mean: no between-shape variance, no shift, whatever the spread inside them.
    Eigen::MatrixXd xc(2, 1);
    xc << -1, 3;
    a = shapeAdaptedShifts({{&xa, &w, 1.0}, {&xc, &w, 1.0}});
    QCOMPARE(a.alpha[0][0], 0.0);
    QCOMPARE(a.shift[1][0], 0.0);
    // No spread inside the shapes: each shape's mean is exact, alpha = 1, the model moves onto it; per dimension,
    // and the set mean mu is weighted by the members' weights (3 : 1 here, mu = 1).
    Eigen::MatrixXd ya(1, 2), yb(1, 2);
    ya << 0, 7;
    yb << 4, 7;
    const Eigen::VectorXd w3 = Eigen::VectorXd::Constant(1, 3.0), w1 = Eigen::VectorXd::Constant(1, 1.0);
    a = shapeAdaptedShifts({{&ya, &w3, 1.0}, {&yb, &w1, 1.0}});
    QVERIFY(std::abs(a.alpha[0][0] - 1.0) < 1e-12 && a.alpha[0][1] == 0.0);
    QVERIFY(std::abs(a.shift[0][0] + 1.0) < 1e-12 && std::abs(a.shift[1][0] - 3.0) < 1e-12 && a.shift[1][1] == 0.0);
    // Bad input.
    const Eigen::VectorXd w1x = Eigen::VectorXd::Constant(1, 1.0), neg = Eigen::VectorXd::Constant(2, -1.0);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, shapeAdaptedShifts({}));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, shapeAdaptedShifts({{&none, &wNone, 0.0}}));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, shapeAdaptedShifts({{&xa, &w1x, 1.0}}));                 // sizes differ
    QVERIFY_THROWS_EXCEPTION(InvalidInput, shapeAdaptedShifts({{&xa, &neg, 1.0}}));                 // negative weights
    QVERIFY_THROWS_EXCEPTION(InvalidInput, shapeAdaptedShifts({{&xa, &w, 0.0}}));                   // members, no units
    QVERIFY_THROWS_EXCEPTION(InvalidInput, shapeAdaptedShifts({{&xa, &w, 1.0}, {&ya, &w1, 1.0}}));  // dimensions
    QVERIFY_THROWS_EXCEPTION(InvalidInput, shapeAdaptedShifts({{nullptr, &w, 1.0}}));
  }
  void translatedMixtureScoresTheShiftedPoint() {
    GaussianMixture gm;
    gm.weights = {0.25, 0.75};
    gm.components = {Gaussian(Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity()),
                     Gaussian(Eigen::Vector2d(3, 1), 2.0 * Eigen::Matrix2d::Identity())};
    const Eigen::Vector2d shift(-1.5, 0.5), x(0.7, -0.2);
    const GaussianMixture moved = translated(gm, shift);
    QCOMPARE(moved.weights, gm.weights);
    QVERIFY(std::abs(moved.logDensity(x + shift) - gm.logDensity(x)) < 1e-12);
    QVERIFY(moved.components[1].covariance().isApprox(gm.components[1].covariance()));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, translated(gm, Eigen::VectorXd::Zero(3)));
  }
};

QTEST_APPLESS_MAIN(TestCosegLearning)
#include "test_coseg_learning.moc"
