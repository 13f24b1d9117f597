#pragma once
// Labels from one mesh to another mesh of the same object: a remeshed, decimated, subdivided, repaired or
// re-exported copy whose faces are not the source's. Each target face is cut into k x k equal triangles; the
// centre of each finds the closest point of the source surface (ClosestPointFinder) and votes, with its share of
// the face's area, for the label of the source face it lands on; the face takes the label with the most area
// (an unlabelled source face votes for unlabelled). Points farther than maxDistance from the source do not vote,
// and a face none of whose points votes stays unlabelled (a part the source does not have).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "mesh/labels.h"
#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

enum class TransferAlignment {
  None,         // the meshes share one frame (the default: a copy made by a tool keeps the frame)
  BoundingBox,  // the target is moved and scaled uniformly so its bounding box's centre and diagonal are the
                // source's: a copy normalised to a unit box or centred at the origin, as datasets often store them
  Rigid,        // a rotation as well: both meshes centred and scaled to one RMS radius, their principal axes
                // matched up to the 24 rotations of the cube, each start refined by ICP against the source's
                // surface (closest points; rotation and translation, no mirror images) and the best kept. For a
                // copy in another orientation (datasets that turned their models by 90 degrees). A shape that
                // looks alike after a turn (a symmetric one) can be turned onto its twin: labels that differ
                // only by side (left and right legs) may then swap.
  Automatic,    // None; when some target faces are far from the source, BoundingBox, then Rigid: the first result
                // with every face near the source, else the one with the least far area (the app's choice; the
                // report says which was used)
};

struct LabelTransferOptions {
  // Each target face is split into k x k equal triangles whose centres vote (k = 3: 9 points per face). More
  // points follow a source boundary that crosses a large target face more closely; k = 1 is the centroid alone.
  // [1, 16].
  int samplesPerSide = 3;
  // A point farther than this share of the source's bounding-box diagonal from the source surface does not vote.
  // 2%, fixed before measuring: far below the size of a part, above the gap between two tessellations of one
  // surface. Measured on the 240 labeledDb meshes decimated to a quarter of their faces by vertex clustering (a
  // coarse copy whose thin parts collapse): a median 0.06% of the diagonal, and 1,851 of the faces of 9 shapes
  // farther than 2% (both ways; docs/RESULTS.md "Labels from another mesh"). (0, 1].
  double maxDistance = 0.02;
  TransferAlignment alignment = TransferAlignment::None;
};

struct LabelTransferReport {
  int farFaces = 0;              // faces left unlabelled because none of their points is near the source
  double farAreaShare = 0.0;     // their share of the target's area, [0, 1]
  int mixedFaces = 0;            // faces whose points landed on more than one label (boundary faces)
  double medianDistance = 0.0;   // median point-to-source distance, in shares of the source's diagonal
  double largestDistance = 0.0;  // the largest distance of a voting point, likewise
  TransferAlignment alignment = TransferAlignment::None;  // the alignment used (never Automatic)
};

// The target's labeling (the source's label names and colours, every one of them, used or not). Ties between
// labels of equal area: the label of the point nearest the source surface. Deterministic; the same for any
// number of threads.
// Pre: source and target have surface; sourceLabels fits source. Throws InvalidInput: labels of the wrong size,
// a mesh without surface, options out of range, and meshes that do not overlap (more than half of the target's
// area farther than maxDistance from the source: the message says so and names the alignment option); Cancelled.
// Threading: parallel inside (TBB); safe on const meshes from any thread.
Labeling transferLabels(const Mesh& source, const Labeling& sourceLabels, const Mesh& target,
                        const LabelTransferOptions& options = {}, LabelTransferReport* report = nullptr,
                        const RunControl& control = {});

// --- Folders ---
struct LabelTransferFolderReport {
  struct Shape {
    std::string name;
    std::filesystem::path out;  // the label file written
    LabelTransferReport transfer;
  };
  std::vector<Shape> written;
  std::vector<std::pair<std::string, std::string>> skipped;  // shape name, why
};
// Every labelled mesh of sourceFolder (labels beside it) carried to the mesh of the same name in targetFolder
// (any mesh format), written atomically as out/<name>.json. A source whose target is missing, or does not load,
// or that cannot be carried (meshes that do not overlap) is skipped with the reason. out may not be either folder;
// it is created only when there is a shape to write. Throws InvalidInput (the folders), IoError (a folder that
// cannot be read or written), Cancelled.
LabelTransferFolderReport transferLabelsInFolder(const std::filesystem::path& sourceFolder,
                                                 const std::filesystem::path& targetFolder,
                                                 const std::filesystem::path& out,
                                                 const LabelTransferOptions& options = {},
                                                 const RunControl& control = {});

}  // namespace partscope
