#include "main_window.h"

#include <QAction>
#include <QCheckBox>
#include <algorithm>
#include <array>
#include <cmath>
#include <QDialog>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QPushButton>
#include <QLabel>
#include <QVBoxLayout>

#include <limits>
#include <utility>
#include "dataset_model.h"
#include "job_runner.h"
#include "label_document.h"
#include "main_window_internal.h"
#include "eval/label_comparison.h"
#include "eval/segmentation_metrics.h"
#include "geometry/shape_diameter.h"
#include "methods/coseg/coseg_output.h"
#include "methods/coseg/shape_segments.h"
#include "methods/partial/bilateral.h"
#include "methods/supervised/correspond.h"
#include "methods/supervised/supervised.h"
#include "label_palette.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "set_overview.h"
#include "coseg_sweep_dialog.h"
#include "mesh_view.h"
#include "tool_controller.h"
#include "util/errors.h"

namespace partscope::app {

// MainWindow: inspecting one shape and comparing two (shape diameter, bilateral maps, partial
// matching, comparing label files, part correspondence). The rest: main_window.cpp.

using detail::userCacheFolder;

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

namespace {
// What the segment jobs give the tool: the segments, and per segment the segments like it (Ctrl+click).
struct SegmentsAndLikes {
  ShapeSegments segments;
  std::vector<std::vector<int>> similar;
};
SegmentsAndLikes withLikes(const Mesh& mesh, ShapeSegments segments, const RunControl& c) {
  std::vector<std::vector<int>> similar = similarSegments(mesh, segments, {}, c);
  return {std::move(segments), std::move(similar)};
}
}  // namespace

void MainWindow::startSegments() {
  if (!m_doc->hasMesh()) return;
  std::shared_ptr<const Mesh> mesh = m_doc->mesh();
  ShapeSegmentOptions options;
  options.minSegmentArea = m_segmentAreaBox->value() / 100.0;
  const ShapeSegments previous = m_segmentsMesh == mesh ? m_segments : ShapeSegments{};
  m_statusText->setText(tr("Segments: finding the segments of this mesh..."));
  m_jobs->start(
      QStringLiteral("segments"),
      [mesh, options, previous](const RunControl& c) {
        if (previous.descriptors.rows() == mesh->numFaces())  // only the steps after the descriptors
          return std::any(withLikes(*mesh, resegmentShape(*mesh, previous, options), c));
        return std::any(withLikes(*mesh, segmentShape(*mesh, options, c.sub(0.0, 0.95)), c.sub(0.95, 1.0)));
      },
      [this, mesh](std::any result) {
        if (m_doc->mesh() != mesh) return;  // another mesh was opened meanwhile
        SegmentsAndLikes r = std::any_cast<SegmentsAndLikes>(std::move(result));
        m_segments = std::move(r.segments);
        m_segmentsMesh = mesh;
        // The tool holds the segments; the descriptors stay here.
        m_tools->setSegments(std::exchange(m_segments.segments, {}), std::move(r.similar));
        m_statusText->setText(tr("Segments: %1 segments; a click labels a whole segment, a drag every segment it "
                                 "passes, Ctrl+click a segment and the unlabelled ones like it, Shift+click splits "
                                 "one")
                                  .arg(m_tools->segmentCount()));
      });
}

void MainWindow::startSegmentSplit(int segment) {
  if (!m_doc->hasMesh() || m_segmentsMesh != m_doc->mesh() || !m_tools->hasSegments()) return;
  // One split at a time: a second would start from the segments before the first and undo it.
  if (m_jobs->isRunning(QStringLiteral("split segment")) || m_jobs->isRunning(QStringLiteral("segments"))) {
    m_statusText->setText(tr("Segments: still computing the segments; Shift+click again when they are done"));
    return;
  }
  std::shared_ptr<const Mesh> mesh = m_doc->mesh();
  auto current = std::make_shared<ShapeSegments>();  // the tool's segments with the descriptors they came from
  current->segments = m_tools->segmentOfFace();
  current->count = m_tools->segmentCount();
  current->descriptors = m_segments.descriptors;
  m_statusText->setText(tr("Segments: splitting segment %1...").arg(segment + 1));
  m_jobs->start(
      QStringLiteral("split segment"),
      [mesh, current, segment](const RunControl& c) {
        return std::any(withLikes(*mesh, splitSegment(*mesh, *current, segment, {}, c.sub(0.0, 0.9)), c.sub(0.9, 1.0)));
      },
      [this, mesh, current, segment](std::any result) {
        // Another mesh, or other segments (another smallest segment) meanwhile: the split is of segments gone.
        if (m_doc->mesh() != mesh || m_tools->segmentOfFace() != current->segments) return;
        SegmentsAndLikes split = std::any_cast<SegmentsAndLikes>(std::move(result));
        const int pieces = split.segments.count - current->count + 1;
        m_tools->setSegments(std::move(split.segments.segments), std::move(split.similar));
        m_statusText->setText(pieces > 1 ? tr("Segments: segment %1 split into %2 pieces (%3 segments)")
                                               .arg(segment + 1)
                                               .arg(pieces)
                                               .arg(m_tools->segmentCount())
                                         : tr("Segments: segment %1 does not split further").arg(segment + 1));
      });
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
  SegmentationMetrics seg;
  try {
    reference = readLabels(std::filesystem::path(path.toStdU16String()), *mesh);  // IoError names the file
    r = compareLabelings(*mesh, labels, reference);
    seg = compareSegmentations(*mesh, labels.faceLabels, reference.faceLabels);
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
  if (!parts.isEmpty())
    summary += tr("\nIoU per part: %1; mean IoU %2.").arg(parts.join(", ")).arg(r.meanIou, 0, 'f', 2);
  auto measure = [](double x) { return std::isnan(x) ? tr("undefined") : QString::number(x, 'f', 3); };
  summary += tr("\nSegmentation benchmark (Chen et al. 2009; 0 = the same partition, lower is better): cut "
                "discrepancy %1, Hamming distance %2, Rand index error %3, consistency error %4 global, %5 local.")
                 .arg(measure(seg.cutDiscrepancy), measure(seg.hammingDistance), measure(seg.randIndexError),
                      measure(seg.globalConsistencyError), measure(seg.localConsistencyError));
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

}  // namespace partscope::app
