#pragma once
// Labeling accuracy of a co-segmentation against ground truth (thesis eq. 4.12):
//   Accuracy(l, t) = sum_i a_i delta(l_i = t_i) / sum_i a_i,
// after mapping the found labels to ground-truth labels by the best one-to-one matching, computed
// ONCE for the whole set ("the matching is used coherently for the whole set"). The matching
// maximises the sum over shapes of the per-shape accuracy (so every shape weighs the same whatever
// its area), found exactly with the Hungarian method.
#include <Eigen/Core>
#include <vector>

namespace partscope {

struct AssignmentResult {
  std::vector<int> rowToColumn;  // per row: matched column, or -1 (more rows than columns)
  double total = 0.0;            // sum of the matched scores
};

// Maximum-score one-to-one assignment for a rectangular score matrix (rows x cols, any sizes >= 0):
// min(rows, cols) pairs are matched. Hungarian method (Kuhn-Munkres with potentials, O(n^3)).
// Pre: finite scores. Throws InvalidInput. Threading: pure.
AssignmentResult hungarianMaximize(const Eigen::MatrixXd& score);

// One shape of an evaluated set.
struct LabeledShapeView {
  const Eigen::VectorXd* faceAreas = nullptr;  // per face
  const std::vector<int>* found = nullptr;     // per face: found label in [0, numFound) or -1 (counts as wrong)
  const std::vector<int>* truth = nullptr;     // per face: truth label in [0, numTruth) or -1 (face ignored)
};

struct SetAccuracyResult {
  std::vector<int> foundToTruth;  // per found label: matched truth label or -1
  std::vector<double> perShape;   // eq. 4.12 per shape, in [0, 1] (a shape with no labelled area: 0)
  double mean = 0.0;              // mean of perShape
};

// The overlap of two labelings of each shape of a set, every shape weighing the same: O(a, b) = the sum over the
// shapes of the area of the faces with label a in `found` and b in `truth`, divided by the shape's whole area (so the
// best matching's total / the number of shapes is the area share on which two runs agree). Ids outside [0, numRows)
// / [0, numCols) count nowhere; a shape without area adds nothing. Used to match the labels of two runs, two
// annotators or two methods (coseg's ensemble, the consensus of labelings). Pre: sizes agree per shape. Throws
// InvalidInput. Pure.
Eigen::MatrixXd setLabelOverlap(const std::vector<LabeledShapeView>& shapes, int numRows, int numCols);

// Pre: sizes agree per shape, ids in range. Throws InvalidInput.
SetAccuracyResult setLabelingAccuracy(const std::vector<LabeledShapeView>& shapes, int numFound, int numTruth);

// eq. 4.12 for one shape with an explicit label mapping (found -> truth, -1 = none).
double labelingAccuracy(const Eigen::VectorXd& faceAreas, const std::vector<int>& found, const std::vector<int>& truth,
                        const std::vector<int>& foundToTruth);

}  // namespace partscope
