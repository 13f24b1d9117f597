#pragma once
// Removing small pieces of a labeling: the specks that an automatic result or a hasty brush leaves
// (a few faces of one label inside another part, a hole of unlabelled faces in a painted part). A
// piece is a maximal edge-connected set of faces with one label (labelSegments). Each piece smaller
// than a share of the mesh's area takes the label of the labelled neighbour piece it shares the
// longest boundary with, smallest pieces first, so a speck inside a part joins that part and a
// speck on the boundary of two parts joins the one it borders most. This is the clean-up annotators
// do by hand after an automatic segmentation (the field's "fixing boundaries" request); the
// co-segmentation's stage 2 does the same to its candidate segments (mergeSmallSegments).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "mesh/labels.h"
#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

struct SmallPieceOptions {
  // Pieces below this share of the mesh's total area are small; [0, 1). 0.1%, from the 240 ground-truth
  // labelings of ../shared/data/labeledDb (docs/RESULTS.md "Removing small pieces"): at 0.1% one of them
  // loses pieces of a real part (Human/16: two bits of a hand, 17 faces), at 0.5% three do (a hand and
  // two fin pieces of 0.2-0.4% of the area), while specks of one to a few faces on a mesh of 10K faces
  // or more are all below it.
  double maxAreaFraction = 0.001;
  bool fillHoles = true;            // small pieces of unlabelled faces take a neighbour's label too
  std::vector<int> keepLabels;      // pieces of these labels never change (the app's locked and hidden labels)
  std::vector<int> noTargetLabels;  // no piece takes one of these labels (the app's hidden labels)
};

struct SmallPieceResult {
  std::vector<int> labels;   // per face: the new label (only faces of removed pieces differ from the input)
  int piecesBefore = 0;      // pieces of the input, unlabelled ones included
  int piecesAfter = 0;       // pieces of the result
  int piecesRemoved = 0;     // small pieces that took a neighbour's label
  int changedFaces = 0;      // faces whose label differs from the input
  double changedArea = 0.0;  // their area, mesh units squared
  int smallPiecesLeft = 0;   // small pieces of the result: of a kept label, unlabelled with fillHoles off, or
                             // with no labelled neighbour they may join (a component of their own, a speck
                             // inside an unlabelled region)
};

// The pieces under maxAreaFraction of the mesh's area (View > Go to the next small piece): smallest first,
// ties by their first face. Pieces of a label in skipLabels are left out (the app's hidden labels).
// Pre: as removeSmallPieces. Throws InvalidInput. Threading: safe from any thread on a const mesh.
struct LabelPiece {
  int label = kUnlabelled;
  double area = 0.0;       // mesh units squared
  std::vector<int> faces;  // ascending
};
std::vector<LabelPiece> findSmallPieces(const Mesh& mesh, const std::vector<int>& faceLabels, double maxAreaFraction,
                                        const std::vector<int>& skipLabels = {});

// Reassigns every small piece to the label of its longest-boundary labelled neighbour (boundary length
// summed over the shared edges; ties: the smaller label id), repeatedly, smallest piece first, until no
// small piece can change. A piece that grows past the threshold by absorbing others is no longer small.
// Unlabelled faces are never produced: a piece only takes a label from a labelled neighbour, so a
// labelled speck inside a large unlabelled region stays. Deterministic.
// Pre: faceLabels.size() == numFaces, ids >= kUnlabelled (-1). Throws InvalidInput (size, ids, options),
// Cancelled. Threading: safe from any thread on a const mesh.
SmallPieceResult removeSmallPieces(const Mesh& mesh, const std::vector<int>& faceLabels,
                                   const SmallPieceOptions& options = {}, const RunControl& control = {});

// Splitting a label into its pieces (the palette's Split, `partscope-cli split-label`): a part painted in one
// go that the dataset names piece by piece (four legs, the fingers). The pieces of at least minAreaFraction of
// the mesh's area are put in order: by decreasing area (ties: the first face), or by the position of their
// area centroid along an axis (ascending, so a set of upright shapes gets its legs numbered the same way). The
// first keeps the label; each next one becomes a new label "<name> 2", "<name> 3", ... (the next numbers no
// label has); smaller pieces keep the label, so specks do not become labels.
// Pre: as removeSmallPieces, label a label of labels. Throws InvalidInput.
enum class PieceOrder { Area, X, Y, Z };
struct LabelSplit {
  Labeling labels;             // the labeling with the new labels appended
  std::vector<int> newLabels;  // their ids, in the order of their pieces
  int smallPiecesKept = 0;     // pieces under the share that kept the label
};
LabelSplit splitLabelIntoPieces(const Mesh& mesh, const Labeling& labels, int label, double minAreaFraction,
                                PieceOrder order = PieceOrder::Area);
// The same for the label named labelName in every labelled shape of a folder (`partscope-cli split-label DIR`),
// written as outDir/<name>.json (rewriteLabelledFolder: labels beside the meshes or by name in labelsDir;
// never beside the meshes or over labelsDir). A shape without that label is written as it is.
struct SplitShape {
  std::string name;
  std::filesystem::path out;
  bool hasLabel = false;
  LabelSplit split;  // without its labels (they are in out)
};
struct FolderSplitReport {
  std::vector<SplitShape> shapes;                            // in the shapes' order
  std::vector<std::pair<std::string, std::string>> skipped;  // shape name, why
};
FolderSplitReport splitLabelInFolder(const std::filesystem::path& shapesDir, const std::filesystem::path& labelsDir,
                                     const std::filesystem::path& outDir, const std::string& labelName,
                                     double minAreaFraction, PieceOrder order = PieceOrder::Area,
                                     const RunControl& control = {});

// Cleaning every labeling of a folder at once (`partscope-cli clean-labels DIR [RESULTDIR]`, the app's
// Tools > Remove small pieces in every shape): the meshes of shapesDir that have a label file, beside them
// (labelsDir empty) or by name in labelsDir (loadLabelledShapes), each cleaned with removeSmallPieces and
// written atomically as outDir/<name>.json. A mesh without a label file is not part of the run; one whose
// label file cannot be used is in skipped with the reason. Nothing is written beside the meshes or over
// labelsDir. Throws InvalidInput (outDir is shapesDir or labelsDir), IoError (a folder that is not one, a
// file that cannot be written), Cancelled.
struct FolderCleanupOptions {
  SmallPieceOptions pieces;            // its keepLabels and noTargetLabels are not used: ids differ per file
  std::vector<std::string> keepNames;  // labels whose pieces stay, by name (not every shape has every part)
};
struct CleanedShape {
  std::string name;
  std::filesystem::path labels, out;  // the file read and the file written
  SmallPieceResult result;            // without its labels (they are in out)
  double changedAreaFraction = 0.0;   // of the mesh's area
};
struct FolderCleanupReport {
  std::vector<CleanedShape> cleaned;                         // in the shapes' order
  std::vector<std::pair<std::string, std::string>> skipped;  // shape name, why
  std::vector<std::string> unusedKeepNames;                  // keepNames that no label file has
  int piecesRemoved() const;
  int changedShapes() const;  // shapes with at least one changed face
};
FolderCleanupReport cleanLabelledFolder(const std::filesystem::path& shapesDir, const std::filesystem::path& labelsDir,
                                        const std::filesystem::path& outDir, const FolderCleanupOptions& options = {},
                                        const RunControl& control = {});

}  // namespace partscope
