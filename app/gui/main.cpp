// partscope [mesh-or-folder]            the annotation application
// partscope --bench MESH [--faces N] [--brush-faces N]  GUI benchmark (brush, fill, open-to-first-frame, orbit)
// partscope --screenshot OUT.png [MESH] open, render one frame, write it, quit
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QTimer>
#include <cstdio>

#include "bench.h"
#include "label_document.h"
#include "main_window.h"
#include "mesh_view.h"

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
  parser.addOptions({bench, faces, brushFaces, shot});
  parser.process(app);

  if (parser.isSet(bench)) return partscope::app::runGuiBench(parser.value(bench), parser.value(faces).toInt(), parser.value(brushFaces).toInt());

  partscope::app::MainWindow window;
  window.show();
  const QString path = parser.positionalArguments().value(0, defaultMesh());
  if (parser.isSet(shot)) {
    try {
      window.openMeshNow(path);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "partscope: %s\n", e.what());
      return 1;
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
