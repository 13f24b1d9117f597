// Tests of core/eval/segmentation_metrics: the benchmark's measures worked by hand on a 10 x 10 grid of unit cells
// (two columns splits, a refinement, segments by label and by piece, faces the reference leaves out), the cut
// discrepancy against the analytic mean radius of a square, the same answers on a finer grid (area-weighted), the
// region measures against their definitions summed over pairs of faces of an irregular mesh, the mean IoU, cuts
// in another component, the CGAL demo meshes with real defects, bad input and cancellation.
#include <QtTest>

#include <cmath>
#include <random>

#include "eval/segmentation_metrics.h"
#include "label_test_support.h"
#include "mesh/labels.h"
#include "test_meshes.h"
#include "test_support.h"
#include "util/errors.h"

using namespace partscope;

namespace {

constexpr int kN = 10;  // planeGrid(kN, kN): cells of size 1, area 100
std::vector<int> split(int at, int n = kN, double scale = 1.0) {
  return test::gridColumnLabels(n, [=](int i) { return i < at * scale ? 0 : 1; });
}
// The mean distance of a square of side a from its centre: a (sqrt(2) + asinh(1)) / 6.
double squareRadius(double a) { return a * (std::sqrt(2.0) + std::asinh(1.0)) / 6.0; }

}  // namespace

class TestSegmentationMetrics : public QObject {
  Q_OBJECT
 private slots:
  void samePartitionIsZeroWhateverTheIds() {
    const Mesh mesh = test::planeGrid(kN, kN);
    const std::vector<int> a = test::gridColumnLabels(kN, [](int i) { return i / 4; });
    const std::vector<int> b = test::gridColumnLabels(kN, [](int i) { return 7 - i / 4; });  // other ids, same regions
    const SegmentationMetrics m = compareSegmentations(mesh, a, b);
    QCOMPARE(m.segments, 3);
    QCOMPARE(m.referenceSegments, 3);
    QCOMPARE(m.comparedArea, 100.0);
    QCOMPARE(m.hammingDistance, 0.0);
    QCOMPARE(m.randIndexError, 0.0);
    QCOMPARE(m.globalConsistencyError, 0.0);
    QCOMPARE(m.localConsistencyError, 0.0);
    QCOMPARE(m.cutDiscrepancy, 0.0);
    QCOMPARE(m.cutLength, 20.0);
    QCOMPARE(m.referenceCutLength, 20.0);
  }

  void twoSplitsOneColumnApartByHand() {
    // S: columns 0-4 | 5-9 (50 + 50); R: 0-5 | 6-9 (60 + 40). Overlap [[50, 0], [10, 40]].
    const Mesh mesh = test::planeGrid(kN, kN);
    const SegmentationMetrics m = compareSegmentations(mesh, split(5), split(6));
    // Rm: R's left loses 10 outside S's left, R's right nothing; Rf: S's right loses 10.
    QVERIFY(std::abs(m.hammingMissing - 0.1) < 1e-12);
    QVERIFY(std::abs(m.hammingFalseAlarm - 0.1) < 1e-12);
    QVERIFY(std::abs(m.hammingDistance - 0.1) < 1e-12);
    // Column 5 (10%) is with S's right part and R's left: 2 (0.1 x 0.4) + 2 (0.1 x 0.5).
    QVERIFY(std::abs(m.randIndexError - 0.18) < 1e-12);
    // E(S, R) = 10 x 40/50 + 40 x 10/50 = 16; E(R, S) = 50 x 10/60 + 10 x 50/60 = 16.67; LCE: 10 x 0.8.
    QVERIFY(std::abs(m.globalConsistencyError - 0.16) < 1e-12);
    QVERIFY(std::abs(m.localConsistencyError - 0.08) < 1e-12);
    // Each cut is one edge from the other: CD = (1 + 1) / avgRadius, avgRadius of the 10 x 10 square.
    const double r = squareRadius(10.0);
    QVERIFY2(std::abs(m.cutDistanceToReference * r - 1.0) < 0.01,
             qPrintable(QString::number(m.cutDistanceToReference * r)));
    QVERIFY(std::abs(m.cutDistanceFromReference * r - 1.0) < 0.01);
    QVERIFY(std::abs(m.cutDiscrepancy - (m.cutDistanceToReference + m.cutDistanceFromReference)) < 1e-12);
    QCOMPARE(m.unreachableCutLength, 0.0);
  }

  void cutDiscrepancyHasTwoDirections() {
    // S cuts at x = 5 and x = 8, R at x = 5 only: S's points are 0 or 3 from R's cut (mean 1.5), R's are on S's.
    const Mesh mesh = test::planeGrid(kN, kN);
    const std::vector<int> s = test::gridColumnLabels(kN, [](int i) { return i < 5 ? 0 : i < 8 ? 1 : 2; });
    const SegmentationMetrics m = compareSegmentations(mesh, s, split(5));
    const double r = squareRadius(10.0);
    QVERIFY2(std::abs(m.cutDistanceToReference * r - 1.5) < 0.015,
             qPrintable(QString::number(m.cutDistanceToReference * r)));
    QCOMPARE(m.cutDistanceFromReference, 0.0);
    QCOMPARE(m.cutLength, 20.0);
    QCOMPARE(m.referenceCutLength, 10.0);
    // Swapping the two swaps the directions and the Hamming rates.
    const SegmentationMetrics w = compareSegmentations(mesh, split(5), s);
    QVERIFY(std::abs(w.cutDistanceFromReference - m.cutDistanceToReference) < 1e-12);
    QVERIFY(std::abs(w.hammingMissing - m.hammingFalseAlarm) < 1e-12);
    QVERIFY(std::abs(w.hammingFalseAlarm - m.hammingMissing) < 1e-12);
    // S refines R: R's right region is split, 20 of its 50 outside the piece covering most of it; no region of S
    // reaches outside one of R.
    QVERIFY(std::abs(m.hammingMissing - 0.2) < 1e-12);
    QCOMPARE(m.hammingFalseAlarm, 0.0);
  }

  void crossingCuts() {
    // S cuts at x = 5, R at y = 5: a point (5, y) of S's cut is |y - 5| from R's cut (along S's cut), 2.5 on
    // average, and the same the other way; an edge's two ends are at different distances here.
    const Mesh mesh = test::planeGrid(kN, kN);
    std::vector<int> rows(static_cast<std::size_t>(2 * kN * kN));
    for (int j = 0; j < kN; ++j)
      for (int i = 0; i < kN; ++i) test::setGridCell(rows, kN, i, j, j < 5 ? 0 : 1);
    const SegmentationMetrics m = compareSegmentations(mesh, split(5), rows);
    const double r = squareRadius(10.0);
    QVERIFY2(std::abs(m.cutDistanceToReference * r - 2.5) < 0.025,
             qPrintable(QString::number(m.cutDistanceToReference * r)));
    QVERIFY(std::abs(m.cutDistanceFromReference * r - 2.5) < 0.025);
    QVERIFY(std::abs(m.randIndexError - 0.5) < 1e-12);  // four quarters: half the pairs are treated differently
  }

  void refinementsHaveNoConsistencyError() {
    // One segment, and every face a segment, against two halves: GCE and LCE cannot see a refinement (the
    // weakness Chen et al. note); the Hamming rates and the Rand Index can.
    const Mesh mesh = test::planeGrid(kN, kN);
    const std::vector<int> halves = split(5);
    const SegmentationMetrics one = compareSegmentations(mesh, std::vector<int>(halves.size(), 0), halves);
    QCOMPARE(one.globalConsistencyError, 0.0);
    QCOMPARE(one.localConsistencyError, 0.0);
    QVERIFY(std::abs(one.randIndexError - 0.5) < 1e-12);
    QCOMPARE(one.hammingMissing, 0.0);
    QVERIFY(std::abs(one.hammingFalseAlarm - 0.5) < 1e-12);
    QVERIFY(std::isnan(one.cutDiscrepancy));  // one side has no cut
    std::vector<int> every(halves.size());
    for (std::size_t f = 0; f < every.size(); ++f) every[f] = static_cast<int>(f);
    const SegmentationMetrics all = compareSegmentations(mesh, every, halves);
    QCOMPARE(all.segments, 200);
    QVERIFY(all.globalConsistencyError < 1e-12);
    QVERIFY(all.randIndexError > 0.49);  // nearly every pair in one half is split
    QVERIFY(all.hammingMissing > 0.98);
    QVERIFY(std::isfinite(all.cutDiscrepancy));
    // Both without a cut: the same partition.
    const SegmentationMetrics none =
        compareSegmentations(mesh, std::vector<int>(halves.size(), 3), std::vector<int>(halves.size(), 1));
    QCOMPARE(none.cutDiscrepancy, 0.0);
    QCOMPARE(none.randIndexError, 0.0);
  }

  void segmentsByLabelOrByPiece() {
    // S: "a" at columns 0-1 and 8-9 (two pieces), "b" between; R the same with the right piece named "c".
    const Mesh mesh = test::planeGrid(kN, kN);
    const std::vector<int> s = test::gridColumnLabels(kN, [](int i) { return i < 2 || i >= 8 ? 0 : 1; });
    const std::vector<int> r = test::gridColumnLabels(kN, [](int i) { return i < 2 ? 0 : i >= 8 ? 2 : 1; });
    const SegmentationMetrics byLabel = compareSegmentations(mesh, s, r);
    QCOMPARE(byLabel.segments, 2);
    QCOMPARE(byLabel.referenceSegments, 3);
    QVERIFY(byLabel.randIndexError > 0.0);
    QVERIFY(std::abs(byLabel.hammingFalseAlarm - 0.2) < 1e-12);  // the "a" region loses one of its pieces
    QCOMPARE(byLabel.cutDiscrepancy, 0.0);                       // the cuts are the same edges
    SegmentationMetricsOptions o;
    o.unit = SegmentUnit::Pieces;
    const SegmentationMetrics byPiece = compareSegmentations(mesh, s, r, o);
    QCOMPARE(byPiece.segments, 3);
    QCOMPARE(byPiece.referenceSegments, 3);
    QCOMPARE(byPiece.randIndexError, 0.0);
    QCOMPARE(byPiece.hammingDistance, 0.0);
    QCOMPARE(byPiece.globalConsistencyError, 0.0);
  }

  void unlabelledFaces() {
    const Mesh mesh = test::planeGrid(kN, kN);
    // Faces the reference leaves unlabelled are left out: column 9 is compared nowhere, so S may put it anywhere.
    const std::vector<int> r = test::gridColumnLabels(kN, [](int i) { return i == 9 ? kUnlabelled : i < 5 ? 0 : 1; });
    const std::vector<int> s = test::gridColumnLabels(kN, [](int i) { return i == 9 ? 0 : i < 5 ? 0 : 1; });
    const SegmentationMetrics m = compareSegmentations(mesh, s, r);
    QCOMPARE(m.comparedArea, 90.0);
    QCOMPARE(m.randIndexError, 0.0);
    QCOMPARE(m.hammingDistance, 0.0);
    QCOMPARE(m.cutDiscrepancy, 0.0);  // the edges at x = 9 join a face that is not compared: no cut
    QCOMPARE(m.cutLength, 10.0);
    // Faces S leaves unlabelled are a segment of their own: column 0 unlabelled is a cut at x = 1.
    const std::vector<int> u = test::gridColumnLabels(kN, [](int i) { return i == 0 ? kUnlabelled : i < 5 ? 0 : 1; });
    const std::vector<int> cut = test::gridColumnLabels(kN, [](int i) { return i == 0 ? 2 : i < 5 ? 0 : 1; });
    const SegmentationMetrics a = compareSegmentations(mesh, u, split(5)),
                              b = compareSegmentations(mesh, cut, split(5));
    QVERIFY(a.randIndexError > 0.0);
    QCOMPARE(a.randIndexError, b.randIndexError);
    QCOMPARE(a.hammingDistance, b.hammingDistance);
    QCOMPARE(a.cutDiscrepancy, b.cutDiscrepancy);
  }

  void aFinerMeshGivesTheSameAnswers() {
    // Area-weighted: the 10 x 10 split on a 20 x 20 grid of the same square is the same comparison.
    const Mesh coarse = test::planeGrid(kN, kN), fine = test::planeGrid(2 * kN, kN);
    const SegmentationMetrics a = compareSegmentations(coarse, split(5), split(6));
    const SegmentationMetrics b = compareSegmentations(fine, split(5, 2 * kN, 2.0), split(6, 2 * kN, 2.0));
    QVERIFY(std::abs(a.randIndexError - b.randIndexError) < 1e-12);
    QVERIFY(std::abs(a.hammingDistance - b.hammingDistance) < 1e-12);
    QVERIFY(std::abs(a.globalConsistencyError - b.globalConsistencyError) < 1e-12);
    QVERIFY(std::abs(a.localConsistencyError - b.localConsistencyError) < 1e-12);
    QVERIFY2(std::abs(a.cutDiscrepancy - b.cutDiscrepancy) < 0.01 * a.cutDiscrepancy,
             qPrintable(QString("%1 %2").arg(a.cutDiscrepancy).arg(b.cutDiscrepancy)));
    QCOMPARE(b.cutLength, a.cutLength);
  }

  void regionMeasuresMatchTheirDefinitions() {
    // Random labelings of an icosphere (faces of unequal area), against the definitions summed over face pairs.
    const Mesh mesh = test::icosphere(2);
    const int F = mesh.numFaces();
    const Eigen::VectorXd& a = mesh.faceAreas();
    std::mt19937 rng(7);
    for (int trial = 0; trial < 4; ++trial) {
      std::vector<int> s(static_cast<std::size_t>(F)), r(static_cast<std::size_t>(F));
      for (int f = 0; f < F; ++f) {
        s[f] = static_cast<int>(rng() % (2 + trial));
        r[f] = static_cast<int>(rng() % 3) - (trial == 3 && f % 7 == 0 ? 3 : 0);  // trial 3: some reference -1
        if (r[f] < -1) r[f] = -1;
      }
      double A = 0.0, disagree = 0.0, sToR = 0.0, rToS = 0.0, local = 0.0;
      for (int f = 0; f < F; ++f) {
        if (r[f] < 0) continue;
        A += a[f];
        double sf = 0.0, rf = 0.0, sNotR = 0.0, rNotS = 0.0;  // areas of S(f), R(f), S(f) \ R(f), R(f) \ S(f)
        for (int g = 0; g < F; ++g) {
          if (r[g] < 0) continue;
          const bool sameS = s[g] == s[f], sameR = r[g] == r[f];
          if (sameS != sameR) disagree += a[f] * a[g];
          if (sameS) sf += a[g];
          if (sameR) rf += a[g];
          if (sameS && !sameR) sNotR += a[g];
          if (sameR && !sameS) rNotS += a[g];
        }
        sToR += a[f] * sNotR / sf;
        rToS += a[f] * rNotS / rf;
        local += a[f] * std::min(sNotR / sf, rNotS / rf);
      }
      // Hamming: per region of one, its area outside the region of the other that covers most of it.
      auto missing = [&](const std::vector<int>& from, const std::vector<int>& of) {
        std::map<int, std::map<int, double>> overlap;
        for (int f = 0; f < F; ++f)
          if (r[f] >= 0) overlap[of[f]][from[f]] += a[f];
        double sum = 0.0;
        for (const auto& [region, row] : overlap) {
          double total = 0.0, best = 0.0;
          for (const auto& [k, v] : row) total += v, best = std::max(best, v);
          sum += total - best;
        }
        return sum / A;
      };
      SegmentationMetricsOptions o;
      o.cutDiscrepancy = false;
      const SegmentationMetrics m = compareSegmentations(mesh, s, r, o);
      QVERIFY(std::abs(m.comparedArea - A) < 1e-9);
      QVERIFY(std::abs(m.randIndexError - disagree / (A * A)) < 1e-9);
      QVERIFY(std::abs(m.globalConsistencyError - std::min(sToR, rToS) / A) < 1e-9);
      QVERIFY(std::abs(m.localConsistencyError - local / A) < 1e-9);
      QVERIFY(std::abs(m.hammingMissing - missing(s, r)) < 1e-9);
      QVERIFY(std::abs(m.hammingFalseAlarm - missing(r, s)) < 1e-9);
      QVERIFY(m.localConsistencyError <= m.globalConsistencyError + 1e-12);
      QVERIFY(std::isnan(m.cutDiscrepancy));  // not asked for
    }
  }

  void meanIouLikeShapeNet() {
    const Mesh mesh = test::planeGrid(kN, kN);
    const Eigen::VectorXd& a = mesh.faceAreas();
    const std::vector<int> halves = split(5);
    QCOMPARE(meanPartIou(a, halves, halves, 2), 1.0);
    // All part 0: IoU 50/100 for part 0, 0 for part 1.
    QVERIFY(std::abs(meanPartIou(a, std::vector<int>(halves.size(), 0), halves, 2) - 0.25) < 1e-12);
    // A third part of the vocabulary that neither has counts 1.
    QVERIFY(std::abs(meanPartIou(a, halves, halves, 3) - 1.0) < 1e-12);
    // Split at 6 against 5: part 0 50/60, part 1 40/50.
    QVERIFY(std::abs(meanPartIou(a, split(6), halves, 2) - 0.5 * (50.0 / 60 + 40.0 / 50)) < 1e-12);
    // Unmatched (-1, or an id past the vocabulary) is in no part: part 1's faces labelled 5 lower part 1 only.
    const std::vector<int> unmatched = test::gridColumnLabels(kN, [](int i) { return i < 5 ? 0 : 5; });
    QVERIFY(std::abs(meanPartIou(a, unmatched, halves, 2) - 0.5) < 1e-12);
    // A face the reference leaves unlabelled is in no reference part; one a label claims widens its union:
    // column 9 unlabelled, claimed by part 0, gives part 0 50/60; left unlabelled, both IoUs are 1.
    const std::vector<int> r9 = test::gridColumnLabels(kN, [](int i) { return i == 9 ? kUnlabelled : i < 5 ? 0 : 1; });
    const std::vector<int> s9 = test::gridColumnLabels(kN, [](int i) { return i < 5 || i == 9 ? 0 : 1; });
    QVERIFY(std::abs(meanPartIou(a, s9, r9, 2) - 0.5 * (50.0 / 60 + 1.0)) < 1e-12);
    QCOMPARE(meanPartIou(a, r9, r9, 2), 1.0);
    // Through a mapping of label ids to parts: the halves under swapped ids, mapped back, score 1; an id the
    // mapping lacks is refused.
    const std::vector<int> swapped = test::gridColumnLabels(kN, [](int i) { return i < 5 ? 1 : 0; });
    QCOMPARE(meanPartIou(a, swapped, halves, 2, {1, 0}), 1.0);
    QCOMPARE(meanPartIou(a, swapped, halves, 2, {-1, 0}), 0.5 * (0.0 + 1.0));  // label 0 (the right half) unmatched
    QVERIFY_THROWS_EXCEPTION(InvalidInput, meanPartIou(a, swapped, halves, 2, {1}));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, meanPartIou(a, halves, halves, 0));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, meanPartIou(a, std::vector<int>(3, 0), halves, 2));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, meanPartIou(a, halves, std::vector<int>(halves.size(), 4), 2));
  }

  void cutsInAnotherComponentAreLeftOut() {
    // Two unit-cell grids side by side, not joined: S cuts the first, R the second and the first one column off.
    const Mesh g = test::planeGrid(kN, kN);
    Mesh::Vertices V(2 * g.numVertices(), 3);
    V << g.vertices(), g.vertices().rowwise() + Eigen::RowVector3d(20, 0, 0);
    Mesh::Faces Fc(2 * g.numFaces(), 3);
    Fc << g.faces(), g.faces().array() + g.numVertices();
    const Mesh two(V, Fc);
    std::vector<int> s = split(5), r = split(6);
    s.insert(s.end(), g.numFaces(), 2);         // no cut in the second grid
    for (int l : split(3)) r.push_back(l + 3);  // a cut at x = 3 of the second grid
    const SegmentationMetrics m = compareSegmentations(two, s, r);
    QCOMPARE(m.unreachableCutLength, 10.0);  // R's cut in the second grid
    QVERIFY(std::isfinite(m.cutDiscrepancy));
  }

  void manySegments() {
    // Every face its own segment on both sides (80,000 faces, other ids): a dense overlap of segments x segments
    // would need 51 GB; the sparse one gives the same partition, 0 everywhere. Against one segment per column pair:
    // each face of a 2 x 200 cell block is 1/800 of it, so GCE is 0 (a refinement) and Rf = 0.
    const int n = 200;
    const Mesh mesh = test::planeGrid(n, n);
    std::vector<int> a(static_cast<std::size_t>(mesh.numFaces())), b(a.size());
    for (std::size_t f = 0; f < a.size(); ++f) a[f] = static_cast<int>(f), b[f] = static_cast<int>(3 * a.size() - f);
    const SegmentationMetrics same = compareSegmentations(mesh, a, b);
    QCOMPARE(same.segments, mesh.numFaces());
    QCOMPARE(same.randIndexError, 0.0);
    QCOMPARE(same.hammingDistance, 0.0);
    QCOMPARE(same.cutDiscrepancy, 0.0);
    const SegmentationMetrics blocks =
        compareSegmentations(mesh, a, test::gridColumnLabels(n, [](int i) { return i / 2; }));
    QCOMPARE(blocks.referenceSegments, n / 2);
    QVERIFY(blocks.globalConsistencyError < 1e-12);
    QCOMPARE(blocks.hammingFalseAlarm, 0.0);
    QVERIFY(std::abs(blocks.hammingMissing - (1.0 - 1.0 / 800)) < 1e-9);
  }

  void meansOverShapes() {
    // The cut discrepancy's mean is over the comparisons where it is defined; the others over all.
    const Mesh mesh = test::planeGrid(kN, kN);
    const SegmentationMetrics a = compareSegmentations(mesh, split(5), split(6));
    const SegmentationMetrics one = compareSegmentations(mesh, std::vector<int>(2 * kN * kN, 0), split(5));
    QVERIFY(std::isnan(one.cutDiscrepancy));
    int withCut = -1;
    const SegmentationMetrics m = meanSegmentationMetrics({a, one}, &withCut);
    QCOMPARE(withCut, 1);
    QCOMPARE(m.cutDiscrepancy, a.cutDiscrepancy);
    QCOMPARE(m.cutDistanceToReference, a.cutDistanceToReference);
    QVERIFY(std::abs(m.randIndexError - 0.5 * (a.randIndexError + one.randIndexError)) < 1e-15);
    QVERIFY(std::abs(m.hammingFalseAlarm - 0.5 * (a.hammingFalseAlarm + one.hammingFalseAlarm)) < 1e-15);
    QVERIFY(std::abs(m.localConsistencyError - 0.5 * a.localConsistencyError) < 1e-15);
    QCOMPARE(m.comparedArea, 100.0);
    QVERIFY(std::isnan(meanSegmentationMetrics({one}, &withCut).cutDiscrepancy));
    QCOMPARE(withCut, 0);
    QCOMPARE(meanSegmentationMetrics({}).randIndexError, 0.0);
  }

  // The CGAL demo's meshes with real defects (several components, boundaries, non-manifold edges, degenerate faces):
  // 5 parts against 6 by nearest seeded centroid, 10% of the reference unlabelled. Every measure is in range (CD
  // finite or undefined), LCE <= GCE, swapping the two swaps the Hamming rates and CD's directions and keeps the
  // rest, and a partition against itself under other ids scores 0.
  void cgalDefectMeshes() {
    PARTSCOPE_REQUIRE_CGAL_MESHES();
    const std::filesystem::path dir = test::cgalMeshes();
    int passed = 0;
    const int checked = test::forEachReadableMesh(dir, 300000, [&](const std::string& name, const Mesh& mesh) {
      std::mt19937 rng(5);
      const std::vector<int> s = test::nearestCentroidParts(mesh, 5, rng);
      std::vector<int> r = test::nearestCentroidParts(mesh, 6, rng);
      for (std::size_t f = 0; f < r.size(); f += 10) r[f] = kUnlabelled;
      const SegmentationMetrics a = compareSegmentations(mesh, s, r);
      const char* what = name.c_str();
      for (double x : {a.hammingDistance, a.hammingMissing, a.hammingFalseAlarm, a.randIndexError,
                       a.globalConsistencyError, a.localConsistencyError})
        QVERIFY2(x >= 0.0 && x <= 1.0, what);
      QVERIFY2(a.localConsistencyError <= a.globalConsistencyError + 1e-12, what);
      QVERIFY2(std::isnan(a.cutDiscrepancy) || (std::isfinite(a.cutDiscrepancy) && a.cutDiscrepancy >= 0.0), what);
      // Swapping the two also swaps which faces are left out (the reference's unlabelled ones), so the symmetry is
      // checked with those faces unlabelled in both.
      std::vector<int> s2 = s;
      for (std::size_t f = 0; f < s2.size(); ++f)
        if (r[f] < 0) s2[f] = kUnlabelled;
      const SegmentationMetrics c = compareSegmentations(mesh, s2, r), d = compareSegmentations(mesh, r, s2);
      QVERIFY2(std::abs(c.randIndexError - d.randIndexError) < 1e-12, what);
      QVERIFY2(std::abs(c.hammingMissing - d.hammingFalseAlarm) < 1e-12, what);
      QVERIFY2(std::abs(c.globalConsistencyError - d.globalConsistencyError) < 1e-12, what);
      QVERIFY2(std::isnan(c.cutDiscrepancy) ? std::isnan(d.cutDiscrepancy)
                                            : std::abs(c.cutDistanceToReference - d.cutDistanceFromReference) < 1e-9,
               what);
      std::vector<int> renamed = s;
      for (int& l : renamed) l = 10 - l;
      const SegmentationMetrics same = compareSegmentations(mesh, renamed, s);
      QVERIFY2(same.randIndexError == 0.0 && same.hammingDistance == 0.0 && same.globalConsistencyError == 0.0 &&
                   (same.cutDiscrepancy == 0.0 || std::isnan(same.cutDiscrepancy)),
               what);
      ++passed;
    });
    QCOMPARE(passed, checked);
    QVERIFY(checked > 100);
  }

  void badInputAndCancel() {
    const Mesh mesh = test::planeGrid(kN, kN);
    const std::vector<int> ok = split(5);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, compareSegmentations(mesh, std::vector<int>(3, 0), ok));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, compareSegmentations(mesh, ok, std::vector<int>(ok.size(), -2)));
    auto token = std::make_shared<CancelToken>();
    token->cancel();
    QVERIFY_THROWS_EXCEPTION(Cancelled, compareSegmentations(mesh, ok, ok, {}, RunControl({}, token)));
  }
};

QTEST_APPLESS_MAIN(TestSegmentationMetrics)
#include "test_segmentation_metrics.moc"
