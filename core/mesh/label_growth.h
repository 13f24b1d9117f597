#pragma once
// Growing and shrinking a label by a margin, and labelling the unlabelled faces from their labelled
// neighbours: the boundary corrections annotators make after an automatic segmentation or a rough brush
// (3D Slicer's "Margin" effect, Blender's "Select More / Less"), without painting face by face.
//
// All three move labels across shared edges from the faces of a source set into a set of target faces, nearest
// first: a target face takes the label of the source face whose wave reaches it first (multi-source Dijkstra on
// the dual graph, through target faces only, so a label never jumps over a part it may not enter). The margin is
// counted in rings (edge steps from the boundary: the faces next to it are ring 1) or as a distance from the
// boundary to a face's centroid along the dual graph (centroid to centroid, the first step counted half, since the
// boundary lies between the two centroids). Ties: the smaller label id, unlabelled last, then the smaller face id.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

struct LabelGrowthOptions {
  int rings = 1;                // the margin in rings when distance is 0; -1 = no limit (every face the wave reaches)
  double distance = 0.0;        // > 0: the margin as a distance, mesh units (rings is then not used); >= 0
  bool unlabelledOnly = false;  // growLabel: take unlabelled faces only, never another label's
  std::vector<int> keepLabels;  // faces of these labels never change (the app's locked and hidden labels)
  std::vector<int> noSourceLabels;  // no face takes one of these labels (the app's hidden labels)
};

struct LabelGrowthResult {
  std::vector<int> labels;   // per face: the new label
  int changedFaces = 0;      // faces whose label differs from the input
  double changedArea = 0.0;  // their area, mesh units squared
};

// The faces within the margin of `label`'s faces take `label`: other labels' faces (unless unlabelledOnly) and
// unlabelled faces, those of keepLabels excepted. A label in noSourceLabels does not grow (nothing changes).
// Pre: faceLabels.size() == numFaces, ids >= kUnlabelled (-1); 0 <= label; rings >= -1; distance >= 0 and finite.
// Throws InvalidInput (sizes, ids, options), Cancelled. Deterministic. Threading: safe from any thread on a const
// mesh.
LabelGrowthResult growLabel(const Mesh& mesh, const std::vector<int>& faceLabels, int label,
                            const LabelGrowthOptions& options = {}, const RunControl& control = {});

// The faces of `label` within the margin of its boundary with other faces take the label of the nearest face
// outside it (unlabelled where that face is unlabelled); faces of noSourceLabels give nothing, so a boundary
// with a hidden label stays. The edges of an open mesh are not a boundary of the label. A label in keepLabels
// does not shrink (nothing changes). Pre, throws, threading: as growLabel.
LabelGrowthResult shrinkLabel(const Mesh& mesh, const std::vector<int>& faceLabels, int label,
                              const LabelGrowthOptions& options = {}, const RunControl& control = {});

// Every unlabelled face within the margin of a labelled face (all of them reachable with rings = -1) takes the
// label of the nearest labelled face, not of noSourceLabels; unlabelledOnly and keepLabels are not used. A
// component with no labelled face stays unlabelled. Pre, throws, threading: as growLabel.
LabelGrowthResult fillUnlabelled(const Mesh& mesh, const std::vector<int>& faceLabels,
                                 const LabelGrowthOptions& options = {}, const RunControl& control = {});

// The same edit for every labelled shape of a folder (`partscope-cli grow-label DIR [RESULTDIR]`): each shape's
// labels, beside the meshes or by name in labelsDir, edited and written atomically as outDir/<name>.json
// (rewriteLabelledFolder: never beside the meshes or over labelsDir). The label and the kept labels go by name, since
// not every shape has every part: a shape without the label is written as it is. A distance is a share of each
// mesh's bounding-box diagonal. Throws InvalidInput (options; outDir is shapesDir or labelsDir), IoError, Cancelled.
enum class GrowthAction { Grow, Shrink, FillUnlabelled };
struct FolderGrowthOptions {
  GrowthAction action = GrowthAction::FillUnlabelled;
  std::string label;                   // Grow, Shrink: the label's name
  int rings = -1;                      // as LabelGrowthOptions::rings (-1: no limit)
  double distanceFraction = 0.0;       // > 0: the margin as this share of each mesh's diagonal, in (0, 1]
  bool unlabelledOnly = false;         // Grow: as LabelGrowthOptions
  std::vector<std::string> keepNames;  // labels whose faces never change, by name
};
struct GrownShape {
  std::string name;
  std::filesystem::path out;  // the file written
  bool hasLabel = true;       // Grow, Shrink: the shape has the label (else written as it is)
  int changedFaces = 0;
  double changedAreaFraction = 0.0;  // of the mesh's area
  int unlabelledFaces = 0;           // left in the result
};
struct FolderGrowthReport {
  std::vector<GrownShape> shapes;                            // in the shapes' order
  std::vector<std::pair<std::string, std::string>> skipped;  // shape name, why
};
FolderGrowthReport growLabelsInFolder(const std::filesystem::path& shapesDir, const std::filesystem::path& labelsDir,
                                      const std::filesystem::path& outDir, const FolderGrowthOptions& options,
                                      const RunControl& control = {});

}  // namespace partscope
