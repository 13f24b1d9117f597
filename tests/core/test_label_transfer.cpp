// Tests of core/geometry/closest_point and label_transfer: closest points on one triangle in each Voronoi region
// and on degenerate triangles, Embree against brute force on a sphere, the distance limit; labels carried to a
// subdivided copy (every child takes its parent's label, exactly), to another grid (the area each label gets),
// through a moved and scaled copy with bounding-box alignment, to a target with a part the source lacks, with
// unlabelled faces and for any thread count; a decimated example mesh there and back; the folder form; bad input.
#include <QtTest>
#include <tbb/global_control.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <random>

#include "bench_support.h"
#include "geometry/closest_point.h"
#include "geometry/label_transfer.h"
#include "mesh/decimation.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "test_meshes.h"
#include "test_support.h"
#include "util/errors.h"

using namespace partscope;
using namespace partscope::test;
namespace fs = std::filesystem;

namespace {

// Each triangle split into four at its edge midpoints; children 4f .. 4f+3 belong to face f (the benchmarks' own).
Mesh midpointSubdivided(const Mesh& m) { return bench::subdivideMidpoints(m); }

// Faces of a mesh in the z = 0 plane labelled by their centroid: x < split "left", else "right".
Labeling halves(const Mesh& m, double split) {
  Labeling l;
  l.names = {"left", "right"};
  l.colours = {defaultLabelColour(0), defaultLabelColour(1)};
  for (int f = 0; f < m.numFaces(); ++f) l.faceLabels.push_back(m.faceCentroids()(f, 0) < split ? 0 : 1);
  return l;
}

// m scaled by `scale` about the origin, then shifted.
Mesh transformed(const Mesh& m, double scale, const Eigen::Vector3d& shift) {
  return movedMesh(m, scale * Eigen::Matrix3d::Identity(), shift);
}

// Area of `labels` equal to `reference` on one mesh, as a share of the area both label.
double agreement(const Mesh& m, const Labeling& labels, const Labeling& reference) {
  double same = 0.0, total = 0.0;
  for (int f = 0; f < m.numFaces(); ++f) {
    if (reference.faceLabels[static_cast<std::size_t>(f)] == kUnlabelled) continue;
    total += m.faceAreas()[f];
    if (labels.names.at(static_cast<std::size_t>(std::max(0, labels.faceLabels[static_cast<std::size_t>(f)]))) ==
            reference.names[static_cast<std::size_t>(reference.faceLabels[static_cast<std::size_t>(f)])] &&
        labels.faceLabels[static_cast<std::size_t>(f)] != kUnlabelled)
      same += m.faceAreas()[f];
  }
  return same / total;
}

std::string message(const std::exception& e) { return e.what(); }

}  // namespace

class TestLabelTransfer : public QObject {
  Q_OBJECT
 private slots:
  // Closest points.
  void triangleRegions_data();
  void triangleRegions();
  void degenerateTriangles();
  void embreeMatchesBruteForce();
  void distanceLimitAndBadQueries();
  // Label transfer.
  void subdividedCopyKeepsEveryLabel();
  void otherGridGetsEachLabelsArea();
  void boundingBoxAlignment();
  void rigidAlignment();
  void partTheSourceLacksStaysUnlabelled();
  void unlabelledFacesAndAllNames();
  void sameForAnyThreadCount();
  void decimatedExampleThereAndBack();
  void folders();
  void badInput();
  void cancel();
};

void TestLabelTransfer::triangleRegions_data() {
  QTest::addColumn<double>("px");
  QTest::addColumn<double>("py");
  QTest::addColumn<double>("pz");
  QTest::addColumn<double>("qx");
  QTest::addColumn<double>("qy");
  // Triangle (0,0,0), (1,0,0), (0,1,0): the answer (qx, qy, 0) in each Voronoi region of Ericson's walk.
  QTest::newRow("face (above)") << 0.25 << 0.25 << 2.0 << 0.25 << 0.25;
  QTest::newRow("face (below)") << 0.1 << 0.3 << -1.0 << 0.1 << 0.3;
  QTest::newRow("vertex a") << -1.0 << -2.0 << 0.5 << 0.0 << 0.0;
  QTest::newRow("vertex b") << 3.0 << -0.5 << 0.0 << 1.0 << 0.0;
  QTest::newRow("vertex c") << -0.5 << 4.0 << 1.0 << 0.0 << 1.0;
  QTest::newRow("edge ab") << 0.3 << -1.0 << 1.0 << 0.3 << 0.0;
  QTest::newRow("edge ca") << -2.0 << 0.6 << 0.0 << 0.0 << 0.6;
  QTest::newRow("edge bc") << 1.0 << 1.0 << 0.0 << 0.5 << 0.5;
}

void TestLabelTransfer::triangleRegions() {
  QFETCH(double, px);
  QFETCH(double, py);
  QFETCH(double, pz);
  QFETCH(double, qx);
  QFETCH(double, qy);
  const Eigen::Vector3d q = closestPointOnTriangle({px, py, pz}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  QVERIFY2((q - Eigen::Vector3d(qx, qy, 0.0)).norm() < 1e-12,
           qPrintable(QString("got %1 %2 %3").arg(q.x()).arg(q.y()).arg(q.z())));
}

void TestLabelTransfer::degenerateTriangles() {
  // Collinear corners: the triangle is the segment from (0,0,0) to (2,0,0).
  Eigen::Vector3d q = closestPointOnTriangle({1.5, 1.0, 0.0}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0});
  QVERIFY((q - Eigen::Vector3d(1.5, 0, 0)).norm() < 1e-12);
  q = closestPointOnTriangle({3.0, 1.0, 0.0}, {0, 0, 0}, {2, 0, 0}, {1, 0, 0});
  QVERIFY((q - Eigen::Vector3d(2, 0, 0)).norm() < 1e-12);
  // All three corners in one point.
  q = closestPointOnTriangle({1, 2, 3}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1});
  QVERIFY((q - Eigen::Vector3d(1, 1, 1)).norm() < 1e-12);
  // A mesh of one real and one collapsed face: the finder answers with whichever is nearer.
  Mesh::Vertices V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5, 5, 5, 5;
  Mesh::Faces F(2, 3);
  F << 0, 1, 2, 3, 4, 3;
  const Mesh m(V, F);
  for (auto backend : {ClosestPointBackend::Embree, ClosestPointBackend::BruteForce}) {
    const ClosestPointFinder finder(m, backend);
    QCOMPARE(finder.closest({5, 5, 6}).face, 1);
    QVERIFY(std::abs(finder.closest({5, 5, 6}).distance - 1.0) < 1e-12);
    QCOMPARE(finder.closest({0.2, 0.2, 1}).face, 0);
  }
}

void TestLabelTransfer::embreeMatchesBruteForce() {
  const Mesh sphere = icosphere(3, 2.0);
  const ClosestPointFinder embree(sphere), brute(sphere, ClosestPointBackend::BruteForce);
  QCOMPARE(embree.backend(), ClosestPointBackend::Embree);
  QCOMPARE(brute.backend(), ClosestPointBackend::BruteForce);
  QCOMPARE(embree.numFaces(), sphere.numFaces());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-5.0, 5.0);
  int sameFace = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p(coord(rng), coord(rng), coord(rng));
    const SurfacePoint a = embree.closest(p), b = brute.closest(p);
    QVERIFY(a.found() && b.found());
    QVERIFY2(std::abs(a.distance - b.distance) <= 1e-12 * (1.0 + b.distance),
             qPrintable(QString("point %1: %2 against %3").arg(i).arg(a.distance).arg(b.distance)));
    QVERIFY(std::abs((a.point - p).norm() - a.distance) < 1e-12 * (1.0 + a.distance));
    sameFace += a.face == b.face;
    // On a polyhedron inscribed in the sphere of radius 2, the distance is within the chord error of |r - 2|.
    QVERIFY(std::abs(a.distance - std::abs(p.norm() - 2.0)) < 0.05);
  }
  // Faces differ only where two are equally near (an edge or vertex is the closest point); then both answer the
  // lowest face id, so they agree on every query.
  QCOMPARE(sameFace, 2000);
}

void TestLabelTransfer::distanceLimitAndBadQueries() {
  const Mesh plane = planeGrid(4, 4.0);
  for (auto backend : {ClosestPointBackend::Embree, ClosestPointBackend::BruteForce}) {
    const ClosestPointFinder finder(plane, backend);
    QVERIFY(finder.closest({1, 1, 3}, 3.5).found());
    QVERIFY(!finder.closest({1, 1, 3}, 2.5).found());
    QVERIFY(std::abs(finder.closest({1, 1, 3}, 3.5).distance - 3.0) < 1e-12);
    QVERIFY(!finder.closest({std::nan(""), 0, 0}).found());
    QVERIFY(!finder.closest({0, 0, 1}, -1.0).found());
  }
  const ClosestPointFinder empty{Mesh{}};
  QCOMPARE(empty.numFaces(), 0);
  QVERIFY(!empty.closest({0, 0, 0}).found());
}

void TestLabelTransfer::subdividedCopyKeepsEveryLabel() {
  const Mesh sphere = icosphere(2);
  Labeling labels;
  labels.names = {"north", "south", "east"};
  labels.colours = {defaultLabelColour(0), defaultLabelColour(1), defaultLabelColour(2)};
  for (int f = 0; f < sphere.numFaces(); ++f) {
    const Eigen::RowVector3d c = sphere.faceCentroids().row(f);
    labels.faceLabels.push_back(c.x() > 0.5 ? 2 : (c.y() > 0 ? 0 : 1));
  }
  const Mesh fine = midpointSubdivided(sphere);
  LabelTransferReport report;
  const Labeling out = transferLabels(sphere, labels, fine, {}, &report);
  QCOMPARE(out.names, labels.names);
  for (int f = 0; f < fine.numFaces(); ++f)
    QCOMPARE(out.faceLabels[static_cast<std::size_t>(f)], labels.faceLabels[static_cast<std::size_t>(f / 4)]);
  QCOMPARE(report.farFaces, 0);
  QCOMPARE(report.mixedFaces, 0);  // every point of a child lies on its parent
  QVERIFY(report.largestDistance < 1e-9);
}

void TestLabelTransfer::otherGridGetsEachLabelsArea() {
  // Source: 20 x 20 squares over [0, 10]^2 split at x = 5 along square edges. Target: 7 x 7 squares over the same
  // square, whose columns straddle x = 5. A face wholly on one side takes that side; a straddling face the side
  // with more of its area, so each label's area is 50 up to the straddling faces' area.
  const Mesh source = gridMesh(20, 20, 10.0, 10.0), target = gridMesh(7, 7, 10.0, 10.0);
  const Labeling labels = halves(source, 5.0);
  for (int k : {1, 3, 8}) {
    LabelTransferOptions o;
    o.samplesPerSide = k;
    LabelTransferReport report;
    const Labeling out = transferLabels(source, labels, target, o, &report);
    double left = 0.0, straddling = 0.0;
    for (int f = 0; f < target.numFaces(); ++f) {
      double lo = 1e9, hi = -1e9;
      for (int c = 0; c < 3; ++c) {
        lo = std::min(lo, target.vertex(target.faces()(f, c)).x());
        hi = std::max(hi, target.vertex(target.faces()(f, c)).x());
      }
      const int label = out.faceLabels[static_cast<std::size_t>(f)];
      if (hi <= 5.0) QCOMPARE(label, 0);
      if (lo >= 5.0) QCOMPARE(label, 1);
      if (lo < 5.0 && hi > 5.0) straddling += target.faceAreas()[f];
      if (label == 0) left += target.faceAreas()[f];
    }
    QVERIFY2(std::abs(left - 50.0) <= straddling / 2.0 + 1e-9,
             qPrintable(QString("k = %1: left %2, straddling %3").arg(k).arg(left).arg(straddling)));
    QCOMPARE(report.farFaces, 0);
    QVERIFY(report.largestDistance < 1e-9);
    if (k == 1) QCOMPARE(report.mixedFaces, 0);  // one point cannot see two labels
    if (k == 8) QVERIFY(report.mixedFaces > 0);  // straddling faces see both
  }
}

void TestLabelTransfer::boundingBoxAlignment() {
  const Mesh sphere = icosphere(3);
  const Labeling labels = halves(sphere, 0.2);
  const Mesh moved = transformed(sphere, 0.01, {100.0, -3.0, 7.0});  // a unit-box style normalised copy
  LabelTransferOptions o;
  try {
    transferLabels(sphere, labels, moved, o);
    QFAIL("a copy in another frame was accepted");
  } catch (const InvalidInput& e) {
    QVERIFY2(message(e).find("do not overlap") != std::string::npos, e.what());
    QVERIFY2(message(e).find("another frame, scale or orientation") != std::string::npos, e.what());
  }
  o.alignment = TransferAlignment::BoundingBox;
  LabelTransferReport report;
  const Labeling out = transferLabels(sphere, labels, moved, o, &report);
  QCOMPARE(out.faceLabels, labels.faceLabels);
  QVERIFY(report.largestDistance < 1e-6);
  QCOMPARE(report.alignment, TransferAlignment::BoundingBox);
  // Automatic: as it is for the sphere itself, the bounding boxes for the moved copy.
  o.alignment = TransferAlignment::Automatic;
  QCOMPARE(transferLabels(sphere, labels, sphere, o, &report).faceLabels, labels.faceLabels);
  QCOMPARE(report.alignment, TransferAlignment::None);
  QCOMPARE(transferLabels(sphere, labels, moved, o, &report).faceLabels, labels.faceLabels);
  QCOMPARE(report.alignment, TransferAlignment::BoundingBox);
}

void TestLabelTransfer::rigidAlignment() {
  // The example glasses turned about skew axes, scaled and moved: the rigid alignment finds the turn and every face
  // its label, both ways. Turned 37 degrees, three times larger: bounding boxes do not match any more (the
  // rotation changes the box).
  const Mesh glasses = readMesh(examples() / "glasses" / "46.off");
  const Labeling labels = readLabels(examples() / "glasses" / "46_labels.txt", glasses);
  for (const double degrees : {150.0, 90.0}) {  // a turn far from any principal axis, and a quarter turn
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(degrees * M_PI / 180.0, Eigen::Vector3d(1, -1, 2).normalized()).matrix();
    Mesh::Vertices V = glasses.vertices();
    for (int v = 0; v < V.rows(); ++v)
      V.row(v) = (0.2 * R * V.row(v).transpose() + Eigen::Vector3d(-7, 0, 1)).transpose();
    const Mesh turned(V, glasses.faces());
    LabelTransferOptions rigid;
    rigid.alignment = TransferAlignment::Rigid;
    QCOMPARE(transferLabels(glasses, labels, turned, rigid).faceLabels, labels.faceLabels);
    QCOMPARE(transferLabels(turned, labels, glasses, rigid).faceLabels, labels.faceLabels);  // and the other way
  }
  const Eigen::Matrix3d R = Eigen::AngleAxisd(37.0 * M_PI / 180.0, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  Mesh::Vertices V = glasses.vertices();
  for (int v = 0; v < V.rows(); ++v)
    V.row(v) = (3.0 * R * V.row(v).transpose() + Eigen::Vector3d(4, -2, 9)).transpose();
  const Mesh turned(V, glasses.faces());
  LabelTransferOptions o;
  o.alignment = TransferAlignment::BoundingBox;
  LabelTransferReport bbox;
  double kept = 0.0;
  try {
    kept = agreement(turned, transferLabels(glasses, labels, turned, o, &bbox), labels);
  } catch (const InvalidInput&) {  // refused as not overlapping: as good as a wrong answer here
  }
  QVERIFY2(kept < 0.99, qPrintable(QString::number(kept)));
  o.alignment = TransferAlignment::Rigid;
  LabelTransferReport rigid;
  const Labeling out = transferLabels(glasses, labels, turned, o, &rigid);
  QCOMPARE(out.faceLabels, labels.faceLabels);
  QVERIFY2(rigid.largestDistance < 1e-4, qPrintable(QString::number(rigid.largestDistance)));
  // A mirror image is not a rigid copy: the alignment never reflects (the left lens would take the right's
  // place), so a mirrored copy is refused or far from exact, never silently flipped into place.
  Mesh::Vertices M = glasses.vertices();
  M.col(0) = -M.col(0);
  Mesh::Faces F = glasses.faces();
  F.col(1).swap(F.col(2));
  const Mesh mirrored(M, F);
  LabelTransferReport mirror;
  try {
    transferLabels(glasses, labels, mirrored, o, &mirror);
    QVERIFY2(mirror.largestDistance > 10.0 * rigid.largestDistance,
             qPrintable(QString::number(mirror.largestDistance)));
  } catch (const InvalidInput&) {
  }
}

void TestLabelTransfer::partTheSourceLacksStaysUnlabelled() {
  // Target: the source plate and a second plate 3 units above it (10% of the source's diagonal): its faces have
  // no source near them and stay unlabelled; the first plate keeps its labels.
  const Mesh plate = gridMesh(10, 10, 10.0, 10.0);
  const Labeling labels = halves(plate, 5.0);
  const Mesh lifted = transformed(plate, 1.0, {0.0, 0.0, 3.0});
  Mesh::Vertices V(2 * plate.numVertices(), 3);
  V << plate.vertices(), lifted.vertices();
  Mesh::Faces F(2 * plate.numFaces(), 3);
  F << plate.faces(), (plate.faces().array() + plate.numVertices()).matrix();
  const Mesh target(V, F);
  LabelTransferReport report;
  const Labeling out = transferLabels(plate, labels, target, {}, &report);
  for (int f = 0; f < plate.numFaces(); ++f)
    QCOMPARE(out.faceLabels[static_cast<std::size_t>(f)], labels.faceLabels[static_cast<std::size_t>(f)]);
  for (int f = plate.numFaces(); f < target.numFaces(); ++f)
    QCOMPARE(out.faceLabels[static_cast<std::size_t>(f)], kUnlabelled);
  QCOMPARE(report.farFaces, plate.numFaces());
  QVERIFY(std::abs(report.farAreaShare - 0.5) < 1e-12);
  // With a limit above the gap, the lifted plate takes the labels below it.
  LabelTransferOptions wide;
  wide.maxDistance = 0.25;
  const Labeling near = transferLabels(plate, labels, target, wide, &report);
  QCOMPARE(report.farFaces, 0);
  for (int f = plate.numFaces(); f < target.numFaces(); ++f)
    QCOMPARE(near.faceLabels[static_cast<std::size_t>(f)],
             labels.faceLabels[static_cast<std::size_t>(f - plate.numFaces())]);
}

void TestLabelTransfer::unlabelledFacesAndAllNames() {
  const Mesh plate = gridMesh(10, 10, 10.0, 10.0);
  Labeling labels = halves(plate, 5.0);
  labels.names.push_back("unused");
  labels.colours.push_back(Rgb{{1, 2, 3}});
  for (int f = 0; f < plate.numFaces(); ++f)
    if (plate.faceCentroids()(f, 1) > 8.0) labels.faceLabels[static_cast<std::size_t>(f)] = kUnlabelled;
  const Mesh fine = midpointSubdivided(plate);
  const Labeling out = transferLabels(plate, labels, fine);
  QCOMPARE(out.names, labels.names);
  QCOMPARE(out.colours.size(), labels.colours.size());
  QVERIFY(out.colours[2] == labels.colours[2]);
  for (int f = 0; f < fine.numFaces(); ++f)
    QCOMPARE(out.faceLabels[static_cast<std::size_t>(f)], labels.faceLabels[static_cast<std::size_t>(f / 4)]);
}

void TestLabelTransfer::sameForAnyThreadCount() {
  const Mesh source = icosphere(4), target = uvSphere(1.0, 40, 80);
  Labeling labels;
  labels.names = {"a", "b", "c", "d"};
  labels.colours.assign(4, Rgb{});
  for (int f = 0; f < source.numFaces(); ++f) {
    const Eigen::RowVector3d c = source.faceCentroids().row(f);
    labels.faceLabels.push_back((c.x() > 0 ? 1 : 0) + (c.z() > 0.3 ? 2 : 0));
  }
  LabelTransferReport many, one;
  const Labeling parallel = transferLabels(source, labels, target, {}, &many);
  Labeling serial;
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
    serial = transferLabels(source, labels, target, {}, &one);
  }
  QCOMPARE(serial.faceLabels, parallel.faceLabels);
  QCOMPARE(one.mixedFaces, many.mixedFaces);
  QCOMPARE(one.medianDistance, many.medianDistance);
  QVERIFY(many.mixedFaces > 0);
  // The uv sphere and the icosphere are both inscribed in the unit sphere: far under the 2% limit everywhere.
  QCOMPARE(many.farFaces, 0);
  QVERIFY(many.largestDistance < 0.01);
}

void TestLabelTransfer::decimatedExampleThereAndBack() {
  // A real labelled mesh (examples/glasses, from the PSB) and a copy with a quarter of its faces by vertex
  // clustering, whose vertices moved: the labels there and back again keep almost all of the area.
  const fs::path mesh = examples() / "glasses" / "46.off";
  const Mesh original = readMesh(mesh);
  const Labeling labels = readLabels(examples() / "glasses" / "46_labels.txt", original);
  const ClusterDecimation coarse = decimateByVertexClustering(original, original.numFaces() / 4);
  QVERIFY(coarse.mesh.numFaces() < original.numFaces() / 2);
  LabelTransferReport there, back;
  const Labeling onCoarse = transferLabels(original, labels, coarse.mesh, {}, &there);
  const Labeling again = transferLabels(coarse.mesh, onCoarse, original, {}, &back);
  QCOMPARE(there.farFaces, 0);
  QCOMPARE(back.farFaces, 0);
  const double kept = agreement(original, again, labels);
  QVERIFY2(kept > 0.97, qPrintable(QString("kept %1 of the area").arg(kept)));
  // The first faces each proxy face stands for mostly share its label.
  int same = 0;
  for (int f = 0; f < coarse.mesh.numFaces(); ++f)
    same += onCoarse.faceLabels[static_cast<std::size_t>(f)] ==
            labels.faceLabels[static_cast<std::size_t>(coarse.sourceFace[static_cast<std::size_t>(f)])];
  QVERIFY2(same > 0.9 * coarse.mesh.numFaces(), qPrintable(QString("%1 of %2").arg(same).arg(coarse.mesh.numFaces())));
}

void TestLabelTransfer::folders() {
  QTemporaryDir tmp;
  const fs::path root = fs::path(tmp.path().toStdString());
  const fs::path src = root / "src", dst = root / "dst", out = root / "out";
  fs::create_directories(src);
  fs::create_directories(dst);
  const Mesh plate = gridMesh(10, 10, 10.0, 10.0);
  writeMesh(src / "a.off", plate);
  writeLabels(src / "a.json", plate, halves(plate, 5.0));
  writeMesh(src / "b.off", plate);
  writeLabels(src / "b.json", plate, halves(plate, 3.0));
  writeMesh(src / "c.off", plate);  // no labels: not part of the run
  const Mesh fine = midpointSubdivided(plate);
  writeMesh(dst / "a.ply", fine);  // another format is fine
  writeMesh(dst / "c.off", fine);
  const LabelTransferFolderReport r = transferLabelsInFolder(src, dst, out);
  QCOMPARE(r.written.size(), std::size_t(1));
  QCOMPARE(r.written[0].name, std::string("a"));
  QCOMPARE(r.skipped.size(), std::size_t(1));
  QCOMPARE(r.skipped[0].first, std::string("b"));
  QVERIFY2(r.skipped[0].second.find("no mesh named b") != std::string::npos, r.skipped[0].second.c_str());
  const Labeling written = readLabels(out / "a.json", fine);
  const Labeling expected = halves(plate, 5.0);
  for (int f = 0; f < fine.numFaces(); ++f)
    QCOMPARE(written.faceLabels[static_cast<std::size_t>(f)], expected.faceLabels[static_cast<std::size_t>(f / 4)]);
  QVERIFY(!fs::exists(out / "b.json"));
  QVERIFY(!fs::exists(out / "c.json"));
  // The output may be neither input folder; a target folder must exist; nothing to write creates nothing.
  QVERIFY_THROWS_EXCEPTION(InvalidInput, transferLabelsInFolder(src, dst, src));
  QVERIFY_THROWS_EXCEPTION(InvalidInput, transferLabelsInFolder(src, dst, dst));
  QVERIFY_THROWS_EXCEPTION(InvalidInput, transferLabelsInFolder(src, root / "missing", root / "o2"));
  fs::create_directories(root / "empty");
  const LabelTransferFolderReport none = transferLabelsInFolder(src, root / "empty", root / "o3");
  QVERIFY(none.written.empty());
  QCOMPARE(none.skipped.size(), std::size_t(2));
  QVERIFY(!fs::exists(root / "o3"));
}

void TestLabelTransfer::badInput() {
  const Mesh plate = gridMesh(4, 4, 4.0, 4.0);
  const Labeling labels = halves(plate, 2.0);
  Labeling shortLabels = labels;
  shortLabels.faceLabels.pop_back();
  QVERIFY_THROWS_EXCEPTION(InvalidInput, transferLabels(plate, shortLabels, plate));
  Labeling badId = labels;
  badId.faceLabels[0] = 5;
  QVERIFY_THROWS_EXCEPTION(InvalidInput, transferLabels(plate, badId, plate));
  QVERIFY_THROWS_EXCEPTION(InvalidInput, transferLabels(Mesh{}, Labeling{}, plate));
  QVERIFY_THROWS_EXCEPTION(InvalidInput, transferLabels(plate, labels, Mesh{}));
  for (int k : {0, 17}) {
    LabelTransferOptions o;
    o.samplesPerSide = k;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, transferLabels(plate, labels, plate, o));
  }
  for (double d : {0.0, -0.1, 1.5, std::nan("")}) {
    LabelTransferOptions o;
    o.maxDistance = d;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, transferLabels(plate, labels, plate, o));
  }
}

void TestLabelTransfer::cancel() {
  const Mesh sphere = icosphere(5);
  const Labeling labels = halves(sphere, 0.0);
  auto token = std::make_shared<CancelToken>();
  token->cancel();
  const RunControl control({}, token);
  QVERIFY_THROWS_EXCEPTION(Cancelled, transferLabels(sphere, labels, sphere, {}, nullptr, control));
}

QTEST_GUILESS_MAIN(TestLabelTransfer)
#include "test_label_transfer.moc"
