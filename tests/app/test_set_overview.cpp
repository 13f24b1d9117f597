// View > Set overview and `partscope --contact-sheet` (under Xvfb): every shape of a folder as a
// thumbnail in its label colours (beside the meshes, or by name from a result folder), plain shading
// without labels, the reason for a mesh that cannot be read; the contact sheet lays the tiles out in
// a grid; double-click opens a shape; the program writes the PNG or says why not.
#include <QCheckBox>
#include <QColor>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QUndoStack>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QProcess>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <filesystem>
#include <functional>
#include <fstream>

#include "job_runner.h"
#include "label_document.h"
#include "main_window.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh/point_labels.h"
#include "mesh/shape_set.h"
#include "set_overview.h"
#include "small_pieces_dialog.h"
#include "label_test_support.h"
#include "coseg_sweep_dialog.h"
#include "consensus_dialog.h"
#include "mesh/label_growth.h"
#include "test_support.h"
#include "util/errors.h"

using namespace partscope;
namespace fs = std::filesystem;

namespace {
// Pixels of img whose hue is within 10 degrees of c's and which are clearly coloured (the shading
// and the background are near grey).
int pixelsOfHue(const QImage& img, const Rgb& c) {
  const int hue = QColor(c[0], c[1], c[2]).hsvHue();
  int n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QColor p(img.pixel(x, y));
      if (p.hsvSaturation() < 90 || p.value() < 40) continue;
      const int d = std::abs(p.hsvHue() - hue);
      if (std::min(d, 360 - d) <= 10) ++n;
    }
  return n;
}
// Label hues with at least minPixels pixels in img.
int huesShown(const QImage& img, const std::vector<Rgb>& colours, int minPixels) {
  int shown = 0;
  for (const Rgb& c : colours) shown += pixelsOfHue(img, c) >= minPixels ? 1 : 0;
  return shown;
}
const app::OverviewTile* tileNamed(const app::OverviewSheet& s, const QString& name) {
  for (const auto& t : s.tiles)
    if (t.name == name) return &t;
  return nullptr;
}
}  // namespace
using app::OverviewTile;

class TestSetOverview : public QObject {
  Q_OBJECT
  QTemporaryDir m_dir;
  fs::path m_set;  // 46, 47 with labels; 52 without; broken.off truncated

  QString setPath() const { return QString::fromStdString(m_set.string()); }
  fs::path newFolder(const char* name) const {
    const fs::path p = fs::path(m_dir.path().toStdString()) / name;
    fs::create_directories(p);
    return p;
  }
  // folder/<id>.json for the set's mesh <id>: labels `names`, face f gets labelOf(mesh, f).
  Labeling writeResult(const fs::path& folder, const std::string& id, const std::vector<std::string>& names,
                       const std::function<int(const Mesh&, int)>& labelOf) const {
    const Mesh m = readMesh(m_set / (id + ".off"));
    Labeling l = Labeling::unlabelled(m.numFaces());
    for (const std::string& n : names) l.labelId(n);
    for (int f = 0; f < m.numFaces(); ++f) l.faceLabels[f] = labelOf(m, f);
    writeLabels(folder / (id + ".json"), m, l);
    return l;
  }
  // folder/<id>.json: the truth beside the mesh under the names x, y, every flipEvery-th face swapped.
  void writeRenamedTruth(const fs::path& folder, const std::string& id, int flipEvery = 0) const {
    const Mesh m = readMesh(m_set / (id + ".off"));
    Labeling l = readLabels(m_set / (id + "_labels.txt"), m);
    l.names = {"x", "y"};
    if (flipEvery > 0)
      for (int f = 0; f < m.numFaces(); f += flipEvery) l.faceLabels[f] = 1 - l.faceLabels[f];
    writeLabels(folder / (id + ".json"), m, l);
  }

 private slots:
  void initTestCase() {
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
      QSKIP("needs a display: run under xvfb-run");
    const fs::path src = test::examples() / "glasses";
    if (!fs::exists(src / "46.off")) QSKIP("examples/glasses not found");
    QVERIFY(m_dir.isValid());
    qRegisterMetaType<QDialog*>();
    qputenv("XDG_CONFIG_HOME", (m_dir.path() + "/config").toUtf8());
    qputenv("XDG_CACHE_HOME", (m_dir.path() + "/cache").toUtf8());
    qputenv("PARTSCOPE_NO_DIALOGS", "1");
    m_set = fs::path(m_dir.path().toStdString()) / "set";
    fs::create_directories(m_set);
    for (const char* id : {"46", "47"}) {
      fs::copy_file(src / (std::string(id) + ".off"), m_set / (std::string(id) + ".off"));
      fs::copy_file(src / (std::string(id) + "_labels.txt"), m_set / (std::string(id) + "_labels.txt"));
    }
    fs::copy_file(src / "52.off", m_set / "52.off");
    std::ofstream(m_set / "broken.off") << "OFF\n3 1 0\n0 0 0\n1 0 0\n";  // truncated
  }

  void tilesShowLabelsShadingAndReasons() {
    ShapeSetOptions o;
    o.badLabelsSkipShape = false;
    ShapeSet set = loadShapeSet(m_set, o);
    const std::vector<Rgb> colours = set.vocabularyColours;
    QCOMPARE(static_cast<int>(colours.size()), 2);  // 46 and 47 have lenses and a skeleton
    const app::OverviewSheet sheet = app::renderOverview(std::move(set), 96);
    QCOMPARE(static_cast<int>(sheet.tiles.size()), 4);
    for (const OverviewTile& t : sheet.tiles) QCOMPARE(t.image.size(), QSize(96, 96));
    for (const char* id : {"46", "47"}) {
      const OverviewTile* t = tileNamed(sheet, id);
      QVERIFY(t && t->labelled && t->note.isEmpty());
      QVERIFY2(huesShown(t->image, colours, 30) == 2, id);  // both parts visible in their colours
    }
    const OverviewTile* plain = tileNamed(sheet, "52");
    QVERIFY(plain && !plain->labelled);
    QCOMPARE(plain->note, QString("no labels"));
    QCOMPARE(huesShown(plain->image, colours, 5), 0);  // shading only
    const OverviewTile* broken = tileNamed(sheet, "broken");
    QVERIFY(broken && !broken->labelled);
    QVERIFY2(broken->note.contains("broken.off"), qPrintable(broken->note));
    QVERIFY(broken->meshPath.endsWith("broken.off"));

    // The sheet: two columns of 96-pixel tiles 8 pixels apart, at least 320 wide, tile 0 at (8, 8).
    const QImage img = app::composeContactSheet(sheet, 2);
    QCOMPARE(img.width(), 320);
    QVERIFY(img.height() > 2 * 96 + 16);
    const QImage& first = sheet.tiles.front().image;
    for (int k = 0; k < 96; k += 7) QCOMPARE(img.pixel(8 + k, 8 + k), first.pixel(k, k));
    // Wide enough sheets get every tile in one row.
    QCOMPARE(app::composeContactSheet(sheet, 10).width(), 4 * (96 + 8) + 8);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, app::renderOverview(loadShapeSet(m_set), 8));

    // A mesh that reads but has no face gets a tile that says so, not an empty picture.
    const fs::path withEmpty = fs::path(m_dir.path().toStdString()) / "with_empty";
    fs::create_directories(withEmpty);
    fs::copy_file(m_set / "52.off", withEmpty / "52.off");
    std::ofstream(withEmpty / "nofaces.off") << "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n";
    const app::OverviewSheet two = app::renderOverview(loadShapeSet(withEmpty), 96);
    QCOMPARE(static_cast<int>(two.tiles.size()), 2);
    const OverviewTile* none = tileNamed(two, "nofaces");
    QVERIFY(none && !none->labelled);
    QCOMPARE(none->note, QString("the mesh has no faces"));
    QCOMPARE(none->image.size(), QSize(96, 96));
    QVERIFY(tileNamed(two, "52")->note.isEmpty());  // no shape has labels, so no "no labels" either
  }

  void resultFolderColoursOnlyItsShapes() {
    // A result folder with 52.json only: 52 is labelled from there, 46 and 47 (whose own label files
    // are beside them) have no labels in this view.
    const fs::path out = newFolder("result");
    writeResult(out, "52", {"part0", "part1"},
                [](const Mesh& m, int f) { return m.faceCentroids()(f, 0) < 0 ? 0 : 1; });
    ShapeSetOptions o;
    o.labelsFolder = out;
    o.badLabelsSkipShape = false;
    ShapeSet set = loadShapeSet(m_set, o);
    const std::vector<Rgb> colours = set.vocabularyColours;
    const app::OverviewSheet sheet = app::renderOverview(std::move(set), 96);
    QVERIFY(tileNamed(sheet, "52")->labelled);
    QCOMPARE(huesShown(tileNamed(sheet, "52")->image, colours, 30), 2);
    QVERIFY(!tileNamed(sheet, "46")->labelled && !tileNamed(sheet, "47")->labelled);
    QCOMPARE(sheet.vocabulary, (std::vector<std::string>{"part0", "part1"}));
  }

  void resultInTheTruthsColoursWithAgreement() {
    // Results for 46 and 47 that cut as the truth under other names, one for 52 (no truth beside it).
    const fs::path out = newFolder("renamed");
    for (const char* id : {"46", "47"}) writeRenamedTruth(out, id);
    writeResult(out, "52", {"x"}, [](const Mesh&, int) { return 0; });
    const QString outPath = QString::fromStdString(out.string());
    app::OverviewInput in = app::loadOverviewInput(setPath(), outPath, true);
    const std::vector<Rgb> colours = in.set.vocabularyColours;
    QCOMPARE(in.set.vocabulary, (std::vector<std::string>{"lens", "skeleton"}));
    const app::OverviewSheet sheet = app::renderOverviewInput(std::move(in), 96);
    QVERIFY2(sheet.labelsSource.contains("agreement 100.0%, mean IoU 100.0%"), qPrintable(sheet.labelsSource));
    for (const char* id : {"46", "47"}) {
      QCOMPARE(tileNamed(sheet, id)->detail, QString("100.0%"));
      QCOMPARE(huesShown(tileNamed(sheet, id)->image, colours, 30), 2);
    }
    QVERIFY(!tileNamed(sheet, "52")->labelled);
    QVERIFY2(tileNamed(sheet, "52")->note.contains("no ground-truth"), qPrintable(tileNamed(sheet, "52")->note));
    // The sheet prints the agreement under the name (no note there).
    QVERIFY(tileNamed(sheet, "46")->note.isEmpty());
    // The shapes folder as its own result would score the truth against itself.
    QVERIFY_THROWS_EXCEPTION(InvalidInput, app::loadOverviewInput(setPath(), setPath(), true));
    // No folder, or nothing to match against (meshes without label files beside them).
    QVERIFY_THROWS_EXCEPTION(IoError, app::loadOverviewInput(m_dir.path() + "/nothing", outPath, true));
    const fs::path bare = fs::path(m_dir.path().toStdString()) / "bare";
    fs::create_directories(bare);
    fs::copy_file(m_set / "52.off", bare / "52.off");
    QVERIFY_THROWS_EXCEPTION(InvalidInput,
                             app::loadOverviewInput(QString::fromStdString(bare.string()), outPath, true));
  }

  void windowOpensTheActivatedShape() {
    app::MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w, 20000));
    QSignalSpy shown(&w, &app::MainWindow::overviewShown);
    w.showSetOverview(setPath());
    QVERIFY(shown.wait(60000));
    auto* dialog = qobject_cast<app::SetOverviewDialog*>(shown.at(0).at(0).value<QDialog*>());
    QVERIFY(dialog);
    QCOMPARE(dialog->list()->count(), 4);
    QListWidgetItem* item47 = nullptr;
    for (int i = 0; i < dialog->list()->count(); ++i) {
      QListWidgetItem* it = dialog->list()->item(i);
      if (it->text() == "47") item47 = it;
      if (it->text() == "broken") QVERIFY2(it->toolTip().contains("broken.off"), qPrintable(it->toolTip()));
    }
    QVERIFY(item47);
    emit dialog->list()->itemActivated(item47);
    QTRY_VERIFY_WITH_TIMEOUT(w.document()->meshPath().endsWith("47.off"), 30000);
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 30000);
    // Saved as one PNG, 3 columns of 160-pixel tiles.
    const QString png = m_dir.path() + "/sheet.png";
    QVERIFY(dialog->saveContactSheet(png, 3));
    const QImage img(png);
    QCOMPARE(img.width(), 3 * (160 + 8) + 8);
    QVERIFY(!dialog->saveContactSheet(m_dir.path() + "/no/such/folder/sheet.png", 3));
    QVERIFY(!dialog->applyResultBox());  // own labels: nothing to apply
    dialog->close();

    // A result folder: double-click opens the shape with its result applied, as one undoable step.
    const fs::path out = newFolder("apply");
    const Labeling l = writeResult(out, "52", {"part0", "part1"}, [](const Mesh&, int f) { return f % 2; });
    const Mesh m52 = readMesh(m_set / "52.off");
    w.showSetOverview(setPath(), QString::fromStdString(out.string()));
    QVERIFY(shown.wait(60000));
    auto* withResult = qobject_cast<app::SetOverviewDialog*>(shown.at(1).at(0).value<QDialog*>());
    QVERIFY(withResult && withResult->applyResultBox() && withResult->applyResultBox()->isChecked());
    auto itemNamed = [&](const QString& name) {
      for (int i = 0; i < withResult->list()->count(); ++i)
        if (withResult->list()->item(i)->text() == name) return withResult->list()->item(i);
      return static_cast<QListWidgetItem*>(nullptr);
    };
    emit withResult->list()->itemActivated(itemNamed("52"));
    QTRY_VERIFY_WITH_TIMEOUT(
        w.document()->meshPath().endsWith("52.off") && w.document()->labeling().faceLabels == l.faceLabels, 30000);
    QVERIFY(w.document()->undoStack()->canUndo());
    w.document()->undoStack()->undo();
    QCOMPARE(w.document()->labeling().faceLabels, std::vector<int>(m52.numFaces(), kUnlabelled));  // 52 has none
    // Unticked: opens as it is (46 with its own labels).
    withResult->applyResultBox()->setChecked(false);
    emit withResult->list()->itemActivated(itemNamed("46"));
    QTRY_VERIFY_WITH_TIMEOUT(w.document()->meshPath().endsWith("46.off") && !w.jobs()->isBusy(), 30000);
    QVERIFY(!w.document()->undoStack()->canUndo());
    QCOMPARE(w.document()->labeling().names, (std::vector<std::string>{"lens", "skeleton"}));
    withResult->close();

    // Matched to the truth: each shape's agreement, and the lowest first on request. 47's result has
    // every fourth face wrong; 46's is the truth renamed; 52 and broken have no score.
    const fs::path scored = newFolder("scored");
    writeRenamedTruth(scored, "46");
    writeRenamedTruth(scored, "47", 4);
    w.showSetOverview(setPath(), QString::fromStdString(scored.string()), true);
    QVERIFY(shown.wait(60000));
    auto* ranked = qobject_cast<app::SetOverviewDialog*>(shown.at(2).at(0).value<QDialog*>());
    QVERIFY(ranked && ranked->orderBox());
    QVERIFY2(ranked->list()->item(0)->text().startsWith("46  100.0%"), qPrintable(ranked->list()->item(0)->text()));
    ranked->orderBox()->setCurrentIndex(1);
    QVERIFY2(ranked->list()->item(0)->text().startsWith("47  "), qPrintable(ranked->list()->item(0)->text()));
    QVERIFY(ranked->list()->item(1)->text().startsWith("46  "));
    QCOMPARE(ranked->list()->count(), 4);  // 52 and broken, without a score, come last
    ranked->setWorstFirst(false);
    QVERIFY(ranked->list()->item(0)->text().startsWith("46  "));
    QCOMPARE(ranked->orderBox()->currentIndex(), 0);
    ranked->close();
  }

  void namingThePartsWritesANamedResult() {
    // A result with anonymous labels for 46 and 47 (the truth's cut under part0 / part1).
    const fs::path res = newFolder("anonymous");
    for (const char* id : {"46", "47"}) {
      const Mesh m = readMesh(m_set / (std::string(id) + ".off"));
      Labeling l = readLabels(m_set / (std::string(id) + "_labels.txt"), m);
      l.names = {"part0", "part1"};
      writeLabels(res / (std::string(id) + ".json"), m, l);
    }
    const QString resPath = QString::fromStdString(res.string());
    app::MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w, 20000));
    QSignalSpy shown(&w, &app::MainWindow::overviewShown);
    w.showSetOverview(setPath(), resPath);
    QVERIFY(shown.wait(60000));
    auto* dialog = qobject_cast<app::SetOverviewDialog*>(shown.at(0).at(0).value<QDialog*>());
    QVERIFY(dialog && dialog->nameButton());
    QCOMPARE(dialog->sheet().vocabulary, (std::vector<std::string>{"part0", "part1"}));
    // The naming dialog: only labels given a new name are renamed; the output defaults beside the result.
    app::PartNamingDialog naming(dialog->sheet().vocabulary, dialog->sheet().colours, resPath);
    naming.nameEdit(0)->setText("  glass ");
    naming.nameEdit(1)->setText("part1");  // unchanged: not a rename
    const std::vector<std::pair<std::string, std::string>> renames{{"part0", "glass"}};
    QCOMPARE(naming.renames(), renames);
    QCOMPARE(naming.outputFolder(), resPath + "_named");
    // Requests that would lose or shadow files are refused with the reason, and nothing is asked for.
    QSignalSpy requested(dialog, &app::SetOverviewDialog::namePartsRequested);
    QVERIFY(dialog->requestNaming({}, resPath + "_named").contains("No label"));
    QVERIFY(dialog->requestNaming(renames, "").contains("output folder"));
    QVERIFY(dialog->requestNaming(renames, resPath).contains("is the result folder"));
    QVERIFY(dialog->requestNaming(renames, setPath()).contains("folder of the meshes"));
    QCOMPARE(requested.count(), 0);
    // A good request: the named files are written, become the last result, and their overview opens.
    const QString out = resPath + "_named";
    QVERIFY(dialog->requestNaming(renames, out).isEmpty());
    QCOMPARE(requested.count(), 1);
    QVERIFY(shown.wait(60000));
    auto* named = qobject_cast<app::SetOverviewDialog*>(shown.at(1).at(0).value<QDialog*>());
    QVERIFY(named);
    QCOMPARE(named->sheet().vocabulary, (std::vector<std::string>{"glass", "part1"}));
    QCOMPARE(w.lastCosegFolder(), out);
    for (const char* id : {"46", "47"}) {
      const Mesh m = readMesh(m_set / (std::string(id) + ".off"));
      const Labeling l = readLabels(fs::path(out.toStdString()) / (std::string(id) + ".json"), m);
      QCOMPARE(l.names, (std::vector<std::string>{"glass", "part1"}));
      QCOMPARE(l.faceLabels, readLabels(m_set / (std::string(id) + "_labels.txt"), m).faceLabels);
      // The result folder itself is untouched.
      QCOMPARE(readLabels(res / (std::string(id) + ".json"), m).names, (std::vector<std::string>{"part0", "part1"}));
    }
    QVERIFY(named->nameButton());
    // In the truth's colours the legend shows the truth's names: nothing to name there.
    w.showSetOverview(setPath(), resPath, true);
    QVERIFY(shown.wait(60000));
    auto* matched = qobject_cast<app::SetOverviewDialog*>(shown.at(2).at(0).value<QDialog*>());
    QVERIFY(matched && !matched->nameButton());
    // Own labels only: no result, nothing to name.
    w.showSetOverview(setPath());
    QVERIFY(shown.wait(60000));
    QVERIFY(!qobject_cast<app::SetOverviewDialog*>(shown.at(3).at(0).value<QDialog*>())->nameButton());
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 30000);
  }

  // Tools > Remove small pieces in every shape: the dialog's sources and default output folders, its
  // refusal of folders that would lose files, then a result with specks cleaned into a new folder that
  // becomes the last result and opens in the overview; through the menu, a second pass changes nothing.
  void removingSmallPiecesInEveryShape() {
    const fs::path res = newFolder("specked");
    std::vector<int> truth46;
    int specks = 0;
    for (const char* id : {"46", "47"}) {
      const Mesh m = readMesh(m_set / (std::string(id) + ".off"));
      Labeling l = readLabels(m_set / (std::string(id) + "_labels.txt"), m);
      if (std::string(id) == "46") {
        truth46 = l.faceLabels;
        for (int f : test::speckSites(m, l.faceLabels, 12, 5)) {
          l.faceLabels[f] = (l.faceLabels[f] + 1) % l.numLabels();
          ++specks;
        }
      }
      writeLabels(res / (std::string(id) + ".json"), m, l);
    }
    QCOMPARE(specks, 12);
    const QString resPath = QString::fromStdString(res.string());
    {
      app::FolderSmallPiecesDialog d(setPath(), resPath, 0.1, true);
      QCOMPARE(d.labelsFolder(), resPath);  // the last result first
      QCOMPARE(d.outputFolder(), resPath + "_clean");
      d.sourceBox()->setCurrentIndex(0);
      QVERIFY(d.labelsFolder().isEmpty());
      QCOMPARE(d.outputFolder(), setPath() + "_clean");
      d.outputBox()->setText(setPath());
      d.accept();
      QVERIFY2(d.problemText().contains("folder of the meshes"), qPrintable(d.problemText()));
      QCOMPARE(d.result(), int(QDialog::Rejected));
      d.sourceBox()->setCurrentIndex(1);
      QCOMPARE(d.outputFolder(), setPath());  // typed by the user: kept
      d.outputBox()->setText(resPath + "/");
      d.accept();
      QVERIFY2(d.problemText().contains("is the result folder"), qPrintable(d.problemText()));
      d.outputBox()->setText(resPath + "_elsewhere");
      d.accept();
      QVERIFY(d.problemText().isEmpty());
      QCOMPARE(d.result(), int(QDialog::Accepted));
    }
    app::MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w, 20000));
    QSignalSpy shown(&w, &app::MainWindow::overviewShown);
    const QString out = resPath + "_clean";
    w.removeSmallPiecesInFolder(setPath(), resPath, out, 1.0, true);
    QVERIFY(shown.wait(60000));
    QVERIFY2(w.lastCleanupSummary().startsWith("Removed 12 small pieces (under 1% of the surface) in 1 of 2 shapes"),
             qPrintable(w.lastCleanupSummary()));
    // 52 and broken.off have no result there: not part of the run, not skipped.
    QVERIFY2(!w.lastCleanupSummary().contains("Skipped"), qPrintable(w.lastCleanupSummary()));
    QCOMPARE(w.lastCosegFolder(), out);
    auto* overview = qobject_cast<app::SetOverviewDialog*>(shown.at(0).at(0).value<QDialog*>());
    QVERIFY(overview);
    QVERIFY(tileNamed(overview->sheet(), "46") && tileNamed(overview->sheet(), "46")->labelled);
    const Mesh m46 = readMesh(m_set / "46.off");
    QCOMPARE(readLabels(fs::path(out.toStdString()) / "46.json", m46).faceLabels, truth46);
    QVERIFY(readLabels(res / "46.json", m46).faceLabels != truth46);  // the result read stays as it was
    // The output over the result: refused by core, nothing becomes the last result.
    w.removeSmallPiecesInFolder(setPath(), resPath, resPath, 1.0, true);
    QTRY_VERIFY_WITH_TIMEOUT(w.lastCleanupSummary().contains("labels folder"), 30000);
    QCOMPARE(w.lastCosegFolder(), out);
    // Through the menu with the open shape's folder: the dialog offers the last result (the cleaned one).
    w.openMeshNow(QString::fromStdString((m_set / "46.off").string()));
    QAction* action = nullptr;
    for (QAction* a : w.findChildren<QAction*>())
      if (a->text().contains("Remove small pieces in &every shape")) action = a;
    QVERIFY(action);
    QString offered;
    QTimer::singleShot(0, &w, [&] {
      QTRY_VERIFY(qobject_cast<app::FolderSmallPiecesDialog*>(QApplication::activeModalWidget()));
      auto* d = qobject_cast<app::FolderSmallPiecesDialog*>(QApplication::activeModalWidget());
      offered = d->labelsFolder();
      d->shareBox()->setValue(1.0);
      d->accept();
    });
    action->trigger();
    QCOMPARE(offered, out);
    QVERIFY(shown.wait(60000));
    QVERIFY2(w.lastCleanupSummary().startsWith("Removed 0 small pieces (under 1% of the surface) in 0 of 2 shapes"),
             qPrintable(w.lastCleanupSummary()));
    QCOMPARE(w.lastCosegFolder(), out + "_clean");
  }

  // Tools > Consensus of label folders: the truth beside the meshes and two folders where 46's labels are grown and
  // shrunk by two rings (47 has them in one folder only): the consensus gives 46 its truth back, into a new folder
  // that becomes the last result and opens in the overview; the dialog refuses an output over an input.
  void consensusOfLabelFolders() {
    const fs::path grown = newFolder("grown"), shrunk = newFolder("shrunk");
    const Mesh m46 = readMesh(m_set / "46.off"), m47 = readMesh(m_set / "47.off");
    const Labeling truth46 = readLabels(m_set / "46_labels.txt", m46);
    LabelGrowthOptions two;
    two.rings = 2;
    Labeling g = truth46, sh = truth46;
    g.faceLabels = growLabel(m46, truth46.faceLabels, 0, two).labels;
    sh.faceLabels = shrinkLabel(m46, truth46.faceLabels, 0, two).labels;
    writeLabels(grown / "46.json", m46, g);
    writeLabels(shrunk / "46.json", m46, sh);
    writeLabels(grown / "47.json", m47, readLabels(m_set / "47_labels.txt", m47));
    const QString gp = QString::fromStdString(grown.string()), sp = QString::fromStdString(shrunk.string());
    {
      app::ConsensusDialog d(setPath());
      auto* ok = d.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
      QVERIFY(d.includeOpen());
      QVERIFY(!ok->isEnabled());
      d.addFiles({gp, sp});
      QVERIFY(ok->isEnabled());
      QCOMPARE(d.outputFolder(), setPath() + "_consensus");
      d.outputBox()->setText(gp);
      d.accept();
      QVERIFY2(d.problemText().contains("is the result folder"), qPrintable(d.problemText()));
      QCOMPARE(d.result(), int(QDialog::Rejected));
      d.outputBox()->setText(setPath());
      d.accept();
      QVERIFY2(d.problemText().contains("folder of the meshes"), qPrintable(d.problemText()));
      d.outputBox()->setText(setPath() + "_consensus");
      d.accept();
      QVERIFY(d.problemText().isEmpty());
      QCOMPARE(d.result(), int(QDialog::Accepted));
    }
    app::MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w, 20000));
    QSignalSpy shown(&w, &app::MainWindow::overviewShown);
    const QString out = setPath() + "_consensus";
    w.consensusOfFolders(setPath(), {setPath(), gp, sp}, out);
    QVERIFY(shown.wait(60000));
    const QString summary = w.lastConsensusSummary();
    QVERIFY2(summary.startsWith("Consensus of 3 folders for 2 shapes") && summary.contains("matched by name") &&
                 summary.contains("the files beside the meshes 100.0%"),
             qPrintable(summary));
    QVERIFY2(summary.contains("52") && summary.contains("broken"), qPrintable(summary));  // skipped, with reasons
    QCOMPARE(w.lastCosegFolder(), out);
    const Labeling back = readLabels(fs::path(out.toStdString()) / "46.json", m46);
    for (int f = 0; f < m46.numFaces(); ++f)
      QCOMPARE(back.names[static_cast<std::size_t>(back.faceLabels[f])],
               truth46.names[static_cast<std::size_t>(truth46.faceLabels[f])]);
    auto* overview = qobject_cast<app::SetOverviewDialog*>(shown.at(0).at(0).value<QDialog*>());
    QVERIFY(overview && tileNamed(overview->sheet(), "46") && tileNamed(overview->sheet(), "46")->labelled);
    QCOMPARE(readLabels(grown / "46.json", m46).faceLabels, g.faceLabels);  // the inputs stay
    // One folder only: refused by core, nothing becomes the last result.
    w.consensusOfFolders(setPath(), {gp}, out + "2");
    QTRY_VERIFY_WITH_TIMEOUT(w.lastConsensusSummary().contains("at least two"), 30000);
    QCOMPARE(w.lastCosegFolder(), out);
    QVERIFY(!fs::exists(fs::path((out + "2").toStdString())));
  }

  void cosegOverARangeOfL() {
    // Tools > Co-segment dataset with "try every L up to": L = 2..3 on the set (46 and 47 labelled, 52
    // without labels, broken.off unreadable): one folder per L with the CLI's files, the table with the
    // agreement of the two labelled shapes, and "Show overview" on a row opens that L's result.
    app::MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w, 20000));
    QSignalSpy swept(&w, &app::MainWindow::sweepShown);
    QSignalSpy shown(&w, &app::MainWindow::overviewShown);
    const QString out = m_dir.path() + "/sweep";
    w.startCosegmentation({setPath(), 2, out, false, false, 3});
    QVERIFY(swept.wait(120000));
    auto* dialog = qobject_cast<app::CosegSweepDialog*>(swept.at(0).at(0).value<QDialog*>());
    QVERIFY(dialog);
    QCOMPARE(dialog->table()->rowCount(), 2);
    QCOMPARE(dialog->table()->item(1, 0)->text(), QString("3"));
    QCOMPARE(static_cast<int>(dialog->sweep().runs.size()), 2);
    for (const auto& run : dialog->sweep().runs) {
      QCOMPARE(run.scored, 2);  // 46 and 47 have label files
      QVERIFY(run.refinedAgreement > 0.0 && run.refinedAgreement <= 1.0);
      QVERIFY(fs::exists(run.folder / "report.json") && fs::exists(run.folder / "46.json"));
      QVERIFY(!fs::exists(run.folder / "broken.json"));
    }
    QVERIFY2(dialog->table()->item(0, 4)->text().contains("(2 shapes)"),
             qPrintable(dialog->table()->item(0, 4)->text()));
    QVERIFY(fs::exists(fs::path(out.toStdString()) / "sweep.json"));
    QCOMPARE(w.lastCosegFolder(), out + "/L2");
    dialog->table()->selectRow(1);
    dialog->overviewButton()->click();
    QVERIFY(shown.wait(60000));
    QCOMPARE(w.lastCosegFolder(), out + "/L3");
    auto* overview = qobject_cast<app::SetOverviewDialog*>(shown.at(0).at(0).value<QDialog*>());
    QVERIFY2(overview && overview->sheet().labelsSource.contains("L3"), qPrintable(overview->sheet().labelsSource));
    QCOMPARE(overview->sheet().vocabulary, (std::vector<std::string>{"part0", "part1", "part2"}));
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 30000);
    // Cancelled right after the start: no table, no sweep.json, the last result stays the chosen one.
    const QString cancelled = m_dir.path() + "/sweep_cancelled";
    w.startCosegmentation({setPath(), 2, cancelled, false, false, 4});
    w.jobs()->cancel(QStringLiteral("co-segment"));
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy(), 60000);
    QCOMPARE(swept.count(), 1);
    QVERIFY(!fs::exists(fs::path(cancelled.toStdString()) / "sweep.json"));
    QCOMPARE(w.lastCosegFolder(), out + "/L3");
  }

  void exportingTheWholeSet() {
    // File > Export segmented set: 46 and 47 from their own label files (52 has none, broken does not
    // read and has none: both left out); then from a result folder with 52 only.
    app::MainWindow w;
    const QString own = m_dir.path() + "/export_own", fromResult = m_dir.path() + "/export_result";
    w.exportSegmentedSet(setPath(), {}, own, 2);  // one file per label
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy() && !w.lastExportSummary().isEmpty(), 30000);
    QVERIFY2(w.lastExportSummary().startsWith("Exported 2 shapes (4 files)"), qPrintable(w.lastExportSummary()));
    QVERIFY(QFile::exists(own + "/46_lens.ply") && QFile::exists(own + "/47_skeleton.ply"));
    const fs::path res = newFolder("export_src");
    writeResult(res, "52", {"left", "right"}, [](const Mesh& m, int f) { return m.faceCentroids()(f, 0) < 0 ? 0 : 1; });
    w.exportSegmentedSet(setPath(), QString::fromStdString(res.string()), fromResult, 0);  // whole, PLY
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy() && w.lastExportSummary().contains("export_result"), 30000);
    QVERIFY2(w.lastExportSummary().startsWith("Exported 1 shapes (1 files)"), qPrintable(w.lastExportSummary()));
    QCOMPARE(readMesh(fs::path(fromResult.toStdString()) / "52.ply").numFaces(), readMesh(m_set / "52.off").numFaces());
    // Into the shapes folder: refused, with the reason.
    w.exportSegmentedSet(setPath(), {}, setPath(), 2);
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy() && w.lastExportSummary().contains("input folder"), 30000);
    QVERIFY(!QFile::exists(setPath() + "/46_lens.ply"));
  }

  void pointCloudsOfTheWholeSet() {
    // File > Export labelled points of the set: 46 and 47 have labels (52 none, broken does not read). Tools >
    // Label every shape from its points then labels 46 and 47 back from them; 52 has no points.
    app::MainWindow w;
    const QString pts = m_dir.path() + "/set_points", back = m_dir.path() + "/set_from_points";
    w.exportLabelledPointsOfSet(setPath(), {}, pts, 3000, "ply");
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy() && w.lastExportSummary().contains("set_points"), 30000);
    QVERIFY2(w.lastExportSummary().startsWith("Sampled 2 shapes (3000 points each, 2 files)"),
             qPrintable(w.lastExportSummary()));
    const fs::path ptsDir(pts.toStdString());
    QCOMPARE(readLabelledPoints(ptsDir / "46.ply").numPoints(), 3000);
    QVERIFY(!fs::exists(ptsDir / "52.ply"));
    QSignalSpy shown(&w, &app::MainWindow::overviewShown);
    w.labelSetFromPoints(setPath(), pts, back);
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy() && !w.lastPointsSummary().isEmpty(), 30000);
    QVERIFY2(w.lastPointsSummary().startsWith("Labelled 2 of 4 shapes from their points"),
             qPrintable(w.lastPointsSummary()));
    QVERIFY2(w.lastPointsSummary().contains("52: ") && w.lastPointsSummary().contains("broken: "),
             qPrintable(w.lastPointsSummary()));
    QCOMPARE(w.lastCosegFolder(), back);
    QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 1, 30000);  // the overview of the labels read back
    for (const char* id : {"46", "47"}) {
      const Mesh m = readMesh(m_set / (std::string(id) + ".off"));
      const Labeling truth = readLabels(m_set / (std::string(id) + "_labels.txt"), m);
      const Labeling got = readLabels(fs::path(back.toStdString()) / (std::string(id) + ".json"), m);
      QCOMPARE(got.names, truth.names);  // the PLY's comments carry the names
      double agree = 0, total = 0;
      for (int f = 0; f < m.numFaces(); ++f) {
        total += m.faceAreas()[f];
        if (got.faceLabels[f] == truth.faceLabels[f]) agree += m.faceAreas()[f];
      }
      QVERIFY2(agree / total > 0.95, qPrintable(QString("%1: %2").arg(id).arg(agree / total)));
    }
    // ShapeNet part's form, .pts with a .seg beside it, is found by name too.
    const QString ptsForm = m_dir.path() + "/set_points_pts";
    w.exportLabelledPointsOfSet(setPath(), {}, ptsForm, 500, "pts");
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy() && w.lastExportSummary().contains("set_points_pts"), 30000);
    QVERIFY2(w.lastExportSummary().startsWith("Sampled 2 shapes (500 points each, 4 files)"),
             qPrintable(w.lastExportSummary()));
    QVERIFY(QFile::exists(ptsForm + "/46.pts") && QFile::exists(ptsForm + "/46.seg"));
    // Into the shapes folder, or from a folder without points: refused with the reason, nothing written.
    w.labelSetFromPoints(setPath(), pts, setPath());
    QTRY_VERIFY_WITH_TIMEOUT(
        !w.jobs()->isBusy() && w.lastPointsSummary().startsWith("Label every shape from its points: "), 30000);
    QVERIFY(!QFile::exists(setPath() + "/46.json"));
    const QString none = m_dir.path() + "/from_nothing";
    w.labelSetFromPoints(setPath(), QString::fromStdString(newFolder("no_points").string()), none);
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy() && w.lastPointsSummary().contains("no_points"), 30000);
    QVERIFY2(w.lastPointsSummary().contains("No mesh of"), qPrintable(w.lastPointsSummary()));
    QVERIFY(!QFile::exists(none));
    QCOMPARE(w.lastCosegFolder(), back);  // a failed run leaves the last result as it was
    w.exportLabelledPointsOfSet(setPath(), {}, setPath(), 100, "ply");
    QTRY_VERIFY_WITH_TIMEOUT(!w.jobs()->isBusy() && w.lastExportSummary().startsWith("Export labelled points"), 30000);
    QVERIFY(!QFile::exists(setPath() + "/46.ply"));
  }

  void contactSheetProgram() {
    auto run = [&](const QStringList& args, QByteArray* out = nullptr, QByteArray* err = nullptr) {
      QProcess p;
      QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
      env.insert("XDG_CONFIG_HOME", m_dir.path() + "/config");
      env.insert("XDG_CACHE_HOME", m_dir.path() + "/cache");
      env.insert("XDG_RUNTIME_DIR", m_dir.path() + "/runtime");
      env.insert("PARTSCOPE_NO_DIALOGS", "1");
      p.setProcessEnvironment(env);
      p.start(QStringLiteral(PARTSCOPE_GUI_EXE), args);
      if (!p.waitForFinished(120000)) return -1;
      if (out) *out = p.readAllStandardOutput();
      if (err) *err = p.readAllStandardError();
      return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    };
    const QString png = m_dir.path() + "/program.png";
    QByteArray out, err;
    QCOMPARE(run({"--contact-sheet", png, setPath(), "--columns", "2", "--tile", "64"}, &out, &err), 0);
    QVERIFY2(out.contains("(4 shapes, 2 with labels; label files beside the meshes)"), out.constData());
    QVERIFY2(out.contains("broken: ") && out.contains("52: no labels"), out.constData());
    QCOMPARE(QImage(png).width(), 320);
    // Refused before anything is written: not a PNG name, a labels folder that is not there, a
    // file as the folder, options without --contact-sheet.
    const QString txt = m_dir.path() + "/sheet.txt";
    QCOMPARE(run({"--contact-sheet", txt, setPath()}, &out, &err), 1);
    QVERIFY2(err.contains("must end in .png"), err.constData());
    QVERIFY(!QFileInfo::exists(txt));
    QCOMPARE(run({"--contact-sheet", png, setPath(), "--labels-from", m_dir.path() + "/nowhere"}, &out, &err), 1);
    QVERIFY2(err.contains("nowhere is not a folder"), err.constData());
    QCOMPARE(run({"--contact-sheet", png, setPath() + "/46.off"}, &out, &err), 1);
    QVERIFY2(err.contains("is not a folder"), err.constData());
    QCOMPARE(run({"--contact-sheet", png, setPath(), "--match-truth"}, &out, &err), 1);
    QVERIFY2(err.contains("--match-truth goes with --labels-from"), err.constData());
    QCOMPARE(run({"--columns", "3"}, &out, &err), 2);
    QVERIFY2(err.contains("go with --contact-sheet"), err.constData());
  }
};

QTEST_MAIN(TestSetOverview)
#include "test_set_overview.moc"
