#include "main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <functional>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QCursor>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMimeData>
#include <QUrl>
#include <algorithm>
#include <array>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QStandardPaths>
#include <chrono>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QRegularExpression>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QTableView>
#include <QTextBrowser>
#include <QVBoxLayout>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>

#include <limits>
#include "dataset_model.h"
#include "job_runner.h"
#include "label_document.h"
#include "descriptors/face_descriptors.h"
#include "eval/label_comparison.h"
#include "eval/result_folder.h"
#include "geometry/shape_diameter.h"
#include "methods/coseg/coseg.h"
#include "methods/coseg/coseg_output.h"
#include "methods/partial/bilateral.h"
#include "methods/supervised/correspond.h"
#include "methods/supervised/supervised.h"
#include "methods/supervised/train_folders.h"
#include "label_palette.h"
#include "mesh/boundary_smoothing.h"
#include "mesh/export.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh/shape_set.h"
#include "set_overview.h"
#include "coseg_sweep_dialog.h"
#include "mesh_view.h"
#include "tool_controller.h"
#include "util/atomic_file.h"
#include "util/errors.h"

#include <OpenMesh/Core/System/config.h>
#include <vtkVersion.h>

namespace partscope::app {

namespace {
// The user's cache folder for one kind of cached result ("descriptors", "coseg").
std::filesystem::path userCacheFolder(const char* kind) {
  return std::filesystem::path(
      (QStandardPaths::writableLocation(QStandardPaths::CacheLocation) + "/" + kind).toStdU16String());
}
}  // namespace

namespace {
// Reads a mesh and its labels (worker thread) and warms the caches the tools need.
LabelDocument::LoadedMesh readMeshAndLabels(const QString& path, const RunControl& control) {
  control.checkpoint(0, 2, "reading mesh and labels");
  LabelDocument::LoadedMesh out = LabelDocument::loadMesh(path);
  control.checkpoint(1, 2, "face adjacency");
  out.mesh->adjacency();
  out.mesh->faceComponents();
  control.checkpoint(2, 2, "done");
  return out;
}

// A job whose errors are part of its result: {report, error} instead of a failed job (the runner's
// failure signal opens a modal message box; the folder commands below report in the status line).
template <typename Report>
struct Reported {
  Report report;
  QString error;  // empty = the work succeeded
};
template <typename Report>
std::any reportedWork(const std::function<Report()>& work) {
  auto r = std::make_shared<Reported<Report>>();
  try {
    r->report = work();
  } catch (const Cancelled&) {
    throw;
  } catch (const std::exception& e) {
    r->error = QString::fromUtf8(e.what());
  }
  return std::any(std::shared_ptr<const Reported<Report>>(std::move(r)));
}
template <typename Report>
std::shared_ptr<const Reported<Report>> reportedResult(std::any result) {
  return std::any_cast<std::shared_ptr<const Reported<Report>>>(std::move(result));
}
// ". Skipped: a: why; b: why", or empty.
QString skippedText(const std::vector<std::pair<std::string, std::string>>& skipped) {
  QStringList parts;
  for (const auto& [name, why] : skipped) parts << QString::fromStdString(name + ": " + why);
  return parts.isEmpty() ? QString() : QObject::tr(". Skipped: ") + parts.join(QStringLiteral("; "));
}
// The shapes of a Co-segment dataset run (worker thread), never written into their own folder. Label
// files are needed only as guided examples; otherwise they are only compared with, so an unreadable one
// does not keep its shape out. Throws InvalidInput (out is the folder, no meshes), IoError (not a folder).
ShapeSet loadCosegFolder(const std::filesystem::path& folder, const std::filesystem::path& out, bool guided,
                         const RunControl& control) {
  requireOutputOutsideFolder(folder, out, "co-segment dataset");
  ShapeSetOptions so;
  so.badLabelsSkipShape = guided;
  ShapeSet set = loadShapeSet(folder, so, control);
  if (set.shapes.empty()) throw InvalidInput("no mesh files in " + folder.string());
  return set;
}
// The export choice `mode` (an index into MainWindow::exportModes()) as options.
ExportOptions exportOptionsFor(int mode) {
  ExportOptions o;
  o.mode = mode <= 1 ? ExportMode::Whole : (mode == 2 ? ExportMode::PerLabel : ExportMode::PerSegment);
  o.format = mode == 1 ? MeshFormat::Obj : MeshFormat::Ply;
  return o;
}
}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setAcceptDrops(true);
  setWindowTitle("PartScope");
  resize(1200, 800);
  m_doc = new LabelDocument(this);
  m_view = new widgets::MeshView(this);
  setCentralWidget(m_view);
  m_tools = new ToolController(m_view, m_doc, this);
  m_jobs = new JobRunner(this);

  m_palette = new LabelPalette(m_doc, this);
  auto* paletteDock = new QDockWidget(tr("Labels"), this);
  paletteDock->setObjectName("labels");
  paletteDock->setWidget(m_palette);
  addDockWidget(Qt::RightDockWidgetArea, paletteDock);
  connect(m_palette, &LabelPalette::currentLabelChanged, m_tools, &ToolController::setCurrentLabel);

  m_dataset = new DatasetModel(this);
  m_datasetView = new QTableView(this);
  m_datasetView->setModel(m_dataset);
  m_datasetView->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_datasetView->setSelectionMode(QAbstractItemView::SingleSelection);
  m_datasetView->horizontalHeader()->setStretchLastSection(true);
  m_datasetView->verticalHeader()->hide();
  auto* datasetDock = new QDockWidget(tr("Dataset"), this);
  datasetDock->setObjectName("dataset");
  datasetDock->setWidget(m_datasetView);
  addDockWidget(Qt::LeftDockWidgetArea, datasetDock);
  resizeDocks({datasetDock, paletteDock}, {230, 230}, Qt::Horizontal);
  connect(m_datasetView, &QTableView::activated, this, [this](const QModelIndex& i) {
    if (maybeSave()) openMeshInBackground(m_dataset->meshPath(i.row()));
  });

  // Document -> view.
  connect(m_doc, &LabelDocument::meshReset, this, [this] {
    m_view->setMesh(m_doc->mesh());
    m_view->setLabels(m_doc->faceLabels(), m_doc->labeling().colours);
    updateTitle();
    if (m_sdfAction && m_sdfAction->isChecked()) startShapeDiameter();
    if (m_areaAction && m_areaAction->isChecked()) showFaceAreas();  // the new mesh's areas
    if (m_dihedralAction && m_dihedralAction->isChecked()) showDihedral();
    // Picks and the bilateral map belong to the previous mesh.
    m_pickedFace = m_previousPickedFace = -1;
    if (m_bilateralAction && m_bilateralAction->isChecked()) m_bilateralAction->setChecked(false);
  });
  connect(m_doc, &LabelDocument::facesChanged, this, [this](const std::vector<int>& faces) {
    m_view->updateFaceLabels(faces, m_doc->faceLabels(), m_doc->labeling().colours);
  });
  connect(m_doc, &LabelDocument::labelingChanged, this,
          [this] { m_view->setLabels(m_doc->faceLabels(), m_doc->labeling().colours); });
  connect(m_doc, &LabelDocument::modifiedChanged, this, [this] { updateTitle(); });
  connect(m_tools, &ToolController::picked, this, [this](int face, int label, double area) {
    if (face >= 0 && face != m_pickedFace) m_previousPickedFace = m_pickedFace;
    m_pickedFace = face;
    if (face < 0) {
      m_statusText->setText(tr("background"));
      return;
    }
    const QString name = label >= 0 ? QString::fromStdString(m_doc->labeling().names[static_cast<std::size_t>(label)])
                                    : tr("unlabelled");
    QString text = tr("face %1   label %2 (%3)   area %4").arg(face).arg(label).arg(name).arg(area, 0, 'g', 6);
    // Descriptor values computed for this mesh (the SDF once View > SDF has run on it).
    if (m_sdfMesh && m_sdfMesh == m_doc->mesh() && static_cast<std::size_t>(face) < m_sdf.size()) {
      const std::size_t f = static_cast<std::size_t>(face);
      text += tr("   SDF %1 (normalised %2)").arg(m_sdf[f], 0, 'g', 5).arg(m_sdfNormalised[f], 0, 'f', 3);
    }
    m_statusText->setText(text);
  });
  connect(m_tools, &ToolController::message, this, [this](const QString& m) { m_statusText->setText(m); });

  // Status bar: message, job progress, cancel.
  m_statusText = new QLabel(this);
  m_statusText->setObjectName("statusText");
  m_progress = new QProgressBar(this);
  m_progress->setRange(0, 1000);
  m_progress->setMaximumWidth(200);
  m_progress->hide();
  m_cancel = new QToolButton(this);
  m_cancel->setText(tr("Cancel"));
  m_cancel->hide();
  statusBar()->addWidget(m_statusText, 1);
  statusBar()->addPermanentWidget(m_progress);
  statusBar()->addPermanentWidget(m_cancel);
  connect(m_cancel, &QToolButton::clicked, m_jobs, &JobRunner::cancelAll);
  connect(m_jobs, &JobRunner::busyChanged, this, [this](bool busy) {
    m_progress->setVisible(busy);
    m_cancel->setVisible(busy);
    m_progress->setValue(0);
  });
  connect(m_jobs, &JobRunner::progress, this, [this](const QString& kind, double f, const QString& stage) {
    m_progress->setValue(static_cast<int>(f * 1000));
    m_progress->setFormat(kind + ": " + stage);
  });
  connect(m_jobs, &JobRunner::failed, this, [this](const QString& kind, const QString& msg) {
    if (kind == tr("open")) m_applyAfterOpen = {};  // the mesh to apply a result to did not open
    QMessageBox::warning(this, kind, msg);
  });
  connect(m_jobs, &JobRunner::cancelled, this, [this](const QString& kind) {
    m_statusText->setText(tr("%1 cancelled").arg(kind));
    if (!m_jobs->isBusy()) {
      m_progress->hide();
      m_cancel->hide();
    }
  });

  m_autosave = new QTimer(this);
  m_autosave->setInterval(30000);
  connect(m_autosave, &QTimer::timeout, this, [this] {
    try {
      if (m_doc->autosave()) m_statusText->setText(tr("autosaved to %1").arg(m_doc->autosavePath()));
    } catch (const std::exception& e) {
      m_statusText->setText(tr("autosave failed: %1").arg(QString::fromUtf8(e.what())));
    }
  });
  m_autosave->start();

  buildActions();
  restoreSettings();
  updateTitle();
}

MainWindow::~MainWindow() {
  saveSettings();
  m_jobs->cancelAll();
}

std::unique_ptr<QSettings> MainWindow::openSettings() {
  // Explicit names: the same file whatever QCoreApplication's names are (tests, benchmarks).
  return std::make_unique<QSettings>(QSettings::IniFormat, QSettings::UserScope, QStringLiteral("PartScope"),
                                     QStringLiteral("PartScope"));
}

QStringList MainWindow::withRecentFile(QStringList list, const QString& path, int max) {
  const QString clean = QDir::cleanPath(QFileInfo(path).absoluteFilePath());
  list.removeIf([&](const QString& p) { return QDir::cleanPath(QFileInfo(p).absoluteFilePath()) == clean; });
  list.prepend(clean);
  while (list.size() > std::max(0, max)) list.removeLast();
  return list;
}

QStringList MainWindow::recentFiles() const { return openSettings()->value("recent/files").toStringList(); }

void MainWindow::addRecentFile(const QString& path) {
  auto s = openSettings();
  s->setValue("recent/files", withRecentFile(s->value("recent/files").toStringList(), path));
  rebuildRecentMenu();
}

void MainWindow::clearRecentFiles() {
  openSettings()->remove("recent/files");
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  if (!m_recentMenu) return;
  m_recentMenu->clear();
  const QStringList files = recentFiles();
  for (int i = 0; i < files.size(); ++i) {
    const QString path = files[i];
    // "&1" .. "&9", "1&0": keyboard mnemonics in the menu.
    const QString key = i < 9 ? QString("&%1").arg(i + 1) : QString("1&0");
    QAction* a = m_recentMenu->addAction(QString("%1  %2").arg(key, QDir::toNativeSeparators(path)));
    a->setData(path);
    connect(a, &QAction::triggered, this, [this, path] {
      if (!QFileInfo::exists(path)) {
        QMessageBox::warning(this, tr("Open recent"),
                             tr("%1 no longer exists; it is removed from the list.").arg(path));
        QStringList files = recentFiles();
        files.removeAll(path);
        openSettings()->setValue("recent/files", files);
        rebuildRecentMenu();
        return;
      }
      if (maybeSave()) openPath(path);
    });
  }
  if (files.isEmpty()) m_recentMenu->addAction(tr("(no recent files)"))->setEnabled(false);
  m_recentMenu->addSeparator();
  m_recentMenu->addAction(tr("&Clear recent files"), this, &MainWindow::clearRecentFiles)->setEnabled(!files.isEmpty());
}

void MainWindow::rememberDirectoryOf(const QString& path) {
  const QFileInfo info(path);
  m_lastDir = info.isDir() ? info.absoluteFilePath() : info.absolutePath();
}

void MainWindow::saveSettings() const {
  auto s = openSettings();
  s->setValue("window/geometry", saveGeometry());
  s->setValue("window/state", saveState());
  s->setValue("tools/brushRadius", m_radiusBox->value());
  s->setValue("tools/brushMode", m_brushModeBox->currentIndex() == 1 ? "geodesic" : "pixels");
  s->setValue("tools/geodesicRadiusPercent", m_geodesicBox->value());
  s->setValue("tools/fillAngleDegrees", m_angleBox->value());
  s->setValue("tools/paintThrough", m_throughBox->isChecked());
  s->setValue("paths/lastDirectory", m_lastDir);
  s->setValue("labels/vocabulary", m_vocabularyPath);
  s->setValue("labels/vocabularyEveryShape", m_vocabularyEveryShape->isChecked());
}

void MainWindow::restoreSettings() {
  auto s = openSettings();
  if (s->contains("window/geometry")) restoreGeometry(s->value("window/geometry").toByteArray());
  if (s->contains("window/state")) restoreState(s->value("window/state").toByteArray());
  // Setting the widgets forwards the values to the ToolController (their change signals).
  m_radiusBox->setValue(s->value("tools/brushRadius", m_radiusBox->value()).toInt());
  m_geodesicBox->setValue(s->value("tools/geodesicRadiusPercent", m_geodesicBox->value()).toDouble());
  m_brushModeBox->setCurrentIndex(s->value("tools/brushMode").toString() == "geodesic" ? 1 : 0);
  m_angleBox->setValue(s->value("tools/fillAngleDegrees", m_angleBox->value()).toDouble());
  m_throughBox->setChecked(s->value("tools/paintThrough", false).toBool());
  m_lastDir = s->value("paths/lastDirectory").toString();
  // The dataset vocabulary of the last run, if its file still reads (silently skipped if not).
  const QString vocabulary = s->value("labels/vocabulary").toString();
  if (!vocabulary.isEmpty()) {
    try {
      m_vocabulary = std::make_shared<const LabelVocabulary>(
          readLabelVocabulary(std::filesystem::path(vocabulary.toStdU16String())));
      m_vocabularyPath = vocabulary;
      m_vocabularyEveryShape->setEnabled(true);
      m_vocabularyEveryShape->setChecked(s->value("labels/vocabularyEveryShape", false).toBool());
    } catch (const std::exception&) {
    }
  }
  rebuildRecentMenu();
}

void MainWindow::buildActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open mesh..."), QKeySequence::Open, this, [this] {
    const QString p =
        QFileDialog::getOpenFileName(this, tr("Open mesh"), m_lastDir, tr("Meshes (*.off *.obj *.ply *.stl)"));
    if (!p.isEmpty() && maybeSave()) openMeshInBackground(p);
  });
  file->addAction(tr("Open &folder..."), this, [this] {
    const QString p = QFileDialog::getExistingDirectory(this, tr("Open dataset folder"), m_lastDir);
    if (!p.isEmpty() && maybeSave()) openPath(p);
  });
  m_recentMenu = file->addMenu(tr("Open &recent"));
  m_recentMenu->setObjectName("recentMenu");
  file->addSeparator();
  file->addAction(tr("&Load labels..."), this, [this] {
    const QString p =
        QFileDialog::getOpenFileName(this, tr("Load labels"), m_lastDir, tr("Labels (*.json *.seg *.txt *.ply)"));
    if (p.isEmpty()) return;
    rememberDirectoryOf(p);
    try {
      m_doc->loadLabels(p);
    } catch (const std::exception& e) {
      showError(tr("Load labels"), e);
    }
  });
  file->addAction(tr("&Save labels"), QKeySequence::Save, this, [this] { saveLabels(); });
  file->addAction(tr("Save labels &as..."), QKeySequence::SaveAs, this, [this] { saveLabelsAs(); });
  file->addSeparator();
  file->addAction(tr("Load label &vocabulary..."), this, [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Load label vocabulary"), m_lastDir,
                                                   tr("Label vocabulary (*.json);;All files (*)"));
    if (p.isEmpty()) return;
    rememberDirectoryOf(p);
    loadVocabulary(p);
  });
  file->addAction(tr("Save label voca&bulary..."), this, [this] {
    const QString p =
        QFileDialog::getSaveFileName(this, tr("Save label vocabulary"), QDir(m_lastDir).filePath("vocabulary.json"),
                                     tr("Label vocabulary (*.json)"));
    if (p.isEmpty()) return;
    rememberDirectoryOf(p);
    saveVocabulary(p);
  });
  // Dataset-wide palette: the last loaded vocabulary is merged into every shape opened while this
  // is on (one undoable step per shape; remembered between runs).
  m_vocabularyEveryShape = file->addAction(tr("Apply the vocabulary to every opened shape"));
  m_vocabularyEveryShape->setObjectName("vocabularyEveryShape");
  m_vocabularyEveryShape->setCheckable(true);
  m_vocabularyEveryShape->setEnabled(false);  // until a vocabulary is loaded
  file->addSeparator();
  file->addAction(tr("&Export segmented mesh..."), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Export into folder"), m_lastDir);
    if (dir.isEmpty()) return;
    rememberDirectoryOf(dir);
    const QStringList modes = exportModes();
    bool ok = false;
    const QString m = QInputDialog::getItem(this, tr("Export"), tr("Mode:"), modes, 0, false, &ok);
    if (ok) exportSegmented(dir, static_cast<int>(modes.indexOf(m)));
  });
  file->addAction(tr("Export segmented &set..."), this, [this] {
    const QString shapes = shapesFolder();
    if (shapes.isEmpty() || !QFileInfo(shapes).isDir()) {
      m_statusText->setText(tr("Export segmented set: open a mesh or a folder of shapes first"));
      return;
    }
    QString labels;
    if (!m_cosegOut.isEmpty()) {
      const QStringList sources{tr("The label files beside the meshes"),
                                tr("The last result (%1)").arg(QDir::toNativeSeparators(m_cosegOut))};
      bool ok = false;
      const QString s = QInputDialog::getItem(this, tr("Export segmented set"),
                                              tr("Labels of the shapes of %1").arg(shapes), sources, 1, false, &ok);
      if (!ok) return;
      if (s == sources[1]) labels = m_cosegOut;
    }
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Export into folder"), m_lastDir);
    if (dir.isEmpty()) return;
    const QStringList modes = exportModes();
    bool ok = false;
    const QString m = QInputDialog::getItem(this, tr("Export"), tr("Mode:"), modes, 0, false, &ok);
    if (ok) exportSegmentedSet(shapes, labels, dir, static_cast<int>(modes.indexOf(m)));
  });
  file->addAction(tr("Save s&creenshot..."), this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Screenshot"), QDir(m_lastDir).filePath("partscope.png"),
                                                   tr("PNG (*.png)"));
    if (!p.isEmpty() && !m_view->saveScreenshot(p))
      QMessageBox::warning(this, tr("Screenshot"), tr("Cannot write %1").arg(p));
  });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  file->addSeparator();
  file->addAction(tr("&Next shape"), QKeySequence(Qt::Key_PageDown), this, [this] { stepShape(+1); });
  file->addAction(tr("&Previous shape"), QKeySequence(Qt::Key_PageUp), this, [this] { stepShape(-1); });

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = m_doc->undoStack()->createUndoAction(this);
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = m_doc->undoStack()->createRedoAction(this);
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  // Smooth boundary (S): at the labelled face under the mouse (or the face last picked with the
  // Pick tool): that face's label and the label sharing the longest boundary with it; otherwise
  // between the current label and a second label the user picks.
  edit->addAction(tr("S&mooth boundary..."), QKeySequence("S"), this, &MainWindow::smoothBoundaryCommand);
  edit->addAction(tr("Label with &model..."), this, [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Label with a trained model"),
                                                   m_lastModel.isEmpty() ? m_lastDir : m_lastModel,
                                                   tr("PartScope models (*.model);;All files (*)"));
    if (!p.isEmpty()) labelWithModel(p);
  });
  edit->addAction(tr("Label &like the labelled shapes of the folder"), QKeySequence("Ctrl+L"), this,
                  [this] { labelLikeFolder(); });
  edit->addAction(tr("&Apply result (co-segmentation or labelled folder)"), this, [this] { applyCosegResult(); });

  QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
  auto toggle = [&](const QString& text, const QKeySequence& key, bool on, auto fn) {
    QAction* a = viewMenu->addAction(text);
    a->setCheckable(true);
    a->setChecked(on);
    a->setShortcut(key);
    connect(a, &QAction::toggled, this, fn);
    return a;
  };
  // T: label colours or the original shading. A scalar colouring that is on is switched off, so
  // the menu always says what the view shows.
  m_labelColoursAction = toggle(tr("&Label colours"), QKeySequence("T"), true, [this](bool) {
    if (m_areaAction->isChecked()) m_areaAction->setChecked(false);
    if (m_sdfAction->isChecked()) m_sdfAction->setChecked(false);
    if (m_dihedralAction->isChecked()) m_dihedralAction->setChecked(false);
    if (m_bilateralAction->isChecked()) m_bilateralAction->setChecked(false);
    m_view->setColourMode(baseColourMode());
  });
  // The two scalar colourings exclude each other; turning one off returns to label colours (or
  // shading) only when the other is not on. Checking one unchecks the other first (QActionGroup),
  // so while the SDF is computed the previous view stays on screen.
  auto* scalarGroup = new QActionGroup(this);
  scalarGroup->setExclusionPolicy(QActionGroup::ExclusionPolicy::ExclusiveOptional);
  m_areaAction = toggle(tr("Colour by face &area (scalar bar)"), QKeySequence(), false, [this](bool on) {
    if (on) {
      showFaceAreas();
      m_viewBeforeSdf = ScalarView::Area;
    } else if (!m_sdfAction->isChecked() && !(m_dihedralAction && m_dihedralAction->isChecked()) &&
               !(m_bilateralAction && m_bilateralAction->isChecked())) {
      m_view->setColourMode(baseColourMode());
      m_viewBeforeSdf = ScalarView::None;
    }
  });
  // Per face, the sharpest of its edges (core faceMaxDihedralDegrees): where the fill stops.
  m_dihedralAction = toggle(tr("Colour by &dihedral angle (sharpest edge)"), QKeySequence(), false, [this](bool on) {
    if (on) {
      showDihedral();
      m_viewBeforeSdf = ScalarView::Dihedral;
    } else if (!m_sdfAction->isChecked() && !m_areaAction->isChecked() &&
               !(m_bilateralAction && m_bilateralAction->isChecked())) {
      m_view->setColourMode(baseColourMode());
      m_viewBeforeSdf = ScalarView::None;
    }
  });
  m_sdfAction = toggle(tr("Colour by shape &diameter (SDF)"), QKeySequence(), false, [this](bool on) {
    if (on) {
      startShapeDiameter();
    } else {
      m_jobs->cancel(QStringLiteral("shape diameter"));
      if (!m_areaAction->isChecked() && !m_dihedralAction->isChecked() && !m_bilateralAction->isChecked())
        m_view->setColourMode(baseColourMode());
    }
  });
  // A cancelled (or failed) SDF job: untick SDF and show the view from before it was chosen. A
  // job superseded by a newer SDF job (another mesh opened) leaves the action alone.
  connect(m_jobs, &JobRunner::cancelled, this, [this](const QString& kind) {
    if (kind == QLatin1String("shape diameter") && !m_jobs->isRunning(kind)) revertShapeDiameter();
  });
  // The bilateral map from the second-last to the last face picked with the Pick tool.
  m_bilateralAction =
      toggle(tr("Colour by &bilateral map (last two picked faces)"), QKeySequence(), false, [this](bool on) {
        if (on) {
          startBilateralMap(m_previousPickedFace, m_pickedFace);
        } else {
          m_jobs->cancel(QStringLiteral("bilateral map"));
          if (!m_areaAction->isChecked() && !m_dihedralAction->isChecked() && !m_sdfAction->isChecked())
            m_view->setColourMode(baseColourMode());
        }
      });
  connect(m_jobs, &JobRunner::cancelled, this, [this](const QString& kind) {
    if (kind == QLatin1String("bilateral map") && !m_jobs->isRunning(kind)) m_bilateralAction->setChecked(false);
  });
  scalarGroup->addAction(m_areaAction);
  scalarGroup->addAction(m_dihedralAction);
  scalarGroup->addAction(m_sdfAction);
  scalarGroup->addAction(m_bilateralAction);
  toggle(tr("&Wireframe"), QKeySequence("W"), false, [this](bool on) { m_view->setWireframe(on); });
  toggle(tr("&Flat shading"), QKeySequence(), true, [this](bool on) { m_view->setFlatShading(on); });
  toggle(tr("Label &boundaries"), QKeySequence("K"), false, [this](bool on) { m_view->setShowBoundaries(on); });
  viewMenu->addAction(tr("&Reset view"), QKeySequence("R"), m_view, &widgets::MeshView::resetView);
  viewMenu->addSeparator();
  viewMenu->addAction(tr("Set &overview..."), QKeySequence("Ctrl+G"), this, &MainWindow::setOverviewCommand);

  QToolBar* bar = addToolBar(tr("Tools"));
  bar->setObjectName("tools");
  auto* group = new QActionGroup(this);
  using Tool = ToolController::Tool;
  const std::pair<Tool, std::pair<QString, QString>> tools[] = {
      {Tool::Camera, {tr("Camera"), "Esc"}},     {Tool::Brush, {tr("Brush"), "B"}},
      {Tool::Eraser, {tr("Eraser"), "E"}},       {Tool::Fill, {tr("Fill"), "F"}},
      {Tool::Component, {tr("Component"), "C"}}, {Tool::Rectangle, {tr("Rectangle"), "X"}},
      {Tool::Lasso, {tr("Lasso"), "L"}},         {Tool::Pick, {tr("Pick"), "P"}}};
  for (const auto& [tool, info] : tools) {
    QAction* a = bar->addAction(info.first);
    a->setCheckable(true);
    a->setShortcut(QKeySequence(info.second));
    a->setToolTip(info.first + " (" + info.second + ")");
    a->setChecked(tool == Tool::Camera);
    group->addAction(a);
    connect(a, &QAction::triggered, this, [this, tool = tool] { m_tools->setTool(tool); });
  }
  // Tool parameters on a second toolbar row (one row does not fit an 900 px window).
  addToolBarBreak();
  bar = addToolBar(tr("Tool options"));
  bar->setObjectName("toolOptions");
  // Brush radius: screen pixels, or geodesic (on the surface, % of the mesh's bounding-box
  // diagonal); only the spin box of the chosen mode is shown.
  auto* mode = m_brushModeBox = new QComboBox(this);
  mode->setObjectName("brushMode");
  mode->addItem(tr("px"));
  mode->addItem(tr("geodesic"));
  mode->setToolTip(tr("Brush radius in screen pixels, or measured on the surface (geodesic)"));
  bar->addWidget(new QLabel(tr(" brush radius "), this));
  bar->addWidget(mode);
  auto* radius = m_radiusBox = new QSpinBox(this);
  radius->setObjectName("brushRadius");
  radius->setRange(1, 200);
  radius->setValue(static_cast<int>(m_tools->brushRadius()));
  radius->setToolTip(tr("Brush radius in screen pixels ([ and ] change it)"));
  connect(radius, &QSpinBox::valueChanged, this, [this](int v) { m_tools->setBrushRadius(v); });
  QAction* radiusAction = bar->addWidget(radius);
  auto* geodesic = m_geodesicBox = new QDoubleSpinBox(this);
  geodesic->setObjectName("geodesicRadius");
  geodesic->setRange(0.1, 50.0);
  geodesic->setSingleStep(0.5);
  geodesic->setSuffix(tr(" % of size"));
  geodesic->setValue(m_tools->geodesicRadiusPercent());
  geodesic->setToolTip(tr("Geodesic brush radius, in % of the mesh's bounding-box diagonal ([ and ] change it)"));
  connect(geodesic, &QDoubleSpinBox::valueChanged, m_tools, &ToolController::setGeodesicRadiusPercent);
  QAction* geodesicAction = bar->addWidget(geodesic);
  geodesicAction->setVisible(false);
  connect(mode, &QComboBox::currentIndexChanged, this, [this, radiusAction, geodesicAction](int i) {
    const bool geo = i == 1;
    m_tools->setBrushMode(geo ? ToolController::BrushMode::Geodesic : ToolController::BrushMode::ScreenPixels);
    radiusAction->setVisible(!geo);
    geodesicAction->setVisible(geo);
  });
  auto* through = m_throughBox = new QCheckBox(tr("paint through"), this);
  through->setObjectName("paintThrough");
  connect(through, &QCheckBox::toggled, m_tools, &ToolController::setPaintThrough);
  bar->addWidget(through);
  bar->addWidget(new QLabel(tr(" fill angle ° "), this));
  auto* angle = m_angleBox = new QDoubleSpinBox(this);
  angle->setObjectName("fillAngle");
  angle->setRange(0.0, 180.0);
  angle->setValue(m_tools->fillAngleDegrees());
  connect(angle, &QDoubleSpinBox::valueChanged, m_tools, &ToolController::setFillAngleDegrees);
  bar->addWidget(angle);

  // Window-wide keys without a menu entry are QActions of the window too (not QShortcuts), so
  // Help > Keyboard shortcuts lists them. [ and ] shrink / grow the brush.
  auto windowKey = [this](const QString& text, const QKeySequence& key) {
    auto* a = new QAction(text, this);
    a->setShortcut(key);
    addAction(a);
    return a;
  };
  connect(windowKey(tr("Brush smaller"), QKeySequence("[")), &QAction::triggered, this, [this, radius, geodesic] {
    if (m_brushModeBox->currentIndex() == 1)
      geodesic->setValue(geodesic->value() * 0.8);
    else
      radius->setValue(std::max(1, radius->value() * 4 / 5));
  });
  connect(windowKey(tr("Brush larger"), QKeySequence("]")), &QAction::triggered, this, [this, radius, geodesic] {
    if (m_brushModeBox->currentIndex() == 1)
      geodesic->setValue(geodesic->value() * 1.25);
    else
      radius->setValue(radius->value() * 5 / 4 + 1);
  });
  // Keys 1-9 select labels 1-9 (ids 0-8).
  for (int k = 1; k <= 9; ++k)
    connect(windowKey(tr("Choose label %1").arg(k), QKeySequence(QString::number(k))), &QAction::triggered, this,
            [this, k] { m_palette->setCurrentLabel(k - 1); });

  QMenu* toolsMenu = menuBar()->addMenu(tr("T&ools"));
  toolsMenu->addAction(tr("&Co-segment dataset..."), this, &MainWindow::cosegmentDatasetCommand);
  toolsMenu->addAction(tr("&Train model from labelled shapes..."), this, &MainWindow::trainModelCommand);
  toolsMenu->addAction(tr("&Label folder with model..."), this, &MainWindow::labelFolderCommand);
  toolsMenu->addAction(tr("&Match with another shape (bilateral maps)..."), this, [this] {
    if (!m_doc->hasMesh()) {
      m_statusText->setText(tr("Match with another shape: open a mesh first"));
      return;
    }
    const QString p = QFileDialog::getOpenFileName(this, tr("Shape to match with"), m_lastDir,
                                                   tr("Meshes (*.off *.obj *.ply *.stl);;All files (*)"));
    if (!p.isEmpty()) matchWithShape(p);
  });
  toolsMenu->addAction(tr("P&art correspondence with another shape (model)..."), this, [this] {
    if (!m_doc->hasMesh()) {
      m_statusText->setText(tr("Part correspondence: open a mesh first"));
      return;
    }
    const QString model =
        QFileDialog::getOpenFileName(this, tr("Trained model"), m_lastModel.isEmpty() ? m_lastDir : m_lastModel,
                                     tr("PartScope models (*.model);;All files (*)"));
    if (model.isEmpty()) return;
    const QString other = QFileDialog::getOpenFileName(this, tr("Shape to put in correspondence with"), shapesFolder(),
                                                       tr("Meshes (*.off *.obj *.ply *.stl);;All files (*)"));
    if (!other.isEmpty()) partCorrespondence(model, other);
  });
  toolsMenu->addAction(tr("Com&pare with labels..."), this, [this] {
    if (!m_doc->hasMesh()) {
      m_statusText->setText(tr("Compare with labels: open a mesh first"));
      return;
    }
    // A co-segmentation or labelled-folder result is the usual thing to compare with.
    const QString dir = !m_cosegOut.isEmpty()          ? m_cosegOut
                        : !m_doc->meshPath().isEmpty() ? QFileInfo(m_doc->meshPath()).absolutePath()
                                                       : m_lastDir;
    const QString p = QFileDialog::getOpenFileName(this, tr("Labels to compare with (the reference)"), dir,
                                                   tr("Label files (*.json *.seg *.txt *.ply);;All files (*)"));
    if (!p.isEmpty()) compareWithLabels(p);
  });

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&Keyboard shortcuts..."), QKeySequence::HelpContents, this, &MainWindow::showShortcuts);
  help->addAction(tr("&About PartScope..."), this,
                  [this] { QMessageBox::about(this, tr("About PartScope"), aboutHtml()); });
}

namespace {
QString plainActionText(const QAction* a) {
  QString t = a->text();
  t.remove(QRegularExpression("&(?!&)"));  // mnemonics; "&&" is a literal '&'
  if (t.endsWith("...")) t.chop(3);
  return t;
}
// 0: in a menu, 1: on a toolbar, 2: neither (window-wide key).
int placeRank(const QAction* a) {
  for (QObject* o : a->associatedObjects())
    if (qobject_cast<QMenu*>(o)) return 0;
  for (QObject* o : a->associatedObjects())
    if (qobject_cast<QToolBar*>(o)) return 1;
  return 2;
}
}  // namespace

QString MainWindow::shortcutsHtml() const {
  // Group: the menu or toolbar that shows the action ("Window" for keys without a menu entry).
  QMap<QString, QList<QPair<QString, QString>>> groups;
  QStringList order;
  QList<QAction*> actions = findChildren<QAction*>();
  std::stable_sort(actions.begin(), actions.end(),
                   [](const QAction* a, const QAction* b) { return placeRank(a) < placeRank(b); });
  for (const QAction* a : actions) {
    if (a->shortcuts().isEmpty()) continue;
    QString group = tr("Window");
    for (QObject* o : a->associatedObjects()) {
      if (const auto* m = qobject_cast<QMenu*>(o)) {
        group = m->title().remove('&');
        break;
      }
      if (const auto* t = qobject_cast<QToolBar*>(o)) group = t->windowTitle();
    }
    QStringList keys;
    for (const QKeySequence& k : a->shortcuts()) keys << k.toString(QKeySequence::NativeText).toHtmlEscaped();
    if (!groups.contains(group)) order << group;
    groups[group].append({keys.join(", "), plainActionText(a).toHtmlEscaped()});
  }
  QString html = "<h3>" + tr("Keyboard shortcuts") + "</h3><table cellspacing=2 cellpadding=2>";
  for (const QString& g : order) {
    html += "<tr><td colspan=2><b>" + g.toHtmlEscaped() + "</b></td></tr>";
    for (const auto& [keys, text] : groups[g])
      html += "<tr><td><tt>" + keys + "</tt>&nbsp;&nbsp;</td><td>" + text + "</td></tr>";
  }
  html += "</table><h3>" + tr("Mouse") + "</h3><table cellspacing=2 cellpadding=2>";
  const std::pair<QString, QString> mouse[] = {
      {tr("Left drag"), tr("Camera tool: orbit; other tools: paint, fill, select or pick")},
      {tr("Alt + left drag"), tr("orbit while a painting tool is active")},
      {tr("Shift + left drag, middle drag"), tr("pan")},
      {tr("Ctrl + left drag"), tr("spin around the view direction")},
      {tr("Right drag, wheel"), tr("zoom")},
      {tr("Drop a file or folder on the window"), tr("open it")},
      {tr("Double-click in the dataset list"), tr("open that shape")}};
  for (const auto& [what, does] : mouse)
    html += "<tr><td>" + what.toHtmlEscaped() + "&nbsp;&nbsp;</td><td>" + does.toHtmlEscaped() + "</td></tr>";
  return html + "</table>";
}

void MainWindow::showShortcuts() {
  if (!m_shortcutsDialog) {
    m_shortcutsDialog = new QDialog(this);
    m_shortcutsDialog->setObjectName("shortcutsDialog");
    m_shortcutsDialog->setWindowTitle(tr("Keyboard shortcuts - PartScope"));
    auto* layout = new QVBoxLayout(m_shortcutsDialog);
    auto* text = new QTextBrowser(m_shortcutsDialog);
    text->setObjectName("shortcutsText");
    layout->addWidget(text);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, m_shortcutsDialog);
    connect(buttons, &QDialogButtonBox::rejected, m_shortcutsDialog, &QDialog::close);
    layout->addWidget(buttons);
    m_shortcutsDialog->resize(520, 640);
  }
  // Regenerated on every show: actions (and the undo text) change while the program runs.
  m_shortcutsDialog->findChild<QTextBrowser*>("shortcutsText")->setHtml(shortcutsHtml());
  m_shortcutsDialog->show();
  m_shortcutsDialog->raise();
}

QString MainWindow::aboutHtml() {
  QString html = "<h3>PartScope " + QStringLiteral(PARTSCOPE_VERSION) + "</h3>";
  html +=
      tr("<p>Per-face part labelling of triangle meshes, and the methods of the thesis <i>Matching "
         "dissimilar shapes</i>.</p>");
  html += tr("<p>Built with Qt %1 (running %2), VTK %3, Eigen %4.%5.%6, OpenMesh %7.%8.</p>")
              .arg(QStringLiteral(QT_VERSION_STR), QString::fromLatin1(qVersion()),
                   QString::fromLatin1(vtkVersion::GetVTKVersion()))
              .arg(EIGEN_WORLD_VERSION)
              .arg(EIGEN_MAJOR_VERSION)
              .arg(EIGEN_MINOR_VERSION)
              .arg((OM_VERSION & 0xf0000) >> 16)
              .arg((OM_VERSION & 0x0ff00) >> 8);
  html += "<p><b>" + tr("Please cite") + "</b></p><ul>";
  const char* const citations[] = {
      "O. van Kaick, <i>Matching dissimilar shapes</i>, PhD thesis, Simon Fraser University, 2011.",
      "O. van Kaick, A. Tagliasacchi, O. Sidi, H. Zhang, D. Cohen-Or, L. Wolf, G. Hamarneh, \"Prior knowledge for "
      "part correspondence\", Computer Graphics Forum (Eurographics) 2011.",
      "O. Sidi, O. van Kaick, Y. Kleiman, H. Zhang, D. Cohen-Or, \"Unsupervised co-segmentation of a set of shapes "
      "via descriptor-space spectral clustering\", ACM Transactions on Graphics (SIGGRAPH Asia) 2011.",
      "O. van Kaick, H. Zhang, G. Hamarneh, \"Bilateral maps for partial matching\", Computer Graphics Forum 2013.",
      "L. Shapira, A. Shamir, D. Cohen-Or, \"Consistent mesh partitioning and skeletonisation using the shape "
      "diameter function\", The Visual Computer 2008.",
      "Y. Boykov, O. Veksler, R. Zabih, \"Fast approximate energy minimization via graph cuts\", IEEE TPAMI 2001."};
  for (const char* c : citations) html += "<li>" + QString::fromUtf8(c) + "</li>";
  return html + "</ul>";
}

namespace {
// The problem alone for an IoError (the dialog names the file already), else what().
QString problemText(const std::exception& e) {
  if (const auto* io = dynamic_cast<const IoError*>(&e)) return QString::fromStdString(io->problem());
  return QString::fromUtf8(e.what());
}
}  // namespace

bool MainWindow::loadVocabulary(const QString& path) {
  try {
    LabelVocabulary v = readLabelVocabulary(std::filesystem::path(path.toStdU16String()));
    m_vocabulary = std::make_shared<const LabelVocabulary>(std::move(v));
    m_vocabularyPath = QFileInfo(path).absoluteFilePath();
    m_vocabularyEveryShape->setEnabled(true);
    if (!m_doc->hasMesh()) {
      // Nothing to merge into yet: the vocabulary is for the shapes opened next.
      m_vocabularyEveryShape->setChecked(true);
      m_statusText->setText(
          tr("vocabulary %1 loaded; it is applied to every shape you open").arg(QFileInfo(path).fileName()));
      return true;
    }
    const VocabularyMergeResult r = m_doc->applyVocabulary(*m_vocabulary);
    m_statusText->setText(tr("vocabulary %1: %2 label(s) added, %3 recoloured")
                              .arg(QFileInfo(path).fileName())
                              .arg(r.added)
                              .arg(r.recoloured));
    return true;
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Load label vocabulary"),
                         tr("Cannot load the label vocabulary\n%1\n\n%2\n\nThe labels were not changed.")
                             .arg(QDir::toNativeSeparators(path), problemText(e)));
    return false;
  }
}

QStringList MainWindow::exportModes() {
  return {tr("Whole mesh (PLY, colour and label per face)"), tr("Whole mesh (OBJ, one group per label)"),
          tr("One PLY per label"), tr("One PLY per segment")};
}

int MainWindow::exportSegmented(const QString& dir, int mode) {
  if (!m_doc->hasMesh() || mode < 0 || mode >= exportModes().size()) return 0;
  try {
    const auto files = m_doc->exportMesh(dir, exportOptionsFor(mode));
    m_statusText->setText(tr("exported %1 file(s) to %2").arg(files.size()).arg(dir));
    return static_cast<int>(files.size());
  } catch (const std::exception& e) {
    showError(tr("Export"), e);
    return 0;
  }
}

void MainWindow::exportSegmentedSet(const QString& shapesFolder, const QString& labelsFolder, const QString& outDir,
                                    int mode) {
  if (mode < 0 || mode >= exportModes().size()) return;
  const ExportOptions o = exportOptionsFor(mode);
  m_statusText->setText(tr("exporting the shapes of %1 ...").arg(QDir::toNativeSeparators(shapesFolder)));
  m_jobs->start(
      QStringLiteral("export set"),
      [shapesFolder, labelsFolder, outDir, o](const RunControl& c) {
        return reportedWork<FolderExportReport>([&] {
          return exportSegmentedFolder(shapesFolder.toStdString(), labelsFolder.toStdString(), outDir.toStdString(), o,
                                       c);
        });
      },
      [this, outDir](std::any result) {
        const auto r = reportedResult<FolderExportReport>(std::move(result));
        if (!r->error.isEmpty()) {
          m_exportSummary = tr("Export segmented set: %1").arg(r->error);
        } else {
          std::size_t files = 0;
          for (const auto& s : r->report.exported) files += s.files.size();
          m_exportSummary = tr("Exported %1 shapes (%2 files) into %3")
                                .arg(r->report.exported.size())
                                .arg(files)
                                .arg(QDir::toNativeSeparators(outDir)) +
                            skippedText(r->report.skipped);
          if (r->report.exported.empty()) m_exportSummary += tr(". No mesh has a usable label file");
        }
        m_statusText->setText(m_exportSummary);
        if (!r->error.isEmpty() && !qEnvironmentVariableIsSet("PARTSCOPE_NO_DIALOGS"))
          QMessageBox::warning(this, tr("Export segmented set"), r->error);
      });
}

bool MainWindow::saveVocabulary(const QString& path) {
  try {
    writeLabelVocabulary(std::filesystem::path(path.toStdU16String()), vocabularyFromLabeling(m_doc->labeling()));
    m_statusText->setText(tr("saved vocabulary %1").arg(path));
    return true;
  } catch (const std::exception& e) {
    QMessageBox::warning(
        this, tr("Save label vocabulary"),
        tr("Cannot save the label vocabulary\n%1\n\n%2").arg(QDir::toNativeSeparators(path), problemText(e)));
    return false;
  }
}

int MainWindow::smoothBoundaryAtFace(int face) {
  if (!m_doc->hasMesh() || face < 0 || face >= m_doc->mesh()->numFaces()) return -1;
  const int label = m_doc->faceLabels()[static_cast<std::size_t>(face)];
  if (label < 0) return -1;
  const int other = longestBoundaryNeighbour(*m_doc->mesh(), m_doc->faceLabels(), label);
  const auto name = [this](int l) {
    return QString::fromStdString(m_doc->labeling().names[static_cast<std::size_t>(l)]);
  };
  if (other < 0) {
    m_statusText->setText(tr("Smooth boundary: label %1 touches no other label").arg(name(label)));
    return 0;
  }
  try {
    const int changed = m_doc->smoothBoundary(label, other);
    m_statusText->setText(tr("Smooth boundary %1 / %2: %3 faces changed").arg(name(label), name(other)).arg(changed));
    return changed;
  } catch (const Error& e) {
    QMessageBox::warning(this, tr("Smooth boundary"), QString::fromStdString(e.what()));
    return 0;
  }
}

void MainWindow::smoothBoundaryCommand() {
  if (!m_doc->hasMesh()) return;
  // 1. The face under the mouse, if it is labelled.
  const QPoint cursor = m_view->mapFromGlobal(QCursor::pos());
  if (m_view->rect().contains(cursor)) {
    const int face = m_view->pickFace(cursor);
    if (face >= 0 && smoothBoundaryAtFace(face) >= 0) return;
  }
  // 2. The face last picked with the Pick tool (while that tool is active).
  if (m_tools->tool() == ToolController::Tool::Pick && smoothBoundaryAtFace(m_pickedFace) >= 0) return;
  // 3. The current label and a neighbour label chosen by the user.
  const int cur = m_tools->currentLabel();
  const auto& fl = m_doc->faceLabels();
  const int numLabels = m_doc->labeling().numLabels();
  if (cur < 0 || cur >= numLabels) {
    m_statusText->setText(tr("Smooth boundary: pick a label first"));
    return;
  }
  std::vector<bool> touches(static_cast<std::size_t>(numLabels), false);
  const FaceAdjacency& adj = m_doc->mesh()->adjacency();
  for (int f = 0; f < m_doc->mesh()->numFaces(); ++f) {
    if (fl[static_cast<std::size_t>(f)] != cur) continue;
    for (int k = adj.offsets[f]; k < adj.offsets[f + 1]; ++k) {
      const int l = fl[static_cast<std::size_t>(adj.neighbours[k])];
      if (l >= 0 && l != cur) touches[static_cast<std::size_t>(l)] = true;
    }
  }
  QStringList names;
  std::vector<int> ids;
  for (int l = 0; l < numLabels; ++l)
    if (touches[static_cast<std::size_t>(l)]) {
      names << QString("%1: %2").arg(l).arg(
          QString::fromStdString(m_doc->labeling().names[static_cast<std::size_t>(l)]));
      ids.push_back(l);
    }
  if (ids.empty()) {
    m_statusText->setText(tr("Smooth boundary: the current label touches no other label"));
    return;
  }
  int other = ids.front();
  if (ids.size() > 1) {
    bool ok = false;
    const QString choice =
        QInputDialog::getItem(this, tr("Smooth boundary"), tr("Boundary with label:"), names, 0, false, &ok);
    if (!ok) return;
    other = ids[static_cast<std::size_t>(names.indexOf(choice))];
  }
  try {
    const int changed = m_doc->smoothBoundary(cur, other);
    m_statusText->setText(tr("Smooth boundary: %1 faces changed").arg(changed));
  } catch (const Error& e) {
    QMessageBox::warning(this, tr("Smooth boundary"), QString::fromStdString(e.what()));
  }
}

void MainWindow::openPath(const QString& path) {
  const QFileInfo info(path);
  if (info.isDir()) {
    try {
      m_dataset->setFolder(path);
    } catch (const std::exception& e) {
      showError(tr("Open folder"), e);
      return;
    }
    addRecentFile(path);
    rememberDirectoryOf(path);
    if (m_dataset->rowCount() > 0) {
      m_datasetView->selectRow(0);
      openMeshInBackground(m_dataset->meshPath(0));
    }
    return;
  }
  if (m_dataset->folder().isEmpty() || m_dataset->rowOfPath(path) < 0) {
    try {
      m_dataset->setFolder(info.absolutePath());
    } catch (...) {
    }
  }
  const int row = m_dataset->rowOfPath(path);
  if (row >= 0) m_datasetView->selectRow(row);
  openMeshInBackground(path);
}

bool MainWindow::stepShape(int delta) {
  const int rows = m_dataset->rowCount();
  if (rows == 0) return false;
  int row = m_doc->hasMesh() ? m_dataset->rowOfPath(m_doc->meshPath()) : -1;
  if (row < 0) {
    const QModelIndexList sel = m_datasetView->selectionModel()->selectedRows();
    row = sel.isEmpty() ? (delta > 0 ? -1 : rows) : sel.first().row();
  }
  const int next = std::clamp(row + delta, 0, rows - 1);
  if (next == row || !maybeSave()) return false;
  m_datasetView->selectRow(next);
  openMeshInBackground(m_dataset->meshPath(next));
  return true;
}

namespace {
// A local folder or a file with a mesh extension core can read.
bool isOpenableUrl(const QUrl& url) {
  if (!url.isLocalFile()) return false;
  const QFileInfo info(url.toLocalFile());
  if (info.isDir()) return true;
  try {
    meshFormatFromPath(info.filePath().toStdString());
    return true;
  } catch (const std::exception&) {
    return false;
  }
}
}  // namespace

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  for (const QUrl& url : event->mimeData()->urls())
    if (isOpenableUrl(url)) {
      event->acceptProposedAction();
      return;
    }
}

void MainWindow::dropEvent(QDropEvent* event) {
  for (const QUrl& url : event->mimeData()->urls()) {
    if (!isOpenableUrl(url)) continue;
    event->acceptProposedAction();
    if (maybeSave()) openPath(url.toLocalFile());  // errors are reported by the open job
    return;
  }
}

void MainWindow::labelWithModel(const QString& modelPath) {
  if (!m_doc->hasMesh()) {
    m_statusText->setText(tr("Label with model: open a mesh first"));
    return;
  }
  std::shared_ptr<const Mesh> mesh = m_doc->mesh();
  const std::filesystem::path path(modelPath.toStdU16String());
  struct Result {
    SupervisedModel model;
    std::vector<int> labels;
  };
  m_jobs->start(
      QStringLiteral("label with model"),
      [mesh, path](const RunControl& c) {
        auto r = std::make_shared<Result>();
        r->model = readSupervisedModel(path);  // IoError for a missing, foreign or corrupt file
        r->labels = labelMeshWithModel(r->model, *mesh, {}, c).labels;
        return std::any(std::shared_ptr<const Result>(std::move(r)));
      },
      [this, mesh, modelPath](std::any result) {
        if (m_doc->mesh() != mesh) return;  // another mesh was opened meanwhile
        const auto r = std::any_cast<std::shared_ptr<const Result>>(std::move(result));
        applyModelLabels(r->model, r->labels, tr("Label with model"));
        m_statusText->setText(
            tr("Labelled with %1 (%2 labels)").arg(QFileInfo(modelPath).fileName()).arg(r->model.labels.size()));
      });
}

void MainWindow::applyModelLabels(const SupervisedModel& model, const std::vector<int>& labels, const QString& text) {
  Labeling next = m_doc->labeling();
  std::vector<int> idOf(model.labels.size());
  for (std::size_t l = 0; l < model.labels.size(); ++l) {
    const bool existed = next.findLabel(model.labels[l]) >= 0;
    idOf[l] = next.labelId(model.labels[l]);
    if (!existed && l < model.colours.size()) next.colours[static_cast<std::size_t>(idOf[l])] = model.colours[l];
  }
  for (std::size_t f = 0; f < labels.size() && f < next.faceLabels.size(); ++f)
    next.faceLabels[f] = labels[f] >= 0 ? idOf[static_cast<std::size_t>(labels[f])] : kUnlabelled;
  m_doc->replaceLabeling(std::move(next), text);
}

bool MainWindow::labelLikeFolder() {
  namespace fs = std::filesystem;
  if (!m_doc->hasMesh() || m_doc->meshPath().isEmpty()) {
    m_statusText->setText(tr("Label like the labelled shapes: open a mesh file first"));
    return false;
  }
  const std::shared_ptr<const Mesh> mesh = m_doc->mesh();
  const fs::path meshPath(m_doc->meshPath().toStdU16String());
  const fs::path folder = meshPath.parent_path();
  // The training set's state: every label file of the folder's other meshes, with size and time.
  QString key = QString::fromStdU16String(folder.u16string());
  try {
    for (const fs::path& m : listMeshFiles(folder)) {
      if (sameFile(m, meshPath)) continue;
      if (const auto lp = findLabelFile(m)) {
        const QFileInfo info(QString::fromStdU16String(lp->u16string()));
        key += "|" + info.fileName() + ":" + QString::number(info.size()) + ":" +
               QString::number(info.lastModified().toMSecsSinceEpoch());
      }
    }
  } catch (const std::exception& e) {
    showError(tr("Label like the labelled shapes"), e);
    return false;
  }
  std::shared_ptr<const SupervisedModel> kept = key == m_likeKey ? m_likeModel : nullptr;
  FolderTrainingOptions fo;  // the defaults of `partscope-cli train` and Tools > Train model
  fo.train.descriptors.cacheDir = userCacheFolder("descriptors");
  fo.exclude = {meshPath};
  const fs::path cache = fo.train.descriptors.cacheDir;
  struct Result {
    std::shared_ptr<const SupervisedModel> model;
    std::vector<int> labels;
    int shapes = 0;  // trained on (0: the kept model)
  };
  m_statusText->setText(kept ? tr("labelling like the labelled shapes of the folder ...")
                             : tr("training on the labelled shapes of the folder, then labelling ..."));
  m_jobs->start(
      QStringLiteral("label like folder"),
      [mesh, folder, fo, cache, kept](const RunControl& c) {
        auto r = std::make_shared<Result>();
        r->model = kept;
        if (!r->model) {
          FolderTrainingResult t = trainFromFolders({folder}, fo, c);
          r->shapes = t.shapes;
          r->model = std::make_shared<const SupervisedModel>(std::move(t.trained.model));
        }
        r->labels = labelMeshWithModel(*r->model, *mesh, cache, c).labels;
        return std::any(std::shared_ptr<const Result>(std::move(r)));
      },
      [this, mesh, key](std::any result) {
        if (m_doc->mesh() != mesh) return;  // another mesh was opened meanwhile
        const auto r = std::any_cast<std::shared_ptr<const Result>>(std::move(result));
        m_likeReused = r->shapes == 0;
        m_likeModel = r->model;
        m_likeKey = key;
        applyModelLabels(*r->model, r->labels, tr("Label like the labelled shapes"));
        m_statusText->setText(
            m_likeReused ? tr("Labelled like the labelled shapes of the folder (the model trained before, %1 labels)")
                               .arg(r->model->labels.size())
                         : tr("Labelled like the %1 labelled shape(s) of the folder (%2 labels)")
                               .arg(r->shapes)
                               .arg(r->model->labels.size()));
      });
  return true;
}

void MainWindow::trainModelFromFolder(const QString& folder, const QString& modelPath) {
  namespace fs = std::filesystem;
  const fs::path dir(folder.toStdU16String()), out(modelPath.toStdU16String());
  FolderTrainingOptions fo;  // the defaults of `partscope-cli train`
  fo.train.descriptors.cacheDir = userCacheFolder("descriptors");
  m_statusText->setText(tr("training a model on the labelled shapes of %1 ...").arg(folder));
  m_jobs->start(
      QStringLiteral("train model"),
      [dir, out, fo](const RunControl& c) {
        auto r = std::make_shared<const FolderTrainingResult>(trainFromFolders({dir}, fo, c));
        c.throwIfCancelled();  // the last point where Cancel leaves nothing behind
        writeSupervisedModel(out, r->trained.model);
        return std::any(std::move(r));
      },
      [this, modelPath](std::any result) {
        const auto r = std::any_cast<std::shared_ptr<const FolderTrainingResult>>(std::move(result));
        m_lastModel = modelPath;
        const std::vector<std::string>& labels = r->trained.model.labels;
        QStringList names;
        for (const auto& n : labels) names << QString::fromStdString(n);
        QString text = tr("Model trained on %1 (%2 learn, %3 chose the weights), %4 labels (%5) in %6 s; "
                          "saved to %7")
                           .arg(r->shapes == 1 ? tr("1 shape") : tr("%1 shapes").arg(r->shapes))
                           .arg(r->learnShapes)
                           .arg(r->gridShapes)
                           .arg(labels.size())
                           .arg(names.join(QStringLiteral(", ")))
                           .arg(r->totalSeconds, 0, 'f', 1)
                           .arg(QDir::toNativeSeparators(modelPath));
        if (!r->skipped.empty()) text += tr(". Skipped %1 shapes without labels or unreadable").arg(r->skipped.size());
        m_statusText->setText(text);
        if (!qEnvironmentVariableIsSet("PARTSCOPE_NO_DIALOGS")) {
          QString details;
          for (const auto& w : r->trained.warnings) details += "\n" + QString::fromStdString(w);
          for (const auto& s : r->skipped) details += "\n" + QString::fromStdString(s);
          QMessageBox::information(this, tr("Train model"),
                                   text + tr(".\n\nEdit > Label with model labels the open shape with it.") + details);
        }
      });
}

QString MainWindow::shapesFolder() const {
  QString folder = m_dataset->folder();
  if (folder.isEmpty() && m_doc->hasMesh() && !m_doc->meshPath().isEmpty())
    folder = QFileInfo(m_doc->meshPath()).absolutePath();
  return folder.isEmpty() ? m_lastDir : folder;
}

void MainWindow::trainModelCommand() {
  // The training reads the label files, so unsaved paint on the open shape would be missed.
  if (m_doc->isModified() && !qEnvironmentVariableIsSet("PARTSCOPE_NO_DIALOGS")) {
    const auto a = QMessageBox::question(
        this, tr("Train model"),
        tr("The labels of %1 are not saved, and the training reads the saved label files. Save them first?")
            .arg(m_doc->meshPath()),
        QMessageBox::Save | QMessageBox::Ignore | QMessageBox::Cancel);
    if (a == QMessageBox::Cancel || (a == QMessageBox::Save && !saveLabels())) return;
  }
  const QString folder =
      QFileDialog::getExistingDirectory(this, tr("Folder of labelled shapes to train on"), shapesFolder());
  if (folder.isEmpty()) return;
  const QString model = QFileDialog::getSaveFileName(this, tr("Save the trained model"),
                                                     QDir(folder).filePath(QStringLiteral("partscope.model")),
                                                     tr("PartScope models (*.model)"));
  if (model.isEmpty()) return;
  trainModelFromFolder(folder, model);
}

void MainWindow::labelFolderWithModel(const QString& modelPath, const QString& folder, const QString& outDir) {
  namespace fs = std::filesystem;
  const fs::path model(modelPath.toStdU16String()), dir(folder.toStdU16String()), out(outDir.toStdU16String());
  const fs::path cache = userCacheFolder("descriptors");
  m_statusText->setText(tr("labelling the shapes of %1 ...").arg(folder));
  m_jobs->start(
      QStringLiteral("label folder"),
      [model, dir, out, cache](const RunControl& c) {
        const SupervisedModel m = readSupervisedModel(model);  // IoError for a missing, foreign or corrupt file
        return std::any(std::make_shared<const FolderLabelingResult>(labelFolder(m, dir, out, cache, c)));
      },
      [this, outDir](std::any result) {
        const auto r = std::any_cast<std::shared_ptr<const FolderLabelingResult>>(std::move(result));
        m_cosegOut = outDir;  // Edit > Apply result reads from here now
        QStringList problems;
        for (const auto& s : r->shapes)
          if (s.status != "ok") problems << QString::fromStdString(s.meshPath.filename().string() + ": " + s.status);
        QString text = tr("Labelled %1 of %2 shapes in %3 s into %4")
                           .arg(r->labelled)
                           .arg(r->shapes.size())
                           .arg(r->seconds, 0, 'f', 1)
                           .arg(QDir::toNativeSeparators(outDir));
        if (r->scored > 0)
          text += tr("; %1% on average against the %2 label files found beside the meshes")
                      .arg(100.0 * r->meanAccuracy, 0, 'f', 1)
                      .arg(r->scored);
        if (!problems.isEmpty()) text += tr(". Not labelled: ") + problems.join(QStringLiteral("; "));
        m_statusText->setText(text);
        if (!qEnvironmentVariableIsSet("PARTSCOPE_NO_DIALOGS"))
          QMessageBox::information(this, tr("Label folder with model"),
                                   text + tr(".\n\nEdit > Apply result loads the open shape's labels from there; "
                                             "View > Set overview (Ctrl+G) shows every shape's."));
      });
}

void MainWindow::labelFolderCommand() {
  const QString model =
      QFileDialog::getOpenFileName(this, tr("Model to label with"), m_lastModel.isEmpty() ? m_lastDir : m_lastModel,
                                   tr("PartScope models (*.model);;All files (*)"));
  if (model.isEmpty()) return;
  const QString folder = QFileDialog::getExistingDirectory(this, tr("Folder of shapes to label"), shapesFolder());
  if (folder.isEmpty()) return;
  const QString out = QFileDialog::getExistingDirectory(this, tr("Output folder for the labels"), folder);
  if (out.isEmpty()) return;
  labelFolderWithModel(model, folder, out);
}

void MainWindow::startCosegmentation(const CosegRequest& request) {
  namespace fs = std::filesystem;
  const fs::path folder(request.folder.toStdU16String()), out(request.outDir.toStdU16String());
  CosegOptions o;  // the fixed defaults of docs/RESULTS.md; L and the refinement from the dialog
  o.numLabels = request.guided ? 0 : std::max(1, request.labels);  // guided: L from the examples
  o.refine = !request.initialOnly;
  o.seed = request.seed;
  o.ensembleRuns = std::max(1, request.runs);
  o.cacheFolder = userCacheFolder("coseg");
  if (!request.guided && request.labelsTo > o.numLabels) {
    m_statusText->setText(
        tr("co-segmenting %1 for L = %2..%3 ...").arg(request.folder).arg(o.numLabels).arg(request.labelsTo));
    m_jobs->start(
        QStringLiteral("co-segment"),
        [folder, out, o, to = request.labelsTo](const RunControl& c) {
          const ShapeSet set = loadCosegFolder(folder, out, false, c.sub(0.0, 0.1));
          auto sweep = std::make_shared<CosegSweepResult>(
              cosegmentLabelRange(set, o, o.numLabels, to, out, {{"folder", folder.string()}}, c.sub(0.1, 1.0)));
          return std::any(std::shared_ptr<const CosegSweepResult>(std::move(sweep)));
        },
        [this, request](std::any result) {
          const auto sweep = std::any_cast<std::shared_ptr<const CosegSweepResult>>(std::move(result));
          if (!sweep->runs.empty()) m_cosegOut = QString::fromStdString(sweep->runs.front().folder.string());
          m_cosegSummary = tr("Co-segmented %1 for L = %2..%3 into %4 (one folder per L; table: %5)")
                               .arg(QDir::toNativeSeparators(request.folder))
                               .arg(request.labels)
                               .arg(request.labelsTo)
                               .arg(QDir::toNativeSeparators(request.outDir))
                               .arg(QString::fromStdString(sweep->table.filename().string()));
          m_statusText->setText(m_cosegSummary);
          auto* dialog = new CosegSweepDialog(*sweep, request.folder, this);
          connect(dialog, &CosegSweepDialog::showOverview, this, [this](const QString& shapes, const QString& result) {
            m_cosegOut = result;  // Edit > Apply result and Set overview read this L's files now
            showSetOverview(shapes, result);
          });
          dialog->show();
          emit sweepShown(dialog);
        });
    return;
  }
  struct Result {
    CosegOutputResult written;
    int numLabels = 0, numSegments = 0, examples = 0;
    double seconds = 0.0;
    std::vector<std::string> notes;  // set-level remarks of core (L reduced, thinly spread clusters)
    // Against the folder's own label files, when it has any (not in guided mode, whose examples
    // keep their labels): eq. 4.12 with one matching for the set, as `eval coseg` reports.
    int scored = 0;
    double initialAgreement = 0.0, refinedAgreement = 0.0;
  };
  m_statusText->setText(tr("co-segmenting %1 ...").arg(request.folder));
  m_jobs->start(
      QStringLiteral("co-segment"),
      [folder, out, o, guided = request.guided](const RunControl& c) mutable {
        const auto t0 = std::chrono::steady_clock::now();
        const ShapeSet set = loadCosegFolder(folder, out, guided, c.sub(0.0, 0.1));
        if (guided) setGuidedLabels(o, set, folder);  // InvalidInput: no labelled shape in the folder
        const CosegResult r = cosegment(cosegInputs(set, guided), o, c.sub(0.1, 0.97));
        c.throwIfCancelled();  // the last point where Cancel leaves nothing behind
        auto res = std::make_shared<Result>();
        res->numLabels = r.numLabels;
        res->numSegments = r.numSegments;
        for (const CosegShapeResult& s : r.shapes) res->examples += s.example;
        res->notes = r.notes;
        if (!guided) {
          std::vector<std::size_t> idx(set.shapes.size());
          for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = k;
          const CosegEvaluation ev = evaluateCoseg(set, idx, r);
          res->scored = static_cast<int>(ev.evaluated.size());
          res->initialAgreement = ev.initial.mean;
          res->refinedAgreement = ev.refined.mean;
        }
        res->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        res->written =
            writeCosegOutput(out, cosegMeshes(set), r, o, {{"folder", folder.string()}, {"seconds", res->seconds}});
        return std::any(std::shared_ptr<const Result>(std::move(res)));
      },
      [this, request](std::any result) {
        const auto r = std::any_cast<std::shared_ptr<const Result>>(std::move(result));
        m_cosegOut = request.outDir;
        QStringList problems;
        for (const auto& s : r->written.shapes)
          if (s.status != "ok") problems << QString::fromStdString(s.name + ": " + s.status);
        QString how = r->examples > 0 ? tr(", guided by %1 labelled shapes").arg(r->examples) : QString();
        if (request.seed != 1) how += tr(", seed %1").arg(request.seed);
        if (request.runs > 1) how += tr(", voted over %1 seeds").arg(request.runs);
        m_cosegSummary = tr("Co-segmented %1 of %2 shapes into %3 labels (%4 segments%5) in %6 s; written to %7")
                             .arg(r->written.written)
                             .arg(r->written.shapes.size())
                             .arg(r->numLabels)
                             .arg(r->numSegments)
                             .arg(how)
                             .arg(r->seconds, 0, 'f', 1)
                             .arg(QDir::toNativeSeparators(request.outDir));
        if (!problems.isEmpty()) m_cosegSummary += tr(". Not labelled: ") + problems.join(QStringLiteral("; "));
        if (r->scored > 0)
          m_cosegSummary += request.initialOnly
                                ? tr(". Against the label files of %1 shapes: %2% (eq. 4.12, one matching for the set)")
                                      .arg(r->scored)
                                      .arg(100.0 * r->initialAgreement, 0, 'f', 1)
                                : tr(". Against the label files of %1 shapes: initial %2%, refined %3% (eq. 4.12, one "
                                     "matching for the set)")
                                      .arg(r->scored)
                                      .arg(100.0 * r->initialAgreement, 0, 'f', 1)
                                      .arg(100.0 * r->refinedAgreement, 0, 'f', 1);
        for (const std::string& note : r->notes) m_cosegSummary += QStringLiteral(". ") + QString::fromStdString(note);
        m_statusText->setText(m_cosegSummary);
        if (!qEnvironmentVariableIsSet("PARTSCOPE_NO_DIALOGS"))
          QMessageBox::information(this, tr("Co-segment dataset"),
                                   m_cosegSummary + tr(".\n\nEdit > Apply result loads the labels of the open "
                                                       "shape; View > Set overview (Ctrl+G) shows the whole set."));
      });
}

void MainWindow::cosegmentDatasetCommand() {
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Co-segment dataset"));
  auto* form = new QFormLayout(&dialog);
  const QString folder = shapesFolder();
  auto* folderEdit = new QLineEdit(folder, &dialog);
  auto* outEdit = new QLineEdit(folder.isEmpty() ? QString() : folder + "/coseg", &dialog);
  auto browse = [&dialog](QLineEdit* edit, const QString& title) {
    auto* row = new QWidget(&dialog);
    auto* layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(edit, 1);
    auto* button = new QPushButton(QObject::tr("Browse..."), row);
    QObject::connect(button, &QPushButton::clicked, &dialog, [&dialog, edit, title] {
      const QString d = QFileDialog::getExistingDirectory(&dialog, title, edit->text());
      if (!d.isEmpty()) edit->setText(d);
    });
    layout->addWidget(button);
    return row;
  };
  form->addRow(tr("Shapes folder:"), browse(folderEdit, tr("Folder of meshes of one family")));
  auto* labels = new QSpinBox(&dialog);
  labels->setRange(1, 64);
  labels->setValue(m_doc->hasMesh() && m_doc->labeling().numLabels() >= 2 ? m_doc->labeling().numLabels() : 4);
  labels->setToolTip(tr("L: the maximum number of part classes"));
  auto* labelsRow = new QWidget(&dialog);
  auto* labelsLayout = new QHBoxLayout(labelsRow);
  labelsLayout->setContentsMargins(0, 0, 0, 0);
  labelsLayout->addWidget(labels);
  auto* range = new QCheckBox(tr("try every L up to"), labelsRow);
  range->setToolTip(
      tr("One result per L (each in its own folder L<L>), and a table to choose L by; the "
         "descriptors are computed once"));
  auto* labelsTo = new QSpinBox(labelsRow);
  labelsTo->setRange(1, 64);
  labelsTo->setValue(labels->value() + 2);
  labelsTo->setEnabled(false);
  QObject::connect(range, &QCheckBox::toggled, labelsTo, &QSpinBox::setEnabled);
  labelsLayout->addWidget(range);
  labelsLayout->addWidget(labelsTo);
  labelsLayout->addStretch(1);
  form->addRow(tr("Part classes (L):"), labelsRow);
  form->addRow(tr("Output folder:"), browse(outEdit, tr("Output folder")));
  auto* initialOnly = new QCheckBox(tr("Initial labeling only (no graph-cut refinement)"), &dialog);
  form->addRow(initialOnly);
  auto* guided =
      new QCheckBox(tr("Guided by the labelled shapes of the folder (L and names from their labels)"), &dialog);
  guided->setToolTip(
      tr("Shapes with a label file keep their labels; the others take those labels' names. "
         "With labelled shapes, Tools > Train model usually labels the rest better."));
  QObject::connect(guided, &QCheckBox::toggled, labels, [labels, range, labelsTo](bool on) {
    labels->setEnabled(!on);
    range->setEnabled(!on);
    labelsTo->setEnabled(!on && range->isChecked());
  });
  form->addRow(guided);
  auto* seed = new QSpinBox(&dialog);
  seed->setRange(1, 999999);
  seed->setValue(1);
  seed->setToolTip(
      tr("The directions of the shape-diameter rays. The result depends on them: if a part came out wrong, "
         "another seed is another draw"));
  auto* runs = new QSpinBox(&dialog);
  runs->setRange(1, 9);
  runs->setValue(1);
  runs->setToolTip(
      tr("Co-segment with this many seeds (seed, seed + 1, ...) and give every face the label most runs "
         "agree on: steadier on most sets, at this many times the cost"));
  auto* seedRow = new QWidget(&dialog);
  auto* seedLayout = new QHBoxLayout(seedRow);
  seedLayout->setContentsMargins(0, 0, 0, 0);
  seedLayout->addWidget(seed);
  seedLayout->addWidget(new QLabel(tr("vote over"), seedRow));
  seedLayout->addWidget(runs);
  seedLayout->addWidget(new QLabel(tr("runs"), seedRow));
  seedLayout->addStretch(1);
  form->addRow(tr("Seed:"), seedRow);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  form->addRow(buttons);
  if (dialog.exec() != QDialog::Accepted) return;
  if (folderEdit->text().isEmpty() || outEdit->text().isEmpty()) {
    QMessageBox::warning(this, tr("Co-segment dataset"), tr("Choose a shapes folder and an output folder."));
    return;
  }
  if (range->isChecked() && !guided->isChecked() &&
      (labelsTo->value() <= labels->value() || labelsTo->value() > labels->value() + 15)) {
    QMessageBox::warning(this, tr("Co-segment dataset"),
                         tr("Every L up to %1: choose a last L above %2 and at most %3.")
                             .arg(labelsTo->value())
                             .arg(labels->value())
                             .arg(labels->value() + 15));
    return;
  }
  startCosegmentation({folderEdit->text(), labels->value(), outEdit->text(), initialOnly->isChecked(),
                       guided->isChecked(), range->isChecked() ? labelsTo->value() : 0,
                       static_cast<std::uint64_t>(seed->value()), runs->value()});
}

void MainWindow::setOverviewCommand() {
  const QString folder = shapesFolder();
  if (folder.isEmpty() || !QFileInfo(folder).isDir()) {
    m_statusText->setText(tr("Set overview: open a mesh or a folder of shapes first"));
    return;
  }
  if (m_cosegOut.isEmpty()) {
    showSetOverview(folder);
    return;
  }
  const QString result = QDir::toNativeSeparators(m_cosegOut);
  const QStringList choices{tr("The label files beside the meshes"), tr("The last result (%1)").arg(result),
                            tr("The last result in the colours of the label files beside the meshes, with each "
                               "shape's agreement")};
  int pick = 1;
  if (!qEnvironmentVariableIsSet("PARTSCOPE_NO_DIALOGS")) {
    bool ok = false;
    const QString choice = QInputDialog::getItem(this, tr("Set overview"), tr("Colour the shapes of %1 by").arg(folder),
                                                 choices, 1, false, &ok);
    if (!ok) return;
    pick = static_cast<int>(choices.indexOf(choice));
  }
  showSetOverview(folder, pick == 0 ? QString() : m_cosegOut, pick == 2);
}

void MainWindow::showSetOverview(const QString& folder, const QString& labelsFolder, bool matchTruth) {
  m_statusText->setText(tr("set overview: loading the shapes of %1 ...").arg(folder));
  m_jobs->start(
      QStringLiteral("set overview"),
      [folder, labelsFolder, matchTruth](const RunControl& c) {
        return std::any(std::make_shared<OverviewInput>(loadOverviewInput(folder, labelsFolder, matchTruth, c)));
      },
      [this, folder, labelsFolder, matchTruth](std::any result) {
        auto input = std::any_cast<std::shared_ptr<OverviewInput>>(std::move(result));
        if (input->set.shapes.empty()) {
          m_statusText->setText(tr("Set overview: no meshes in %1").arg(folder));
          return;
        }
        OverviewSheet sheet;
        QApplication::setOverrideCursor(Qt::WaitCursor);
        try {
          sheet = renderOverviewInput(std::move(*input), 160);
        } catch (const std::exception& e) {
          QApplication::restoreOverrideCursor();
          showError(tr("Set overview"), e);
          return;
        }
        QApplication::restoreOverrideCursor();
        auto* dialog = new SetOverviewDialog(std::move(sheet), tr("Set overview: %1").arg(folder), labelsFolder, this);
        connect(dialog, &SetOverviewDialog::openShape, this, [this](const QString& path, const QString& applyFrom) {
          if (!maybeSave()) return;
          m_applyAfterOpen = {path, applyFrom};  // afterOpen applies it to this mesh only
          openPath(path);
        });
        if (!labelsFolder.isEmpty() && !matchTruth) {
          dialog->enableNaming(folder);
          connect(dialog, &SetOverviewDialog::namePartsRequested, this, &MainWindow::nameResultParts);
        }
        m_statusText->setText(tr("Set overview of %1 (%2)").arg(folder, dialog->sheet().labelsSource));
        dialog->show();
        emit overviewShown(dialog);
      });
}

void MainWindow::nameResultParts(const QString& shapesFolder, const QString& resultFolder,
                                 const std::vector<std::pair<std::string, std::string>>& renames,
                                 const QString& outFolder) {
  m_statusText->setText(tr("naming the parts of %1 ...").arg(QDir::toNativeSeparators(resultFolder)));
  m_jobs->start(
      QStringLiteral("name parts"),
      [shapesFolder, resultFolder, renames, outFolder](const RunControl& c) {
        return reportedWork<RenameResultFolderReport>([&] {
          RenameResultFolderReport report = renameResultFolder(shapesFolder.toStdString(), resultFolder.toStdString(),
                                                               renames, outFolder.toStdString(), c);
          if (report.written.empty())
            throw InvalidInput(tr("No result file of %1 fits a mesh of %2.")
                                   .arg(QDir::toNativeSeparators(resultFolder), QDir::toNativeSeparators(shapesFolder))
                                   .toStdString());
          return report;
        });
      },
      [this, shapesFolder, outFolder](std::any result) {
        const auto o = reportedResult<RenameResultFolderReport>(std::move(result));
        if (!o->error.isEmpty()) {
          m_statusText->setText(tr("Name the parts: %1").arg(o->error));
          if (!qEnvironmentVariableIsSet("PARTSCOPE_NO_DIALOGS"))
            QMessageBox::warning(this, tr("Name the parts"), o->error);
          return;
        }
        m_cosegOut = outFolder;  // Edit > Apply result and the overview read the named files now
        QString text = tr("Named the labels of %1 result files into %2")
                           .arg(o->report.written.size())
                           .arg(QDir::toNativeSeparators(outFolder)) +
                       skippedText(o->report.skipped);
        for (const std::string& n : o->report.unusedNames)
          text += tr(". No result file has a label '%1'").arg(QString::fromStdString(n));
        m_statusText->setText(text);
        showSetOverview(shapesFolder, outFolder);
      });
}

bool MainWindow::applyCosegResult(const QString& outDir) {
  if (!m_doc->hasMesh() || m_doc->meshPath().isEmpty()) {
    m_statusText->setText(tr("Apply co-segmentation result: open a mesh first"));
    return false;
  }
  QString dir = outDir.isEmpty() ? m_cosegOut : outDir;
  if (dir.isEmpty()) dir = QFileDialog::getExistingDirectory(this, tr("Folder of a co-segmentation result"), m_lastDir);
  if (dir.isEmpty()) return false;
  const std::filesystem::path meshPath(m_doc->meshPath().toStdU16String());
  const std::filesystem::path labelPath =
      std::filesystem::path(dir.toStdU16String()) / (meshPath.stem().string() + ".json");
  try {
    if (!std::filesystem::exists(labelPath))
      throw IoError(labelPath.string(), "no co-segmentation result for this shape in that folder");
    Labeling labels = readLabels(labelPath, *m_doc->mesh());  // InvalidInput: face count differs
    m_doc->replaceLabeling(std::move(labels), tr("Apply co-segmentation result"));
  } catch (const std::exception& e) {
    showError(tr("Apply co-segmentation result"), e);
    return false;
  }
  m_statusText->setText(tr("Applied %1").arg(QString::fromStdString(labelPath.string())));
  return true;
}

void MainWindow::startShapeDiameter() {
  if (!m_doc->hasMesh()) return;
  std::shared_ptr<const Mesh> mesh = m_doc->mesh();
  m_jobs->start(
      QStringLiteral("shape diameter"),
      [mesh](const RunControl& c) { return std::any(computeShapeDiameter(*mesh, {}, c)); },
      [this, mesh](std::any result) {
        if (!m_sdfAction->isChecked() || m_doc->mesh() != mesh) return;  // switched off or another mesh
        auto sdf = std::any_cast<ShapeDiameterResult>(std::move(result));
        m_sdfMesh = mesh;  // the Pick tool shows these values from now on
        m_sdf.assign(sdf.values.data(), sdf.values.data() + sdf.values.size());
        m_sdfNormalised.assign(sdf.normalized.data(), sdf.normalized.data() + sdf.normalized.size());
        const Eigen::VectorXd& v = sdf.normalized;
        m_view->setFaceScalars(std::vector<double>(v.data(), v.data() + v.size()), tr("shape diameter (normalised)"));
        m_view->setColourMode(widgets::MeshView::ColourMode::Scalar);
        // Shown: a later cancelled re-run (another mesh) falls back to labels, not to stale areas.
        m_viewBeforeSdf = ScalarView::None;
      },
      [this](std::exception_ptr) { revertShapeDiameter(); });  // the message box comes from failed()
}

bool MainWindow::showBilateralMap(int from, int to) {
  m_previousPickedFace = from;
  m_pickedFace = to;
  if (m_bilateralAction->isChecked())
    startBilateralMap(from, to);  // already on: recompute for these faces
  else
    m_bilateralAction->setChecked(true);
  return m_bilateralAction->isChecked();
}

namespace {
struct BilateralView {
  std::vector<double> binOfFace;  // 1..bins in the region, NaN elsewhere
  Eigen::VectorXd histogram;
  double delta = 0.0;  // d(from, to), units sqrt(area)
  double regionArea = 0.0;
  std::size_t regionFaces = 0;
};
}  // namespace

void MainWindow::startBilateralMap(int from, int to) {
  const int F = m_doc->hasMesh() ? m_doc->mesh()->numFaces() : 0;
  if (from < 0 || to < 0 || from >= F || to >= F || from == to) {
    m_statusText->setText(tr("Bilateral map: pick two different faces with the Pick tool first"));
    m_bilateralAction->setChecked(false);
    return;
  }
  std::shared_ptr<const Mesh> mesh = m_doc->mesh();
  m_jobs->start(
      QStringLiteral("bilateral map"),
      [mesh, from, to](const RunControl& c) {
        const BilateralMapOptions o;  // the thesis's b = 20, theta = 0.35
        const FeatureSet fs = featureSetFromFaces(*mesh, {from, to}, c);
        BilateralView v;
        std::vector<int> region, bins;
        v.histogram = bilateralMap(*mesh, fs, 0, 1, o, &region, &bins);
        v.delta = fs.distances(0, to);
        v.binOfFace.assign(static_cast<std::size_t>(mesh->numFaces()), std::numeric_limits<double>::quiet_NaN());
        for (std::size_t k = 0; k < region.size(); ++k) {
          v.binOfFace[static_cast<std::size_t>(region[k])] = 1 + bins[k];  // shown as 1..b
          v.regionArea += mesh->faceAreas()[region[k]];
        }
        v.regionFaces = region.size();
        return std::any(std::move(v));
      },
      [this, mesh, from, to](std::any result) {
        if (!m_bilateralAction->isChecked() || m_doc->mesh() != mesh) return;
        auto v = std::any_cast<BilateralView>(std::move(result));
        m_view->setFaceScalars(v.binOfFace, tr("bilateral map bin (face %1 -> %2)").arg(from).arg(to));
        m_view->setColourMode(widgets::MeshView::ColourMode::Scalar);
        QString bins;
        for (Eigen::Index b = 0; b < v.histogram.size(); ++b) bins += QString(" %1").arg(v.histogram[b], 0, 'f', 3);
        m_statusText->setText(tr("bilateral map face %1 -> %2: geodesic distance %3 sqrt(area), region %4 faces "
                                 "(%5% of the area); bins:%6")
                                  .arg(from)
                                  .arg(to)
                                  .arg(v.delta, 0, 'f', 3)
                                  .arg(v.regionFaces)
                                  .arg(100.0 * v.regionArea / mesh->totalArea(), 0, 'f', 1)
                                  .arg(bins));
        if (v.regionFaces == 0) m_statusText->setText(tr("bilateral map: the two faces are not connected"));
      },
      [this](std::exception_ptr) { m_bilateralAction->setChecked(false); });
}

namespace {
struct MatchView {
  std::shared_ptr<const Mesh> other;
  PartialMatchResult result;
  std::vector<int> patchesA, patchesB;  // per face: match index or -1
};

// One side of a window that shows two meshes: caption above the view (none when empty), the
// view's object name, the mesh and its per-face labels in colours.
struct ViewSide {
  QString caption;
  QString viewName;
  std::shared_ptr<const Mesh> mesh;
  const std::vector<int>* labels = nullptr;
  const std::vector<Rgb>* colours = nullptr;
};
struct TwoViewDialog {
  QDialog* dialog = nullptr;
  QVBoxLayout* layout = nullptr;
  widgets::MeshView* views[2] = {nullptr, nullptr};
};
// A new non-modal window (objectName, title) with the two sides next to each other in label
// colours; callers add their controls and summary to `layout` and show it. The correspondence,
// comparison and part-correspondence windows are built with it.
TwoViewDialog twoViewDialog(QWidget* parent, const QString& objectName, const QString& title,
                            const std::array<ViewSide, 2>& sides) {
  TwoViewDialog d;
  d.dialog = new QDialog(parent);
  d.dialog->setObjectName(objectName);
  d.dialog->setWindowTitle(title);
  d.layout = new QVBoxLayout(d.dialog);
  auto* row = new QHBoxLayout;
  for (int k = 0; k < 2; ++k) {
    auto* column = new QVBoxLayout;
    if (!sides[k].caption.isEmpty()) column->addWidget(new QLabel(sides[k].caption, d.dialog));
    auto* view = new widgets::MeshView(d.dialog);
    view->setObjectName(sides[k].viewName);
    view->setMinimumSize(320, 320);
    view->setMesh(sides[k].mesh);
    view->setLabels(*sides[k].labels, *sides[k].colours);
    view->setColourMode(widgets::MeshView::ColourMode::Labels);
    column->addWidget(view, 1);
    row->addLayout(column);
    d.views[k] = view;
  }
  d.layout->addLayout(row, 1);
  return d;
}
// The wrapping, selectable summary line under a two-view window's meshes.
void addSummary(const TwoViewDialog& d, const QString& text, const QString& objectName) {
  auto* label = new QLabel(text, d.dialog);
  label->setObjectName(objectName);
  label->setWordWrap(true);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  d.layout->addWidget(label);
}
}  // namespace

bool MainWindow::matchWithShape(const QString& path) {
  if (!m_doc->hasMesh()) return false;
  std::shared_ptr<const Mesh> mesh = m_doc->mesh();
  const QString nameA = QFileInfo(m_doc->meshPath()).fileName(), nameB = QFileInfo(path).fileName();
  m_statusText->setText(tr("matching %1 with %2 ...").arg(nameA, nameB));
  m_jobs->start(
      QStringLiteral("partial matching"),
      [mesh, path](const RunControl& c) {
        MatchView v;
        v.other = std::make_shared<const Mesh>(readMesh(std::filesystem::path(path.toStdU16String())));
        c.throwIfCancelled();
        v.result = matchPartial(*mesh, *v.other, {}, c);  // the thesis's parameters
        std::vector<int> fa, fb;
        for (const PointMatch& m : v.result.matches) {
          fa.push_back(m.featureA);
          fb.push_back(m.featureB);
        }
        // Patches of 4% of sqrt(area) around each matched point: visible, and disjoint for 50 samples.
        constexpr double kPatchRadius = 0.04;
        v.patchesA = featurePatches(*mesh, v.result.featuresA, fa, kPatchRadius);
        v.patchesB = featurePatches(*v.other, v.result.featuresB, fb, kPatchRadius);
        // Matching is not one-to-one: points of A that share a point of B share its colour (the
        // first match of that point, which is also what its patch on B carries).
        std::vector<int> colourOf(fb.size());
        for (std::size_t k = 0; k < fb.size(); ++k)
          colourOf[k] = static_cast<int>(std::find(fb.begin(), fb.end(), fb[k]) - fb.begin());
        for (int& l : v.patchesA)
          if (l >= 0) l = colourOf[static_cast<std::size_t>(l)];
        return std::any(std::move(v));
      },
      [this, mesh, nameA, nameB](std::any result) {
        if (m_doc->mesh() != mesh) return;  // another mesh was opened meanwhile
        auto v = std::any_cast<MatchView>(std::move(result));
        std::vector<Rgb> colours;
        for (std::size_t k = 0; k < v.result.matches.size(); ++k)
          colours.push_back(defaultLabelColour(static_cast<int>(k)));
        delete m_matchDialog;
        const TwoViewDialog d =
            twoViewDialog(this, "correspondenceDialog", tr("Correspondence: %1 and %2").arg(nameA, nameB),
                          {ViewSide{{}, "matchViewA", mesh, &v.patchesA, &colours},
                           ViewSide{{}, "matchViewB", v.other, &v.patchesB, &colours}});
        m_matchDialog = d.dialog;
        addSummary(d,
                   tr("%1 matches kept of %2 feature points (bilateral maps, %3 candidates after voting). "
                      "Patches of the same colour are matched points. partscope-cli partial writes them as JSON.")
                       .arg(v.result.matches.size())
                       .arg(v.result.featuresA.faces.size())
                       .arg(v.result.candidates.size()),
                   "matchSummary");
        m_matchDialog->resize(900, 520);
        m_matchDialog->show();
        m_statusText->setText(tr("matched %1 with %2: %3 point pairs").arg(nameA, nameB).arg(v.result.matches.size()));
      });
  return true;
}

bool MainWindow::compareWithLabels(const QString& path) {
  if (!m_doc->hasMesh()) {
    m_statusText->setText(tr("Compare with labels: open a mesh first"));
    return false;
  }
  const std::shared_ptr<const Mesh> mesh = m_doc->mesh();
  const Labeling& labels = m_doc->labeling();
  Labeling reference;
  LabelComparisonResult r;
  try {
    reference = readLabels(std::filesystem::path(path.toStdU16String()), *mesh);  // IoError names the file
    r = compareLabelings(*mesh, labels, reference);
  } catch (const std::exception& e) {
    showError(tr("Compare with labels"), e);
    return false;
  }
  // The reference's labels in the colours of the labels matched to them (their own when unmatched).
  std::vector<Rgb> referenceColours = reference.colours;
  for (int i = 0; i < labels.numLabels(); ++i)
    if (const int j = r.labelToReference[static_cast<std::size_t>(i)]; j >= 0)
      referenceColours[static_cast<std::size_t>(j)] = labels.colours[static_cast<std::size_t>(i)];
  // Differences view: 0 agree (light grey), 1 differ (red); faces the reference leaves unlabelled
  // stay unlabelled (darker grey).
  std::vector<int> diff(r.differs.size(), kUnlabelled);
  for (std::size_t f = 0; f < diff.size(); ++f)
    if (reference.faceLabels[f] >= 0) diff[f] = r.differs[f] ? 1 : 0;
  const std::vector<Rgb> diffColours{Rgb{215, 215, 215}, Rgb{230, 25, 75}};

  auto name = [](const Labeling& l, int id) {
    return id < 0 ? tr("(unlabelled)") : QString::fromStdString(l.names[static_cast<std::size_t>(id)]);
  };
  const double compared = r.comparedArea;
  auto pct = [compared](double a) { return compared > 0.0 ? 100.0 * a / compared : 0.0; };
  const QString meshName = QFileInfo(m_doc->meshPath()).fileName(), fileName = QFileInfo(path).fileName();
  QString summary =
      tr("Agreement %1% of the area that %2 labels (eq. 4.12, %2 as the reference; labels matched %3). %4 of %5 "
         "faces differ.")
          .arg(100.0 * r.agreement, 0, 'f', 1)
          .arg(fileName)
          .arg(r.matchingUsed == LabelMatching::ByName ? tr("by name") : tr("by the best one-to-one matching"))
          .arg(r.differingFaces)
          .arg(mesh->numFaces());
  QStringList parts;
  for (int j = 0; j < reference.numLabels(); ++j) {
    QStringList matched;  // the open labeling's labels matched to reference part j
    for (int i = 0; i < labels.numLabels(); ++i)
      if (r.labelToReference[static_cast<std::size_t>(i)] == j) matched << name(labels, i);
    const ReferencePartAgreement& p = r.parts[static_cast<std::size_t>(j)];
    parts << tr("%1 (%2) %3")
                 .arg(QString::fromStdString(p.name), matched.isEmpty() ? tr("unmatched") : matched.join(", "))
                 .arg(p.iou, 0, 'f', 2);
  }
  if (!parts.isEmpty()) summary += tr("\nIoU per part: %1.").arg(parts.join(", "));
  QStringList confusions;
  for (std::size_t k = 0; k < r.confusions.size() && k < 3; ++k)
    confusions << tr("%1 where the reference has %2 (%3%)")
                      .arg(name(labels, r.confusions[k].label), name(reference, r.confusions[k].referenceLabel))
                      .arg(pct(r.confusions[k].area), 0, 'f', 1);
  if (!confusions.isEmpty()) summary += tr("\nLargest confusions: %1.").arg(confusions.join("; "));

  delete m_compareDialog;
  const TwoViewDialog d = twoViewDialog(
      this, "compareDialog", tr("Compare: %1 and %2").arg(meshName, fileName),
      {ViewSide{tr("Open labeling (%1)").arg(meshName), "compareViewA", mesh, &labels.faceLabels, &labels.colours},
       ViewSide{tr("Reference: %1").arg(fileName), "compareViewB", mesh, &reference.faceLabels, &referenceColours}});
  m_compareDialog = d.dialog;
  widgets::MeshView* const sides[2] = {d.views[0], d.views[1]};
  widgets::VtkViewport::linkCameras(sides[0], sides[1]);
  auto* differences = new QCheckBox(tr("Show differences (red: the two disagree)"), m_compareDialog);
  differences->setObjectName("compareDifferences");
  connect(differences, &QCheckBox::toggled, m_compareDialog,
          [a = sides[0], b = sides[1], diff, diffColours, labels = labels.faceLabels, colours = labels.colours,
           refLabels = reference.faceLabels, referenceColours](bool on) {
            a->setLabels(on ? diff : labels, on ? diffColours : colours);
            b->setLabels(on ? diff : refLabels, on ? diffColours : referenceColours);
          });
  d.layout->addWidget(differences);
  addSummary(d, summary, "compareSummary");
  m_compareDialog->resize(900, 560);
  m_compareDialog->show();
  m_statusText->setText(tr("compared with %1: agreement %2%").arg(fileName).arg(100.0 * r.agreement, 0, 'f', 1));
  return true;
}

bool MainWindow::partCorrespondence(const QString& modelPath, const QString& otherPath) {
  if (!m_doc->hasMesh()) {
    m_statusText->setText(tr("Part correspondence: open a mesh first"));
    return false;
  }
  const std::shared_ptr<const Mesh> mesh = m_doc->mesh();
  const QString nameA = QFileInfo(m_doc->meshPath()).fileName(), nameB = QFileInfo(otherPath).fileName();
  const std::filesystem::path modelFile(modelPath.toStdU16String()), otherFile(otherPath.toStdU16String());
  const std::filesystem::path cache = userCacheFolder("descriptors");
  struct Result {
    SupervisedModel model;
    std::shared_ptr<const Mesh> other;
    CorrespondenceResult corr;
    bool content = true;
  };
  m_statusText->setText(tr("putting %1 and %2 in part correspondence ...").arg(nameA, nameB));
  m_jobs->start(
      QStringLiteral("part correspondence"),
      [mesh, modelFile, otherFile, cache](const RunControl& c) {
        auto r = std::make_shared<Result>();
        r->model = readSupervisedModel(modelFile);  // IoError: missing, foreign, corrupt
        r->other = LabelDocument::loadMesh(QString::fromStdU16String(otherFile.u16string())).mesh;
        CorrespondOptions o;
        o.content = !r->model.pairClassifier.stumps.empty();  // one training shape: knowledge only
        o.descriptorCache = cache;
        r->content = o.content;
        r->corr = correspondShapes(r->model, *mesh, *r->other, o, c);
        return std::any(std::shared_ptr<const Result>(std::move(r)));
      },
      [this, mesh, nameA, nameB](std::any result) {
        if (m_doc->mesh() != mesh) return;  // another mesh was opened meanwhile
        const auto r = std::any_cast<std::shared_ptr<const Result>>(std::move(result));
        std::vector<Rgb> colours = r->model.colours;
        for (std::size_t l = colours.size(); l < r->model.labels.size(); ++l)
          colours.push_back(defaultLabelColour(static_cast<int>(l)));
        QStringList parts;
        int matched = 0;
        for (const CorrespondedPart& p : r->corr.parts) {
          matched += p.matched();
          parts << tr("%1: %2% / %3% of the area, %4 / %5 piece(s)%6")
                       .arg(QString::fromStdString(r->model.labels[static_cast<std::size_t>(p.label)]))
                       .arg(100.0 * p.areaA, 0, 'f', 1)
                       .arg(100.0 * p.areaB, 0, 'f', 1)
                       .arg(p.segmentsA)
                       .arg(p.segmentsB)
                       .arg(p.matched()   ? QString()
                            : p.segmentsA ? tr(", only on %1").arg(nameA)
                                          : tr(", only on %1").arg(nameB));
        }
        const QString how = r->content
                                ? tr("%1 inter-mesh arcs from feature pairing").arg(r->corr.joint.arcs.size())
                                : tr("knowledge only: the model was trained on one shape and has no pair classifier");
        const QString summary = tr("%1 of %2 parts matched (joint labeling of thesis chapter 3, %3). Per part, %4 / "
                                   "%5:\n%6")
                                    .arg(matched)
                                    .arg(r->corr.parts.size())
                                    .arg(how)
                                    .arg(nameA, nameB)
                                    .arg(parts.join("\n"));
        delete m_partDialog;
        const TwoViewDialog d =
            twoViewDialog(this, "partCorrespondenceDialog", tr("Part correspondence: %1 and %2").arg(nameA, nameB),
                          {ViewSide{nameA, "partViewA", mesh, &r->corr.joint.labelsA, &colours},
                           ViewSide{nameB, "partViewB", r->other, &r->corr.joint.labelsB, &colours}});
        m_partDialog = d.dialog;
        addSummary(d, summary, "partSummary");
        auto* apply = new QPushButton(tr("Use these labels for the open shape"), m_partDialog);
        apply->setObjectName("partApply");
        connect(apply, &QPushButton::clicked, m_partDialog, [this, mesh, r, apply] {
          if (m_doc->mesh() != mesh) return;
          applyModelLabels(r->model, r->corr.joint.labelsA, tr("Part correspondence"));
          apply->setEnabled(false);
        });
        d.layout->addWidget(apply);
        m_partDialog->resize(900, 600);
        m_partDialog->show();
        m_statusText->setText(tr("part correspondence of %1 and %2: %3 of %4 parts matched")
                                  .arg(nameA, nameB)
                                  .arg(matched)
                                  .arg(r->corr.parts.size()));
      });
  return true;
}

void MainWindow::revertShapeDiameter() {
  if (!m_sdfAction->isChecked()) return;
  const ScalarView previous = m_viewBeforeSdf;
  m_sdfAction->setChecked(false);  // back to label colours / shading (area is off while SDF is on)
  if (previous == ScalarView::Area) m_areaAction->setChecked(true);
  if (previous == ScalarView::Dihedral) m_dihedralAction->setChecked(true);
}

widgets::MeshView::ColourMode MainWindow::baseColourMode() const {
  return !m_labelColoursAction || m_labelColoursAction->isChecked() ? widgets::MeshView::ColourMode::Labels
                                                                    : widgets::MeshView::ColourMode::Shading;
}

void MainWindow::showDihedral() {
  if (m_doc->hasMesh()) m_view->setFaceScalars(faceMaxDihedralDegrees(*m_doc->mesh()), tr("dihedral angle (degrees)"));
  m_view->setColourMode(widgets::MeshView::ColourMode::Scalar);
}

void MainWindow::showFaceAreas() {
  if (m_doc->hasMesh()) {
    const auto& a = m_doc->mesh()->faceAreas();
    m_view->setFaceScalars(std::vector<double>(a.data(), a.data() + a.size()), tr("face area"));
  }
  m_view->setColourMode(widgets::MeshView::ColourMode::Scalar);
}

void MainWindow::openMeshInBackground(const QString& path) {
  m_statusText->setText(tr("opening %1 ...").arg(path));
  m_jobs->start(
      tr("open"), [path](const RunControl& c) { return std::any(readMeshAndLabels(path, c)); },
      [this, path](std::any result) {
        auto opened = std::any_cast<LabelDocument::LoadedMesh>(std::move(result));
        m_doc->reset(opened.mesh, std::move(opened.labels), path, opened.labelPath);
        afterOpen();
      });
}

void MainWindow::openMeshNow(const QString& path) {
  m_doc->openMesh(path);
  afterOpen();
}

void MainWindow::afterOpen() {
  const Mesh& m = *m_doc->mesh();
  if (!m_doc->meshPath().isEmpty()) {
    addRecentFile(m_doc->meshPath());
    rememberDirectoryOf(m_doc->meshPath());
  }
  m_statusText->setText(tr("%1: %2 faces, %3 vertices, %4 labels")
                            .arg(QFileInfo(m_doc->meshPath()).fileName())
                            .arg(m.numFaces())
                            .arg(m.numVertices())
                            .arg(m_doc->labeling().numLabels()));
  // Ask (unless dialogs are off), or the answer given on the command line (--recover yes|no).
  const bool ask = m_recovery == RecoveryPolicy::Ask;
  if (m_doc->hasRecovery() && !(ask && qEnvironmentVariableIsSet("PARTSCOPE_NO_DIALOGS"))) {
    const bool yes = ask ? QMessageBox::question(this, tr("Recover"),
                                                 tr("Unsaved labels from an earlier session were found (%1). "
                                                    "Recover them?")
                                                     .arg(m_doc->autosavePath())) == QMessageBox::Yes
                         : m_recovery == RecoveryPolicy::Yes;
    try {
      if (yes) {
        m_doc->recover();
        m_statusText->setText(tr("recovered unsaved labels from %1").arg(m_doc->autosavePath()));
      } else {
        m_doc->discardRecovery();
      }
    } catch (const std::exception& e) {
      showError(tr("Recover"), e);
    }
  }
  if (m_vocabulary && m_vocabularyEveryShape->isChecked()) {
    const VocabularyMergeResult r = m_doc->applyVocabulary(*m_vocabulary);
    if (r.added > 0 || r.recoloured > 0)
      m_statusText->setText(m_statusText->text() + tr("   (vocabulary %1: %2 label(s) added, %3 recoloured)")
                                                       .arg(QFileInfo(m_vocabularyPath).fileName())
                                                       .arg(r.added)
                                                       .arg(r.recoloured));
  }
  // Set overview: "open with the result applied" (once, and only to the mesh it was asked for).
  const auto [applyPath, applyFrom] = std::exchange(m_applyAfterOpen, {});
  if (!applyFrom.isEmpty() && QFileInfo(applyPath) == QFileInfo(m_doc->meshPath())) applyCosegResult(applyFrom);
  emit meshOpened();
}

void MainWindow::setAutosaveInterval(int seconds) { m_autosave->setInterval(1000 * std::max(1, seconds)); }

int MainWindow::autosaveIntervalSeconds() const { return m_autosave->interval() / 1000; }

bool MainWindow::maybeSave() {
  if (!m_doc->isModified() || qEnvironmentVariableIsSet("PARTSCOPE_NO_DIALOGS")) return true;
  const auto a = QMessageBox::question(this, tr("Unsaved labels"), tr("Save the labels of %1?").arg(m_doc->meshPath()),
                                       QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (a == QMessageBox::Cancel) return false;
  if (a == QMessageBox::Save) return saveLabels();
  m_doc->discardRecovery();
  return true;
}

bool MainWindow::saveLabels() {
  if (!m_doc->hasMesh()) return false;
  // Save in place only to PartScope's own format; other files are inputs we do not overwrite.
  if (!m_doc->labelPath().endsWith(".json", Qt::CaseInsensitive)) return saveLabelsAs();
  try {
    m_doc->saveLabels(m_doc->labelPath());
    m_statusText->setText(tr("saved %1").arg(m_doc->labelPath()));
    return true;
  } catch (const std::exception& e) {
    showError(tr("Save labels"), e);
    return false;
  }
}

bool MainWindow::saveLabelsAs() {
  if (!m_doc->hasMesh()) return false;
  const QFileInfo mesh(m_doc->meshPath());
  const QString suggestion = mesh.absolutePath() + "/" + mesh.completeBaseName() + ".json";
  const QString p = QFileDialog::getSaveFileName(this, tr("Save labels"), suggestion,
                                                 tr("PartScope JSON (*.json);;Segmentation (*.seg);;PLY (*.ply)"));
  if (p.isEmpty()) return false;
  rememberDirectoryOf(p);
  try {
    m_doc->saveLabels(p);
    m_statusText->setText(tr("saved %1").arg(p));
    return true;
  } catch (const std::exception& e) {
    showError(tr("Save labels"), e);
    return false;
  }
}

void MainWindow::updateTitle() {
  const QString name = m_doc->hasMesh() ? QFileInfo(m_doc->meshPath()).fileName() : tr("no mesh");
  setWindowTitle(QString("%1%2 - PartScope").arg(name, m_doc->isModified() ? "*" : ""));
}

void MainWindow::showError(const QString& what, const std::exception& e) {
  QMessageBox::warning(this, what, QString::fromUtf8(e.what()));
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (maybeSave()) {
    saveSettings();
    m_jobs->cancelAll();
    event->accept();
  } else {
    event->ignore();
  }
}

}  // namespace partscope::app
