#pragma once
// Export of a segmented mesh: the whole mesh coloured by label (PLY) or grouped by label (OBJ),
// or one mesh file per label or per connected segment (faces of one label, edge-connected).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "mesh/labels.h"
#include "mesh/mesh.h"
#include "mesh/mesh_io.h"
#include "util/run_control.h"

namespace partscope {

// The sub-mesh of the given faces (in the given order), with unused vertices dropped (renumbered in
// order of first use). vertexMap, if given, receives for every vertex of mesh its id in the
// sub-mesh, or -1.
Mesh extractFaces(const Mesh& mesh, const std::vector<int>& faces, std::string name = {},
                  std::vector<int>* vertexMap = nullptr);

// Segments: maximal edge-connected sets of faces with the same label (unlabelled faces form
// segments too, with label kUnlabelled). Returns a segment id per face.
std::vector<int> labelSegments(const Mesh& mesh, const std::vector<int>& faceLabels, int* numSegments = nullptr);
// Per segment, the neighbour segments sharing at least one edge with it, with the length of the
// shared boundary (the co-segmentation's segments, the pieces of removeSmallPieces). Pre:
// segments.size() == numFaces, ids in [0, numSegments). Throws InvalidInput.
std::vector<std::map<int, double>> segmentBorders(const Mesh& mesh, const std::vector<int>& segments, int numSegments);

enum class ExportMode { Whole, PerLabel, PerSegment };
struct ExportOptions {
  ExportMode mode = ExportMode::Whole;
  MeshFormat format = MeshFormat::Ply;  // Whole: PLY = colour per label + label property, OBJ = groups
  bool includeUnlabelled = true;        // PerLabel/PerSegment: also write the unlabelled faces
  // Files this export must never replace: the mesh and label files it was read from (exporting a
  // whole "46.off" as OFF into its own folder would otherwise overwrite the input).
  std::vector<std::filesystem::path> protectedFiles;
};

// Writes into outDir (created if missing), each file atomically. Returns the files written.
// File names: <mesh>.<ext> (Whole), <mesh>_<label>.<ext>, <mesh>_seg<k>_<label>.<ext>.
// Throws IoError, InvalidInput (labels do not fit the mesh; an output would replace one of
// protectedFiles: then nothing is written).
std::vector<std::filesystem::path> exportSegmentedMesh(const Mesh& mesh, const Labeling& labels,
                                                       const std::filesystem::path& outDir,
                                                       const ExportOptions& options = {});

// A whole folder at once (`partscope-cli export DIR [RESULTDIR] --out OUTDIR`): every mesh of shapesDir
// with its label file, found beside it (labelsDir empty) or by the mesh's name in labelsDir (a method's
// result), exported as exportSegmentedMesh does into outDir (file names start with the mesh's name, so
// the shapes share one folder). Each file keeps its own labels. A mesh without a label file is left out;
// one whose mesh or label file cannot be used is listed with the reason, and the others are still
// exported. options.protectedFiles gains each shape's mesh and label file. Throws InvalidInput (outDir is
// shapesDir or labelsDir), IoError (a folder that is not one, outDir cannot be written), Cancelled.
struct FolderExportShape {
  std::string name;
  std::vector<std::filesystem::path> files;  // written
};
struct FolderExportReport {
  std::vector<FolderExportShape> exported;                   // in the folder's order
  std::vector<std::pair<std::string, std::string>> skipped;  // shape name, why
};
FolderExportReport exportSegmentedFolder(const std::filesystem::path& shapesDir, const std::filesystem::path& labelsDir,
                                         const std::filesystem::path& outDir, const ExportOptions& options = {},
                                         const RunControl& control = {});

}  // namespace partscope
