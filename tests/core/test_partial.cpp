// Bilateral maps (thesis chapter 5): the region of interest and its histogram on meshes with an
// analytic answer, the matching scheme on a real mesh against itself and against a cut copy, the
// cut helper, eq. 5.4 and eq. 5.5, and bad input.
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "geometry/geodesics.h"
#include "mesh/mesh_io.h"
#include "methods/partial/bilateral.h"
#include "methods/partial/partial_eval.h"
#include "test_meshes.h"
#include "test_support.h"
#include "util/errors.h"

using namespace partscope;
using partscope::test::planeGrid;
using partscope::test::uvSphere;

namespace {

// A flat strip [0, length] x [0, width] of nx x ny squares.
Mesh strip(int nx, int ny, double length, double width) {
  return partscope::test::gridMesh(nx, ny, length, width, "strip");
}

// The face whose centroid is nearest to (x, y, 0).
int faceNear(const Mesh& m, double x, double y) {
  int best = 0;
  double bd = 1e300;
  for (int f = 0; f < m.numFaces(); ++f) {
    const double d = (m.faceCentroids().row(f) - Eigen::RowVector3d(x, y, 0.0)).squaredNorm();
    if (d < bd) {
      bd = d;
      best = f;
    }
  }
  return best;
}

}  // namespace

class TestPartial : public QObject {
  Q_OBJECT

 private slots:
  // A long strip narrower than width * delta: the region is the whole strip between p and q,
  // so every bin of d(p, x) holds the same area (1/b), up to the zig-zag of the graph metric.
  void stripGivesEqualBins() {
    const Mesh m = strip(120, 4, 6.0, 0.2);
    const int p = faceNear(m, 1.0, 0.1), q = faceNear(m, 5.0, 0.1);
    const FeatureSet fs = featureSetFromFaces(m, {p, q});
    std::vector<int> region, bins;
    const Eigen::VectorXd d = bilateralMap(m, fs, 0, 1, {}, &region, &bins);
    QCOMPARE(d.size(), 20);
    QVERIFY(std::abs(d.sum() - 1.0) < 1e-5);
    for (int b = 0; b < 20; ++b) QVERIFY2(d[b] > 0.5 / 20 && d[b] < 1.5 / 20, qPrintable(QString::number(d[b])));
    // Nothing behind p or q: the filtering region stops at the two points (within a cell).
    for (int f : region) {
      const double x = m.faceCentroids()(f, 0);
      QVERIFY2(x > 1.0 - 0.06 && x < 5.0 + 0.06, qPrintable(QString::number(x)));
    }
    // Each region face's bin is its d(p, x) interval of [0, delta], and the bins' areas are the map.
    QCOMPARE(bins.size(), region.size());
    Eigen::VectorXd binArea = Eigen::VectorXd::Zero(20);
    for (std::size_t k = 0; k < region.size(); ++k) {
      const double t = fs.distances(0, region[k]) / fs.distances(0, q);
      QCOMPARE(bins[k], std::min(19, static_cast<int>(std::floor(t * 20))));
      binArea[bins[k]] += m.faceAreas()[region[k]];
    }
    QVERIFY((binArea / binArea.sum() - d).cwiseAbs().maxCoeff() < 1e-6);
    // The area between the points is covered (4 x 0.2 of 6 x 0.2 of the strip).
    double area = 0.0;
    for (int f : region) area += m.faceAreas()[f];
    QVERIFY2(std::abs(area - 0.8) < 0.03, qPrintable(QString::number(area)));
    // Directional: D(q, p) is D(p, q) read backwards (the strip is symmetric up to its diagonals).
    const Eigen::VectorXd r = bilateralMap(m, fs, 1, 0);
    QString dump;
    for (int b = 0; b < 20; ++b) dump += QString(" %1/%2").arg(d[b], 0, 'f', 3).arg(r[19 - b], 0, 'f', 3);
    // The end bins are cut by the filtering condition in p's and q's own cells, where the zig-zag
    // of the graph metric decides; the interior is symmetric to rounding.
    for (int b = 0; b < 20; ++b)
      QVERIFY2(std::abs(r[b] - d[19 - b]) < (b == 0 || b == 19 ? 0.03 : 0.01), qPrintable(dump));
  }

  // On a wide plane the width bounds the region: a thin band along the path for a small width,
  // a lens (both points' balls of radius delta) for a large one.
  void widthBoundsTheRegion() {
    const Mesh m = planeGrid(60, 3.0);
    const int p = faceNear(m, 1.0, 1.5), q = faceNear(m, 2.0, 1.5);
    const FeatureSet fs = featureSetFromFaces(m, {p, q});
    int outside = 0;  // region faces that break the filtering condition or lie too far from the path
    auto regionArea = [&](double width) {
      BilateralMapOptions o;
      o.width = width;
      std::vector<int> region;
      bilateralMap(m, fs, 0, 1, o, &region);
      double a = 0.0;
      for (int f : region) {
        a += m.faceAreas()[f];
        if (!(fs.distances(0, f) <= fs.distances(0, q) + 1e-12 && fs.distances(1, f) <= fs.distances(1, p) + 1e-12))
          ++outside;
        // The path runs along y = 1.5 (delta ~ 1): no face farther than width * delta from it.
        if (std::abs(m.faceCentroids()(f, 1) - 1.5) > width * 1.2 + 0.05) ++outside;
      }
      return a;
    };
    const double thin = regionArea(0.05), mid = regionArea(0.35), wide = regionArea(5.0);
    QCOMPARE(outside, 0);
    QVERIFY2(thin < mid && mid < wide, qPrintable(QString("%1 %2 %3").arg(thin).arg(mid).arg(wide)));
    // Band of half-width 0.05 along a path of length 1: about 0.1 (graph metric: up to ~1.8x).
    QVERIFY2(thin > 0.05 && thin < 0.25, qPrintable(QString::number(thin)));
    // The lens of two discs of radius 1 at distance 1 has area 2 pi / 3 - sqrt(3) / 2 = 1.228;
    // graph distances are longer than Euclidean ones, so the region is smaller, never larger.
    QVERIFY2(wide < 1.23 && wide > 0.6, qPrintable(QString::number(wide)));
  }

  void samplingAndAllPairs() {
    const Mesh m = uvSphere(1.0, 16, 32);
    const FeatureSet fs = sampleFeaturePoints(m, 8, 3);
    QCOMPARE(fs.faces.size(), std::size_t(8));
    std::vector<int> sorted = fs.faces;
    std::sort(sorted.begin(), sorted.end());
    QVERIFY(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());  // distinct
    QCOMPARE(sampleFeaturePoints(m, 8, 3).faces, fs.faces);                     // seeded
    QVERIFY(std::abs(fs.unit - std::sqrt(m.totalArea())) < 1e-12);
    for (int k = 0; k < 8; ++k) QCOMPARE(fs.distances(k, fs.faces[k]), 0.0);
    const Eigen::MatrixXf all = bilateralMaps(m, fs);
    QCOMPARE(all.rows(), Eigen::Index(64));
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j) {
        const float s = all.row(i * 8 + j).sum();
        if (i == j)
          QCOMPARE(s, 0.0f);
        else
          QVERIFY(std::abs(s - 1.0f) < 1e-4f);
      }
    // One pair alone equals its row of the batch.
    const Eigen::VectorXd one = bilateralMap(m, fs, 2, 5);
    for (int b = 0; b < 20; ++b) QVERIFY(std::abs(one[b] - all(2 * 8 + 5, b)) < 1e-6);
    // Geodesic maps sum to 1 per feature.
    const Eigen::MatrixXf g = geodesicMaps(m, fs, 0.5);
    for (int k = 0; k < 8; ++k) QVERIFY(std::abs(g.row(k).sum() - 1.0f) < 1e-4f);
  }

  void featurePatchesNearest() {
    const Mesh m = uvSphere(1.0, 16, 32);
    const FeatureSet fs = sampleFeaturePoints(m, 6, 2);
    const std::vector<int> patch = featurePatches(m, fs, {4, 1}, 0.2);
    QCOMPARE(patch[static_cast<std::size_t>(fs.faces[4])], 0);  // position in the list, not the feature id
    QCOMPARE(patch[static_cast<std::size_t>(fs.faces[1])], 1);
    int inside = 0, outside = 0;
    for (int f = 0; f < m.numFaces(); ++f) {
      const double d4 = fs.distances(4, f), d1 = fs.distances(1, f);
      const int want = std::min(d4, d1) > 0.2 ? -1 : (d4 <= d1 ? 0 : 1);
      QCOMPARE(patch[static_cast<std::size_t>(f)], want);
      (want < 0 ? outside : inside)++;
    }
    QVERIFY(inside > 2 && outside > inside);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, featurePatches(m, fs, {6}, 0.1));
  }

  void signatureDistanceAnalytic() {
    ShapeSignature a, b;
    a.maps.resize(1, 2);
    a.maps << 1, 0;
    b.maps.resize(2, 2);
    b.maps << 0, 1, 1, 0;
    // sum_a min_b = 0 (the identical row); sum_b min_a = |[0,1]-[1,0]| + 0 = 2.
    QCOMPARE(signatureDistance(a, b), 2.0);
    QCOMPARE(signatureDistance(b, a), 2.0);
    QCOMPARE(signatureDistance(b, b), 0.0);
    QVERIFY(std::isinf(signatureDistance(a, ShapeSignature{})));
  }

  void cutKeepsGroundTruth() {
    const Mesh m = uvSphere(1.0, 16, 32);
    const PartialCut c = cutGeodesicBall(m, 0.2, 1);
    QVERIFY(c.removedAreaFraction >= 0.2 && c.removedAreaFraction < 0.2 + 0.02);
    QCOMPARE(c.mesh.numFaces(), static_cast<int>(c.keptFaces.size()));
    QCOMPARE(c.vertexMap.size(), static_cast<std::size_t>(m.numVertices()));
    for (int v = 0; v < m.numVertices(); ++v) {
      const int w = c.vertexMap[v];
      QVERIFY(w >= 0 && w < c.mesh.numVertices());
    }
    // Kept faces keep their corners: vertex map of a kept face's corners = the cut face's corners.
    for (std::size_t k = 0; k < c.keptFaces.size(); k += 17)
      for (int i = 0; i < 3; ++i)
        QCOMPARE(c.vertexMap[m.faces()(c.keptFaces[k], i)], c.mesh.faces()(static_cast<int>(k), i));
    QCOMPARE(composeVertexMaps({2, -1, 0}, {5, 6, 7}), (std::vector<int>{7, -1, 5}));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, cutGeodesicBall(m, 1.0, 1));
  }

  // A real mesh matched to itself: every kept match is exact (eq. 5.4 error 0), and the scheme
  // does not depend on the number of threads (it is deterministic for the seed).
  void realMeshSelfAndCut() {
    PARTSCOPE_REQUIRE_SHARED_DATA();
    const Mesh bunny = readMesh(test::sharedData() / "misc" / "bunny" / "bunny.off");
    PartialMatchOptions o;
    o.features = 30;
    const PartialMatchResult self = matchPartial(bunny, bunny, o);
    QCOMPARE(self.candidates.size(), std::size_t(30));
    // Two passes keeping 70%: ceil(0.7 ceil(0.7 * 30)) = 15.
    QCOMPARE(self.matches.size(), std::size_t(15));
    std::vector<int> identity(static_cast<std::size_t>(bunny.numVertices()));
    std::iota(identity.begin(), identity.end(), 0);
    for (double e : matchErrors(bunny, bunny, self, identity)) QCOMPARE(e, 0.0);
    const PartialMatchResult again = matchPartial(bunny, bunny, o);
    for (std::size_t k = 0; k < self.matches.size(); ++k) QCOMPARE(again.matches[k].faceB, self.matches[k].faceB);
    // Against a copy with 15% cut away: the matches stay close to the truth.
    const PartialCut cut = cutGeodesicBall(bunny, 0.15, 2);
    const PartialMatchResult r = matchPartial(bunny, cut.mesh, o);
    const std::vector<double> err = matchErrors(bunny, cut.mesh, r, cut.vertexMap);
    QVERIFY(!err.empty());
    const double mean = std::accumulate(err.begin(), err.end(), 0.0) / err.size();
    // References: a random feature of B for each match (what a broken matcher scores), and the
    // nearest feature of B to the truth (the best any matcher of these feature points can do).
    double random = 0.0, best = 0.0;
    for (std::size_t k = 0; k < r.matches.size(); ++k) {
      PartialMatchResult one = r;
      double nearest = 1e300, sum = 0.0;
      for (int j = 0; j < static_cast<int>(r.featuresB.faces.size()); ++j) {
        one.matches = {r.matches[k]};
        one.matches[0].featureB = j;
        const double e = matchErrors(bunny, cut.mesh, one, cut.vertexMap)[0];
        nearest = std::min(nearest, e);
        sum += e;
      }
      random += sum / r.featuresB.faces.size();
      best += nearest;
    }
    random /= r.matches.size();
    best /= r.matches.size();
    qInfo("bunny vs 15%% cut: %zu matches, mean error %.3f sqrt(area) (nearest feature %.3f, random %.3f)", err.size(),
          mean, best, random);
    QVERIFY2(mean < 0.5 * random, qPrintable(QString("%1 vs random %2").arg(mean).arg(random)));
  }

  // Every CGAL demo mesh (holes, several components, degenerate faces, non-manifold edges): a cut
  // copy and a self-match with 6 feature points either work (finite errors, descriptors summing
  // to 1) or fail with InvalidInput naming the mesh. Nothing else may happen.
  void cgalDefectMeshes() {
    PARTSCOPE_REQUIRE_CGAL_MESHES();
    const std::filesystem::path dir = test::cgalMeshes();
    int matched = 0, refused = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      Mesh m;
      try {
        m = readMesh(e.path());
      } catch (const std::exception&) {
        continue;  // the reader's own tests cover these files
      }
      PartialMatchOptions o;
      o.features = 6;
      try {
        const PartialMatchResult r = matchPartial(m, m, o);
        for (double err : matchErrors(m, m, r, [&] {
               std::vector<int> id(static_cast<std::size_t>(m.numVertices()));
               std::iota(id.begin(), id.end(), 0);
               return id;
             }()))
          QVERIFY2(std::isfinite(err), e.path().filename().c_str());
        if (m.numFaces() >= 20) {
          const PartialCut c = cutGeodesicBall(m, 0.15, 1);
          matchPartial(m, c.mesh, o);
        }
        ++matched;
      } catch (const InvalidInput& ex) {
        QVERIFY2(std::string(ex.what()).find(m.name()) != std::string::npos, ex.what());
        ++refused;
      }
    }
    qInfo("CGAL meshes: %d matched, %d refused with a message", matched, refused);
    QVERIFY(matched >= 100);
  }

  void badInput() {
    const Mesh m = uvSphere(1.0, 8, 16);
    PartialMatchOptions o;
    o.features = 2;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, matchPartial(m, m, o));
    o = {};
    o.keepFraction = 0.0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, matchPartial(m, m, o));
    o = {};
    o.map.width = 0.0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, matchPartial(m, m, o));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, matchPartial(Mesh(), m, {}));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, featureSetFromFaces(m, {m.numFaces()}));
    const FeatureSet fs = featureSetFromFaces(m, {0, 5});
    QVERIFY_THROWS_EXCEPTION(InvalidInput, bilateralMap(m, fs, 0, 2));
    // Coincident points and points in different components give an all-zero map, not a crash.
    const FeatureSet same = featureSetFromFaces(m, {3, 3});
    QCOMPARE(bilateralMap(m, same, 0, 1).sum(), 0.0);
    Mesh::Vertices V(6, 3);
    V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 0, 0, 6, 0, 0, 5, 1, 0;
    Mesh::Faces F(2, 3);
    F << 0, 1, 2, 3, 4, 5;
    const Mesh two(V, F);
    const FeatureSet apart = featureSetFromFaces(two, {0, 1});
    QVERIFY(std::isinf(apart.distances(0, 1)));
    QCOMPARE(bilateralMap(two, apart, 0, 1).sum(), 0.0);
    const PartialMatchResult r = matchPartial(two, apart, two, apart, PartialMatchOptions{});
    QVERIFY(r.matches.size() <= 2);
    // One triangle gives one feature point: the error says how many it gives and how many faces it has.
    Mesh::Vertices V1(3, 3);
    V1 << 0, 0, 0, 1, 0, 0, 0, 1, 0;
    Mesh::Faces F1(1, 3);
    F1 << 0, 1, 2;
    const Mesh one(V1, F1, {}, "one");
    try {
      matchPartial(one, m, PartialMatchOptions{});
      QFAIL("a one-face mesh was matched");
    } catch (const InvalidInput& e) {
      QVERIFY2(std::string(e.what()).find("'one' gives 1 feature point(s) (it has 1 face(s))") != std::string::npos,
               e.what());
    }
  }
};

QTEST_GUILESS_MAIN(TestPartial)
#include "test_partial.moc"
