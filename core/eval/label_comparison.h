#pragma once
// Comparing two labelings of one mesh: which faces agree, how much of the area, and which parts
// are confused with which. The agreement is the labeling accuracy of thesis eq. 4.12 for one shape,
//   agreement = sum_i a_i delta(m(l_i) = r_i) / sum_{i : r_i labelled} a_i,
// with `reference` as the truth r (its unlabelled faces are left out; an unlabelled face of
// `labels` counts as disagreeing) after matching each label of `labels` to at most one label of
// `reference` (m). Used by `partscope-cli compare` and the app's Tools > Compare with labels.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "mesh/labels.h"
#include "mesh/mesh.h"

namespace partscope {

enum class LabelMatching {
  Auto,    // ByName when every label of `labels` that covers a face has its name in `reference`, else Best
  ByName,  // a label matches the reference label of the same name; a name the reference lacks matches nothing
  Best,    // the one-to-one matching that maximises the agreeing area (Hungarian method), for labelings
           // whose ids and names are arbitrary, such as a co-segmentation's clusters
};

struct LabelComparisonOptions {
  LabelMatching matching = LabelMatching::Auto;  // how labels of `labels` are matched to the reference's
};

struct ReferencePartAgreement {
  std::string name;       // the reference label
  double area = 0.0;      // area the reference gives it
  double agreeing = 0.0;  // of which `labels` has the matched label
  double iou = 0.0;       // agreeing / (area + area of the matched label elsewhere), in [0, 1]; 0 when unmatched
};

struct LabelConfusion {
  int label = -1;           // label of `labels` (-1 = unlabelled)
  int referenceLabel = -1;  // label of `reference` (always >= 0)
  double area = 0.0;        // area of the faces with this pair
};

struct LabelComparisonResult {
  LabelMatching matchingUsed = LabelMatching::ByName;  // ByName or Best (Auto resolved)
  std::vector<int> labelToReference;                   // per label of `labels`: the matched reference label, or -1
  // Area of the faces with label i in `labels` and j in `reference`; the last row and the last
  // column are the unlabelled faces. Size (labels.numLabels() + 1) x (reference.numLabels() + 1).
  Eigen::MatrixXd overlap;
  double agreement = 0.0;     // eq. 4.12, in [0, 1]; 0 when the reference labels no area
  double comparedArea = 0.0;  // area the reference labels
  std::vector<char> differs;  // per face: 1 where the two disagree (0 on faces the reference leaves unlabelled)
  int differingFaces = 0;     // faces with differs = 1
  std::vector<ReferencePartAgreement> parts;  // per reference label
  // The mean of the parts' IoU, a part that neither labeling has counting 1 (meanPartIou, as the ShapeNet part
  // benchmark averages per shape); 0 when the reference has no label.
  double meanIou = 0.0;
  std::vector<LabelConfusion> confusions;     // disagreeing pairs with area > 0, largest area first
};

// Pre: both labelings fit the mesh (one entry per face, ids in [-1, numLabels)).
// Throws InvalidInput (naming which labeling does not fit). Threading: pure.
LabelComparisonResult compareLabelings(const Mesh& mesh, const Labeling& labels, const Labeling& reference,
                                       const LabelComparisonOptions& options = {});

}  // namespace partscope
