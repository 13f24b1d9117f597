#pragma once
// LabelDocument: the annotation state of one mesh: the immutable mesh, its Labeling, and a
// QUndoStack of commands that store exactly the changed face ids with their old and new labels
// (or, for palette edits, the old and new palettes). Saves/loads through core (readLabels /
// writeLabels), exports through core/mesh/export.h, and keeps an autosave side file.
// GUI thread only.
#include <QObject>
#include <QString>
#include <QStringList>
#include <QUndoStack>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "eval/label_consensus.h"
#include "geometry/label_transfer.h"
#include "geometry/mirror.h"
#include "mesh/export.h"
#include "mesh/label_cleanup.h"
#include "mesh/label_growth.h"
#include "mesh/label_vocabulary.h"
#include "mesh/labels.h"
#include "mesh/mesh.h"
#include "mesh/point_labels.h"

namespace partscope::app {

class LabelDocument : public QObject {
  Q_OBJECT
 public:
  explicit LabelDocument(QObject* parent = nullptr);
  ~LabelDocument() override;

  // Replaces the document (clears undo history). labels must fit mesh (validateLabeling).
  // Throws InvalidInput.
  void reset(std::shared_ptr<const Mesh> mesh, Labeling labels, const QString& meshPath = {},
             const QString& labelPath = {});
  // What openMesh reads: the mesh and, when one is found by name (findLabelFile), its labels; a
  // mesh file's own per-face labels (PLY label property, OBJ groups) when no label file exists.
  // Throws IoError / InvalidInput, also IoError (naming the file) for a file without faces, such as
  // a point cloud: there is nothing to label. Threading: any thread (the app reads on a worker).
  struct LoadedMesh {
    std::shared_ptr<const Mesh> mesh;
    Labeling labels;
    QString labelPath;  // empty when the labels did not come from a label file
  };
  static LoadedMesh loadMesh(const QString& meshPath);
  // loadMesh, then reset. Throws as loadMesh (the document is unchanged then).
  void openMesh(const QString& meshPath);

  bool hasMesh() const { return m_mesh != nullptr; }
  const std::shared_ptr<const Mesh>& mesh() const { return m_mesh; }
  const Labeling& labeling() const { return m_labels; }
  const std::vector<int>& faceLabels() const { return m_labels.faceLabels; }
  QString meshPath() const { return m_meshPath; }
  QString labelPath() const { return m_labelPath; }
  QUndoStack* undoStack() { return &m_undo; }
  bool isModified() const { return !m_undo.isClean(); }

  // --- Edits (each one undoable) ---
  // Sets label (or kUnlabelled) on faces; only faces whose label changes are recorded. Returns
  // the number of changed faces (0: nothing pushed). Between beginStroke/endStroke consecutive
  // paints merge into one undo step (a brush stroke).
  int paintFaces(const std::vector<int>& faces, int label, const QString& text = QStringLiteral("Paint"));
  // The same, and mirrorFaces with mirrorLabel (mirror painting: the faces' mirror images, with the label of the
  // other side) in the same undo step; a face in both lists takes `label`. mirrorLabel -2 = none.
  int paintFaces(const std::vector<int>& faces, int label, const std::vector<int>& mirrorFaces, int mirrorLabel,
                 const QString& text);
  void beginStroke();
  void endStroke();
  // Palette: returns the new label id.
  int addLabel(const QString& name, const Rgb& colour);
  int addLabel(const QString& name);  // default colour for the next id
  void renameLabel(int label, const QString& name);
  void recolourLabel(int label, const Rgb& colour);
  // Faces of `from` get `into`; `from` is then deleted (ids above it shift down by one).
  void mergeLabels(int from, int into);
  // The label's pieces under a share of the surface stay, every other piece but the largest becomes a new
  // label (core splitLabelIntoPieces), as one undo step when anything changes. Throws InvalidInput.
  LabelSplit splitLabel(int label, double minAreaFraction);
  // Faces of label become unlabelled; ids above it shift down by one.
  void deleteLabel(int label);
  // Merges a label vocabulary into the palette (core mergeVocabulary: by name; ids and face
  // labels unchanged, colours updated, new names appended) as ONE undoable step; nothing is
  // pushed when the palette does not change. Without a mesh: no-op (empty result).
  VocabularyMergeResult applyVocabulary(const LabelVocabulary& vocabulary);
  // Replaces the whole labeling (undoable), e.g. an automatic segmentation result.
  void replaceLabeling(Labeling labels, const QString& text);
  // Re-optimises the boundary between labelA and labelB (core smoothLabelBoundary, two-label min
  // cut over a band of bandRings rings) as ONE undoable step. Returns the number of changed faces
  // (0: nothing pushed). Throws InvalidInput (labels that do not exist or are equal).
  int smoothBoundary(int labelA, int labelB, int bandRings = 3);
  // Edit > Smooth every boundary: every boundary between two labels, longest first (core smoothAllLabelBoundaries),
  // as ONE undoable step; locked and hidden labels keep their faces. Returns the changed faces; *boundaries (when
  // given) the pairs of labels smoothed.
  int smoothAllBoundaries(int* boundaries = nullptr, int bandRings = 3);
  // Edit > Remove small pieces: every piece (edge-connected faces of one label) under maxAreaFraction
  // of the mesh's area takes the label it shares the longest boundary with, and small unlabelled
  // holes fill when fillHoles (core removeSmallPieces), as ONE undoable step; the pieces of locked and
  // hidden labels stay, and no piece takes a hidden label. Returns the core result (nothing is pushed
  // when no face changes). previewSmallPieces computes the same without changing anything (the
  // dialog's count). Without a mesh: an empty result. Throws InvalidInput (a share outside [0, 1)).
  SmallPieceResult previewSmallPieces(double maxAreaFraction, bool fillHoles) const;
  SmallPieceResult removeSmallPieces(double maxAreaFraction, bool fillHoles);
  // The pieces under maxAreaFraction of the area, smallest first, hidden labels' pieces left out (core
  // findSmallPieces; View > Go to the next small piece). Without a mesh: none. Throws InvalidInput.
  std::vector<LabelPiece> smallPieces(double maxAreaFraction) const;

  // Edit > Mirror labels to the other side: each face on the side of `plane` with less labelled area takes the
  // label of the face its mirror image lands on (core mirrorLabels, left and right swapped in the names; labels
  // the other side needs are added), as ONE undoable step; faces of locked or hidden labels stay, and no face
  // takes a hidden label. Returns the core report (changedFaces: the faces changed here). Without a mesh: an
  // empty report. Throws InvalidInput.
  MirrorLabelReport mirrorLabels(const MirrorPlane& plane);
  // Edit > Grow label (G) / Shrink label (Shift+G): the faces within `rings` rings of `label`'s boundary take it,
  // or those of its own faces take the label of the nearest face outside it (core growLabel / shrinkLabel), as ONE
  // undoable step. Locked and hidden labels keep their faces and stop the growth; no face takes a hidden label, so a
  // boundary with one does not move. Returns the faces changed (0: nothing pushed). Without a mesh: 0. Throws
  // InvalidInput (a label that does not exist; growing a hidden label, whose faces would vanish as they grow).
  int growLabel(int label, int rings);
  int shrinkLabel(int label, int rings);
  // Edit > Label the unlabelled faces (U): every unlabelled face the visible labels reach takes the nearest one
  // (core fillUnlabelled), as ONE undoable step. Returns the faces changed.
  int fillUnlabelled();

  // --- Files ---
  // Writes labels in the format of the extension (.json .seg .txt .ply) via core writeLabels;
  // marks the document clean and removes the autosave file. Throws IoError / InvalidInput.
  void saveLabels(const QString& path);
  // Reads labels (any core format) as one undoable replacement. Throws IoError.
  void loadLabels(const QString& path);
  // Reads per-vertex labels (core readVertexLabels: a face takes the label of most of its corners) as one
  // undoable replacement. The label file Save writes stays what it was: a vertex file is not overwritten
  // with face labels. Throws IoError.
  void loadVertexLabels(const QString& path);
  // Writes the labels per vertex (core writeVertexLabels); an export: the document stays as it is.
  void exportVertexLabels(const QString& path) const;
  // Reads labelled points (core readLabelledPoints; labelsPath for a file of points without labels) and gives
  // each face the label of the points nearest it (core faceLabelsFromPoints), as one undoable replacement; the
  // file Save writes stays what it was. Throws IoError, InvalidInput (points that do not lie on the mesh).
  PointTransferReport loadPointLabels(const QString& path, const QString& labelsPath = {});
  // Carries the labels of another mesh of the same object (a finer or coarser copy, remeshed or repaired; its
  // labels found as when it is opened) to this one (core transferLabels with TransferAlignment::Automatic: as they
  // are, else with the bounding boxes matched, else turned into place; the report says which), as one undoable
  // replacement; the file Save writes stays what it was. Throws IoError (the mesh or its labels), InvalidInput (a
  // mesh without labels, meshes that do not overlap however aligned).
  LabelTransferReport loadLabelsFromMesh(const QString& meshPath);
  // The consensus of label files of this mesh (core computeLabelConsensus: per face the label most of them give),
  // with the open labels as the first labeling when includeOpen (their names and colours lead), as one undoable
  // replacement; the file Save writes stays what it was. Throws IoError (a file), InvalidInput (fewer than two
  // labelings, a file that does not fit the mesh; the message names it).
  LabelConsensusResult loadConsensus(const QStringList& files, bool includeOpen, const LabelConsensusOptions& options);
  // Samples `count` points by area with their faces' labels (core samplePoints, seed 1) and writes them (core
  // writeLabelledPoints); an export. Returns the files written.
  std::vector<std::filesystem::path> exportLabelledPoints(const QString& path, int count) const;
  // exportSegmentedMesh into outDir. Throws IoError.
  std::vector<std::filesystem::path> exportMesh(const QString& outDir, const ExportOptions& options);

  // Autosave side file: "<mesh path>.autosave.json" (PartScope JSON), written atomically; for a
  // mesh in a read-only folder, "<app data>/autosave/<mesh file>-<path hash>.autosave.json".
  QString autosavePath() const;
  // Writes the autosave file when there are unsaved changes. Returns whether it wrote.
  bool autosave();
  // An autosave file newer than the last save exists for the current mesh.
  bool hasRecovery() const;
  // Loads the autosave file as one undoable replacement (the document becomes modified).
  void recover();
  void discardRecovery();

  // --- Locked and hidden labels (view states: neither saved nor undone) ---
  // The face-wise edits (paintFaces, smoothBoundary) leave the faces of a locked or hidden label as
  // they are; painting with a locked label still adds faces to it, painting with a hidden one is
  // refused (the faces would vanish as they are painted). The view does not draw or pick the faces
  // of hidden labels (MeshView::setHiddenLabels). Whole-labeling replacements (load, apply a result,
  // label with a model, palette edits) are not held back. Both states follow their labels through
  // palette edits and their undo: by id while the number of labels stays the same (rename,
  // recolour), by name when it changes (add, merge, delete; undoing a delete brings the state back).
  // reset() clears them.
  void setLabelLocked(int label, bool locked) { setLabelState(label, kLocked, locked); }
  bool isLabelLocked(int label) const { return labelState(label) & kLocked; }
  void setLabelHidden(int label, bool hidden) { setLabelState(label, kHidden, hidden); }
  bool isLabelHidden(int label) const { return labelState(label) & kHidden; }
  void showAllLabels();
  // Hides every label but `label` and shows `label` (no-op for an id that does not exist).
  void showOnlyLabel(int label);
  // Per label id, 1 where the label is hidden (what MeshView::setHiddenLabels takes).
  std::vector<char> hiddenLabels() const;
  // Faces the last paintFaces / smoothBoundary left as they were because their label is locked or
  // hidden.
  int facesLeftAlone() const { return m_leftAlone; }

  // Label ids: the first label with this name, or -1.
  int findLabel(const QString& name) const { return m_labels.findLabel(name.toStdString()); }
  double faceArea(int face) const;

 signals:
  void meshReset();                                  // new mesh (and labels)
  void facesChanged(const std::vector<int>& faces);  // labels of these faces changed
  void labelingChanged();                            // palette or many faces changed
  void modifiedChanged(bool modified);
  void labelStatesChanged();  // a label was locked, unlocked, hidden or shown

 private:
  friend class PaintCommand;
  friend class ReplaceCommand;
  void applyFaces(const std::vector<int>& faces, const std::vector<int>& labels);
  void applyLabeling(const Labeling& labels);
  // Pushes the faces whose label differs in `labels` (one per face) as one paint command that never
  // merges with another; faces of a locked or hidden label are left (counted in m_leftAlone). Returns
  // the number of faces pushed.
  int pushLabelChanges(const std::vector<int>& labels, const QString& text);
  // Grow, shrink and fill: locked and hidden labels kept, hidden ones given to no face; rings -1 = no limit.
  LabelGrowthOptions growthOptions(int rings) const;
  // The label ids whose lock / hide state has any of `bits` (kLocked, kHidden), ascending.
  std::vector<int> labelsWithState(unsigned char bits) const;

  std::shared_ptr<const Mesh> m_mesh;
  Labeling m_labels;
  QString m_meshPath;
  QString m_labelPath;
  QUndoStack m_undo;
  int m_strokeId = 0;  // > 0 while a stroke is open
  int m_nextStroke = 1;
  bool m_autosaveCurrent = true;  // no edits since the last autosave/save
  static constexpr unsigned char kLocked = 1, kHidden = 2;
  void setLabelState(int label, unsigned char bit, bool on);  // no-op for an id that does not exist
  unsigned char labelState(int label) const {
    return label >= 0 && static_cast<std::size_t>(label) < m_states.size() ? m_states[static_cast<std::size_t>(label)]
                                                                           : 0;
  }
  std::vector<unsigned char> m_states;                // per label id: kLocked | kHidden
  std::map<std::string, unsigned char> m_goneStates;  // states of labels that went, by name
  int m_leftAlone = 0;
};

}  // namespace partscope::app
