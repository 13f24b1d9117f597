#include "label_document.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>
#include <QUndoCommand>
#include <algorithm>
#include <filesystem>
#include <unordered_map>

#include "mesh/boundary_smoothing.h"
#include "mesh/mesh_io.h"
#include "mesh/shape_set.h"
#include "mesh/vertex_labels.h"
#include "util/errors.h"

namespace partscope::app {
namespace fs = std::filesystem;

namespace {
fs::path toPath(const QString& s) { return fs::path(s.toStdU16String()); }  // non-ASCII safe
constexpr int kPaintCommandId = 1;
}  // namespace

// Changed faces with their old and new labels. Consecutive paints of one stroke merge: a face
// painted twice keeps its first old label and its last new label, so undo restores exactly.
class PaintCommand : public QUndoCommand {
 public:
  PaintCommand(LabelDocument* doc, std::vector<int> faces, std::vector<int> oldLabels, std::vector<int> newLabels,
               int stroke, const QString& text)
      : QUndoCommand(text),
        m_doc(doc),
        m_faces(std::move(faces)),
        m_old(std::move(oldLabels)),
        m_new(std::move(newLabels)),
        m_stroke(stroke) {}
  int id() const override { return kPaintCommandId; }
  void redo() override { m_doc->applyFaces(m_faces, m_new); }
  void undo() override { m_doc->applyFaces(m_faces, m_old); }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = static_cast<const PaintCommand*>(other);
    if (m_stroke <= 0 || o->m_stroke != m_stroke) return false;
    if (m_index.empty())
      for (std::size_t i = 0; i < m_faces.size(); ++i) m_index.emplace(m_faces[i], i);
    for (std::size_t i = 0; i < o->m_faces.size(); ++i) {
      auto [it, inserted] = m_index.emplace(o->m_faces[i], m_faces.size());
      if (inserted) {
        m_faces.push_back(o->m_faces[i]);
        m_old.push_back(o->m_old[i]);
        m_new.push_back(o->m_new[i]);
      } else {
        m_new[it->second] = o->m_new[i];
      }
    }
    return true;
  }
  std::size_t size() const { return m_faces.size(); }

 private:
  LabelDocument* m_doc;
  std::vector<int> m_faces, m_old, m_new;
  int m_stroke;
  std::unordered_map<int, std::size_t> m_index;
};

// Whole-labeling replacement (palette edits that renumber ids, loads, recoveries).
class ReplaceCommand : public QUndoCommand {
 public:
  ReplaceCommand(LabelDocument* doc, Labeling before, Labeling after, const QString& text)
      : QUndoCommand(text), m_doc(doc), m_before(std::move(before)), m_after(std::move(after)) {}
  void redo() override { m_doc->applyLabeling(m_after); }
  void undo() override { m_doc->applyLabeling(m_before); }

 private:
  LabelDocument* m_doc;
  Labeling m_before, m_after;
};

LabelDocument::LabelDocument(QObject* parent) : QObject(parent) {
  connect(&m_undo, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
  connect(&m_undo, &QUndoStack::indexChanged, this, [this] { m_autosaveCurrent = false; });
}

LabelDocument::~LabelDocument() {
  // Commands reference this document; clear them before members go away. Silently: clearing the
  // stack changes its clean state, and whoever listens (the main window's title) may itself be half
  // destroyed by now (a child document dies in ~QWidget, after ~MainWindow; UBSan's vptr check).
  blockSignals(true);
  m_undo.blockSignals(true);
  m_undo.clear();
}

void LabelDocument::reset(std::shared_ptr<const Mesh> mesh, Labeling labels, const QString& meshPath,
                          const QString& labelPath) {
  if (!mesh) throw InvalidInput("LabelDocument::reset: no mesh");
  validateLabeling(labels, *mesh);
  m_undo.clear();
  m_mesh = std::move(mesh);
  m_labels = std::move(labels);
  m_meshPath = meshPath;
  m_labelPath = labelPath;
  m_states.assign(static_cast<std::size_t>(m_labels.numLabels()), 0);
  m_goneStates.clear();
  m_leftAlone = 0;
  m_strokeId = 0;
  m_autosaveCurrent = true;
  m_undo.setClean();
  emit meshReset();
  emit modifiedChanged(false);
}

LabelDocument::LoadedMesh LabelDocument::loadMesh(const QString& meshPath) {
  const fs::path path = toPath(meshPath);
  MeshFile file = readMeshFile(path);
  if (file.mesh.numFaces() == 0)
    throw IoError(path.string(), "has no faces (" + std::to_string(file.mesh.numVertices()) +
                                     " vertices; a point cloud?): PartScope labels the faces of a mesh");
  LoadedMesh out;
  out.mesh = std::make_shared<const Mesh>(std::move(file.mesh));
  if (const auto lp = findLabelFile(path)) {
    out.labels = readLabels(*lp, *out.mesh);
    out.labelPath = QString::fromStdU16String(lp->u16string());
  } else if (!file.polygonLabels.empty()) {
    out.labels = labelingFromPolygons(*out.mesh, file.polygonLabels, file.labelNames, path.string());
  } else {
    out.labels = Labeling::unlabelled(out.mesh->numFaces());
  }
  return out;
}

void LabelDocument::openMesh(const QString& meshPath) {
  LoadedMesh loaded = loadMesh(meshPath);
  reset(std::move(loaded.mesh), std::move(loaded.labels), meshPath, loaded.labelPath);
}

void LabelDocument::applyFaces(const std::vector<int>& faces, const std::vector<int>& labels) {
  for (std::size_t i = 0; i < faces.size(); ++i) m_labels.faceLabels[static_cast<std::size_t>(faces[i])] = labels[i];
  emit facesChanged(faces);
}

void LabelDocument::applyLabeling(const Labeling& labels) {
  bool statesMoved = false;
  if (labels.numLabels() != m_labels.numLabels()) {
    // Ids shifted or labels came or went: a label takes the states of the old labels of its name, or
    // of a label of its name that went earlier (a deleted label brought back by undo).
    std::vector<unsigned char> states(static_cast<std::size_t>(labels.numLabels()), 0);
    for (std::size_t i = 0; i < states.size(); ++i) {
      bool found = false;
      for (std::size_t j = 0; j < m_states.size() && j < m_labels.names.size(); ++j)
        if (m_labels.names[j] == labels.names[i]) {
          states[i] |= m_states[j];
          found = true;
        }
      if (const auto it = m_goneStates.find(labels.names[i]); !found && it != m_goneStates.end())
        states[i] = it->second;
    }
    for (std::size_t j = 0; j < m_states.size() && j < m_labels.names.size(); ++j)
      if (std::find(labels.names.begin(), labels.names.end(), m_labels.names[j]) == labels.names.end())
        m_goneStates[m_labels.names[j]] = m_states[j];
    statesMoved = states != m_states;
    m_states = std::move(states);
  }
  m_labels = labels;
  emit labelingChanged();
  if (statesMoved) emit labelStatesChanged();
}

void LabelDocument::setLabelState(int label, unsigned char bit, bool on) {
  if (label < 0 || label >= m_labels.numLabels()) return;
  m_states.resize(static_cast<std::size_t>(m_labels.numLabels()), 0);
  unsigned char& s = m_states[static_cast<std::size_t>(label)];
  const unsigned char next = on ? (s | bit) : (s & ~bit);
  if (next == s) return;
  s = next;
  emit labelStatesChanged();
}

void LabelDocument::showAllLabels() {
  bool changed = false;
  for (unsigned char& s : m_states) {
    changed |= (s & kHidden) != 0;
    s &= ~kHidden;
  }
  if (changed) emit labelStatesChanged();
}

void LabelDocument::showOnlyLabel(int label) {
  if (label < 0 || label >= m_labels.numLabels()) return;
  m_states.resize(static_cast<std::size_t>(m_labels.numLabels()), 0);
  bool changed = false;
  for (std::size_t i = 0; i < m_states.size(); ++i) {
    const unsigned char next = static_cast<int>(i) == label ? (m_states[i] & ~kHidden) : (m_states[i] | kHidden);
    changed |= next != m_states[i];
    m_states[i] = next;
  }
  if (changed) emit labelStatesChanged();
}

std::vector<char> LabelDocument::hiddenLabels() const {
  std::vector<char> out(static_cast<std::size_t>(m_labels.numLabels()), 0);
  for (std::size_t i = 0; i < out.size() && i < m_states.size(); ++i) out[i] = (m_states[i] & kHidden) ? 1 : 0;
  return out;
}

int LabelDocument::paintFaces(const std::vector<int>& faces, int label, const QString& text) {
  return paintFaces(faces, label, {}, -2, text);
}

int LabelDocument::paintFaces(const std::vector<int>& faces, int label, const std::vector<int>& mirrorFaces,
                              int mirrorLabel, const QString& text) {
  if (!m_mesh) return 0;
  const auto check = [&](int l) {
    if (l < kUnlabelled || l >= m_labels.numLabels())
      throw InvalidInput("paintFaces: label " + std::to_string(l) + " does not exist");
    if (isLabelHidden(l))
      throw InvalidInput("label " + m_labels.names[static_cast<std::size_t>(l)] +
                         " is hidden: show it to paint with it");
  };
  check(label);
  if (mirrorLabel != -2) check(mirrorLabel);
  std::vector<int> changed, oldLabels, newLabels;
  std::unordered_map<int, std::size_t> seen;  // a face listed twice is changed once, by its first listing
  m_leftAlone = 0;
  const auto visit = [&](const std::vector<int>& list, int l) {
    for (int f : list) {
      if (f < 0 || f >= m_mesh->numFaces())
        throw InvalidInput("paintFaces: face " + std::to_string(f) + " out of range");
      if (!seen.emplace(f, changed.size()).second) continue;
      const int old = m_labels.faceLabels[static_cast<std::size_t>(f)];
      if (old == l) continue;
      if (labelState(old) != 0) {
        ++m_leftAlone;
        continue;
      }
      changed.push_back(f);
      oldLabels.push_back(old);
      newLabels.push_back(l);
    }
  };
  visit(faces, label);
  if (mirrorLabel != -2) visit(mirrorFaces, mirrorLabel);
  if (changed.empty()) return 0;
  const int n = static_cast<int>(changed.size());
  m_undo.push(new PaintCommand(this, std::move(changed), std::move(oldLabels), std::move(newLabels), m_strokeId, text));
  return n;
}

MirrorLabelReport LabelDocument::mirrorLabels(const MirrorPlane& plane) {
  if (!m_mesh) return {};
  MirrorLabelReport report;
  Labeling mirrored = partscope::mirrorLabels(*m_mesh, m_labels, MirrorLabelOptions{plane}, &report);
  // No face takes a hidden label (it would vanish as it is labelled); labels added for the other side are not
  // hidden.
  for (std::size_t f = 0; f < mirrored.faceLabels.size(); ++f) {
    const int l = mirrored.faceLabels[f];
    if (l != m_labels.faceLabels[f] && l < m_labels.numLabels() && isLabelHidden(l))
      mirrored.faceLabels[f] = m_labels.faceLabels[f];
  }
  const bool added = mirrored.numLabels() > m_labels.numLabels();
  if (added) m_undo.beginMacro(tr("Mirror labels"));
  for (int l = m_labels.numLabels(); l < mirrored.numLabels(); ++l)
    addLabel(QString::fromStdString(mirrored.names[static_cast<std::size_t>(l)]),
             mirrored.colours[static_cast<std::size_t>(l)]);
  report.changedFaces = pushLabelChanges(mirrored.faceLabels, tr("Mirror labels"));
  if (added) m_undo.endMacro();
  return report;
}

LabelGrowthOptions LabelDocument::growthOptions(int rings) const {
  LabelGrowthOptions o;
  o.rings = rings;
  o.keepLabels = labelsWithState(kLocked | kHidden);
  o.noSourceLabels = labelsWithState(kHidden);
  return o;
}

std::vector<int> LabelDocument::labelsWithState(unsigned char bits) const {
  std::vector<int> out;
  for (int l = 0; l < m_labels.numLabels(); ++l)
    if (labelState(l) & bits) out.push_back(l);
  return out;
}

int LabelDocument::growLabel(int label, int rings) {
  if (!m_mesh) return 0;
  if (label < 0 || label >= m_labels.numLabels())
    throw InvalidInput("growLabel: label " + std::to_string(label) + " does not exist");
  if (isLabelHidden(label))
    throw InvalidInput("label " + m_labels.names[static_cast<std::size_t>(label)] + " is hidden: show it to grow it");
  const LabelGrowthResult r = partscope::growLabel(*m_mesh, m_labels.faceLabels, label, growthOptions(rings));
  return pushLabelChanges(r.labels, tr("Grow label"));
}

int LabelDocument::shrinkLabel(int label, int rings) {
  if (!m_mesh) return 0;
  if (label < 0 || label >= m_labels.numLabels())
    throw InvalidInput("shrinkLabel: label " + std::to_string(label) + " does not exist");
  const LabelGrowthResult r = partscope::shrinkLabel(*m_mesh, m_labels.faceLabels, label, growthOptions(rings));
  return pushLabelChanges(r.labels, tr("Shrink label"));
}

int LabelDocument::fillUnlabelled() {
  if (!m_mesh) return 0;
  const LabelGrowthResult r = partscope::fillUnlabelled(*m_mesh, m_labels.faceLabels, growthOptions(-1));
  return pushLabelChanges(r.labels, tr("Label the unlabelled faces"));
}

int LabelDocument::smoothBoundary(int labelA, int labelB, int bandRings) {
  if (!m_mesh) return 0;
  const int n = m_labels.numLabels();
  if (labelA < 0 || labelA >= n || labelB < 0 || labelB >= n)
    throw InvalidInput("smoothBoundary: label " + std::to_string(labelA < 0 || labelA >= n ? labelA : labelB) +
                       " does not exist");
  BoundarySmoothingOptions options;
  options.bandRings = bandRings;
  const BoundarySmoothingResult r = smoothLabelBoundary(*m_mesh, m_labels.faceLabels, labelA, labelB, options);
  return pushLabelChanges(r.labels, QStringLiteral("Smooth boundary"));
}

int LabelDocument::smoothAllBoundaries(int* boundaries, int bandRings) {
  if (boundaries) *boundaries = 0;
  if (!m_mesh) return 0;
  BoundarySmoothingOptions options;
  options.bandRings = bandRings;
  const AllBoundariesSmoothingResult r = smoothAllLabelBoundaries(*m_mesh, m_labels.faceLabels, options);
  if (boundaries) *boundaries = r.boundaries;
  return pushLabelChanges(r.labels, tr("Smooth every boundary"));
}

int LabelDocument::pushLabelChanges(const std::vector<int>& labels, const QString& text) {
  std::vector<int> changed, oldLabels, newLabels;
  m_leftAlone = 0;
  for (int f = 0; f < m_mesh->numFaces(); ++f) {
    const int old = m_labels.faceLabels[static_cast<std::size_t>(f)];
    if (labels[static_cast<std::size_t>(f)] == old) continue;
    if (labelState(old) != 0) {
      ++m_leftAlone;
      continue;
    }
    changed.push_back(f);
    oldLabels.push_back(old);
    newLabels.push_back(labels[static_cast<std::size_t>(f)]);
  }
  if (changed.empty()) return 0;
  const int count = static_cast<int>(changed.size());
  // stroke 0: never merges with a neighbouring paint command.
  m_undo.push(new PaintCommand(this, std::move(changed), std::move(oldLabels), std::move(newLabels), 0, text));
  return count;
}

SmallPieceResult LabelDocument::previewSmallPieces(double maxAreaFraction, bool fillHoles) const {
  if (!m_mesh) return {};
  SmallPieceOptions o;
  o.maxAreaFraction = maxAreaFraction;
  o.fillHoles = fillHoles;
  o.keepLabels = labelsWithState(kLocked | kHidden);
  o.noTargetLabels = labelsWithState(kHidden);
  return partscope::removeSmallPieces(*m_mesh, m_labels.faceLabels, o);
}

SmallPieceResult LabelDocument::removeSmallPieces(double maxAreaFraction, bool fillHoles) {
  SmallPieceResult r = previewSmallPieces(maxAreaFraction, fillHoles);
  if (m_mesh) pushLabelChanges(r.labels, tr("Remove small pieces"));  // the core kept locked labels
  return r;
}

std::vector<LabelPiece> LabelDocument::smallPieces(double maxAreaFraction) const {
  if (!m_mesh) return {};
  return findSmallPieces(*m_mesh, m_labels.faceLabels, maxAreaFraction, labelsWithState(kHidden));
}

void LabelDocument::beginStroke() { m_strokeId = m_nextStroke++; }
void LabelDocument::endStroke() { m_strokeId = 0; }

void LabelDocument::replaceLabeling(Labeling labels, const QString& text) {
  if (!m_mesh) return;
  validateLabeling(labels, *m_mesh);
  m_undo.push(new ReplaceCommand(this, m_labels, std::move(labels), text));
}

VocabularyMergeResult LabelDocument::applyVocabulary(const LabelVocabulary& vocabulary) {
  if (!m_mesh) return {};
  VocabularyMergeResult r = mergeVocabulary(m_labels, vocabulary);
  if (r.added > 0 || r.recoloured > 0) replaceLabeling(r.labels, tr("Load label vocabulary"));
  return r;
}

int LabelDocument::addLabel(const QString& name, const Rgb& colour) {
  Labeling next = m_labels;
  next.names.push_back(name.toStdString());
  next.colours.push_back(colour);
  replaceLabeling(std::move(next), tr("Add label %1").arg(name));
  return m_labels.numLabels() - 1;
}

int LabelDocument::addLabel(const QString& name) { return addLabel(name, defaultLabelColour(m_labels.numLabels())); }

void LabelDocument::renameLabel(int label, const QString& name) {
  if (label < 0 || label >= m_labels.numLabels()) throw InvalidInput("renameLabel: no such label");
  Labeling next = m_labels;
  next.names[static_cast<std::size_t>(label)] = name.toStdString();
  replaceLabeling(std::move(next), tr("Rename label to %1").arg(name));
}

void LabelDocument::recolourLabel(int label, const Rgb& colour) {
  if (label < 0 || label >= m_labels.numLabels()) throw InvalidInput("recolourLabel: no such label");
  Labeling next = m_labels;
  next.colours[static_cast<std::size_t>(label)] = colour;
  replaceLabeling(std::move(next), tr("Recolour label"));
}

namespace {
// Removes label id `gone` (its faces become `into`, which is given in pre-removal ids).
Labeling removeLabel(const Labeling& in, int gone, int into) {
  Labeling out = in;
  out.names.erase(out.names.begin() + gone);
  out.colours.erase(out.colours.begin() + gone);
  for (int& l : out.faceLabels) {
    if (l == gone) l = into;
    if (l > gone) --l;
  }
  return out;
}
}  // namespace

void LabelDocument::mergeLabels(int from, int into) {
  if (from < 0 || from >= m_labels.numLabels() || into < 0 || into >= m_labels.numLabels() || from == into)
    throw InvalidInput("mergeLabels: invalid labels");
  replaceLabeling(removeLabel(m_labels, from, into), tr("Merge labels"));
}

LabelSplit LabelDocument::splitLabel(int label, double minAreaFraction) {
  if (!m_mesh) throw InvalidInput("splitLabel: no mesh");
  LabelSplit s = splitLabelIntoPieces(*m_mesh, m_labels, label, minAreaFraction);
  if (!s.newLabels.empty()) replaceLabeling(s.labels, tr("Split label"));
  return s;
}

void LabelDocument::deleteLabel(int label) {
  if (label < 0 || label >= m_labels.numLabels()) throw InvalidInput("deleteLabel: no such label");
  replaceLabeling(removeLabel(m_labels, label, kUnlabelled), tr("Delete label"));
}

void LabelDocument::saveLabels(const QString& path) {
  if (!m_mesh) throw InvalidInput("saveLabels: no mesh");
  writeLabels(toPath(path), *m_mesh, m_labels);
  m_labelPath = path;
  m_undo.setClean();
  m_autosaveCurrent = true;
  discardRecovery();
}

void LabelDocument::loadLabels(const QString& path) {
  if (!m_mesh) throw InvalidInput("loadLabels: no mesh");
  Labeling labels = readLabels(toPath(path), *m_mesh);
  replaceLabeling(std::move(labels), tr("Load labels"));
  m_labelPath = path;
}

void LabelDocument::loadVertexLabels(const QString& path) {
  if (!m_mesh) throw InvalidInput("loadVertexLabels: no mesh");
  replaceLabeling(readVertexLabels(toPath(path), *m_mesh), tr("Load vertex labels"));
}

void LabelDocument::exportVertexLabels(const QString& path) const {
  if (!m_mesh) throw InvalidInput("exportVertexLabels: no mesh");
  writeVertexLabels(toPath(path), *m_mesh, m_labels);
}

PointTransferReport LabelDocument::loadPointLabels(const QString& path, const QString& labelsPath) {
  if (!m_mesh) throw InvalidInput("loadPointLabels: no mesh");
  PointTransferReport report;
  replaceLabeling(
      readPointLabels(toPath(path), labelsPath.isEmpty() ? fs::path() : toPath(labelsPath), *m_mesh, {}, &report),
      tr("Load point labels"));
  return report;
}

LabelTransferReport LabelDocument::loadLabelsFromMesh(const QString& meshPath) {
  if (!m_mesh) throw InvalidInput("loadLabelsFromMesh: no mesh");
  const LoadedMesh source = loadMesh(meshPath);
  if (std::none_of(source.labels.faceLabels.begin(), source.labels.faceLabels.end(),
                   [](int l) { return l != kUnlabelled; }))
    throw InvalidInput(toPath(meshPath).string() + " has no labels (no label file beside it, none in the file)");
  LabelTransferOptions options;
  options.alignment = TransferAlignment::Automatic;
  LabelTransferReport report;
  try {
    Labeling labels = transferLabels(*source.mesh, source.labels, *m_mesh, options, &report);
    replaceLabeling(std::move(labels), tr("Labels from %1").arg(QFileInfo(meshPath).fileName()));
  } catch (const InvalidInput& e) {
    throw InvalidInput(toPath(meshPath).string() + ": " + e.what());
  }
  return report;
}

LabelConsensusResult LabelDocument::loadConsensus(const QStringList& files, bool includeOpen,
                                                  const LabelConsensusOptions& options) {
  if (!m_mesh) throw InvalidInput("loadConsensus: no mesh");
  std::vector<Labeling> labelings;
  if (includeOpen) labelings.push_back(m_labels);
  for (const QString& f : files) labelings.push_back(readLabels(toPath(f), *m_mesh));
  if (labelings.size() < 2)
    throw InvalidInput("a consensus needs two or more labelings (the open labels count when included)");
  ConsensusInput in{m_mesh.get(), {}};
  for (const Labeling& l : labelings) in.labelings.push_back(&l);
  LabelConsensusResult r = computeLabelConsensus({in}, options);
  replaceLabeling(r.shapes.front().labels,
                  tr("Consensus of %n labelings", nullptr, static_cast<int>(labelings.size())));
  return r;
}

std::vector<fs::path> LabelDocument::exportLabelledPoints(const QString& path, int count) const {
  if (!m_mesh) throw InvalidInput("exportLabelledPoints: no mesh");
  PointSampleOptions o;
  o.count = count;
  return writeLabelledPoints(toPath(path), samplePoints(*m_mesh, m_labels, o));
}

std::vector<fs::path> LabelDocument::exportMesh(const QString& outDir, const ExportOptions& options) {
  if (!m_mesh) throw InvalidInput("exportMesh: no mesh");
  ExportOptions o = options;
  if (!m_meshPath.isEmpty()) o.protectedFiles.push_back(toPath(m_meshPath));
  if (!m_labelPath.isEmpty()) o.protectedFiles.push_back(toPath(m_labelPath));
  return exportSegmentedMesh(*m_mesh, m_labels, toPath(outDir), o);
}

QString LabelDocument::autosavePath() const {
  if (m_meshPath.isEmpty()) return {};
  const QFileInfo mesh(m_meshPath);
  if (QFileInfo(mesh.absolutePath()).isWritable()) return m_meshPath + QStringLiteral(".autosave.json");
  // Read-only dataset folder: keep the side file in the user's data folder, named by path hash.
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + "/autosave";
  QDir().mkpath(dir);
  const QByteArray hash = QCryptographicHash::hash(mesh.absoluteFilePath().toUtf8(), QCryptographicHash::Sha1).toHex();
  return dir + "/" + mesh.fileName() + "-" + QString::fromLatin1(hash.left(12)) + ".autosave.json";
}

bool LabelDocument::autosave() {
  if (!m_mesh || autosavePath().isEmpty() || m_autosaveCurrent || m_undo.isClean()) return false;
  writeLabels(toPath(autosavePath()), *m_mesh, m_labels);
  m_autosaveCurrent = true;
  return true;
}

bool LabelDocument::hasRecovery() const {
  const QFileInfo a(autosavePath());
  if (autosavePath().isEmpty() || !a.exists()) return false;
  const QFileInfo l(m_labelPath);
  return m_labelPath.isEmpty() || !l.exists() || a.lastModified() >= l.lastModified();
}

void LabelDocument::recover() {
  if (!m_mesh || !hasRecovery()) return;
  Labeling labels = readLabels(toPath(autosavePath()), *m_mesh);
  replaceLabeling(std::move(labels), tr("Recover autosave"));
}

void LabelDocument::discardRecovery() {
  if (!autosavePath().isEmpty()) QFile::remove(autosavePath());
}

double LabelDocument::faceArea(int face) const {
  return m_mesh && face >= 0 && face < m_mesh->numFaces() ? m_mesh->faceAreas()(face) : 0.0;
}

}  // namespace partscope::app
