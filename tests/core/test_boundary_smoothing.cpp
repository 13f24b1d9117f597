// Tests of core/mesh/boundary_smoothing: a grid folded at a right angle, whose true part boundary
// is the fold (a sharp edge); a ragged A/B boundary next to it must move onto the fold.
#include <QtTest>

#include <algorithm>
#include <map>

#include "mesh/boundary_smoothing.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "test_support.h"
#include "util/errors.h"

using namespace partscope;

namespace {

constexpr int kN = 16;    // cells per side
constexpr int kFold = 8;  // the fold is the vertex column i == kFold

// n x n grid of unit cells, 2 triangles per cell (faces 2c, 2c+1 for cell c = j*n + i); vertices
// with i <= kFold lie in z = 0, the rest rise along z: a 90 degree fold at x = kFold.
Mesh foldedGrid() {
  Mesh::Vertices V((kN + 1) * (kN + 1), 3);
  for (int j = 0; j <= kN; ++j)
    for (int i = 0; i <= kN; ++i) {
      if (i <= kFold)
        V.row(j * (kN + 1) + i) << i, j, 0.0;
      else
        V.row(j * (kN + 1) + i) << kFold, j, i - kFold;
    }
  Mesh::Faces F(2 * kN * kN, 3);
  int f = 0;
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      const int a = j * (kN + 1) + i, b = a + 1, c = a + kN + 2, d = a + kN + 1;
      F.row(f++) << a, b, c;
      F.row(f++) << a, c, d;
    }
  return Mesh(V, F, {}, "folded");
}

int cellColumn(int face) { return (face / 2) % kN; }
int cellRow(int face) { return (face / 2) / kN; }

}  // namespace

class TestBoundarySmoothing : public QObject {
  Q_OBJECT
 private slots:
  void raggedBoundaryMovesOntoSharpEdge() {
    const Mesh mesh = foldedGrid();
    const int A = 1, B = 4;
    std::vector<int> labels(mesh.numFaces());
    int wrongBefore = 0;
    for (int f = 0; f < mesh.numFaces(); ++f) {
      // zig-zag: the A/B boundary sits one cell left or right of the fold, alternating per row
      const int boundary = kFold + ((cellRow(f) % 2) ? 1 : -1);
      labels[f] = cellColumn(f) < boundary ? A : B;
      wrongBefore += labels[f] != (cellColumn(f) < kFold ? A : B);
    }
    QVERIFY(wrongBefore > 0);
    const BoundarySmoothingResult r = smoothLabelBoundary(mesh, labels, A, B);
    QCOMPARE(r.changedFaces, wrongBefore);
    QVERIFY(r.energyAfter < r.energyBefore);
    for (int f = 0; f < mesh.numFaces(); ++f) QCOMPARE(r.labels[f], cellColumn(f) < kFold ? A : B);
  }

  void facesOutsideBandAndOtherLabelsNeverChange() {
    const Mesh mesh = foldedGrid();
    const int A = 0, B = 2, C = 7;
    std::vector<int> labels(mesh.numFaces());
    for (int f = 0; f < mesh.numFaces(); ++f) {
      const int boundary = kFold + ((cellRow(f) % 2) ? 1 : -1);
      labels[f] = cellColumn(f) < boundary ? A : B;
      if (cellColumn(f) == 0 || cellRow(f) == kN - 1) labels[f] = C;  // an unrelated part
    }
    // Strongly prefer straight boundaries: the cut would like to move far, but the band limits it.
    BoundarySmoothingOptions opt;
    opt.bandRings = 1;
    const BoundarySmoothingResult r = smoothLabelBoundary(mesh, labels, A, B, opt);
    const FaceAdjacency& adj = mesh.adjacency();
    // Recompute the band independently: A/B faces within 1 ring of an A/B-boundary face.
    std::vector<bool> ring0(mesh.numFaces(), false);
    for (int f = 0; f < mesh.numFaces(); ++f)
      for (int k = adj.offsets[f]; k < adj.offsets[f + 1]; ++k) {
        const int g = adj.neighbours[k];
        if ((labels[f] == A && labels[g] == B) || (labels[f] == B && labels[g] == A)) ring0[f] = true;
      }
    int changed = 0;
    for (int f = 0; f < mesh.numFaces(); ++f) {
      bool inBand = ring0[f];
      for (int k = adj.offsets[f]; k < adj.offsets[f + 1]; ++k) inBand = inBand || ring0[adj.neighbours[k]];
      inBand = inBand && (labels[f] == A || labels[f] == B);
      if (r.labels[f] != labels[f]) {
        ++changed;
        QVERIFY2(inBand, qPrintable(QString("face %1 outside the band changed").arg(f)));
        QVERIFY(r.labels[f] == A || r.labels[f] == B);
      }
      if (labels[f] == C) QCOMPARE(r.labels[f], C);
    }
    QCOMPARE(changed, r.changedFaces);
  }

  void noSharedBoundaryIsANoOp() {
    const Mesh mesh = foldedGrid();
    std::vector<int> labels(mesh.numFaces(), 3);
    const BoundarySmoothingResult r = smoothLabelBoundary(mesh, labels, 3, 5);
    QCOMPARE(r.changedFaces, 0);
    QCOMPARE(r.bandFaces, 0);
    QVERIFY(r.labels == labels);
  }

  // Real shape: invariants (only A/B faces in the band change, only into A or B; the cut never
  // raises the energy; a second pass changes little or nothing).
  void realShapeInvariants() {
    PARTSCOPE_REQUIRE_SHARED_DATA();
    const auto dir = test::sharedData() / "labeledDb" / "Chair";
    const Mesh mesh = readMesh(dir / "101.off");
    const Labeling truth = readLabels(dir / "101_labels.txt", mesh);
    // The pair of labels sharing the longest boundary.
    const FaceAdjacency& adj = mesh.adjacency();
    std::map<std::pair<int, int>, double> shared;
    for (int f = 0; f < mesh.numFaces(); ++f)
      for (int k = adj.offsets[f]; k < adj.offsets[f + 1]; ++k) {
        const int a = truth.faceLabels[f], b = truth.faceLabels[adj.neighbours[k]];
        if (a >= 0 && b >= 0 && a < b) shared[{a, b}] += adj.edgeLength[k];
      }
    QVERIFY(!shared.empty());
    const auto best = std::max_element(shared.begin(), shared.end(),
                                       [](const auto& x, const auto& y) { return x.second < y.second; });
    const auto [A, B] = best->first;
    const BoundarySmoothingResult r = smoothLabelBoundary(mesh, truth.faceLabels, A, B);
    QVERIFY(r.bandFaces > 0);
    QVERIFY(r.energyAfter <= r.energyBefore + 1e-9 * std::abs(r.energyBefore));
    int changed = 0;
    for (int f = 0; f < mesh.numFaces(); ++f)
      if (r.labels[f] != truth.faceLabels[f]) {
        ++changed;
        QVERIFY(truth.faceLabels[f] == A || truth.faceLabels[f] == B);
        QVERIFY(r.labels[f] == A || r.labels[f] == B);
      }
    QCOMPARE(changed, r.changedFaces);
    QVERIFY(changed < r.bandFaces);
  }

  // Longest shared boundary on the unit-cell grid: label 0 = columns 0-3; columns 4-15 are label
  // 2 in rows 0..split-1 and label 1 above. 0 shares 16 - split unit edges with 1 and split with 2;
  // 2 shares 12 with 1 (the row boundary), split with 0.
  void longestBoundaryNeighbourCountsSharedEdgeLength() {
    const Mesh mesh = foldedGrid();
    auto labelsFor = [&](int split) {
      std::vector<int> l(mesh.numFaces());
      for (int f = 0; f < mesh.numFaces(); ++f) l[f] = cellColumn(f) < 4 ? 0 : (cellRow(f) < split ? 2 : 1);
      return l;
    };
    std::vector<int> labels = labelsFor(3);
    QCOMPARE(longestBoundaryNeighbour(mesh, labels, 0), 1);  // 13 > 3
    QCOMPARE(longestBoundaryNeighbour(mesh, labels, 2), 1);  // 12 > 3
    QCOMPARE(longestBoundaryNeighbour(mesh, labels, 1), 0);  // 13 > 12
    labels = labelsFor(10);
    QCOMPARE(longestBoundaryNeighbour(mesh, labels, 0), 2);  // 10 > 6
    QCOMPARE(longestBoundaryNeighbour(mesh, labels, 1), 2);  // 12 > 6
    labels = labelsFor(8);
    QCOMPARE(longestBoundaryNeighbour(mesh, labels, 0), 1);  // 8 == 8: the smaller id
    // Unlabelled faces are no neighbour: column 3 unlabelled isolates label 0.
    for (int f = 0; f < mesh.numFaces(); ++f)
      if (cellColumn(f) == 3) labels[f] = kUnlabelled;
    QCOMPARE(longestBoundaryNeighbour(mesh, labels, 0), -1);
    QCOMPARE(longestBoundaryNeighbour(mesh, labels, 5), -1);  // absent label
    QCOMPARE(longestBoundaryNeighbour(mesh, labels, kUnlabelled), -1);
    std::vector<int> shortLabels(mesh.numFaces() - 1, 0);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, longestBoundaryNeighbour(mesh, shortLabels, 0));
  }

  void badInputThrows() {
    const Mesh mesh = foldedGrid();
    std::vector<int> labels(mesh.numFaces(), 0);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, smoothLabelBoundary(mesh, labels, 1, 1));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, smoothLabelBoundary(mesh, labels, -1, 1));
    std::vector<int> shortLabels(mesh.numFaces() - 1, 0);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, smoothLabelBoundary(mesh, shortLabels, 0, 1));
    BoundarySmoothingOptions opt;
    opt.bandRings = 0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, smoothLabelBoundary(mesh, labels, 0, 1, opt));
  }
};

QTEST_GUILESS_MAIN(TestBoundarySmoothing)
#include "test_boundary_smoothing.moc"
