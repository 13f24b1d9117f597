#pragma once
// Shapes annotated as separate part meshes, merged into one mesh with a face label per part. PartNet (Mo et al.
// 2019) ships each shape as a folder: objs/*.obj holds pieces of the model, and result.json (the annotators'
// part tree) or result_after_merging.json (the tree after PartNet's merging of part names) lists, for every leaf
// part, the pieces it is made of:
//
//   [{"name": "chair", "id": 0, "children": [
//       {"name": "chair_back", "id": 1, "objs": ["original-3", "new-1"]},
//       {"name": "chair_base", "id": 2, "children": [{"name": "leg", "id": 4, "objs": ["new-0"]}, ...]}]}]
//
// meta.json beside it names the category ("model_cat": "Chair"). The importer reads this layout only; it
// does not use PartNet's per-category merging tables.
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mesh/labels.h"
#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

struct PartFile {
  std::filesystem::path path;  // a mesh file (readMesh)
  std::string label;           // the label its faces get
};
struct PartMergeOptions {
  // Vertices at exactly the same position become one vertex, so parts cut from one model join where they touch
  // (brushes, fills and geodesics then cross from part to part). Off: every part stays a component of its own.
  bool weld = true;
};
struct MergedParts {
  Mesh mesh;
  Labeling labels;             // names in order of first appearance among the parts
  int weldedVertices = 0;      // vertices the weld removed
  std::vector<int> firstFace;  // per part: its first face in mesh (its faces follow in the file's order)
};
// The parts one after the other, in the given order, each with its faces in its file's order. Throws IoError
// (a part that cannot be read, naming it), InvalidInput (no parts, no faces at all), Cancelled.
MergedParts mergePartMeshes(const std::vector<PartFile>& parts, const std::string& name,
                            const PartMergeOptions& options = {}, const RunControl& control = {});

// --- PartNet ---
struct PartNetNode {
  std::string name;               // "chair_back"
  std::string text;               // "Chair Back", when given
  long long id = -1;              // -1 when not given
  std::vector<std::string> objs;  // the pieces (objs/<stem>.obj) of a leaf
  std::vector<PartNetNode> children;
};
// Parses a result.json / result_after_merging.json: a list whose first entry is the root. Throws InvalidInput
// naming fileName: not JSON, not a list, a node without a name or with a '/' in it, objs or children that are not
// lists, a tree deeper than 200. Threading: pure.
PartNetNode parsePartNetHierarchy(std::string_view data, const std::string& fileName);
// One part file per piece of every leaf: objsFolder/<stem>.obj, labelled by the names on the path below the
// root down to depth `level` (1 = the root's children, 2 = their children, ...; a leaf above that depth keeps
// its own path), joined by '/': "chair_base/regular_leg_base". Level 0 = the whole path to the leaf (the finest
// parts). With `instances`, every part node at that depth is a label of its own: the first of a name keeps it, the
// next ones are "NAME 2", "NAME 3", ... in the tree's order (PartNet's instance segmentation). Throws InvalidInput
// for a negative level and for a piece that two leaves list (naming both).
std::vector<PartFile> partNetPartFiles(const PartNetNode& root, const std::filesystem::path& objsFolder, int level,
                                       bool instances = false);

struct PartNetOptions {
  int level = 1;           // as partNetPartFiles
  bool instances = false;  // as partNetPartFiles
  PartMergeOptions merge;
  // Empty: <folder>/result_after_merging.json when it exists, else <folder>/result.json.
  std::filesystem::path hierarchy;
};
struct PartNetShape {
  MergedParts parts;
  std::string category;                 // meta.json's model_cat; empty when there is none
  std::filesystem::path hierarchyFile;  // the part tree read
  std::vector<std::string> unusedObjs;  // pieces in objs/ that no leaf lists (left out of the mesh)
};
// Whether folder holds a PartNet part tree (result.json or result_after_merging.json).
bool isPartNetShapeFolder(const std::filesystem::path& folder);
// One PartNet shape folder as one labelled mesh named after the folder. Throws IoError (no part tree, a piece
// that is missing or cannot be read: naming the file), InvalidInput (as parsePartNetHierarchy and
// partNetPartFiles; a tree without pieces), Cancelled.
PartNetShape importPartNetShape(const std::filesystem::path& folder, const PartNetOptions& options = {},
                                const RunControl& control = {});
// The labels file an imported mesh gets by default: <mesh stem>.json beside it, which findLabelFile finds.
std::filesystem::path importedLabelsPath(const std::filesystem::path& mesh);
// importPartNetShape written as the mesh file `mesh` with its labels in `labels` (empty: importedLabelsPath),
// each atomically. Checked before any work: mesh's extension, labels not the mesh, and neither an existing file
// of the PartNet folder (its trees, meta.json, the pieces) nor options.hierarchy: an import never overwrites the
// data it reads. Throws as importPartNetShape, IoError (an unknown extension, a write), InvalidInput (an output).
PartNetShape importPartNetShapeAs(const std::filesystem::path& folder, const std::filesystem::path& mesh,
                                  const std::filesystem::path& labels = {}, const PartNetOptions& options = {},
                                  const RunControl& control = {});
// meta.json's model_cat in folder, or empty (no meta.json, or it has none). Throws nothing.
std::string partNetCategory(const std::filesystem::path& folder);

struct PartNetFolderReport {
  struct Shape {
    std::string name;  // the annotation folder's name (PartNet's anno_id)
    std::filesystem::path mesh, labels;
    int faces = 0;
    std::vector<std::string> labelNames;
    std::size_t unusedObjs = 0;
  };
  std::vector<Shape> written;
  std::vector<std::pair<std::string, std::string>> skipped;  // folder name, why
  int otherCategory = 0;                                     // shape folders of another category, left out
};
// Every PartNet shape folder directly in dataFolder (isPartNetShapeFolder), of `category` when it is not empty
// (meta.json's model_cat, case-insensitive), imported into out/<name><extension> (.ply, .off, .obj or .glb) with its
// labels in out/<name>.json: a labelled folder every other command reads. A shape that cannot be imported is
// skipped with the reason. Each file is written atomically. Throws InvalidInput (out is dataFolder, another
// extension), IoError (a folder that cannot be read or written), Cancelled.
PartNetFolderReport importPartNetFolder(const std::filesystem::path& dataFolder, const std::filesystem::path& out,
                                        const std::string& extension, const std::string& category,
                                        const PartNetOptions& options = {}, const RunControl& control = {});

}  // namespace partscope
