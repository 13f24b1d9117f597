// Tests of core/mesh/boundary_smoothing: a grid folded at a right angle, whose true part boundary
// is the fold (a sharp edge); a ragged A/B boundary next to it must move onto the fold.
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <map>
#include <memory>

#include "mesh/boundary_smoothing.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh/selection.h"
#include "test_meshes.h"
#include "test_support.h"
#include "util/errors.h"

using namespace partscope;

namespace {

constexpr int kN = 16;    // cells per side
constexpr int kFold = 8;  // the fold is the vertex column i == kFold

// test::gridMesh(kN, kN, kN, kN) (unit cells, 2 triangles per cell: faces 2c, 2c+1 for cell c = j*n + i) with
// vertex (i, j) moved to place(i, j).
template <class Place>
Mesh bentGrid(Place place, const char* name) {
  const Mesh flat = test::gridMesh(kN, kN, kN, kN);
  Mesh::Vertices V = flat.vertices();
  for (int j = 0; j <= kN; ++j)
    for (int i = 0; i <= kN; ++i) V.row(j * (kN + 1) + i) = place(i, j).transpose();
  return Mesh(V, flat.faces(), {}, name);
}

// Vertices with i <= kFold lie in z = 0, the rest rise along z: a 90 degree fold at x = kFold.
Mesh foldedGrid() {
  return bentGrid(
      [](int i, int j) { return i <= kFold ? Eigen::Vector3d(i, j, 0.0) : Eigen::Vector3d(kFold, j, i - kFold); },
      "folded");
}

int cellColumn(int face) { return (face / 2) % kN; }
int cellRow(int face) { return (face / 2) / kN; }

// The same grid bent into a step: a floor (cells 0-5, z = 0), a wall (cells 6-7, x = 6) and a top (cells 8-15,
// z = 2). The floor meets the wall in a concave valley (between cells 5 and 6), the wall meets the top in a convex
// ridge (between cells 7 and 8), both at 90 degrees.
Mesh steppedGrid() {
  return bentGrid(
      [](int i, int j) {
        return i <= 6   ? Eigen::Vector3d(i, j, 0.0)
               : i <= 8 ? Eigen::Vector3d(6, j, i - 6)
                        : Eigen::Vector3d(i - 2, j, 2);
      },
      "stepped");
}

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

  // A ragged boundary next to the convex ridge (cells < 8 or < 9 per row) with the valley two cells away. Both creases
  // are straight, 16 long and at 90 degrees. With eq. 4.11 as written (convexAngleScale 1) they cut alike, and the
  // ridge wins by changing fewer faces; with the default (0.1) the ridge's cut costs -log(0.05) = 3.0 per unit length
  // against -log(0.5) = 0.69 on the valley, which wins by far more than the 64 more faces cost (0.05 x 1.14 each).
  void convexRimLosesToConcaveCrease() {
    const Mesh mesh = steppedGrid();
    const FaceAdjacency& adj = mesh.adjacency();
    int concave = 0, convex = 0;  // the creases as the mesh sees them
    for (int f = 0; f < mesh.numFaces(); ++f)
      for (int k = adj.offsets[f]; k < adj.offsets[f + 1]; ++k)
        if (adj.dihedral[k] > 1.0) (adj.concave[k] ? concave : convex) += 1;
    QCOMPARE(concave, 2 * kN);  // each crease edge seen from both sides
    QCOMPARE(convex, 2 * kN);
    const int A = 0, B = 1;
    std::vector<int> labels(mesh.numFaces());
    for (int f = 0; f < mesh.numFaces(); ++f) labels[f] = cellColumn(f) < (cellRow(f) % 2 ? 9 : 8) ? A : B;
    BoundarySmoothingOptions opt;
    opt.bandRings = 8;
    QCOMPARE(opt.convexAngleScale, 0.1);
    const BoundarySmoothingResult onValley = smoothLabelBoundary(mesh, labels, A, B, opt);
    for (int f = 0; f < mesh.numFaces(); ++f) QCOMPARE(onValley.labels[f], cellColumn(f) < 6 ? A : B);
    opt.convexAngleScale = 1.0;
    const BoundarySmoothingResult onRidge = smoothLabelBoundary(mesh, labels, A, B, opt);
    for (int f = 0; f < mesh.numFaces(); ++f) QCOMPARE(onRidge.labels[f], cellColumn(f) < 8 ? A : B);
    opt.convexAngleScale = 0.0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, smoothLabelBoundary(mesh, labels, A, B, opt));
    opt.convexAngleScale = 1.5;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, smoothLabelBoundary(mesh, labels, A, B, opt));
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

  // Every editing kernel of the app's tools on every CGAL demo mesh (holes, several components,
  // degenerate and non-manifold elements, polygons): from three seed faces, the fill, the
  // component, the geodesic brush, the label boundary and the boundary smoothing of a two-label
  // split either keep their contracts or refuse with InvalidInput. Nothing else may happen.
  void editingKernelsOnCgalDefectMeshes() {
    PARTSCOPE_REQUIRE_CGAL_MESHES();
    const std::filesystem::path dir = test::cgalMeshes();
    int meshes = 0, refused = 0, smoothed = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      Mesh mesh;
      try {
        mesh = readMesh(e.path());
      } catch (const std::exception&) {
        continue;  // the reader's own tests cover these files
      }
      const QByteArray name = e.path().filename().string().c_str();
      const int n = mesh.numFaces();
      if (n == 0) {
        QVERIFY_THROWS_EXCEPTION(InvalidInput, angleBoundedFill(mesh, 0, {}));
        QVERIFY_THROWS_EXCEPTION(InvalidInput, geodesicDisk(mesh, 0, 1.0));
        ++refused;
        continue;
      }
      ++meshes;
      // Two labels split at the median x of the face centroids.
      std::vector<double> xs(mesh.faceCentroids().col(0).data(), mesh.faceCentroids().col(0).data() + n);
      std::nth_element(xs.begin(), xs.begin() + n / 2, xs.end());
      const double median = xs[static_cast<std::size_t>(n / 2)];
      std::vector<int> labels(static_cast<std::size_t>(n));
      for (int f = 0; f < n; ++f) labels[static_cast<std::size_t>(f)] = mesh.faceCentroids()(f, 0) < median ? 0 : 1;
      const double radius = 0.1 * mesh.boundingDiagonal();
      auto valid = [&](const std::vector<int>& faces, int seed) {
        return std::is_sorted(faces.begin(), faces.end()) &&
               std::adjacent_find(faces.begin(), faces.end()) == faces.end() && !faces.empty() && faces.front() >= 0 &&
               faces.back() < n && std::binary_search(faces.begin(), faces.end(), seed);
      };
      for (int seed : {0, n / 2, n - 1}) {
        const std::vector<int> fill = angleBoundedFill(mesh, seed, labels);
        const std::vector<int> component = connectedComponentFaces(mesh, seed);
        const std::vector<int> segment = connectedComponentFaces(mesh, seed, labels, true);
        const std::vector<int> disk = geodesicDisk(mesh, seed, radius);
        QVERIFY2(valid(fill, seed) && valid(component, seed) && valid(segment, seed) && valid(disk, seed), name);
        for (int f : fill)
          QVERIFY2(labels[static_cast<std::size_t>(f)] == labels[static_cast<std::size_t>(seed)], name);
        // A fill through one label stays in that label's segment, and a brush stays in its component.
        QVERIFY2(std::includes(segment.begin(), segment.end(), fill.begin(), fill.end()), name);
        QVERIFY2(std::includes(component.begin(), component.end(), disk.begin(), disk.end()), name);
      }
      for (const auto& edge : labelBoundaryEdges(mesh, labels))
        QVERIFY2(0 <= edge[0] && edge[0] < edge[1] && edge[1] < mesh.numVertices(), name);
      try {
        const BoundarySmoothingResult r = smoothLabelBoundary(mesh, labels, 0, 1);
        QVERIFY2(std::isfinite(r.energyBefore) && std::isfinite(r.energyAfter), name);
        QVERIFY2(r.energyAfter <= r.energyBefore + 1e-9 * std::abs(r.energyBefore), name);
        QCOMPARE(static_cast<int>(r.labels.size()), n);
        for (int l : r.labels) QVERIFY2(l == 0 || l == 1, name);
        ++smoothed;
      } catch (const InvalidInput& ex) {
        QVERIFY2(std::string(ex.what()).find(mesh.name()) != std::string::npos, ex.what());
        ++refused;
      }
    }
    qInfo("CGAL meshes: %d edited, %d boundaries smoothed, %d refused with a message", meshes, smoothed, refused);
    QVERIFY(meshes >= 100);
    QVERIFY(smoothed >= 100);
  }

  // Every boundary at once on the stepped grid with three labels: A and B meet along a ragged line next to the ridge
  // (rows 0-11), C covers rows 12-15 with a ragged edge against both. The result is the pairs smoothed one by one,
  // longest shared boundary first (A/B, then the two edges of C), each on what the one before left: A/B lands on the
  // valley below C. Progress runs over the pairs; cancelling throws.
  void everyBoundaryInTurn() {
    const Mesh mesh = steppedGrid();
    const int A = 0, B = 1, C = 2;
    std::vector<int> labels(mesh.numFaces());
    for (int f = 0; f < mesh.numFaces(); ++f) {
      const int row = cellRow(f), column = cellColumn(f);
      labels[f] = row >= 12 + (column % 2) ? C : column < (row % 2 ? 9 : 8) ? A : B;
    }
    std::map<std::pair<int, int>, double> shared;
    const FaceAdjacency& adj = mesh.adjacency();
    for (int f = 0; f < mesh.numFaces(); ++f)
      for (int k = adj.offsets[f]; k < adj.offsets[f + 1]; ++k)
        if (labels[f] < labels[adj.neighbours[k]]) shared[{labels[f], labels[adj.neighbours[k]]}] += adj.edgeLength[k];
    QCOMPARE(shared.size(), std::size_t(3));
    std::vector<std::pair<double, std::pair<int, int>>> order;  // longest first
    for (const auto& [pair, length] : shared) order.push_back({length, pair});
    std::sort(order.begin(), order.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    QVERIFY(order[0].first > order[1].first && order[1].first > order[2].first);  // no tie to break
    QCOMPARE(order[0].second, std::make_pair(A, B));
    BoundarySmoothingOptions opt;
    opt.bandRings = 8;
    std::vector<int> expect = labels;
    for (const auto& [length, pair] : order)
      expect = smoothLabelBoundary(mesh, expect, pair.first, pair.second, opt).labels;
    double last = -1.0;
    int reports = 0;
    const RunControl control(
        [&](double fraction, std::string_view) {
          QVERIFY(fraction >= last - 1e-12 && fraction <= 1.0);
          last = fraction;
          ++reports;
        },
        nullptr, std::chrono::milliseconds(0));
    const AllBoundariesSmoothingResult r = smoothAllLabelBoundaries(mesh, labels, opt, control);
    QCOMPARE(r.boundaries, 3);
    QVERIFY(r.labels == expect);
    QVERIFY(reports > 0);
    int changed = 0;
    for (int f = 0; f < mesh.numFaces(); ++f) changed += r.labels[f] != labels[f];
    QCOMPARE(r.changedFaces, changed);
    for (int f = 0; f < mesh.numFaces(); ++f)
      if (cellRow(f) < 11) QCOMPARE(r.labels[f], cellColumn(f) < 6 ? A : B);
    // One label, or none: nothing to smooth.
    const std::vector<int> one(mesh.numFaces(), A);
    const AllBoundariesSmoothingResult none = smoothAllLabelBoundaries(mesh, one);
    QCOMPARE(none.boundaries, 0);
    QCOMPARE(none.changedFaces, 0);
    QVERIFY(none.labels == one);
    auto token = std::make_shared<CancelToken>();
    token->cancel();
    QVERIFY_THROWS_EXCEPTION(Cancelled, smoothAllLabelBoundaries(mesh, labels, opt, RunControl({}, token)));
    opt.convexAngleScale = 2.0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, smoothAllLabelBoundaries(mesh, one, opt));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, smoothAllLabelBoundaries(mesh, std::vector<int>(3, 0)));
  }

  // The folder form: each labelled shape smoothed as smoothAllLabelBoundaries does, written to outDir/<name>.json;
  // a mesh without labels is left out, the inputs stay, the output may not be an input folder.
  void everyShapeOfAFolder() {
    QTemporaryDir tmp;
    const std::filesystem::path root = tmp.path().toStdString(), shapes = root / "shapes";
    std::filesystem::create_directories(shapes);
    const Mesh mesh = steppedGrid();
    Labeling labels;
    labels.names = {"floor", "top"};
    labels.colours = {defaultLabelColour(0), defaultLabelColour(1)};
    labels.faceLabels.resize(mesh.numFaces());
    for (int f = 0; f < mesh.numFaces(); ++f) labels.faceLabels[f] = cellColumn(f) < (cellRow(f) % 2 ? 9 : 8) ? 0 : 1;
    writeMesh(shapes / "a.off", mesh);
    writeLabels(shapes / "a.json", mesh, labels);
    writeMesh(shapes / "b.off", mesh);  // no labels
    const FolderSmoothingReport r = smoothBoundariesInFolder(shapes, {}, root / "out");
    QCOMPARE(r.shapes.size(), std::size_t(1));
    QCOMPARE(r.shapes[0].name, std::string("a"));
    const AllBoundariesSmoothingResult expect = smoothAllLabelBoundaries(mesh, labels.faceLabels);
    QVERIFY(expect.changedFaces > 0);
    QCOMPARE(r.shapes[0].changedFaces, expect.changedFaces);
    QCOMPARE(r.shapes[0].boundaries, 1);
    QVERIFY(r.shapes[0].problem.empty());
    QVERIFY(r.shapes[0].changedAreaFraction > 0.0 && r.shapes[0].changedAreaFraction < 1.0);
    const Labeling written = readLabels(root / "out" / "a.json", mesh);
    QVERIFY(written.faceLabels == expect.labels);
    QCOMPARE(written.names, labels.names);
    QVERIFY(!std::filesystem::exists(root / "out" / "b.json"));
    QVERIFY(readLabels(shapes / "a.json", mesh).faceLabels == labels.faceLabels);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, smoothBoundariesInFolder(shapes, {}, shapes));
    auto token = std::make_shared<CancelToken>();
    token->cancel();
    QVERIFY_THROWS_EXCEPTION(Cancelled, smoothBoundariesInFolder(shapes, {}, root / "out3", {}, RunControl({}, token)));
    BoundarySmoothingOptions bad;
    bad.bandRings = 0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, smoothBoundariesInFolder(shapes, {}, root / "out2", bad));
    QVERIFY(!std::filesystem::exists(root / "out2"));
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
