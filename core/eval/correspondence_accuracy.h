#pragma once
// Part-correspondence accuracy of thesis eq. 3.5 (van Kaick et al. 2011): over all face pairs
// (i in S1, j in S2), weighted by a_i a_j, the fraction where "same computed label" agrees with
// "same ground-truth label". Independent of which label ids were assigned (a consistent renaming
// of the computed labels on both shapes gives the same value).
#include <vector>

#include "mesh/mesh.h"

namespace partscope {

// labelsA/labelsB: computed labels per face (one id space for both shapes); truthA/truthB:
// ground-truth ids (one id space for both shapes; kUnlabelled compares as its own value).
// Returns a value in [0, 1]. Computed in O(F1 + F2 + K^4) through per-(label, truth) area tables.
// Pre: sizes equal the face counts. Throws InvalidInput otherwise or for a mesh of zero area.
// Threading: pure function.
double correspondenceAccuracy(const Mesh& meshA, const std::vector<int>& labelsA, const std::vector<int>& truthA,
                              const Mesh& meshB, const std::vector<int>& labelsB, const std::vector<int>& truthB);

// The same sum evaluated literally over all face pairs, O(F1 F2): reference for tests.
double correspondenceAccuracyBruteForce(const Mesh& meshA, const std::vector<int>& labelsA,
                                        const std::vector<int>& truthA, const Mesh& meshB,
                                        const std::vector<int>& labelsB, const std::vector<int>& truthB);

// Area-weighted labeling accuracy, eq. 4.12 with the identity matching (labels and truth in the
// same id space). The co-segmentation area's labeling_accuracy adds the Hungarian matching.
// Throws InvalidInput for size mismatch or zero area.
double supervisedLabelingAccuracy(const Mesh& mesh, const std::vector<int>& labels, const std::vector<int>& truth);

}  // namespace partscope
