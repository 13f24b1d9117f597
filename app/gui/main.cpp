// partscope [mesh-or-folder]            the annotation application
// partscope --bench MESH [--faces N] [--brush-faces N]  GUI benchmark (brush, fill, open-to-first-frame, orbit)
// partscope --screenshot OUT.png [MESH] [--bilateral FROM,TO] [--mirror-plane]  open, render one frame, write it, quit
// partscope --contact-sheet OUT.png FOLDER [--labels-from DIR [--match-truth]] [--columns N] [--tile PX]
//                                      every shape of FOLDER in its label colours, one PNG grid, quit
// partscope --autosave-seconds N       autosave period (default 30)
// partscope --recover ask|yes|no       answer to "recover unsaved labels?" (default: ask)
// Test-only (hidden from --help; used by tests/app/test_crash_recovery): --test-paint FIRST-LAST=NAME
// paints faces FIRST..LAST with label NAME after the mesh opened; --test-write-labels OUT writes the
// labels as they are after opening (and recovery) to OUT and quits.
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QTimer>
#include <cstdio>

#include <QRegularExpression>

#include "bench.h"
#include "job_runner.h"
#include "label_document.h"
#include "main_window.h"
#include "mesh/labels.h"
#include "mesh_view.h"
#include "set_overview.h"

namespace {
// The mesh shown when none is given: the first example, else the shared Octopus.
QString defaultMesh() {
  for (const QString& dir : {QDir::currentPath() + "/examples", QString(PARTSCOPE_SOURCE_DIR) + "/examples"}) {
    const QStringList offs = QDir(dir).entryList({"*.off", "*.ply", "*.obj"}, QDir::Files, QDir::Name);
    if (!offs.isEmpty()) return dir + "/" + offs.first();
  }
  const QString shared = QString(PARTSCOPE_SOURCE_DIR) + "/../shared/data/labeledDb/Octopus/125.off";
  return QFileInfo::exists(shared) ? shared : QString();
}
}  // namespace

int main(int argc, char** argv) {
  partscope::widgets::VtkViewport::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setApplicationName("PartScope");
  QApplication::setOrganizationName("PartScope");
  QCommandLineParser parser;
  parser.setApplicationDescription("PartScope: per-face part labelling of triangle meshes");
  parser.addHelpOption();
  parser.addPositionalArgument("path", "mesh file or folder of meshes");
  QCommandLineOption bench("bench", "run the GUI benchmark on MESH and print figures", "MESH");
  QCommandLineOption faces("faces", "benchmark: face count of the large (subdivided) mesh", "N", "1000000");
  QCommandLineOption brushFaces("brush-faces", "benchmark: face count of the brush/fill mesh", "N", "100000");
  QCommandLineOption shot("screenshot", "render the mesh, write a PNG and quit", "OUT");
  QCommandLineOption mirrorPlane("mirror-plane",
                                 "with --screenshot: draw the mesh's mirror plane (Edit > Mirror painting's plane)");
  QCommandLineOption bilateral("bilateral", "with --screenshot: colour by the bilateral map from face FROM to face TO",
                               "FROM,TO");
  QCommandLineOption sheet("contact-sheet",
                           "render every shape of the folder given as path in its label colours into one PNG grid "
                           "(names, legend) and quit",
                           "OUT.png");
  QCommandLineOption labelsFrom("labels-from",
                                "with --contact-sheet: each shape's labels by name from this folder (the output of "
                                "coseg or label DIR) instead of beside the meshes",
                                "DIR");
  QCommandLineOption matchTruth("match-truth",
                                "with --labels-from: the result in the colours of the label files beside the meshes "
                                "(each result label renamed to its matched part), with each shape's agreement");
  QCommandLineOption columns("columns", "with --contact-sheet: shapes a row (default 5)", "N", "5");
  QCommandLineOption tile("tile", "with --contact-sheet: tile size in pixels (default 240)", "PX", "240");
  QCommandLineOption autosave("autosave-seconds", "autosave unsaved labels every N seconds (default 30)", "N", "30");
  QCommandLineOption recover("recover", "answer to 'recover unsaved labels?': ask, yes or no", "ANSWER", "ask");
  QCommandLineOption testPaint("test-paint", "test only: paint faces FIRST-LAST with label NAME", "FIRST-LAST=NAME");
  testPaint.setFlags(QCommandLineOption::HiddenFromHelp);
  QCommandLineOption testWrite("test-write-labels", "test only: write the labels after opening and quit", "OUT");
  testWrite.setFlags(QCommandLineOption::HiddenFromHelp);
  parser.addOptions({bench, faces, brushFaces, shot, bilateral, mirrorPlane, sheet, labelsFrom, matchTruth, columns,
                     tile, autosave, recover, testPaint, testWrite});
  parser.process(app);
  auto usageError = [](const QString& message) {
    std::fprintf(stderr, "partscope: %s\n", qPrintable(message));
    return 2;
  };
  bool okSeconds = false;
  const int autosaveSeconds = parser.value(autosave).toInt(&okSeconds);
  if (!okSeconds || autosaveSeconds < 1)
    return usageError("--autosave-seconds needs a whole number of seconds >= 1, not '" + parser.value(autosave) + "'");
  const QString answer = parser.value(recover).toLower();
  if (answer != "ask" && answer != "yes" && answer != "no")
    return usageError("--recover must be ask, yes or no, not '" + parser.value(recover) + "'");
  const QRegularExpressionMatch paint = QRegularExpression("^(\\d+)-(\\d+)=(.+)$").match(parser.value(testPaint));
  if (parser.isSet(testPaint) && !paint.hasMatch())
    return usageError("--test-paint needs FIRST-LAST=NAME, not '" + parser.value(testPaint) + "'");

  const QRegularExpressionMatch pair = QRegularExpression("^(\\d+),(\\d+)$").match(parser.value(bilateral));
  if (parser.isSet(bilateral) && (!pair.hasMatch() || !parser.isSet(shot)))
    return usageError("--bilateral needs FROM,TO (two face ids) and --screenshot, not '" + parser.value(bilateral) +
                      "'");

  if ((parser.isSet(labelsFrom) || parser.isSet(matchTruth) || parser.isSet(columns) || parser.isSet(tile)) &&
      !parser.isSet(sheet))
    return usageError("--labels-from, --match-truth, --columns and --tile go with --contact-sheet");
  if (parser.isSet(sheet)) {
    if (parser.positionalArguments().size() != 1)
      return usageError("--contact-sheet OUT.png needs one folder of shapes");
    bool okColumns = false, okTile = false;
    const int nColumns = parser.value(columns).toInt(&okColumns), tilePx = parser.value(tile).toInt(&okTile);
    if (!okColumns || !okTile) return usageError("--columns and --tile need whole numbers");
    return partscope::app::runContactSheet(parser.positionalArguments().front(), parser.value(labelsFrom),
                                           parser.isSet(matchTruth), parser.value(sheet), nColumns, tilePx);
  }
  if (parser.isSet(bench))
    return partscope::app::runGuiBench(parser.value(bench), parser.value(faces).toInt(),
                                       parser.value(brushFaces).toInt());

  partscope::app::MainWindow window;
  window.setAutosaveInterval(autosaveSeconds);
  using Recovery = partscope::app::MainWindow::RecoveryPolicy;
  window.setRecoveryPolicy(answer == "yes" ? Recovery::Yes : answer == "no" ? Recovery::No : Recovery::Ask);
  window.show();
  if (parser.isSet(testPaint) || parser.isSet(testWrite)) {
    // Once, after the first mesh opened (and the recovery question was answered).
    QObject::connect(
        &window, &partscope::app::MainWindow::meshOpened, &window,
        [&] {
          partscope::app::LabelDocument* doc = window.document();
          try {
            if (paint.hasMatch()) {
              const QString name = paint.captured(3);
              int label = doc->findLabel(name);
              if (label < 0) label = doc->addLabel(name);
              std::vector<int> faces;
              for (int f = paint.captured(1).toInt(); f <= paint.captured(2).toInt(); ++f) faces.push_back(f);
              doc->paintFaces(faces, label, "Test paint");
              std::printf("painted %zu faces with '%s'\n", faces.size(), qPrintable(name));
              std::fflush(stdout);
            }
            if (parser.isSet(testWrite)) {
              partscope::writeLabels(parser.value(testWrite).toStdString(), *doc->mesh(), doc->labeling());
              app.exit(0);
            }
          } catch (const std::exception& e) {
            std::fprintf(stderr, "partscope: %s\n", e.what());
            app.exit(1);
          }
        },
        Qt::SingleShotConnection);
  }
  const QString path = parser.positionalArguments().value(0, defaultMesh());
  if (parser.isSet(shot)) {
    try {
      window.openMeshNow(path);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "partscope: %s\n", e.what());
      return 1;
    }
    if (parser.isSet(bilateral)) {
      if (!window.showBilateralMap(pair.captured(1).toInt(), pair.captured(2).toInt())) {
        std::fprintf(stderr, "partscope: --bilateral: face ids out of range or equal\n");
        return 1;
      }
      // The map is a job: wait for it (the event loop runs in the wait).
      while (window.jobs()->isBusy()) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 50);
    }
    if (parser.isSet(mirrorPlane)) {
      window.setMirrorPainting(true);
      while (window.jobs()->isBusy()) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 50);
      QCoreApplication::processEvents();  // the job's result is delivered by a queued call
      if (!window.mirrorPainting()) {
        std::fprintf(stderr, "partscope: --mirror-plane: no plane for %s\n", qPrintable(path));
        return 1;
      }
    }
    QTimer::singleShot(200, &app, [&] {
      const bool ok = window.view()->saveScreenshot(parser.value(shot));
      std::printf("%s %s\n", ok ? "wrote" : "cannot write", qPrintable(parser.value(shot)));
      app.exit(ok ? 0 : 1);
    });
    return app.exec();
  }
  if (!path.isEmpty()) window.openPath(path);
  return app.exec();
}
