#pragma once
// Per-vertex labels, as body-part maps (SMPL, FAUST), point annotation tools and many learning datasets
// store them, to and from PartScope's per-face labels. Files of vertex labels:
//  - PartScope JSON with "vertex_labels" in place of "face_labels" (names and colours kept); readLabels
//    reads such a file too, since it says what it holds;
//  - a JSON object of label names with their vertex ids, {"head": [0, 5, ...], "torso": [...]}, as the SMPL
//    body-part segmentation gives them (0-based; a vertex in no list is unlabelled, in two an error);
//  - a PLY file (the mesh) with an integer per-vertex 'label' property, as ScanNet's labels.ply;
//  - otherwise: whitespace-separated integer ids, one per vertex in the mesh file's order,
//    -1 = unlabelled (the .seg layout, per vertex). A plain file does not say whether it is per face or
//    per vertex, so readLabels never guesses: it reads per face, and its error names the vertex count
//    when the file's count matches it.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/labels.h"
#include "mesh/mesh.h"

namespace partscope {

// A face takes the label two or three of its corners have. When the three differ, it takes the label of the
// corner whose share of the triangle is largest: its mixed Voronoi area (Meyer et al. 2003: the Voronoi
// region of the corner inside the triangle, or half the triangle at an obtuse corner and a quarter at the
// others); on a tie (an equilateral or degenerate face) the smaller id, a label before kUnlabelled.
// kUnlabelled counts as a label here: a face with two unlabelled corners is unlabelled. Pre: vertexLabels.size() ==
// numVertices, ids >= kUnlabelled. Throws InvalidInput.
std::vector<int> faceLabelsFromVertexLabels(const Mesh& mesh, const std::vector<int>& vertexLabels);

// A vertex takes the label with the largest area among the faces around it (unlabelled faces count as one
// more label); on a tie the smaller id, a label before kUnlabelled; a vertex of no face is unlabelled. Pre:
// faceLabels.size() == numFaces. Throws InvalidInput.
std::vector<int> vertexLabelsFromFaceLabels(const Mesh& mesh, const std::vector<int>& faceLabels);

// Reads a file of vertex labels (any of the forms above, told apart by its content: a JSON object starts with
// '{') and returns the per-face labeling of faceLabelsFromVertexLabels. A plain file's labels are named by
// their ids ("0", "1", ...), as for .seg; a PartScope JSON file may hold "face_labels" instead (read as
// readLabels reads it). Throws IoError naming the file
// (a count that is not the mesh's vertex count, ids out of range, malformed numbers or JSON).
Labeling readVertexLabels(const std::filesystem::path& path, const Mesh& mesh);
// The plain form from a buffer (fileName for the errors); readVertexLabels reads a non-JSON file with it.
Labeling parseVertexLabels(std::string_view data, const std::string& fileName, const Mesh& mesh);
// Writes labels per vertex (vertexLabelsFromFaceLabels) atomically: .json as PartScope JSON with
// "vertex_labels", .ply as the mesh with a per-vertex 'label' property, any other extension as one id per line. Throws
// IoError, InvalidInput.
void writeVertexLabels(const std::filesystem::path& path, const Mesh& mesh, const Labeling& labels);

}  // namespace partscope
