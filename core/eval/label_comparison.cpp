#include "eval/label_comparison.h"

#include <algorithm>

#include "eval/labeling_accuracy.h"
#include "eval/segmentation_metrics.h"
#include "util/errors.h"

namespace partscope {

namespace {

void checkFits(const Labeling& l, const Mesh& mesh, const char* which) {
  try {
    validateLabeling(l, mesh);
  } catch (const InvalidInput& e) {
    throw InvalidInput(std::string("compareLabelings: the ") + which + " does not fit the mesh: " + e.what());
  }
}

bool everyUsedNameInReference(const LabelComparisonResult& r, const Labeling& labels, const Labeling& reference) {
  for (int i = 0; i < labels.numLabels(); ++i)
    if (r.overlap.row(i).sum() > 0.0 && reference.findLabel(labels.names[static_cast<std::size_t>(i)]) < 0)
      return false;
  return true;
}

}  // namespace

LabelComparisonResult compareLabelings(const Mesh& mesh, const Labeling& labels, const Labeling& reference,
                                       const LabelComparisonOptions& options) {
  checkFits(labels, mesh, "labeling");
  checkFits(reference, mesh, "reference labeling");
  const int nl = labels.numLabels(), nr = reference.numLabels();
  const Eigen::VectorXd& area = mesh.faceAreas();
  LabelComparisonResult r;
  // The last row / column collect unlabelled faces (id -1).
  r.overlap = Eigen::MatrixXd::Zero(nl + 1, nr + 1);
  auto row = [&](int l) { return l < 0 ? nl : l; };
  auto col = [&](int l) { return l < 0 ? nr : l; };
  for (std::size_t f = 0; f < labels.faceLabels.size(); ++f)
    r.overlap(row(labels.faceLabels[f]), col(reference.faceLabels[f])) += area[static_cast<Eigen::Index>(f)];

  r.matchingUsed = options.matching;
  if (r.matchingUsed == LabelMatching::Auto)
    r.matchingUsed = everyUsedNameInReference(r, labels, reference) ? LabelMatching::ByName : LabelMatching::Best;
  r.labelToReference.assign(static_cast<std::size_t>(nl), -1);
  if (r.matchingUsed == LabelMatching::ByName) {
    for (int i = 0; i < nl; ++i)
      r.labelToReference[static_cast<std::size_t>(i)] = reference.findLabel(labels.names[static_cast<std::size_t>(i)]);
  } else {
    // Maximising the matched overlap maximises eq. 4.12 for this shape (the denominator is fixed).
    const AssignmentResult a = hungarianMaximize(r.overlap.topLeftCorner(nl, nr));
    // A pair without common area adds nothing; leaving it unmatched keeps the report honest.
    for (int i = 0; i < nl; ++i) {
      const int j = a.rowToColumn[static_cast<std::size_t>(i)];
      if (j >= 0 && r.overlap(i, j) > 0.0) r.labelToReference[static_cast<std::size_t>(i)] = j;
    }
  }

  r.differs.assign(labels.faceLabels.size(), 0);
  double agreeing = 0.0;
  for (std::size_t f = 0; f < labels.faceLabels.size(); ++f) {
    const int truth = reference.faceLabels[f];
    if (truth < 0) continue;
    const int found = labels.faceLabels[f];
    const int mapped = found < 0 ? -1 : r.labelToReference[static_cast<std::size_t>(found)];
    const double a = area[static_cast<Eigen::Index>(f)];
    r.comparedArea += a;
    if (mapped == truth) {
      agreeing += a;
    } else {
      r.differs[f] = 1;
      ++r.differingFaces;
    }
  }
  r.agreement = r.comparedArea > 0.0 ? agreeing / r.comparedArea : 0.0;

  r.parts.resize(static_cast<std::size_t>(nr));
  for (int j = 0; j < nr; ++j) {
    ReferencePartAgreement& p = r.parts[static_cast<std::size_t>(j)];
    p.name = reference.names[static_cast<std::size_t>(j)];
    p.area = r.overlap.col(j).sum();
    // Union: the reference part plus what its matched labels cover outside it (the reference's
    // unlabelled faces included: the labels claim them too).
    double unionArea = p.area;
    for (int i = 0; i < nl; ++i)
      if (r.labelToReference[static_cast<std::size_t>(i)] == j) {
        p.agreeing += r.overlap(i, j);
        unionArea += r.overlap.row(i).sum() - r.overlap(i, j);
      }
    p.iou = unionArea > 0.0 ? p.agreeing / unionArea : 0.0;
  }
  if (nr > 0) r.meanIou = meanPartIou(area, labels.faceLabels, reference.faceLabels, nr, r.labelToReference);

  for (int i = 0; i <= nl; ++i)
    for (int j = 0; j < nr; ++j) {
      const int label = i == nl ? -1 : i;
      const bool agrees = label >= 0 && r.labelToReference[static_cast<std::size_t>(label)] == j;
      if (!agrees && r.overlap(i, j) > 0.0) r.confusions.push_back({label, j, r.overlap(i, j)});
    }
  std::stable_sort(r.confusions.begin(), r.confusions.end(),
                   [](const LabelConfusion& a, const LabelConfusion& b) { return a.area > b.area; });
  return r;
}

}  // namespace partscope
