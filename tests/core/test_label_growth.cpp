// Tests of core/mesh/label_growth: a 10 x 10 grid of unit cells (two triangles each, the diagonal from the
// lower-left corner), where the rings and distances of a straight boundary are known by construction; a
// brute-force breadth-first search for the nearest label; the example glasses for invariants on real labels;
// bad input and cancellation.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "mesh/label_growth.h"
#include "mesh/labels.h"
#include "label_test_support.h"
#include "mesh/mesh_io.h"
#include "test_meshes.h"
#include "test_support.h"
#include "util/errors.h"

using namespace partscope;

namespace {

constexpr int kN = 10;
// Cell (column i, row j) of test::planeGrid(kN, kN): faces 2c (lower right) and 2c+1 (upper left), c = j kN + i.
void setCell(std::vector<int>& labels, int i, int j, int label) { test::setGridCell(labels, kN, i, j, label); }
// Columns [0, split) labelled `left`, the others `right`.
std::vector<int> columns(int split, int left, int right) {
  return test::gridColumnLabels(kN, [=](int i) { return i < split ? left : right; });
}
LabelGrowthOptions rings(int n) {
  LabelGrowthOptions o;
  o.rings = n;
  return o;
}
LabelGrowthOptions distance(double d) {
  LabelGrowthOptions o;
  o.distance = d;
  return o;
}
int countChanged(const std::vector<int>& a, const std::vector<int>& b) {
  int n = 0;
  for (std::size_t f = 0; f < a.size(); ++f) n += a[f] != b[f];
  return n;
}

// The label every unlabelled face should get from fillUnlabelled with no limit, by brute force: one breadth-first
// search per label through unlabelled faces, then the nearest label (ties: the smaller id).
std::vector<int> nearestLabelByBfs(const Mesh& mesh, const std::vector<int>& labels, int numLabels) {
  const int n = mesh.numFaces();
  const FaceAdjacency& adj = mesh.adjacency();
  std::vector<int> bestRing(static_cast<std::size_t>(n), std::numeric_limits<int>::max());
  std::vector<int> out = labels;
  for (int l = 0; l < numLabels; ++l) {
    std::vector<int> ring(static_cast<std::size_t>(n), -1);
    std::deque<int> queue;
    for (int f = 0; f < n; ++f)
      if (labels[f] == l) {
        ring[f] = 0;
        queue.push_back(f);
      }
    while (!queue.empty()) {
      const int f = queue.front();
      queue.pop_front();
      for (int e = adj.offsets[f]; e < adj.offsets[f + 1]; ++e) {
        const int g = adj.neighbours[e];
        if (labels[g] != kUnlabelled || ring[g] >= 0) continue;
        ring[g] = ring[f] + 1;
        queue.push_back(g);
      }
    }
    for (int f = 0; f < n; ++f)
      if (labels[f] == kUnlabelled && ring[f] > 0 && ring[f] < bestRing[f]) {
        bestRing[f] = ring[f];
        out[f] = l;
      }
  }
  return out;
}

}  // namespace

class TestLabelGrowth : public QObject {
  Q_OBJECT
 private slots:
  // Across a straight vertical boundary the faces next to it (ring 1) are the upper-left triangles of the next
  // column, ring 2 its lower-right ones: 2k rings move the boundary k columns, and shrinking is the inverse.
  void ringsMoveAStraightBoundaryByColumns() {
    const Mesh mesh = test::planeGrid(kN, kN);
    const std::vector<int> labels = columns(5, 0, 1);
    for (int k = 1; k <= 3; ++k) {
      const LabelGrowthResult grown = growLabel(mesh, labels, 0, rings(2 * k));
      QCOMPARE(grown.labels, columns(5 + k, 0, 1));
      QCOMPARE(grown.changedFaces, 2 * kN * k);
      QCOMPARE(grown.changedArea, 1.0 * kN * k);
      const LabelGrowthResult shrunk = shrinkLabel(mesh, labels, 0, rings(2 * k));
      QCOMPARE(shrunk.labels, columns(5 - k, 0, 1));
      QCOMPARE(shrinkLabel(mesh, grown.labels, 0, rings(2 * k)).labels, labels);
    }
    // One ring: the upper-left triangle (odd face) of each cell of column 5, nothing else.
    const LabelGrowthResult one = growLabel(mesh, labels, 0, rings(1));
    QCOMPARE(one.changedFaces, kN);
    for (int j = 0; j < kN; ++j) {
      QCOMPARE(one.labels[static_cast<std::size_t>(2 * (j * kN + 5) + 1)], 0);
      QCOMPARE(one.labels[static_cast<std::size_t>(2 * (j * kN + 5))], 1);
    }
    // Zero rings, or no limit: nothing, or the whole of the other label.
    QCOMPARE(growLabel(mesh, labels, 0, rings(0)).changedFaces, 0);
    QCOMPARE(growLabel(mesh, labels, 0, rings(-1)).labels, columns(kN, 0, 1));
    QCOMPARE(shrinkLabel(mesh, labels, 1, rings(-1)).labels, columns(kN, 0, 1));
  }

  // The distance from the boundary to the centroids of the next column: ring 1 at sqrt(5)/6 = 0.373 (half the step
  // from (4 2/3, 1/3) to (5 1/3, 2/3)), ring 2 at 0.373 + sqrt(2)/3 = 0.845, the next column's ring 1 at
  // 0.845 + sqrt(5)/3 = 1.59. So a distance of 1 moves the boundary one column, 0.5 one ring, and the grid's
  // size scales it.
  void distancesFollowTheCentroids() {
    const Mesh mesh = test::planeGrid(kN, kN);
    const std::vector<int> labels = columns(5, 0, 1);
    QCOMPARE(growLabel(mesh, labels, 0, distance(1.0)).labels, columns(6, 0, 1));
    QCOMPARE(growLabel(mesh, labels, 0, distance(0.5)).labels, growLabel(mesh, labels, 0, rings(1)).labels);
    QCOMPARE(growLabel(mesh, labels, 0, distance(0.37)).changedFaces, 0);
    QCOMPARE(growLabel(mesh, labels, 0, distance(0.38)).changedFaces, kN);
    QCOMPARE(growLabel(mesh, labels, 0, distance(1.58)).labels, columns(6, 0, 1));
    QCOMPARE(growLabel(mesh, labels, 0, distance(1.6)).changedFaces, 3 * kN);
    QCOMPARE(growLabel(mesh, labels, 0, distance(2.1)).labels, columns(7, 0, 1));
    const Mesh big = test::planeGrid(kN, 3.0 * kN);  // cells of 3 x 3
    QCOMPARE(growLabel(big, labels, 0, distance(3.0)).labels, columns(6, 0, 1));
    QCOMPARE(shrinkLabel(big, labels, 0, distance(3.0)).labels, columns(4, 0, 1));
  }

  // Kept labels never change and stop the wave (a label never jumps over a part it may not enter); unlabelledOnly
  // takes only unlabelled faces; a label that may not be a source does not grow, and a kept one does not shrink.
  void keptAndHiddenLabels() {
    const Mesh mesh = test::planeGrid(kN, kN);
    std::vector<int> labels = columns(5, 0, kUnlabelled);
    for (int j = 0; j < kN; ++j) setCell(labels, 5, j, 2);  // column 5: a third label, kept
    LabelGrowthOptions o = rings(-1);
    o.keepLabels = {2};
    QCOMPARE(growLabel(mesh, labels, 0, o).changedFaces, 0);
    for (int j = 0; j < 5; ++j) setCell(labels, 5, j, kUnlabelled);  // a gap in the wall, rows 0-4
    const LabelGrowthResult through = growLabel(mesh, labels, 0, o);
    for (int j = 0; j < kN; ++j)
      for (int i = 0; i < kN; ++i) {
        const int expected = i == 5 && j >= 5 ? 2 : 0;
        QCOMPARE(through.labels[static_cast<std::size_t>(2 * (j * kN + i))], expected);
        QCOMPARE(through.labels[static_cast<std::size_t>(2 * (j * kN + i) + 1)], expected);
      }
    // unlabelledOnly: the third label is not taken even when not kept.
    std::vector<int> three = columns(5, 0, kUnlabelled);
    for (int j = 0; j < kN; ++j) setCell(three, 7, j, 2);
    LabelGrowthOptions only = rings(2);
    only.unlabelledOnly = true;
    const LabelGrowthResult g = growLabel(mesh, three, 0, only);
    QCOMPARE(g.changedFaces, 2 * kN);
    only.rings = 6;
    const LabelGrowthResult g6 = growLabel(mesh, three, 0, only);
    QCOMPARE(g6.changedFaces, 4 * kN);  // columns 5 and 6; column 7 stays 2; 8-9 are behind it
    for (int j = 0; j < kN; ++j) QCOMPARE(g6.labels[static_cast<std::size_t>(2 * (j * kN + 7))], 2);
    QCOMPARE(growLabel(mesh, three, 2, rings(2)).changedFaces, 4 * kN);  // the unlabelled columns 6 and 8
    LabelGrowthOptions hidden = rings(2);
    hidden.noSourceLabels = {0};
    QCOMPARE(growLabel(mesh, three, 0, hidden).changedFaces, 0);
    const std::vector<int> two = columns(5, 0, 1);
    hidden.noSourceLabels = {1};
    QCOMPARE(shrinkLabel(mesh, two, 0, hidden).changedFaces, 0);  // its only boundary is with the hidden label
    LabelGrowthOptions kept = rings(2);
    kept.keepLabels = {0};
    QCOMPARE(shrinkLabel(mesh, two, 0, kept).changedFaces, 0);
    // Shrinking next to unlabelled faces leaves unlabelled faces.
    const LabelGrowthResult bare = shrinkLabel(mesh, columns(5, 0, kUnlabelled), 0, rings(2));
    QCOMPARE(bare.labels, columns(4, 0, kUnlabelled));
  }

  // fillUnlabelled against a breadth-first search per label on random labelings of the grid, and on the example
  // glasses with a band of faces erased: every face the labels can reach gets the nearest one, labelled faces
  // keep theirs, and a limit of k rings leaves exactly the faces farther than k.
  void fillingTheUnlabelledFacesTakesTheNearestLabel() {
    const Mesh grid = test::planeGrid(kN, kN);
    std::mt19937 rng(7);
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<int> labels(static_cast<std::size_t>(grid.numFaces()), kUnlabelled);
      for (int k = 0; k < 6; ++k)
        labels[std::uniform_int_distribution<int>(0, grid.numFaces() - 1)(rng)] =
            std::uniform_int_distribution<int>(0, 2)(rng);
      const LabelGrowthResult r = fillUnlabelled(grid, labels, rings(-1));
      QCOMPARE(r.labels, nearestLabelByBfs(grid, labels, 3));
      QCOMPARE(std::count(r.labels.begin(), r.labels.end(), kUnlabelled), std::ptrdiff_t(0));
    }
    const std::filesystem::path dir = test::examples() / "glasses";
    for (const char* name : {"46", "53"}) {
      const Mesh mesh = readMesh(dir / (std::string(name) + ".off"));
      const Labeling truth = readLabels(dir / (std::string(name) + "_labels.txt"), mesh);
      std::vector<int> erased = truth.faceLabels;
      const auto& C = mesh.faceCentroids();
      const double mid = 0.5 * (mesh.boundsMin().x() + mesh.boundsMax().x());
      const double band = 0.1 * (mesh.boundsMax().x() - mesh.boundsMin().x());
      for (int f = 0; f < mesh.numFaces(); ++f)
        if (std::abs(C(f, 0) - mid) < band) erased[f] = kUnlabelled;
      const int holes = static_cast<int>(std::count(erased.begin(), erased.end(), kUnlabelled));
      QVERIFY(holes > 100);
      const LabelGrowthResult r = fillUnlabelled(mesh, erased, rings(-1));
      QCOMPARE(r.labels, nearestLabelByBfs(mesh, erased, truth.numLabels()));
      QCOMPARE(r.changedFaces, holes - static_cast<int>(std::count(r.labels.begin(), r.labels.end(), kUnlabelled)));
      for (int f = 0; f < mesh.numFaces(); ++f)
        if (erased[f] != kUnlabelled) QCOMPARE(r.labels[f], erased[f]);
      // Most of the band goes back to the truth: the parts meet near where they met.
      const int back = holes - countChanged(r.labels, truth.faceLabels);
      qInfo("glasses %s: %d of %d erased faces filled back to the truth", name, back, holes);
      QVERIFY(back > holes * 8 / 10);
      const LabelGrowthResult limited = fillUnlabelled(mesh, erased, rings(3));
      const std::vector<int> all = nearestLabelByBfs(mesh, erased, truth.numLabels());
      int withinThree = 0;
      for (int f = 0; f < mesh.numFaces(); ++f)
        if (limited.labels[f] != kUnlabelled && erased[f] == kUnlabelled) {
          QCOMPARE(limited.labels[f], all[f]);
          ++withinThree;
        }
      QVERIFY(withinThree > 0 && withinThree < r.changedFaces);
    }
  }

  // A face at one ring from two labels takes the smaller id, and a label before unlabelled: the upper-left
  // triangle of cell (4, 4) borders the lower-right ones of cells (3, 4), (4, 4) and (4, 5).
  void tiesGoToTheSmallerLabelUnlabelledLast() {
    const Mesh mesh = test::planeGrid(kN, kN);
    const std::size_t f = 2 * (4 * kN + 4) + 1, left = 2 * (4 * kN + 3), same = 2 * (4 * kN + 4), up = 2 * (5 * kN + 4);
    std::vector<int> labels = columns(0, 0, 3);
    labels[f] = 0;
    labels[left] = kUnlabelled;
    labels[same] = 2;
    labels[up] = 1;
    QCOMPARE(shrinkLabel(mesh, labels, 0, rings(1)).labels[f], 1);
    labels[up] = 3;
    QCOMPARE(shrinkLabel(mesh, labels, 0, rings(1)).labels[f], 2);
    labels[same] = 3;
    QCOMPARE(shrinkLabel(mesh, labels, 0, rings(1)).labels[f], 3);
    labels[same] = labels[up] = kUnlabelled;
    QCOMPARE(shrinkLabel(mesh, labels, 0, rings(1)).labels[f], kUnlabelled);
  }

  // A shape whose two components are apart: the label of one never reaches the other.
  void componentsWithoutALabelStayUnlabelled() {
    const Mesh a = test::planeGrid(4, 4.0);
    const Mesh b = test::movedMesh(a, Eigen::Matrix3d::Identity(), Eigen::Vector3d(10.0, 0.0, 0.0));
    const Mesh two = test::joinedMeshes(a, b);
    std::vector<int> labels(static_cast<std::size_t>(two.numFaces()), kUnlabelled);
    labels[0] = 0;
    const LabelGrowthResult r = fillUnlabelled(two, labels, rings(-1));
    QCOMPARE(r.changedFaces, a.numFaces() - 1);
    for (int f = a.numFaces(); f < two.numFaces(); ++f) QCOMPARE(r.labels[f], kUnlabelled);
  }

  // The CGAL demo's meshes with real defects (several components, boundaries, non-manifold edges, degenerate faces):
  // five parts by nearest seeded centroid, 10% of the faces unlabelled. The fill equals the breadth-first search per
  // label; growing part 0 by two rings takes exactly the faces within two rings of it (a breadth-first search through
  // the other faces); shrinking changes only its faces.
  void cgalDefectMeshes() {
    PARTSCOPE_REQUIRE_CGAL_MESHES();
    const std::filesystem::path dir = test::cgalMeshes();
    int passed = 0;
    const int checked = test::forEachReadableMesh(dir, 300000, [&](const std::string& name, const Mesh& mesh) {
      const int F = mesh.numFaces();
      std::mt19937 rng(3);
      std::uniform_int_distribution<int> anyFace(0, F - 1);
      std::vector<int> labels = test::nearestCentroidParts(mesh, 5, rng);
      for (int i = 0; i < F / 10; ++i) labels[anyFace(rng)] = kUnlabelled;
      QVERIFY2(fillUnlabelled(mesh, labels, rings(-1)).labels == nearestLabelByBfs(mesh, labels, 5), name.c_str());
      const FaceAdjacency& adj = mesh.adjacency();
      std::vector<int> ring(static_cast<std::size_t>(F), -1);
      std::deque<int> queue;
      for (int f = 0; f < F; ++f)
        if (labels[f] == 0) ring[f] = 0, queue.push_back(f);
      while (!queue.empty()) {
        const int f = queue.front();
        queue.pop_front();
        for (int e = adj.offsets[f]; e < adj.offsets[f + 1]; ++e) {
          const int g = adj.neighbours[e];
          if (ring[g] >= 0) continue;
          ring[g] = ring[f] + 1;
          queue.push_back(g);
        }
      }
      const LabelGrowthResult grown = growLabel(mesh, labels, 0, rings(2));
      for (int f = 0; f < F; ++f)
        QVERIFY2(grown.labels[f] == (ring[f] >= 0 && ring[f] <= 2 ? 0 : labels[f]), name.c_str());
      const LabelGrowthResult shrunk = shrinkLabel(mesh, labels, 0, rings(2));
      for (int f = 0; f < F; ++f)
        if (shrunk.labels[f] != labels[f]) QVERIFY2(labels[f] == 0 && shrunk.labels[f] != 0, name.c_str());
      ++passed;
    });  // the bench covers meshes over 300K faces
    QCOMPARE(passed, checked);
    qInfo("%d CGAL meshes checked", checked);
    QVERIFY(checked >= 100);
  }

  // A folder: each labelled grid's labels edited into another folder by name; a shape without the label written as it
  // is, a broken label file skipped with its reason, a mesh without one left out; the distance a share of each
  // mesh's diagonal; the output never over the inputs.
  void aFolderIsEditedIntoAnotherFolder() {
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    const std::filesystem::path root(tmp.path().toStdString()), shapes = root / "shapes";
    std::filesystem::create_directories(shapes);
    const Mesh mesh = test::planeGrid(kN, kN), big = test::planeGrid(kN, 3.0 * kN);
    writeMesh(shapes / "a.off", mesh);
    writeMesh(shapes / "b.off", big);
    writeMesh(shapes / "c.off", mesh);
    writeMesh(shapes / "d.off", mesh);
    Labeling two;
    two.labelId("left");
    two.labelId("right");
    two.faceLabels = columns(5, 0, 1);
    Labeling other;  // b: no label "left", ids the other way round
    other.labelId("right");
    other.labelId("top");
    other.faceLabels = columns(5, 1, 0);
    writeLabels(shapes / "a.json", mesh, two);
    writeLabels(shapes / "b.json", big, other);
    std::ofstream(shapes / "d.json", std::ios::binary) << "{ not json";  // c has no label file at all
    FolderGrowthOptions o;
    o.action = GrowthAction::Grow;
    o.label = "left";
    o.distanceFraction = 1.0 / std::hypot(10.0, 10.0);  // one cell of a
    const FolderGrowthReport r = growLabelsInFolder(shapes, {}, root / "out", o);
    QCOMPARE(r.shapes.size(), std::size_t(2));
    QCOMPARE(r.shapes[0].name, std::string("a"));
    QVERIFY(r.shapes[0].hasLabel);
    QCOMPARE(r.shapes[0].changedFaces, 2 * kN);
    QCOMPARE(r.shapes[0].changedAreaFraction, 0.1);
    QCOMPARE(readLabels(root / "out" / "a.json", mesh).faceLabels, columns(6, 0, 1));
    QVERIFY(!r.shapes[1].hasLabel);
    QCOMPARE(readLabels(root / "out" / "b.json", big).faceLabels, other.faceLabels);
    QCOMPARE(r.skipped.size(), std::size_t(1));
    QCOMPARE(r.skipped[0].first, std::string("d"));
    QVERIFY(!std::filesystem::exists(root / "out" / "c.json"));
    // Shrinking "right" by one cell's share of each diagonal: one column in both, whatever its id; --keep by name.
    o.action = GrowthAction::Shrink;
    o.label = "right";
    const FolderGrowthReport s = growLabelsInFolder(shapes, {}, root / "out2", o);
    QCOMPARE(readLabels(root / "out2" / "a.json", mesh).faceLabels, columns(6, 0, 1));
    QCOMPARE(readLabels(root / "out2" / "b.json", big).faceLabels, columns(6, 1, 0));
    QCOMPARE(s.shapes[1].changedFaces, 2 * kN);
    o.keepNames = {"right", "wing"};
    QCOMPARE(growLabelsInFolder(shapes, {}, root / "out3", o).shapes[0].changedFaces, 0);
    // Filling from a result folder, by name.
    const std::filesystem::path results = root / "results";
    std::filesystem::create_directories(results);
    Labeling holed = two;
    for (int j = 0; j < kN; ++j) setCell(holed.faceLabels, 5, j, kUnlabelled);
    writeLabels(results / "a.json", mesh, holed);
    FolderGrowthOptions fill;
    const FolderGrowthReport f = growLabelsInFolder(shapes, results, root / "out4", fill);
    QCOMPARE(f.shapes.size(), std::size_t(1));
    QCOMPARE(f.shapes[0].changedFaces, 2 * kN);
    QCOMPARE(f.shapes[0].unlabelledFaces, 0);
    QCOMPARE(readLabels(root / "out4" / "a.json", mesh).faceLabels,
             fillUnlabelled(mesh, holed.faceLabels, rings(-1)).labels);
    QCOMPARE(readLabels(shapes / "a.json", mesh).faceLabels, two.faceLabels);  // the inputs stay
    // Bad input: the output over the meshes or the results, options.
    QVERIFY_THROWS_EXCEPTION(InvalidInput, growLabelsInFolder(shapes, {}, shapes, fill));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, growLabelsInFolder(shapes, results, results, fill));
    FolderGrowthOptions bad;
    bad.action = GrowthAction::Grow;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, growLabelsInFolder(shapes, {}, root / "out5", bad));
    bad.label = "left";
    bad.distanceFraction = 2.0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, growLabelsInFolder(shapes, {}, root / "out5", bad));
    QVERIFY(!std::filesystem::exists(root / "out5"));
  }

  void badInputAndCancel() {
    const Mesh mesh = test::planeGrid(kN, kN);
    const std::vector<int> labels = columns(5, 0, 1);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, growLabel(mesh, std::vector<int>(7, 0), 0));
    std::vector<int> bad = labels;
    bad[3] = -2;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, shrinkLabel(mesh, bad, 0));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, fillUnlabelled(mesh, bad));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, growLabel(mesh, labels, -1));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, shrinkLabel(mesh, labels, kUnlabelled));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, growLabel(mesh, labels, 0, rings(-2)));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, growLabel(mesh, labels, 0, distance(-1.0)));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, growLabel(mesh, labels, 0, distance(std::nan(""))));
    QVERIFY_THROWS_EXCEPTION(InvalidInput,
                             fillUnlabelled(mesh, labels, distance(std::numeric_limits<double>::infinity())));
    QCOMPARE(growLabel(mesh, labels, 5, rings(2)).changedFaces, 0);  // a label no face has
    auto token = std::make_shared<CancelToken>();
    token->cancel();
    QVERIFY_THROWS_EXCEPTION(Cancelled, growLabel(mesh, labels, 0, rings(2), RunControl({}, token)));
  }
};

QTEST_APPLESS_MAIN(TestLabelGrowth)
#include "test_label_growth.moc"
