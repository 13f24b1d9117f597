#pragma once
// ShapeSet: a folder of meshes with their label files, found by name, a merged label vocabulary,
// and per-shape load status. A broken file is reported and skipped, never fatal.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mesh/labels.h"
#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

struct ShapeSetOptions {
  bool loadLabels = true;          // look for and read each mesh's label file
  bool remapToVocabulary = true;   // label ids of every shape refer to the merged vocabulary
  bool badLabelsSkipShape = true;  // a label file that cannot be read skips its shape; false: the shape
                                   // is loaded without labels and ShapeEntry::labelError says why
  bool onlyLabelled = false;       // with loadLabels: a mesh without a label file is not read at all
                                   // (loaded = false, error "no label file found next to it")
  // Empty = each mesh's label file is found beside it. Otherwise it is found by the mesh's name in this
  // folder (a method's output: coseg, label DIR), as findLabelFile(labelsFolder / mesh file name).
  std::filesystem::path labelsFolder;
};

struct ShapeEntry {
  std::string name;  // file stem
  std::filesystem::path meshPath;
  std::optional<std::filesystem::path> labelPath;  // found by name, if any
  bool loaded = false;                             // mesh (and labels, if present) read fine
  std::string error;                               // why not, when !loaded (names the file)
  Mesh mesh;
  std::optional<Labeling> labels;  // ids in the set's vocabulary when remapped
  std::string labelError;          // why the label file was not used (badLabelsSkipShape = false only)
};

struct ShapeSet {
  std::filesystem::path folder;
  std::vector<ShapeEntry> shapes;       // sorted by file name
  std::vector<std::string> vocabulary;  // merged label names, in order of first appearance
  std::vector<Rgb> vocabularyColours;
  int numLoaded() const;
};

// The label file of a mesh, by name: <stem>.json, <stem>_labels.txt, <stem>.seg, <stem>.labels.json
// (the first that exists), in the mesh's folder.
std::optional<std::filesystem::path> findLabelFile(const std::filesystem::path& meshPath);

// Meshes (.off .obj .ply .stl .gltf .glb) directly in folder. Throws IoError when folder is not a folder.
std::vector<std::filesystem::path> listMeshFiles(const std::filesystem::path& folder);

// Two meshes of one folder with the same stem ("46.off" and "46.obj") would share their label file
// and every per-shape output (<stem>.json, <stem>.seg), so one would silently overwrite the other.
// Which one the label file belongs to is ambiguous, so neither is used: per file of files (in order), the
// reason it is skipped when another file has its stem, naming every file of that stem ("a.obj and a.off
// have the same name: ..."; the callers print it after the file or shape name), or empty. One pass over
// the stems (n log n): 9 ms for 10K names, where checking every pair took 12 s. Threading: pure.
std::vector<std::string> sameStemProblems(const std::vector<std::filesystem::path>& files);

// Throws InvalidInput (naming `what` and the folder) when out is the folder itself: per-shape outputs
// (<stem>.json, <stem>.seg) would land beside the meshes, where they would overwrite or shadow the
// shapes' own label files. A folder that does not exist yet is never the same.
void requireOutputOutsideFolder(const std::filesystem::path& folder, const std::filesystem::path& out,
                                const std::string& what);
// The same for tools that read a folder's labels beside the meshes or, when labelsFolder is not empty, by
// name in labelsFolder (export, clean-labels, rename-labels): also throws IoError when labelsFolder is not a
// folder and InvalidInput when out is labelsFolder, whose files would be replaced.
void requireOutputOutsideInputs(const std::filesystem::path& folder, const std::filesystem::path& labelsFolder,
                                const std::filesystem::path& out, const std::string& what);

// Loads every mesh of a folder with its labels. Throws IoError only when the folder itself cannot
// be read; Cancelled on cancellation.
ShapeSet loadShapeSet(const std::filesystem::path& folder, const ShapeSetOptions& options = {},
                      const RunControl& control = {});

// For tools that rewrite or export label files (rename-labels, export DIR): the meshes of folder that
// have a label file, beside them (labelsFolder empty) or by name in labelsFolder, each with its own labels
// (ids not remapped to a vocabulary). set.shapes holds only those that loaded. A mesh without a label
// file is in neither list: it is not part of what the tool works on. One whose label file is there but
// cannot be used (corrupt, a mesh that does not read, a name clash) is in unusable with the reason.
// Throws IoError (folder is not a folder), Cancelled.
struct LabelledShapes {
  ShapeSet set;
  std::vector<std::pair<std::string, std::string>> unusable;  // shape name, why
};
LabelledShapes loadLabelledShapes(const std::filesystem::path& folder, const std::filesystem::path& labelsFolder,
                                  const RunControl& control = {});

// For tools that rewrite every labelled shape of a folder into another (clean-labels DIR, split-label DIR):
// checks the folders (requireOutputOutsideInputs, naming `what`), loads the shapes (loadLabelledShapes), and
// writes rewrite(shape) atomically as out/<name>.json for each, in order, reporting `stage` as progress. out is
// created only when there is a shape to write. Returns the unusable shapes (name, why). Throws as those
// functions, IoError (out cannot be created or written), Cancelled.
std::vector<std::pair<std::string, std::string>> rewriteLabelledFolder(
    const std::filesystem::path& folder, const std::filesystem::path& labelsFolder, const std::filesystem::path& out,
    const std::string& what, const std::string& stage, const std::function<Labeling(const ShapeEntry&)>& rewrite,
    const RunControl& control = {});
// The same loop for any output: write(shape) for each labelled shape, in order, after out is created
// (samplePointsInFolder writes points there). rewriteLabelledFolder is this with writeLabels.
std::vector<std::pair<std::string, std::string>> writeLabelledFolder(
    const std::filesystem::path& folder, const std::filesystem::path& labelsFolder, const std::filesystem::path& out,
    const std::string& what, const std::string& stage, const std::function<void(const ShapeEntry&)>& write,
    const RunControl& control = {});

}  // namespace partscope
