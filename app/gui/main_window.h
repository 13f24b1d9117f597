#pragma once
// MainWindow: the PartScope annotation application: the mesh view, tools, label palette, dataset
// browser, undo/redo, label files, export, autosave with recovery, and background jobs with
// progress + cancel in the status bar.
#include <QMainWindow>
#include <QSettings>
#include <QString>
#include <QStringList>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "eval/label_consensus.h"
#include "geometry/mirror.h"
#include "mesh/label_vocabulary.h"
#include "mesh/mesh.h"
#include "mesh/point_labels.h"
#include "methods/coseg/shape_segments.h"

class QLabel;
class QProgressBar;
class QToolButton;
class QTableView;
class QTimer;
class QActionGroup;
class QSpinBox;
class QDoubleSpinBox;
class QCheckBox;
class QComboBox;
class QMenu;
class QDialog;

#include "mesh_view.h"

namespace partscope {
struct SupervisedModel;
}

namespace partscope::app {
class LabelDocument;
class ToolController;
class LabelPalette;
class DatasetModel;
class JobRunner;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a mesh file (in the background) or a folder (dataset browser + its first mesh).
  void openPath(const QString& path);
  // Opens a mesh file synchronously (tests, benchmarks). Throws IoError / InvalidInput.
  void openMeshNow(const QString& path);
  // Dataset browser: opens the shape delta rows after the current one (clamped; no-op at the
  // ends or without a dataset). Returns whether a shape is being opened.
  bool stepShape(int delta);

  // --- Settings remembered between runs (QSettings, INI format in the user's config folder:
  // organisation and application "PartScope"; tests redirect it with QSettings::setPath) ---
  // Recent files and folders, most recent first, at most kMaxRecentFiles, no duplicates.
  static constexpr int kMaxRecentFiles = 10;
  static std::unique_ptr<QSettings> openSettings();
  // The recent list after opening path: path (made absolute and clean) moves to the front, an
  // earlier spelling of the same path is removed, the list is cut to max entries.
  static QStringList withRecentFile(QStringList list, const QString& path, int max = kMaxRecentFiles);
  QStringList recentFiles() const;
  void addRecentFile(const QString& path);
  void clearRecentFiles();
  // The folder file dialogs start in (the folder of the last file opened or saved).
  QString lastDirectory() const { return m_lastDir; }
  // Writes window geometry/state, tool parameters and the last folder (also done on close and
  // in the destructor).
  void saveSettings() const;

  // --- Label vocabulary (File > Load / Save label vocabulary) ---
  // Merges the vocabulary file into the current palette (undoable; face labels untouched) and
  // keeps it as the dataset vocabulary: with "Apply the vocabulary to every opened shape" on (set
  // automatically when no mesh is open) it is merged into each shape opened later. Errors
  // (unreadable, malformed or foreign file) are shown in a dialog naming the file and the
  // problem, and change nothing. Returns whether it was loaded.
  bool loadVocabulary(const QString& path);
  // Writes the current palette's names and colours atomically. Errors: dialog. Returns success.
  bool saveVocabulary(const QString& path);

  // File > Import PartNet...: `folder` is one PartNet shape folder (result_after_merging.json or result.json over
  // objs/*.obj; core importPartNetShape with labels down to depth `level`) that becomes the mesh file `out`, its
  // labels in <stem>.json beside it, and opens. Otherwise it is a PartNet data folder: every shape folder in it
  // (of `category` when it is not empty) goes to out/<id>.ply with out/<id>.json (core importPartNetFolder), and
  // out opens as the dataset. Never over a file of the PartNet folder. On a worker; the outcome is the status line
  // and lastImportSummary(), a problem also a message box unless PARTSCOPE_NO_DIALOGS.
  // `instances`: a label per part node at that depth (leg, leg 2, ...) instead of one per name (core --instances).
  void importPartNet(const QString& folder, const QString& out, int level = 1, const QString& category = {},
                     bool instances = false);
  QString lastImportSummary() const { return m_importSummary; }
  // --- File > Export segmented mesh ---
  // The choices of the export dialog: whole mesh as PLY (colour + label per face) or OBJ (one
  // group per label), one PLY per label, one PLY per segment (core exportSegmentedMesh).
  static QStringList exportModes();
  // File > Load vertex labels / Export vertex labels: per-vertex label files (core vertex_labels.h; the load
  // is one undo step and leaves the file Save writes as it was). A problem is shown in a dialog; returns
  // whether it worked.
  bool loadVertexLabels(const QString& path) { return vertexLabelFile(path, true); }
  bool exportVertexLabels(const QString& path) { return vertexLabelFile(path, false); }
  // File > Load point labels / Export labelled points: labelled point clouds (core point_labels.h). The load
  // gives each face the label of the points nearest it, as one undo step (labelsPath: the .seg of a .pts file;
  // the menu finds it as ShapeNet part lays it out, or asks); the export samples `count` points by area. A
  // problem is shown in a dialog; returns whether it worked.
  bool loadPointLabels(const QString& path, const QString& labelsPath = {});
  // File > Load labels from another mesh: the labels of another mesh of the same object (a finer or coarser
  // copy, remeshed or repaired) carried to this one by closest points (LabelDocument::loadLabelsFromMesh), one
  // undo step; the status bar says how many faces lie across a boundary and how many stay unlabelled. False
  // (and the reason in the status bar) when the mesh or its labels cannot be used.
  bool loadLabelsFromMesh(const QString& meshPath);
  // File > Load the consensus of label files: per face the label most of the files (and the open labels first,
  // when includeOpen) give it (LabelDocument::loadConsensus), one undo step; the status bar says how much of the
  // area is unanimous, how many faces are disputed, Fleiss' kappa and each labeling's agreement with the result.
  // False (and the reason in the status bar) when a file cannot be used.
  bool loadConsensus(const QStringList& files, bool includeOpen, const LabelConsensusOptions& options = {});
  bool exportLabelledPoints(const QString& path, int count = PointSampleOptions{}.count);
  // File > Export segmented set: every labelled mesh of shapesFolder, with its labels beside it
  // (labelsFolder empty) or by name from a result folder, exported with choice `mode` into outDir on a
  // worker (core exportSegmentedFolder). The outcome (shapes, files, skipped ones with the reason) is
  // the status line and lastExportSummary().
  void exportSegmentedSet(const QString& shapesFolder, const QString& labelsFolder, const QString& outDir, int mode);
  QString lastExportSummary() const { return m_exportSummary; }
  // File > Export labelled points of the set: every labelled mesh of shapesFolder (labels beside it, or by name
  // from a result folder) sampled into outDir/<name>.<format> (format "ply", "txt" or "pts" with its .seg),
  // `count` points spread by area each, on a worker (core samplePointsInFolder): a point-cloud training set. The
  // outcome is the status line and lastExportSummary().
  void exportLabelledPointsOfSet(const QString& shapesFolder, const QString& labelsFolder, const QString& outDir,
                                 int count, const QString& format);
  // Exports with choice `mode` (index into exportModes()) into dir. Returns the number of files
  // written (0 on error, shown in a dialog).
  int exportSegmented(const QString& dir, int mode);

  // --- Boundary smoothing (Edit > Smooth boundary, S) ---
  // Smooths the boundary between the label of `face` and the label sharing the longest boundary
  // with it (one undo step). Returns the faces changed, or -1 when face is invalid or unlabelled.
  int smoothBoundaryAtFace(int face);
  // What S does: at the labelled face under the mouse cursor, else at the face last picked with
  // the Pick tool (Pick tool active), else between the current label and a neighbour label the
  // user chooses (no question when there is only one).
  void smoothBoundaryCommand();
  // Edit > Remove small pieces...: a dialog with the share of the surface (remembered between runs),
  // whether small unlabelled holes fill, and a live count of the change; OK applies it as one undo step
  // (LabelDocument::removeSmallPieces) and says in the status bar what changed.
  void removeSmallPiecesCommand();
  // The same without the dialog; returns the faces changed.
  int removeSmallPiecesNow(double percent, bool fillHoles);
  // Edit > Grow label (G) / Shrink label (Shift+G): the current label grows or shrinks by one ring of faces
  // (LabelDocument::growLabel / shrinkLabel, one undo step each, so a few presses move a boundary a few faces); the
  // status bar says how many faces changed, or why none did. Returns the faces changed.
  int growCurrentLabel(bool shrink);
  // Edit > Label the unlabelled faces (U): LabelDocument::fillUnlabelled, with the count in the status bar.
  int fillUnlabelledFaces();
  // Edit > Smooth every boundary (Alt+S); returns the faces changed (tests).
  int smoothEveryBoundary();
  // View > Go to the next / previous small piece (N, Shift+N): the camera looks at the next piece under
  // the remembered share of Remove small pieces (core findSmallPieces: smallest first; hidden labels'
  // pieces left out) from the side it faces (core facesView), and the status bar names it. Returns the
  // piece's index (0-based) in that list, or -1 when there is none.
  int goToSmallPiece(int step);
  // The share of Remove small pieces in percent, as last chosen (default: SmallPieceOptions').
  static double smallPiecePercent();
  // The palette's Split: the label's pieces of at least the share of Remove small pieces become labels of
  // their own (LabelDocument::splitLabel, one undo step); the status bar names them. Returns the number of
  // new labels.
  int splitLabel(int label);
  // Tools > Remove small pieces in every shape...: the folder dialog (the labels beside the meshes of the
  // open folder or the last result, the remembered share and holes, a new output folder), then
  // removeSmallPiecesInFolder.
  void removeSmallPiecesInFolderCommand();
  // Every labelled shape of shapesFolder (labels beside the meshes, or by name in labelsFolder) cleaned
  // into outFolder on a worker (core cleanLabelledFolder); outFolder becomes the last result and its set
  // overview opens. The outcome is the status line and lastCleanupSummary(); a problem is also shown in a
  // message box unless PARTSCOPE_NO_DIALOGS.
  void removeSmallPiecesInFolder(const QString& shapesFolder, const QString& labelsFolder, const QString& outFolder,
                                 double percent, bool fillHoles);
  QString lastCleanupSummary() const { return m_cleanupSummary; }
  // Tools > Consensus of label folders...: the folder dialog (folders of label files for the meshes of the open
  // folder, the label files beside the meshes first when ticked, votes, fill, a new output folder), then
  // consensusOfFolders.
  void consensusOfFoldersCommand();
  // The consensus of the label files found by name in sourceFolders (shapesFolder itself = the files beside the
  // meshes) for every mesh of shapesFolder, into outFolder on a worker (core consensusOfFolders); outFolder becomes
  // the last result and its set overview opens. The outcome (shapes, disputed area, kappa, each folder's agreement,
  // skipped shapes) is the status line and lastConsensusSummary(); a problem is also shown in a message box unless
  // PARTSCOPE_NO_DIALOGS.
  void consensusOfFolders(const QString& shapesFolder, const QStringList& sourceFolders, const QString& outFolder,
                          const LabelConsensusOptions& options = {});
  QString lastConsensusSummary() const { return m_consensusSummary; }
  // Tools > Label every shape from its points...: every mesh of shapesFolder labelled from its point cloud in
  // pointsFolder, found by name (NAME.ply, .txt, .pts, .xyz or points/NAME.pts, as ShapeNet part lays it out),
  // into outFolder/<name>.json on a worker (core labelFolderFromPoints); outFolder becomes the last result and
  // its set overview opens. The outcome (shapes, faces left unlabelled far from every point, skipped ones with
  // the reason) is the status line and lastPointsSummary(); a problem is also shown in a message box unless
  // PARTSCOPE_NO_DIALOGS.
  void labelSetFromPoints(const QString& shapesFolder, const QString& pointsFolder, const QString& outFolder);
  QString lastPointsSummary() const { return m_pointsSummary; }
  // " (N faces of locked or hidden labels left as they were)" after a face-wise edit that left some, else
  // empty.
  QString lockedNote() const;
  // Labels the open mesh with a supervised model (partscope-cli train): descriptors, p(l | D_f)
  // and the single-shape graph cut of core/methods/supervised run as a job; the result replaces
  // the labels as ONE undoable step. Model labels map onto the palette by name (same name = same
  // id; new names are appended with the model's colour). A bad model file is reported in a dialog
  // and changes nothing.
  void labelWithModel(const QString& modelPath);
  // Edit > Label like the labelled shapes (Ctrl+L), to carry labels to the next shape: the
  // supervised model trained, as Tools > Train model does, on the shapes of the open mesh's folder
  // that have a label file, the open shape left out, then the open mesh labelled with it as ONE
  // undoable step (as Label with model). One job ("label like folder"). The model is kept and reused
  // while the folder's label files (names, sizes, times) do not change, so the next shape only pays
  // for its own descriptors. Errors (no labelled shape in the folder) go to a dialog and change
  // nothing. Returns false when no mesh file is open.
  bool labelLikeFolder();
  bool lastLikeModelReused() const { return m_likeReused; }  // whether the last run reused the kept model
  // Tools > Train model from labelled shapes: the supervised model of thesis chapter 3 trained, as
  // a job ("train model"), on every shape of `folder` that has a label file (core trainFromFolders,
  // the same as `partscope-cli train FOLDER`: labels merged by name, a grid search of the weights
  // with >= 4 shapes), then written to modelPath (atomically; Cancel before the end writes nothing).
  // When done, the status line names the shapes, labels and file, and Label with model starts from
  // that file. Errors (fewer than 2 labelled shapes, unreadable files) go to a dialog.
  void trainModelFromFolder(const QString& folder, const QString& modelPath);
  // The menu command: offers to save the open shape's labels first (training reads the label files),
  // then asks for the folder (default: the dataset browser's) and where to save the model.
  void trainModelCommand();
  // The folder a folder command starts in: the dataset browser's, else the open mesh's, else the last one used.
  QString shapesFolder() const;
  QString lastModelPath() const { return m_lastModel; }
  // Tools > Label folder with model: every mesh of `folder` labelled with the model at modelPath, as
  // a job ("label folder"; core labelFolder, like `partscope-cli label MODEL DIR`), into
  // outDir/<name>.json. outDir then becomes the folder Edit > Apply result reads from, so stepping
  // through the shapes (PageDown) and applying each result is the way to review and fix them.
  // Meshes that fail are listed; outDir = folder is refused (its label files would be overwritten).
  void labelFolderWithModel(const QString& modelPath, const QString& folder, const QString& outDir);
  void labelFolderCommand();  // the menu command: model (default: the last trained), folder, output folder
  // View > Colour by bilateral map: the region of interest of the bilateral map (thesis ch. 5,
  // core/methods/partial/bilateral.h) from face `from` to face `to` of the current mesh, coloured
  // by bin (1..20, grey outside), computed as a job ("bilateral map"). The menu action uses the
  // last two faces picked with the Pick tool. Returns false (status message) without a mesh or
  // with invalid or equal faces.
  bool showBilateralMap(int from, int to);
  // Tools > Match with another shape: point correspondence between the open mesh and the mesh at
  // path (bilateral maps, thesis ch. 5) as a job ("partial matching"); the result opens in a
  // window with both shapes side by side, each matched pair of feature points painted as a patch
  // of the same colour. Returns false when no mesh is open (the job reports its own errors).
  bool matchWithShape(const QString& path);
  // Tools > Compare with labels: the open mesh's labeling (as it is now, unsaved edits included)
  // against a label file of the same mesh, such as a co-segmentation or model result, ground truth
  // or another annotator's work, by core's compareLabelings (eval/label_comparison.h: the file is
  // the reference; labels matched by name, or by the best one-to-one matching when the names
  // differ). Opens a window with both side by side and their cameras linked; the file's labels take
  // the colours of the labels they are matched to. "Show differences" paints the disagreeing faces
  // red on both sides. The summary gives the agreement (eq. 4.12), the per-part IoU and the largest
  // confusions. Returns false without a mesh (status message) or when the file cannot be read or
  // does not fit the mesh (an error dialog naming the file); nothing changes in the document.
  bool compareWithLabels(const QString& path);
  // Tools > Part correspondence with another shape: the open mesh and the mesh at otherPath put in
  // part correspondence by the supervised model at modelPath (thesis chapter 3, core
  // correspondShapes: joint labeling with the inter-mesh arcs of feature pairing; knowledge only,
  // and said so, for a model trained on one shape) as a job ("part correspondence"). The result
  // opens in a window with both shapes side by side in the model's label colours; the summary lists
  // each part with its area and pieces on both shapes, and whether it is matched. "Use these labels
  // for the open shape" applies the open shape's side as ONE undoable step. Returns false without a
  // mesh; the job reports its own errors (bad model, unreadable mesh) in a dialog.
  bool partCorrespondence(const QString& modelPath, const QString& otherPath);

  // --- Tools > Co-segment dataset (thesis chapter 4, core/methods/coseg) ---
  struct CosegRequest {
    QString folder;            // the meshes of one family
    int labels = 4;            // L, the maximum number of part classes
    QString outDir;            // where the labels and report.json go
    bool initialOnly = false;  // skip the graph-cut refinement
    // Guided (docs/RESULTS.md "Co-segmentation guided by a few labelled shapes"): the shapes of the
    // folder that have a label file are examples and keep their labels; the others take the
    // examples' label names. L is then the examples' vocabulary size (labels is ignored).
    bool guided = false;
    // > labels (unguided): every L from labels to labelsTo (core cosegmentLabelRange), each into
    // outDir/L<L>, then a table to choose L by (CosegSweepDialog, sweepShown); the first L's folder
    // becomes the last result until another is chosen.
    int labelsTo = 0;
    // The result depends on the seed of the SDF rays (docs/RESULTS.md "How much the table depends on
    // the seed"): another seed is another draw, and runs > 1 votes per face over that many seeds
    // (CosegOptions::ensembleRuns), which narrows the spread on most classes at runs times the cost.
    std::uint64_t seed = 1;
    int runs = 1;
  };
  // Runs the co-segmentation as a job (kind "co-segment", progress and Cancel in the status bar):
  // loads every mesh of the folder (unreadable ones are skipped and listed), core cosegment with
  // the default CosegOptions (the descriptor cache lives in the user's cache folder, so a re-run
  // with another L takes seconds), then writeCosegOutput into outDir: the same files as
  // `partscope-cli coseg` (<name>.seg, <name>.json, <name>_initial.seg, report.json). Cancelled
  // before the end: nothing is written. When done: a summary (shapes used, skipped with reasons)
  // in the status line and a message box; outDir becomes the folder Apply reads from.
  void startCosegmentation(const CosegRequest& request);
  // Tools > Co-segment dataset...: the dialog (folder, L, output folder, initial only), defaults
  // from the dataset browser's folder or the open mesh's folder.
  void cosegmentDatasetCommand();
  QString lastCosegFolder() const { return m_cosegOut; }
  // The set overview's "Name the parts": writes the result's label files with the new names to
  // outFolder on a worker (renameResultFolder), makes it the last result, and shows its overview.
  // A problem is shown in the status bar (and a message box unless PARTSCOPE_NO_DIALOGS).
  void nameResultParts(const QString& shapesFolder, const QString& resultFolder,
                       const std::vector<std::pair<std::string, std::string>>& renames, const QString& outFolder);
  // The summary of the last finished co-segmentation (also shown in the status line).
  QString lastCosegSummary() const { return m_cosegSummary; }
  // Edit > Apply co-segmentation result: reads <outDir>/<mesh stem>.json (outDir empty: the last
  // co-segmentation's folder, else the user is asked) for the open mesh and makes it the labeling
  // in ONE undoable step (the label file keeps pointing where it did: Save does not write into
  // the result folder). A missing result or one whose face count differs from the mesh is
  // reported and changes nothing. Returns whether it applied.
  bool applyCosegResult(const QString& outDir = {});

  // --- Mirror (Edit > Mirror painting, Edit > Mirror labels to the other side) ---
  // The open mesh's plane of symmetry (core findMirrorPlane) and the face each face's mirror image lands on (core
  // mirrorFaceMap) are computed once per mesh, as a job (kind "mirror": progress and Cancel in the status bar;
  // 0.15 s for a labeledDb shape, about 5 s at 1.2M faces, docs/RESULTS.md "Mirror symmetry").
  // setMirrorPainting(true): once they are known, the brush, eraser, fills, rectangle and lasso also label the mirror
  // images of what they label, with the other side's label (ToolController::setMirrorFaces), and the status bar
  // gives the plane and how much of the surface mirrors onto it. Ticks or unticks the action; another mesh gets its
  // own plane while it stays ticked; a cancelled or failed job unticks it.
  void setMirrorPainting(bool on);
  bool mirrorPainting() const;
  // Edit > Mirror labels to the other side: once the plane is known, LabelDocument::mirrorLabels (the side with
  // less labelled area takes its mirror image's labels, one undo step); the status bar says what changed.
  void mirrorLabelsCommand();
  // The open mesh's plane, when computed (else nullptr).
  const MirrorPlaneResult* mirrorPlane() const;
  // Edit > Mirror plane: how the plane is found: automatically (default), from the coordinate plane across x, y or z
  // through the centroid, or from the plane between the last two faces picked with the Pick tool (one on each side:
  // core bisectingPlane), each refined as core findMirrorPlane refines. Drops the plane computed so far; mirror
  // painting that is on gets the new plane. Returns false, with a status message and nothing changed, for Given
  // without two picked faces. Another mesh goes back from Given to Automatic.
  bool setMirrorPlaneStart(MirrorPlaneStart start);
  MirrorPlaneStart mirrorPlaneStart() const { return m_mirrorStart; }

  // --- Help menu ---
  // Help > Keyboard shortcuts: an HTML table generated from every QAction of the window that has
  // a shortcut (so it cannot go stale), grouped by menu / toolbar, followed by the mouse bindings.
  // View > Set overview: every shape of folder as a thumbnail in its label colours, labels from
  // beside the meshes (labelsFolder empty) or by name from a result folder; matchTruth: the result in
  // the colours of the label files beside the meshes, with each shape's agreement (loadOverviewInput).
  // Loads on a worker, renders here, then shows the window (and emits overviewShown); double-click on
  // a shape opens it. Errors (no label files to match) go to the job's error dialog.
  void showSetOverview(const QString& folder, const QString& labelsFolder = {}, bool matchTruth = false);
  void setOverviewCommand();  // the menu command: the shapes folder; asks which labels when a result is known

  QString shortcutsHtml() const;
  // Help > About PartScope: version, Qt / VTK / Eigen / OpenMesh versions, citations (HTML).
  static QString aboutHtml();
  void showShortcuts();

  // --- Autosave and recovery ---
  // What to do when an opened mesh has an autosave file newer than its labels: ask (a dialog;
  // skipped when PARTSCOPE_NO_DIALOGS is set), or recover / discard without asking
  // (partscope --recover yes|no).
  enum class RecoveryPolicy { Ask, Yes, No };
  void setRecoveryPolicy(RecoveryPolicy policy) { m_recovery = policy; }
  // Autosave period (default 30 s; partscope --autosave-seconds N). seconds >= 1 (clamped).
  void setAutosaveInterval(int seconds);
  int autosaveIntervalSeconds() const;

  widgets::MeshView* view() const { return m_view; }
  LabelDocument* document() const { return m_doc; }
  ToolController* tools() const { return m_tools; }
  LabelPalette* palette() const { return m_palette; }
  DatasetModel* dataset() const { return m_dataset; }
  JobRunner* jobs() const { return m_jobs; }

 signals:
  // A mesh was opened and shown (after the recovery question), from any path.
  void meshOpened();
  // View > Set overview opened its window.
  void overviewShown(QDialog* overview);
  // A co-segmentation over a range of L finished and shows its table (CosegSweepDialog).
  void sweepShown(QDialog* sweep);

 protected:
  void closeEvent(QCloseEvent* event) override;
  // Drag and drop: a dropped mesh file or folder (first local URL) is opened like File > Open.
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void buildActions();
  void buildFileMenu();
  void buildEditMenu();
  void buildViewMenu();
  void buildToolBar();
  void buildToolsMenu();
  void buildHelpMenu();
  void openMeshInBackground(const QString& path);
  void afterOpen();
  bool maybeSave();
  bool saveLabels();
  bool saveLabelsAs();
  void updateTitle();
  void showError(const QString& what, const std::exception& e);
  // The failure of a file action in the status bar ("<what>: <reason>"), and in a dialog unless
  // PARTSCOPE_NO_DIALOGS is set (tests read the status bar).
  void reportFailure(const QString& what, const std::exception& e);
  bool vertexLabelFile(const QString& path, bool load);  // loadVertexLabels, exportVertexLabels
  // The folder of the open shape for a whole-set command `what` (empty, with the reason in the status line,
  // when no folder is open), and where its labels come from: *labels empty = beside the meshes, else the last
  // result, as the user chose when there is one. False when there is no folder or the user cancelled.
  bool chooseSetAndLabels(const QString& what, QString* shapes, QString* labels);
  // How a folder command's job that failed ends: "WHAT: error" in the status line (returned) and, unless
  // PARTSCOPE_NO_DIALOGS, the error in a message box titled `what`.
  QString reportJobError(const QString& what, const QString& error);
  void restoreSettings();
  void rememberDirectoryOf(const QString& path);
  void rebuildRecentMenu();

  widgets::MeshView* m_view;
  LabelDocument* m_doc;
  ToolController* m_tools;
  LabelPalette* m_palette;
  DatasetModel* m_dataset;
  QTableView* m_datasetView;
  JobRunner* m_jobs;
  QLabel* m_statusText;
  QProgressBar* m_progress;
  QToolButton* m_cancel;
  QTimer* m_autosave;
  QComboBox* m_brushModeBox = nullptr;                  // brush radius: pixels / geodesic
  QDoubleSpinBox* m_geodesicBox = nullptr;              // geodesic brush radius (% of the bbox diagonal)
  QSpinBox* m_radiusBox = nullptr;                      // brush radius (px)
  QDoubleSpinBox* m_angleBox = nullptr;                 // fill angle threshold (degrees)
  QDoubleSpinBox* m_segmentAreaBox = nullptr;           // Segments tool: smallest segment (% of the area)
  QCheckBox* m_throughBox = nullptr;                    // paint through
  QMenu* m_recentMenu = nullptr;                        // File > Open recent
  std::shared_ptr<const LabelVocabulary> m_vocabulary;  // the dataset vocabulary (last loaded)
  QString m_vocabularyPath;
  QAction* m_vocabularyEveryShape = nullptr;     // File > Apply the vocabulary to every opened shape
  QString m_lastDir;                             // start folder of file dialogs
  QString m_consensusSummary;                    // outcome of the last Consensus of label folders
  QString m_cleanupSummary;                      // outcome of the last Remove small pieces in every shape
  QString m_pointsSummary;                       // outcome of the last Label every shape from its points
  QString m_importSummary;                       // outcome of the last Import PartNet
  QString m_cosegOut;                            // output folder of the last finished co-segmentation
  std::pair<QString, QString> m_applyAfterOpen;  // set overview: mesh path, result folder to apply once it opens
  QString m_lastModel;                           // model file of the last finished training
  QString m_cosegSummary;
  QString m_exportSummary;
  QDialog* m_shortcutsDialog = nullptr;     // Help > Keyboard shortcuts (non-modal, reused)
  QAction* m_labelColoursAction = nullptr;  // View > Label colours (T)
  QAction* m_areaAction = nullptr;          // View > Colour by face area
  QAction* m_sdfAction = nullptr;           // View > Colour by shape diameter
  QAction* m_dihedralAction = nullptr;      // View > Colour by dihedral angle
  QAction* m_bilateralAction = nullptr;     // View > Colour by bilateral map of the last two picks
  int m_previousPickedFace = -1;            // the pick before m_pickedFace (bilateral map source)
  void startBilateralMap(int from, int to);
  QDialog* m_matchDialog = nullptr;    // the last correspondence window (replaced by the next one)
  QDialog* m_compareDialog = nullptr;  // the last comparison window (replaced by the next one)
  QDialog* m_partDialog = nullptr;     // the last part-correspondence window (replaced by the next one)
  // labelLikeFolder's kept model and the state of the label files it was trained on.
  std::shared_ptr<const SupervisedModel> m_likeModel;
  QString m_likeKey;
  bool m_likeReused = false;
  // Makes `labels` (ids of model's labels) the document's labeling as one undoable step named
  // `text`: model labels map onto the palette by name (new names appended with the model's colour).
  void applyModelLabels(const SupervisedModel& model, const std::vector<int>& labels, const QString& text);
  QAction* m_mirrorPaintAction = nullptr;                        // Edit > Mirror painting
  MirrorPlaneStart m_mirrorStart = MirrorPlaneStart::Automatic;  // Edit > Mirror plane
  MirrorPlane m_mirrorGiven;                                     // its start for Given (two picked faces)
  QList<QAction*> m_mirrorStartActions;                          // the Mirror plane menu, in enum order
  // The mirror plane and face map of m_mirrorMesh (MirrorPlane section); computed by withMirror.
  std::shared_ptr<const Mesh> m_mirrorMesh;
  MirrorPlaneResult m_mirrorPlane;
  std::vector<int> m_mirrorMap;
  // Runs `then` on the GUI thread once the open mesh's plane and map are known (at once when they are).
  void withMirror(std::function<void()> then);
  QString mirrorPlaneText() const;  // "plane ..., 85% of the surface mirrors onto it"
  // Computes the SDF of the current mesh in the JobRunner (kind "shape diameter") and shows its
  // normalised values as face scalars when it finishes (if the action is still checked).
  void startShapeDiameter();
  // After a cancelled or failed SDF job: unticks SDF and restores the view before it.
  void revertShapeDiameter();
  // Segments tool: computes the open mesh's candidate segments in the JobRunner (kind "segments", core
  // segmentShape at the tool options' smallest segment) and gives them to the tool when they are done (if the mesh is
  // still open). The face descriptors are kept for the mesh, so another smallest segment only runs the mean-shift.
  void startSegments();
  // Segments tool, Shift+click: splits the segment in the JobRunner (kind "split segment", core splitSegment with the
  // kept descriptors) and gives the tool the new segments; the status bar says into how many pieces.
  void startSegmentSplit(int segment);
  std::shared_ptr<const Mesh> m_segmentsMesh;  // the mesh m_segments belongs to
  ShapeSegments m_segments;  // its last run, for its descriptors (resegmentShape, splitSegment); the segments and their
                             // count are the tool's
  void showFaceAreas();
  void showDihedral();
  widgets::MeshView::ColourMode baseColourMode() const;  // label colours or shading (T)
  enum class ScalarView { None, Area, Dihedral };
  RecoveryPolicy m_recovery = RecoveryPolicy::Ask;
  int m_pickedFace = -1;  // last face picked with the Pick tool
  int m_smallPiece = -1;  // the piece goToSmallPiece showed last, in its list
  // The last SDF computed (for the Pick tool's read-out) and the mesh it belongs to.
  std::shared_ptr<const Mesh> m_sdfMesh;
  std::vector<double> m_sdf, m_sdfNormalised;     // per face: mesh units / [0, 1]
  ScalarView m_viewBeforeSdf = ScalarView::None;  // what SDF replaced (restored on cancel)
};

}  // namespace partscope::app
