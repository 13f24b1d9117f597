// Tests of core/mesh/label_cleanup: a 10 x 10 grid of unit cells (two triangles each, every edge of
// length 1) whose answers are known by construction, the example glasses for invariants on real
// labels, and bad input.
#include <QtTest>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "mesh/export.h"
#include "mesh/label_cleanup.h"
#include "mesh/labels.h"
#include "label_test_support.h"
#include "mesh/mesh_io.h"
#include "test_meshes.h"
#include "test_support.h"
#include "util/errors.h"

using namespace partscope;

namespace {

constexpr int kN = 10;
// Cell (column i, row j) of test::planeGrid(kN, kN): faces 2c and 2c+1, c = j * kN + i.
void setCell(std::vector<int>& labels, int i, int j, int label) { test::setGridCell(labels, kN, i, j, label); }
int cellLabel(const std::vector<int>& labels, int i, int j) {
  return labels[static_cast<std::size_t>(2 * (j * kN + i))];
}
// Columns 0-4 labelled `left`, 5-9 `right`.
std::vector<int> halves(int left, int right) {
  return test::gridColumnLabels(kN, [=](int i) { return i < kN / 2 ? left : right; });
}
SmallPieceOptions share(double fraction) {
  SmallPieceOptions o;
  o.maxAreaFraction = fraction;
  return o;
}

}  // namespace

class TestLabelCleanup : public QObject {
  Q_OBJECT
 private slots:
  // A speck of the other label, a speck of a third label and a hole, each one cell (1% of the area),
  // inside the two halves: all three take the label around them.
  void specksAndHolesJoinThePartAroundThem() {
    const Mesh mesh = test::planeGrid(kN, kN);
    std::vector<int> labels = halves(0, 1);
    setCell(labels, 2, 2, 1);            // the right half's label inside the left half
    setCell(labels, 1, 7, 2);            // a third label
    setCell(labels, 7, 5, kUnlabelled);  // a hole in the right half
    const SmallPieceResult r = removeSmallPieces(mesh, labels, share(0.02));
    QCOMPARE(r.labels, halves(0, 1));
    QCOMPARE(r.piecesBefore, 5);
    QCOMPARE(r.piecesAfter, 2);
    QCOMPARE(r.piecesRemoved, 3);
    QCOMPARE(r.changedFaces, 6);
    QCOMPARE(r.changedArea, 3.0);
    QCOMPARE(r.smallPiecesLeft, 0);
    // At or below the specks' share nothing is small: pieces below the share change, not at it.
    const SmallPieceResult none = removeSmallPieces(mesh, labels, share(0.01));
    QCOMPARE(none.labels, labels);
    QCOMPARE(none.changedFaces, 0);
    QCOMPARE(removeSmallPieces(mesh, labels, share(0.0)).labels, labels);
  }

  // On the boundary a speck joins the side it shares the longest boundary with; on a tie, the
  // smaller label id.
  void boundarySpecksJoinTheLongestBorder() {
    const Mesh mesh = test::planeGrid(kN, kN);
    {
      std::vector<int> labels = halves(3, 1);
      setCell(labels, 5, 4, 2);  // two cells of column 5 (right side): 2 edges on the left, 4 on the right
      setCell(labels, 5, 5, 2);
      const SmallPieceResult r = removeSmallPieces(mesh, labels, share(0.05));
      QCOMPARE(cellLabel(r.labels, 5, 4), 1);
      QCOMPARE(cellLabel(r.labels, 5, 5), 1);
    }
    {
      std::vector<int> labels = halves(3, 1);
      setCell(labels, 4, 6, 2);  // one cell of column 4: 3 edges on the left, 1 on the right
      QCOMPARE(cellLabel(removeSmallPieces(mesh, labels, share(0.05)).labels, 4, 6), 3);
    }
    {
      std::vector<int> labels = halves(3, 1);
      setCell(labels, 4, 5, 2);  // across the boundary: 3 edges on each side, so label 1 (< 3)
      setCell(labels, 5, 5, 2);
      const SmallPieceResult r = removeSmallPieces(mesh, labels, share(0.05));
      QCOMPARE(cellLabel(r.labels, 4, 5), 1);
      QCOMPARE(cellLabel(r.labels, 5, 5), 1);
      QCOMPARE(r.changedFaces, 4);
    }
  }

  // A labelled speck inside a small hole: it waits (its only neighbour is unlabelled), the hole
  // fills from the part around it, then the speck joins that part.
  void aSpeckInsideAHoleJoinsOnceTheHoleFills() {
    const Mesh mesh = test::planeGrid(kN, kN);
    std::vector<int> labels(2 * kN * kN, 0);
    for (int j = 3; j <= 5; ++j)
      for (int i = 3; i <= 5; ++i) setCell(labels, i, j, kUnlabelled);
    setCell(labels, 4, 4, 2);
    const SmallPieceResult r = removeSmallPieces(mesh, labels, share(0.10));
    QCOMPARE(r.labels, std::vector<int>(2 * kN * kN, 0));
    QCOMPARE(r.piecesRemoved, 2);
    // With fillHoles off the hole stays, and so does the speck it holds.
    SmallPieceOptions o = share(0.10);
    o.fillHoles = false;
    const SmallPieceResult kept = removeSmallPieces(mesh, labels, o);
    QCOMPARE(kept.labels, labels);
    QCOMPARE(kept.smallPiecesLeft, 2);
  }

  // Labels are never taken away: a speck inside a large unlabelled region stays.
  void aSpeckInUnlabelledSurroundingsStays() {
    const Mesh mesh = test::planeGrid(kN, kN);
    std::vector<int> labels(2 * kN * kN, kUnlabelled);
    setCell(labels, 4, 4, 2);
    const SmallPieceResult r = removeSmallPieces(mesh, labels, share(0.05));
    QCOMPARE(r.labels, labels);
    QCOMPARE(r.smallPiecesLeft, 1);
    QCOMPARE(r.piecesAfter, 2);
  }

  // Kept labels do not change; labels listed as no target are not taken (the app's locked and
  // hidden labels).
  void keptLabelsStayAndNoTargetLabelsAreNotTaken() {
    const Mesh mesh = test::planeGrid(kN, kN);
    std::vector<int> labels = halves(0, 1);
    setCell(labels, 2, 2, 1);  // speck of 1 in the left half
    setCell(labels, 7, 7, 0);  // speck of 0 in the right half
    SmallPieceOptions keep = share(0.02);
    keep.keepLabels = {1};
    const SmallPieceResult r = removeSmallPieces(mesh, labels, keep);
    QCOMPARE(cellLabel(r.labels, 2, 2), 1);  // kept
    QCOMPARE(cellLabel(r.labels, 7, 7), 1);  // joins the kept label's half: painting with it adds faces
    QCOMPARE(r.smallPiecesLeft, 1);
    SmallPieceOptions noTarget = share(0.02);
    noTarget.noTargetLabels = {1};
    const SmallPieceResult q = removeSmallPieces(mesh, labels, noTarget);
    QCOMPARE(cellLabel(q.labels, 2, 2), 0);
    QCOMPARE(cellLabel(q.labels, 7, 7), 0);  // its only neighbour is label 1
    QCOMPARE(q.smallPiecesLeft, 1);
  }

  // The example glasses' labels with single-face specks of another label placed inside their parts
  // (away from boundaries and from each other): one pass gives the labels back exactly, a second pass
  // changes nothing, and every small piece left has no labelled neighbour.
  void specksOnRealLabelsGoBackExactly() {
    const std::filesystem::path dir = test::examples() / "glasses";
    for (const char* name : {"46", "47", "52", "53", "58", "60"}) {
      const Mesh mesh = readMesh(dir / (std::string(name) + ".off"));
      const Labeling truth = readLabels(dir / (std::string(name) + "_labels.txt"), mesh);
      std::vector<int> specked = truth.faceLabels;
      const std::vector<int> sites = test::speckSites(mesh, truth.faceLabels, 20, 5);
      const int specks = static_cast<int>(sites.size());
      for (int f : sites) specked[f] = (truth.faceLabels[f] + 1) % truth.numLabels();
      QCOMPARE(specks, 20);
      const SmallPieceOptions o = share(0.01);
      const SmallPieceResult r = removeSmallPieces(mesh, specked, o);
      QCOMPARE(r.labels, truth.faceLabels);
      QCOMPARE(r.piecesRemoved, specks);
      QCOMPARE(r.changedFaces, specks);
      const SmallPieceResult again = removeSmallPieces(mesh, r.labels, o);
      QCOMPARE(again.changedFaces, 0);
      QCOMPARE(again.piecesBefore, r.piecesAfter);
      int n = 0;
      const std::vector<int> after = labelSegments(mesh, r.labels, &n);
      QCOMPARE(n, r.piecesAfter);
      const auto border = segmentBorders(mesh, after, n);
      std::vector<double> area(static_cast<std::size_t>(n), 0.0);
      std::vector<int> labelOf(static_cast<std::size_t>(n));
      for (int f = 0; f < mesh.numFaces(); ++f) {
        area[after[f]] += mesh.faceAreas()[f];
        labelOf[after[f]] = r.labels[f];
      }
      for (int p = 0; p < n; ++p) {
        if (area[p] >= 0.01 * mesh.totalArea()) continue;
        for (const auto& [q, length] : border[p]) QCOMPARE(labelOf[q], kUnlabelled);
      }
    }
  }

  // The CGAL demo's meshes with real defects (several components, boundaries, non-manifold edges,
  // degenerate faces): five parts by nearest seeded centroid, 1% of the faces specked with another part
  // and 0.2% unlabelled. Every run ends; no labelled face becomes unlabelled; only faces of the input's
  // small pieces change; a second pass changes nothing.
  void cgalDefectMeshes() {
    PARTSCOPE_REQUIRE_CGAL_MESHES();
    const std::filesystem::path dir = test::cgalMeshes();
    int cleaned = 0, changedMeshes = 0;
    const int seen = test::forEachReadableMesh(dir, 300000, [&](const std::string& name, const Mesh& mesh) {
      const int F = mesh.numFaces();
      std::mt19937 rng(3);
      std::uniform_int_distribution<int> anyFace(0, F - 1);
      std::vector<int> labels = test::nearestCentroidParts(mesh, 5, rng);
      for (int i = 0; i < F / 100; ++i) labels[anyFace(rng)] = static_cast<int>(rng() % 5);
      for (int i = 0; i < F / 500; ++i) labels[anyFace(rng)] = kUnlabelled;
      const SmallPieceResult r = removeSmallPieces(mesh, labels);
      QCOMPARE(r.labels.size(), labels.size());
      int n = 0;
      const std::vector<int> seg = labelSegments(mesh, labels, &n);
      std::vector<double> area(static_cast<std::size_t>(n), 0.0);
      for (int f = 0; f < F; ++f) area[seg[f]] += mesh.faceAreas()[f];
      for (int f = 0; f < F; ++f) {
        if (r.labels[f] == labels[f]) continue;
        QVERIFY2(r.labels[f] >= 0 && r.labels[f] < 5, name.c_str());
        QVERIFY2(area[seg[f]] < 0.001 * mesh.totalArea(), name.c_str());
      }
      QVERIFY2(removeSmallPieces(mesh, r.labels).changedFaces == 0, name.c_str());
      ++cleaned;
      changedMeshes += r.changedFaces > 0;
    });  // the bench covers meshes over 300K faces
    QCOMPARE(cleaned, seen);
    qInfo("%d CGAL meshes cleaned, %d of them changed", cleaned, changedMeshes);
    QVERIFY(cleaned >= 100);
  }

  // The small pieces to step through: smallest first (ties by first face), each with its label, area and
  // faces; hidden labels left out; nothing at a share no piece is below.
  void smallPiecesAreFoundSmallestFirst() {
    const Mesh mesh = test::planeGrid(kN, kN);
    std::vector<int> labels = halves(0, 1);
    setCell(labels, 7, 5, kUnlabelled);  // one cell, a hole
    setCell(labels, 2, 2, 1);            // two cells
    setCell(labels, 2, 3, 1);
    setCell(labels, 1, 7, 2);  // one cell (faces 142-143, after the hole's 114-115)
    const std::vector<LabelPiece> p = findSmallPieces(mesh, labels, 0.05);
    QCOMPARE(p.size(), std::size_t(3));
    QCOMPARE(p[0].area, 1.0);
    QCOMPARE(p[1].area, 1.0);
    QCOMPARE(p[2].area, 2.0);
    QCOMPARE(p[0].label, kUnlabelled);  // faces 114-115 come before 142-143
    QCOMPARE(p[0].faces, (std::vector<int>{114, 115}));
    QCOMPARE(p[1].label, 2);
    QCOMPARE(p[2].label, 1);
    QCOMPARE(p[2].faces.size(), std::size_t(4));
    QCOMPARE(findSmallPieces(mesh, labels, 0.05, {1, kUnlabelled}).size(), std::size_t(1));
    QVERIFY(findSmallPieces(mesh, labels, 0.01).empty());
    QVERIFY_THROWS_EXCEPTION(InvalidInput, findSmallPieces(mesh, labels, 1.0));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, findSmallPieces(mesh, std::vector<int>(3, 0), 0.05));
  }

  void badInput() {
    const Mesh mesh = test::planeGrid(kN, kN);
    const std::vector<int> labels = halves(0, 1);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, removeSmallPieces(mesh, std::vector<int>(7, 0)));
    std::vector<int> bad = labels;
    bad[3] = -2;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, removeSmallPieces(mesh, bad));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, removeSmallPieces(mesh, labels, share(1.0)));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, removeSmallPieces(mesh, labels, share(-0.1)));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, removeSmallPieces(mesh, labels, share(std::nan(""))));
    auto token = std::make_shared<CancelToken>();
    token->cancel();
    std::vector<int> specked = labels;
    setCell(specked, 2, 2, 1);
    QVERIFY_THROWS_EXCEPTION(Cancelled, removeSmallPieces(mesh, specked, share(0.02), RunControl({}, token)));
  }

  // Split: the largest piece keeps the label, the next pieces by area become "<name> 2", ... (numbers no
  // label has), pieces under the share stay; equal areas go by their first face.
  void splittingALabelIntoItsPieces() {
    const Mesh mesh = test::planeGrid(kN, kN);
    Labeling l;
    l.labelId("ground");
    l.labelId("legs");
    l.faceLabels.assign(2 * kN * kN, 0);
    for (int j = 6; j <= 8; ++j)
      for (int i = 6; i <= 8; ++i) setCell(l.faceLabels, i, j, 1);  // 9 cells
    for (int j = 0; j <= 1; ++j)
      for (int i = 0; i <= 1; ++i) setCell(l.faceLabels, i, j, 1);  // 4 cells
    setCell(l.faceLabels, 4, 4, 1);                                 // 1 cell
    const LabelSplit s = splitLabelIntoPieces(mesh, l, 1, 0.02);
    QCOMPARE(s.labels.names, (std::vector<std::string>{"ground", "legs", "legs 2"}));
    QCOMPARE(s.newLabels, std::vector<int>{2});
    QCOMPARE(s.smallPiecesKept, 1);
    QCOMPARE(cellLabel(s.labels.faceLabels, 7, 7), 1);
    QCOMPARE(cellLabel(s.labels.faceLabels, 0, 0), 2);
    QCOMPARE(cellLabel(s.labels.faceLabels, 4, 4), 1);
    QCOMPARE(cellLabel(s.labels.faceLabels, 3, 3), 0);
    // With share 0 every piece splits; a name that exists is skipped.
    Labeling taken = l;
    taken.labelId("legs 2");
    const LabelSplit all = splitLabelIntoPieces(mesh, taken, 1, 0.0);
    QCOMPARE(all.labels.names, (std::vector<std::string>{"ground", "legs", "legs 2", "legs 3", "legs 4"}));
    QCOMPARE(all.newLabels, (std::vector<int>{3, 4}));
    QCOMPARE(cellLabel(all.labels.faceLabels, 0, 0), 3);  // 4 cells before 1
    QCOMPARE(cellLabel(all.labels.faceLabels, 4, 4), 4);
    // Two equal pieces: the one with the first face keeps the label.
    Labeling two;
    two.labelId("a");
    two.labelId("b");
    two.faceLabels.assign(2 * kN * kN, 0);
    setCell(two.faceLabels, 1, 1, 1);
    setCell(two.faceLabels, 8, 8, 1);
    const LabelSplit tie = splitLabelIntoPieces(mesh, two, 1, 0.0);
    QCOMPARE(cellLabel(tie.labels.faceLabels, 1, 1), 1);
    QCOMPARE(cellLabel(tie.labels.faceLabels, 8, 8), 2);
    // Along an axis: the pieces in the order of their centroids, whatever their areas (9 cells at x 6-8,
    // 4 cells at x 0-1, one cell at x 4).
    const LabelSplit byX = splitLabelIntoPieces(mesh, l, 1, 0.0, PieceOrder::X);
    QCOMPARE(cellLabel(byX.labels.faceLabels, 0, 0), 1);
    QCOMPARE(cellLabel(byX.labels.faceLabels, 4, 4), 2);
    QCOMPARE(cellLabel(byX.labels.faceLabels, 7, 7), 3);
    QCOMPARE(byX.labels.names[3], std::string("legs 3"));
    // Along y: the 4 cells (rows 0-1) first, then the cell of row 4, then the 9 cells of rows 6-8.
    const LabelSplit byY = splitLabelIntoPieces(mesh, l, 1, 0.0, PieceOrder::Y);
    QCOMPARE(cellLabel(byY.labels.faceLabels, 1, 1), 1);
    QCOMPARE(cellLabel(byY.labels.faceLabels, 4, 4), 2);
    QCOMPARE(cellLabel(byY.labels.faceLabels, 8, 8), 3);
    // One piece, or none: nothing changes.
    QCOMPARE(splitLabelIntoPieces(mesh, tie.labels, 2, 0.0).labels.faceLabels, tie.labels.faceLabels);
    QVERIFY(splitLabelIntoPieces(mesh, tie.labels, 2, 0.0).newLabels.empty());
    QVERIFY_THROWS_EXCEPTION(InvalidInput, splitLabelIntoPieces(mesh, l, 2, 0.0));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, splitLabelIntoPieces(mesh, l, 1, 1.0));
  }

  // A folder at once (clean-labels DIR, the app's Tools > Remove small pieces in every shape): the grid's
  // labelings beside the meshes or in a result folder, each written cleaned to the output folder; kept
  // labels by name, a corrupt label file skipped with its name, a mesh without labels left out, and
  // nothing written beside the meshes or over the results.
  void aFolderIsCleanedIntoAnotherFolder() {
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    const std::filesystem::path root(tmp.path().toStdString()), shapes = root / "shapes", results = root / "results";
    std::filesystem::create_directories(shapes);
    std::filesystem::create_directories(results);
    const Mesh mesh = test::planeGrid(kN, kN);
    for (const char* name : {"a", "b", "c", "d"}) writeMesh(shapes / (std::string(name) + ".off"), mesh);
    Labeling clean;
    clean.labelId("left");
    clean.labelId("right");
    clean.faceLabels = halves(0, 1);
    Labeling specked = clean;
    setCell(specked.faceLabels, 2, 2, 1);  // a speck of right in the left half
    setCell(specked.faceLabels, 7, 7, 0);  // a speck of left in the right half
    writeLabels(shapes / "a.json", mesh, specked);
    writeLabels(shapes / "b.json", mesh, clean);
    std::ofstream(shapes / "d.json", std::ios::binary) << "{ not json";  // c has no label file at all
    FolderCleanupOptions o;
    o.pieces = share(0.02);
    o.keepNames = {"right", "wing"};
    const FolderCleanupReport r = cleanLabelledFolder(shapes, {}, root / "out", o);
    QCOMPARE(r.cleaned.size(), std::size_t(2));
    QCOMPARE(r.cleaned[0].name, std::string("a"));
    QCOMPARE(r.cleaned[1].name, std::string("b"));
    QCOMPARE(r.cleaned[0].labels, shapes / "a.json");
    QCOMPARE(r.cleaned[0].out, root / "out" / "a.json");
    QCOMPARE(r.cleaned[0].result.piecesRemoved, 1);  // the speck of right is kept
    QCOMPARE(r.cleaned[0].result.smallPiecesLeft, 1);
    QCOMPARE(r.cleaned[0].changedAreaFraction, 0.01);
    QCOMPARE(r.cleaned[1].result.changedFaces, 0);
    QCOMPARE(r.piecesRemoved(), 1);
    QCOMPARE(r.changedShapes(), 1);
    QCOMPARE(r.skipped.size(), std::size_t(1));
    QCOMPARE(r.skipped[0].first, std::string("d"));
    QVERIFY2(r.skipped[0].second.find("d.json") != std::string::npos, r.skipped[0].second.c_str());
    QCOMPARE(r.unusedKeepNames, std::vector<std::string>{"wing"});
    std::vector<int> expected = specked.faceLabels;
    setCell(expected, 7, 7, 1);
    const Labeling a = readLabels(root / "out" / "a.json", mesh);
    QCOMPARE(a.faceLabels, expected);
    QCOMPARE(a.names, clean.names);
    QCOMPARE(readLabels(root / "out" / "b.json", mesh).faceLabels, clean.faceLabels);
    QVERIFY(!std::filesystem::exists(root / "out" / "c.json"));
    QVERIFY(!std::filesystem::exists(root / "out" / "d.json"));
    QCOMPARE(readLabels(shapes / "a.json", mesh).faceLabels, specked.faceLabels);  // the input stays
    // From a result folder, by name: only the shapes with a result there; with nothing kept, both specks go.
    writeLabels(results / "b.json", mesh, specked);
    const FolderCleanupReport fromResults = cleanLabelledFolder(shapes, results, root / "out2", {o.pieces, {}});
    QCOMPARE(fromResults.cleaned.size(), std::size_t(1));
    QCOMPARE(fromResults.cleaned[0].name, std::string("b"));
    QCOMPARE(fromResults.cleaned[0].result.piecesRemoved, 2);
    QCOMPARE(readLabels(root / "out2" / "b.json", mesh).faceLabels, clean.faceLabels);
    // No usable label file: nothing cleaned, no folder made.
    std::filesystem::create_directories(root / "empty");
    const FolderCleanupReport none = cleanLabelledFolder(shapes, root / "empty", root / "out3", o);
    QVERIFY(none.cleaned.empty());
    QVERIFY(!std::filesystem::exists(root / "out3"));
    // Bad input: the output over the meshes or the results, a labels folder that is not one, cancel.
    QVERIFY_THROWS_EXCEPTION(InvalidInput, cleanLabelledFolder(shapes, {}, shapes, o));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, cleanLabelledFolder(shapes, results, results, o));
    QVERIFY_THROWS_EXCEPTION(IoError, cleanLabelledFolder(shapes, shapes / "a.json", root / "out4", o));
    QCOMPARE(readLabels(results / "b.json", mesh).faceLabels, specked.faceLabels);
    auto token = std::make_shared<CancelToken>();
    token->cancel();
    QVERIFY_THROWS_EXCEPTION(Cancelled, cleanLabelledFolder(shapes, {}, root / "out5", o, RunControl({}, token)));
    QVERIFY(!std::filesystem::exists(root / "out5" / "a.json"));
  }
};

QTEST_APPLESS_MAIN(TestLabelCleanup)
#include "test_label_cleanup.moc"
