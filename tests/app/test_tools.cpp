// Tools driven by real mouse/key events on the viewport (under Xvfb, at the process's
// QT_SCALE_FACTOR): the brush labels faces under it and no back face, paint-through reaches back
// faces, the fill stops at a sharp edge, component fill, rectangle, cut along clicked points, pick, undo restores
// exactly, the camera does not move while painting; a main-window smoke test with screenshots.
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QDir>
#include <QListWidget>
#include <QTemporaryDir>
#include <QMimeData>
#include <QtTest>
#include <set>

#include "dataset_model.h"
#include "gui_test_support.h"
#include "job_runner.h"
#include "label_document.h"
#include "label_palette.h"
#include "main_window.h"
#include "mesh/mesh_io.h"
#include "mesh/selection.h"
#include "mesh_view.h"
#include "test_support.h"
#include "tool_controller.h"

using namespace partscope;
using partscope::app::LabelDocument;
using partscope::app::ToolController;
using partscope::widgets::MeshView;
using Tool = ToolController::Tool;

namespace {
QString shotPath(const QString& name) {
  const QString d = QString(PARTSCOPE_BIN_DIR) + "/../test-screenshots";
  QDir().mkpath(d);
  return d + "/" + name + "_" + QString::number(qApp->devicePixelRatio(), 'f', 2) + ".png";
}
bool facesEye(const Mesh& m, int f, const Eigen::Vector3d& eye) {
  return m.faceNormals().row(f).dot(eye.transpose() - m.faceCentroids().row(f)) > 0;
}
}  // namespace

class TestTools : public QObject {
  Q_OBJECT
  std::unique_ptr<MeshView> view;
  std::unique_ptr<LabelDocument> doc;
  std::unique_ptr<ToolController> tools;
  QTemporaryDir settingsDir;  // main-window tests keep their settings here, not in the user's config

  void load(const Mesh& mesh) {
    doc->reset(std::make_shared<const Mesh>(mesh), Labeling::unlabelled(mesh.numFaces()));
    doc->addLabel("a");
    doc->addLabel("b");
    tools->setCurrentLabel(0);
    tools->setBrushRadius(25);
    tools->setPaintThrough(false);
    tools->setFillAngleDegrees(30);
    tools->setBrushMode(ToolController::BrushMode::ScreenPixels);
    QTest::qWait(20);
  }
  // Loads two (test::twoSpheres) and fills the right sphere (x = +1.5, the second half of the
  // faces) with label 0 by the Component tool; returns where it clicked.
  QPoint loadTwoSpheresAndFillTheRightOne(const Mesh& two) {
    load(two);
    tools->setTool(ToolController::Tool::Component);
    const Eigen::Vector2d p = view->projectToWidget({1.5, 0.0, 1.0});
    const QPoint right(qRound(p.x()), qRound(p.y()));
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, right);
    return right;
  }
  QPoint centre() const { return QPoint(view->width() / 2, view->height() / 2); }
  int labelled(int label) const {
    return static_cast<int>(std::count(doc->faceLabels().begin(), doc->faceLabels().end(), label));
  }

 private slots:
  void initTestCase() {
    test::isolateSettings(settingsDir.path());
    view = std::make_unique<MeshView>();
    doc = std::make_unique<LabelDocument>();
    tools = std::make_unique<ToolController>(view.get(), doc.get());
    QObject::connect(doc.get(), &LabelDocument::meshReset, view.get(), [this] {
      view->setMesh(doc->mesh());
      view->setLabels(doc->faceLabels(), doc->labeling().colours);
    });
    QObject::connect(doc.get(), &LabelDocument::facesChanged, view.get(), [this](const std::vector<int>& f) {
      view->updateFaceLabels(f, doc->faceLabels(), doc->labeling().colours);
    });
    QObject::connect(doc.get(), &LabelDocument::labelingChanged, view.get(),
                     [this] { view->setLabels(doc->faceLabels(), doc->labeling().colours); });
    view->resize(400, 400);
    view->show();
    QVERIFY(QTest::qWaitForWindowExposed(view.get(), 20000));
  }

  void brushLabelsVisibleFacesOnly() {
    const Mesh sphere = test::icosphere(4);
    load(sphere);
    tools->setTool(Tool::Brush);
    tools->setBrushRadius(25);
    tools->setPaintThrough(false);
    const Eigen::Vector3d eye = view->cameraPosition();
    double camBefore[3];
    view->renderer()->GetActiveCamera()->GetPosition(camBefore);
    const std::vector<int> before = doc->faceLabels();
    const int passes = view->idPassCount();
    QTest::mousePress(view.get(), Qt::LeftButton, {}, centre());
    for (int i = 1; i <= 10; ++i) QTest::mouseMove(view.get(), centre() + QPoint(4 * i, 2 * i));
    QTest::mouseRelease(view.get(), Qt::LeftButton, {}, centre() + QPoint(40, 20));
    const int n = labelled(0);
    QVERIFY2(n > 30, qPrintable(QString("only %1 faces painted").arg(n)));
    for (int f = 0; f < sphere.numFaces(); ++f)
      if (doc->faceLabels()[f] == 0) QVERIFY2(facesEye(sphere, f, eye), "brush painted a back face");
    QVERIFY(view->saveScreenshot(shotPath("tools_brush_stroke")));
    // The face under the press point is painted; a face far outside the brush is not.
    QCOMPARE(doc->faceLabels()[view->pickFace(centre())], 0);
    const int far = view->pickFace(QPointF(view->width() * 0.5, view->height() * 0.7));  // 80 px below the stroke
    QVERIFY(far >= 0);
    QCOMPARE(doc->faceLabels()[far], kUnlabelled);
    // Every painted face lies under the stroke: its projected centroid is within the radius
    // (plus one face size, ~10 px: a face counts when any of its pixels is under the brush).
    const double r = tools->brushRadius() + 10.0;
    for (int f = 0; f < sphere.numFaces(); ++f) {
      if (doc->faceLabels()[f] != 0) continue;
      const Eigen::Vector2d p = view->projectToWidget(sphere.faceCentroids().row(f).transpose());
      const Eigen::Vector2d a(centre().x(), centre().y()), b = a + Eigen::Vector2d(40, 20);
      const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      QVERIFY2((p - (a + t * (b - a))).norm() <= r, qPrintable(QString("face %1 far from the stroke").arg(f)));
    }
    // One ID pass for the whole stroke (none per mouse move), and the camera did not move.
    QVERIFY(view->idPassCount() <= passes + 1);
    double camAfter[3];
    view->renderer()->GetActiveCamera()->GetPosition(camAfter);
    for (int k = 0; k < 3; ++k) QCOMPARE(camAfter[k], camBefore[k]);
    // The stroke is one undo step and undo restores exactly.
    QCOMPARE(doc->undoStack()->count(), 3);  // 2 label additions + the stroke
    doc->undoStack()->undo();
    QCOMPARE(doc->faceLabels(), before);
    QVERIFY(view->saveScreenshot(shotPath("tools_after_undo")));
    doc->undoStack()->redo();
    const QImage img = view->screenshot();
    QVERIFY(test::countDominant(img, 0, 60, 200) > 0 || test::distinctColours(img) > 20);
    QVERIFY(img.save(shotPath("tools_brush")));
  }

  void fastStrokeLeavesNoGap() {
    const Mesh sphere = test::icosphere(4);
    load(sphere);
    tools->setTool(Tool::Brush);
    tools->setBrushRadius(8);
    const QPoint a = centre() - QPoint(60, 0), b = centre() + QPoint(60, 0);
    QTest::mousePress(view.get(), Qt::LeftButton, {}, a);
    QTest::mouseMove(view.get(), b);  // one event for 120 px
    QTest::mouseRelease(view.get(), Qt::LeftButton, {}, b);
    for (int x = a.x(); x <= b.x(); x += 6) {
      const int f = view->pickFace(QPointF(x, centre().y()));
      QVERIFY(f >= 0);
      QVERIFY2(doc->faceLabels()[f] == 0, qPrintable(QString("gap at x = %1").arg(x)));
    }
    QCOMPARE(doc->faceLabels()[view->pickFace(QPointF(centre().x(), centre().y() + 40))], kUnlabelled);
  }

  void eraserAndPaintThrough() {
    const Mesh sphere = test::icosphere(4);
    load(sphere);
    const Eigen::Vector3d eye = view->cameraPosition();
    tools->setTool(Tool::Brush);
    tools->setPaintThrough(true);
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, centre());
    int back = 0, front = 0;
    for (int f = 0; f < sphere.numFaces(); ++f)
      if (doc->faceLabels()[f] == 0) (facesEye(sphere, f, eye) ? front : back)++;
    QVERIFY(front > 10);
    QVERIFY2(back > front / 2, "paint-through did not reach the back of the sphere");
    tools->setPaintThrough(false);
    tools->setTool(Tool::Eraser);
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, centre());
    int frontLeft = 0, backLeft = 0;
    for (int f = 0; f < sphere.numFaces(); ++f)
      if (doc->faceLabels()[f] == 0) (facesEye(sphere, f, eye) ? frontLeft : backLeft)++;
    QVERIFY(frontLeft < front / 4);  // erased at the front ...
    QCOMPARE(backLeft, back);        // ... the hidden back faces untouched
  }

  // Geodesic brush: a click paints exactly the surface disk (core geodesicDisk) of the face under
  // the cursor, whatever the screen scale; on a box it stops at the hidden sides unless paint
  // through is on.
  void geodesicBrushPaintsSurfaceDisk() {
    const Mesh sphere = test::icosphere(4);
    load(sphere);
    tools->setTool(Tool::Brush);
    tools->setBrushMode(ToolController::BrushMode::Geodesic);
    tools->setGeodesicRadiusPercent(10);
    const Mesh::Vertices& V = sphere.vertices();
    const double diagonal = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
    QVERIFY(std::abs(tools->geodesicRadius() - 0.1 * diagonal) < 1e-12);
    const int seed = view->pickFace(centre());
    QVERIFY(seed >= 0);
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, centre());
    std::vector<int> painted;
    for (int f = 0; f < sphere.numFaces(); ++f)
      if (doc->faceLabels()[f] == 0) painted.push_back(f);
    const std::vector<int> disk = geodesicDisk(sphere, seed, tools->geodesicRadius());
    QVERIFY(disk.size() > 20);
    QCOMPARE(painted, disk);  // a disk of ~20 degrees around the view centre: all visible
    // Every painted centroid lies within the radius (geodesic >= Euclidean distance).
    for (int f : painted)
      QVERIFY((sphere.faceCentroids().row(f) - sphere.faceCentroids().row(seed)).norm() <= tools->geodesicRadius());

    const int n = 8;
    const Mesh box = test::gridBox(n);
    load(box);
    tools->setTool(Tool::Brush);
    tools->setBrushMode(ToolController::BrushMode::Geodesic);
    tools->setGeodesicRadiusPercent(60);  // reaches over the edges of the front side
    const Eigen::Vector3d eye = view->cameraPosition();
    const int boxSeed = view->pickFace(centre());
    QVERIFY(boxSeed >= 0);
    const std::vector<int> boxDisk = geodesicDisk(box, boxSeed, tools->geodesicRadius());
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, centre());
    std::vector<int> front;
    for (int f : boxDisk)
      if (facesEye(box, f, eye)) front.push_back(f);
    QVERIFY(front.size() < boxDisk.size());  // the disk wraps onto sides turned away from the camera
    std::vector<int> visiblePainted;
    for (int f = 0; f < box.numFaces(); ++f)
      if (doc->faceLabels()[f] == 0) visiblePainted.push_back(f);
    QCOMPARE(visiblePainted, front);
    tools->setPaintThrough(true);
    tools->setCurrentLabel(1);
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, centre());
    std::vector<int> throughPainted;
    for (int f = 0; f < box.numFaces(); ++f)
      if (doc->faceLabels()[f] == 1) throughPainted.push_back(f);
    QCOMPARE(throughPainted, boxDisk);
    tools->setPaintThrough(false);
    tools->setBrushMode(ToolController::BrushMode::ScreenPixels);
  }

  void fillStopsAtSharpEdge() {
    const int n = 8;
    const Mesh box = test::gridBox(n);
    load(box);
    tools->setTool(Tool::Fill);
    tools->setFillAngleDegrees(30);
    view->renderer()->GetActiveCamera()->Elevation(20);
    view->renderer()->GetActiveCamera()->Azimuth(20);
    view->renderer()->ResetCameraClippingRange();
    view->render();
    // Click the projected centre of the +z side (faces [0, 2n^2)).
    const Eigen::Vector2d p = view->projectToWidget({0.1, 0.1, 1.0});
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, QPoint(qRound(p.x()), qRound(p.y())));
    const int side = 2 * n * n;
    QCOMPARE(labelled(0), side);
    for (int f = 0; f < side; ++f) QCOMPARE(doc->faceLabels()[f], 0);
    QVERIFY(view->saveScreenshot(shotPath("tools_fill")));
    // A second label filled on the same side stops at the first label's faces? It replaces them:
    // the fill grows through faces of the seed's label only, so it covers exactly the side again.
    tools->setCurrentLabel(1);
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, QPoint(qRound(p.x()), qRound(p.y())));
    QCOMPARE(labelled(1), side);
    QCOMPARE(labelled(0), 0);
    // With a threshold above 90 degrees the fill wraps around the whole box.
    doc->undoStack()->undo();
    doc->undoStack()->undo();
    tools->setCurrentLabel(0);
    tools->setFillAngleDegrees(95);
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, QPoint(qRound(p.x()), qRound(p.y())));
    QCOMPARE(labelled(0), box.numFaces());
    view->resetView();
  }

  void componentAndRectangleAndPick() {
    const Mesh two = test::twoSpheres(3);
    const int half = two.numFaces() / 2;
    const QPoint right = loadTwoSpheresAndFillTheRightOne(two);
    QCOMPARE(labelled(0), half);
    for (int f = half; f < two.numFaces(); ++f) QCOMPARE(doc->faceLabels()[f], 0);

    // Rectangle over the left sphere's upper half: only visible faces with y > 0 of the left sphere.
    tools->setTool(Tool::Rectangle);
    tools->setCurrentLabel(1);
    const Eigen::Vector2d a = view->projectToWidget({-2.6, 1.1, 1.0}), b = view->projectToWidget({-0.4, 0.05, 1.0});
    QTest::mousePress(view.get(), Qt::LeftButton, {}, QPoint(qRound(a.x()), qRound(a.y())));
    QTest::mouseMove(view.get(), QPoint(qRound((a.x() + b.x()) / 2), qRound((a.y() + b.y()) / 2)));
    QTest::mouseRelease(view.get(), Qt::LeftButton, {}, QPoint(qRound(b.x()), qRound(b.y())));
    const Eigen::Vector3d eye = view->cameraPosition();
    const int inRect = labelled(1);
    QVERIFY(inRect > 20);
    for (int f = 0; f < two.numFaces(); ++f)
      if (doc->faceLabels()[f] == 1) {
        QVERIFY(f < half);
        QVERIFY(two.faceCentroids()(f, 1) > -0.05);
        QVERIFY(facesEye(two, f, eye));
      }

    tools->setTool(Tool::Pick);
    QSignalSpy picked(tools.get(), &ToolController::picked);
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, right);
    QCOMPARE(picked.count(), 1);
    const int face = picked.first().at(0).toInt();
    QVERIFY(face >= half);
    QCOMPARE(picked.first().at(1).toInt(), 0);
    QCOMPARE(picked.first().at(2).toDouble(), two.faceAreas()(face));
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, QPoint(2, 2));
    QCOMPARE(picked.last().at(0).toInt(), -1);
  }

  // A locked label keeps its faces under every tool: a rectangle over both spheres with the other
  // label takes the free sphere's visible faces and none of the locked one's, the eraser leaves it
  // too, and the tools say how many faces they left.
  void lockedLabelSurvivesTheTools() {
    const Mesh two = test::twoSpheres(3);
    const int half = two.numFaces() / 2;
    const QPoint right = loadTwoSpheresAndFillTheRightOne(two);
    QCOMPARE(labelled(0), half);
    doc->setLabelLocked(0, true);
    QSignalSpy messages(tools.get(), &ToolController::message);
    tools->setTool(Tool::Rectangle);
    tools->setCurrentLabel(1);
    QTest::mousePress(view.get(), Qt::LeftButton, {}, QPoint(1, 1));
    QTest::mouseMove(view.get(), centre());
    QTest::mouseRelease(view.get(), Qt::LeftButton, {}, QPoint(view->width() - 2, view->height() - 2));
    QCOMPARE(labelled(0), half);  // the locked sphere is whole
    for (int f = half; f < two.numFaces(); ++f) QCOMPARE(doc->faceLabels()[f], 0);
    QVERIFY(labelled(1) > 20);  // the free sphere's visible side
    for (int f = 0; f < two.numFaces(); ++f)
      if (doc->faceLabels()[f] == 1) QVERIFY(f < half);
    QVERIFY(doc->facesLeftAlone() > 20);
    QVERIFY(!messages.isEmpty());
    QVERIFY2(messages.last().at(0).toString().contains(
                 QString("%1 faces of locked or hidden labels").arg(doc->facesLeftAlone())),
             qPrintable(messages.last().at(0).toString()));
    tools->setTool(Tool::Eraser);
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, right);
    QCOMPARE(labelled(0), half);
    doc->setLabelLocked(0, false);
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, right);
    QVERIFY(labelled(0) < half);  // unlocked, the eraser works again
  }

  void lassoSelects() {
    const Mesh sphere = test::icosphere(3);
    load(sphere);
    tools->setTool(Tool::Lasso);
    const QPoint c = centre();
    const QPoint pts[] = {c + QPoint(-30, -30), c + QPoint(30, -30), c + QPoint(30, 30), c + QPoint(-30, 30)};
    QTest::mousePress(view.get(), Qt::LeftButton, {}, pts[0]);
    for (int i = 1; i < 4; ++i) QTest::mouseMove(view.get(), pts[i]);
    QTest::mouseRelease(view.get(), Qt::LeftButton, {}, pts[3]);
    QVERIFY(labelled(0) > 5);
    QCOMPARE(doc->faceLabels()[view->pickFace(c)], 0);
    QCOMPARE(doc->faceLabels()[view->pickFace(c + QPoint(60, 0))], kUnlabelled);
  }

  void cutToolCutsAlongClickedPoints() {
    const Mesh grid = test::planeGrid(8, 8.0);  // unit cells in z = 0, facing the camera
    load(grid);
    tools->setTool(Tool::Cut);
    auto at = [this](double x, double y) {
      const Eigen::Vector2d p = view->projectToWidget({x, y, 0.0});
      return QPoint(qRound(p.x()), qRound(p.y()));
    };
    auto cellOf = [&](int f) { return grid.faceCentroids().row(f); };
    // A closed loop around the square [2, 6] x [2, 6]: four clicks a little inside its corners (the nearest corner of
    // the face under each is the square's corner), then one near the first point.
    const double corners[4][2] = {{2.1, 2.1}, {5.9, 2.1}, {5.9, 5.9}, {2.1, 5.9}};
    for (const auto& c : corners) QTest::mouseClick(view.get(), Qt::LeftButton, {}, at(c[0], c[1]));
    QCOMPARE(tools->cutPointCount(), 4);
    QVERIFY(!tools->cutEnded());
    QTest::keyClick(view.get(), Qt::Key_Backspace);  // the last point back, then clicked again
    QCOMPARE(tools->cutPointCount(), 3);
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, at(2.1, 5.9));
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, at(2.05, 2.05));  // within 10 px of the first point
    QVERIFY(tools->cutClosed());
    QCOMPARE(view->cutPathVertexCount(), 17);  // 16 unit edges around the square, back to the start
    QCOMPARE(labelled(0), 0);
    QVERIFY(view->saveScreenshot(shotPath("tools_cut_loop")));
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, at(4.5, 3.5));  // inside: the side to label
    QCOMPARE(labelled(0), 32);
    for (int f = 0; f < grid.numFaces(); ++f)
      if (doc->faceLabels()[f] == 0) QVERIFY(cellOf(f).x() > 2 && cellOf(f).x() < 6 && cellOf(f).y() > 2);
    QCOMPARE(view->cutPathVertexCount(), 0);  // the next click starts a new path
    doc->undoStack()->undo();
    QCOMPARE(labelled(0), 0);  // one undo step
    // An open path across a label: the top half labelled b, a cut from the bottom edge at x = 3 up to b, Enter, then
    // a click on the left: only the unlabelled faces left of the cut take label a.
    std::vector<int> top;
    for (int f = 0; f < grid.numFaces(); ++f)
      if (cellOf(f).y() > 4) top.push_back(f);
    doc->paintFaces(top, 1);
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, at(3.05, 0.1));
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, at(3.05, 3.9));
    QCOMPARE(tools->cutPointCount(), 2);
    QTest::keyClick(view.get(), Qt::Key_Return);
    QVERIFY(tools->cutEnded() && !tools->cutClosed());
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, at(1.5, 1.5));
    QCOMPARE(labelled(0), 24);  // columns 0-2 of rows 0-3
    QCOMPARE(labelled(1), 64);  // b untouched
    // Another tool drops a path that is being drawn.
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, at(5.1, 1.1));
    QCOMPARE(tools->cutPointCount(), 1);
    QCOMPARE(view->cutPathVertexCount(), 1);
    tools->setTool(Tool::Brush);
    QCOMPARE(tools->cutPointCount(), 0);
    QCOMPARE(view->cutPathVertexCount(), 0);
  }

  void segmentToolLabelsWholeSegments() {
    const Mesh grid = test::planeGrid(8, 8.0);  // unit cells in z = 0, facing the camera
    load(grid);
    auto at = [this](double x, double y) {
      const Eigen::Vector2d p = view->projectToWidget({x, y, 0.0});
      return QPoint(qRound(p.x()), qRound(p.y()));
    };
    // Four segments: the quarters of the square (by the cell centres).
    std::vector<int> quarters(static_cast<std::size_t>(grid.numFaces()));
    for (int f = 0; f < grid.numFaces(); ++f) {
      const Eigen::Vector3d c = grid.faceCentroids().row(f).transpose();
      quarters[static_cast<std::size_t>(f)] = (c.x() > 4 ? 1 : 0) + (c.y() > 4 ? 2 : 0);
    }
    QSignalSpy wanted(tools.get(), &ToolController::segmentsWanted);
    tools->setTool(Tool::Segment);
    QCOMPARE(wanted.count(), 1);  // the window computes them on this signal
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, at(1.5, 1.5));
    QCOMPARE(labelled(0), 0);                    // no segments yet: nothing happens
    tools->setSegments(std::vector<int>(5, 0));  // not one per face: refused
    QVERIFY(!tools->hasSegments());
    tools->setSegments(quarters);
    QCOMPARE(tools->segmentCount(), 4);
    QCOMPARE(view->segmentBorderEdgeCount(), 16);  // the cross through the square: 2 x 8 unit edges
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, at(1.5, 1.5));
    QCOMPARE(labelled(0), 32);  // the lower-left quarter, whole
    for (int f = 0; f < grid.numFaces(); ++f)
      if (doc->faceLabels()[f] == 0) QCOMPARE(quarters[static_cast<std::size_t>(f)], 0);
    QVERIFY(view->saveScreenshot(shotPath("tools_segments")));
    // A drag from the lower right through the upper right quarter: both, one undo step.
    tools->setCurrentLabel(1);
    QTest::mousePress(view.get(), Qt::LeftButton, {}, at(6.5, 1.5));
    for (int i = 1; i <= 5; ++i) QTest::mouseMove(view.get(), at(6.5, 1.5 + i));
    QTest::mouseRelease(view.get(), Qt::LeftButton, {}, at(6.5, 6.5));
    QCOMPARE(labelled(1), 64);
    doc->undoStack()->undo();
    QCOMPARE(labelled(1), 0);
    QCOMPARE(labelled(0), 32);
    // A locked label keeps its faces.
    doc->setLabelLocked(0, true);
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, at(1.5, 1.5));
    QCOMPARE(labelled(0), 32);
    doc->setLabelLocked(0, false);
    // Shift+click asks for the segment under the mouse to be split, and labels nothing; the background asks nothing.
    QSignalSpy split(tools.get(), &ToolController::segmentSplitWanted);
    const int undoSteps = doc->undoStack()->count();
    QTest::mouseClick(view.get(), Qt::LeftButton, Qt::ShiftModifier, at(6.5, 6.5));
    QCOMPARE(split.count(), 1);
    QCOMPARE(split.at(0).at(0).toInt(), 3);  // the upper-right quarter
    QCOMPARE(labelled(1), 0);
    QCOMPARE(doc->undoStack()->count(), undoSteps);
    QTest::mouseClick(view.get(), Qt::LeftButton, Qt::ShiftModifier, at(-20.0, -20.0));
    QCOMPARE(split.count(), 1);
    // Ctrl+click: the segment and the unlabelled faces of the segments like it, as one undo step. Quarters 1 and 3
    // are like 0; quarter 3 half labelled with b keeps that half. A like-list of another length is dropped (the
    // segment alone then).
    {
      std::vector<int> upperRight;
      for (int f = 0; f < grid.numFaces(); ++f)
        if (quarters[static_cast<std::size_t>(f)] == 3 && grid.faceCentroids()(f, 0) > 6.0) upperRight.push_back(f);
      doc->undoStack()->undo();  // the lower-left quarter of label a goes
      QCOMPARE(labelled(0), 0);
      doc->paintFaces(upperRight, 1);
      tools->setSegments(quarters, {{1}});
      QVERIFY(!tools->hasSimilarSegments());
      tools->setCurrentLabel(0);
      QTest::mouseClick(view.get(), Qt::LeftButton, Qt::ControlModifier, at(1.5, 1.5));
      QCOMPARE(labelled(0), 32);  // quarter 0 alone
      doc->undoStack()->undo();
      tools->setSegments(quarters, {{1, 3}, {0}, {}, {0}});
      QVERIFY(tools->hasSimilarSegments());
      const int steps = doc->undoStack()->index();
      QTest::mouseClick(view.get(), Qt::LeftButton, Qt::ControlModifier, at(1.5, 1.5));
      QCOMPARE(labelled(0), 32 + 32 + 16);  // quarters 0 and 1, and the unlabelled half of 3
      QCOMPARE(labelled(1), 16);            // b keeps its half
      for (int f = 0; f < grid.numFaces(); ++f)
        if (doc->faceLabels()[f] == 0) QVERIFY(quarters[static_cast<std::size_t>(f)] != 2);
      QCOMPARE(doc->undoStack()->index(), steps + 1);
      doc->undoStack()->undo();
      QCOMPARE(labelled(0), 0);
      QCOMPARE(labelled(1), 16);
      // Ctrl+click on a segment like nothing labels it alone.
      QTest::mouseClick(view.get(), Qt::LeftButton, Qt::ControlModifier, at(1.5, 6.5));
      QCOMPARE(labelled(0), 32);
      doc->undoStack()->undo();
      doc->undoStack()->undo();  // b's half
      QCOMPARE(labelled(1), 0);
    }
    // The borders are drawn while the tool is on; the segments stay for its next use; a new mesh drops them.
    tools->setTool(Tool::Brush);
    QCOMPARE(view->segmentBorderEdgeCount(), 0);
    tools->setTool(Tool::Segment);
    QCOMPARE(wanted.count(), 1);
    QCOMPARE(view->segmentBorderEdgeCount(), 16);
    load(test::planeGrid(4, 4.0));
    QVERIFY(!tools->hasSegments());
    QCOMPARE(view->segmentBorderEdgeCount(), 0);
    QCOMPARE(wanted.count(), 2);  // the tool is on: the new mesh's segments are asked for
    tools->setTool(Tool::Brush);
    load(test::planeGrid(4, 4.0));
    QCOMPARE(wanted.count(), 2);  // not with another tool
  }

  void cameraToolRotates() {
    load(test::icosphere(2));
    tools->setTool(Tool::Camera);
    double before[3], after[3];
    view->renderer()->GetActiveCamera()->GetPosition(before);
    QTest::mousePress(view.get(), Qt::LeftButton, {}, centre());
    for (int i = 1; i <= 5; ++i) QTest::mouseMove(view.get(), centre() + QPoint(10 * i, 0));
    QTest::mouseRelease(view.get(), Qt::LeftButton, {}, centre() + QPoint(50, 0));
    view->renderer()->GetActiveCamera()->GetPosition(after);
    QVERIFY(std::abs(after[0] - before[0]) > 1e-3);
    QCOMPARE(labelled(0), 0);
    view->resetView();
  }

  void mainWindowSmoke() {
    qputenv("PARTSCOPE_NO_DIALOGS", "1");
    QTemporaryDir tmp;
    const Mesh sphere = test::icosphere(3);
    const QString mesh = tmp.path() + "/ball.off";
    writeMesh(mesh.toStdString(), sphere);
    app::MainWindow w;
    w.resize(900, 700);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w, 20000));
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w, 20000));  // window shortcuts need an active window
    w.openPath(tmp.path());                           // folder: dataset browser + first mesh, opened in the background
    QTRY_VERIFY_WITH_TIMEOUT(w.document()->hasMesh(), 20000);
    QCOMPARE(w.dataset()->rowCount(), 1);
    w.document()->addLabel("one");
    w.document()->addLabel("two");
    w.document()->addLabel("three");
    // Keys 1-9 select labels.
    w.view()->setFocus();
    QTest::keyClick(&w, Qt::Key_3);
    QCOMPARE(w.palette()->currentLabel(), 2);
    QCOMPARE(w.tools()->currentLabel(), 2);
    QTest::keyClick(&w, Qt::Key_B);  // brush tool shortcut
    QCOMPARE(w.tools()->tool(), Tool::Brush);
    const QPoint c(w.view()->width() / 2, w.view()->height() / 2);
    QTest::mouseClick(w.view(), Qt::LeftButton, {}, c);
    QCOMPARE(w.document()->faceLabels()[w.view()->pickFace(c)], 2);
    QVERIFY(w.windowTitle().contains('*'));
    QTRY_VERIFY_WITH_TIMEOUT(w.palette()->findChild<QListWidget*>()->item(2)->text().contains(QString("(%1, ").arg(
                                 std::count(w.document()->faceLabels().begin(), w.document()->faceLabels().end(), 2))),
                             20000);
    QTest::qWait(50);
    const QImage img = w.view()->screenshot();
    QVERIFY(test::distinctColours(img) > 20);
    QVERIFY(img.save(shotPath("main_window")));
    QVERIFY(w.grab().save(shotPath("main_window_full")));
    QTest::keySequence(&w, QKeySequence::Undo);
    QCOMPARE(w.document()->faceLabels()[w.view()->pickFace(c)], kUnlabelled);
  }

  // View > Colour by shape diameter runs in the JobRunner and switches to scalar colours; Edit >
  // Smooth boundary (S) between the current label and its only neighbour label is one undo step.
  void mainWindowShapeDiameterAndSmoothBoundary() {
    qputenv("PARTSCOPE_NO_DIALOGS", "1");
    QTemporaryDir tmp;
    const QString mesh = tmp.path() + "/ball.off";
    writeMesh(mesh.toStdString(), test::icosphere(3));
    app::MainWindow w;
    w.resize(900, 700);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w, 20000));
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w, 20000));
    w.openPath(mesh);
    QTRY_VERIFY_WITH_TIMEOUT(w.document()->hasMesh(), 20000);
    QAction* sdf = nullptr;
    for (QAction* a : w.findChildren<QAction*>())
      if (a->text().contains("(SDF)")) sdf = a;
    QVERIFY(sdf);
    QCOMPARE(w.view()->colourMode(), widgets::MeshView::ColourMode::Labels);
    sdf->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(w.view()->colourMode(), widgets::MeshView::ColourMode::Scalar, 30000);
    QVERIFY(!w.jobs()->isBusy());
    sdf->trigger();
    QCOMPARE(w.view()->colourMode(), widgets::MeshView::ColourMode::Labels);

    // Two labels with a ragged boundary; label 0 current, label 1 its only neighbour: no dialog.
    LabelDocument* doc = w.document();
    doc->addLabel("top");
    doc->addLabel("bottom");
    std::vector<int> top, bottom;
    const Mesh& m = *doc->mesh();
    for (int f = 0; f < m.numFaces(); ++f) {
      const Eigen::Vector3d c = m.faceCentroids().row(f).transpose();
      (c.z() > 0.3 * std::sin(6.0 * std::atan2(c.y(), c.x())) ? top : bottom).push_back(f);
    }
    doc->paintFaces(top, 0);
    doc->paintFaces(bottom, 1);
    w.view()->setFocus();
    QTest::keyClick(&w, Qt::Key_1);
    QCOMPARE(w.tools()->currentLabel(), 0);
    const std::vector<int> before = doc->faceLabels();
    const int steps = doc->undoStack()->count();
    QTest::keyClick(&w, Qt::Key_S);
    QCOMPARE(doc->undoStack()->count(), steps + 1);
    QVERIFY(doc->faceLabels() != before);
    QTest::keySequence(&w, QKeySequence::Undo);
    QCOMPARE(doc->faceLabels(), before);
  }

  // PageDown / PageUp step through the dataset browser; a dropped mesh file is opened.
  void mainWindowNextShapeAndDrop() {
    qputenv("PARTSCOPE_NO_DIALOGS", "1");
    QTemporaryDir tmp, other;
    for (int i = 0; i < 3; ++i)
      writeMesh((tmp.path() + QString("/s%1.off").arg(i)).toStdString(), test::icosphere(1 + i));
    const QString dropped = other.path() + "/dropped.off";
    writeMesh(dropped.toStdString(), test::icosphere(2));
    app::MainWindow w;
    w.resize(900, 700);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w, 20000));
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w, 20000));
    w.openPath(tmp.path());
    QTRY_VERIFY_WITH_TIMEOUT(w.document()->hasMesh(), 20000);
    QCOMPARE(w.dataset()->rowCount(), 3);
    auto row = [&] { return w.dataset()->rowOfPath(w.document()->meshPath()); };
    QCOMPARE(row(), 0);
    w.view()->setFocus();
    QTest::keyClick(&w, Qt::Key_PageDown);
    QTRY_COMPARE_WITH_TIMEOUT(row(), 1, 20000);
    QTest::keyClick(&w, Qt::Key_PageDown);
    QTRY_COMPARE_WITH_TIMEOUT(row(), 2, 20000);
    QVERIFY(!w.stepShape(+1));  // last shape: stays
    QTest::keyClick(&w, Qt::Key_PageUp);
    QTRY_COMPARE_WITH_TIMEOUT(row(), 1, 20000);
    QCOMPARE(w.document()->mesh()->numFaces(), test::icosphere(2).numFaces());

    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(tmp.path() + "/notes.txt")});
    QDragEnterEvent rejected(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, {});
    QApplication::sendEvent(&w, &rejected);
    QVERIFY(!rejected.isAccepted());
    mime.setUrls({QUrl::fromLocalFile(dropped)});
    QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, {});
    QApplication::sendEvent(&w, &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, {});
    QApplication::sendEvent(&w, &drop);
    QTRY_COMPARE_WITH_TIMEOUT(QFileInfo(w.document()->meshPath()).fileName(), QString("dropped.off"), 20000);
  }

  void cleanupTestCase() {
    tools.reset();
    view.reset();
    doc.reset();
  }
};

PARTSCOPE_GUI_TEST_MAIN(TestTools)
#include "test_tools.moc"
