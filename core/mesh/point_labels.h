#pragma once
// Labelled point clouds, as point-based part datasets store their labels (ShapeNet part, points sampled from
// PartNet, PointNet-style training sets), to and from PartScope's per-face labels. Files of labelled points:
//  - .ply: a vertex element with x, y, z and an integer 'label' (a face element, if any, is ignored); label
//    names from the header's "comment label <id> <name>" lines, which writeLabelledPoints writes;
//  - any other extension, text: one point per line, whitespace separated, '#' comments:
//      x y z label              (4 columns)
//      x y z nx ny nz label     (7 columns: ShapeNet part's release with normals, labels written as 12.000000)
//      x y z | x y z nx ny nz   (3 or 6 columns: the labels in a second file of one id per line, as ShapeNet
//                                part's points/<id>.pts with points_label/<id>.seg)
//    The first line fixes the columns; every line must have as many. -1 = unlabelled.
// A label id of a file becomes a label named by the id ("12") unless the file names it; only ids some point
// has become labels, in increasing order.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/labels.h"
#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

struct LabelledPoints {
  Mesh::Vertices points;           // one row per point
  Mesh::Vertices normals;          // unit, one row per point; empty when the file has none
  std::vector<int> labels;         // per point: label id, or kUnlabelled
  std::vector<std::string> names;  // label id -> name
  std::vector<int> faces;          // the face each point lies on (samplePoints), or empty
  int numPoints() const { return static_cast<int>(points.rows()); }
};

// n points spread over the surface: a face drawn with probability proportional to weights[f] (>= 0, one per
// face), then a uniform point of the triangle. std::mt19937_64 seeded with `seed`. Returns the points and
// the face of each. Throws InvalidInput (weights of the wrong size, negative or not finite, a zero sum).
struct SurfaceSamples {
  Mesh::Vertices points;
  std::vector<int> faces;
};
SurfaceSamples sampleSurface(const Mesh& mesh, const std::vector<double>& weights, int n, std::uint64_t seed);
// sampleSurface with each face's area as its weight (negative areas count 0): n points uniformly over the surface.
SurfaceSamples sampleSurfaceByArea(const Mesh& mesh, int n, std::uint64_t seed);

struct PointSampleOptions {
  int count = 2048;  // the count PointNet and ShapeNet part's benchmark use
  std::uint64_t seed = 1;
  bool labelledOnly = false;  // draw from the labelled faces only (training sets often leave the rest out)
};
// options.count points uniformly by area (sampleSurface), each with its face's label and unit normal; the
// labels' names are kept. Throws InvalidInput (a mesh without surface, labels that do not fit, a count
// outside [1, 100,000,000], labelledOnly on a labeling without labelled area).
LabelledPoints samplePoints(const Mesh& mesh, const Labeling& labels, const PointSampleOptions& options = {});

struct PointTransferOptions {
  // Each face takes the label most of the k points nearest its centroid have (ties: the label of the nearest
  // of the tied points). k = 5 outvotes a stray point near a boundary; k = 1 is the nearest point's label.
  int neighbours = 5;
  // A face whose nearest point is farther than this many point spacings stays unlabelled (a cloud that
  // covers part of the shape, a scan). The spacing is sqrt(mesh area / points): the mean distance between
  // points spread evenly. Uniform points leave no such gap by chance (P ~ e^-50 at 4 spacings).
  double maxSpacings = 4.0;
};
struct PointTransferReport {
  int farFaces = 0;             // faces left unlabelled for being far from every point
  double farAreaShare = 0.0;    // their share of the area, in [0, 1]
  double medianDistance = 0.0;  // face centroid to its nearest point, in point spacings (0.47 for uniform points)
};
// The per-face labeling the points give (names from points.names). Throws InvalidInput: no points, labels of
// the wrong size or out of range, a mesh without surface, neighbours < 1, and points that do not lie on the
// mesh (more than half of its area farther than maxSpacings from every point; the message says so and
// asks whether the points are in another frame or scale).
Labeling faceLabelsFromPoints(const Mesh& mesh, const LabelledPoints& points, const PointTransferOptions& options = {},
                              PointTransferReport* report = nullptr);

// Reads labelled points (the forms above). labelsPath: the second file of one id per point, for a file of 3
// or 6 columns; empty otherwise, and for a .pts file then pointLabelFileFor's. Throws IoError naming the file
// (malformed numbers, a line with another number of columns, a count that does not match, ids out of [-1, 1,000,000],
// labels in both files, no labels).
LabelledPoints readLabelledPoints(const std::filesystem::path& path, const std::filesystem::path& labelsPath = {});
// readLabelledPoints, then faceLabelsFromPoints: the per-face labeling a file of points gives the mesh. Every
// problem is an IoError naming the points file, points that do not lie on the mesh included.
Labeling readPointLabels(const std::filesystem::path& path, const std::filesystem::path& labelsPath, const Mesh& mesh,
                         const PointTransferOptions& options = {}, PointTransferReport* report = nullptr);
// The label file of a points file without labels, as ShapeNet part lays them out: <stem>.seg beside it, else
// ../points_label/<stem>.seg (points/<stem>.pts beside points_label/); empty when neither exists.
std::filesystem::path pointLabelFileFor(const std::filesystem::path& points);
// The same from buffers (file names for the errors): a PLY when data starts with "ply", else text; labelData
// empty when the points carry their labels.
LabelledPoints parseLabelledPoints(std::string_view data, const std::string& fileName, std::string_view labelData = {},
                                   const std::string& labelFileName = {});
// Writes atomically: .ply (ASCII, float x y z nx ny nz, int label, the names as header comments), .pts (x y z)
// with the labels in <stem>.seg beside it, any other extension as text lines x y z nx ny nz label (normals when
// the points have them). Returns the files written. Throws IoError, InvalidInput (sizes that do not agree).
std::vector<std::filesystem::path> writeLabelledPoints(const std::filesystem::path& path, const LabelledPoints& points);
// The files writeLabelledPoints writes for path: path, and for a .pts the <stem>.seg beside it (so a caller can
// check that none of them is an input). Threading: pure.
std::vector<std::filesystem::path> labelledPointsFiles(const std::filesystem::path& path);

// --- Folders ---
struct PointFolderReport {
  struct Shape {
    std::string name;
    std::vector<std::filesystem::path> files;  // written
    PointTransferReport transfer;              // labelFolderFromPoints
  };
  std::vector<Shape> written;
  std::vector<std::pair<std::string, std::string>> skipped;  // shape name, why
};
// Every labelled mesh of folder (labels beside it, or by name in labelsFolder) sampled (samplePoints) into
// out/<name><extension>, extension .ply, .txt or .pts (with its .seg). out may not be folder or labelsFolder. A
// label file that cannot be used is skipped with the reason. Throws InvalidInput (another extension, the
// folders), IoError (a folder that cannot be read or written), Cancelled.
PointFolderReport samplePointsInFolder(const std::filesystem::path& folder, const std::filesystem::path& labelsFolder,
                                       const std::filesystem::path& out, const std::string& extension,
                                       const PointSampleOptions& options = {}, const RunControl& control = {});
// The points file of a shape in a folder of points, by name: <name>.ply, .txt, .pts or .xyz, or points/<name>.pts
// (a ShapeNet part category folder). Empty when there is none; InvalidInput naming both when two are there.
std::filesystem::path findPointsFile(const std::filesystem::path& pointsFolder, const std::string& name);
// Every mesh of folder labelled from its points in pointsFolder (findPointsFile; readPointLabels) into
// out/<name>.json. A mesh that does not load, has no points file or whose points cannot be used is skipped with
// the reason. out may not be folder or pointsFolder; it is created only when there is a shape to write.
// Throws InvalidInput (the folders), IoError (a folder that cannot be read or written), Cancelled.
PointFolderReport labelFolderFromPoints(const std::filesystem::path& folder, const std::filesystem::path& pointsFolder,
                                        const std::filesystem::path& out, const PointTransferOptions& options = {},
                                        const RunControl& control = {});

}  // namespace partscope
