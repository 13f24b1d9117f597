#pragma once
// Boundary smoothing for the annotation tools: re-optimises the boundary between two labels with
// an exact two-label graph cut over a band of faces around their current boundary. The pairwise
// term is the thesis' eq. 4.11 boundary cost, -log(theta / pi) * edgeLength, so the cut prefers
// sharp edges (large dihedral theta) and short boundaries, with a convex edge's angle counted at a tenth (the
// concave crease between two parts, not a part's own convex rim); a small area-weighted penalty for
// changing a face's label keeps the result close to what the annotator painted.
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "mesh/labels.h"
#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

struct BoundarySmoothingOptions {
  int bandRings = 3;  // dual-graph rings around the A/B boundary that may change; >= 1
  double changePenalty =
      0.05;                   // unary cost of changing a face's label, x face area / mean area x mean edge length; >= 0
  double minDihedral = 1e-3;  // radians; dihedral angles are clamped to [minDihedral, pi] before the -log; > 0
  // A convex or flat edge (FaceAdjacency's concave flag unset) counts convexAngleScale x its angle, a concave one its
  // whole angle, so the cut prefers the concave crease where two parts meet (the minima rule) to a part's own convex
  // rim. 1 = eq. 4.11 as the thesis writes it. 0.1 was chosen by partscope-bench-smoothing on the dev half of
  // labeledDb (the smallest of the grid 1, 0.5, 0.2, 0.1): 80.0% of a 3-ring band around ragged and shifted true
  // boundaries right after smoothing against 78.5% with 1; held-out 77.4% against 76.4% (docs/RESULTS.md, "Smoothing a
  // boundary onto the crease between two parts"); (0, 1].
  double convexAngleScale = 0.1;
};

struct BoundarySmoothingResult {
  std::vector<int> labels;  // new per-face labels (only faces labelled A or B inside the band may differ)
  int changedFaces = 0;     // faces whose label differs from the input
  int bandFaces = 0;        // faces that took part in the cut (including the fixed band border)
  double energyBefore = 0;  // graph-cut energy of the input labeling on the band
  double energyAfter = 0;   // energy of the result (<= energyBefore)
};

// Per pair of labels a < b that share an edge, the length of their boundary: the sum of the lengths of the edges
// between a face of a and a face of b (unlabelled faces do not count).
// Pre: faceLabels.size() == numFaces. Throws InvalidInput (size mismatch).
// Threading: safe from any thread on a const mesh.
std::map<std::pair<int, int>, double> sharedBoundaryLengths(const Mesh& mesh, const std::vector<int>& faceLabels);

// The label that shares the longest boundary with `label` (sum of the lengths of the dual-graph
// edges between a face of `label` and a face of the other label; unlabelled faces do not count),
// or kUnlabelled (-1) when `label` touches no other label. Ties: the smaller id. Used to pick the
// second label of smoothLabelBoundary from one clicked face.
// Pre: faceLabels.size() == numFaces. Throws InvalidInput (size mismatch).
// Threading: safe from any thread on a const mesh.
int longestBoundaryNeighbour(const Mesh& mesh, const std::vector<int>& faceLabels, int label);

// Re-labels the faces labelled labelA or labelB within options.bandRings dual-graph rings of the
// A/B boundary as A or B by a two-label min cut (alphaBetaSwap with 2 labels is exact). Band
// faces bordering A/B faces outside the band keep their label (hard unary), so faces outside the
// band never change. If A and B do not touch, the labels are returned unchanged.
// Pre: faceLabels.size() == numFaces. Throws InvalidInput (size mismatch, labelA == labelB,
// negative labels, bad options), Cancelled. Threading: safe from any thread on a const mesh.
BoundarySmoothingResult smoothLabelBoundary(const Mesh& mesh, const std::vector<int>& faceLabels, int labelA,
                                            int labelB, const BoundarySmoothingOptions& options = {},
                                            const RunControl& control = {});

// Every boundary between two labels smoothed in turn (Edit > Smooth every boundary, `partscope-cli smooth-boundary
// --all`): the pairs of labels that share an edge in the input, longest shared boundary first (ties: the lower pair
// of ids), each smoothed by smoothLabelBoundary on the labels the pairs before it left; a face changed by several
// pairs counts once. For the boundaries an automatic method leaves. Pre, throws, threading: as smoothLabelBoundary
// (no labelA/labelB to check).
struct AllBoundariesSmoothingResult {
  std::vector<int> labels;
  int changedFaces = 0;  // faces whose label differs from the input
  int boundaries = 0;    // pairs of labels smoothed
};
AllBoundariesSmoothingResult smoothAllLabelBoundaries(const Mesh& mesh, const std::vector<int>& faceLabels,
                                                      const BoundarySmoothingOptions& options = {},
                                                      const RunControl& control = {});

// The same for every labelled shape of a folder (`partscope-cli smooth-boundary DIR [RESULTDIR] --all`): each
// shape's labels, beside the meshes or by name in labelsDir, smoothed and written atomically as outDir/<name>.json
// (rewriteLabelledFolder: never beside the meshes or over labelsDir). A shape whose smoothing refuses it
// (InvalidInput) is written as it is, with the reason in its `problem`. Throws InvalidInput (options), IoError,
// Cancelled.
struct SmoothedShape {
  std::string name;
  std::filesystem::path out;  // the file written
  int changedFaces = 0;
  int boundaries = 0;
  double changedAreaFraction = 0.0;  // of the mesh's area
  std::string problem;               // why the shape could not be smoothed (then written as it is); empty: none
};
struct FolderSmoothingReport {
  std::vector<SmoothedShape> shapes;                         // in the shapes' order
  std::vector<std::pair<std::string, std::string>> skipped;  // shape name, why
};
FolderSmoothingReport smoothBoundariesInFolder(const std::filesystem::path& shapesDir,
                                               const std::filesystem::path& labelsDir,
                                               const std::filesystem::path& outDir,
                                               const BoundarySmoothingOptions& options = {},
                                               const RunControl& control = {});

}  // namespace partscope
