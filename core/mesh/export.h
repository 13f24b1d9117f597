#pragma once
// Export of a segmented mesh: the whole mesh coloured by label (PLY) or grouped by label (OBJ),
// or one mesh file per label or per connected segment (faces of one label, edge-connected).
#include <filesystem>
#include <string>
#include <vector>

#include "mesh/labels.h"
#include "mesh/mesh.h"
#include "mesh/mesh_io.h"

namespace partscope {

// The sub-mesh of the given faces (in the given order), with unused vertices dropped (renumbered in
// order of first use). vertexMap, if given, receives for every vertex of mesh its id in the
// sub-mesh, or -1.
Mesh extractFaces(const Mesh& mesh, const std::vector<int>& faces, std::string name = {},
                  std::vector<int>* vertexMap = nullptr);

// Segments: maximal edge-connected sets of faces with the same label (unlabelled faces form
// segments too, with label kUnlabelled). Returns a segment id per face.
std::vector<int> labelSegments(const Mesh& mesh, const std::vector<int>& faceLabels, int* numSegments = nullptr);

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

}  // namespace partscope
