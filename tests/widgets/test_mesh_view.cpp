// MeshView under Xvfb: the frame is drawn, label colours appear where they should, and picking
// through the ID pass returns visible faces only, at the process's QT_SCALE_FACTOR.
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QtTest>
#include <filesystem>

#include "gui_test_support.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh_view.h"
#include "test_support.h"

using namespace partscope;
using partscope::widgets::MeshView;

namespace {
QString outDir() {
  const QString d = QString(PARTSCOPE_BIN_DIR) + "/../test-screenshots";
  QDir().mkpath(d);
  return d;
}
QString scaleTag() { return QString::number(qApp->devicePixelRatio(), 'f', 2); }
}  // namespace

class TestMeshView : public QObject {
  Q_OBJECT
  std::unique_ptr<MeshView> view;
  std::shared_ptr<const Mesh> sphere;
  std::vector<int> halves;  // x < 0: label 0 (red), x >= 0: label 1 (blue)
  const std::vector<Rgb> palette{{255, 0, 0}, {0, 0, 255}};

 private slots:
  void initTestCase() {
    sphere = std::make_shared<const Mesh>(test::icosphere(4));
    for (int f = 0; f < sphere->numFaces(); ++f) halves.push_back(sphere->faceCentroids()(f, 0) < 0 ? 0 : 1);
    view = std::make_unique<MeshView>();
    view->resize(400, 300);
    view->show();
    QVERIFY(QTest::qWaitForWindowExposed(view.get()));
    view->setMesh(sphere);
    view->setLabels(halves, palette);
  }

  void rendersNonBlankWithLabelColours() {
    const QImage img = view->screenshot();
    QCOMPARE(img.width(), view->deviceWidth());
    QVERIFY(test::distinctColours(img) > 20);
    const int red = test::countDominant(img, 0), blue = test::countDominant(img, 2);
    QVERIFY2(red > 2000 && blue > 2000, qPrintable(QString("red %1 blue %2").arg(red).arg(blue)));
    // Looking down -z, label 0 (x < 0) is on the left half of the image, label 1 on the right.
    const QImage left = img.copy(0, 0, img.width() / 2, img.height());
    const QImage right = img.copy(img.width() / 2, 0, img.width() / 2, img.height());
    QVERIFY(test::countDominant(left, 0) > 20 * test::countDominant(left, 2) + 1);
    QVERIFY(test::countDominant(right, 2) > 20 * test::countDominant(right, 0) + 1);
    QVERIFY(img.save(outDir() + "/mesh_view_labels_" + scaleTag() + ".png"));
  }

  void shadingAndScalarModes() {
    view->setColourMode(MeshView::ColourMode::Shading);
    QImage img = view->screenshot();
    QCOMPARE(test::countDominant(img, 0), 0);
    QCOMPARE(test::countDominant(img, 2, 60, 40) < 50, true);
    std::vector<double> height;
    for (int f = 0; f < sphere->numFaces(); ++f) height.push_back(sphere->faceCentroids()(f, 1));
    view->setFaceScalars(height, "height");
    view->setColourMode(MeshView::ColourMode::Scalar);
    img = view->screenshot();
    // Blue-to-red map over y: both ends appear.
    QVERIFY(test::countDominant(img, 0, 120, 80) > 200);
    QVERIFY(test::countDominant(img, 2, 120, 80) > 200);
    QVERIFY(img.save(outDir() + "/mesh_view_scalar_" + scaleTag() + ".png"));
    view->setWireframe(true);
    view->setFlatShading(false);
    view->setShowBoundaries(true);
    view->setColourMode(MeshView::ColourMode::Labels);
    img = view->screenshot();
    QVERIFY(test::countDominant(img, 0) > 1000);
    QVERIFY(img.save(outDir() + "/mesh_view_wire_" + scaleTag() + ".png"));
    view->setWireframe(false);
    view->setFlatShading(true);
    view->setShowBoundaries(false);
  }

  void pickingReturnsVisibleFaceUnderCursor() {
    view->resetView();
    view->screenshot();
    const int before = view->idPassCount();
    const Eigen::Vector3d eye = view->cameraPosition();
    int checked = 0, agree = 0;
    for (int f = 0; f < sphere->numFaces(); f += 13) {
      const Eigen::Vector3d c = sphere->faceCentroids().row(f).transpose();
      const Eigen::Vector3d n = sphere->faceNormals().row(f).transpose();
      const Eigen::Vector2d p = view->projectToWidget(c);
      if (p.x() < 2 || p.y() < 2 || p.x() > view->width() - 2 || p.y() > view->height() - 2) continue;
      const int picked = view->pickFace(QPointF(p.x(), p.y()));
      // A face pointing well away from the eye is hidden by the front of the sphere.
      if (n.dot((eye - c).normalized()) < -0.2) {
        QVERIFY2(picked != f, "picked a back face");
        QVERIFY(picked >= 0);
        QVERIFY(sphere->faceNormals().row(picked).dot(
                    (eye - sphere->faceCentroids().row(picked).transpose()).transpose()) > 0);
      } else if (n.dot((eye - c).normalized()) > 0.5) {
        ++checked;
        if (picked == f) ++agree;
      }
    }
    // Face centroids of a level-4 sphere are ~5 device pixels apart at this size: picking the
    // projected centroid of a front face returns that face (rounding at edges tolerated).
    QVERIFY2(checked > 60, qPrintable(QString("checked %1 agree %2").arg(checked).arg(agree)));
    QVERIFY2(agree >= checked * 9 / 10, qPrintable(QString("%1 of %2").arg(agree).arg(checked)));
    QVERIFY(view->pickFace(QPointF(3, 3)) == -1);  // background corner
    // One ID pass for all of those picks.
    QCOMPARE(view->idPassCount(), before + 1);
  }

  void visibleRegionExcludesBackFaces() {
    const Eigen::Vector3d eye = view->cameraPosition();
    const double r = view->dpr();
    ScreenRegion disk;
    disk.centre = {view->deviceWidth() / 2.0, view->deviceHeight() / 2.0};
    disk.radius = 40 * r;
    const auto vis = view->visibleFacesInRegion(disk);
    const auto through = view->facesInRegionThrough(disk);
    QVERIFY(vis.size() > 20);
    for (int f : vis) QVERIFY(sphere->faceNormals().row(f).dot(eye.transpose() - sphere->faceCentroids().row(f)) > 0);
    // Painting through reaches the back of the sphere too: about twice as many faces.
    int back = 0;
    for (int f : through)
      if (sphere->faceNormals().row(f).dot(eye.transpose() - sphere->faceCentroids().row(f)) < 0) ++back;
    QVERIFY(back > static_cast<int>(vis.size()) / 2);
  }

  void cameraChangeInvalidatesIds() {
    const int before = view->idPassCount();
    view->pickFace(QPointF(view->width() / 2.0, view->height() / 2.0));
    QCOMPARE(view->idPassCount(), before);  // cached
    view->renderer()->GetActiveCamera()->Azimuth(90);
    view->pickFace(QPointF(view->width() / 2.0, view->height() / 2.0));
    QCOMPARE(view->idPassCount(), before + 1);
  }

  void realMesh() {
    PARTSCOPE_REQUIRE_SHARED_DATA();
    const auto path = test::sharedData() / "labeledDb/Octopus/125.off";
    auto mesh = std::make_shared<const Mesh>(readMesh(path));
    const Labeling labels = readLabels(test::sharedData() / "labeledDb/Octopus/125_labels.txt", *mesh);
    view->setMesh(mesh);
    view->setLabels(labels.faceLabels, labels.colours);
    const QImage img = view->screenshot();
    QVERIFY(test::distinctColours(img) > 50);
    QVERIFY(img.save(outDir() + "/mesh_view_octopus_" + scaleTag() + ".png"));
    const int f = view->pickFace(QPointF(view->width() / 2.0, view->height() / 2.0));
    QVERIFY(f >= -1 && f < mesh->numFaces());
  }

  void interactionProxyKeepsColoursAndPicking() {
    // A level-5 icosphere (20,480 faces) with a proxy of ~2,000 faces, used on any renderer.
    auto big = std::make_shared<const Mesh>(test::icosphere(5));
    std::vector<int> labels;
    for (int f = 0; f < big->numFaces(); ++f) labels.push_back(big->faceCentroids()(f, 0) < 0 ? 0 : 1);
    view->setLodFaces(10000, 2000, 0);
    view->setMesh(big);
    view->setLabels(labels, palette);
    QVERIFY2(view->lodFaceCount() > 2000 / 1.6 && view->lodFaceCount() < 2000 * 1.6,
             qPrintable(QString::number(view->lodFaceCount())));
    QVERIFY(!view->lodActive());
    view->setInteracting(true);
    QVERIFY(view->lodActive());
    // The proxy carries the label colours: red left, blue right, as on the full mesh.
    QImage img = view->screenshot();
    const QImage left = img.copy(0, 0, img.width() / 2, img.height());
    const QImage right = img.copy(img.width() / 2, 0, img.width() / 2, img.height());
    QVERIFY(test::countDominant(left, 0) > 2000 && test::countDominant(right, 2) > 2000);
    QVERIFY(test::countDominant(left, 2) < test::countDominant(left, 0) / 20 + 1);
    QVERIFY(img.save(outDir() + "/mesh_view_proxy_" + scaleTag() + ".png"));
    // Relabelling while the proxy is drawn reaches it at the next interaction.
    std::vector<int> allRed(labels.size(), 0);
    view->setLabels(allRed, palette);
    view->setInteracting(false, true);
    view->setInteracting(true);
    img = view->screenshot();
    QVERIFY(test::countDominant(img, 2) < 50);
    QVERIFY(test::countDominant(img, 0) > 4000);
    // Picking never reads the proxy: it switches back to the full mesh and returns a full-mesh id.
    const int f = view->pickFace(QPointF(view->width() / 2.0, view->height() / 2.0));
    QVERIFY(!view->lodActive());
    QVERIFY(f >= 0 && f < big->numFaces());
    // The end of an interaction returns to the full mesh after a short delay.
    view->setInteracting(true);
    QVERIFY(view->lodActive());
    view->setInteracting(false);
    QVERIFY(view->lodActive());
    QTRY_VERIFY_WITH_TIMEOUT(!view->lodActive(), 2000);
    // Small meshes get no proxy.
    view->setLodFaces(400000, 100000);
    view->setMesh(sphere);
    view->setLabels(halves, palette);
    QCOMPARE(view->lodFaceCount(), 0);
    view->setInteracting(true);
    QVERIFY(!view->lodActive());
    view->setInteracting(false, true);
  }

  // A flat patch in the xz plane is seen edge-on from -z (nothing visible): the view looks down -y
  // instead (core homeAxisView), so the patch fills the view and its faces can be picked.
  void edgeOnPatchIsShownFaceOn() {
    const int n = 8;
    Mesh::Vertices V((n + 1) * (n + 1), 3);
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) V.row(j * (n + 1) + i) << double(i) / n, 0.0, double(j) / n;
    Mesh::Faces F(2 * n * n, 3);
    for (int j = 0, f = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
        F.row(f++) << a, c, b;  // normals +y, towards the camera
        F.row(f++) << a, d, c;
      }
    auto patch = std::make_shared<const Mesh>(Mesh(V, F));
    view->setMesh(patch);
    double dop[3];
    view->renderer()->GetActiveCamera()->GetDirectionOfProjection(dop);
    QVERIFY2(std::abs(dop[1] + 1.0) < 1e-9, qPrintable(QString("%1 %2 %3").arg(dop[0]).arg(dop[1]).arg(dop[2])));
    QCOMPARE(view->homeDirection()[1], -1.0);
    const int f = view->pickFace(QPointF(view->width() / 2.0, view->height() / 2.0));
    QVERIFY2(f >= 0 && f < patch->numFaces(), qPrintable(QString::number(f)));
    // Reset view (R) keeps that direction; a sphere goes back to the file's front (-z).
    view->renderer()->GetActiveCamera()->Azimuth(60);
    view->resetView();
    view->renderer()->GetActiveCamera()->GetDirectionOfProjection(dop);
    QVERIFY(std::abs(dop[1] + 1.0) < 1e-9);
    view->setMesh(sphere);
    view->renderer()->GetActiveCamera()->GetDirectionOfProjection(dop);
    QVERIFY(std::abs(dop[2] + 1.0) < 1e-9);
    view->setLabels(halves, palette);
  }

  // Hidden labels: with the outer sphere's label hidden, the centre pixel shows and picks the inner
  // sphere, the visible and paint-through regions leave the outer faces out, and the faces follow
  // their labels (relabelling a face into the hidden label hides it). Showing all brings them back.
  void hiddenLabelsRevealWhatIsBehind() {
    auto nested = std::make_shared<const Mesh>(test::nestedSpheres(3));
    const int outer = nested->numFaces() / 2;
    std::vector<int> labels(static_cast<std::size_t>(nested->numFaces()), 1);
    std::fill(labels.begin(), labels.begin() + outer, 0);
    view->setMesh(nested);
    view->setLabels(labels, palette);
    const QPointF centre(view->width() / 2.0, view->height() / 2.0);
    const int before = view->pickFace(centre);
    QVERIFY2(before >= 0 && before < outer, qPrintable(QString::number(before)));
    const QImage shownImg = view->screenshot();
    QVERIFY(test::countDominant(shownImg, 0) > 2000);  // red: the outer sphere covers the view
    view->setHiddenLabels({1, 0});
    QCOMPARE(view->hiddenFaceCount(), outer);
    QVERIFY(view->faceHidden(0) && !view->faceHidden(outer));
    const int behind = view->pickFace(centre);
    QVERIFY2(behind >= outer, qPrintable(QString::number(behind)));
    const QImage hiddenImg = view->screenshot();
    QCOMPARE(test::countDominant(hiddenImg, 0), 0);     // no red pixel left
    QVERIFY(test::countDominant(hiddenImg, 2) > 1000);  // the blue inner sphere
    ScreenRegion all;
    all.kind = ScreenRegion::Kind::Rectangle;
    all.corner0 = {0, 0};
    all.corner1 = {double(view->deviceWidth()), double(view->deviceHeight())};
    for (int f : view->visibleFacesInRegion(all)) QVERIFY(f >= outer);
    const auto through = view->facesInRegionThrough(all);
    QCOMPARE(static_cast<int>(through.size()), nested->numFaces() - outer);
    // A face relabelled into the hidden label disappears; one relabelled out of it comes back.
    labels[static_cast<std::size_t>(outer)] = 0;
    labels[0] = 1;
    view->updateFaceLabels({0, outer}, labels, palette);
    QVERIFY(view->faceHidden(outer) && !view->faceHidden(0));
    QCOMPARE(view->hiddenFaceCount(), outer);
    view->setHiddenLabels({});
    QCOMPARE(view->hiddenFaceCount(), 0);
    const int again = view->pickFace(centre);
    QVERIFY(again >= 0 && again < outer);
    QVERIFY(test::countDominant(view->screenshot(), 0) > 2000);
    QVERIFY(hiddenImg.save(outDir() + "/mesh_view_hidden_" + scaleTag() + ".png"));
    view->setMesh(sphere);
    view->setLabels(halves, palette);
  }

  // Boundaries with hidden labels: the line between two hidden labels goes, the lines where a hidden
  // label meets a shown one stay (as if the hidden labels were one).
  void boundariesBetweenHiddenLabelsAreNotDrawn() {
    std::vector<int> three(static_cast<std::size_t>(sphere->numFaces()));
    std::vector<int> merged(three.size());
    for (int f = 0; f < sphere->numFaces(); ++f) {
      const double x = sphere->faceCentroids()(f, 0), y = sphere->faceCentroids()(f, 1);
      three[static_cast<std::size_t>(f)] = x >= 0 ? 1 : (y < 0 ? 0 : 2);
      merged[static_cast<std::size_t>(f)] = x >= 0 ? 1 : 0;
    }
    const std::vector<Rgb> colours{{255, 0, 0}, {0, 0, 255}, {0, 255, 0}};
    view->setLabels(three, colours);
    view->setShowBoundaries(true);
    const int all = view->boundaryEdgeCount();
    QCOMPARE(all, static_cast<int>(labelBoundaryEdges(*sphere, three).size()));
    view->setHiddenLabels({1, 0, 1});
    const int expected = static_cast<int>(labelBoundaryEdges(*sphere, merged).size());
    QVERIFY(expected > 0 && expected < all);
    QCOMPARE(view->boundaryEdgeCount(), expected);
    view->setHiddenLabels({});
    QCOMPARE(view->boundaryEdgeCount(), all);
    view->setShowBoundaries(false);
    QCOMPARE(view->boundaryEdgeCount(), 0);
    view->setLabels(halves, palette);
  }

  void cleanupTestCase() { view.reset(); }
};

PARTSCOPE_GUI_TEST_MAIN(TestMeshView)
#include "test_mesh_view.moc"
