// MainWindow features beyond the tools (under Xvfb): settings remembered between runs (recent
// files, tool parameters, window geometry/state, last folder) in an isolated settings folder;
// Help > Keyboard shortcuts lists every action that has a shortcut; Help > About; label
// vocabulary load (merge, undo, error dialog) and save; a cancelled SDF job restores the view and
// the View menu and leaves the document unchanged; S smooths at the face under the cursor or the
// picked face (its label and the longest-boundary neighbour), else at the current label; Tools >
// Compare with labels shows two labelings side by side with their differences and agreement.
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QMessageBox>
#include <QProcess>
#include <QDialogButtonBox>
#include <QLineEdit>
#include <QPushButton>
#include <chrono>
#include <fstream>
#include <QShortcut>
#include <QSpinBox>
#include <QTextBrowser>
#include <QToolButton>
#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <vtkVersion.h>
#include <QTemporaryDir>
#include <QtTest>

#include "eval/label_comparison.h"
#include "eval/segmentation_metrics.h"
#include "geometry/shape_diameter.h"
#include "geometry/view_direction.h"
#include "gui_test_support.h"
#include "label_test_support.h"
#include "mesh/point_labels.h"
#include "mesh/vertex_labels.h"
#include "consensus_dialog.h"
#include "dataset_model.h"
#include "job_runner.h"
#include "label_document.h"
#include "main_window.h"
#include "small_pieces_dialog.h"
#include "label_palette.h"
#include "mesh/boundary_smoothing.h"
#include "methods/coseg/shape_segments.h"
#include "mesh/label_vocabulary.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "methods/partial/bilateral.h"
#include "methods/supervised/correspond.h"
#include "methods/supervised/supervised.h"
#include "methods/supervised/train_folders.h"
#include "util/atomic_file.h"
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>
#include "test_support.h"
#include "mesh_view.h"
#include "tool_controller.h"

using namespace partscope;
using app::MainWindow;

namespace {
// eq. 4.12 by label name: area of the faces whose label in `got` has the name of their truth label.
double accuracyByName(const Mesh& mesh, const Labeling& truth, const Labeling& got) {
  double good = 0, total = 0;
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const int t = truth.faceLabels[static_cast<std::size_t>(f)];
    if (t < 0) continue;
    const int a = got.faceLabels[static_cast<std::size_t>(f)];
    total += mesh.faceAreas()[f];
    if (a >= 0 && got.names[static_cast<std::size_t>(a)] == truth.names[static_cast<std::size_t>(t)])
      good += mesh.faceAreas()[f];
  }
  return total > 0 ? good / total : 0.0;
}

// Shows a window (at `size`, unless it is invalid: the size it has) and waits until it is on screen, as every test
// here needs before the GL view can pick or render.
[[nodiscard]] bool showExposed(QWidget& w, QSize size = {800, 600}) {
  if (size.isValid()) w.resize(size);
  w.show();
  return QTest::qWaitForWindowExposed(&w, 20000);
}

// Waits for the next modal QMessageBox (shown by code running after this call), records its
// text and closes it.
void closeNextMessageBox(QString* text) {
  auto* timer = new QTimer;
  timer->setInterval(20);
  QObject::connect(timer, &QTimer::timeout, [timer, text] {
    if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
      *text = box->text();
      timer->stop();
      timer->deleteLater();
      box->close();
    }
  });
  timer->start();
}
}  // namespace

class TestMainWindow : public QObject {
  Q_OBJECT
  QTemporaryDir m_settings;  // the only place these tests' settings go
  QTemporaryDir m_data;

  // The faces with a centroid above 0 along axis take label positive, the others negative.
  static void paintHalves(app::LabelDocument* doc, int axis, int positive, int negative) {
    const Mesh& mesh = *doc->mesh();
    std::vector<int> above, below;
    for (int f = 0; f < mesh.numFaces(); ++f) (mesh.faceCentroids()(f, axis) > 0.0 ? above : below).push_back(f);
    doc->paintFaces(above, positive);
    doc->paintFaces(below, negative);
  }

  QString writeBall(const QString& name, int level = 2) {
    const QString path = m_data.path() + "/" + name;
    writeMesh(path.toStdString(), test::icosphere(level));
    return path;
  }

 private slots:
  void initTestCase() {
    QVERIFY(m_settings.isValid());
    // Never the user's config: QSettings files and QStandardPaths both point into a temp folder.
    test::isolateSettings(m_settings.path());
    qputenv("PARTSCOPE_NO_DIALOGS", "1");
    QVERIFY(MainWindow::openSettings()->fileName().startsWith(m_settings.path()));
  }

  void init() { MainWindow::openSettings()->clear(); }

  // Tool parameters, window geometry, dock layout, recent files and the last folder survive
  // destroying the window and creating a new one.
  void settingsRestoredInNewWindow() {
    const QString mesh = writeBall("ball.off");
    {
      MainWindow w;
      QVERIFY(showExposed(w, {910, 655}));
      w.findChild<QSpinBox*>("brushRadius")->setValue(37);
      w.findChild<QDoubleSpinBox*>("fillAngle")->setValue(47.5);
      w.findChild<QCheckBox*>("paintThrough")->setChecked(true);
      w.findChild<QComboBox*>("brushMode")->setCurrentIndex(1);
      w.findChild<QDoubleSpinBox*>("geodesicRadius")->setValue(7.5);
      QCOMPARE(w.tools()->brushMode(), app::ToolController::BrushMode::Geodesic);
      QCOMPARE(w.tools()->brushRadius(), 37.0);
      w.findChild<QDockWidget*>("dataset")->hide();
      w.openMeshNow(mesh);
      QCOMPARE(w.recentFiles().value(0), mesh);
    }
    MainWindow w;
    QCOMPARE(w.tools()->brushRadius(), 37.0);
    QCOMPARE(w.tools()->fillAngleDegrees(), 47.5);
    QVERIFY(w.tools()->paintThrough());
    QCOMPARE(w.tools()->brushMode(), app::ToolController::BrushMode::Geodesic);
    QCOMPARE(w.tools()->geodesicRadiusPercent(), 7.5);
    QCOMPARE(w.findChild<QSpinBox*>("brushRadius")->value(), 37);
    QCOMPARE(w.size(), QSize(910, 655));
    QVERIFY(showExposed(w, QSize()));
    QVERIFY(!w.findChild<QDockWidget*>("dataset")->isVisible());
    QVERIFY(w.findChild<QDockWidget*>("labels")->isVisible());
    QCOMPARE(w.recentFiles(), QStringList{mesh});
    QCOMPARE(w.lastDirectory(), QFileInfo(mesh).absolutePath());
    // The menu lists it.
    auto* menu = w.findChild<QMenu*>("recentMenu");
    QVERIFY(menu);
    QVERIFY(menu->actions().first()->text().contains(QDir::toNativeSeparators(mesh)));
    QCOMPARE(menu->actions().first()->data().toString(), mesh);
  }

  // Defaults when nothing is stored.
  void defaultsWithoutSettings() {
    MainWindow w;
    QCOMPARE(w.tools()->brushRadius(), 12.0);
    QCOMPARE(w.tools()->fillAngleDegrees(), 30.0);
    QVERIFY(!w.tools()->paintThrough());
    QCOMPARE(w.tools()->brushMode(), app::ToolController::BrushMode::ScreenPixels);
    QVERIFY(w.recentFiles().isEmpty());
  }

  void recentFilesOrderDedupCap() {
    QStringList list;
    for (int i = 0; i < 12; ++i) list = MainWindow::withRecentFile(list, m_data.path() + QString("/m%1.off").arg(i));
    QCOMPARE(list.size(), MainWindow::kMaxRecentFiles);
    QCOMPARE(list.first(), m_data.path() + "/m11.off");  // most recent first
    QCOMPARE(list.last(), m_data.path() + "/m2.off");    // the two oldest fell off
    // Re-opening moves an entry to the front without duplicating it, also under another spelling.
    list = MainWindow::withRecentFile(list, m_data.path() + "/sub/../m5.off");
    QCOMPARE(list.size(), MainWindow::kMaxRecentFiles);
    QCOMPARE(list.first(), m_data.path() + "/m5.off");
    QCOMPARE(list.count(m_data.path() + "/m5.off"), 1);
    QCOMPARE(list.at(1), m_data.path() + "/m11.off");

    // Through the window: opened meshes and folders land in the menu in order.
    MainWindow w;
    const QString a = writeBall("a.off", 1), b = writeBall("b.off", 1);
    w.openMeshNow(a);
    w.openMeshNow(b);
    w.openMeshNow(a);
    QCOMPARE(w.recentFiles(), (QStringList{a, b}));
    auto* menu = w.findChild<QMenu*>("recentMenu");
    QCOMPARE(menu->actions().at(0)->data().toString(), a);
    QCOMPARE(menu->actions().at(1)->data().toString(), b);
    w.clearRecentFiles();
    QVERIFY(w.recentFiles().isEmpty());
    QVERIFY(!menu->actions().first()->isEnabled());  // "(no recent files)"
  }

  // The shortcuts dialog is generated from the window's actions: every QAction with a shortcut
  // appears with its key and its text, also one added after the window was built.
  void shortcutsDialogListsEveryAction() {
    MainWindow w;
    QVERIFY(showExposed(w, QSize()));
    // Window-wide keys are actions too; a QShortcut would escape the dialog.
    QVERIFY(w.findChildren<QShortcut*>().isEmpty());
    auto* late = new QAction("Late test action", &w);
    late->setShortcut(QKeySequence("Ctrl+Alt+J"));
    w.addAction(late);
    QAction* helpAction = nullptr;
    for (QAction* a : w.findChildren<QAction*>())
      if (a->text().contains("Keyboard shortcuts")) helpAction = a;
    QVERIFY(helpAction);
    helpAction->trigger();
    auto* dialog = w.findChild<QDialog*>("shortcutsDialog");
    QVERIFY(dialog);
    QVERIFY(dialog->isVisible());
    const QString text = dialog->findChild<QTextBrowser*>("shortcutsText")->toPlainText();
    const QString html = w.shortcutsHtml();
    int withShortcut = 0;
    for (QAction* a : w.findChildren<QAction*>()) {
      if (a->shortcut().isEmpty()) continue;
      ++withShortcut;
      QString name = a->text();
      name.remove('&');
      if (name.endsWith("...")) name.chop(3);
      const QString key = a->shortcut().toString(QKeySequence::NativeText);
      QVERIFY2(text.contains(name), qPrintable("missing action " + name));
      QVERIFY2(text.contains(key), qPrintable("missing key " + key + " of " + name));
      // Key and text in one table row.
      bool sameRow = false;
      for (const QString& row : html.split("<tr>"))
        if (row.contains("<tt>" + key.toHtmlEscaped()) && row.contains("<td>" + name.toHtmlEscaped() + "</td>"))
          sameRow = true;
      QVERIFY2(sameRow, qPrintable(name + " and " + key + " are not in one row"));
    }
    QVERIFY(withShortcut >= 30);  // tools, views, files, labels 1-9, brush size, help
    QVERIFY(text.contains("Choose label 9"));
    QVERIFY(text.contains("Late test action"));
    QVERIFY(text.contains("wheel"));  // mouse bindings
    const QString shots = QString(PARTSCOPE_BIN_DIR) + "/../test-screenshots";
    QDir().mkpath(shots);
    QVERIFY(dialog->grab().save(shots + "/shortcuts_dialog.png"));
    dialog->close();
  }

  // Loading merges by name: existing ids keep their faces, colours follow the file, new names are
  // appended; one undo step; the palette shows the result. Saving writes the palette.
  void vocabularyLoadMergesAndUndoes() {
    MainWindow w;
    QVERIFY(showExposed(w, QSize()));
    w.openMeshNow(writeBall("vocab.off", 2));
    app::LabelDocument* doc = w.document();
    doc->addLabel("body", Rgb{10, 10, 10});
    doc->addLabel("tail", Rgb{20, 20, 20});
    std::vector<int> half, rest;
    for (int f = 0; f < doc->mesh()->numFaces(); ++f) (f % 3 == 0 ? half : rest).push_back(f);
    doc->paintFaces(half, 0);
    doc->paintFaces(rest, 1);
    const std::vector<int> faces = doc->faceLabels();
    const int steps = doc->undoStack()->count();
    const QString vocab = m_data.path() + "/birds.vocabulary.json";
    LabelVocabulary v;
    v.labels = {{"head", {200, 0, 0}}, {"tail", {0, 200, 0}}, {"wing", {0, 0, 200}}};
    writeLabelVocabulary(vocab.toStdString(), v);
    QVERIFY(w.loadVocabulary(vocab));
    const Labeling& l = doc->labeling();
    QCOMPARE(l.names, (std::vector<std::string>{"body", "tail", "head", "wing"}));
    QVERIFY((l.colours[0] == Rgb{10, 10, 10}));
    QVERIFY((l.colours[1] == Rgb{0, 200, 0}));
    QVERIFY((l.colours[3] == Rgb{0, 0, 200}));
    QCOMPARE(doc->faceLabels(), faces);
    QCOMPARE(doc->undoStack()->count(), steps + 1);
    QCOMPARE(w.palette()->findChild<QListWidget*>()->count(), 4);
    QVERIFY(w.palette()->findChild<QListWidget*>()->item(3)->text().contains("wing"));
    doc->undoStack()->undo();
    QCOMPARE(doc->labeling().names, (std::vector<std::string>{"body", "tail"}));
    QVERIFY((doc->labeling().colours[1] == Rgb{20, 20, 20}));
    QCOMPARE(doc->faceLabels(), faces);
    doc->undoStack()->redo();

    // Save: the palette as it is now, read back by core.
    const QString out = m_data.path() + "/saved.vocabulary.json";
    QVERIFY(w.saveVocabulary(out));
    const LabelVocabulary back = readLabelVocabulary(out.toStdString());
    QCOMPARE(back.labels.size(), std::size_t(4));
    QCOMPARE(back.labels[2].name, std::string("head"));
    QVERIFY((back.labels[2].colour == Rgb{200, 0, 0}));
  }

  // "Apply the vocabulary to every opened shape": each shape opened afterwards gets the
  // vocabulary's names (one undo step, faces untouched), also in the next run of the program.
  void vocabularyForEveryShape() {
    const QString vocab = m_data.path() + "/dataset.vocabulary.json";
    LabelVocabulary v;
    v.labels = {{"lens", {200, 0, 0}}, {"frame", {0, 200, 0}}};
    writeLabelVocabulary(vocab.toStdString(), v);
    const QString a = writeBall("va.off", 1), b = writeBall("vb.off", 1), c = writeBall("vc.off", 1);
    {
      MainWindow w;
      auto* every = w.findChild<QAction*>("vocabularyEveryShape");
      QVERIFY(every);
      QVERIFY(!every->isEnabled());
      QVERIFY(w.loadVocabulary(vocab));  // no mesh yet: kept for the shapes opened next
      QVERIFY(every->isEnabled());
      QVERIFY(every->isChecked());
      w.openMeshNow(a);
      QCOMPARE(w.document()->labeling().names, (std::vector<std::string>{"lens", "frame"}));
      QVERIFY((w.document()->labeling().colours[1] == Rgb{0, 200, 0}));
      QCOMPARE(w.document()->faceLabels(),
               std::vector<int>(static_cast<std::size_t>(w.document()->mesh()->numFaces()), kUnlabelled));
      QCOMPARE(w.document()->undoStack()->count(), 1);
      w.document()->undoStack()->undo();
      QVERIFY(w.document()->labeling().names.empty());
      every->setChecked(false);
      w.openMeshNow(b);
      QVERIFY(w.document()->labeling().names.empty());  // off: shapes open as they are
      every->setChecked(true);
    }
    MainWindow w;  // the next run
    QVERIFY(w.findChild<QAction*>("vocabularyEveryShape")->isChecked());
    w.openMeshNow(c);
    QCOMPARE(w.document()->labeling().names, (std::vector<std::string>{"lens", "frame"}));
  }

  // A malformed or foreign file: a dialog naming the file and the problem; nothing changes.
  void vocabularyBadFileShowsErrorAndChangesNothing() {
    MainWindow w;
    QVERIFY(showExposed(w, QSize()));
    w.openMeshNow(writeBall("bad.off", 1));
    w.document()->addLabel("body");
    w.document()->paintFaces({0, 1, 2}, 0);
    const Labeling before = w.document()->labeling();
    const int steps = w.document()->undoStack()->count();
    // (Plain string literals: moc 6.4 mis-parses raw strings here and generates nothing.)
    const std::pair<QString, QString> cases[] = {
        {"labels.json", "{\"format\":\"partscope-labels\",\"version\":1,\"labels\":[],\"face_labels\":[]}"},
        {"broken.json",
         "{\"format\":\"partscope-vocabulary\",\"version\":1,\"labels\":[{\"name\":\"a\",\"color\":\"#12\"}]}"},
        {"truncated.json", "{\"format\":\"partscope-vocabulary\",\"vers"}};
    const QString problems[] = {"is a PartScope label file", "is not #rrggbb", "invalid JSON"};
    for (int i = 0; i < 3; ++i) {
      const QString path = m_data.path() + "/" + cases[i].first;
      std::ofstream(path.toStdString()) << cases[i].second.toStdString();
      QString message;
      closeNextMessageBox(&message);
      QVERIFY(!w.loadVocabulary(path));
      QVERIFY2(message.contains(QDir::toNativeSeparators(path)), qPrintable(message));
      QVERIFY2(message.contains(problems[i]), qPrintable(message));
      QCOMPARE(w.document()->labeling().names, before.names);
      QCOMPARE(w.document()->labeling().faceLabels, before.faceLabels);
      QCOMPARE(w.document()->undoStack()->count(), steps);
    }
    QString message;
    closeNextMessageBox(&message);
    QVERIFY(!w.loadVocabulary(m_data.path() + "/does-not-exist.json"));
    QVERIFY(message.contains("does-not-exist.json"));
  }

  QAction* actionNamed(MainWindow& w, const QString& part) {
    for (QAction* a : w.findChildren<QAction*>())
      if (a->text().contains(part)) return a;
    return nullptr;
  }

  // Cancel in the status bar while the SDF is computed: SDF is unticked, the previous view (label
  // colours, or face areas) is back on screen and in the menu, the labels are untouched.
  // View > Colour by bilateral map: two faces picked with the Pick tool give the region of the
  // bilateral map between them (the same faces core returns), coloured by bin; equal or missing
  // picks are refused with a message; T switches it off; a new mesh drops it.
  void bilateralMapOfTwoPicks() {
    const std::filesystem::path path = test::examples() / "octopus" / "124.off";
    if (!std::filesystem::exists(path)) QSKIP("examples/octopus not found");
    MainWindow w;
    QVERIFY(showExposed(w));
    w.openMeshNow(QString::fromStdString(path.string()));
    QAction* bilateral = actionNamed(w, "&bilateral map");
    QAction* labelColours = actionNamed(w, "&Label colours");
    QVERIFY(bilateral && labelColours);
    QLabel* status = w.findChild<QLabel*>("statusText");
    // Nothing picked yet: refused, unticked.
    bilateral->trigger();
    QVERIFY(!bilateral->isChecked());
    QVERIFY2(status->text().contains("pick two"), qPrintable(status->text()));
    // Two clicks with the Pick tool on different faces, then the menu action.
    w.tools()->setTool(app::ToolController::Tool::Pick);
    const QPoint c1(w.view()->width() / 2, w.view()->height() / 2);
    QPoint c2 = c1;
    int f1 = w.view()->pickFace(c1), f2 = -1;
    QVERIFY(f1 >= 0);
    for (int dx = 20; dx < w.view()->width() / 2 && f2 < 0; dx += 10) {
      c2 = c1 + QPoint(dx, 0);
      const int f = w.view()->pickFace(c2);
      if (f >= 0 && f != f1) f2 = f;
    }
    QVERIFY(f2 >= 0);
    QTest::mouseClick(w.view(), Qt::LeftButton, {}, c1);
    QTest::mouseClick(w.view(), Qt::LeftButton, {}, c2);
    w.tools()->setTool(app::ToolController::Tool::Camera);
    bilateral->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 20000);
    QVERIFY(bilateral->isChecked());
    QCOMPARE(w.view()->colourMode(), widgets::MeshView::ColourMode::Scalar);
    const FeatureSet fs = featureSetFromFaces(*w.document()->mesh(), {f1, f2});
    std::vector<int> region;
    bilateralMap(*w.document()->mesh(), fs, 0, 1, {}, &region);
    QVERIFY(!region.empty());
    QVERIFY2(status->text().contains(QString("bilateral map face %1 -> %2").arg(f1).arg(f2)) &&
                 status->text().contains(QString("region %1 faces").arg(region.size())),
             qPrintable(status->text()));
    // Programmatic: the same faces reversed give the other direction's region.
    QVERIFY(w.showBilateralMap(f2, f1));
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 20000);
    QVERIFY2(status->text().contains(QString("face %1 -> %2").arg(f2).arg(f1)), qPrintable(status->text()));
    QVERIFY(!w.showBilateralMap(f1, f1));
    QVERIFY(!bilateral->isChecked());
    QVERIFY(w.showBilateralMap(f1, f2));
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 20000);
    labelColours->trigger();  // T: back to shading, the menu unticked
    QVERIFY(!bilateral->isChecked());
    QVERIFY(w.showBilateralMap(f1, f2));
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 20000);
    w.openMeshNow(QString::fromStdString(path.string()));
    QVERIFY(!bilateral->isChecked());
    QVERIFY(w.view()->colourMode() != widgets::MeshView::ColourMode::Scalar);
  }

  // Tools > Match with another shape: the window shows both shapes, and each matched pair of
  // feature points has one colour on both sides; an unreadable file gives an error naming it.
  void matchWithAnotherShape() {
    const std::filesystem::path a = test::examples() / "octopus" / "124.off",
                                b = test::examples() / "octopus" / "125.off";
    if (!std::filesystem::exists(a) || !std::filesystem::exists(b)) QSKIP("examples/octopus not found");
    MainWindow w;
    QVERIFY(showExposed(w));
    QVERIFY(!w.matchWithShape(QString::fromStdString(b.string())));  // no mesh open
    w.openMeshNow(QString::fromStdString(a.string()));
    QVERIFY(w.matchWithShape(QString::fromStdString(b.string())));
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 60000);
    auto* dialog = w.findChild<QDialog*>("correspondenceDialog");
    QVERIFY(dialog && dialog->isVisible());
    auto* va = dialog->findChild<widgets::MeshView*>("matchViewA");
    auto* vb = dialog->findChild<widgets::MeshView*>("matchViewB");
    QVERIFY(va && vb);
    QCOMPARE(va->mesh(), w.document()->mesh());
    const Mesh other = readMesh(b);
    QCOMPARE(vb->mesh()->numFaces(), other.numFaces());
    // The window says what core computes for the same pair.
    const PartialMatchResult r = matchPartial(*w.document()->mesh(), other);
    QVERIFY(!r.matches.empty());
    const QString summary = dialog->findChild<QLabel*>("matchSummary")->text();
    QVERIFY2(summary.startsWith(QString("%1 matches kept of 50").arg(r.matches.size())), qPrintable(summary));
    // Each side's patches: the k-th matched point of A carries colour k, and so does its point on B.
    std::vector<int> fb;
    for (const PointMatch& m : r.matches) fb.push_back(m.featureB);
    // Matching is not one-to-one (two points of A may vote for one point of B): the colour of a
    // pair is that of the first match of its point on B, on both sides.
    const std::vector<int> pb = featurePatches(other, r.featuresB, fb, 0.04);
    for (std::size_t k = 0; k < r.matches.size(); ++k) {
      const int kb = pb[static_cast<std::size_t>(r.matches[k].faceB)];
      QVERIFY(kb >= 0 && kb <= static_cast<int>(k));
      QCOMPARE(r.matches[static_cast<std::size_t>(kb)].featureB, r.matches[k].featureB);
      QCOMPARE(va->faceLabelAt(r.matches[k].faceA), kb);
      QCOMPARE(vb->faceLabelAt(r.matches[k].faceB), kb);
    }
    // A second match replaces the window; a missing file gives an error dialog naming it.
    QString message;
    closeNextMessageBox(&message);
    QVERIFY(w.matchWithShape(m_data.path() + "/missing.off"));
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy() && !message.isEmpty(), 20000);
    QVERIFY2(message.contains("missing.off"), qPrintable(message));
    QCOMPARE(w.findChildren<QDialog*>("correspondenceDialog").size(), 1);
  }

  // Tools > Compare with labels: the octopus's ground truth (opened with the mesh) against a copy
  // with cluster names, swapped ids and every 11th face of the first 2000 moved to the other part.
  void compareWithLabelsShowsTheDifferences() {
    const std::filesystem::path meshPath = test::examples() / "octopus" / "125.off";
    if (!std::filesystem::exists(meshPath)) QSKIP("examples/octopus not found");
    MainWindow w;
    QVERIFY(showExposed(w));
    QVERIFY(!w.compareWithLabels(m_data.path() + "/none.json"));  // no mesh open
    w.openMeshNow(QString::fromStdString(meshPath.string()));
    const Mesh& mesh = *w.document()->mesh();
    const Labeling truth = w.document()->labeling();
    QCOMPARE(truth.numLabels(), 2);
    const test::RelabelledCopy copy =
        test::swappedCopyWithMovedFaces(mesh, truth, [](int f, std::size_t) { return f < 2000 && f % 11 == 0; });
    const Labeling& other = copy.labels;
    const double moved = copy.movedArea, labelled = copy.labelledArea;
    const std::set<int> changed(copy.moved.begin(), copy.moved.end());
    const QString otherPath = m_data.path() + "/125_other.json";
    writeLabels(otherPath.toStdString(), mesh, other);
    const std::vector<int> before = w.document()->faceLabels();
    const int steps = w.document()->undoStack()->count();

    QVERIFY(w.compareWithLabels(otherPath));
    auto* dialog = w.findChild<QDialog*>("compareDialog");
    QVERIFY(dialog && dialog->isVisible());
    auto* va = dialog->findChild<widgets::MeshView*>("compareViewA");
    auto* vb = dialog->findChild<widgets::MeshView*>("compareViewB");
    QVERIFY(va && vb);
    QCOMPARE(va->mesh(), w.document()->mesh());
    const QString summary = dialog->findChild<QLabel*>("compareSummary")->text();
    const QString expected = QString("Agreement %1%").arg(100.0 * (1.0 - moved / labelled), 0, 'f', 1);
    QVERIFY2(summary.startsWith(expected) && summary.contains("best one-to-one matching"), qPrintable(summary));
    QVERIFY2(summary.contains(QString("%1 of %2 faces differ").arg(changed.size()).arg(mesh.numFaces())),
             qPrintable(summary));
    // The mean IoU and the benchmark's measures, as the core gives them.
    const LabelComparisonResult cmp = compareLabelings(mesh, truth, other);
    const SegmentationMetrics seg = compareSegmentations(mesh, truth.faceLabels, other.faceLabels);
    QVERIFY(seg.randIndexError > 0.0);
    QVERIFY2(summary.contains(QString("mean IoU %1.").arg(cmp.meanIou, 0, 'f', 2)), qPrintable(summary));
    QVERIFY2(summary.contains(QString("Rand index error %1,").arg(seg.randIndexError, 0, 'f', 3)) &&
                 summary.contains(QString("cut discrepancy %1,").arg(seg.cutDiscrepancy, 0, 'f', 3)),
             qPrintable(summary));
    // Each side shows its own labels; then the differences: exactly the moved faces are red (1).
    QCOMPARE(va->faceLabelAt(5), truth.faceLabels[5]);
    QCOMPARE(vb->faceLabelAt(5), other.faceLabels[5]);
    dialog->findChild<QCheckBox*>("compareDifferences")->setChecked(true);
    for (int f = 0; f < mesh.numFaces(); ++f) {
      const int expectedDiff = changed.count(f) ? 1 : 0;
      QCOMPARE(va->faceLabelAt(f), expectedDiff);
      QCOMPARE(vb->faceLabelAt(f), expectedDiff);
    }
    // Drawn: red faces on the reference's side (the screenshot goes to build/test-screenshots).
    const QImage shot = vb->screenshot();
    QVERIFY(test::countDominant(shot, 0, 100, 90) > 0);
    const QString shots = QString(PARTSCOPE_BIN_DIR) + "/../test-screenshots";
    QDir().mkpath(shots);
    QVERIFY(dialog->grab().save(shots + "/compare_dialog_differences.png"));
    dialog->findChild<QCheckBox*>("compareDifferences")->setChecked(false);
    QCOMPARE(vb->faceLabelAt(0), other.faceLabels[0]);
    QVERIFY(dialog->grab().save(shots + "/compare_dialog.png"));
    // The cameras are linked: turning one view turns the other.
    QTest::qWait(50);
    va->renderer()->GetActiveCamera()->Azimuth(40.0);
    va->renderer()->GetActiveCamera()->Elevation(15.0);
    const Eigen::Vector3d pa(va->renderer()->GetActiveCamera()->GetPosition()),
        pb(vb->renderer()->GetActiveCamera()->GetPosition());
    QVERIFY2((pa - pb).norm() < 1e-9 * std::max(1.0, pa.norm()),
             qPrintable(QString("%1 vs %2").arg(pa.norm()).arg((pa - pb).norm())));
    QCOMPARE(vb->renderer()->GetActiveCamera()->GetViewUp()[1], va->renderer()->GetActiveCamera()->GetViewUp()[1]);
    // The document is untouched.
    QCOMPARE(w.document()->faceLabels(), before);
    QCOMPARE(w.document()->undoStack()->count(), steps);
    // Labels of another mesh: an error naming the file, the open window stays, nothing changes.
    QString message;
    closeNextMessageBox(&message);
    const QString wrong = QString::fromStdString((test::examples() / "glasses" / "52_labels.txt").string());
    QVERIFY(!w.compareWithLabels(wrong));
    QTRY_VERIFY_WITH_TIMEOUT(!message.isEmpty(), 10000);
    QVERIFY2(message.contains("52_labels.txt"), qPrintable(message));
    QCOMPARE(w.findChildren<QDialog*>("compareDialog").size(), 1);
    QCOMPARE(w.document()->faceLabels(), before);
  }

  // Edit > Label like the labelled shapes (Ctrl+L): in a folder with one labelled octopus, the
  // other octopus is labelled by a model trained on the first, as one undoable step; a second run
  // reuses the model; a folder without labelled shapes gives an error and changes nothing.
  void labelLikeFolderCarriesLabelsToTheNextShape() {
    const std::filesystem::path src = test::examples() / "octopus";
    if (!std::filesystem::exists(src / "124.off")) QSKIP("examples/octopus not found");
    const std::filesystem::path dir = std::filesystem::path(m_data.path().toStdString()) / "like";
    std::filesystem::create_directories(dir);
    for (const char* f : {"124.off", "124_labels.txt", "125.off"}) std::filesystem::copy_file(src / f, dir / f);
    const QByteArray cacheBefore = qgetenv("XDG_CACHE_HOME");  // descriptors go to a fresh cache here
    qputenv("XDG_CACHE_HOME", (m_data.path() + "/cache").toUtf8());
    auto restoreCache = qScopeGuard([cacheBefore] {
      if (cacheBefore.isEmpty())
        qunsetenv("XDG_CACHE_HOME");
      else
        qputenv("XDG_CACHE_HOME", cacheBefore);
    });
    MainWindow w;
    QVERIFY(showExposed(w));
    QVERIFY(!w.labelLikeFolder());  // no mesh
    w.openMeshNow(QString::fromStdString((dir / "125.off").string()));
    QCOMPARE(w.document()->labeling().numLabels(), 0);
    const int steps = w.document()->undoStack()->count();
    QVERIFY(w.labelLikeFolder());
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 180000);
    QVERIFY(!w.lastLikeModelReused());
    const Mesh& mesh = *w.document()->mesh();
    const Labeling truth = readLabels(src / "125_labels.txt", mesh);
    const double acc = accuracyByName(mesh, truth, w.document()->labeling());
    // 92.7% when written; one label everywhere would score at most 58.5% (the body's area).
    QVERIFY2(acc > 0.8, qPrintable(QString::number(acc)));
    QCOMPARE(w.document()->undoStack()->count(), steps + 1);
    const std::vector<int> labelled = w.document()->faceLabels();
    w.document()->undoStack()->undo();
    for (int l : w.document()->faceLabels()) QCOMPARE(l, kUnlabelled);
    // Again: the kept model, the same labels.
    QVERIFY(w.labelLikeFolder());
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 180000);
    QVERIFY(w.lastLikeModelReused());
    QCOMPARE(w.document()->faceLabels(), labelled);
    // The open shape's own label file is never training data: adding it keeps the model; changing
    // the other shape's file retrains, on that one shape only.
    std::filesystem::copy_file(src / "125_labels.txt", dir / "125_labels.txt");
    QVERIFY(w.labelLikeFolder());
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 180000);
    QVERIFY(w.lastLikeModelReused());
    std::filesystem::remove(dir / "124_labels.txt");
    std::filesystem::copy_file(src / "124_labels.txt", dir / "124_labels.txt");
    std::filesystem::last_write_time(dir / "124_labels.txt",
                                     std::filesystem::last_write_time(dir / "124.off") + std::chrono::hours(1));
    QVERIFY(w.labelLikeFolder());
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 180000);
    QVERIFY(!w.lastLikeModelReused());
    const QString status = w.findChild<QLabel*>("statusText")->text();
    QVERIFY2(status.contains("like the 1 labelled shape(s)"), qPrintable(status));
    QCOMPARE(w.document()->faceLabels(), labelled);  // the same training data, the same seed
    // A folder with no labelled shape: an error dialog, the labels stay.
    std::filesystem::remove(dir / "124_labels.txt");
    std::filesystem::remove(dir / "125_labels.txt");
    QString message;
    closeNextMessageBox(&message);
    QVERIFY(w.labelLikeFolder());
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy() && !message.isEmpty(), 60000);
    QVERIFY2(message.contains("no labelled shape"), qPrintable(message));
    QCOMPARE(w.document()->faceLabels(), labelled);
  }

  // Tools > Part correspondence: two example glasses put in correspondence by a model trained on
  // two others; the window shows what core's correspondShapes computes, "Use these labels" is one
  // undoable step; a model trained on one shape runs knowledge only; a bad model file is named.
  void partCorrespondenceShowsBothShapes() {
    namespace fs = std::filesystem;
    const fs::path src = test::examples() / "glasses";
    if (!fs::exists(src / "46.off")) QSKIP("examples/glasses not found");
    const fs::path train = fs::path(m_data.path().toStdString()) / "corr_train";
    fs::create_directories(train);
    for (const char* f : {"46.off", "46_labels.txt", "47.off", "47_labels.txt"}) fs::copy_file(src / f, train / f);
    FolderTrainingOptions fo;
    fo.train.descriptors.cacheDir = fs::path(m_data.path().toStdString()) / "corr_cache";
    const SupervisedModel model = trainFromFolders({train}, fo).trained.model;
    QVERIFY(!model.pairClassifier.stumps.empty());
    const QString modelPath = m_data.path() + "/corr.model";
    writeSupervisedModel(modelPath.toStdString(), model);

    MainWindow w;
    QVERIFY(showExposed(w));
    const QString other = QString::fromStdString((src / "53.off").string());
    QVERIFY(!w.partCorrespondence(modelPath, other));  // no mesh
    w.openMeshNow(QString::fromStdString((src / "52.off").string()));
    const Labeling truth = w.document()->labeling();  // 52_labels.txt, found by name
    const int steps = w.document()->undoStack()->count();
    QVERIFY(w.partCorrespondence(modelPath, other));
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 180000);
    auto* dialog = w.findChild<QDialog*>("partCorrespondenceDialog");
    QVERIFY(dialog && dialog->isVisible());
    auto* va = dialog->findChild<widgets::MeshView*>("partViewA");
    auto* vb = dialog->findChild<widgets::MeshView*>("partViewB");
    QVERIFY(va && vb);
    const Mesh meshB = readMesh(src / "53.off");
    CorrespondOptions co;
    co.descriptorCache = fo.train.descriptors.cacheDir;
    const CorrespondenceResult expected = correspondShapes(model, *w.document()->mesh(), meshB, co);
    for (int f = 0; f < w.document()->mesh()->numFaces(); ++f) QCOMPARE(va->faceLabelAt(f), expected.joint.labelsA[f]);
    for (int f = 0; f < meshB.numFaces(); ++f) QCOMPARE(vb->faceLabelAt(f), expected.joint.labelsB[f]);
    int matched = 0;
    for (const CorrespondedPart& p : expected.parts) matched += p.matched();
    const QString summary = dialog->findChild<QLabel*>("partSummary")->text();
    QVERIFY2(summary.startsWith(QString("%1 of %2 parts matched").arg(matched).arg(expected.parts.size())) &&
                 summary.contains("inter-mesh arcs"),
             qPrintable(summary));
    QCOMPARE(w.document()->undoStack()->count(), steps);  // nothing applied yet
    // Apply: the open shape takes its side of the joint labeling, by label name, in one step.
    dialog->findChild<QPushButton*>("partApply")->click();
    QCOMPARE(w.document()->undoStack()->count(), steps + 1);
    const double acc = accuracyByName(*w.document()->mesh(), truth, w.document()->labeling());
    qInfo("part correspondence: glasses 52 labelled at %.1f%% (model of 46 and 47)", 100.0 * acc);
    QVERIFY2(acc > 0.7, qPrintable(QString::number(acc)));
    const QString shots = QString(PARTSCOPE_BIN_DIR) + "/../test-screenshots";
    QDir().mkpath(shots);
    QVERIFY(dialog->grab().save(shots + "/part_correspondence_dialog.png"));
    w.document()->undoStack()->undo();
    QCOMPARE(w.document()->labeling().faceLabels, truth.faceLabels);
    // One training shape: no pair classifier, so knowledge only, and the summary says so.
    fs::remove(train / "47_labels.txt");
    const QString oneShape = m_data.path() + "/corr1.model";
    writeSupervisedModel(oneShape.toStdString(), trainFromFolders({train}, fo).trained.model);
    QVERIFY(w.partCorrespondence(oneShape, other));
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 180000);
    dialog = w.findChild<QDialog*>("partCorrespondenceDialog");
    QVERIFY(dialog->findChild<QLabel*>("partSummary")->text().contains("knowledge only"));
    QCOMPARE(w.findChildren<QDialog*>("partCorrespondenceDialog").size(), 1);
    // A file that is not a model: an error dialog naming it.
    QString message;
    closeNextMessageBox(&message);
    QVERIFY(w.partCorrespondence(QString::fromStdString((src / "52_labels.txt").string()), other));
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy() && !message.isEmpty(), 60000);
    QVERIFY2(message.contains("52_labels.txt"), qPrintable(message));
  }

  void cancelledShapeDiameterRestoresView() {
    MainWindow w;
    QVERIFY(showExposed(w));
    w.openMeshNow(writeBall("sdf.off", 4));
    w.document()->addLabel("a");
    w.document()->paintFaces({0, 5, 9}, 0);
    const std::vector<int> labels = w.document()->faceLabels();
    const int steps = w.document()->undoStack()->count();
    const bool modified = w.document()->isModified();
    QAction* sdf = actionNamed(w, "(SDF)");
    QAction* area = actionNamed(w, "face &area");
    QAction* labelColours = actionNamed(w, "&Label colours");
    QVERIFY(sdf && area && labelColours);
    QToolButton* cancel = nullptr;
    for (QToolButton* b : w.findChildren<QToolButton*>())
      if (b->text() == "Cancel") cancel = b;
    QVERIFY(cancel);

    for (const bool areaFirst : {false, true}) {
      if (areaFirst) {
        area->trigger();
        QCOMPARE(w.view()->colourMode(), widgets::MeshView::ColourMode::Scalar);
      }
      sdf->trigger();
      QVERIFY(sdf->isChecked());
      QVERIFY(!area->isChecked());  // exclusive
      QVERIFY(w.jobs()->isRunning("shape diameter"));
      QVERIFY(cancel->isVisible());
      // Before the job can deliver: the same event-loop turn. click() emits clicked() without
      // processing events (QTest::mouseClick may process them, and on an idle machine the SDF of
      // this ball can finish and be shown first: the test then failed about 1 run in 4).
      cancel->click();
      QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 20000);
      QTest::qWait(100);  // a late result must not switch the view either
      QVERIFY2(!sdf->isChecked(), "SDF still ticked after cancel");
      QCOMPARE(area->isChecked(), areaFirst);
      QVERIFY(labelColours->isChecked());
      QCOMPARE(w.view()->colourMode(),
               areaFirst ? widgets::MeshView::ColourMode::Scalar : widgets::MeshView::ColourMode::Labels);
      QCOMPARE(w.document()->faceLabels(), labels);
      QCOMPARE(w.document()->undoStack()->count(), steps);
      QCOMPARE(w.document()->isModified(), modified);
      if (areaFirst) area->trigger();  // off again
      QCOMPARE(w.view()->colourMode(), widgets::MeshView::ColourMode::Labels);
    }

    // A job superseded by a newer one (the mesh re-opened while computing) keeps SDF ticked and
    // the newer job's result is shown.
    sdf->trigger();
    w.openMeshNow(w.document()->meshPath());
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 60000);
    QVERIFY(sdf->isChecked());
    QCOMPARE(w.view()->colourMode(), widgets::MeshView::ColourMode::Scalar);
    // The Pick tool reads out the SDF of the picked face (the same numbers core computes).
    w.tools()->setTool(app::ToolController::Tool::Pick);
    const QPoint c(w.view()->width() / 2, w.view()->height() / 2);
    const int face = w.view()->pickFace(c);
    QVERIFY(face >= 0);
    QTest::mouseClick(w.view(), Qt::LeftButton, {}, c);
    const ShapeDiameterResult sdfValues = computeShapeDiameter(*w.document()->mesh());
    const QString status = w.findChild<QLabel*>("statusText")->text();
    QVERIFY2(status.contains(QString("face %1 ").arg(face)), qPrintable(status));
    QVERIFY2(status.contains(QString("SDF %1 (normalised %2)")
                                 .arg(sdfValues.values(face), 0, 'g', 5)
                                 .arg(sdfValues.normalized(face), 0, 'f', 3)),
             qPrintable(status));
    w.tools()->setTool(app::ToolController::Tool::Camera);
    // T (label colours) switches the scalar colouring off in the menu too.
    labelColours->trigger();
    QVERIFY(!sdf->isChecked());
    QCOMPARE(w.view()->colourMode(), widgets::MeshView::ColourMode::Shading);
  }

  // Three labels on a sphere: top / bottom with a ragged boundary, and a patch inside the bottom
  // (touching only bottom). The current label is the patch, so the old behaviour (current label)
  // and the face-based one give different results.
  void smoothBoundaryAtCursorOrPickedFace() {
    MainWindow w;
    w.resize(800, 600);
    w.move(0, 0);
    QVERIFY(showExposed(w, QSize()));
    w.openMeshNow(writeBall("smooth.off", 3));
    app::LabelDocument* doc = w.document();
    doc->addLabel("top");
    doc->addLabel("bottom");
    doc->addLabel("patch");
    const Mesh& m = *doc->mesh();
    std::vector<int> top, bottom, patch;
    for (int f = 0; f < m.numFaces(); ++f) {
      const Eigen::Vector3d c = m.faceCentroids().row(f).transpose();
      if (c.z() > 0.3 * std::sin(6.0 * std::atan2(c.y(), c.x())))
        top.push_back(f);
      else
        (c.z() < -0.6 && c.x() > 0.2 ? patch : bottom).push_back(f);
    }
    doc->paintFaces(top, 0);
    doc->paintFaces(bottom, 1);
    doc->paintFaces(patch, 2);
    w.palette()->setCurrentLabel(2);
    QCOMPARE(w.tools()->currentLabel(), 2);
    const std::vector<int> before = doc->faceLabels();
    QCOMPARE(longestBoundaryNeighbour(m, before, 2), 1);
    QCOMPARE(longestBoundaryNeighbour(m, before, 0), 1);
    const std::vector<int> expectTop = smoothLabelBoundary(m, before, 0, 1).labels;
    const std::vector<int> expectPatch = smoothLabelBoundary(m, before, 2, 1).labels;
    QVERIFY(expectTop != before);
    QVERIFY(expectTop != expectPatch);
    auto check = [&](const std::vector<int>& expected, const char* what) {
      QVERIFY2(doc->faceLabels() == expected, what);
      doc->undoStack()->undo();
      QVERIFY2(doc->faceLabels() == before, what);
    };
    // A view pixel over a top face (the camera looks at the sphere; its centre is the +z pole
    // or close to it).
    QPoint overTop;
    for (int y = w.view()->height() / 2; y > 0 && overTop.isNull(); y -= 5) {
      const int f = w.view()->pickFace(QPointF(w.view()->width() / 2, y));
      if (f >= 0 && before[static_cast<std::size_t>(f)] == 0) overTop = QPoint(w.view()->width() / 2, y);
    }
    QVERIFY(!overTop.isNull());

    // Mouse cursor outside the view: the current label (patch) and its only neighbour.
    QCursor::setPos(w.mapToGlobal(QPoint(w.width() + 50, w.height() + 50)));
    QTRY_VERIFY_WITH_TIMEOUT(!w.view()->rect().contains(w.view()->mapFromGlobal(QCursor::pos())), 5000);
    w.smoothBoundaryCommand();
    check(expectPatch, "current-label smoothing");

    // Pick tool: the picked top face decides, not the current label.
    w.tools()->setTool(app::ToolController::Tool::Pick);
    QTest::mouseClick(w.view(), Qt::LeftButton, {}, overTop);
    w.smoothBoundaryCommand();
    check(expectTop, "picked-face smoothing");
    w.tools()->setTool(app::ToolController::Tool::Camera);

    // Smooth every boundary (Alt+S): core's smoothAllLabelBoundaries as one undo step; a locked label keeps its faces.
    const AllBoundariesSmoothingResult all = smoothAllLabelBoundaries(m, before);
    const std::vector<int>& expectAll = all.labels;
    QCOMPARE(all.boundaries, 2);  // top/bottom and patch/bottom
    QVERIFY(expectAll != expectTop && expectAll != expectPatch);
    QCOMPARE(w.smoothEveryBoundary(), all.changedFaces);
    QVERIFY(w.findChild<QLabel*>("statusText")->text().contains("Smoothed 2 boundaries"));
    check(expectAll, "every boundary");
    doc->setLabelLocked(2, true);  // the patch's faces stay as they are
    w.smoothEveryBoundary();
    bool held = false;
    for (int f = 0; f < m.numFaces(); ++f) {
      const std::size_t i = static_cast<std::size_t>(f);
      held |= before[i] == 2 && expectAll[i] != 2;
      QCOMPARE(doc->faceLabels()[i], before[i] == 2 ? 2 : expectAll[i]);
    }
    QVERIFY(held);
    doc->undoStack()->undo();
    doc->setLabelLocked(2, false);
    QVERIFY(doc->faceLabels() == before);

    // The face under the mouse cursor decides (camera tool, nothing picked).
    QCursor::setPos(w.view()->mapToGlobal(overTop));
    if (w.view()->mapFromGlobal(QCursor::pos()) != overTop) QSKIP("this display cannot move the mouse cursor");
    w.smoothBoundaryCommand();
    check(expectTop, "face-under-cursor smoothing");
  }

  // Every export choice of the dialog writes files core can read back with the same labels;
  // the OBJ choice carries one group per label.
  void exportChoicesWriteReadableFiles() {
    MainWindow w;
    w.openMeshNow(writeBall("export.off", 2));
    app::LabelDocument* doc = w.document();
    doc->addLabel("upper");
    doc->addLabel("lower");
    std::vector<int> up, low;
    for (int f = 0; f < doc->mesh()->numFaces(); ++f) (doc->mesh()->faceCentroids()(f, 2) > 0 ? up : low).push_back(f);
    doc->paintFaces(up, 0);
    doc->paintFaces(low, 1);
    QCOMPARE(MainWindow::exportModes().size(), 5);
    for (int mode = 0; mode < 5; ++mode) {
      QTemporaryDir out;
      const int files = w.exportSegmented(out.path(), mode);
      QVERIFY2(files >= 1, qPrintable(MainWindow::exportModes()[mode]));
      QCOMPARE(static_cast<int>(QDir(out.path()).entryList(QDir::Files).size()), files);
      if (mode <= 1 || mode == 4) {
        const QString path = out.path() + (mode == 0 ? "/export.ply" : mode == 1 ? "/export.obj" : "/export.glb");
        QVERIFY2(QFileInfo::exists(path), qPrintable(QDir(out.path()).entryList().join(", ")));
        const MeshFile back = readMeshFile(path.toStdString());
        QCOMPARE(back.mesh.numFaces(), doc->mesh()->numFaces());
        const Labeling l = labelingFromPolygons(back.mesh, back.polygonLabels, back.labelNames, path.toStdString());
        if (mode == 0 || mode == 4) {
          QCOMPARE(l.faceLabels, doc->faceLabels());  // the PLY label property, the glTF materials keep the ids
          if (mode == 4) {
            QCOMPARE(l.names, doc->labeling().names);
            // The app opens the glTF with its labels (no label file beside it).
            MainWindow other;
            other.openMeshNow(path);
            QCOMPARE(other.document()->faceLabels(), doc->faceLabels());
            QCOMPARE(other.document()->labeling().names, doc->labeling().names);
          }
        } else {
          // OBJ: one group per label, named after it.
          for (int f = 0; f < doc->mesh()->numFaces(); ++f)
            QCOMPARE(l.names[static_cast<std::size_t>(l.faceLabels[f])],
                     doc->labeling().names[static_cast<std::size_t>(doc->faceLabels()[f])]);
        }
      }
      if (mode == 2) QCOMPARE(files, 2);  // upper, lower (no unlabelled faces)
    }
  }

  // Edit > Label with model: a model trained (core, small options) on 5 example glasses labels the
  // 6th; the result is one undoable step with the model's label names; a bad model file is
  // reported and changes nothing.
  void labelWithModelIsOneUndoableStep() {
    const std::filesystem::path dir = test::examples() / "glasses";
    std::vector<Mesh> meshes;
    std::vector<Labeling> labels;
    for (const char* id : {"46", "47", "52", "53", "58"}) {
      meshes.push_back(readMesh(dir / (std::string(id) + ".off")));
      labels.push_back(readLabels(dir / (std::string(id) + "_labels.txt"), meshes.back()));
    }
    // One vocabulary by name (each file names its own labels).
    std::vector<std::string> vocabulary;
    for (Labeling& l : labels)
      for (const auto& n : l.names)
        if (std::find(vocabulary.begin(), vocabulary.end(), n) == vocabulary.end()) vocabulary.push_back(n);
    for (Labeling& l : labels) {
      for (int& f : l.faceLabels)
        if (f >= 0)
          f = static_cast<int>(std::find(vocabulary.begin(), vocabulary.end(), l.names[f]) - vocabulary.begin());
      l.names = vocabulary;
    }
    std::vector<TrainingShape> shapes;
    for (std::size_t i = 0; i < meshes.size(); ++i) shapes.push_back({std::to_string(i), &meshes[i], &labels[i]});
    SupervisedTrainOptions o;
    o.labelBoost.rounds = 30;
    o.maxFacesPerShape = 300;
    o.trainPairClassifier = false;
    const SupervisedModel model = trainSupervised(shapes, vocabulary, o).model;
    const QString modelPath = m_data.path() + "/glasses.model";
    writeSupervisedModel(modelPath.toStdString(), model);

    // The query: glasses 60 without its label file (copied alone), one extra label painted.
    const QString query = m_data.path() + "/query60.off";
    QVERIFY(QFile::copy(QString::fromStdString((dir / "60.off").string()), query));
    const Mesh queryMesh = readMesh(query.toStdString());
    Labeling truth = readLabels(dir / "60_labels.txt", queryMesh);
    MainWindow w;
    QVERIFY(showExposed(w, QSize()));
    w.openMeshNow(query);
    w.document()->addLabel("mine");
    w.document()->paintFaces({0, 1, 2}, 0);
    const Labeling before = w.document()->labeling();
    const int steps = w.document()->undoStack()->count();
    w.labelWithModel(modelPath);
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 60000);
    QCOMPARE(w.document()->undoStack()->count(), steps + 1);
    const Labeling& after = w.document()->labeling();
    QCOMPARE(after.names.front(), std::string("mine"));  // the palette is kept, model names appended
    for (const auto& n : vocabulary) QVERIFY(after.findLabel(n) >= 0);
    // Accuracy against the ground truth, by name (area-weighted).
    const double acc = accuracyByName(queryMesh, truth, after);
    // 92.7% when written; one label everywhere would score at most 58.5% (the body's area).
    QVERIFY2(acc > 0.8, qPrintable(QString::number(acc)));
    w.document()->undoStack()->undo();
    QCOMPARE(w.document()->labeling().faceLabels, before.faceLabels);
    QCOMPARE(w.document()->labeling().names, before.names);
    // A corrupt model: an error naming the file, labels unchanged.
    const QString bad = m_data.path() + "/bad.model";
    std::ofstream(bad.toStdString()) << "{\"format\":\"partscope-supervised-model\",\"version\":1,";
    QString message;
    closeNextMessageBox(&message);
    w.labelWithModel(bad);
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 20000);
    QTRY_VERIFY_WITH_TIMEOUT(!message.isEmpty(), 5000);
    QVERIFY2(message.contains("bad.model"), qPrintable(message));
    QCOMPARE(w.document()->labeling().faceLabels, before.faceLabels);
    QCOMPARE(w.document()->undoStack()->count(), steps + 1);  // the undone step is still there to redo
  }

  // Tools > Train model from labelled shapes: two labelled glasses and one without labels. The job
  // writes the model, the status line names what it trained on, and Label with model then labels
  // the third shape with the model's names; Label folder with model writes all three and Apply
  // result reads them. No labelled shape: an error naming the folder, no model file.
  void trainModelFromFolderThenLabel() {
    namespace fs = std::filesystem;
    const fs::path src = test::examples() / "glasses";
    const fs::path dir = fs::path(m_data.path().toStdString()) / "train_set";
    fs::create_directories(dir);
    for (const char* f : {"46.off", "46_labels.txt", "47.off", "47_labels.txt", "52.off"})
      fs::copy_file(src / f, dir / f);
    MainWindow w;
    QVERIFY(showExposed(w, QSize()));
    w.openMeshNow(QString::fromStdString((dir / "52.off").string()));
    const QString model = QString::fromStdString((dir / "glasses.model").string());
    w.trainModelFromFolder(QString::fromStdString(dir.string()), model);
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 180000);
    QVERIFY(QFileInfo::exists(model));
    QCOMPARE(w.lastModelPath(), model);
    const QString status = w.findChild<QLabel*>("statusText")->text();
    QVERIFY2(status.contains("trained on 2 shapes") && status.contains("Skipped 1"), qPrintable(status));
    w.labelWithModel(w.lastModelPath());
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 60000);
    const Mesh mesh = readMesh(dir / "52.off");
    const Labeling truth = readLabels(src / "52_labels.txt", mesh);
    const double acc = accuracyByName(mesh, truth, w.document()->labeling());
    qInfo("glasses 52 labelled by a model of 46 and 47: %.1f%%", 100 * acc);
    // A model that swapped or lost the names would score far less.
    // 92.7% when written; one label everywhere would score at most 58.5% (the body's area).
    QVERIFY2(acc > 0.8, qPrintable(QString::number(acc)));

    // Tools > Label folder with model: one file per mesh, the labelled ones scored, and Apply result
    // then reads the open shape's file. The input folder as output is refused.
    const QString labelled = QString::fromStdString((fs::path(m_data.path().toStdString()) / "labelled").string());
    w.labelFolderWithModel(model, QString::fromStdString(dir.string()), labelled);
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 60000);
    const QString done = w.findChild<QLabel*>("statusText")->text();
    QVERIFY2(done.contains("Labelled 3 of 3 shapes") && done.contains("against the 2 label files"), qPrintable(done));
    for (const char* id : {"46", "47", "52"}) QVERIFY(QFileInfo::exists(labelled + "/" + id + ".json"));
    QCOMPARE(w.lastCosegFolder(), labelled);
    const int steps = w.document()->undoStack()->count();
    QVERIFY(w.applyCosegResult());
    QCOMPARE(w.document()->undoStack()->count(), steps + 1);
    QCOMPARE(w.document()->labeling().faceLabels, readLabels((labelled + "/52.json").toStdString(), mesh).faceLabels);
    QString refused;
    closeNextMessageBox(&refused);
    w.labelFolderWithModel(model, QString::fromStdString(dir.string()), QString::fromStdString(dir.string()));
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 20000);
    QTRY_VERIFY_WITH_TIMEOUT(!refused.isEmpty(), 5000);
    QVERIFY2(refused.contains("input folder"), qPrintable(refused));
    QCOMPARE(w.lastCosegFolder(), labelled);

    fs::remove(dir / "46_labels.txt");
    fs::remove(dir / "47_labels.txt");
    const QString none = QString::fromStdString((dir / "none.model").string());
    QString message;
    closeNextMessageBox(&message);
    w.trainModelFromFolder(QString::fromStdString(dir.string()), none);
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 60000);
    QTRY_VERIFY_WITH_TIMEOUT(!message.isEmpty(), 5000);
    QVERIFY2(message.contains("no labelled shape") && message.contains("train_set"), qPrintable(message));
    QVERIFY(!QFileInfo::exists(none));
    QCOMPARE(w.lastModelPath(), model);
  }

  // Tools > Co-segment dataset: the six example glasses plus an unreadable file, L = 3. The job
  // writes the CLI's files for every readable shape and report.json, and reports the bad file as
  // skipped. Edit > Apply result makes the open shape's result one undoable step
  // (Save still points at the shape's own label file); a result with another face count is refused
  // with a message naming the file. A cancelled run writes nothing.
  void cosegmentDatasetWritesAppliesAndCancels() {
    namespace fs = std::filesystem;
    const fs::path src = test::examples() / "glasses";
    const fs::path set = fs::path(m_data.path().toStdString()) / "coseg_set";
    fs::create_directories(set);
    const std::vector<std::string> ids{"46", "47", "52", "53", "58", "60"};
    for (const auto& id : ids) fs::copy_file(src / (id + ".off"), set / (id + ".off"));
    std::ofstream(set / "broken.off") << "OFF\n3 1 0\n0 0 0\n1 0 0\n";  // truncated
    const QString out = QString::fromStdString((fs::path(m_data.path().toStdString()) / "coseg_out").string());

    MainWindow w;
    QVERIFY(showExposed(w, QSize()));
    w.startCosegmentation({QString::fromStdString(set.string()), 3, out, false});
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 180000);
    QCOMPARE(w.lastCosegFolder(), out);
    QVERIFY2(w.lastCosegSummary().contains("6 of 7 shapes"), qPrintable(w.lastCosegSummary()));
    QVERIFY2(!w.lastCosegSummary().contains("Against"), qPrintable(w.lastCosegSummary()));  // no label files
    QVERIFY2(w.lastCosegSummary().contains("broken"), qPrintable(w.lastCosegSummary()));
    const fs::path outDir = out.toStdString();
    const auto report = nlohmann::json::parse(readFileToString(outDir / "report.json"));
    QCOMPARE(report["labels"].get<int>(), 3);
    QCOMPARE(report["shapes"].size(), std::size_t(7));
    for (const auto& note : report["notes"])  // core's set-level remarks reach the user
      QVERIFY2(w.lastCosegSummary().contains(QString::fromStdString(note.get<std::string>())),
               qPrintable(w.lastCosegSummary()));
    std::set<int> used;
    for (const auto& sj : report["shapes"]) {
      const std::string name = sj["name"];
      if (name == "broken") {
        QCOMPARE(sj["used"].get<bool>(), false);
        QVERIFY(!fs::exists(outDir / "broken.seg"));
        continue;
      }
      QCOMPARE(sj["status"].get<std::string>(), std::string("ok"));
      const Mesh mesh = readMesh(set / (name + ".off"));
      for (const char* suffix : {".seg", ".json", "_initial.seg"}) {
        const Labeling l = readLabels(outDir / (name + suffix), mesh);  // throws if the face count differs
        for (int f : l.faceLabels) {
          QVERIFY(f >= 0 && f < 3);
          used.insert(f);
        }
      }
    }
    QVERIFY(used.size() >= 2);  // a labeling, not one part

    // Apply on shape 60 (its own label file is next to it: Save must keep writing there).
    const QString mesh60 = QString::fromStdString((set / "60.off").string());
    fs::copy_file(src / "60_labels.txt", set / "60_labels.txt");
    w.openMeshNow(mesh60);
    const QString ownLabels = w.document()->labelPath();
    const Labeling before = w.document()->labeling();
    const int steps = w.document()->undoStack()->count();
    QVERIFY(w.applyCosegResult());
    QCOMPARE(w.document()->undoStack()->count(), steps + 1);
    const Labeling expected = readLabels(outDir / "60.json", *w.document()->mesh());
    QCOMPARE(w.document()->labeling().faceLabels, expected.faceLabels);
    QCOMPARE(w.document()->labelPath(), ownLabels);
    w.document()->undoStack()->undo();
    QCOMPARE(w.document()->labeling().faceLabels, before.faceLabels);

    // A result whose face count differs: refused, named, nothing changes.
    const fs::path wrong = fs::path(m_data.path().toStdString()) / "coseg_wrong";
    fs::create_directories(wrong);
    fs::copy_file(outDir / "46.json", wrong / "60.json");
    QString message;
    closeNextMessageBox(&message);
    QVERIFY(!w.applyCosegResult(QString::fromStdString(wrong.string())));
    QTRY_VERIFY_WITH_TIMEOUT(!message.isEmpty(), 5000);
    QVERIFY2(message.contains("60.json"), qPrintable(message));
    QCOMPARE(w.document()->labeling().faceLabels, before.faceLabels);
    QCOMPARE(w.document()->undoStack()->count(), steps + 1);

    // Cancel right after the start: no output folder content at all.
    const QString out2 = QString::fromStdString((fs::path(m_data.path().toStdString()) / "coseg_cancel").string());
    w.startCosegmentation({QString::fromStdString(set.string()), 2, out2, false});
    w.jobs()->cancel(QStringLiteral("co-segment"));
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 60000);
    QVERIFY(!fs::exists(fs::path(out2.toStdString()) / "report.json"));
    QVERIFY(!fs::exists(fs::path(out2.toStdString()) / "60.seg"));
    QCOMPARE(w.lastCosegFolder(), out);  // still the finished run

    // With label files beside the meshes (one of them broken), the summary compares with them, as
    // `eval labels` scores the written files; the shape with the broken file is still co-segmented.
    for (const auto& id : ids)
      if (!fs::exists(set / (id + "_labels.txt")))
        fs::copy_file(src / (id + "_labels.txt"), set / (id + "_labels.txt"));
    std::ofstream(set / "58_labels.txt", std::ios::trunc) << "rim\n1 2 999999\n";  // face id out of range
    const QString out3 = QString::fromStdString((fs::path(m_data.path().toStdString()) / "coseg_scored").string());
    w.startCosegmentation({QString::fromStdString(set.string()), 3, out3, false});
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 180000);
    QVERIFY2(w.lastCosegSummary().contains("6 of 7 shapes"), qPrintable(w.lastCosegSummary()));
    QProcess cli;
    cli.start(QString(PARTSCOPE_BIN_DIR) + "/partscope-cli",
              {"eval", "labels", out3, QString::fromStdString(set.string()), "--json"});
    QVERIFY(cli.waitForFinished(60000));
    QCOMPARE(cli.exitCode(), 0);
    const auto scored = nlohmann::json::parse(cli.readAllStandardOutput().toStdString());
    QCOMPARE(scored["evaluated"].get<int>(), 5);  // 58's label file is unreadable, broken.off has none
    const QString against = QString("Against the label files of 5 shapes: initial ");
    const QString summary = w.lastCosegSummary();
    QVERIFY2(summary.contains(against) &&
                 summary.contains(QString(", refined %1%").arg(scored["mean"].get<double>(), 0, 'f', 1)),
             qPrintable(summary + " / eval labels: " + QString::number(scored["mean"].get<double>())));
  }

  // Tools > Co-segment dataset with another seed and a vote over two runs: both reach core (report.json)
  // and the summary says so.
  void cosegmentDatasetSeedAndVote() {
    namespace fs = std::filesystem;
    const fs::path src = test::examples() / "glasses";
    const fs::path set = fs::path(m_data.path().toStdString()) / "coseg_seed_set";
    fs::create_directories(set);
    for (const char* id : {"46", "47", "52", "53"})
      fs::copy_file(src / (std::string(id) + ".off"), set / (std::string(id) + ".off"));
    const QString out = QString::fromStdString((fs::path(m_data.path().toStdString()) / "coseg_seed_out").string());
    MainWindow w;
    QVERIFY(showExposed(w, QSize()));
    // Through the dialog of Tools > Co-segment dataset: the folder and output fields, L = 3, the seed
    // and the vote spin boxes (found by their tooltips), then OK.
    bool filled = false;
    QTimer poll;  // until the dialog is up
    poll.setInterval(20);
    QObject::connect(&poll, &QTimer::timeout, &w, [&] {
      auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
      if (!dialog) return;
      poll.stop();
      QList<QLineEdit*> edits;  // the folder fields, in order (not the spin boxes' own line edits)
      for (QLineEdit* e : dialog->findChildren<QLineEdit*>())
        if (!qobject_cast<QAbstractSpinBox*>(e->parentWidget())) edits << e;
      const QList<QSpinBox*> spins = dialog->findChildren<QSpinBox*>();
      QSpinBox *labels = nullptr, *seed = nullptr, *runs = nullptr;
      for (QSpinBox* b : spins) {
        if (b->toolTip().startsWith("L:")) labels = b;
        if (b->toolTip().contains("shape-diameter rays")) seed = b;
        if (b->toolTip().contains("label most runs")) runs = b;
      }
      if (edits.size() < 2 || !labels || !seed || !runs) {
        dialog->reject();  // fail on QVERIFY(filled) below instead of waiting on the dialog
        return;
      }
      edits[0]->setText(QString::fromStdString(set.string()));
      edits[1]->setText(out);
      labels->setValue(3);
      seed->setValue(2);
      runs->setValue(2);
      dialog->grab().save(QString(PARTSCOPE_BIN_DIR) + "/../test-screenshots/coseg_dialog.png");
      filled = true;
      dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
    });
    poll.start();
    w.cosegmentDatasetCommand();
    QVERIFY(filled);
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 180000);
    QVERIFY2(w.lastCosegSummary().contains("seed 2, voted over 2 seeds"), qPrintable(w.lastCosegSummary()));
    const auto report = nlohmann::json::parse(readFileToString(fs::path(out.toStdString()) / "report.json"));
    QCOMPARE(report["seed"].get<int>(), 2);
    QCOMPARE(report["options"]["ensemble_runs"].get<int>(), 2);
    QCOMPARE(report["ensemble_agreement"].size(), std::size_t(1));
  }

  // Tools > Co-segment dataset, guided: three glasses, one with its label file. L and the label
  // names come from that shape, which keeps its labels; the others are labelled with its names.
  // A folder without any label file is refused with a message naming it, and nothing is written.
  void guidedCosegmentationKeepsTheExample() {
    namespace fs = std::filesystem;
    const fs::path src = test::examples() / "glasses";
    const fs::path set = fs::path(m_data.path().toStdString()) / "guided_set";
    fs::create_directories(set);
    for (const char* id : {"46", "47", "52"})
      fs::copy_file(src / (std::string(id) + ".off"), set / (std::string(id) + ".off"));
    fs::copy_file(src / "46_labels.txt", set / "46_labels.txt");
    const QString out = QString::fromStdString((fs::path(m_data.path().toStdString()) / "guided_out").string());

    MainWindow w;
    QVERIFY(showExposed(w, QSize()));
    w.startCosegmentation({QString::fromStdString(set.string()), 7, out, false, true});  // L = 7 is ignored
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 180000);
    QVERIFY2(w.lastCosegSummary().contains("guided by 1 labelled shapes"), qPrintable(w.lastCosegSummary()));
    const fs::path outDir = out.toStdString();
    const auto report = nlohmann::json::parse(readFileToString(outDir / "report.json"));
    QVERIFY(report["guided"].get<bool>());
    const Mesh m46 = readMesh(set / "46.off");
    const Labeling truth = readLabels(set / "46_labels.txt", m46);
    QCOMPARE(report["labels"].get<int>(), truth.numLabels());
    const Labeling kept = readLabels(outDir / "46.json", m46);
    QCOMPARE(kept.names, truth.names);
    QCOMPARE(kept.faceLabels, truth.faceLabels);
    const Labeling other = readLabels(outDir / "47.json", readMesh(set / "47.off"));
    QCOMPARE(other.names, truth.names);
    std::set<int> used(other.faceLabels.begin(), other.faceLabels.end());
    QVERIFY(used.size() >= 2);

    fs::remove(set / "46_labels.txt");
    const QString none = QString::fromStdString((fs::path(m_data.path().toStdString()) / "guided_none").string());
    QString message;
    closeNextMessageBox(&message);
    w.startCosegmentation({QString::fromStdString(set.string()), 3, none, false, true});
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 60000);
    QTRY_VERIFY_WITH_TIMEOUT(!message.isEmpty(), 5000);
    QVERIFY2(message.contains("labelled shape") && message.contains("guided_set"), qPrintable(message));
    QVERIFY(!fs::exists(fs::path(none.toStdString()) / "report.json"));
    QCOMPARE(w.lastCosegFolder(), out);
    // The shapes folder as the output folder: refused before any work, nothing written into it.
    message.clear();
    closeNextMessageBox(&message);
    w.startCosegmentation({QString::fromStdString(set.string()), 3, QString::fromStdString(set.string()), false});
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 60000);
    QTRY_VERIFY_WITH_TIMEOUT(!message.isEmpty(), 5000);
    QVERIFY2(message.contains("is the input folder"), qPrintable(message));
    QVERIFY(!fs::exists(set / "report.json"));
  }

  // View > Colour by dihedral angle: the scalar shown is core's per-face sharpest edge; it excludes
  // the other scalar colourings, and T returns to label colours with every scalar unticked.
  // View > Look from: each of the six sides puts the camera on that side of the file's axes with the
  // mesh fitted (the face under the centre faces the camera: on a sphere, the pole of that side),
  // with Ctrl+1 ... Ctrl+6; Reset view (R) still returns to the home view.
  void lookFromTheSixSides() {
    MainWindow w;
    QVERIFY(showExposed(w, QSize()));
    w.openMeshNow(writeBall("sides.off", 3));
    const Mesh& mesh = *w.document()->mesh();
    const std::pair<const char*, Eigen::Vector3d> sides[] = {
        {"lookFromFront", {0, 0, 1}}, {"lookFromBack", {0, 0, -1}}, {"lookFromRight", {1, 0, 0}},
        {"lookFromLeft", {-1, 0, 0}}, {"lookFromTop", {0, 1, 0}},   {"lookFromBottom", {0, -1, 0}}};
    int key = 1;
    for (const auto& [name, camera] : sides) {
      auto* a = w.findChild<QAction*>(name);
      QVERIFY2(a, name);
      QCOMPARE(a->shortcut(), QKeySequence(QString("Ctrl+%1").arg(key++)));
      w.view()->renderer()->GetActiveCamera()->Azimuth(40);  // from somewhere else
      a->trigger();
      double dop[3], up[3];
      vtkCamera* cam = w.view()->renderer()->GetActiveCamera();
      cam->GetDirectionOfProjection(dop);
      cam->GetViewUp(up);
      const AxisView expected = axisView(static_cast<AxisSide>(key - 2));
      QVERIFY2((Eigen::Vector3d(dop[0], dop[1], dop[2]) + camera).norm() < 1e-9, name);
      QVERIFY2((Eigen::Vector3d(up[0], up[1], up[2]) - expected.up).norm() < 1e-9, name);
      const int f = w.view()->pickFace(QPointF(w.view()->width() / 2.0, w.view()->height() / 2.0));
      QVERIFY2(f >= 0 && f < mesh.numFaces(), name);
      QVERIFY2(mesh.faceNormals().row(f).dot(camera) > 0.95, name);
    }
    QAction* reset = actionNamed(w, "&Reset view");
    QVERIFY(reset);
    reset->trigger();
    double dop[3];
    w.view()->renderer()->GetActiveCamera()->GetDirectionOfProjection(dop);
    QVERIFY(std::abs(dop[2] + 1.0) < 1e-9);  // the sphere's home view: the file's front
  }

  // The palette's Lock button locks the selected label (its row says so), follows the selection,
  // and unlocks on a second click.
  void paletteLocksTheSelectedLabel() {
    MainWindow w;
    QVERIFY(showExposed(w, QSize()));
    w.openMeshNow(writeBall("lock.off", 2));
    app::LabelDocument* doc = w.document();
    doc->addLabel("seat");
    doc->addLabel("leg");
    auto* lock = w.findChild<QToolButton*>("lockLabel");
    QVERIFY(lock && lock->isCheckable());
    app::LabelPalette* palette = w.palette();
    QVERIFY(palette);
    auto* list = palette->findChild<QListWidget*>();
    QVERIFY(list);
    palette->setCurrentLabel(1);
    QVERIFY(!lock->isChecked());
    lock->click();
    QVERIFY(doc->isLabelLocked(1) && !doc->isLabelLocked(0));
    QVERIFY(lock->isChecked());
    QVERIFY(list->item(1)->text().contains("locked"));
    QVERIFY(!list->item(0)->text().contains("locked"));
    palette->setCurrentLabel(0);
    QVERIFY(!lock->isChecked());  // the button shows the selected label's state
    palette->setCurrentLabel(1);
    QVERIFY(lock->isChecked());
    QCOMPARE(doc->paintFaces({0, 1}, 1), 2);
    QCOMPARE(doc->paintFaces({0, 1}, 0), 0);
    lock->click();
    QVERIFY(!doc->isLabelLocked(1) && !lock->isChecked());
    QVERIFY(!list->item(1)->text().contains("locked"));
  }

  // Edit > Remove small pieces (Shift+S): the dialog counts what OK would change, follows its share and
  // its hole option, and OK returns two specks and a hole to the part around them as one undo step,
  // said in the status bar; the share is remembered for the next time.
  // File > Export vertex labels and Load vertex labels: out per vertex and back as one undo step (faces
  // take the label of most of their corners, as core computes it); Save keeps writing the shape's own
  // label file; a face label file loaded as vertex labels is refused with its name and the counts.
  void vertexLabelsOutAndIn() {
    MainWindow w;
    QVERIFY(showExposed(w, QSize()));
    const QString mesh = writeBall("vertices.off", 2);
    w.openMeshNow(mesh);
    app::LabelDocument* doc = w.document();
    const int top = doc->addLabel("top"), bottom = doc->addLabel("bottom");
    paintHalves(doc, 0, top, bottom);
    const QString own = m_data.path() + "/vertices_labels.json";
    doc->saveLabels(own);
    const std::vector<int> painted = doc->faceLabels();
    const QString exported = m_data.path() + "/vertices_vertex_labels.json";
    QVERIFY(w.exportVertexLabels(exported));
    QVERIFY2(w.findChild<QLabel*>("statusText")->text().contains("per vertex"),
             qPrintable(w.findChild<QLabel*>("statusText")->text()));
    QVERIFY(doc->undoStack()->isClean());  // an export: nothing to save
    paintHalves(doc, 2, top, bottom);      // other halves, so loading changes faces
    const int steps = doc->undoStack()->count();
    QVERIFY(w.loadVertexLabels(exported));
    const std::vector<int> expected =
        faceLabelsFromVertexLabels(*doc->mesh(), vertexLabelsFromFaceLabels(*doc->mesh(), painted));
    QCOMPARE(doc->faceLabels(), expected);
    QCOMPARE(doc->labeling().names, (std::vector<std::string>{"top", "bottom"}));
    QCOMPARE(doc->undoStack()->count(), steps + 1);
    QCOMPARE(doc->labelPath(), own);  // Save still writes the shape's own file, not the vertex file
    doc->undoStack()->undo();
    QVERIFY(doc->faceLabels() != expected);
    // A face label file is not vertex labels.
    const QString faces = m_data.path() + "/vertices_faces.seg";
    doc->saveLabels(faces);
    const std::vector<int> before = doc->faceLabels();
    QVERIFY(!w.loadVertexLabels(faces));
    QVERIFY2(w.findChild<QLabel*>("statusText")->text().contains("vertices_faces.seg") &&
                 w.findChild<QLabel*>("statusText")->text().contains("vertices"),
             qPrintable(w.findChild<QLabel*>("statusText")->text()));
    QCOMPARE(doc->faceLabels(), before);
  }

  // File > Export labelled points and Load point labels: painted halves of a ball out as points and back, one
  // undo step, the names kept (PLY) or ids (ShapeNet part's .pts + .seg); points elsewhere are refused.
  void paletteShowsSharesAndWhatIsLeft() {
    // Each row gives its faces and share of the surface; the line under the list what has no label yet.
    MainWindow w;
    QVERIFY(showExposed(w, QSize()));
    w.openMeshNow(writeBall("coverage.off", 2));
    app::LabelDocument* doc = w.document();
    app::LabelPalette* palette = w.palette();
    QCOMPARE(palette->coverageText(),
             QString("Unlabelled: %1 faces, 100.0% of the surface").arg(doc->mesh()->numFaces()));
    const int top = doc->addLabel("top");
    const Mesh& m = *doc->mesh();
    std::vector<int> above;
    double area = 0.0;
    for (int f = 0; f < m.numFaces(); ++f)
      if (m.faceCentroids()(f, 1) > 0.0) {
        above.push_back(f);
        area += m.faceAreas()[f];
      }
    doc->paintFaces(above, top);
    const QString share = QString::number(100.0 * area / m.totalArea(), 'f', 1);
    const QString rest = QString::number(100.0 - 100.0 * area / m.totalArea(), 'f', 1);
    QTRY_COMPARE_WITH_TIMEOUT(palette->coverageText(),
                              QString("Unlabelled: %1 faces, %2% of the surface")
                                  .arg(m.numFaces() - static_cast<int>(above.size()))
                                  .arg(rest),
                              5000);
    const QString row = palette->findChild<QListWidget*>()->item(top)->text();
    QVERIFY2(row.endsWith(QString("top  (%1, %2%)").arg(above.size()).arg(share)), qPrintable(row));
    std::vector<int> all(static_cast<std::size_t>(m.numFaces()));
    std::iota(all.begin(), all.end(), 0);
    doc->paintFaces(all, top);
    QTRY_COMPARE_WITH_TIMEOUT(palette->coverageText(), QString("Every face has a label"), 5000);
    QVERIFY(palette->findChild<QListWidget*>()->item(top)->text().endsWith("100.0%)"));
  }

  void importPartNetShapes() {
    // File > Import PartNet: a shape folder (two pieces, a part tree) becomes a mesh with labels that opens; a
    // folder of shape folders becomes a dataset; an output over the tree is refused and nothing opens.
    const QString data = m_data.path() + "/partnet", shape = data + "/77";
    QVERIFY(QDir().mkpath(shape + "/objs"));
    auto write = [](const QString& path, const QByteArray& text) {
      QFile f(path);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(text);
    };
    write(shape + "/objs/original-1.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
    write(shape + "/objs/new-2.obj", "v 1 0 0\nv 2 0 0\nv 1 1 0\nf 1 2 3\n");
    write(shape + "/result.json", R"([{"name": "mug", "children": [{"name": "body", "children": [
        {"name": "side", "objs": ["original-1"]}, {"name": "handle", "objs": ["new-2"]}]}]}])");
    write(shape + "/meta.json", R"({"model_cat": "Mug"})");
    MainWindow w;
    QVERIFY(showExposed(w, QSize()));
    const QString out = m_data.path() + "/imported/77.ply";
    QVERIFY(QDir().mkpath(m_data.path() + "/imported"));
    w.importPartNet(shape, out, 2);
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy() && w.document()->meshPath() == out, 20000);
    QVERIFY2(w.lastImportSummary().startsWith("Imported 77 (2 pieces, 3 faces, 2 labels at depth 2)"),
             qPrintable(w.lastImportSummary()));
    QCOMPARE(w.document()->labeling().names, (std::vector<std::string>{"body/side", "body/handle"}));
    QCOMPARE(w.document()->faceLabels(), (std::vector<int>{0, 0, 1}));
    QCOMPARE(w.document()->mesh()->numVertices(), 5);  // the shared corners welded
    QCOMPARE(w.document()->labelPath(), m_data.path() + "/imported/77.json");
    // Two parts of one name: one label, or with instances a label each.
    const QString stool = m_data.path() + "/stool";
    QVERIFY(QDir().mkpath(stool + "/objs"));
    write(stool + "/objs/a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    write(stool + "/objs/b.obj", "v 5 0 0\nv 6 0 0\nv 5 1 0\nf 1 2 3\n");
    write(stool + "/result.json", R"([{"name": "stool", "children": [{"name": "leg", "objs": ["a"]},
        {"name": "leg", "objs": ["b"]}]}])");
    for (const bool instances : {false, true}) {
      const QString mesh = m_data.path() + (instances ? "/imported/stool_each.glb" : "/imported/stool.glb");
      w.importPartNet(stool, mesh, 1, {}, instances);
      QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy() && w.document()->meshPath() == mesh, 20000);
      const std::vector<std::string> names =
          instances ? std::vector<std::string>{"leg", "leg 2"} : std::vector<std::string>{"leg"};
      const std::vector<int> labels = instances ? std::vector<int>{0, 1} : std::vector<int>{0, 0};
      QCOMPARE(w.document()->labeling().names, names);
      QCOMPARE(w.document()->faceLabels(), labels);
    }
    // The data folder: one shape of category Mug; none of category Chair (nothing opens, the reason is given).
    const QString set = m_data.path() + "/imported_set";
    w.importPartNet(data, set, 1, "mug");
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy() && w.dataset()->folder() == set, 20000);
    QVERIFY2(w.lastImportSummary().startsWith("Imported 1 PartNet shapes"), qPrintable(w.lastImportSummary()));
    QCOMPARE(w.dataset()->rowCount(), 1);
    QTRY_VERIFY_WITH_TIMEOUT(w.document()->meshPath() == set + "/77.ply", 20000);
    QCOMPARE(w.document()->labeling().names, (std::vector<std::string>{"body"}));
    w.importPartNet(data, m_data.path() + "/chairs", 1, "Chair");
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy() && w.lastImportSummary().contains("category Chair"), 20000);
    QVERIFY2(w.lastImportSummary().startsWith("Import PartNet: No PartNet shape"), qPrintable(w.lastImportSummary()));
    QVERIFY(!QDir(m_data.path() + "/chairs").exists());
    // Over the part tree: refused, the tree kept.
    const auto contents = [](const QString& path) {
      QFile f(path);
      return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    };
    const QByteArray tree = contents(shape + "/result.json");
    QVERIFY(!tree.isEmpty());
    w.importPartNet(shape, shape + "/result.obj", 1);  // result.json would take the labels
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy() && w.lastImportSummary().startsWith("Import PartNet:"), 20000);
    QVERIFY2(w.lastImportSummary().contains("is a file of the PartNet folder"), qPrintable(w.lastImportSummary()));
    QCOMPARE(contents(shape + "/result.json"), tree);
    QVERIFY(!QFile::exists(shape + "/result.obj"));
    QCOMPARE(w.document()->meshPath(), set + "/77.ply");
  }

  void pointLabelsOutAndIn() {
    MainWindow w;
    QVERIFY(showExposed(w, QSize()));
    const QString mesh = writeBall("points.off", 3);
    w.openMeshNow(mesh);
    app::LabelDocument* doc = w.document();
    const int top = doc->addLabel("top"), bottom = doc->addLabel("bottom");
    paintHalves(doc, 0, top, bottom);
    const QString own = m_data.path() + "/points_labels.json";
    doc->saveLabels(own);
    const std::vector<int> painted = doc->faceLabels();
    const QString exported = m_data.path() + "/points_points.ply";
    QVERIFY(w.exportLabelledPoints(exported, 20000));
    const auto status = [&] { return w.findChild<QLabel*>("statusText")->text(); };
    QVERIFY2(status().contains("20000 points"), qPrintable(status()));
    QVERIFY(doc->undoStack()->isClean());  // an export: nothing to save
    paintHalves(doc, 2, top, bottom);      // other halves, so loading changes faces
    const int steps = doc->undoStack()->count();
    QVERIFY(w.loadPointLabels(exported));
    QVERIFY2(status().contains("points nearest"), qPrintable(status()));
    double agree = 0.0;
    const Mesh& m = *doc->mesh();
    for (int f = 0; f < m.numFaces(); ++f)
      if (doc->faceLabels()[static_cast<std::size_t>(f)] == painted[static_cast<std::size_t>(f)])
        agree += m.faceAreas()[f];
    QVERIFY2(agree / m.totalArea() > 0.97, qPrintable(QString::number(agree / m.totalArea())));
    QCOMPARE(doc->labeling().names, (std::vector<std::string>{"top", "bottom"}));
    QCOMPARE(doc->undoStack()->count(), steps + 1);
    QCOMPARE(doc->labelPath(), own);  // Save still writes the shape's own file
    doc->undoStack()->undo();
    QVERIFY(doc->faceLabels() != painted);
    // ShapeNet part's pair: the .seg is written beside the .pts and read with it; the labels are ids.
    const QString pts = m_data.path() + "/points.pts";
    QVERIFY(w.exportLabelledPoints(pts, 5000));
    QVERIFY2(status().contains("points.seg"), qPrintable(status()));
    QCOMPARE(QString::fromStdU16String(pointLabelFileFor(std::filesystem::path(pts.toStdU16String())).u16string()),
             m_data.path() + "/points.seg");
    QVERIFY(w.loadPointLabels(pts, m_data.path() + "/points.seg"));
    QCOMPARE(doc->labeling().names, (std::vector<std::string>{"0", "1"}));
    // Points 1000 units away: refused, the labels stay.
    const std::vector<int> before = doc->faceLabels();
    QFile far(m_data.path() + "/far.txt");
    QVERIFY(far.open(QIODevice::WriteOnly));
    far.write("1000 0 0 0\n1001 0 0 1\n1000 1 0 0\n");
    far.close();
    QVERIFY(!w.loadPointLabels(far.fileName()));
    QVERIFY2(status().contains("far.txt") && status().contains("do not lie on the mesh"), qPrintable(status()));
    QCOMPARE(doc->faceLabels(), before);
  }

  // Edit > Grow label (G), Shrink label (Shift+G), Label the unlabelled faces (U) on the example's current label,
  // each one undo step, with what changed in the status bar.
  void growShrinkAndFillFromTheMenu() {
    const std::filesystem::path path = test::examples() / "glasses" / "46.off";
    if (!std::filesystem::exists(path)) QSKIP("examples/glasses not found");
    MainWindow w;
    QVERIFY(showExposed(w));
    w.openMeshNow(QString::fromStdString(path.string()));
    app::LabelDocument* doc = w.document();
    const Labeling truth = doc->labeling();
    const int lens = truth.findLabel("lens");
    QVERIFY(lens >= 0);
    QAction* grow = actionNamed(w, "&Grow label");
    QAction* shrink = actionNamed(w, "Shrin&k label");
    QAction* fill = actionNamed(w, "Label the &unlabelled faces");
    QVERIFY(grow && shrink && fill);
    QCOMPARE(grow->shortcut(), QKeySequence("G"));
    QCOMPARE(shrink->shortcut(), QKeySequence("Shift+G"));
    QCOMPARE(fill->shortcut(), QKeySequence("U"));
    const auto status = [&] { return w.findChild<QLabel*>("statusText")->text(); };
    w.palette()->setCurrentLabel(lens);
    const int steps = doc->undoStack()->index();
    grow->trigger();
    QCOMPARE(doc->undoStack()->index(), steps + 1);
    const LabelGrowthResult expected = growLabel(*doc->mesh(), truth.faceLabels, lens, {});
    QCOMPARE(doc->faceLabels(), expected.labels);
    QVERIFY2(status().contains(QString("Grew lens by one ring: %1 faces").arg(expected.changedFaces)),
             qPrintable(status()));
    shrink->trigger();
    QCOMPARE(doc->faceLabels(), shrinkLabel(*doc->mesh(), expected.labels, lens, {}).labels);
    QVERIFY2(status().startsWith("Shrank lens"), qPrintable(status()));
    doc->undoStack()->undo();
    doc->undoStack()->undo();
    QCOMPARE(doc->faceLabels(), truth.faceLabels);
    // Holes, then U.
    std::vector<int> holed = truth.faceLabels;
    for (std::size_t f = 0; f < holed.size(); f += 4) holed[f] = kUnlabelled;
    Labeling withHoles = truth;
    withHoles.faceLabels = holed;
    doc->replaceLabeling(withHoles, "holes");
    fill->trigger();
    QCOMPARE(std::count(doc->faceLabels().begin(), doc->faceLabels().end(), kUnlabelled), std::ptrdiff_t(0));
    QVERIFY2(status().startsWith("Labelled"), qPrintable(status()));
    fill->trigger();
    QVERIFY2(status().contains("nothing to do"), qPrintable(status()));
    w.tools()->setCurrentLabel(-1);
    grow->trigger();
    QVERIFY2(status().contains("pick a label first"), qPrintable(status()));
  }

  // The Segments tool (A): choosing it computes the open mesh's segments in the background (those of core
  // segmentShape) and draws their borders; another smallest segment in the tool options finds them again (from the
  // kept descriptors: the same as core from scratch); a segment split (Shift+click) is core's split; the segments like
  // each segment (Ctrl+click) are core's, for the segments the tool has. Clicking and dragging: test_tools.
  void segmentsToolFromTheToolBar() {
    const std::filesystem::path path = test::examples() / "glasses" / "46.off";
    if (!std::filesystem::exists(path)) QSKIP("examples/glasses not found");
    MainWindow w;
    QVERIFY(showExposed(w));
    w.openMeshNow(QString::fromStdString(path.string()));
    QAction* segments = actionNamed(w, "Segments");
    QVERIFY(segments);
    QCOMPARE(segments->shortcut(), QKeySequence("A"));
    segments->trigger();
    QCOMPARE(w.tools()->tool(), app::ToolController::Tool::Segment);
    QTRY_VERIFY_WITH_TIMEOUT(w.tools()->hasSegments(), 30000);
    const Mesh& mesh = *w.document()->mesh();
    QCOMPARE(w.tools()->segmentOfFace(), segmentShape(mesh).segments);
    QCOMPARE(w.tools()->similarSegmentLists(), similarSegments(mesh, segmentShape(mesh)));  // for Ctrl+click
    const auto status = [&] { return w.findChild<QLabel*>("statusText")->text(); };
    QVERIFY2(status().contains(QString("%1 segments").arg(w.tools()->segmentCount())), qPrintable(status()));
    QVERIFY(w.view()->segmentBorderEdgeCount() > 0);
    auto* area = w.findChild<QDoubleSpinBox*>("segmentArea");
    QVERIFY(area);
    QCOMPARE(area->value(), 3.0);
    const int before = w.tools()->segmentCount();
    area->setValue(10.0);
    QTRY_VERIFY_WITH_TIMEOUT(w.tools()->hasSegments(), 30000);
    ShapeSegmentOptions coarse;
    coarse.minSegmentArea = 0.1;
    QCOMPARE(w.tools()->segmentOfFace(), segmentShape(mesh, coarse).segments);
    QVERIFY(w.tools()->segmentCount() < before);
    // Shift+click on a segment (the tool's signal: test_tools) splits it in the background, as core splits it from the
    // kept descriptors.
    ShapeSegments current = segmentShape(mesh, coarse);
    int splittable = -1;
    ShapeSegments expected;
    for (int s = 0; s < current.count && splittable < 0; ++s)
      if ((expected = splitSegment(mesh, current, s)).count > current.count) splittable = s;
    QVERIFY(splittable >= 0);
    emit w.tools()->segmentSplitWanted(splittable);
    // A second Shift+click before the first split is done is refused (it would start from the segments before it).
    emit w.tools()->segmentSplitWanted(splittable == 0 ? 1 : 0);
    QVERIFY2(status().contains("still computing"), qPrintable(status()));
    QTRY_COMPARE_WITH_TIMEOUT(w.tools()->segmentCount(), expected.count, 30000);
    QCOMPARE(w.tools()->segmentOfFace(), expected.segments);
    QCOMPARE(w.tools()->similarSegmentLists(), similarSegments(mesh, expected));  // the split's, not the old ones
    QVERIFY2(status().contains("split into"), qPrintable(status()));
    // The next shape with the tool on: its segments come by themselves.
    const std::filesystem::path next = test::examples() / "glasses" / "47.off";
    w.openMeshNow(QString::fromStdString(next.string()));
    QTRY_VERIFY_WITH_TIMEOUT(w.tools()->hasSegments() && w.document()->mesh()->numFaces() == 4052, 30000);
    QCOMPARE(w.tools()->segmentOfFace(), segmentShape(*w.document()->mesh(), coarse).segments);
  }

  // File > Load the consensus of label files: the dialog counts the labelings and allows OK from two on; the
  // example's truth with its lens grown and shrunk by two rings votes the truth back, one undo step, with the
  // agreement of each in the status bar; a file that does not fit is refused and named.
  void consensusOfLabelFilesFromTheMenu() {
    const std::filesystem::path path = test::examples() / "glasses" / "46.off";
    if (!std::filesystem::exists(path)) QSKIP("examples/glasses not found");
    MainWindow w;
    QVERIFY(showExposed(w));
    w.openMeshNow(QString::fromStdString(path.string()));
    app::LabelDocument* doc = w.document();
    const Labeling truth = doc->labeling();
    QVERIFY(actionNamed(w, "Load the &consensus of label files..."));
    LabelGrowthOptions two;
    two.rings = 2;
    Labeling grown = truth, shrunk = truth;
    grown.faceLabels = growLabel(*doc->mesh(), truth.faceLabels, truth.findLabel("lens"), two).labels;
    shrunk.faceLabels = shrinkLabel(*doc->mesh(), truth.faceLabels, truth.findLabel("lens"), two).labels;
    const QString g = m_data.path() + "/46_grown.json", s = m_data.path() + "/46_shrunk.json";
    writeLabels(g.toStdString(), *doc->mesh(), grown);
    writeLabels(s.toStdString(), *doc->mesh(), shrunk);

    app::ConsensusDialog dialog("46.off", true, m_data.path());
    auto* ok = dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
    auto* summary = dialog.findChild<QLabel*>("consensusSummary");
    QVERIFY(!ok->isEnabled());  // the open labels alone
    dialog.addFiles({g});
    QVERIFY(ok->isEnabled());
    dialog.findChild<QCheckBox*>("consensusIncludeOpen")->setChecked(false);
    QVERIFY(!ok->isEnabled());
    dialog.addFiles({s, g});  // g only once
    QCOMPARE(dialog.files(), (QStringList{g, s}));
    QVERIFY(ok->isEnabled());
    dialog.findChild<QCheckBox*>("consensusIncludeOpen")->setChecked(true);
    QVERIFY2(summary->text().contains("3 labelings vote; a majority is 2"), qPrintable(summary->text()));
    QCOMPARE(dialog.options().minVotes, 0);
    QVERIFY(!dialog.options().fillDisputed);

    const auto status = [&] { return w.findChild<QLabel*>("statusText")->text(); };
    const int steps = doc->undoStack()->index();
    QVERIFY(w.loadConsensus(dialog.files(), dialog.includeOpen(), dialog.options()));
    QCOMPARE(doc->undoStack()->index(), steps + 1);
    QCOMPARE(doc->faceLabels(), truth.faceLabels);
    QVERIFY2(status().contains("Consensus of 3 labelings (labels matched by name") &&
                 status().contains("no face disputed") && status().contains("the open labels 100.0%") &&
                 status().contains("46_grown.json"),
             qPrintable(status()));
    // All three needed: the faces the edits moved are disputed, then filled.
    LabelConsensusOptions all;
    all.minVotes = 3;
    QVERIFY(w.loadConsensus({g, s}, true, all));
    QVERIFY2(status().contains("disputed faces") && status().contains("left unlabelled"), qPrintable(status()));
    QVERIFY(std::count(doc->faceLabels().begin(), doc->faceLabels().end(), kUnlabelled) > 0);
    doc->undoStack()->undo();
    all.fillDisputed = true;
    QVERIFY(w.loadConsensus({g, s}, true, all));
    QVERIFY2(status().contains("took the nearest agreed label"), qPrintable(status()));
    QCOMPARE(std::count(doc->faceLabels().begin(), doc->faceLabels().end(), kUnlabelled), std::ptrdiff_t(0));
    doc->undoStack()->undo();
    // A label file of another mesh (two faces' labels): refused, named, nothing pushed.
    const int before = doc->undoStack()->index();
    const QString other = m_data.path() + "/46_other.seg";
    { std::ofstream(other.toStdString()) << "0\n1\n"; }
    QVERIFY(!w.loadConsensus({g, other}, true));
    QVERIFY2(status().contains("46_other.seg"), qPrintable(status()));
    QCOMPARE(doc->undoStack()->index(), before);
  }

  // Edit > Mirror painting (M) and Edit > Mirror labels to the other side (Shift+M) on the example glasses 47, which
  // are symmetric about a plane across x: a rectangle over the right half of the front view labels the left half
  // too, with the other side's label name, in one undo step (and nothing of the left half without mirroring);
  // labels erased on one side come back from the other as one undo step; the plane is drawn while painting;
  // Edit > Mirror plane > Between the last two picked faces, and back to Automatic on another mesh.
  void mirrorPaintingAndMirrorLabels() {
    const std::filesystem::path path = test::examples() / "glasses" / "47.off";
    if (!std::filesystem::exists(path)) QSKIP("examples/glasses not found");
    MainWindow w;
    QVERIFY(showExposed(w));
    w.openMeshNow(QString::fromStdString(path.string()));
    app::LabelDocument* doc = w.document();
    const Labeling truth = doc->labeling();
    QVERIFY(truth.findLabel("lens") >= 0);
    QAction* painting = actionNamed(w, "Mirror pain&ting");
    QAction* mirror = actionNamed(w, "Mi&rror labels to the other side");
    QVERIFY(painting && mirror);
    QCOMPARE(painting->shortcut(), QKeySequence("M"));
    QCOMPARE(mirror->shortcut(), QKeySequence("Shift+M"));
    actionNamed(w, "&Front")->trigger();
    const auto status = [&] { return w.findChild<QLabel*>("statusText")->text(); };

    // A clean slate and a label with a side.
    doc->replaceLabeling(Labeling::unlabelled(doc->mesh()->numFaces()), "clear");
    const int left = doc->addLabel("left_arm");
    w.palette()->setCurrentLabel(left);
    w.tools()->setTool(app::ToolController::Tool::Rectangle);
    const auto rectangleOverTheRightHalf = [&] {
      const QPoint a(qRound(w.view()->width() * 0.55), qRound(w.view()->height() * 0.05)),
          b(qRound(w.view()->width() * 0.98), qRound(w.view()->height() * 0.95));
      QTest::mousePress(w.view(), Qt::LeftButton, {}, a);
      QTest::mouseMove(w.view(), (a + b) / 2);
      QTest::mouseRelease(w.view(), Qt::LeftButton, {}, b);
    };
    const Mesh& m = *doc->mesh();
    // Without mirroring: one side only. The side of each face is read from the plane found below.
    rectangleOverTheRightHalf();
    const std::vector<int> plain = doc->faceLabels();
    QVERIFY(std::count(plain.begin(), plain.end(), left) > 50);
    doc->undoStack()->undo();

    w.setMirrorPainting(true);
    QTRY_VERIFY_WITH_TIMEOUT(w.mirrorPainting(), 20000);
    QVERIFY2(status().contains("Mirror painting about the plane"), qPrintable(status()));
    QVERIFY(w.view()->mirrorPlaneShown());
    const MirrorPlaneResult* plane = w.mirrorPlane();
    QVERIFY(plane && plane->plane.normal.x() > 0.99 && plane->matchedShare > 0.95);
    const auto side = [&](int f) { return plane->plane.side(m.faceCentroids().row(f).transpose()); };
    int plainOther = 0, plainSide = 0;  // the rectangle without mirroring: faces on its own side and the other
    for (int f = 0; f < m.numFaces(); ++f)
      if (plain[static_cast<std::size_t>(f)] == left) (side(f) > 0.0 ? plainSide : plainOther)++;
    QVERIFY2(plainOther < plainSide / 20, qPrintable(QString("%1 %2").arg(plainSide).arg(plainOther)));
    const int steps = doc->undoStack()->index();
    rectangleOverTheRightHalf();
    const int right = doc->findLabel("right_arm");
    QVERIFY(right >= 0);
    int leftHere = 0, rightThere = 0, rightHere = 0;
    for (int f = 0; f < m.numFaces(); ++f) {
      const int l = doc->faceLabels()[static_cast<std::size_t>(f)];
      if (l == left && side(f) > 0.0) ++leftHere;
      if (l == right) (side(f) < 0.0 ? rightThere : rightHere)++;
    }
    QVERIFY2(leftHere > 50 && rightThere > leftHere / 2 && rightHere < rightThere / 20,
             qPrintable(QString("%1 %2 %3").arg(leftHere).arg(rightThere).arg(rightHere)));
    QCOMPARE(doc->undoStack()->index(), steps + 2);  // right_arm added, then one paint with both sides
    doc->undoStack()->undo();
    QCOMPARE(std::count(doc->faceLabels().begin(), doc->faceLabels().end(), kUnlabelled), m.numFaces());
    doc->undoStack()->undo();
    QCOMPARE(doc->findLabel("right_arm"), -1);
    // Off again: the rectangle labels one side only.
    painting->trigger();
    QVERIFY(!w.mirrorPainting());
    QVERIFY(!w.view()->mirrorPlaneShown());
    rectangleOverTheRightHalf();
    QCOMPARE(doc->faceLabels(), plain);

    // Mirror labels: the truth with its negative side erased and its lens called lens.L.
    Labeling erased = truth;
    erased.names[static_cast<std::size_t>(erased.findLabel("lens"))] = "lens.L";
    for (int f = 0; f < m.numFaces(); ++f)
      if (side(f) < 0.0) erased.faceLabels[static_cast<std::size_t>(f)] = kUnlabelled;
    doc->replaceLabeling(erased, "half");
    const int before = doc->undoStack()->index();
    mirror->trigger();
    QVERIFY2(status().contains("Mirrored the labels of the positive side") && status().contains("lens.L became lens.R"),
             qPrintable(status()));
    QCOMPARE(doc->undoStack()->index(), before + 1);
    double same = 0.0, total = 0.0;
    for (int f = 0; f < m.numFaces(); ++f) {
      const int t = truth.faceLabels[static_cast<std::size_t>(f)];
      if (side(f) >= 0.0 || t == kUnlabelled) continue;
      const int got = doc->faceLabels()[static_cast<std::size_t>(f)];
      std::string name = got >= 0 ? doc->labeling().names[static_cast<std::size_t>(got)] : "";
      if (name == "lens.R") name = "lens";
      total += m.faceAreas()[f];
      if (name == truth.names[static_cast<std::size_t>(t)]) same += m.faceAreas()[f];
    }
    QVERIFY2(same / total > 0.95, qPrintable(QString::number(same / total)));
    doc->undoStack()->undo();
    QCOMPARE(doc->labeling().names, erased.names);
    QCOMPARE(doc->faceLabels(), erased.faceLabels);

    // Edit > Mirror plane > Between the last two picked faces: refused before two picks, then the bisector of the
    // faces farthest out on each side, refined onto the plane.
    QVERIFY(!w.setMirrorPlaneStart(MirrorPlaneStart::Given));
    QVERIFY2(status().contains("pick two faces"), qPrintable(status()));
    QCOMPARE(w.mirrorPlaneStart(), MirrorPlaneStart::Automatic);
    int lowest = 0, highest = 0;
    for (int f = 0; f < m.numFaces(); ++f) {
      if (m.faceCentroids()(f, 0) < m.faceCentroids()(lowest, 0)) lowest = f;
      if (m.faceCentroids()(f, 0) > m.faceCentroids()(highest, 0)) highest = f;
    }
    emit w.tools()->picked(lowest, kUnlabelled, 0.0);
    emit w.tools()->picked(highest, kUnlabelled, 0.0);
    QVERIFY(w.setMirrorPlaneStart(MirrorPlaneStart::Given));
    QVERIFY(actionNamed(w, "Between the last two &picked faces")->isChecked());
    QVERIFY(w.mirrorPlane() == nullptr);  // computed again from the new start
    w.setMirrorPainting(true);
    QTRY_VERIFY_WITH_TIMEOUT(w.mirrorPainting(), 20000);
    QVERIFY(w.mirrorPlane()->plane.normal.x() > 0.99 && w.mirrorPlane()->matchedShare > 0.95);
    // Another mesh: back to Automatic, painting stays on with that mesh's plane.
    w.openMeshNow(QString::fromStdString((test::examples() / "glasses" / "58.off").string()));
    QCOMPARE(w.mirrorPlaneStart(), MirrorPlaneStart::Automatic);
    QVERIFY(actionNamed(w, "Found &automatically")->isChecked());
    QTRY_VERIFY_WITH_TIMEOUT(w.mirrorPainting() && w.mirrorPlane() != nullptr, 20000);
    QVERIFY(w.view()->mirrorPlaneShown());
  }

  // File > Load labels from another mesh: a coarser ball labelled top / bottom gives its labels to a finer ball
  // (another tessellation of the same sphere) as one undo step; Save still writes the finer ball's own file. A
  // mesh without labels and a mesh elsewhere in space are refused with the reason, the labels as they were.
  void labelsFromAnotherMesh() {
    MainWindow w;
    QVERIFY(showExposed(w, QSize()));
    const QString coarse = writeBall("transfer_coarse.off", 2);
    w.openMeshNow(coarse);
    app::LabelDocument* doc = w.document();
    const int top = doc->addLabel("top"), bottom = doc->addLabel("bottom");
    paintHalves(doc, 1, top, bottom);
    doc->saveLabels(m_data.path() + "/transfer_coarse.json");
    const QString fine = writeBall("transfer_fine.off", 4);
    w.openMeshNow(fine);
    const int other = doc->addLabel("other");
    paintHalves(doc, 0, other, other);
    const QString own = m_data.path() + "/transfer_fine.json";
    doc->saveLabels(own);
    const int steps = doc->undoStack()->count();
    const auto status = [&] { return w.findChild<QLabel*>("statusText")->text(); };
    QVERIFY(w.loadLabelsFromMesh(coarse));
    QVERIFY2(status().contains("transfer_coarse.off") && status().contains("lie across"), qPrintable(status()));
    QCOMPARE(doc->labeling().names, (std::vector<std::string>{"top", "bottom"}));
    QCOMPARE(doc->undoStack()->count(), steps + 1);
    QCOMPARE(doc->labelPath(), own);
    // Faces well away from the equator (farther than a coarse face's size) have the side they are on.
    const Mesh& m = *doc->mesh();
    int checked = 0;
    for (int f = 0; f < m.numFaces(); ++f) {
      const double y = m.faceCentroids()(f, 1);
      if (std::abs(y) < 0.2) continue;
      QCOMPARE(doc->faceLabels()[static_cast<std::size_t>(f)], y > 0.0 ? 0 : 1);
      ++checked;
    }
    QVERIFY(checked > m.numFaces() / 2);
    doc->undoStack()->undo();
    QCOMPARE(doc->labeling().names, (std::vector<std::string>{"other"}));
    // No labels: refused, named.
    const QString bare = writeBall("transfer_bare.off", 3);
    QVERIFY(!w.loadLabelsFromMesh(bare));
    QVERIFY2(status().contains("transfer_bare.off") && status().contains("has no labels"), qPrintable(status()));
    QCOMPARE(doc->labeling().names, (std::vector<std::string>{"other"}));
    QCOMPARE(doc->undoStack()->index(), steps);  // nothing pushed by the refusal
    // The coarse ball 1000 units away and ten times smaller: carried after matching the bounding boxes.
    const QString far = m_data.path() + "/transfer_far.off";
    writeMesh(far.toStdString(), test::icosphere(2, 0.1, Eigen::Vector3d(1000, 0, 0)));
    QVERIFY(QFile::copy(m_data.path() + "/transfer_coarse.json", m_data.path() + "/transfer_far.json"));
    QVERIFY(w.loadLabelsFromMesh(far));
    QVERIFY2(status().contains("transfer_far.off") && status().contains("bounding boxes"), qPrintable(status()));
    QCOMPARE(doc->labeling().names, (std::vector<std::string>{"top", "bottom"}));
    for (int f = 0; f < m.numFaces(); ++f)
      if (std::abs(m.faceCentroids()(f, 1)) > 0.2)
        QCOMPARE(doc->faceLabels()[static_cast<std::size_t>(f)], m.faceCentroids()(f, 1) > 0.0 ? 0 : 1);
    doc->undoStack()->undo();
    // A turned copy needs the rotation: the example glasses turned a quarter about z and moved (the bounding box
    // turns with them): every face gets its own label back.
    const std::filesystem::path glasses = test::examples() / "glasses" / "46.off";
    const Mesh original = readMesh(glasses);
    Mesh::Vertices V(original.numVertices(), 3);
    V.col(0) = -original.vertices().col(1) + Eigen::VectorXd::Constant(original.numVertices(), 300.0);
    V.col(1) = original.vertices().col(0);
    V.col(2) = original.vertices().col(2);
    const QString turned = m_data.path() + "/transfer_turned.off";
    writeMesh(turned.toStdString(), Mesh(V, original.faces()));
    w.openMeshNow(turned);
    QVERIFY(w.loadLabelsFromMesh(QString::fromStdString(glasses.string())));
    QVERIFY2(status().contains("turning that mesh into place"), qPrintable(status()));
    QCOMPARE(doc->faceLabels(), readLabels(test::examples() / "glasses" / "46_labels.txt", original).faceLabels);
  }

  // The palette's Split: a label painted on both poles of a ball becomes two labels, one undo step; a
  // one-piece label has nothing to split.
  void splitALabelIntoItsPieces() {
    MainWindow w;
    QVERIFY(showExposed(w, QSize()));
    w.openMeshNow(writeBall("split.off", 2));
    app::LabelDocument* doc = w.document();
    const Mesh& mesh = *doc->mesh();
    const int ground = doc->addLabel("ground"), caps = doc->addLabel("caps");
    std::vector<int> poles, middle;
    for (int f = 0; f < mesh.numFaces(); ++f)
      (std::abs(mesh.faceCentroids()(f, 2)) > 0.6 ? poles : middle).push_back(f);
    doc->paintFaces(poles, caps);
    doc->paintFaces(middle, ground);
    const std::vector<int> before = doc->faceLabels();
    auto* palette = w.findChild<app::LabelPalette*>();
    QVERIFY(palette);
    QToolButton* split = nullptr;
    for (QToolButton* b : palette->findChildren<QToolButton*>())
      if (b->text() == "Split") split = b;
    QVERIFY(split);
    palette->setCurrentLabel(caps);
    split->click();
    QCOMPARE(doc->labeling().names, (std::vector<std::string>{"ground", "caps", "caps 2"}));
    int top = 0, bottom = 0;
    for (int f : poles) {
      const int l = doc->faceLabels()[f];
      QVERIFY(l == caps || l == 2);
      (mesh.faceCentroids()(f, 2) > 0.0 ? top : bottom) += l == caps ? 1 : 0;
    }
    QVERIFY((top == 0) != (bottom == 0));  // one cap kept the label, the other is caps 2
    const QString status = w.findChild<QLabel*>("statusText")->text();
    QVERIFY2(status.contains("Split caps into 2 labels by its pieces: caps, caps 2"), qPrintable(status));
    doc->undoStack()->undo();
    QCOMPARE(doc->faceLabels(), before);
    QCOMPARE(doc->labeling().numLabels(), 2);
    palette->setCurrentLabel(ground);
    QCOMPARE(w.splitLabel(ground), 0);
    QVERIFY2(w.findChild<QLabel*>("statusText")->text().contains("it is one piece"),
             qPrintable(w.findChild<QLabel*>("statusText")->text()));
  }

  void removeSmallPiecesThroughTheDialog() {
    MainWindow w;
    QVERIFY(showExposed(w, QSize()));
    w.openMeshNow(writeBall("specks.off", 2));
    app::LabelDocument* doc = w.document();
    const Mesh& mesh = *doc->mesh();
    const int top = doc->addLabel("top"), bottom = doc->addLabel("bottom");
    paintHalves(doc, 2, top, bottom);
    const std::vector<int> clean = doc->faceLabels();
    // The two faces nearest the poles (deep inside their halves) and one more near the top pole.
    std::vector<int> byHeight(static_cast<std::size_t>(mesh.numFaces()));
    std::iota(byHeight.begin(), byHeight.end(), 0);
    std::sort(byHeight.begin(), byHeight.end(),
              [&](int f, int g) { return mesh.faceCentroids()(f, 2) > mesh.faceCentroids()(g, 2); });
    const int northSpeck = byHeight.front(), southSpeck = byHeight.back();
    int hole = -1;  // a face near the top, not next to northSpeck
    const FaceAdjacency& adj = mesh.adjacency();
    for (int f : byHeight) {
      bool nextTo = f == northSpeck;
      for (int k = adj.offsets[f]; k < adj.offsets[f + 1]; ++k) nextTo = nextTo || adj.neighbours[k] == northSpeck;
      if (!nextTo) {
        hole = f;
        break;
      }
    }
    doc->paintFaces({northSpeck}, bottom);
    doc->paintFaces({southSpeck}, top);
    doc->paintFaces({hole}, kUnlabelled);
    const std::vector<int> specked = doc->faceLabels();
    QAction* action = actionNamed(w, "Remove small &pieces");
    QVERIFY(action);
    QCOMPARE(action->shortcut(), QKeySequence("Shift+S"));
    QString defaultPreview, firstPreview, holesKeptPreview, tinyPreview;
    bool done = false;
    QTimer poll;  // until the dialog is up
    poll.setInterval(20);
    const auto fill = QObject::connect(&poll, &QTimer::timeout, &w, [&] {
      auto* dialog = qobject_cast<app::SmallPiecesDialog*>(QApplication::activeModalWidget());
      if (!dialog) return;
      poll.stop();
      QCOMPARE(dialog->shareBox()->value(), 0.1);  // the default: under one face of this ball (0.3%)
      QVERIFY(dialog->fillHolesBox()->isChecked());
      defaultPreview = dialog->previewText();
      dialog->shareBox()->setValue(2.0);
      dialog->updatePreview();
      firstPreview = dialog->previewText();
      dialog->fillHolesBox()->setChecked(false);
      dialog->updatePreview();
      holesKeptPreview = dialog->previewText();
      dialog->shareBox()->setValue(0.01);  // below one face's share (1/320 of the ball)
      dialog->updatePreview();
      tinyPreview = dialog->previewText();
      dialog->shareBox()->setValue(2.0);
      dialog->fillHolesBox()->setChecked(true);
      QCOMPARE(doc->faceLabels(), specked);  // previews change nothing
      dialog->updatePreview();
      dialog->grab().save(QString(PARTSCOPE_BIN_DIR) + "/../test-screenshots/small_pieces_dialog.png");
      done = true;
      dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
    });
    poll.start();
    action->trigger();
    QVERIFY(done);
    QVERIFY2(defaultPreview.startsWith("No piece would change"), qPrintable(defaultPreview));
    QVERIFY2(firstPreview.startsWith("3 pieces would take the label around them (3 faces"), qPrintable(firstPreview));
    QVERIFY2(holesKeptPreview.startsWith("2 pieces would take"), qPrintable(holesKeptPreview));
    QVERIFY2(holesKeptPreview.contains("1 small piece stays"), qPrintable(holesKeptPreview));
    QVERIFY2(tinyPreview.startsWith("No piece would change"), qPrintable(tinyPreview));
    QCOMPARE(doc->faceLabels(), clean);
    const QString status = w.findChild<QLabel*>("statusText")->text();
    QVERIFY2(status.startsWith("Remove small pieces: 3 pieces took the label around them (3 faces, 0."),
             qPrintable(status));
    QVERIFY(status.contains("% of the area"));
    QVERIFY(status.contains("2 pieces now"));
    doc->undoStack()->undo();
    QCOMPARE(doc->faceLabels(), specked);
    QCOMPARE(MainWindow::openSettings()->value("tools/smallPiecePercent").toDouble(), 2.0);
    // Cancel changes nothing.
    QObject::disconnect(fill);
    QObject::connect(&poll, &QTimer::timeout, &w, [&] {
      if (auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget())) {
        poll.stop();
        dialog->reject();
      }
    });
    poll.start();
    action->trigger();
    QCOMPARE(doc->faceLabels(), specked);
  }

  // View > Go to the next small piece (N, Shift+N): the camera looks at each speck from the side it
  // faces (the face under the view's centre is the speck), in turn and round again; hidden labels'
  // specks are left out; after Remove small pieces there is none to go to.
  void goToTheSmallPieces() {
    MainWindow w;
    QVERIFY(showExposed(w, QSize()));
    w.openMeshNow(writeBall("goto.off", 3));
    app::LabelDocument* doc = w.document();
    const Mesh& mesh = *doc->mesh();
    const int east = doc->addLabel("east"), west = doc->addLabel("west");
    paintHalves(doc, 0, east, west);
    // One face near each pole of y: both deep inside their half, on opposite sides of the ball.
    std::vector<int> byY(static_cast<std::size_t>(mesh.numFaces()));
    std::iota(byY.begin(), byY.end(), 0);
    std::sort(byY.begin(), byY.end(), [&](int f, int g) {
      const auto key = [&](int h) { return mesh.faceCentroids()(h, 1) - std::abs(mesh.faceCentroids()(h, 0)); };
      return key(f) > key(g);
    });
    const int a = *std::find_if(byY.begin(), byY.end(), [&](int f) { return mesh.faceCentroids()(f, 0) > 0.3; });
    const int b = *std::find_if(byY.rbegin(), byY.rend(), [&](int f) { return mesh.faceCentroids()(f, 0) < -0.3; });
    doc->paintFaces({a}, west);  // a speck of west in the east half
    doc->paintFaces({b}, east);
    MainWindow::openSettings()->setValue("tools/smallPiecePercent", 1.0);
    QAction* next = actionNamed(w, "Go to the &next small piece");
    QAction* previous = actionNamed(w, "Go to the pre&vious small piece");
    QVERIFY(next && previous);
    QCOMPARE(next->shortcut(), QKeySequence("N"));
    QCOMPARE(previous->shortcut(), QKeySequence("Shift+N"));
    QLabel* status = w.findChild<QLabel*>("statusText");
    const auto centreFace = [&] {
      return w.view()->pickFace(QPointF(w.view()->width() / 2.0, w.view()->height() / 2.0));
    };
    const int first = std::min(a, b), second = std::max(a, b);  // equal areas: in face order
    next->trigger();
    QVERIFY2(status->text().startsWith("Small piece 1 of 2: "), qPrintable(status->text()));
    QVERIFY2(status->text().contains(", 1 face, "), qPrintable(status->text()));
    QCOMPARE(centreFace(), first);
    next->trigger();
    QVERIFY(status->text().startsWith("Small piece 2 of 2: "));
    QCOMPARE(centreFace(), second);
    next->trigger();
    QCOMPARE(centreFace(), first);
    previous->trigger();
    QCOMPARE(centreFace(), second);
    // Hiding east leaves the speck of east (b) out.
    doc->setLabelHidden(east, true);
    next->trigger();
    QVERIFY2(status->text().startsWith("Small piece 1 of 1: west"), qPrintable(status->text()));
    QCOMPARE(centreFace(), a);
    doc->showAllLabels();
    QVERIFY(w.removeSmallPiecesNow(1.0, true) == 2);
    next->trigger();
    QVERIFY2(status->text().startsWith("No piece under 1% of the surface"), qPrintable(status->text()));
  }

  // View > Hide or show the selected label (H, the palette's Hide) hides the label's faces in the view
  // (the brush then reaches the faces behind them), the row says "hidden", painting with a hidden label
  // is refused in the status bar, and Show all labels (Alt+H) shows it again.
  void hideTheSelectedLabel() {
    MainWindow w;
    QVERIFY(showExposed(w, QSize()));
    const QString path = m_data.path() + "/nested.off";
    writeMesh(path.toStdString(), test::nestedSpheres(3));
    w.openMeshNow(path);
    app::LabelDocument* doc = w.document();
    const int outer = doc->mesh()->numFaces() / 2;
    const int shell = doc->addLabel("shell"), core = doc->addLabel("core");
    std::vector<int> outerFaces(static_cast<std::size_t>(outer));
    std::iota(outerFaces.begin(), outerFaces.end(), 0);
    doc->paintFaces(outerFaces, shell);
    QAction* hide = actionNamed(w, "&Hide or show the selected label");
    QAction* showAll = actionNamed(w, "Show all labe&ls");
    QVERIFY(hide && showAll);
    QCOMPARE(hide->shortcut(), QKeySequence("H"));
    QCOMPARE(showAll->shortcut(), QKeySequence("Alt+H"));
    w.palette()->setCurrentLabel(shell);
    hide->trigger();
    QVERIFY(doc->isLabelHidden(shell));
    QVERIFY(w.findChild<QToolButton*>("hideLabel")->isChecked());
    QVERIFY(w.palette()->findChild<QListWidget*>()->item(shell)->text().contains("hidden"));
    QCOMPARE(w.view()->hiddenFaceCount(), outer);
    // The brush at the centre now paints the inner sphere.
    w.palette()->setCurrentLabel(core);
    w.tools()->setTool(app::ToolController::Tool::Brush);
    const QPointF centre(w.view()->width() / 2.0, w.view()->height() / 2.0);
    const int painted = w.tools()->brushAt(centre, core);
    QVERIFY(painted > 0);
    QCOMPARE(static_cast<int>(std::count(doc->faceLabels().begin() + outer, doc->faceLabels().end(), core)), painted);
    for (int f = 0; f < outer; ++f) QCOMPARE(doc->faceLabels()[static_cast<std::size_t>(f)], shell);
    // Painting with the hidden label: refused, with its name, nothing changes.
    w.palette()->setCurrentLabel(shell);
    const std::vector<int> before = doc->faceLabels();
    QTest::mouseClick(w.view(), Qt::LeftButton, {}, centre.toPoint());
    QCOMPARE(doc->faceLabels(), before);
    const QString status = w.findChild<QLabel*>("statusText")->text();
    QVERIFY2(status.contains("shell is hidden"), qPrintable(status));
    showAll->trigger();
    QVERIFY(!doc->isLabelHidden(shell));
    QAction* only = actionNamed(w, "Show &only the selected label");
    QVERIFY(only);
    QCOMPARE(only->shortcut(), QKeySequence("Shift+H"));
    w.palette()->setCurrentLabel(core);
    only->trigger();
    QVERIFY(doc->isLabelHidden(shell) && !doc->isLabelHidden(core));
    QCOMPARE(w.view()->hiddenFaceCount(), outer);
    showAll->trigger();
    QCOMPARE(w.view()->hiddenFaceCount(), 0);
    QVERIFY(!w.palette()->findChild<QListWidget*>()->item(shell)->text().contains("hidden"));
  }

  // A folder and a mesh with non-ASCII names (a pitfall of Qt + VTK labelers): the dataset browser
  // lists the mesh with its label file, and the labels saved beside it are found again by name on
  // reopening.
  void nonAsciiPathsOpenSaveAndReopen() {
    const QString folder = m_data.path() + QStringLiteral("/ñandú 眼镜");
    QVERIFY(QDir().mkpath(folder));
    const QString mesh = folder + QStringLiteral("/brille_ü.off");
    writeMesh(std::filesystem::path(mesh.toStdU16String()), test::icosphere(2));
    {
      MainWindow w;
      QVERIFY(showExposed(w, QSize()));
      w.openMeshNow(mesh);
      QVERIFY(w.document()->hasMesh());
      const int l = w.document()->addLabel(QStringLiteral("pièce"));
      QCOMPARE(w.document()->paintFaces({0, 1, 2}, l), 3);
      w.document()->saveLabels(folder + QStringLiteral("/brille_ü.json"));
    }
    MainWindow w;
    QVERIFY(showExposed(w, QSize()));
    w.dataset()->setFolder(folder);
    QCOMPARE(w.dataset()->rowCount(), 1);
    QCOMPARE(w.dataset()->meshPath(0), mesh);
    QVERIFY(!w.dataset()->data(w.dataset()->index(0, app::DatasetModel::LabelsColumn)).toString().contains("none"));
    w.openMeshNow(mesh);
    QCOMPARE(w.document()->labeling().numLabels(), 1);
    QCOMPARE(QString::fromStdString(w.document()->labeling().names[0]), QStringLiteral("pièce"));
    QCOMPARE(w.document()->faceLabels()[1], 0);
    QVERIFY(w.document()->labelPath().endsWith(QStringLiteral("brille_ü.json")));
  }

  void dihedralColouringIsExclusive() {
    MainWindow w;
    QVERIFY(showExposed(w, QSize()));
    w.openMeshNow(writeBall("dihedral.off", 2));
    QAction* dihedral = actionNamed(w, "Colour by &dihedral");
    QAction* area = actionNamed(w, "face &area");
    QAction* labels = actionNamed(w, "&Label colours");
    QVERIFY(dihedral && area && labels);
    dihedral->trigger();
    QVERIFY(dihedral->isChecked());
    QCOMPARE(w.view()->colourMode(), widgets::MeshView::ColourMode::Scalar);
    const std::vector<double> d = faceMaxDihedralDegrees(*w.document()->mesh());
    QVERIFY(*std::min_element(d.begin(), d.end()) > 0.0);  // a closed icosphere: no flat face pair
    area->trigger();
    QVERIFY(area->isChecked() && !dihedral->isChecked());
    QCOMPARE(w.view()->colourMode(), widgets::MeshView::ColourMode::Scalar);
    dihedral->trigger();
    QVERIFY(dihedral->isChecked() && !area->isChecked());
    labels->trigger();
    QVERIFY(!dihedral->isChecked() && !area->isChecked());
    QCOMPARE(w.view()->colourMode(),
             labels->isChecked() ? widgets::MeshView::ColourMode::Labels : widgets::MeshView::ColourMode::Shading);
    dihedral->trigger();
    dihedral->trigger();  // off again: back to the base view
    QVERIFY(!dihedral->isChecked());
    QVERIFY(w.view()->colourMode() != widgets::MeshView::ColourMode::Scalar);
  }

  void aboutNamesVersionsAndCitations() {
    const QString html = MainWindow::aboutHtml();
    QVERIFY(html.contains(QString::fromLatin1(qVersion())));
    QVERIFY(html.contains(QString::fromLatin1(vtkVersion::GetVTKVersion())));
    QVERIFY(html.contains("Matching dissimilar shapes"));
    QVERIFY(html.contains("Bilateral maps"));
  }
};

PARTSCOPE_GUI_TEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
