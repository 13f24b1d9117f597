#pragma once
// Shared by the tests of label comparison (CLI `compare`, the app's Compare with labels): a copy of
// a two-label ground truth as another method would write it, with the areas a comparison must report.
#include <cstddef>
#include <vector>

#include "mesh/labels.h"
#include "mesh/mesh.h"

namespace partscope::test {

struct RelabelledCopy {
  Labeling labels;            // names "c0", "c1"; ids swapped against the truth
  std::vector<int> moved;     // faces given the other part, ascending
  double movedArea = 0.0;     // their area
  double labelledArea = 0.0;  // area the truth labels
};

// Pre: truth has exactly two labels. move(face, facesMovedSoFar) says whether a labelled face goes
// to the other part.
template <typename Move>
RelabelledCopy swappedCopyWithMovedFaces(const Mesh& mesh, const Labeling& truth, Move move) {
  RelabelledCopy c;
  c.labels = Labeling::unlabelled(mesh.numFaces());
  c.labels.labelId("c0");
  c.labels.labelId("c1");
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const int t = truth.faceLabels[static_cast<std::size_t>(f)];
    if (t < 0) continue;
    c.labelledArea += mesh.faceAreas()[f];
    const bool other = move(f, c.moved.size());
    c.labels.faceLabels[static_cast<std::size_t>(f)] = other ? t : 1 - t;  // after the swap, t is the other part
    if (other) {
      c.movedArea += mesh.faceAreas()[f];
      c.moved.push_back(f);
    }
  }
  return c;
}

}  // namespace partscope::test
