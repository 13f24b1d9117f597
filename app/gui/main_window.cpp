#include "main_window.h"

#include <QAction>
#include <QActionGroup>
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
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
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

#include "consensus_dialog.h"
#include "dataset_model.h"
#include "geometry/view_direction.h"
#include "job_runner.h"
#include "label_document.h"
#include "main_window_internal.h"
#include "methods/coseg/coseg_output.h"
#include "methods/coseg/shape_segments.h"
#include "label_palette.h"
#include "mesh/boundary_smoothing.h"
#include "mesh/export.h"
#include "mesh/label_cleanup.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh/part_import.h"
#include "set_overview.h"
#include "small_pieces_dialog.h"
#include "coseg_sweep_dialog.h"
#include "mesh_view.h"
#include "tool_controller.h"
#include "util/errors.h"

#include <OpenMesh/Core/System/config.h>
#include <vtkVersion.h>

namespace partscope::app {

// MainWindow: the window, its settings, menus and actions, and the document (open, drop, save,
// export, vocabulary, boundary smoothing, views). The pipelines: main_window_pipelines.cpp;
// inspecting and comparing shapes: main_window_inspect.cpp.

using detail::reportedResult;
using detail::reportedWork;
using detail::skippedText;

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

// The export choice `mode` (an index into MainWindow::exportModes()) as options.
ExportOptions exportOptionsFor(int mode) {
  ExportOptions o;
  o.mode = mode <= 1 || mode == 4 ? ExportMode::Whole : (mode == 2 ? ExportMode::PerLabel : ExportMode::PerSegment);
  o.format = mode == 1 ? MeshFormat::Obj : mode == 4 ? MeshFormat::Glb : MeshFormat::Ply;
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
  connect(m_palette, &LabelPalette::splitRequested, this, &MainWindow::splitLabel);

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
    // Picks, the bilateral map and the Segments tool's descriptors belong to the previous mesh (which they would
    // keep alive).
    m_pickedFace = m_previousPickedFace = m_smallPiece = -1;
    if (m_segmentsMesh != m_doc->mesh()) {
      m_segmentsMesh.reset();
      m_segments = {};
    }
    if (m_bilateralAction && m_bilateralAction->isChecked()) m_bilateralAction->setChecked(false);
    // The mirror plane belongs to the previous mesh; painting that stays ticked gets the new mesh's.
    m_mirrorMesh.reset();
    m_mirrorMap.clear();
    if (m_mirrorStart == MirrorPlaneStart::Given) {  // the picked faces were the previous mesh's
      m_mirrorStart = MirrorPlaneStart::Automatic;
      for (int k = 0; k < m_mirrorStartActions.size(); ++k) m_mirrorStartActions[k]->setChecked(k == 0);
    }
    if (m_mirrorPaintAction && m_mirrorPaintAction->isChecked()) setMirrorPainting(true);
  });
  connect(m_doc, &LabelDocument::facesChanged, this, [this](const std::vector<int>& faces) {
    m_view->updateFaceLabels(faces, m_doc->faceLabels(), m_doc->labeling().colours);
  });
  // With the hidden labels: after a palette edit the ids they refer to are the new ones.
  connect(m_doc, &LabelDocument::labelingChanged, this,
          [this] { m_view->setLabels(m_doc->faceLabels(), m_doc->labeling().colours, m_doc->hiddenLabels()); });
  connect(m_doc, &LabelDocument::labelStatesChanged, this, [this] { m_view->setHiddenLabels(m_doc->hiddenLabels()); });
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
  connect(m_tools, &ToolController::segmentsWanted, this, &MainWindow::startSegments);
  connect(m_tools, &ToolController::segmentSplitWanted, this, &MainWindow::startSegmentSplit);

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
  buildFileMenu();
  buildEditMenu();
  buildViewMenu();
  buildToolBar();
  buildToolsMenu();
  buildHelpMenu();
}

// File menu: open (mesh, folder, recent), labels, vocabulary, export (mesh, set), screenshot, quit,
// next/previous shape.
void MainWindow::buildFileMenu() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open mesh..."), QKeySequence::Open, this, [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Open mesh"), m_lastDir,
                                                   tr("Meshes (*.off *.obj *.ply *.stl *.gltf *.glb)"));
    if (!p.isEmpty() && maybeSave()) openMeshInBackground(p);
  });
  file->addAction(tr("Open &folder..."), this, [this] {
    const QString p = QFileDialog::getExistingDirectory(this, tr("Open dataset folder"), m_lastDir);
    if (!p.isEmpty() && maybeSave()) openPath(p);
  });
  m_recentMenu = file->addMenu(tr("Open &recent"));
  m_recentMenu->setObjectName("recentMenu");
  file->addAction(tr("&Import PartNet..."), this, [this] {
    const QString folder = QFileDialog::getExistingDirectory(
        this, tr("A PartNet shape folder (with result.json and objs/), or a folder of them"), m_lastDir);
    if (folder.isEmpty() || !maybeSave()) return;
    bool ok = false;
    const int level = QInputDialog::getInt(
        this, tr("Import PartNet"), tr("Label depth (1 = the parts below the whole shape, 0 = the finest parts):"), 1,
        0, 50, 1, &ok);
    if (!ok) return;
    const QStringList naming = {tr("One label per part name (leg)"), tr("A label per part (leg, leg 2, ...)")};
    const QString named =
        QInputDialog::getItem(this, tr("Import PartNet"), tr("Parts with the same name:"), naming, 0, false, &ok);
    if (!ok) return;
    const bool instances = named == naming[1];
    if (isPartNetShapeFolder(std::filesystem::path(folder.toStdU16String()))) {
      const QString out = QFileDialog::getSaveFileName(this, tr("Save the imported shape as"),
                                                       QDir(m_lastDir).filePath(QFileInfo(folder).fileName() + ".ply"),
                                                       tr("Meshes (*.ply *.off *.obj *.glb *.gltf)"));
      if (!out.isEmpty()) importPartNet(folder, out, level, {}, instances);
      return;
    }
    const QString category =
        QInputDialog::getText(this, tr("Import PartNet"), tr("Category (meta.json's model_cat; empty = every shape):"),
                              QLineEdit::Normal, QString(), &ok);
    if (!ok) return;
    const QString out = QFileDialog::getExistingDirectory(this, tr("Folder for the imported shapes"), m_lastDir);
    if (!out.isEmpty()) importPartNet(folder, out, level, category.trimmed(), instances);
  });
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
  file->addAction(tr("Load ver&tex labels..."), this, [this] {
    const QString p =
        QFileDialog::getOpenFileName(this, tr("Load per-vertex labels"), m_lastDir,
                                     tr("Vertex labels (*.txt *.seg *.labels *.json *.ply);;All files (*)"));
    if (!p.isEmpty()) loadVertexLabels(p);
  });
  file->addAction(tr("Load &point labels..."), this, [this] {
    if (!m_doc->hasMesh()) return;
    const QString p = QFileDialog::getOpenFileName(this, tr("Load labelled points"), m_lastDir,
                                                   tr("Labelled points (*.ply *.txt *.pts *.xyz);;All files (*)"));
    if (p.isEmpty()) return;
    QString labels;
    if (QFileInfo(p).suffix().toLower() == "pts") {  // ShapeNet part: the labels are in a .seg file
      labels = QString::fromStdU16String(pointLabelFileFor(std::filesystem::path(p.toStdU16String())).u16string());
      if (labels.isEmpty())
        labels =
            QFileDialog::getOpenFileName(this, tr("Labels of %1 (one id per point)").arg(QFileInfo(p).fileName()),
                                         QFileInfo(p).absolutePath(), tr("Point labels (*.seg *.txt);;All files (*)"));
      if (labels.isEmpty()) return;
    }
    loadPointLabels(p, labels);
  });
  file->addAction(tr("Load labels from a&nother mesh..."), this, [this] {
    if (!m_doc->hasMesh()) return;
    const QString p =
        QFileDialog::getOpenFileName(this, tr("Labelled mesh of the same object (its labels beside it or in the file)"),
                                     m_lastDir, tr("Meshes (*.off *.obj *.ply *.stl *.gltf *.glb);;All files (*)"));
    if (!p.isEmpty()) loadLabelsFromMesh(p);
  });
  file->addAction(tr("Load the &consensus of label files..."), this, [this] {
    if (!m_doc->hasMesh()) return;
    const std::vector<int>& labels = m_doc->faceLabels();
    const bool labelled = std::any_of(labels.begin(), labels.end(), [](int l) { return l != kUnlabelled; });
    ConsensusDialog dialog(QFileInfo(m_doc->meshPath()).fileName(), labelled, m_lastDir, this);
    if (dialog.exec() == QDialog::Accepted) loadConsensus(dialog.files(), dialog.includeOpen(), dialog.options());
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
  file->addAction(tr("Export verte&x labels..."), this, [this] {
    if (!m_doc->hasMesh()) return;
    const QString p = QFileDialog::getSaveFileName(
        this, tr("Export per-vertex labels"),
        QDir(m_lastDir).filePath(QFileInfo(m_doc->meshPath()).completeBaseName() + "_vertex_labels.json"),
        tr("PartScope JSON, names kept (*.json);;One id per vertex per line (*.txt *.seg);;PLY with a vertex label "
           "(*.ply)"));
    if (!p.isEmpty()) exportVertexLabels(p);
  });
  file->addAction(tr("Export labelled p&oints..."), this, [this] {
    if (!m_doc->hasMesh()) return;
    bool ok = false;
    const int count = QInputDialog::getInt(this, tr("Export labelled points"), tr("Points, spread by area:"),
                                           PointSampleOptions{}.count, 1, 10000000, 1024, &ok);
    if (!ok) return;
    const QString p = QFileDialog::getSaveFileName(
        this, tr("Export labelled points"),
        QDir(m_lastDir).filePath(QFileInfo(m_doc->meshPath()).completeBaseName() + "_points.ply"),
        tr("PLY with a label per point, names kept (*.ply);;Text: x y z nx ny nz label (*.txt);;ShapeNet part: .pts "
           "with a .seg beside it (*.pts)"));
    if (!p.isEmpty()) exportLabelledPoints(p, count);
  });
  file->addAction(tr("Export segmented &set..."), this, [this] {
    QString shapes, labels;
    if (!chooseSetAndLabels(tr("Export segmented set"), &shapes, &labels)) return;
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Export into folder"), m_lastDir);
    if (dir.isEmpty()) return;
    const QStringList modes = exportModes();
    bool ok = false;
    const QString m = QInputDialog::getItem(this, tr("Export"), tr("Mode:"), modes, 0, false, &ok);
    if (ok) exportSegmentedSet(shapes, labels, dir, static_cast<int>(modes.indexOf(m)));
  });
  file->addAction(tr("Export labelle&d points of the set..."), this, [this] {
    QString shapes, labels;
    if (!chooseSetAndLabels(tr("Export labelled points of the set"), &shapes, &labels)) return;
    bool ok = false;
    const int count =
        QInputDialog::getInt(this, tr("Export labelled points of the set"), tr("Points per shape, spread by area:"),
                             PointSampleOptions{}.count, 1, 10000000, 1024, &ok);
    if (!ok) return;
    const QStringList formats{tr("PLY with a label per point, names kept (.ply)"),
                              tr("Text: x y z nx ny nz label (.txt)"),
                              tr("ShapeNet part: .pts with a .seg beside it (.pts)")};
    const QString f =
        QInputDialog::getItem(this, tr("Export labelled points of the set"), tr("Format:"), formats, 0, false, &ok);
    if (!ok) return;
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Export the points into folder"), m_lastDir);
    if (dir.isEmpty()) return;
    static const char* const extensions[] = {"ply", "txt", "pts"};
    exportLabelledPointsOfSet(shapes, labels, dir, count, extensions[std::max<qsizetype>(0, formats.indexOf(f))]);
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
}

// Edit menu: undo/redo, boundary smoothing, labelling with a model or like the folder, applying a result.
void MainWindow::buildEditMenu() {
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
  // Smooth every boundary (Alt+S): every boundary between two labels, longest first, as one undo step (for the
  // boundaries an automatic result leaves).
  edit->addAction(tr("Smooth e&very boundary"), QKeySequence("Alt+S"), this, [this] { smoothEveryBoundary(); });
  // Remove small pieces (Shift+S): the specks an automatic result or a brush leaves join the part around them.
  edit->addAction(tr("Remove small &pieces..."), QKeySequence("Shift+S"), this, &MainWindow::removeSmallPiecesCommand);
  // Grow / shrink label (G, Shift+G): the current label by one ring of faces; U: unlabelled faces take the nearest
  // label.
  edit->addAction(tr("&Grow label"), QKeySequence("G"), this, [this] { growCurrentLabel(false); });
  edit->addAction(tr("Shrin&k label"), QKeySequence("Shift+G"), this, [this] { growCurrentLabel(true); });
  edit->addAction(tr("Label the &unlabelled faces"), QKeySequence("U"), this, [this] { fillUnlabelledFaces(); });
  // Mirror painting (M): every edit also labels the mirror images of what it labels, about the shape's own plane of
  // symmetry; Shift+M copies the labels of the more labelled side to the other (main_window_mirror.cpp).
  m_mirrorPaintAction = edit->addAction(tr("Mirror pain&ting"));
  m_mirrorPaintAction->setObjectName("mirrorPainting");
  m_mirrorPaintAction->setCheckable(true);
  m_mirrorPaintAction->setShortcut(QKeySequence("M"));
  connect(m_mirrorPaintAction, &QAction::toggled, this, [this](bool on) { setMirrorPainting(on); });
  edit->addAction(tr("Mi&rror labels to the other side"), QKeySequence("Shift+M"), this,
                  &MainWindow::mirrorLabelsCommand);
  QMenu* planeMenu = edit->addMenu(tr("Mirror p&lane"));
  auto* planeGroup = new QActionGroup(this);
  const std::pair<MirrorPlaneStart, QString> planeStarts[] = {
      {MirrorPlaneStart::Automatic, tr("Found &automatically")},
      {MirrorPlaneStart::X, tr("From the plane across &x")},
      {MirrorPlaneStart::Y, tr("From the plane across &y")},
      {MirrorPlaneStart::Z, tr("From the plane across &z")},
      {MirrorPlaneStart::Given, tr("Between the last two &picked faces")}};
  for (const auto& [start, text] : planeStarts) {
    QAction* a = planeMenu->addAction(text);
    a->setCheckable(true);
    a->setChecked(start == MirrorPlaneStart::Automatic);
    planeGroup->addAction(a);
    m_mirrorStartActions.push_back(a);
    connect(a, &QAction::triggered, this, [this, start = start] { setMirrorPlaneStart(start); });
  }
  connect(m_jobs, &JobRunner::cancelled, this, [this](const QString& kind) {
    if (kind == QLatin1String("mirror") && !m_jobs->isRunning(kind)) m_mirrorPaintAction->setChecked(false);
  });
  edit->addAction(tr("Label with &model..."), this, [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Label with a trained model"),
                                                   m_lastModel.isEmpty() ? m_lastDir : m_lastModel,
                                                   tr("PartScope models (*.model);;All files (*)"));
    if (!p.isEmpty()) labelWithModel(p);
  });
  edit->addAction(tr("Label &like the labelled shapes of the folder"), QKeySequence("Ctrl+L"), this,
                  [this] { labelLikeFolder(); });
  edit->addAction(tr("&Apply result (co-segmentation or labelled folder)"), this, [this] { applyCosegResult(); });
}

// View menu: colourings (labels, shading, scalars), wireframe, boundaries, reset, set overview.
void MainWindow::buildViewMenu() {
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
  // H hides the selected label (the palette's Hide), Shift+H hides all the others, Alt+H shows every
  // label again.
  viewMenu->addAction(tr("&Hide or show the selected label"), QKeySequence("H"), m_palette,
                      &LabelPalette::toggleHideCurrent);
  viewMenu->addAction(tr("Show &only the selected label"), QKeySequence("Shift+H"), this,
                      [this] { m_doc->showOnlyLabel(m_palette->currentLabel()); });
  viewMenu->addAction(tr("Show all labe&ls"), QKeySequence("Alt+H"), m_doc, &LabelDocument::showAllLabels);
  viewMenu->addAction(tr("&Reset view"), QKeySequence("R"), m_view, &widgets::MeshView::resetView);
  // The six sides of the file's axes (core axisView), Ctrl+1 ... Ctrl+6 (1-9 choose labels); the
  // view is fitted as by Reset view, which still returns to the home view.
  QMenu* lookFrom = viewMenu->addMenu(tr("Look &from"));
  const std::pair<AxisSide, std::pair<QString, const char*>> sides[] = {
      {AxisSide::Front, {tr("&Front"), "lookFromFront"}}, {AxisSide::Back, {tr("&Back"), "lookFromBack"}},
      {AxisSide::Right, {tr("&Right"), "lookFromRight"}}, {AxisSide::Left, {tr("&Left"), "lookFromLeft"}},
      {AxisSide::Top, {tr("&Top"), "lookFromTop"}},       {AxisSide::Bottom, {tr("B&ottom"), "lookFromBottom"}}};
  int key = 1;
  for (const auto& [side, info] : sides) {
    QAction* a = lookFrom->addAction(info.first);
    a->setObjectName(info.second);
    a->setShortcut(QKeySequence(QStringLiteral("Ctrl+%1").arg(key++)));
    const AxisView v = axisView(side);
    connect(a, &QAction::triggered, m_view, [this, v] {
      m_view->lookAlong({v.direction.x(), v.direction.y(), v.direction.z()}, {v.up.x(), v.up.y(), v.up.z()});
    });
  }
  // Specks are sub-pixel on a large mesh: step through them (Edit > Remove small pieces removes them).
  viewMenu->addAction(tr("Go to the &next small piece"), QKeySequence("N"), this, [this] { goToSmallPiece(+1); });
  viewMenu->addAction(tr("Go to the pre&vious small piece"), QKeySequence("Shift+N"), this,
                      [this] { goToSmallPiece(-1); });
  viewMenu->addSeparator();
  viewMenu->addAction(tr("Set &overview..."), QKeySequence("Ctrl+G"), this, &MainWindow::setOverviewCommand);
}

// Tool bar: the painting tools and their options (brush radius, paint through, fill angle); the
// brush-size and label keys.
void MainWindow::buildToolBar() {
  QToolBar* bar = addToolBar(tr("Tools"));
  bar->setObjectName("tools");
  auto* group = new QActionGroup(this);
  using Tool = ToolController::Tool;
  const std::pair<Tool, std::pair<QString, QString>> tools[] = {
      {Tool::Camera, {tr("Camera"), "Esc"}},     {Tool::Brush, {tr("Brush"), "B"}},
      {Tool::Eraser, {tr("Eraser"), "E"}},       {Tool::Fill, {tr("Fill"), "F"}},
      {Tool::Component, {tr("Component"), "C"}}, {Tool::Rectangle, {tr("Rectangle"), "X"}},
      {Tool::Lasso, {tr("Lasso"), "L"}},         {Tool::Cut, {tr("Cut"), "D"}},
      {Tool::Segment, {tr("Segments"), "A"}},    {Tool::Pick, {tr("Pick"), "P"}}};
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
  // The Segments tool's smallest segment: another value finds the segments again (at once while the tool is on).
  bar->addWidget(new QLabel(tr(" segments ≥ "), this));
  auto* segmentArea = m_segmentAreaBox = new QDoubleSpinBox(this);
  segmentArea->setObjectName("segmentArea");
  segmentArea->setRange(0.0, 50.0);
  segmentArea->setSingleStep(0.5);
  segmentArea->setSuffix(tr(" % of area"));
  segmentArea->setValue(100.0 * ShapeSegmentOptions{}.minSegmentArea);
  segmentArea->setToolTip(
      tr("Segments tool (A): segments smaller than this share of the surface are merged into a "
         "neighbour"));
  connect(segmentArea, &QDoubleSpinBox::valueChanged, this, [this] {
    m_tools->setSegments({});
    if (m_tools->tool() == ToolController::Tool::Segment) startSegments();
  });
  bar->addWidget(segmentArea);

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
}

// Tools menu: the pipelines and the two-shape windows.
void MainWindow::buildToolsMenu() {
  QMenu* toolsMenu = menuBar()->addMenu(tr("T&ools"));
  toolsMenu->addAction(tr("&Co-segment dataset..."), this, &MainWindow::cosegmentDatasetCommand);
  toolsMenu->addAction(tr("&Train model from labelled shapes..."), this, &MainWindow::trainModelCommand);
  toolsMenu->addAction(tr("&Label folder with model..."), this, &MainWindow::labelFolderCommand);
  toolsMenu->addAction(tr("Remove small pieces in &every shape..."), this,
                       &MainWindow::removeSmallPiecesInFolderCommand);
  toolsMenu->addAction(tr("Consensus of label &folders..."), this, &MainWindow::consensusOfFoldersCommand);
  toolsMenu->addAction(tr("Label every shape from its p&oints..."), this, [this] {
    const QString shapes = shapesFolder();
    if (shapes.isEmpty() || !QFileInfo(shapes).isDir()) {
      m_statusText->setText(tr("Label every shape from its points: open a mesh or a folder of shapes first"));
      return;
    }
    const QString points = QFileDialog::getExistingDirectory(
        this, tr("Folder of the point clouds (NAME.ply, .txt, .pts, or points/NAME.pts)"), m_lastDir);
    if (points.isEmpty()) return;
    const QString out = QFileDialog::getExistingDirectory(this, tr("Output folder for the labels"), points);
    if (out.isEmpty()) return;
    rememberDirectoryOf(points);
    labelSetFromPoints(shapes, points, out);
  });
  toolsMenu->addAction(tr("&Match with another shape (bilateral maps)..."), this, [this] {
    if (!m_doc->hasMesh()) {
      m_statusText->setText(tr("Match with another shape: open a mesh first"));
      return;
    }
    const QString p = QFileDialog::getOpenFileName(this, tr("Shape to match with"), m_lastDir,
                                                   tr("Meshes (*.off *.obj *.ply *.stl *.gltf *.glb);;All files (*)"));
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
    const QString other =
        QFileDialog::getOpenFileName(this, tr("Shape to put in correspondence with"), shapesFolder(),
                                     tr("Meshes (*.off *.obj *.ply *.stl *.gltf *.glb);;All files (*)"));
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
}

// Help menu.
void MainWindow::buildHelpMenu() {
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
      {tr("Shift + click, Segments tool"), tr("split the segment under the mouse into finer pieces")},
      {tr("Ctrl + click, Segments tool"),
       tr("label the segment under the mouse and the unlabelled faces of the segments like it")},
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
          tr("One PLY per label"), tr("One PLY per segment"),
          tr("Whole mesh (glTF .glb, one named and coloured part per label)")};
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
          m_exportSummary = reportJobError(tr("Export segmented set"), r->error);
          return;
        }
        std::size_t files = 0;
        for (const auto& s : r->report.exported) files += s.files.size();
        m_exportSummary = tr("Exported %1 shapes (%2 files) into %3")
                              .arg(r->report.exported.size())
                              .arg(files)
                              .arg(QDir::toNativeSeparators(outDir)) +
                          skippedText(r->report.skipped);
        if (r->report.exported.empty()) m_exportSummary += tr(". No mesh has a usable label file");
        m_statusText->setText(m_exportSummary);
      });
}

void MainWindow::importPartNet(const QString& folder, const QString& out, int level, const QString& category,
                               bool instances) {
  namespace fs = std::filesystem;
  const fs::path in(folder.toStdU16String()), target(out.toStdU16String());
  const bool one = isPartNetShapeFolder(in);
  PartNetOptions o;
  o.level = level;
  o.instances = instances;
  m_statusText->setText(tr("importing PartNet from %1 ...").arg(QDir::toNativeSeparators(folder)));
  m_jobs->start(
      QStringLiteral("import PartNet"),
      [in, target, one, o, category](const RunControl& c) {
        return reportedWork<QString>([&] {
          if (one) {
            const PartNetShape shape = importPartNetShapeAs(in, target, {}, o, c);  // labels: <stem>.json
            QString text = tr("Imported %1 (%2 pieces, %3 faces, %4 labels at depth %5) as %6")
                               .arg(QString::fromStdString(in.filename().string()))
                               .arg(shape.parts.firstFace.size())
                               .arg(shape.parts.mesh.numFaces())
                               .arg(shape.parts.labels.numLabels())
                               .arg(o.level)
                               .arg(QDir::toNativeSeparators(QString::fromStdU16String(target.u16string())));
            if (!shape.unusedObjs.empty())
              text += tr("; %1 pieces of objs/ that no part lists were left out").arg(shape.unusedObjs.size());
            return text;
          }
          const PartNetFolderReport r = importPartNetFolder(in, target, ".ply", category.toStdString(), o, c);
          if (r.written.empty())
            throw InvalidInput(tr("No PartNet shape of %1%2 could be imported")
                                   .arg(QDir::toNativeSeparators(QString::fromStdU16String(in.u16string())),
                                        category.isEmpty() ? QString() : tr(" in category %1").arg(category))
                                   .toStdString() +
                               skippedText(r.skipped).toStdString());
          QString text = tr("Imported %1 PartNet shapes into %2")
                             .arg(r.written.size())
                             .arg(QDir::toNativeSeparators(QString::fromStdU16String(target.u16string())));
          if (r.otherCategory > 0) text += tr(" (%1 of other categories left out)").arg(r.otherCategory);
          return text + skippedText(r.skipped);
        });
      },
      [this, out](std::any result) {
        const auto r = reportedResult<QString>(std::move(result));
        if (!r->error.isEmpty()) {
          m_importSummary = reportJobError(tr("Import PartNet"), r->error);
          return;
        }
        m_importSummary = r->report;
        openPath(out);  // the shape, or the folder of shapes as the dataset
        m_statusText->setText(m_importSummary);
      });
}

QString MainWindow::reportJobError(const QString& what, const QString& error) {
  const QString line = tr("%1: %2").arg(what, error);
  m_statusText->setText(line);
  if (!qEnvironmentVariableIsSet("PARTSCOPE_NO_DIALOGS")) QMessageBox::warning(this, what, error);
  return line;
}

bool MainWindow::chooseSetAndLabels(const QString& what, QString* shapes, QString* labels) {
  *shapes = shapesFolder();
  labels->clear();
  if (shapes->isEmpty() || !QFileInfo(*shapes).isDir()) {
    m_statusText->setText(tr("%1: open a mesh or a folder of shapes first").arg(what));
    return false;
  }
  if (m_cosegOut.isEmpty()) return true;
  const QStringList sources{tr("The label files beside the meshes"),
                            tr("The last result (%1)").arg(QDir::toNativeSeparators(m_cosegOut))};
  bool ok = false;
  const QString s =
      QInputDialog::getItem(this, what, tr("Labels of the shapes of %1").arg(*shapes), sources, 1, false, &ok);
  if (!ok) return false;
  if (s == sources[1]) *labels = m_cosegOut;
  return true;
}

void MainWindow::exportLabelledPointsOfSet(const QString& shapesFolder, const QString& labelsFolder,
                                           const QString& outDir, int count, const QString& format) {
  namespace fs = std::filesystem;
  const fs::path shapes(shapesFolder.toStdU16String()), labels(labelsFolder.toStdU16String()),
      out(outDir.toStdU16String());
  const std::string extension = "." + format.toStdString();
  PointSampleOptions o;
  o.count = count;
  m_statusText->setText(
      tr("sampling labelled points of the shapes of %1 ...").arg(QDir::toNativeSeparators(shapesFolder)));
  m_jobs->start(
      QStringLiteral("export points"),
      [shapes, labels, out, extension, o](const RunControl& c) {
        return reportedWork<PointFolderReport>(
            [&] { return samplePointsInFolder(shapes, labels, out, extension, o, c); });
      },
      [this, outDir, count](std::any result) {
        const auto r = reportedResult<PointFolderReport>(std::move(result));
        if (!r->error.isEmpty()) {
          m_exportSummary = reportJobError(tr("Export labelled points of the set"), r->error);
          return;
        }
        std::size_t files = 0;
        for (const auto& s : r->report.written) files += s.files.size();
        m_exportSummary = tr("Sampled %1 shapes (%2 points each, %3 files) into %4")
                              .arg(r->report.written.size())
                              .arg(count)
                              .arg(files)
                              .arg(QDir::toNativeSeparators(outDir)) +
                          skippedText(r->report.skipped);
        if (r->report.written.empty()) m_exportSummary += tr(". No mesh has a usable label file");
        m_statusText->setText(m_exportSummary);
      });
}

void MainWindow::labelSetFromPoints(const QString& shapesFolder, const QString& pointsFolder,
                                    const QString& outFolder) {
  namespace fs = std::filesystem;
  const fs::path shapes(shapesFolder.toStdU16String()), points(pointsFolder.toStdU16String()),
      out(outFolder.toStdU16String());
  m_statusText->setText(
      tr("labelling the shapes of %1 from their points ...").arg(QDir::toNativeSeparators(shapesFolder)));
  m_jobs->start(
      QStringLiteral("labels from points"),
      [shapes, points, out, shapesFolder, pointsFolder](const RunControl& c) {
        return reportedWork<PointFolderReport>([&] {
          PointFolderReport report = labelFolderFromPoints(shapes, points, out, {}, c);
          if (report.written.empty())
            throw InvalidInput(tr("No mesh of %1 has usable points in %2")
                                   .arg(QDir::toNativeSeparators(shapesFolder), QDir::toNativeSeparators(pointsFolder))
                                   .toStdString() +
                               skippedText(report.skipped).toStdString());
          return report;
        });
      },
      [this, shapesFolder, outFolder](std::any result) {
        const auto r = reportedResult<PointFolderReport>(std::move(result));
        if (!r->error.isEmpty()) {
          m_pointsSummary = reportJobError(tr("Label every shape from its points"), r->error);
          return;
        }
        const PointFolderReport& report = r->report;
        int farShapes = 0;
        for (const auto& s : report.written) farShapes += s.transfer.farFaces > 0 ? 1 : 0;
        m_cosegOut = outFolder;  // Edit > Apply result and the overview read these files now
        m_pointsSummary = tr("Labelled %1 of %2 shapes from their points into %3")
                              .arg(report.written.size())
                              .arg(report.written.size() + report.skipped.size())
                              .arg(QDir::toNativeSeparators(outFolder));
        if (farShapes > 0)
          m_pointsSummary += tr(" (%1 with faces far from every point, left unlabelled)").arg(farShapes);
        m_pointsSummary += skippedText(report.skipped);
        m_statusText->setText(m_pointsSummary);
        showSetOverview(shapesFolder, outFolder);
      });
}

bool MainWindow::vertexLabelFile(const QString& path, bool load) {
  if (!m_doc->hasMesh()) return false;
  rememberDirectoryOf(path);
  const QString what = load ? tr("Load vertex labels") : tr("Export vertex labels");
  try {
    if (load)
      m_doc->loadVertexLabels(path);
    else
      m_doc->exportVertexLabels(path);
  } catch (const std::exception& e) {
    reportFailure(what, e);
    return false;
  }
  m_statusText->setText(
      (load ? tr("Loaded per-vertex labels from %1: each face took the label of most of its corners (one undo step; "
                 "Save writes the shape's own label file)")
            : tr("Wrote the labels per vertex to %1 (each vertex: the label with the most area around it)"))
          .arg(QDir::toNativeSeparators(path)));
  return true;
}

void MainWindow::reportFailure(const QString& what, const std::exception& e) {
  m_statusText->setText(tr("%1: %2").arg(what, QString::fromUtf8(e.what())));
  if (!qEnvironmentVariableIsSet("PARTSCOPE_NO_DIALOGS")) showError(what, e);
}

bool MainWindow::loadPointLabels(const QString& path, const QString& labelsPath) {
  if (!m_doc->hasMesh()) return false;
  rememberDirectoryOf(path);
  PointTransferReport report;
  try {
    report = m_doc->loadPointLabels(path, labelsPath);
  } catch (const std::exception& e) {
    reportFailure(tr("Load point labels"), e);
    return false;
  }
  QString text = tr("Loaded labels from the points of %1: each face took the label of most of the %2 points nearest "
                    "it (one undo step; Save writes the shape's own label file)")
                     .arg(QDir::toNativeSeparators(path))
                     .arg(PointTransferOptions{}.neighbours);
  if (report.farFaces > 0)
    text += tr(". %1 faces (%2% of the area) have no point near them and stay unlabelled")
                .arg(report.farFaces)
                .arg(100.0 * report.farAreaShare, 0, 'f', 1);
  m_statusText->setText(text);
  return true;
}

bool MainWindow::loadLabelsFromMesh(const QString& meshPath) {
  if (!m_doc->hasMesh()) return false;
  rememberDirectoryOf(meshPath);
  LabelTransferReport report;
  try {
    report = m_doc->loadLabelsFromMesh(meshPath);
  } catch (const std::exception& e) {
    reportFailure(tr("Load labels from another mesh"), e);
    return false;
  }
  const QString how =
      report.alignment == TransferAlignment::BoundingBox ? tr(" after matching the bounding boxes")
      : report.alignment == TransferAlignment::Rigid
          ? tr(" after turning that mesh into place (principal axes and ICP; a symmetric shape may turn wrongly)")
          : QString();
  QString text = tr("Loaded the labels of %1%2: each face took the label of the nearest points of that mesh (one undo "
                    "step; Save writes the shape's own label file). %3 faces lie across one of its boundaries")
                     .arg(QDir::toNativeSeparators(meshPath))
                     .arg(how)
                     .arg(report.mixedFaces);
  if (report.farFaces > 0)
    text += tr("; %1 faces (%2% of the area) are far from it and stay unlabelled")
                .arg(report.farFaces)
                .arg(100.0 * report.farAreaShare, 0, 'f', 1);
  m_statusText->setText(text);
  return true;
}

bool MainWindow::loadConsensus(const QStringList& files, bool includeOpen, const LabelConsensusOptions& options) {
  if (!m_doc->hasMesh()) return false;
  if (!files.isEmpty()) rememberDirectoryOf(files.front());
  LabelConsensusResult r;
  try {
    r = m_doc->loadConsensus(files, includeOpen, options);
  } catch (const std::exception& e) {
    reportFailure(tr("Load the consensus of label files"), e);
    return false;
  }
  const ConsensusShape& s = r.shapes.front();
  QStringList agreement;
  for (std::size_t k = 0; k < s.sourceAgreement.size(); ++k) {
    const bool open = includeOpen && k == 0;
    const QString name =
        open ? tr("the open labels") : QFileInfo(files[static_cast<int>(k) - (includeOpen ? 1 : 0)]).fileName();
    agreement << tr("%1 %2%").arg(name).arg(100.0 * s.sourceAgreement[k], 0, 'f', 1);
  }
  const QString disputed = s.disputedFaces == 0 ? tr("no face disputed")
                           : options.fillDisputed
                               ? tr("%n disputed faces took the nearest agreed label", nullptr, s.disputedFaces)
                               : tr("%n disputed faces (%1% of the area) left unlabelled", nullptr, s.disputedFaces)
                                     .arg(100.0 * s.disputedArea, 0, 'f', 1);
  const QString kappa = std::isnan(s.kappa) ? tr("undefined") : QString::number(s.kappa, 'f', 3);
  m_statusText->setText(tr("Consensus of %1 labelings (labels matched by %2; one undo step): %3% of the area "
                           "unanimous, %4; Fleiss' kappa %5; agreement with it: %6")
                            .arg(s.sources)
                            .arg(r.matchingUsed == LabelMatching::ByName ? tr("name") : tr("overlap"))
                            .arg(100.0 * s.unanimousArea, 0, 'f', 1)
                            .arg(disputed, kappa, agreement.join(tr(", "))));
  return true;
}

bool MainWindow::exportLabelledPoints(const QString& path, int count) {
  if (!m_doc->hasMesh()) return false;
  rememberDirectoryOf(path);
  try {
    const std::vector<std::filesystem::path> files = m_doc->exportLabelledPoints(path, count);
    QStringList names;
    for (const auto& f : files) names << QDir::toNativeSeparators(QString::fromStdU16String(f.u16string()));
    m_statusText->setText(
        tr("Wrote %1 points, spread by area with their faces' labels, to %2").arg(count).arg(names.join(tr(" and "))));
    return true;
  } catch (const std::exception& e) {
    reportFailure(tr("Export labelled points"), e);
    return false;
  }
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
    m_statusText->setText(tr("Smooth boundary %1 / %2: %3 faces changed").arg(name(label), name(other)).arg(changed) +
                          lockedNote());
    return changed;
  } catch (const Error& e) {
    QMessageBox::warning(this, tr("Smooth boundary"), QString::fromStdString(e.what()));
    return 0;
  }
}

QString MainWindow::lockedNote() const {
  const int n = m_doc->facesLeftAlone();
  return n > 0 ? tr(" (%1 faces of locked or hidden labels left as they were)").arg(n) : QString();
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
    m_statusText->setText(tr("Smooth boundary: %1 faces changed").arg(changed) + lockedNote());
  } catch (const Error& e) {
    QMessageBox::warning(this, tr("Smooth boundary"), QString::fromStdString(e.what()));
  }
}

int MainWindow::smoothEveryBoundary() {
  if (!m_doc->hasMesh()) return 0;
  int boundaries = 0;
  try {
    const int changed = m_doc->smoothAllBoundaries(&boundaries);
    m_statusText->setText(
        boundaries == 0 ? tr("Smooth every boundary: no two labels meet")
                        : tr("Smoothed %1 boundaries: %2 faces changed (one undo step)").arg(boundaries).arg(changed) +
                              lockedNote());
    return changed;
  } catch (const Error& e) {
    QMessageBox::warning(this, tr("Smooth every boundary"), QString::fromStdString(e.what()));
    return 0;
  }
}

void MainWindow::removeSmallPiecesCommand() {
  if (!m_doc->hasMesh()) return;
  const auto s = openSettings();
  SmallPiecesDialog dialog([this](double share, bool fill) { return m_doc->previewSmallPieces(share, fill); },
                           m_doc->mesh()->totalArea(), smallPiecePercent(),
                           s->value("tools/smallPieceFillHoles", true).toBool(), this);
  if (dialog.exec() != QDialog::Accepted) return;
  s->setValue("tools/smallPiecePercent", dialog.percent());
  s->setValue("tools/smallPieceFillHoles", dialog.fillHoles());
  removeSmallPiecesNow(dialog.percent(), dialog.fillHoles());
}

int MainWindow::removeSmallPiecesNow(double percent, bool fillHoles) {
  if (!m_doc->hasMesh()) return 0;
  try {
    const SmallPieceResult r = m_doc->removeSmallPieces(percent / 100.0, fillHoles);
    m_statusText->setText(SmallPiecesDialog::describe(r, m_doc->mesh()->totalArea(), true));
    return r.changedFaces;
  } catch (const Error& e) {
    QMessageBox::warning(this, tr("Remove small pieces"), QString::fromStdString(e.what()));
    return 0;
  }
}

int MainWindow::growCurrentLabel(bool shrink) {
  if (!m_doc->hasMesh()) return 0;
  const int label = m_tools->currentLabel();
  const QString what = shrink ? tr("Shrink label") : tr("Grow label");
  if (label < 0 || label >= m_doc->labeling().numLabels()) {
    m_statusText->setText(tr("%1: pick a label first").arg(what));
    return 0;
  }
  const QString name = QString::fromStdString(m_doc->labeling().names[static_cast<std::size_t>(label)]);
  try {
    const int changed = shrink ? m_doc->shrinkLabel(label, 1) : m_doc->growLabel(label, 1);
    if (changed > 0)
      m_statusText->setText((shrink ? tr("Shrank %1 by one ring: %2 faces (one undo step)")
                                    : tr("Grew %1 by one ring: %2 faces (one undo step)"))
                                .arg(name)
                                .arg(changed));
    else if (shrink && m_doc->isLabelLocked(label))
      m_statusText->setText(tr("Shrink label: %1 is locked").arg(name));
    else
      m_statusText->setText(
          shrink ? tr("Shrink label: %1 has no boundary with a visible label or unlabelled faces").arg(name)
                 : tr("Grow label: no face next to %1 can take it (none, or locked or hidden)").arg(name));
    return changed;
  } catch (const Error& e) {
    m_statusText->setText(what + ": " + QString::fromStdString(e.what()));
    return 0;
  }
}

int MainWindow::fillUnlabelledFaces() {
  if (!m_doc->hasMesh()) return 0;
  const int changed = m_doc->fillUnlabelled();
  const auto& fl = m_doc->faceLabels();
  const auto left = std::count(fl.begin(), fl.end(), kUnlabelled);
  QString text = changed > 0 ? tr("Labelled %1 unlabelled faces from their nearest labels (one undo step)").arg(changed)
                             : tr("Label the unlabelled faces: nothing to do");
  if (left > 0) text += tr("; %1 faces stay unlabelled (no visible label reaches them)").arg(left);
  m_statusText->setText(text);
  return changed;
}

double MainWindow::smallPiecePercent() {
  return openSettings()->value("tools/smallPiecePercent", 100.0 * SmallPieceOptions{}.maxAreaFraction).toDouble();
}

int MainWindow::splitLabel(int label) {
  if (!m_doc->hasMesh() || label < 0 || label >= m_doc->labeling().numLabels()) return 0;
  const double percent = smallPiecePercent();
  const QString name = QString::fromStdString(m_doc->labeling().names[static_cast<std::size_t>(label)]);
  LabelSplit s;
  try {
    s = m_doc->splitLabel(label, percent / 100.0);
  } catch (const Error& e) {  // a remembered share outside [0, 100)
    m_statusText->setText(tr("Split %1: %2").arg(name, QString::fromStdString(e.what())));
    return 0;
  }
  const QString share = QString::number(percent, 'g', 3);
  const QString kept = s.smallPiecesKept == 0
                           ? QString()
                           : tr("; %1 under %2% of the surface stayed %3")
                                 .arg(s.smallPiecesKept == 1 ? tr("1 piece") : tr("%1 pieces").arg(s.smallPiecesKept))
                                 .arg(share, name);
  if (s.newLabels.empty()) {
    m_statusText->setText(
        s.smallPiecesKept == 0
            ? tr("Split %1: nothing to split, it is one piece").arg(name)
            : tr("Split %1: nothing to split, its other pieces are under %2% of the surface").arg(name, share));
    return 0;
  }
  QStringList names{name};
  for (int id : s.newLabels) names << QString::fromStdString(m_doc->labeling().names[static_cast<std::size_t>(id)]);
  m_statusText->setText(tr("Split %1 into %2 labels by its pieces: %3 (one undo step)")
                            .arg(name)
                            .arg(names.size())
                            .arg(names.join(", ")) +
                        kept);
  return static_cast<int>(s.newLabels.size());
}

void MainWindow::removeSmallPiecesInFolderCommand() {
  const QString shapes = shapesFolder();
  if (shapes.isEmpty() || !QFileInfo(shapes).isDir()) {
    m_statusText->setText(tr("Remove small pieces in every shape: open a mesh or a folder of shapes first"));
    return;
  }
  const auto s = openSettings();
  FolderSmallPiecesDialog dialog(shapes, m_cosegOut, smallPiecePercent(),
                                 s->value("tools/smallPieceFillHoles", true).toBool(), this);
  if (dialog.exec() != QDialog::Accepted) return;
  s->setValue("tools/smallPiecePercent", dialog.percent());
  s->setValue("tools/smallPieceFillHoles", dialog.fillHoles());
  removeSmallPiecesInFolder(shapes, dialog.labelsFolder(), dialog.outputFolder(), dialog.percent(), dialog.fillHoles());
}

void MainWindow::removeSmallPiecesInFolder(const QString& shapesFolder, const QString& labelsFolder,
                                           const QString& outFolder, double percent, bool fillHoles) {
  m_statusText->setText(
      tr("removing small pieces in the shapes of %1 ...").arg(QDir::toNativeSeparators(shapesFolder)));
  FolderCleanupOptions o;
  o.pieces.maxAreaFraction = percent / 100.0;
  o.pieces.fillHoles = fillHoles;
  m_jobs->start(
      QStringLiteral("remove small pieces"),
      [shapesFolder, labelsFolder, outFolder, o](const RunControl& c) {
        return reportedWork<FolderCleanupReport>([&] {
          FolderCleanupReport report = cleanLabelledFolder(std::filesystem::path(shapesFolder.toStdU16String()),
                                                           std::filesystem::path(labelsFolder.toStdU16String()),
                                                           std::filesystem::path(outFolder.toStdU16String()), o, c);
          if (report.cleaned.empty())
            throw InvalidInput(tr("No mesh of %1 has a usable label file %2")
                                   .arg(QDir::toNativeSeparators(shapesFolder),
                                        labelsFolder.isEmpty()
                                            ? tr("beside it")
                                            : tr("in %1").arg(QDir::toNativeSeparators(labelsFolder)))
                                   .toStdString() +
                               skippedText(report.skipped).toStdString());
          return report;
        });
      },
      [this, shapesFolder, outFolder, percent](std::any result) {
        const auto r = reportedResult<FolderCleanupReport>(std::move(result));
        if (!r->error.isEmpty()) {
          m_cleanupSummary = reportJobError(tr("Remove small pieces in every shape"), r->error);
          return;
        }
        const FolderCleanupReport& report = r->report;
        m_cosegOut = outFolder;  // Edit > Apply result and the overview read the cleaned files now
        m_cleanupSummary = tr("Removed %1 small pieces (under %2% of the surface) in %3 of %4 shapes into %5")
                               .arg(report.piecesRemoved())
                               .arg(percent, 0, 'g', 3)
                               .arg(report.changedShapes())
                               .arg(report.cleaned.size())
                               .arg(QDir::toNativeSeparators(outFolder)) +
                           skippedText(report.skipped);
        m_statusText->setText(m_cleanupSummary);
        showSetOverview(shapesFolder, outFolder);
      });
}

void MainWindow::consensusOfFoldersCommand() {
  const QString shapes = shapesFolder();
  if (shapes.isEmpty() || !QFileInfo(shapes).isDir()) {
    m_statusText->setText(tr("Consensus of label folders: open a mesh or a folder of shapes first"));
    return;
  }
  ConsensusDialog dialog(shapes, this);
  if (dialog.exec() != QDialog::Accepted) return;
  QStringList sources = dialog.files();
  if (dialog.includeOpen()) sources.prepend(shapes);
  consensusOfFolders(shapes, sources, dialog.outputFolder(), dialog.options());
}

void MainWindow::consensusOfFolders(const QString& shapesFolder, const QStringList& sourceFolders,
                                    const QString& outFolder, const LabelConsensusOptions& options) {
  m_statusText->setText(tr("voting over the label folders of %1 ...").arg(QDir::toNativeSeparators(shapesFolder)));
  m_jobs->start(
      QStringLiteral("consensus"),
      [shapesFolder, sourceFolders, outFolder, options](const RunControl& c) {
        return reportedWork<FolderConsensusReport>([&] {
          std::vector<std::filesystem::path> sources;
          for (const QString& f : sourceFolders) sources.emplace_back(f.toStdU16String());
          return partscope::consensusOfFolders(std::filesystem::path(shapesFolder.toStdU16String()), sources,
                                               std::filesystem::path(outFolder.toStdU16String()), options, c);
        });
      },
      [this, shapesFolder, sourceFolders, outFolder](std::any result) {
        const auto r = reportedResult<FolderConsensusReport>(std::move(result));
        if (!r->error.isEmpty()) {
          m_consensusSummary = reportJobError(tr("Consensus of label folders"), r->error);
          return;
        }
        const FolderConsensusReport& report = r->report;
        double disputed = 0.0;
        for (const ConsensusShapeReport& s : report.shapes) disputed += s.disputedArea;
        QStringList agreement;
        for (int k = 0; k < sourceFolders.size(); ++k)
          agreement << tr("%1 %2%")
                           .arg(sourceFolders[k] == shapesFolder ? tr("the files beside the meshes")
                                                                 : QDir::toNativeSeparators(sourceFolders[k]))
                           .arg(100.0 * report.sourceAgreement[static_cast<std::size_t>(k)], 0, 'f', 1);
        m_cosegOut = outFolder;  // Edit > Apply result and the overview read the consensus now
        m_consensusSummary =
            tr("Consensus of %1 folders for %2 shapes into %3 (labels matched by %4): %5% of the area disputed on "
               "average, Fleiss' kappa %6; agreement with it: %7")
                .arg(sourceFolders.size())
                .arg(report.shapes.size())
                .arg(QDir::toNativeSeparators(outFolder))
                .arg(report.matchingUsed == LabelMatching::ByName ? tr("name") : tr("overlap"))
                .arg(100.0 * disputed / std::max<std::size_t>(1, report.shapes.size()), 0, 'f', 1)
                .arg(std::isnan(report.kappa) ? tr("undefined") : QString::number(report.kappa, 'f', 3))
                .arg(agreement.join(tr(", "))) +
            skippedText(report.skipped);
        m_statusText->setText(m_consensusSummary);
        showSetOverview(shapesFolder, outFolder);
      });
}

int MainWindow::goToSmallPiece(int step) {
  if (!m_doc->hasMesh()) return -1;
  const double percent = smallPiecePercent();
  std::vector<LabelPiece> pieces;
  try {
    pieces = m_doc->smallPieces(percent / 100.0);
  } catch (const Error& e) {  // a remembered share outside [0, 100)
    m_statusText->setText(QString::fromStdString(e.what()));
    return -1;
  }
  const QString share = QString::number(percent, 'g', 3);
  if (pieces.empty()) {
    m_smallPiece = -1;
    m_statusText->setText(tr("No piece under %1% of the surface").arg(share));
    return -1;
  }
  const int n = static_cast<int>(pieces.size());
  m_smallPiece = m_smallPiece < 0 ? (step > 0 ? 0 : n - 1) : ((m_smallPiece + step) % n + n) % n;
  const LabelPiece& p = pieces[static_cast<std::size_t>(m_smallPiece)];
  const FacesView v = facesView(*m_doc->mesh(), p.faces);
  m_view->lookAt({v.boxMin.x(), v.boxMin.y(), v.boxMin.z()}, {v.boxMax.x(), v.boxMax.y(), v.boxMax.z()},
                 {v.direction.x(), v.direction.y(), v.direction.z()}, {v.up.x(), v.up.y(), v.up.z()});
  const QString label = p.label < 0
                            ? tr("unlabelled")
                            : QString::fromStdString(m_doc->labeling().names[static_cast<std::size_t>(p.label)]);
  const QString faces = p.faces.size() == 1 ? tr("1 face") : tr("%1 faces").arg(p.faces.size());
  m_statusText->setText(tr("Small piece %1 of %2: %3, %4, %5% of the surface (under %6%; N / Shift+N: next / "
                           "previous, Shift+S removes them)")
                            .arg(m_smallPiece + 1)
                            .arg(n)
                            .arg(label, faces)
                            .arg(100.0 * p.area / m_doc->mesh()->totalArea(), 0, 'f', 3)
                            .arg(share));
  return m_smallPiece;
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
