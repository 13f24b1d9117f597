#pragma once
// Per-face part labels and their file formats:
//  - PSB/COSEG .seg: one integer per face (or per file polygon) per line; -1 = unlabelled;
//  - labeled-benchmark <id>_labels.txt: a label-name line, then a line of 1-based face ids,
//    repeated; faces not listed are unlabelled; a face listed twice is an error;
//  - PLY: the per-face 'label' property of a mesh file;
//  - PartScope JSON (native): format tag, version, label names and colours, one id per face.
// Face ids in files refer to the file's polygons; they are mapped to triangles with
// Mesh::faceToPolygon, so labels given per polygon follow the fan triangulation.
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/polygon_soup.h"

namespace partscope {

constexpr int kUnlabelled = -1;

struct Labeling {
  std::vector<std::string> names;  // label id -> name
  std::vector<Rgb> colours;        // label id -> display colour
  std::vector<int> faceLabels;     // per face: label id, or kUnlabelled

  int numLabels() const { return static_cast<int>(names.size()); }
  // Id of the label with this name, adding it (with the default colour) when new.
  int labelId(std::string_view name);
  int findLabel(std::string_view name) const;  // -1 when absent
  static Labeling unlabelled(int numFaces);
};

// A fixed palette of distinct colours; label id i always gets colour i (cycling after 24).
Rgb defaultLabelColour(int id);
// Per face, its label's colour (unlabelled faces grey, 180 180 180): what the writers store per face.
std::vector<Rgb> faceColours(const Labeling& labels);
std::string colourToHex(const Rgb& c);
Rgb colourFromHex(std::string_view hex);  // "#rrggbb"; throws InvalidInput

enum class LabelFormat { Seg, LabelsTxt, Json, Ply };
// .seg, .txt (labeled-benchmark), .json (PartScope), .ply. Throws IoError for others.
LabelFormat labelFormatFromPath(const std::filesystem::path& path);

// Parsers over a buffer; the mesh gives the face and polygon counts. Throw IoError naming the
// file: count mismatch, ids out of range, a face listed twice, malformed numbers or JSON.
Labeling parseSegLabels(std::string_view data, const std::string& fileName, const Mesh& mesh);
Labeling parseLabelsTxt(std::string_view data, const std::string& fileName, const Mesh& mesh);
Labeling parseLabelJson(std::string_view data, const std::string& fileName, const Mesh& mesh);
// What parseLabelJson makes of the parsed file (readVertexLabels has parsed it already).
Labeling labelingFromJson(const nlohmann::json& j, const std::string& fileName, const Mesh& mesh);

// Reads labels in any format (chosen by extension). A .ply label file is a mesh file whose face
// count must match and whose per-face 'label' property is used.
Labeling readLabels(const std::filesystem::path& path, const Mesh& mesh);

// Per-polygon labels (as a mesh file carries them) to per-face labels.
Labeling labelingFromPolygons(const Mesh& mesh, const std::vector<int>& polygonLabels,
                              const std::vector<std::string>& names, const std::string& fileName);

std::string labelsToSeg(const Labeling& labels);
std::string labelsToTxt(const Labeling& labels);
std::string labelsToJson(const Labeling& labels, const Mesh& mesh);
// The same with the labels' names and colours and one id per vertex under "vertex_labels" (writeVertexLabels).
std::string vertexLabelsToJson(const Labeling& labels, const Mesh& mesh, const std::vector<int>& vertexLabels);
// Writes atomically in the format of the extension (.ply writes the mesh with a label property).
// Throws IoError, InvalidInput (labels that do not fit the mesh).
void writeLabels(const std::filesystem::path& path, const Mesh& mesh, const Labeling& labels);

// Renames labels (old name -> new name, each old name at most once). Labels that get one name merge
// into one label (the first of them keeps its id and colour; the faces of the others move to it); ids
// are renumbered in order of first appearance. Names not in the map stay. Pre: a valid labeling.
// Throws InvalidInput (an old name listed twice, an empty new name).
Labeling renameLabels(const Labeling& labels, const std::vector<std::pair<std::string, std::string>>& renames);

// Checks labels against a mesh: one entry per face, ids in [-1, numLabels). Throws InvalidInput.
void validateLabeling(const Labeling& labels, const Mesh& mesh);

struct LabelStat {
  std::string name;
  int faces = 0;
  double area = 0.0;
  int pieces = 0;  // edge-connected pieces of the label's faces (labelSegments)
};
struct LabelStatistics {
  std::vector<LabelStat> labels;  // per label id
  int unlabelledFaces = 0;
  double unlabelledArea = 0.0;
  int unlabelledPieces = 0;
};
// Faces and area per label and of the unlabelled faces; with countPieces, also the edge-connected pieces (a pass
// over the dual graph; the app's label list does without). Throws InvalidInput (validateLabeling).
LabelStatistics computeLabelStatistics(const Mesh& mesh, const Labeling& labels, bool countPieces = true);

}  // namespace partscope
