// Tests of core/geometry/mirror: side names swapped (and names without a side kept); the plane of a shape with one
// plane of symmetry found after an arbitrary turn and shift, from a tilted start, and not claimed for an asymmetric
// shape; the face map of an exactly symmetric mesh (an involution onto the reflected centroids); labels copied to
// the other side with left and right swapped, nothing labelled lost to a part without a twin; the side chosen by
// labelled area; the same plane for any thread count; bad input and cancelling.
#include <QtTest>
#include <tbb/global_control.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>

#include "geometry/mirror.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "test_meshes.h"
#include "test_support.h"
#include "util/errors.h"

using namespace partscope;
using namespace partscope::test;

namespace {

// An icosphere bent so that x -> -x is its only symmetry: every vertex moves by terms even in x, and odd or offset
// terms in y and z. The icosphere's vertex set is symmetric under x -> -x, so the mesh is exactly symmetric.
// `skew` adds a term odd in x (0: symmetric).
Mesh bentSphere(int levels, double skew = 0.0) {
  const Mesh s = icosphere(levels);
  Mesh::Vertices V = s.vertices();
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    const double x = V(i, 0), y = V(i, 1), z = V(i, 2);
    V(i, 0) = 1.2 * x + skew * (x * x * x + y);
    V(i, 1) = 1.6 * y + 0.5 * x * x;
    V(i, 2) = 0.8 * z + 0.4 * y * y * y + 0.2 * y;
  }
  return Mesh(V, s.faces(), {}, "bent");
}

double degreesBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))) * 180.0 / M_PI;
}

Eigen::Matrix3d turn() {
  return (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) *
          Eigen::AngleAxisd(-1.1, Eigen::Vector3d(0.3, -1, 0.2).normalized()))
      .toRotationMatrix();
}

}  // namespace

class TestMirror : public QObject {
  Q_OBJECT
 private slots:
  void sideNames_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("mirrored");
    QTest::newRow("snake") << "left_arm"
                           << "right_arm";
    QTest::newRow("back") << "right_arm"
                          << "left_arm";
    QTest::newRow("smpl") << "leftHandIndex1"
                          << "rightHandIndex1";
    QTest::newRow("camel end") << "upperRight"
                               << "upperLeft";
    QTest::newRow("words") << "Left Leg"
                           << "Right Leg";
    QTest::newRow("capitals") << "LEFT_FOOT"
                              << "RIGHT_FOOT";
    QTest::newRow("capitals joined") << "LEFTFOOT"
                                     << "RIGHTFOOT";
    QTest::newRow("alone") << "left"
                           << "right";
    QTest::newRow("two") << "left to right"
                         << "right to left";
    QTest::newRow("blender") << "arm.L"
                             << "arm.R";
    QTest::newRow("blender lower") << "hand_r"
                                   << "hand_l";
    QTest::newRow("prefix") << "l_arm"
                            << "r_arm";
    QTest::newRow("no side") << "leg"
                             << "leg";
    QTest::newRow("inside a word") << "bright"
                                   << "bright";
    QTest::newRow("word goes on") << "leftover"
                                  << "leftover";
    QTest::newRow("joined lower case") << "lefthand"
                                       << "lefthand";
    QTest::newRow("letter without separator") << "rL"
                                              << "rL";
    QTest::newRow("empty") << ""
                           << "";
  }
  void sideNames() {
    QFETCH(QString, name);
    QFETCH(QString, mirrored);
    QCOMPARE(QString::fromStdString(mirroredLabelName(name.toStdString())), mirrored);
  }

  void mirroredLabelAddsTheOtherSide() {
    Labeling l;
    l.names = {"body", "left_arm"};
    l.colours = {defaultLabelColour(0), defaultLabelColour(1)};
    QCOMPARE(mirroredLabel(l, 0), 0);
    QCOMPARE(mirroredLabel(l, kUnlabelled), kUnlabelled);
    QCOMPARE(mirroredLabel(l, 1), 2);
    QCOMPARE(l.names.back(), std::string("right_arm"));
    QCOMPARE(mirroredLabel(l, 2), 1);  // and back, without another label
    QCOMPARE(l.numLabels(), 3);
  }

  // The plane of the bent sphere after a turn and a shift: x = 0 carried along.
  void planeOfATurnedShape() {
    const Eigen::Matrix3d R = turn();
    const Eigen::Vector3d t(0.4, -1.3, 2.2);
    const Mesh m = movedMesh(bentSphere(4), R, t);
    const MirrorPlaneResult r = findMirrorPlane(m);
    const Eigen::Vector3d n = R * Eigen::Vector3d::UnitX();
    QVERIFY2(degreesBetween(r.plane.normal, n) < 0.2, qPrintable(QString::number(degreesBetween(r.plane.normal, n))));
    QVERIFY(std::abs(r.plane.normal.norm() - 1.0) < 1e-9);
    // Points of the true plane lie on the found one.
    for (const Eigen::Vector3d& p :
         {t, Eigen::Vector3d(t + R * Eigen::Vector3d(0, 1, 0)), Eigen::Vector3d(t + R * Eigen::Vector3d(0, -0.5, 0.8))})
      QVERIFY2(std::abs(r.plane.side(p)) < 2e-3 * m.boundingDiagonal(), qPrintable(QString::number(r.plane.side(p))));
    QVERIFY2(r.meanDistance < 2e-3, qPrintable(QString::number(r.meanDistance)));
    QVERIFY2(r.matchedShare > 0.99, qPrintable(QString::number(r.matchedShare)));
    // The sign convention: the largest component positive.
    Eigen::Index k = 0;
    r.plane.normal.cwiseAbs().maxCoeff(&k);
    QVERIFY(r.plane.normal[k] > 0.0);
  }

  // A start 20 degrees off and shifted is pulled onto the plane by the refinement; without it, it stays off.
  void refinementPullsATiltedStartIn() {
    const Eigen::Matrix3d tilt = Eigen::AngleAxisd(20.0 * M_PI / 180.0, Eigen::Vector3d(0, 1, 1).normalized()).matrix();
    const Mesh m = movedMesh(bentSphere(4), tilt, Eigen::Vector3d(0.3, 0, 0));
    MirrorPlaneOptions o;
    o.start = MirrorPlaneStart::X;  // through the centroid, across x: 20 degrees from the plane
    const MirrorPlaneResult refined = findMirrorPlane(m, o);
    const Eigen::Vector3d n = tilt * Eigen::Vector3d::UnitX();
    QVERIFY2(degreesBetween(refined.plane.normal, n) < 0.2,
             qPrintable(QString::number(degreesBetween(refined.plane.normal, n))));
    QVERIFY(std::abs(refined.plane.side(Eigen::Vector3d(0.3, 0, 0))) < 2e-3 * m.boundingDiagonal());
    o.refine = false;
    const MirrorPlaneResult start = findMirrorPlane(m, o);
    QVERIFY(degreesBetween(start.plane.normal, Eigen::Vector3d::UnitX()) < 1e-9);
    QVERIFY2(start.meanDistance > 5.0 * refined.meanDistance,
             qPrintable(QString("%1 %2").arg(start.meanDistance).arg(refined.meanDistance)));
    QVERIFY(start.matchedShare < 0.9);
  }

  // A shape that is only partly symmetric: the example glasses 46 have one temple folded. ICP from the x plane turns
  // away from the symmetric frame (to 32% mirroring in a first version); a refinement is kept only when more of the
  // surface mirrors onto it, so the result is never below its start.
  void refinementNeverWorseThanItsStart() {
    const std::filesystem::path path = test::examples() / "glasses" / "46.off";
    if (!std::filesystem::exists(path)) QSKIP("examples/glasses not found");
    const Mesh m = readMesh(path);
    for (MirrorPlaneStart start : {MirrorPlaneStart::X, MirrorPlaneStart::Y, MirrorPlaneStart::Z}) {
      MirrorPlaneOptions o;
      o.start = start;
      o.refine = false;
      const MirrorPlaneResult unrefined = findMirrorPlane(m, o);
      o.refine = true;
      const MirrorPlaneResult refined = findMirrorPlane(m, o);
      QVERIFY2(refined.matchedShare >= unrefined.matchedShare,
               qPrintable(QString("%1 %2").arg(refined.matchedShare).arg(unrefined.matchedShare)));
    }
    MirrorPlaneOptions x;
    x.start = MirrorPlaneStart::X;
    QVERIFY(findMirrorPlane(m, x).matchedShare > 0.55);  // the frame and the straight temple
  }

  // Two points picked one on each side give a start near the plane (their bisector), which the refinement pulls in.
  void planeFromTwoPickedPoints() {
    const Eigen::Matrix3d R = turn();
    const Eigen::Vector3d t(0.4, -1.3, 2.2);
    const Mesh m = movedMesh(bentSphere(4), R, t);
    const MirrorPlane b =
        bisectingPlane(t + R * Eigen::Vector3d(0.9, 0.2, 0.1), t + R * Eigen::Vector3d(-0.8, 0.25, 0.1));
    const Eigen::Vector3d n = R * Eigen::Vector3d::UnitX();
    QVERIFY(degreesBetween(b.normal, n) > 1.0);                                   // the picks are not exact twins
    QVERIFY(std::abs(b.side(t + R * Eigen::Vector3d(0.05, 0.225, 0.1))) < 1e-9);  // the midpoint is on it
    MirrorPlaneOptions o;
    o.start = MirrorPlaneStart::Given;
    o.given = b;
    const MirrorPlaneResult r = findMirrorPlane(m, o);
    QVERIFY2(degreesBetween(r.plane.normal, n) < 0.2, qPrintable(QString::number(degreesBetween(r.plane.normal, n))));
    QVERIFY(r.matchedShare > 0.99);
    o.refine = false;
    QVERIFY(degreesBetween(findMirrorPlane(m, o).plane.normal, b.normal) < 1e-9);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, bisectingPlane(t, t));
    o.given.normal = Eigen::Vector3d(0, 0, 0);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, findMirrorPlane(m, o));
  }

  // A shape without a plane of symmetry is not reported as symmetric.
  void asymmetricShapeScoresWorse() {
    const MirrorPlaneResult symmetric = findMirrorPlane(bentSphere(4));
    const MirrorPlaneResult skewed = findMirrorPlane(bentSphere(4, 0.45));
    QVERIFY2(skewed.meanDistance > 5.0 * symmetric.meanDistance,
             qPrintable(QString("%1 %2").arg(skewed.meanDistance).arg(symmetric.meanDistance)));
    QVERIFY2(skewed.matchedShare < 0.95, qPrintable(QString::number(skewed.matchedShare)));
  }

  // On an exactly symmetric mesh every face's centroid reflects onto another face's centroid: the map is that face,
  // and an involution.
  void faceMapOfASymmetricMesh() {
    const Mesh m = bentSphere(3);
    const std::vector<int> map = mirrorFaceMap(m, MirrorPlane{});
    QCOMPARE(static_cast<int>(map.size()), m.numFaces());
    int onThePlane = 0;
    for (int f = 0; f < m.numFaces(); ++f) {
      const int g = map[static_cast<std::size_t>(f)];
      QVERIFY(g >= 0);
      QCOMPARE(map[static_cast<std::size_t>(g)], f);
      Eigen::Vector3d c = m.faceCentroids().row(f).transpose();
      c.x() = -c.x();
      QVERIFY((m.faceCentroids().row(g).transpose() - c).norm() < 1e-9);
      onThePlane += g == f;
    }
    QVERIFY(onThePlane > 0);  // faces across x = 0 are their own mirror images
    QVERIFY(onThePlane < m.numFaces() / 4);
    // The plane moved off the mesh: nothing is near the mirror images.
    const std::vector<int> far = mirrorFaceMap(m, MirrorPlane{Eigen::Vector3d::UnitX(), 5.0});
    QVERIFY(std::all_of(far.begin(), far.end(), [](int g) { return g == -1; }));
  }

  // One side labelled (left_arm above y = 0, body below), the other empty: the copy labels it right_arm / body face
  // for face as the mirror images.
  void labelsCopiedToTheOtherSide() {
    const Mesh m = bentSphere(3);
    Labeling l;
    l.names = {"body", "left_arm"};
    l.colours = {defaultLabelColour(0), defaultLabelColour(1)};
    for (int f = 0; f < m.numFaces(); ++f) {
      const Eigen::Vector3d c = m.faceCentroids().row(f).transpose();
      l.faceLabels.push_back(c.x() < 0.0 ? kUnlabelled : c.y() > 0.0 ? 1 : 0);
    }
    MirrorLabelReport report;
    const Labeling out = mirrorLabels(m, l, MirrorLabelOptions{}, &report);
    QCOMPARE(report.fromSide, 1);  // the labelled side
    QCOMPARE(out.numLabels(), 3);
    QCOMPARE(out.names[2], std::string("right_arm"));
    QCOMPARE(report.swaps.size(), std::size_t(1));
    QCOMPARE(report.swaps[0].first, std::string("left_arm"));
    QCOMPARE(report.swaps[0].second, std::string("right_arm"));
    QCOMPARE(report.unmatchedFaces, 0);
    const std::vector<int> map = mirrorFaceMap(m, MirrorPlane{});
    int changed = 0;
    for (int f = 0; f < m.numFaces(); ++f) {
      const int before = l.faceLabels[static_cast<std::size_t>(f)];
      const int after = out.faceLabels[static_cast<std::size_t>(f)];
      if (before != kUnlabelled) {
        QCOMPARE(after, before);  // the copied side stays
        continue;
      }
      const int source = l.faceLabels[static_cast<std::size_t>(map[static_cast<std::size_t>(f)])];
      QCOMPARE(after, source == 1 ? 2 : source);
      ++changed;
    }
    QCOMPARE(report.changedFaces, changed);
    QVERIFY(changed > m.numFaces() / 3);

    // Names kept: the same label on both sides.
    MirrorLabelOptions keep;
    keep.swapSideNames = false;
    const Labeling same = mirrorLabels(m, l, keep, &report);
    QCOMPARE(same.numLabels(), 2);
    QVERIFY(report.swaps.empty());
    for (int f = 0; f < m.numFaces(); ++f)
      if (l.faceLabels[static_cast<std::size_t>(f)] == kUnlabelled)
        QCOMPARE(same.faceLabels[static_cast<std::size_t>(f)],
                 l.faceLabels[static_cast<std::size_t>(map[static_cast<std::size_t>(f)])]);

    // Asked to copy the empty side: nothing changes (an unlabelled mirror image leaves a face as it is).
    MirrorLabelOptions negative;
    negative.from = MirrorSource::Negative;
    const Labeling none = mirrorLabels(m, l, negative, &report);
    QCOMPARE(report.fromSide, -1);
    QCOMPARE(report.changedFaces, 0);
    QCOMPARE(none.faceLabels, l.faceLabels);
  }

  // A part without a twin (a small ball on the negative side only) keeps its labels; its faces are counted.
  void partWithoutATwinKeepsItsLabels() {
    const Mesh body = bentSphere(3), ball = icosphere(2, 0.2, Eigen::Vector3d(-2.5, 0, 0));
    const Mesh m = joinedMeshes(body, ball, "with ball");
    Labeling l;
    l.names = {"body", "tag"};
    l.colours = {defaultLabelColour(0), defaultLabelColour(1)};
    for (int f = 0; f < m.numFaces(); ++f)
      l.faceLabels.push_back(f >= body.numFaces() ? 1 : m.faceCentroids()(f, 0) > 0.0 ? 0 : kUnlabelled);
    MirrorLabelOptions o;
    o.from = MirrorSource::Positive;
    MirrorLabelReport report;
    const Labeling out = mirrorLabels(m, l, o, &report);
    QCOMPARE(report.unmatchedFaces, ball.numFaces());
    QVERIFY(report.unmatchedAreaShare > 0.0 && report.unmatchedAreaShare < 0.1);
    for (int f = body.numFaces(); f < m.numFaces(); ++f) QCOMPARE(out.faceLabels[static_cast<std::size_t>(f)], 1);
    for (int f = 0; f < body.numFaces(); ++f)
      if (m.faceCentroids()(f, 0) < 0.0) QCOMPARE(out.faceLabels[static_cast<std::size_t>(f)], 0);
  }

  // Automatic: the side with more labelled area is copied.
  void sideWithMoreLabelledArea() {
    const Mesh m = bentSphere(3);
    Labeling l = Labeling::unlabelled(m.numFaces());
    l.names = {"a"};
    l.colours = {defaultLabelColour(0)};
    for (int f = 0; f < m.numFaces(); ++f)
      if (m.faceCentroids()(f, 0) <= 0.0 || (m.faceCentroids()(f, 0) > 0.0 && m.faceCentroids()(f, 1) > 0.5))
        l.faceLabels[static_cast<std::size_t>(f)] = 0;
    MirrorLabelReport report;
    const Labeling out = mirrorLabels(m, l, MirrorLabelOptions{}, &report);
    QCOMPARE(report.fromSide, -1);
    for (int f = 0; f < m.numFaces(); ++f) QCOMPARE(out.faceLabels[static_cast<std::size_t>(f)], 0);
  }

  // The polygon the view draws: a square across the unit cube's middle, a hexagon across its diagonal, nothing off it.
  void sectionOfABox() {
    const Eigen::Vector3d lo(0, 0, 0), hi(1, 1, 1);
    const std::vector<Eigen::Vector3d> square = planeBoxSection(MirrorPlane{Eigen::Vector3d::UnitX(), 0.5}, lo, hi);
    QCOMPARE(square.size(), std::size_t(4));
    double perimeter = 0.0;
    for (std::size_t k = 0; k < square.size(); ++k) {
      QVERIFY(std::abs(square[k].x() - 0.5) < 1e-12);
      perimeter += (square[(k + 1) % square.size()] - square[k]).norm();  // in order: the sides, not the diagonals
    }
    QVERIFY(std::abs(perimeter - 4.0) < 1e-12);
    const Eigen::Vector3d n = Eigen::Vector3d(1, 1, 1).normalized();
    QCOMPARE(planeBoxSection(MirrorPlane{n, n.dot(Eigen::Vector3d(0.5, 0.5, 0.5))}, lo, hi).size(), std::size_t(6));
    QVERIFY(planeBoxSection(MirrorPlane{Eigen::Vector3d::UnitX(), 2.0}, lo, hi).empty());
  }

  void sameForAnyThreadCount() {
    const Mesh m = movedMesh(bentSphere(4), turn(), Eigen::Vector3d(1, 2, 3));
    MirrorPlaneResult one, two;
    {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
      one = findMirrorPlane(m);
    }
    {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
      two = findMirrorPlane(m);
    }
    QCOMPARE(one.plane.normal, two.plane.normal);
    QCOMPARE(one.plane.offset, two.plane.offset);
    QCOMPARE(one.meanDistance, two.meanDistance);
  }

  void badInput() {
    const Mesh empty;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, findMirrorPlane(empty));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, mirrorFaceMap(empty, MirrorPlane{}));
    const Mesh m = bentSphere(2);
    MirrorPlaneOptions few;
    few.samples = 10;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, findMirrorPlane(m, few));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, mirrorFaceMap(m, MirrorPlane{}, 0.0));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, mirrorFaceMap(m, MirrorPlane{Eigen::Vector3d(2, 0, 0), 0.0}));
    Labeling wrong = Labeling::unlabelled(m.numFaces() - 1);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, mirrorLabels(m, wrong, MirrorLabelOptions{}));
    MirrorLabelOptions far;
    far.maxDistance = 1.5;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, mirrorLabels(m, Labeling::unlabelled(m.numFaces()), far));
  }

  void cancelling() {
    const Mesh m = bentSphere(3);
    auto token = std::make_shared<CancelToken>();
    token->cancel();
    const RunControl control({}, token);
    QVERIFY_THROWS_EXCEPTION(Cancelled, findMirrorPlane(m, {}, control));
    QVERIFY_THROWS_EXCEPTION(Cancelled, mirrorFaceMap(m, MirrorPlane{}, 0.02, control));
  }
};

QTEST_GUILESS_MAIN(TestMirror)
#include "test_mirror.moc"
